// Tiled maps as hostile files: numbers beyond range, a byte-order mark, devices and FIFOs named as files, brain paths.
#include <catch2/catch.hpp>

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "files/files.hpp"
#include "level/brain_files.hpp"
#include "tiled_fixture.hpp"

using namespace deixis::game;
using namespace deixis::game::testing;
using deixis::ai::Diagnostic;
namespace fs = std::filesystem;

namespace {

const std::vector<std::string> kRoom = {"######", "#@.$g#", "#..kX#", "######"};

/// The room as the JSON the writer makes (one value per line), beside the shipped tileset.
std::string roomTmj() {
    std::string lvl = "seed = 9\nmap:\n";
    for (const std::string& r : kRoom) lvl += r + "\n";
    return writeTmj(levelFrom(lvl, "room.lvl"), "../../assets/tiled/deixis.tsx");
}

/// The same map on one line, as other tools write it.
std::string roomTmjOneLine() { return nlohmann::json::parse(roomTmj()).dump(); }

const std::string kBom = "\xEF\xBB\xBF";

/// A scratch directory of this test process (CTest runs test cases in parallel).
fs::path scratch() {
    const fs::path dir = fs::path(DEIXIS_BINARY_DIR) / "test-tmp" / ("tiled-hostile-" + std::to_string(getpid()));
    fs::create_directories(dir);
    return dir;
}

}  // namespace

TEST_CASE("a JSON number beyond a double is an error at the number, not an abort", "[tiled][json][errors]") {
    // nlohmann reports these as out_of_range, not parse_error: once an uncaught exception (the lost fuzz run's crash).
    for (const std::string number : {"1e400", "-1e400", "123456789e999"}) {
        INFO(number);
        const std::string t = replaceFirst(roomTmj(), "\"height\": 4", "\"height\": " + number);
        const Diagnostic d = onlyErrorOf(t, "huge.tmj");
        CHECK(positionOf(d) == positionOf(t, number));
        CHECK(d.message == "JSON number out of range: " + number + " is beyond a double");
    }
    // In an array and in a property, the same.
    std::string t = replaceFirst(roomTmj(), "    2,\n", "    2e999,\n");
    CHECK(positionOf(onlyErrorOf(t, "data.tmj")) == positionOf(t, "2e999"));
    t = replaceFirst(roomTmj(), "\"value\": 9", "\"value\": 9e99999");
    CHECK(onlyErrorOf(t, "prop.tmj").message == "JSON number out of range: 9e99999 is beyond a double");
    // The shipped regression input holds one in an object's x.
    const std::string regression = readSource("tests/fuzz/regressions/level_tmj/number_overflow.tmj");
    CHECK(positionOf(onlyErrorOf(regression, "number_overflow.tmj")) == positionOf(regression, "1e400"));
}

TEST_CASE("an integer beyond 64 bits, or one that would wrap, is not a size", "[tiled][json][errors]") {
    // 2^64 - 1 is an unsigned integer to nlohmann: read as a signed one it was -1, and passed as a width.
    for (const std::string number : {"18446744073709551615", "9223372036854775808", "2147483648", "-2147483649"}) {
        INFO(number);
        const std::string room = roomTmj();
        const std::size_t at = room.rfind("\"width\": 6");  // the map's (its last key), not a layer's
        REQUIRE(at != std::string::npos);
        const std::string t = room.substr(0, at) + "\"width\": " + number + room.substr(at + 11);
        const Diagnostic d = onlyErrorOf(t, "wide.tmj");
        CHECK(positionOf(d) == positionOf(t, number));
        CHECK(d.message == "width: expected an integer for \"width\"");
    }
}

