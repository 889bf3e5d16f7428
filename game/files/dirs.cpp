// The data directory (override, source tree, install) and the XDG places the game writes its own files to.
#include "files/dirs.hpp"

#include <pwd.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <system_error>
#include <vector>

#include "files/files.hpp"

// Set by game/files/CMakeLists.txt on this file only (they never change for a build directory, so no
// other file recompiles): the checkout and build tree this binary was built in, and where the data is
// installed relative to the installed binary's directory (cmake/InstallDirs.cmake).
#ifndef DEIXIS_BUILD_SOURCE_DIR
#error "DEIXIS_BUILD_SOURCE_DIR is set by game/files/CMakeLists.txt"
#endif

namespace deixis::game {

namespace fs = std::filesystem;

namespace {

/// An environment variable's value when it is set, not empty and absolute (the XDG rule for *_HOME/_DIR).
std::optional<fs::path> absoluteEnv(const char* name) {
    const char* value = std::getenv(name);
    if (!value || !*value) return std::nullopt;
    fs::path p(value);
    if (!p.is_absolute()) return std::nullopt;
    return p.lexically_normal();
}

/// $HOME, else the password database's home of this user, else the working directory.
fs::path homeDir() {
    if (std::optional<fs::path> home = absoluteEnv("HOME")) return *home;
    std::vector<char> buffer(16384);
    passwd entry{};
    passwd* found = nullptr;
    if (::getpwuid_r(::getuid(), &entry, buffer.data(), buffer.size(), &found) == 0 && found && found->pw_dir &&
        found->pw_dir[0] == '/')
        return fs::path(found->pw_dir);
    return fs::path(".");
}

/// The running executable, symbolic links resolved; empty when /proc is not there.
fs::path executable() {
    std::error_code ec;
    fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    return ec ? fs::path() : exe;
}

bool holdsData(const fs::path& root) {
    std::error_code ec;
    return fs::is_directory(root / "levels", ec) && fs::is_directory(root / "assets" / "brains", ec);
}

/// Whether `p` is `root` or lies under it (both canonical).
bool inside(const fs::path& p, const fs::path& root) {
    const fs::path rel = p.lexically_relative(root);
    return !rel.empty() && *rel.begin() != "..";
}

/// XDG_PICTURES_DIR from user-dirs.dirs: `XDG_PICTURES_DIR="$HOME/Pictures"` (a shell assignment, the
/// only forms xdg-user-dirs writes being "$HOME/..." and an absolute path). Read at start-up only.
std::optional<fs::path> userDirsPictures(const fs::path& home) {
    const fs::path config = absoluteEnv("XDG_CONFIG_HOME").value_or(home / ".config");
    const std::optional<std::string> text = readFile((config / "user-dirs.dirs").string());
    if (!text) return std::nullopt;
    constexpr std::string_view kKey = "XDG_PICTURES_DIR=";
    std::optional<fs::path> found;
    std::size_t at = 0;
    while (at < text->size()) {
        std::size_t end = text->find('\n', at);
        if (end == std::string::npos) end = text->size();
        std::string_view line(text->data() + at, end - at);
        at = end + 1;
        while (!line.empty() && (line.front() == ' ' || line.front() == '\t')) line.remove_prefix(1);
        if (line.substr(0, kKey.size()) != kKey) continue;
        line.remove_prefix(kKey.size());
        if (line.size() >= 2 && line.front() == '"') {
            const std::size_t close = line.find('"', 1);
            if (close == std::string_view::npos) continue;
            line = line.substr(1, close - 1);
        }
        fs::path value;
        if (line == "$HOME" || line.substr(0, 6) == "$HOME/")
            value = home / std::string(line.substr(line.size() > 6 ? 6 : line.size()));
        else
            value = fs::path(std::string(line));
        if (value.is_absolute()) found = value.lexically_normal();  // the last assignment wins, as in a shell
    }
    return found;
}

}  // namespace

bool runningFromSourceTree() {
    const fs::path exe = executable();
    if (exe.empty()) return false;
    std::error_code ec;
    const fs::path buildTree = fs::weakly_canonical(DEIXIS_BUILD_BINARY_DIR, ec);
    if (ec || !inside(exe, buildTree)) return false;
    return holdsData(DEIXIS_BUILD_SOURCE_DIR);
}

std::string dataDir() {
    std::error_code ec;
    if (const char* set = std::getenv("DEIXIS_DATA_DIR"); set && *set)
        return fs::absolute(fs::path(set), ec).lexically_normal().string();
    if (runningFromSourceTree()) return fs::path(DEIXIS_BUILD_SOURCE_DIR).lexically_normal().string();
    const fs::path exe = executable();
    const fs::path base = exe.empty() ? fs::current_path(ec) : exe.parent_path();
    return (base / DEIXIS_INSTALL_DATA_FROM_BINARY).lexically_normal().string();
}

std::string userDataDir() {
    const fs::path base = absoluteEnv("XDG_DATA_HOME").value_or(homeDir() / ".local" / "share");
    return (base / "deixis").string();
}

std::string picturesDir() {
    if (std::optional<fs::path> set = absoluteEnv("XDG_PICTURES_DIR")) return (*set / "deixis").string();
    const fs::path home = homeDir();
    return (userDirsPictures(home).value_or(home / "Pictures") / "deixis").string();
}

std::string ownOutputPath(OwnOutput kind, std::string_view name) {
    if (runningFromSourceTree()) return "out/" + std::string(name);
    return (fs::path(kind == OwnOutput::Picture ? picturesDir() : userDataDir()) / std::string(name)).string();
}

const char* commandName() { return runningFromSourceTree() ? "./deixis" : "deixis"; }

}  // namespace deixis::game
