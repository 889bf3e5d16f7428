// Where the game finds its data and writes its own files (game/files/include/files/dirs.hpp), seen from the build tree.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>

#include "files/dirs.hpp"
#include "files/files.hpp"
#include "level/brain_files.hpp"

namespace fs = std::filesystem;
using deixis::game::OwnOutput;

namespace {

/// Sets (or unsets, with nullopt) an environment variable for one scope, then puts back what was there.
class EnvGuard {
public:
    EnvGuard(const char* name, std::optional<std::string> value) : name_(name) {
        if (const char* old = std::getenv(name)) old_ = old;
        if (value)
            ::setenv(name, value->c_str(), 1);
        else
            ::unsetenv(name);
    }
    ~EnvGuard() {
        if (old_)
            ::setenv(name_, old_->c_str(), 1);
        else
            ::unsetenv(name_);
    }
    EnvGuard(const EnvGuard&) = delete;
    EnvGuard& operator=(const EnvGuard&) = delete;

private:
    const char* name_;
    std::optional<std::string> old_;
};

/// A scratch directory of this test process, removed at the end.
struct Scratch {
    fs::path dir = fs::path(DEIXIS_BINARY_DIR) / "test-tmp" / ("dirs-" + std::to_string(::getpid()));
    Scratch() {
        fs::remove_all(dir);
        fs::create_directories(dir);
    }
    ~Scratch() { fs::remove_all(dir); }
};

bool sameFile(const std::string& a, const std::string& b) {
    std::error_code ec;
    return fs::equivalent(a, b, ec);
}

}  // namespace

TEST_CASE("run from the build tree, the data is the source tree's and own files go to out/", "[dirs]") {
    EnvGuard data("DEIXIS_DATA_DIR", std::nullopt);
    CHECK(deixis::game::runningFromSourceTree());
    CHECK(sameFile(deixis::game::dataDir(), DEIXIS_SOURCE_DIR));
    CHECK(sameFile(deixis::game::repoRoot(), DEIXIS_SOURCE_DIR));  // what brains and named paths resolve against
    CHECK(deixis::game::ownOutputPath(OwnOutput::Picture, "last.png") == "out/last.png");
    CHECK(deixis::game::ownOutputPath(OwnOutput::Data, "last.replay") == "out/last.replay");
    CHECK(std::string(deixis::game::commandName()) == "./deixis");
    // A shipped level named relative to the data directory is found from any working directory.
    const fs::path here = fs::current_path();
    Scratch scratch;
    fs::current_path(scratch.dir);
    const std::string found = deixis::game::locate("levels/tutorial.lvl");
    fs::current_path(here);
    CHECK(sameFile(found, fs::path(DEIXIS_SOURCE_DIR) / "levels/tutorial.lvl"));
}

TEST_CASE("DEIXIS_DATA_DIR wins over the source tree, and the working directory wins over both", "[dirs]") {
    Scratch scratch;
    const fs::path data = scratch.dir / "data";
    fs::create_directories(data / "levels");
    fs::create_directories(data / "assets" / "brains");
    REQUIRE(deixis::game::writeFile((data / "levels/only_here.lvl").string(), "x"));
    REQUIRE(deixis::game::writeFile((data / "levels/tutorial.lvl").string(), "x"));
    EnvGuard env("DEIXIS_DATA_DIR", data.string());
    CHECK(deixis::game::dataDir() == data.string());
    CHECK(deixis::game::defaultBrainPath(deixis::game::MonsterKind::Grunt) == (data / "assets/brains/grunt.pl").string());
    const fs::path here = fs::current_path();
    fs::current_path(scratch.dir);
    const std::string onlyHere = deixis::game::locate("levels/only_here.lvl");
    const std::string tutorial = deixis::game::locate("levels/tutorial.lvl");
    REQUIRE(deixis::game::writeFile((scratch.dir / "levels/tutorial.lvl").string(), "cwd"));
    const std::string inCwd = deixis::game::locate("levels/tutorial.lvl");
    fs::current_path(here);
    CHECK(onlyHere == (data / "levels/only_here.lvl").string());
    CHECK(tutorial == (data / "levels/tutorial.lvl").string());  // not the source tree's
    CHECK(inCwd == "levels/tutorial.lvl");                        // as given: the working directory's
    SECTION("a relative DEIXIS_DATA_DIR is taken from the working directory, made absolute") {
        fs::current_path(scratch.dir);
        EnvGuard relative("DEIXIS_DATA_DIR", "data");
        const std::string dir = deixis::game::dataDir();
        fs::current_path(here);
        CHECK(fs::path(dir).is_absolute());
        CHECK(sameFile(dir, data.string()));
    }
}

TEST_CASE("the user's data directory follows XDG_DATA_HOME, ignoring a relative one", "[dirs]") {
    EnvGuard home("HOME", "/home/player");
    {
        EnvGuard xdg("XDG_DATA_HOME", "/srv/data");
        CHECK(deixis::game::userDataDir() == "/srv/data/deixis");
    }
    {
        EnvGuard xdg("XDG_DATA_HOME", "relative/data");
        CHECK(deixis::game::userDataDir() == "/home/player/.local/share/deixis");
    }
    {
        EnvGuard xdg("XDG_DATA_HOME", std::nullopt);
        CHECK(deixis::game::userDataDir() == "/home/player/.local/share/deixis");
    }
}

TEST_CASE("screenshots go to XDG_PICTURES_DIR, else user-dirs.dirs, else ~/Pictures", "[dirs]") {
    Scratch scratch;
    const fs::path home = scratch.dir / "home";
    EnvGuard homeEnv("HOME", home.string());
    EnvGuard config("XDG_CONFIG_HOME", std::nullopt);
    {
        EnvGuard pictures("XDG_PICTURES_DIR", "/media/shots");
        CHECK(deixis::game::picturesDir() == "/media/shots/deixis");
    }
    EnvGuard pictures("XDG_PICTURES_DIR", std::nullopt);
    CHECK(deixis::game::picturesDir() == (home / "Pictures/deixis").string());  // no user-dirs.dirs

    const std::string dirs = (home / ".config/user-dirs.dirs").string();
    REQUIRE(deixis::game::writeFile(dirs,
                                    "# This file is written by xdg-user-dirs-update\n"
                                    "XDG_DESKTOP_DIR=\"$HOME/Schreibtisch\"\n"
                                    "XDG_PICTURES_DIR=\"$HOME/Bilder\"\n"));
    CHECK(deixis::game::picturesDir() == (home / "Bilder/deixis").string());
    REQUIRE(deixis::game::writeFile(dirs, "XDG_PICTURES_DIR=\"/data/photos\"\n"));
    CHECK(deixis::game::picturesDir() == "/data/photos/deixis");
    REQUIRE(deixis::game::writeFile(dirs, "XDG_PICTURES_DIR=\"photos\"\n"));  // not absolute: ignored
    CHECK(deixis::game::picturesDir() == (home / "Pictures/deixis").string());

    // XDG_CONFIG_HOME moves the file; the variable wins over it.
    const fs::path elsewhere = scratch.dir / "config";
    REQUIRE(deixis::game::writeFile((elsewhere / "user-dirs.dirs").string(), "XDG_PICTURES_DIR=\"$HOME/Fotos\"\n"));
    EnvGuard moved("XDG_CONFIG_HOME", elsewhere.string());
    CHECK(deixis::game::picturesDir() == (home / "Fotos/deixis").string());
    EnvGuard set("XDG_PICTURES_DIR", "/media/shots");
    CHECK(deixis::game::picturesDir() == "/media/shots/deixis");
}