TEST_CASE("a UTF-8 byte-order mark is not a column: Tiled errors stay where they were", "[tiled][errors][text]") {
    // One-line JSON: an error by its JSON path on line 1, and a syntax error on line 1.
    const std::string hex = replaceFirst(roomTmjOneLine(), "\"orthogonal\"", "\"hexagonal\"");
    const Diagnostic plain = onlyErrorOf(hex, "hex.tmj"), marked = onlyErrorOf(kBom + hex, "hex.tmj");
    CHECK(positionOf(plain) == positionOf(hex, "\"hexagonal\""));
    CHECK(positionOf(marked) == positionOf(plain));
    CHECK(marked.message == plain.message);
    const std::string broken = replaceFirst(roomTmjOneLine(), ",\"infinite\"", " \"infinite\"");
    CHECK(positionOf(onlyErrorOf(kBom + broken, "syntax.tmj")) == positionOf(onlyErrorOf(broken, "syntax.tmj")));
    CHECK(onlyErrorOf(kBom + broken, "syntax.tmj").line == 1);
    // A JSON path below line 1 (found by walking the text, which starts with the mark).
    const std::string multi = replaceFirst(roomTmj(), "\"orthogonal\"", "\"hexagonal\"");
    CHECK(positionOf(onlyErrorOf(kBom + multi, "hex2.tmj")) == positionOf(multi, "\"hexagonal\""));
    // TMX: an attribute on line 1 (no XML declaration) and an XML syntax error on line 1.
    std::string tmx = tmxMap({kRoom}, "", "", "orientation=\"isometric\"");
    tmx = tmx.substr(tmx.find("<map"));
    CHECK(positionOf(onlyErrorOf(kBom + tmx, "iso.tmx")) == positionOf(tmx, "isometric"));
    const std::string xml = "<map width=\"3\" <height>\n</map>\n";
    CHECK(positionOf(onlyErrorOf(kBom + xml, "bad.tmx")) == positionOf(onlyErrorOf(xml, "bad.tmx")));
}

TEST_CASE("devices and FIFOs are not files: refused at once, never read forever or waited on", "[files][tiled]") {
    std::string why;
    CHECK_FALSE(readFile("/dev/zero", &why));
    CHECK(why == "not a regular file (a device, FIFO or socket)");
    const fs::path fifo = scratch() / "fifo.tmx";
    fs::remove(fifo);
    REQUIRE(mkfifo(fifo.c_str(), 0600) == 0);
    why.clear();
    CHECK_FALSE(readFile(fifo.string(), &why));  // with no writer, a plain open would block here
    CHECK(why == "not a regular file (a device, FIFO or socket)");
    why.clear();
    CHECK_FALSE(readFile(scratch().string(), &why));
    CHECK(why == "is a directory");

    // Named by a map as its tileset: an error at the name.
    for (const std::string& source : {std::string("/dev/zero"), fifo.string()}) {
        const std::string t = tmxMap({kRoom}, "", "", "orientation=\"orthogonal\"",
                                     "<tileset firstgid=\"1\" source=\"" + source + "\"/>");
        const Diagnostic d = onlyErrorOf(t, "device.tmx");
        CHECK(d.message == "cannot read tileset '" + source + "' (not a regular file (a device, FIFO or socket))");
        CHECK(positionOf(d) == positionOf(t, source));
    }
    fs::remove_all(scratch());
}

TEST_CASE("a Tiled map's brain path leading outside is an error at its property value", "[tiled][paths]") {
    const std::string t = tmxMap({kRoom}, "  <property name=\"brain.ghost\" value=\"../../../../../../etc/passwd\"/>\n");
    const Level level = tiledLevel(t, "brainy.tmx");
    const BrainFiles files = loadBrainFiles(level);
    REQUIRE(files.diagnostics.size() == 1);
    CHECK(files.refused);
    const Diagnostic& d = files.diagnostics[0];
    CHECK(positionOf(d) == positionOf(t, "../../../../../../etc/passwd"));
    CHECK_THAT(d.message, Catch::StartsWith("brain.ghost: '../../../../../../etc/passwd' leads to '/etc/passwd'"));
}
