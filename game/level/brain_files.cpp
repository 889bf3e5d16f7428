// Brain file resolution and loading (the only place the NPC system touches the filesystem, at level start).
#include "level/brain_files.hpp"

#include <algorithm>
#include <filesystem>
#include <optional>

#include "core/hash.hpp"
#include "files/dirs.hpp"
#include "files/files.hpp"
#include "files/named_path.hpp"
#include "level/monster_kinds.hpp"

namespace deixis::game {

namespace fs = std::filesystem;

namespace {

/// Whether `file` lies in `dir` or below it, symbolic links followed.
bool insideDirectory(const std::string& file, const fs::path& dir) {
    std::error_code ec;
    const fs::path f = fs::weakly_canonical(fs::absolute(file, ec), ec);
    const fs::path d = fs::weakly_canonical(fs::absolute(dir.empty() ? fs::path(".") : dir, ec), ec);
    const fs::path rel = f.lexically_relative(d);
    return !rel.empty() && *rel.begin() != "..";
}

}  // namespace

std::string repoRoot() { return dataDir(); }

std::string defaultBrainPath(MonsterKind kind) {
    return (fs::path(repoRoot()) / monsterKindDef(kind).defaultBrain).string();
}

BrainFiles loadBrainFiles(const Level& level) {
    BrainFiles out;
    for (int k = 0; k < kMonsterKindCount; ++k) {
        const auto kind = static_cast<MonsterKind>(k);
        const std::string& named = level.brains[static_cast<std::size_t>(k)];
        const TextPos at = level.brainPos[static_cast<std::size_t>(k)];
        const std::string key = "brain." + std::string(monsterKindName(kind));
        auto fail = [&](std::string message) {
            out.diagnostics.push_back({level.file, at.line, at.col, ai::Severity::Error, std::move(message)});
        };
        BrainSource src;
        src.kind = kind;
        if (named.empty()) {
            src.path = defaultBrainPath(kind);
        } else {
            // A shared level may only reach its own folder and the project's assets/ and levels/.
            NamedPath where = resolveNamedPath(named, level.file, repoRoot());
            if (!where.ok()) {
                fail(key + ": " + where.error);
                out.refused = true;
                continue;
            }
            src.path = std::move(where.path);
            src.origin = insideDirectory(src.path, fs::path(level.file).parent_path()) ? BrainOrigin::BesideLevel : BrainOrigin::Project;
        }
        if (std::find(out.tried.begin(), out.tried.end(), src.path) == out.tried.end()) out.tried.push_back(src.path);
        std::string why;
        std::optional<std::string> text = readFile(src.path, &why);
        if (!text) {
            const std::string from = named.empty() ? "the default brain" : key;
            fail("cannot read " + from + " file '" + src.path + "' for " + monsterKindName(kind) + " monsters: " + why);
            continue;
        }
        src.text = std::move(*text);
        src.hash = hashBytes(src.text);
        out.brains.push_back(std::move(src));
    }
    return out;
}

}  // namespace deixis::game
