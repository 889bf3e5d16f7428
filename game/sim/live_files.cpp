// Checking a saved level or brain against the running version: parse, compile, keep or reject.
#include "sim/live_files.hpp"

#include <algorithm>

#include "core/hash.hpp"
#include "files/files.hpp"

namespace deixis::game {

namespace {

template <class P>
void dropFile(P& problems, const std::string& path) {
    problems.erase(std::remove_if(problems.begin(), problems.end(), [&](const auto& p) { return p.first == path; }), problems.end());
}

std::vector<ai::Diagnostic> warningsOf(const std::vector<ai::Diagnostic>& diagnostics) {
    std::vector<ai::Diagnostic> out;
    for (const ai::Diagnostic& d : diagnostics)
        if (d.severity == ai::Severity::Warning) out.push_back(d);
    return out;
}

}  // namespace

std::vector<std::pair<std::string, std::vector<ai::Diagnostic>>> byFile(const std::vector<ai::Diagnostic>& diagnostics) {
    std::vector<std::pair<std::string, std::vector<ai::Diagnostic>>> out;
    for (const ai::Diagnostic& d : diagnostics) {
        auto it = std::find_if(out.begin(), out.end(), [&](const auto& p) { return p.first == d.file; });
        if (it == out.end()) it = out.insert(out.end(), {d.file, {}});
        it->second.push_back(d);
    }
    return out;
}

LiveFiles::LiveFiles(std::unique_ptr<RunFiles> files, std::optional<std::uint64_t> seed,
                     const std::vector<ai::Diagnostic>& warnings)
    : files_(std::move(files)), seed_(seed), warnings_(byFile(warningsOf(warnings))) {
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
    for (const auto& [file, diags] : broken_) out.insert(out.end(), diags.begin(), diags.end());
    for (const auto& [file, diags] : warnings_)
        if (!broken(file)) out.insert(out.end(), diags.begin(), diags.end());
    return out;
}

bool LiveFiles::broken(const std::string& path) const {
    return std::any_of(broken_.begin(), broken_.end(), [&](const auto& p) { return p.first == path; });
}

Edit LiveFiles::invalid(const std::string& path, std::vector<ai::Diagnostic> diagnostics) {
    std::stable_sort(diagnostics.begin(), diagnostics.end(), [](const ai::Diagnostic& a, const ai::Diagnostic& b) {
        return a.severity == ai::Severity::Error && b.severity != ai::Severity::Error;
    });
    Edit e;
    e.kind = EditKind::Invalid;
    e.file = path;
    e.wasBroken = broken(path);
    dropFile(broken_, path);
    broken_.emplace_back(path, diagnostics);
    e.diagnostics = std::move(diagnostics);
    return e;
}

Edit LiveFiles::good(Edit edit) {
    edit.wasBroken = broken(edit.file);
    dropFile(broken_, edit.file);
    if (edit.kind == EditKind::Unchanged) return edit;  // the running version's warnings stand
    // A new version runs: its warnings replace the old ones (a new level brings all its brains anew).
    const std::vector<ai::Diagnostic> warnings = warningsOf(edit.diagnostics);
    if (edit.kind == EditKind::LevelReloaded) {
        warnings_ = byFile(warnings);
        return edit;
    }
    dropFile(warnings_, edit.file);
    if (!warnings.empty()) warnings_.emplace_back(edit.file, warnings);
    return edit;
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
    if (path == files_->levelFound) {
        std::optional<std::string> bytes = readFile(path);
        if (bytes && *bytes == files_->levelBytes) return good({EditKind::Unchanged, path, nullptr, {}});
    }
    RunFilesLoad load = loadRunFiles(files_->levelFound);
    if (!load.files) return invalid(path, std::move(load.diagnostics));
    load.files->levelPath = files_->levelPath;
    if (seed_) load.files->level.params.seed = *seed_;
    files_ = std::move(load.files);
    return good({EditKind::LevelReloaded, path, nullptr, std::move(load.diagnostics)});
}

Edit LiveFiles::reloadBrain(const std::string& path, const std::string& bytes) {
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
    if (!changed) return good({EditKind::Unchanged, path, nullptr, {}});
    for (BrainSource& src : files_->brainSources)
        if (src.path == path) {
            src.text = bytes;
            src.hash = hashBytes(bytes);
        }
    files_->brains = set;
    return good({EditKind::BrainReloaded, path, std::move(set), std::move(diagnostics)});
}

}  // namespace deixis::game
