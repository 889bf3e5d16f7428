// Loading a run's files: the level by path, its brain files, the brains compiled once.
#include "sim/run_files.hpp"

#include <algorithm>

#include "files/files.hpp"
#include "level/level_file.hpp"

namespace deixis::game {

namespace {

void append(std::vector<ai::Diagnostic>& to, const std::vector<ai::Diagnostic>& from) {
    to.insert(to.end(), from.begin(), from.end());
}

// Reads and compiles the brains of `files->level` into `files` and `out`.
void addBrains(RunFiles& files, RunFilesLoad& out) {
    BrainFiles read = loadBrainFiles(files.level);
    append(out.diagnostics, read.diagnostics);
    for (const std::string& d : files.level.dependencies) out.watch.push_back(d);
    for (const std::string& b : read.tried)
        if (std::find(out.watch.begin(), out.watch.end(), b) == out.watch.end()) out.watch.push_back(b);
    files.brainSources = std::move(read.brains);
    if (!read.ok()) {
        // A brain the level names that is refused, missing or unreadable makes the level unplayable:
        // an invalid level (1), like a missing tileset. Only the file given on the command line is 2.
        out.exitCode = 1;
        return;
    }
    BrainSetBuild built = compileBrains(files.brainSources, files.level.params.wmSlots);
    append(out.diagnostics, built.diagnostics);
    if (!built.ok()) {
        out.exitCode = 1;
        return;
    }
    files.brains = std::move(built.brains);
}

}  // namespace

RunFilesLoad loadRunFiles(const std::string& levelPath, const std::string& near) {
    RunFilesLoad out;
    auto files = std::make_unique<RunFiles>();
    files->levelPath = levelPath;
    files->levelFound = locate(levelPath, near);
    out.watch.push_back(files->levelFound);
    std::string why;
    std::optional<std::string> bytes = readFile(files->levelFound, &why);
    if (!bytes) {
        out.diagnostics.push_back({levelPath, 0, 0, ai::Severity::Error, "cannot read level file: " + why});
        out.exitCode = 2;
        out.levelUnreadable = true;
        return out;
    }
    files->levelBytes = std::move(*bytes);
    LevelParse parsed = parseLevelFile(files->levelBytes, files->levelFound);  // brains, tilesets resolve next to it
    append(out.diagnostics, parsed.diagnostics);
    if (!parsed.level) {
        out.exitCode = 1;
        return out;
    }
    files->level = std::move(*parsed.level);
    addBrains(*files, out);
    if (out.exitCode == 0) out.files = std::move(files);
    return out;
}

RunFilesLoad loadLevelBrains(const Level& level) {
    RunFilesLoad out;
    auto files = std::make_unique<RunFiles>();
    files->level = level;
    files->levelPath = level.file;
    files->levelFound = level.file;
    out.watch.push_back(level.file);
    addBrains(*files, out);
    if (out.exitCode == 0) out.files = std::move(files);
    return out;
}

}  // namespace deixis::game
