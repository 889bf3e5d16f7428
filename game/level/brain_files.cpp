// Brain file resolution and loading (the only place the NPC system touches the filesystem, at level start).
#include "level/brain_files.hpp"

#include <filesystem>
#include <optional>
#include <system_error>

#include "core/hash.hpp"
#include "files/files.hpp"

namespace deixis::game {

namespace fs = std::filesystem;

namespace {

bool hasBrains(const fs::path& root) {
    std::error_code ec;
    return fs::is_directory(root / "assets" / "brains", ec);
}

}  // namespace

std::string repoRoot() {
    // This file sits at <root>/game/level/brain_files.cpp; CMake compiles it by absolute path, so the
    // source tree is found even when the binary runs from elsewhere (tests, bench, the launcher).
    fs::path self(__FILE__);
    if (self.is_absolute()) {
        const fs::path root = self.parent_path().parent_path().parent_path();
        if (hasBrains(root)) return root.string();
    }
    std::error_code ec;
    for (fs::path p = fs::current_path(ec); !ec && !p.empty(); p = p.parent_path()) {
        if (hasBrains(p)) return p.string();
        if (p == p.parent_path()) break;
    }
    return ".";
}

std::string defaultBrainPath(MonsterKind kind) {
    return (fs::path(repoRoot()) / "assets" / "brains" / (std::string(monsterKindName(kind)) + ".pl")).string();
}

BrainFiles loadBrainFiles(const Level& level) {
    BrainFiles out;
    for (int k = 0; k < kMonsterKindCount; ++k) {
        const auto kind = static_cast<MonsterKind>(k);
        const std::string& named = level.brains[static_cast<std::size_t>(k)];
        BrainSource src;
        src.kind = kind;
        if (named.empty()) {
            src.path = defaultBrainPath(kind);
        } else {
            // Candidates in order; the first readable one wins.
            std::vector<fs::path> tries;
            const fs::path p(named);
            if (p.is_absolute()) {
                tries.push_back(p);
            } else {
                if (!level.file.empty()) tries.push_back(fs::path(level.file).parent_path() / p);
                tries.push_back(p);
                tries.push_back(fs::path(repoRoot()) / p);
            }
            src.path = named;
            for (const fs::path& t : tries) {
                std::error_code ec;
                if (fs::is_regular_file(t, ec)) {
                    src.path = t.string();
                    break;
                }
            }
        }
        std::optional<std::string> text = readFile(src.path);
        if (!text) {
            const std::string from = named.empty() ? "the default brain" : "brain." + std::string(monsterKindName(kind));
            out.diagnostics.push_back({level.file.empty() ? src.path : level.file, 0, 0, ai::Severity::Error,
                                       "cannot read " + from + " file '" + src.path + "' for " +
                                           monsterKindName(kind) + " monsters"});
            continue;
        }
        src.text = std::move(*text);
        src.hash = hashBytes(src.text);
        out.brains.push_back(std::move(src));
    }
    return out;
}

}  // namespace deixis::game
