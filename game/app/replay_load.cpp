// Reading a replay file and the run files it names, for `replay` and `why`.
#include "replay_load.hpp"

#include <cstdio>
#include <filesystem>
#include <span>
#include <system_error>

#include "command.hpp"
#include "files/files.hpp"
#include "files/named_path.hpp"
#include "replay/replay_run.hpp"

namespace deixis::app {

namespace {

/// `named` (a replay's level path that leads out of the replay's folder and the project's) resolved
/// relative to the replay's folder, when the file there holds exactly the recorded bytes; else `refused`.
game::NamedPath recordedLevelOutside(const game::ReplayHeader& header, const std::string& replayFile,
                                     const game::NamedPath& refused) {
    if (!game::namedPathTextError(header.levelPath).empty()) return refused;
    std::error_code ec;
    const std::filesystem::path candidate =
        (std::filesystem::absolute(replayFile, ec).parent_path() / header.levelPath).lexically_normal();
    const std::optional<std::string> bytes = game::readFile(candidate.string());
    if (!bytes || game::contentHash(*bytes) != header.levelHash) {
        game::NamedPath out = refused;
        if (bytes) out.error += " (a level outside them is opened only when it is the recorded file, and it has changed)";
        return out;
    }
    return {candidate.string(), {}};
}

}  // namespace

std::optional<game::Replay> readReplayFile(const std::string& file, int* exitCode) {
    std::string why;
    const std::optional<std::string> bytes = game::readFile(file, &why);
    if (!bytes) {
        std::fprintf(stderr, "%s: error: cannot read replay file: %s\n", file.c_str(), why.c_str());
        *exitCode = kExitUsage;
        return std::nullopt;
    }
    game::ReplayParse parsed =
        game::parseReplay(std::span(reinterpret_cast<const std::uint8_t*>(bytes->data()), bytes->size()), file);
    if (!parsed.replay) {
        std::fprintf(stderr, "%s\n", ai::format(parsed.error).c_str());
        *exitCode = kExitCheckFailed;
        return std::nullopt;
    }
    *exitCode = kExitOk;
    return std::move(parsed.replay);
}

std::unique_ptr<game::RunFiles> loadReplayRun(const std::string& file, const std::string& levelOverride, bool force,
                                              const game::Replay& replay, int* exitCode) {
    std::string levelPath = levelOverride;
    if (levelPath.empty()) {
        // A shared replay may name a level in its own folder tree or the project's assets/ and levels/;
        // elsewhere (`../crypt.lvl`, as `record` stores a level beside the replay's folder) only the very
        // file it recorded: one whose bytes match the content hash in its header.
        game::NamedPath where = game::resolveNamedPath(replay.header.levelPath, file, game::repoRoot());
        if (!where.ok()) where = recordedLevelOutside(replay.header, file, where);
        if (!where.ok()) {
            std::fprintf(stderr, "%s: error: level path %s\n", file.c_str(), ai::printable(where.error).c_str());
            *exitCode = kExitCheckFailed;
            return nullptr;
        }
        levelPath = where.path;
    }
    game::RunFilesLoad load = game::loadRunFiles(levelPath);
    *exitCode = load.exitCode;
    if (load.levelUnreadable) {
        std::fprintf(stderr, "%s: error: level %s is missing (cannot read it)\n", file.c_str(),
                     ai::printable(levelOverride.empty() ? replay.header.levelPath : levelPath).c_str());
        return nullptr;
    }
    for (const ai::Diagnostic& d : load.diagnostics) {
        if (d.severity != ai::Severity::Error) continue;
        if (load.exitCode == kExitUsage)  // a brain file the level names cannot be read
            std::fprintf(stderr, "%s: error: brain file missing: %s\n", file.c_str(), ai::format(d).c_str());
        else
            std::fprintf(stderr, "%s\n", ai::format(d).c_str());
    }
    if (!load.files) return nullptr;
    for (const game::Compatibility& c : {game::checkCompatibility(replay.header, load.files->levelBytes,
                                                                  load.files->level.params.velocityIterations,
                                                                  load.files->level.params.positionIterations),
                                         game::checkBrains(replay.header, load.files->brainSources)}) {
        if (c.ok) continue;
        if (!force || !c.forcible) {
            std::fprintf(stderr, "%s: error: %s%s\n", file.c_str(), c.message.c_str(),
                         c.forcible ? " (--force tries anyway)" : "");
            *exitCode = kExitCheckFailed;
            return nullptr;
        }
        std::fprintf(stderr, "%s: warning: %s; trying anyway (--force)\n", file.c_str(), c.message.c_str());
    }
    return std::move(load.files);
}

}  // namespace deixis::app
