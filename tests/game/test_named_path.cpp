// resolveNamedPath: where a path named inside a file (a level's brains, a replay's level) may lead.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "files/named_path.hpp"
#include "level/brain_files.hpp"
#include "level/level.hpp"

namespace fs = std::filesystem;
using deixis::game::NamedPath;
using deixis::game::namedPathTextError;
using deixis::game::resolveNamedPath;

namespace {

/// A scratch tree: a fake project (assets/, levels/, a private file at its top) and a folder outside it.
struct Tree {
    fs::path base, project, outside;

    Tree() {
        base = fs::path(DEIXIS_BINARY_DIR) / "test-tmp" / ("named-path-" + std::to_string(getpid()));
        fs::remove_all(base);
        project = base / "project";
        outside = base / "outside";
        write(project / "assets/brains/a.pl");
        write(project / "levels/l.lvl");
        write(project / "levels/sub/s.pl");
        write(project / "secret.txt");
        write(project / "tests/t.lvl");
        write(outside / "o.pl");
        write(outside / "shared.lvl");
        fs::create_symlink("../../outside/o.pl", project / "levels/link.pl");
        fs::create_symlink("../assets", project / "levels/assets_link");
    }
    ~Tree() { fs::remove_all(base); }

    static void write(const fs::path& p) {
        fs::create_directories(p.parent_path());
        std::ofstream(p) << "x\n";
    }
    std::string level() const { return (project / "levels/l.lvl").string(); }
    NamedPath resolve(const char* named, const std::string& from) const {
        return resolveNamedPath(named, from, project.string());
    }
};

std::string real(const fs::path& p) { return fs::canonical(p).string(); }

}  // namespace

TEST_CASE("named paths: absolute paths, empty ones and control bytes are refused by their text", "[files][paths]") {
    CHECK_THAT(namedPathTextError("/etc/passwd"), Catch::Contains("'/etc/passwd' is an absolute path"));
    CHECK_THAT(namedPathTextError(""), Catch::Contains("empty"));
    CHECK_THAT(namedPathTextError("a\x01.pl"), Catch::Contains("control character"));
    CHECK(namedPathTextError("assets/brains/grunt.pl").empty());
    CHECK(namedPathTextError("../x.pl").empty());  // where `..` leads depends on the disk
    const Tree tree;
    const NamedPath r = tree.resolve("/etc/passwd", tree.level());
    CHECK_FALSE(r.ok());
    CHECK(r.path.empty());
}

TEST_CASE("named paths: relative paths inside the file's own tree resolve there", "[files][paths]") {
    const Tree tree;
    const NamedPath r = tree.resolve("sub/s.pl", tree.level());
    REQUIRE(r.ok());
    CHECK(real(r.path) == real(tree.project / "levels/sub/s.pl"));
    // A file outside the project may name its neighbours too (a level downloaded with its brains).
    const NamedPath o = tree.resolve("o.pl", (tree.outside / "shared.lvl").string());
    REQUIRE(o.ok());
    CHECK(real(o.path) == real(tree.outside / "o.pl"));
}

TEST_CASE("named paths: the project's assets/ and levels/ are reachable from anywhere", "[files][paths]") {
    const Tree tree;
    for (const std::string& from : {tree.level(), (tree.outside / "shared.lvl").string(), (tree.project / "tests/t.lvl").string()}) {
        INFO(from);
        const NamedPath r = tree.resolve("assets/brains/a.pl", from);
        REQUIRE(r.ok());
        CHECK(real(r.path) == real(tree.project / "assets/brains/a.pl"));
    }
    const NamedPath up = tree.resolve("../assets/brains/a.pl", tree.level());  // `..` that lands in assets/
    REQUIRE(up.ok());
    CHECK(real(up.path) == real(tree.project / "assets/brains/a.pl"));
    const NamedPath lvl = tree.resolve("levels/l.lvl", (tree.project / "tests/t.lvl").string());
    REQUIRE(lvl.ok());
    CHECK(real(lvl.path) == real(tree.project / "levels/l.lvl"));
}

TEST_CASE("named paths: a `..` that escapes is refused, existing target or not", "[files][paths]") {
    const Tree tree;
    const NamedPath secret = tree.resolve("../secret.txt", tree.level());  // in the project, not in assets/ or levels/
    CHECK_FALSE(secret.ok());
    CHECK_THAT(secret.error, Catch::Contains("'../secret.txt' leads to '") && Catch::Contains("secret.txt', outside"));
    CHECK_THAT(secret.error, Catch::Contains("the project's assets/ or levels/"));
    const NamedPath out = tree.resolve("../../outside/o.pl", tree.level());
    CHECK_FALSE(out.ok());
    const NamedPath none = tree.resolve("../../no/such.pl", tree.level());
    CHECK_FALSE(none.ok());
    CHECK_THAT(none.error, Catch::Contains("leads outside"));
    const NamedPath fromTests = tree.resolve("../secret.txt", (tree.project / "tests/t.lvl").string());
    CHECK_FALSE(fromTests.ok());
}

TEST_CASE("named paths: symbolic links are followed before the check", "[files][paths]") {
    const Tree tree;
    const NamedPath link = tree.resolve("link.pl", tree.level());  // levels/link.pl -> outside/o.pl
    CHECK_FALSE(link.ok());
    CHECK_THAT(link.error, Catch::Contains("through a symbolic link") && Catch::Contains("o.pl"));
    const NamedPath inside = tree.resolve("assets_link/brains/a.pl", tree.level());  // levels/assets_link -> assets
    REQUIRE(inside.ok());
    CHECK(real(inside.path) == real(tree.project / "assets/brains/a.pl"));
}

TEST_CASE("named paths: a missing file inside resolves, so reading it names the path", "[files][paths]") {
    const Tree tree;
    const NamedPath r = tree.resolve("missing.pl", tree.level());
    REQUIRE(r.ok());
    CHECK(fs::path(r.path).lexically_normal() == (tree.project / "levels/missing.pl").lexically_normal());
}

TEST_CASE("a level's brain path leading outside is an error at its brain.<kind> value", "[files][paths][level]") {
    const Tree tree;
    const std::string file = tree.level();
    const std::string text = "name = x\nbrain.ghost =  ../../outside/o.pl\nmap:\n###\n#@#\n###\n";
    const deixis::game::LevelParse p = deixis::game::parseLevel(text, file);
    REQUIRE(p.level.has_value());  // the text alone is fine: where it leads is a question for the disk
    const deixis::game::BrainFiles files = deixis::game::loadBrainFiles(*p.level);
    REQUIRE(files.diagnostics.size() == 1);
    const deixis::ai::Diagnostic& d = files.diagnostics[0];
    CHECK(d.file == file);
    CHECK(d.line == 2);
    CHECK(d.col == 16);
    CHECK_THAT(d.message, Catch::StartsWith("brain.ghost: '../../outside/o.pl' leads to '"));
    CHECK_THAT(deixis::ai::format(d), Catch::StartsWith(file + ":2:16: error: brain.ghost: "));
}

TEST_CASE("a level naming /etc/passwd as a brain is invalid, with the value's position", "[files][paths][level]") {
    const deixis::game::LevelParse p =
        deixis::game::parseLevel("name = x\nbrain.grunt = /etc/passwd\nmap:\n###\n#@#\n###\n", "bad.lvl");
    CHECK_FALSE(p.level.has_value());
    REQUIRE(p.diagnostics.size() == 1);
    CHECK(deixis::ai::format(p.diagnostics[0]) ==
          "bad.lvl:2:15: error: brain.grunt: '/etc/passwd' is an absolute path; name files by a path relative to this file");
}
