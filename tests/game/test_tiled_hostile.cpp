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

    // Named by a map beside it as its tileset: an error at the name, not a wait.
    const std::string t = tmxMap({kRoom}, "", "", "orientation=\"orthogonal\"", "<tileset firstgid=\"1\" source=\"fifo.tmx\"/>");
    const LevelParse p = parseLevelFile(t, (scratch() / "device.tmx").string());
    REQUIRE_FALSE(p.level.has_value());
    REQUIRE(p.diagnostics.size() == 1);
    CHECK(p.diagnostics[0].message == "cannot read tileset 'fifo.tmx' (not a regular file (a device, FIFO or socket))");
    CHECK(positionOf(p.diagnostics[0]) == positionOf(t, "fifo.tmx"));
    fs::remove_all(scratch());
}

TEST_CASE("a map's tileset and image paths stay inside: absolute or escaping paths are refused unread", "[tiled][paths]") {
    SECTION("tilesets") {
        for (const std::string source : {"/dev/zero", "/etc/passwd", "../../../../../../../../../../etc/passwd"}) {
            const std::string t = tmxMap({kRoom}, "", "", "orientation=\"orthogonal\"", "<tileset firstgid=\"1\" source=\"" + source + "\"/>");
            const Diagnostic d = onlyErrorOf(t, "outside.tmx");
            CHECK_THAT(d.message, Catch::StartsWith("tileset '" + source + "' "));
            CHECK_THAT(d.message, Catch::Contains("absolute path") || Catch::Contains("leads to '/etc/passwd', outside"));
            CHECK(positionOf(d) == positionOf(t, source));
        }
    }
    SECTION("an embedded tileset's image") {
        const std::string source = "../../../../../../../../../../etc/passwd";
        const std::string t = tmxMap({kRoom}, "", "", "orientation=\"orthogonal\"",
                                     "<tileset firstgid=\"1\" name=\"own\" tilewidth=\"32\" tileheight=\"32\" tilecount=\"1\" columns=\"1\">"
                                     "<image source=\"" + source + "\" width=\"32\" height=\"32\"/></tileset>");
        const LevelParse p = parseLevelFile(t, fixturePath("outside_image.tmx"));
        bool refused = false;
        for (const Diagnostic& d : p.diagnostics)
            refused = refused || (d.message.starts_with("tileset image '" + source + "' leads to '/etc/passwd', outside") &&
                                  positionOf(d) == positionOf(t, source));
        CHECK(refused);
    }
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

namespace {

/// `text` as a Windows editor saves it: CR LF line ends.
std::string crlf(const std::string& text) {
    std::string out;
    for (char c : text) {
        if (c == '\n') out += '\r';
        out += c;
    }
    return out;
}

}  // namespace

TEST_CASE("CR LF line ends move no diagnostic: CSV cells, XML errors at a line end, strings past a line end", "[tiled][errors][text]") {
    // A fifth hero and a bad CSV cell rows into the data: pugixml hands the CSV over with CR LF made
    // LF, so offsets inside it used to drift one column per row.
    const std::vector<std::string> room = {"######", "#@@@.#", "#....#", "#....#", "#.@@X#", "######"};
    const std::string heroes = tmxMap({room});
    const Diagnostic lf = onlyErrorOf(heroes, "heroes.tmx");
    CHECK(lf.message.starts_with("fifth hero at tile 3,4"));
    CHECK(positionOf(onlyErrorOf(crlf(heroes), "heroes.tmx")) == positionOf(lf));
    const std::string bad = replaceFirst(tmxMap({room}), ",4,", ",4x,");  // the exit's gid
    CHECK(positionOf(onlyErrorOf(bad, "csv.tmx")) == positionOf(bad, "4x"));
    CHECK(positionOf(onlyErrorOf(crlf(bad), "csv.tmx")) == positionOf(bad, "4x"));
    CHECK(onlyErrorOf(bad, "csv.tmx").message == "tile layer 'layer1': bad CSV tile data at tile 4,4 (expected comma-separated tile numbers)");

    // XML that breaks at the end of a line: the same column whichever line end follows.
    const std::string xml = "<map width=\"3\">\n <layer\n</map>\n";
    CHECK(positionOf(onlyErrorOf(crlf(xml), "eol.tmx")) == positionOf(onlyErrorOf(xml, "eol.tmx")));

    // A JSON string left open at a line end: one message for LF and CR LF, no line quoted.
    const std::string open = replaceFirst(roomTmj(), "\"orthogonal\"", "\"orthogonal");
    const Diagnostic s = onlyErrorOf(open, "open.tmj");
    CHECK(s.message == "JSON syntax error: a string runs past the end of its line (close it with \" on the line it starts)");
    CHECK(positionOf(onlyErrorOf(crlf(open), "open.tmj")) == positionOf(s));
    CHECK(onlyErrorOf(crlf(open), "open.tmj").message == s.message);
    // Nor does a byte-order mark show in the excerpt of a bad first token.
    CHECK(onlyErrorOf(kBom + "x", "x.tmj").message == onlyErrorOf("x", "x.tmj").message);
}

TEST_CASE("group layers nest 64 deep at most: deeper is an error, not a stack overflow", "[tiled][errors]") {
    auto nested = [](int depth) {
        std::string groups;
        for (int i = 0; i < depth; ++i) groups += "<group name=\"g" + std::to_string(i) + "\">";
        for (int i = 0; i < depth; ++i) groups += "</group>";
        return tmxMap({kRoom}, "", groups + "\n");
    };
    CHECK(tiledLevel(nested(64), "ok.tmx").width == 6);
    const std::string deep = nested(65);
    const Diagnostic d = onlyErrorOf(deep, "deep.tmx");
    CHECK(d.message == "group layers nested deeper than 64");
    CHECK(positionOf(d) == positionOf(deep, "group name=\"g64\""));
    // 20,000 deep (a file that crashed the reader): still one error.
    CHECK(onlyErrorOf(nested(20000), "deeper.tmx").message == "group layers nested deeper than 64");

    std::string groups;
    for (int i = 0; i < 20000; ++i) groups += "{\"type\": \"group\", \"layers\": [";
    for (int i = 0; i < 20000; ++i) groups += "]}";
    const std::string json = replaceFirst(roomTmj(), "\"layers\": [\n", "\"layers\": [\n" + groups + ",\n");
    const Diagnostic jd = onlyErrorOf(json, "deep.tmj");
    CHECK_THAT(jd.message, Catch::StartsWith("layers[0].layers[0].") && Catch::EndsWith(".layers[0]: group layers nested deeper than 64"));
}

TEST_CASE("a name that is not UTF-8 cannot go into a Tiled map: said, not an abort, and tabs and CRs survive", "[tiled][write]") {
    Level level = levelFrom("map:\n####\n#@X#\n####\n", "latin1.lvl");
    level.name = "caf\xe9";
    CHECK(tiledMapLosses(level, LevelFormat::Tmj) == std::vector<std::string>{"name 'caf\xe9' is not UTF-8 text (a Tiled map is UTF-8)"});
    CHECK(tiledMapLosses(level, LevelFormat::Tmx).size() == 1);
    CHECK_NOTHROW(writeTmj(level, "deixis.tsx"));  // nlohmann's dump threw type_error 316: an abort in `level convert`
    level.name = "tab\there\r\nand a bell \x07";
    CHECK(tiledMapLosses(level, LevelFormat::Tmj).empty());
    CHECK(tiledMapLosses(level, LevelFormat::Tmx) ==
          std::vector<std::string>{"name 'tab\there\r\nand a bell \x07' holds a control character, which XML cannot carry"});
    level.name = "tab\there\r\nand no bell";
    CHECK(tiledMapLosses(level, LevelFormat::Tmx).empty());
    for (const bool json : {false, true}) {
        const std::string text = json ? writeTmj(level, "../../assets/tiled/deixis.tsx") : writeTmx(level, "../../assets/tiled/deixis.tsx");
        CHECK(tiledLevel(text, json ? "back.tmj" : "back.tmx").name == level.name);
    }
}
