// Paths that one file names for another (a level's brains, a replay's level): where they may lead.
#pragma once

#include <span>
#include <string>
#include <string_view>

namespace deixis::game {

/// The folders of the project a named path may always reach, besides the naming file's own directory.
inline constexpr std::string_view kNamedPathProjectDirs[] = {"assets", "levels"};

/// Why `named` cannot be a path a file names, judged on the text alone (the same for every file
/// system): empty, absolute, or holding a control byte. Empty string when the text is acceptable.
/// Levels call it while parsing, so `level check` reports it without touching the disk.
std::string namedPathTextError(std::string_view named);

/// Where a named path leads: `path` to open when `error` is empty, else one sentence why it is refused.
struct NamedPath {
    std::string path;
    std::string error;
    bool ok() const { return error.empty(); }
};

/// Resolves `named`, a relative path written inside `namingFile` (a level naming a brain, a replay naming
/// its level). It may lead, after every `..` and symbolic link is followed, only into the naming file's
/// own directory tree or into `projectRoot`/D for D in `projectDirs`. Tried relative to the naming file's
/// directory, then to `projectRoot`: the first candidate that exists inside those places wins. A
/// candidate that exists outside them (through `..` or a symbolic link) is refused, not skipped silently,
/// when no allowed one exists; when none exists at all the first allowed candidate is returned, so
/// reading it fails with "no such file" naming a path the user recognises. Reads directory entries only.
NamedPath resolveNamedPath(std::string_view named, const std::string& namingFile, const std::string& projectRoot,
                           std::span<const std::string_view> projectDirs = kNamedPathProjectDirs);

}  // namespace deixis::game
