// Checking a saved level or brain against the running version: parse, compile, keep or reject.
#include "sim/live_files.hpp"

#include <algorithm>

#include "core/hash.hpp"
#include "files/files.hpp"

namespace deixis::game {

LiveFiles::LiveFiles(std::unique_ptr<RunFiles> files, std::optional<std::uint64_t> seed)
    : files_(std::move(files)), seed_(seed) {
    if (seed_) files_->level.params.seed = *seed_;
}

std::vector<std::string> LiveFiles::watched() const {
    std::vector<std::string> out{files_->levelFound};
    for (const std::string& d : files_->level.dependencies) out.push_back(d);
    for (const BrainSource& b : files_->brainSources)
        if (std::find(out.begin(), out.end(), b.path) == out.end()) out.push_back(b.path);
    return out;
}

std::vector<ai::Diagnostic> LiveFiles::problems() const {
    std::vector<ai::Diagnostic> out;
    for (const auto& [file, diags] : problems_) out.insert(out.end(), diags.begin(), diags.end());
    return out;
}

Edit LiveFiles::invalid(const std::string& path, std::vector<ai::Diagnostic> diagnostics) {
    std::stable_sort(diagnostics.begin(), diagnostics.end(), [](const ai::Diagnostic& a, const ai::Diagnostic& b) {
        return a.severity == ai::Severity::Error && b.severity != ai::Severity::Error;
    });
    auto it = std::find_if(problems_.begin(), problems_.end(), [&](const auto& p) { return p.first == path; });
    if (it != problems_.end()) problems_.erase(it);
    problems_.emplace_back(path, diagnostics);
    Edit e;
    e.kind = EditKind::Invalid;
    e.file = path;
    e.diagnostics = std::move(diagnostics);
    return e;
}

Edit LiveFiles::reload(const std::string& path) {
    const auto& deps = files_->level.dependencies;
    if (path == files_->levelFound || std::find(deps.begin(), deps.end(), path) != deps.end()) return reloadLevel(path);
    std::string why;
    std::optional<std::string> bytes = readFile(path, &why);
    if (!bytes) return invalid(path, {{path, 0, 0, ai::Severity::Error, "cannot read the file: " + why}});
    return reloadBrain(path, *bytes);
}

Edit LiveFiles::reloadLevel(const std::string& path) {
    auto clear = [&] {
        problems_.erase(std::remove_if(problems_.begin(), problems_.end(), [&](const auto& p) { return p.first == path; }),
                        problems_.end());
    };
    if (path == files_->levelFound) {
        std::optional<std::string> bytes = readFile(path);
        if (bytes && *bytes == files_->levelBytes) {
            clear();
            return {EditKind::Unchanged, path, nullptr, {}};
        }
    }
    RunFilesLoad load = loadRunFiles(files_->levelFound);
    if (!load.files) return invalid(path, std::move(load.diagnostics));
    load.files->levelPath = files_->levelPath;
    if (seed_) load.files->level.params.seed = *seed_;
    files_ = std::move(load.files);
    clear();
    return {EditKind::LevelReloaded, path, nullptr, std::move(load.diagnostics)};
}

Edit LiveFiles::reloadBrain(const std::string& path, const std::string& bytes) {
    auto clear = [&] {
        problems_.erase(std::remove_if(problems_.begin(), problems_.end(), [&](const auto& p) { return p.first == path; }),
                        problems_.end());
    };
    auto set = std::make_shared<BrainSet>(*files_->brains);
    std::vector<ai::Diagnostic> diagnostics;
    bool changed = false;
    for (BrainSource& src : files_->brainSources) {  // several kinds may share one file
        if (src.path != path || src.text == bytes) continue;
        BrainSource next = src;
        next.text = bytes;
        next.hash = hashBytes(bytes);
        NpcBrainBuild built = compileNpcBrain(next, files_->level.params.wmSlots);
        diagnostics.insert(diagnostics.end(), built.diagnostics.begin(), built.diagnostics.end());
        if (!built.def) return invalid(path, std::move(diagnostics));
        set->kinds[static_cast<std::size_t>(src.kind)] = std::move(built.def);
        changed = true;
    }
    clear();
    if (!changed) return {EditKind::Unchanged, path, nullptr, {}};
    for (BrainSource& src : files_->brainSources)
        if (src.path == path) {
            src.text = bytes;
            src.hash = hashBytes(bytes);
        }
    files_->brains = set;
    return {EditKind::BrainReloaded, path, std::move(set), std::move(diagnostics)};
}

}  // namespace deixis::game
