// Tiled map readers: TMX and JSON give the .lvl's level; layers, objects, encodings; every error kind at its exact place.
#include <catch2/catch.hpp>

#include <functional>
#include <nlohmann/json.hpp>
#include <zlib.h>
#include <zstd.h>

#include "level/tiled_map.hpp"
#include "tiled_fixture.hpp"

using namespace deixis::game;
using namespace deixis::game::testing;
using deixis::ai::Diagnostic;

namespace {

const std::vector<std::string> kRoom = {"######", "#@.$g#", "#..kX#", "######"};

std::string roomLvl() {
    std::string text = "seed = 9\nmap:\n";
    for (const std::string& r : kRoom) text += r + "\n";
    return text;
}

/// Little-endian gids of ASCII rows, as Tiled's base64 data holds them before compression.
std::string rawGids(const std::vector<std::string>& rows) {
    std::string out;
    for (const std::string& r : rows)
        for (char c : r) {
            const std::uint32_t g = c == ' ' ? 0u : gidOfSymbol(c);
            for (int k = 0; k < 4; ++k) out.push_back(static_cast<char>((g >> (8 * k)) & 0xFFu));
        }
    return out;
}

std::string deflate(const std::string& in, bool gzip) {
    z_stream s{};
    REQUIRE(deflateInit2(&s, 9, Z_DEFLATED, gzip ? 31 : 15, 8, Z_DEFAULT_STRATEGY) == Z_OK);
    std::string out(deflateBound(&s, static_cast<uLong>(in.size())) + 32, '\0');
    s.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(in.data()));
    s.avail_in = static_cast<uInt>(in.size());
    s.next_out = reinterpret_cast<Bytef*>(out.data());
    s.avail_out = static_cast<uInt>(out.size());
    REQUIRE(::deflate(&s, Z_FINISH) == Z_STREAM_END);
    out.resize(out.size() - s.avail_out);
    deflateEnd(&s);
    return out;
}

std::string zstd(const std::string& in) {
    std::string out(ZSTD_compressBound(in.size()), '\0');
    const std::size_t n = ZSTD_compress(out.data(), out.size(), in.data(), in.size(), 3);
    REQUIRE_FALSE(ZSTD_isError(n));
    out.resize(n);
    return out;
}

/// The room as a TMX map whose one layer is `data` (a complete <data> element).
std::string roomWithData(const std::string& data) {
    std::string t = tmxMap({kRoom}, "  <property name=\"seed\" type=\"int\" value=\"9\"/>\n");
    const std::size_t a = t.find("  <data"), b = t.find("</data>") + 7;
    return t.substr(0, a) + data + t.substr(b);
}

/// An object layer holding `objects` (XML lines).
std::string objectLayer(const std::string& objects) { return " <objectgroup id=\"9\" name=\"objects\">\n" + objects + " </objectgroup>\n"; }

}  // namespace

TEST_CASE("a TMX map reads to exactly the level of the same .lvl map", "[tiled]") {
    const Level lvl = levelFrom(roomLvl(), "room.lvl");
    const Level tmx = tiledLevel(tmxMap({kRoom}, "  <property name=\"seed\" type=\"int\" value=\"9\"/>\n"), "room.tmx");
    CHECK(playable(tmx) == playable(lvl));
    CHECK(tmx.file == fixturePath("room.tmx"));
    // The shipped tileset and its image are what a live reload must watch besides the map.
    REQUIRE(tmx.dependencies.size() == 2);
    CHECK(tmx.dependencies[0].ends_with("assets/tiled/deixis.tsx"));
    CHECK(tmx.dependencies[1].ends_with("assets/tiled/deixis.png"));
}

TEST_CASE("several tile layers stack: upper terrain paints over lower, things stand on floor", "[tiled]") {
    const std::vector<std::string> ground = {"......", "......", "......", "......"};
    const std::vector<std::string> walls = {"######", "#    #", "#   X#", "######"};
    const std::vector<std::string> things = {"      ", " @ $g ", "   k  ", "      "};
    const Level l = tiledLevel(tmxMap({ground, walls, things}, "  <property name=\"seed\" type=\"int\" value=\"9\"/>\n"), "layers.tmx");
    CHECK(playable(l) == playable(levelFrom(roomLvl(), "room.lvl")));
}

TEST_CASE("tile data in CSV, XML tiles and base64 (plain, zlib, gzip, zstd) reads the same", "[tiled]") {
    const Level expected = playable(levelFrom(roomLvl(), "room.lvl"));
    const std::string raw = rawGids(kRoom);
    std::string xmlTiles = "  <data>\n";
    for (const std::string& r : kRoom)
        for (char c : r) xmlTiles += "   <tile gid=\"" + std::to_string(gidOfSymbol(c)) + "\"/>\n";
    xmlTiles += "  </data>";
    const std::vector<std::pair<const char*, std::string>> forms = {
        {"xml", xmlTiles},
        {"base64", "<data encoding=\"base64\">\n   " + tiled::base64Encode(raw) + "\n  </data>"},
        {"zlib", "<data encoding=\"base64\" compression=\"zlib\">\n   " + tiled::base64Encode(deflate(raw, false)) + "\n  </data>"},
        {"gzip", "<data encoding=\"base64\" compression=\"gzip\">" + tiled::base64Encode(deflate(raw, true)) + "</data>"},
        {"zstd", "<data encoding=\"base64\" compression=\"zstd\">" + tiled::base64Encode(zstd(raw)) + "</data>"},
    };
    for (const auto& [name, data] : forms) {
        INFO(name);
        CHECK(playable(tiledLevel(roomWithData(data), "encoded.tmx")) == expected);
    }
}

TEST_CASE("flip and rotation bits of gids are cleared", "[tiled]") {
    std::string t = tmxMap({kRoom}, "  <property name=\"seed\" type=\"int\" value=\"9\"/>\n");
    // The hero (gid 5) flipped horizontally, vertically and diagonally, and the grunt (gid 12) rotated.
    t = replaceFirst(t, ",5,", std::string(",") + std::to_string(5u | 0xE0000000u) + ",");
    t = replaceFirst(t, ",12,", std::string(",") + std::to_string(12u | 0x10000000u) + ",");
    CHECK(playable(tiledLevel(t, "flipped.tmx")) == playable(levelFrom(roomLvl(), "room.lvl")));
}

TEST_CASE("objects place things by tile, point and rectangle, snapped to the tile under their centre", "[tiled]") {
    const std::vector<std::string> terrain = {"######", "#....#", "#...X#", "######"};
    // Tile objects are anchored bottom-left: gid 12 (grunt) at x=128, y=64 covers tile 4,1.
    const std::string objects = objectLayer(
        "  <object id=\"1\" gid=\"12\" x=\"128\" y=\"64\" width=\"32\" height=\"32\"/>\n"
        "  <object id=\"2\" type=\"hero\" x=\"40\" y=\"50\"><point/></object>\n"
        "  <object id=\"3\" class=\"treasure\" x=\"96\" y=\"32\" width=\"32\" height=\"32\"/>\n"
        "  <object id=\"4\" type=\"key\" x=\"100.5\" y=\"70\"><point/></object>\n");
    const Level l = tiledLevel(tmxMap({terrain}, "  <property name=\"seed\" type=\"int\" value=\"9\"/>\n", objects), "objects.tmx");
    // Same placements, in the same (north to south, west to east) order as the .lvl, whatever the object order.
    CHECK(playable(l) == playable(levelFrom(roomLvl(), "room.lvl")));
}

TEST_CASE("generators take their own interval and cap from object or tile properties", "[tiled]") {
    const std::vector<std::string> terrain = {"######", "#@...#", "#...X#", "######"};
    // An embedded tileset whose generator tile carries a default cap; the object overrides interval.
    const std::string tileset =
        "<tileset firstgid=\"1\" name=\"own\" tilewidth=\"32\" tileheight=\"32\" tilecount=\"19\" columns=\"8\">\n"
        "  <image source=\"../../assets/tiled/deixis.png\" width=\"256\" height=\"96\"/>\n"
        "  <tile id=\"0\" type=\"floor\"/>\n  <tile id=\"1\" type=\"wall\"/>\n  <tile id=\"3\" type=\"exit\"/>\n"
        "  <tile id=\"4\" type=\"hero\"/>\n"
        "  <tile id=\"15\" class=\"generator.grunt\"><properties><property name=\"cap\" type=\"int\" value=\"3\"/></properties></tile>\n"
        " </tileset>";
    const std::string objects = objectLayer(
        "  <object id=\"1\" gid=\"16\" x=\"64\" y=\"96\" width=\"32\" height=\"32\">\n"
        "   <properties><property name=\"interval\" type=\"float\" value=\"0.25\"/></properties>\n  </object>\n"
        "  <object id=\"2\" gid=\"16\" x=\"96\" y=\"96\" width=\"32\" height=\"32\">\n"
        "   <properties><property name=\"cap\" type=\"int\" value=\"0\"/></properties>\n  </object>\n");
    const Level l = tiledLevel(tmxMap({terrain}, "", objects, "orientation=\"orthogonal\"", tileset), "generators.tmx");
    REQUIRE(l.placements.size() == 2);
    CHECK(l.placements[0].cell == Cell::Generator);
    CHECK(l.placements[0].generatorInterval == 0.25f);
    CHECK(l.placements[0].generatorCap == 3);
    CHECK_FALSE(l.placements[1].generatorInterval.has_value());
    CHECK(l.placements[1].generatorCap == 0);
    CHECK(l.dependencies.size() == 1);  // the embedded tileset's image
}

TEST_CASE("map properties set header keys, Tiled 1.8 `type` and 1.9 `class` both name classes", "[tiled]") {
    const std::string props =
        "  <property name=\"name\">Tiled &amp; Co # one</property>\n"
        "  <property name=\"seed\" type=\"int\" value=\"77\"/>\n"
        "  <property name=\"time_limit\" type=\"int\" value=\"90\"/>\n"
        "  <property name=\"monster_speed\" type=\"float\" value=\"2.2\"/>\n"
        "  <property name=\"wm_slots\" type=\"int\" value=\"12\"/>\n"
        "  <property name=\"brain.grunt\" type=\"file\" value=\"../../assets/brains/grunt.pl\"/>\n";
    const Level l = tiledLevel(tmxMap({kRoom}, props), "props.tmx");
    CHECK(l.name == "Tiled & Co # one");
    CHECK(l.params.seed == 77u);
    CHECK(l.params.timeLimit == 90.0f);
    CHECK(l.params.monsterSpeed == 2.2f);  // the same float as the .lvl text "2.2"
    CHECK(l.params.wmSlots == 12);
    CHECK(l.brains[0] == "../../assets/brains/grunt.pl");
}

TEST_CASE("a seed beyond Tiled's 32-bit ints is a string property", "[tiled]") {
    const Level l = tiledLevel(tmxMap({kRoom}, "  <property name=\"seed\" value=\"18446744073709551615\"/>\n"), "seed.tmx");
    CHECK(l.params.seed == 18446744073709551615ull);
}

// --- errors, each at its exact line:col -----------------------------------------------------------

TEST_CASE("TMX errors: orientation, infinite, missing tileset, missing image", "[tiled][errors]") {
    std::string t = tmxMap({kRoom}, "", "", "orientation=\"isometric\"");
    Diagnostic d = onlyErrorOf(t, "iso.tmx");
    CHECK(positionOf(d) == positionOf(t, "isometric"));
    CHECK(d.message == "orientation 'isometric' is not supported: Deixis maps are orthogonal (Map > Map Properties > Orientation)");

    t = tmxMap({kRoom});
    t = replaceFirst(t, "infinite=\"0\"", "infinite=\"1\"");
    d = onlyErrorOf(t, "inf.tmx");
    CHECK(positionOf(d) == positionOf(t, "1\">\n"));
    CHECK(d.message.starts_with("infinite maps are not supported"));

    t = tmxMap({kRoom}, "", "", "orientation=\"orthogonal\"", "<tileset firstgid=\"1\" source=\"missing.tsx\"/>");
    d = onlyErrorOf(t, "notsx.tmx");
    CHECK(d.file == fixturePath("notsx.tmx"));
    CHECK(positionOf(d) == positionOf(t, "missing.tsx"));
    CHECK(d.message == "cannot read tileset 'missing.tsx' (no such file)");

    t = tmxMap({kRoom}, "", "", "orientation=\"orthogonal\"",
               "<tileset firstgid=\"1\" name=\"x\" tilewidth=\"32\" tileheight=\"32\" tilecount=\"19\" columns=\"8\">\n"
               "  <image source=\"nothere.png\" width=\"256\" height=\"96\"/>\n  <tile id=\"1\" type=\"wall\"/>\n </tileset>");
    d = errorsOf(t, "noimage.tmx").front();
    CHECK(positionOf(d) == positionOf(t, "nothere.png"));
    CHECK(d.message == "cannot read tileset image 'nothere.png' (no such file)");
}

TEST_CASE("TMX errors: five heroes, a thing on a wall, two things on a tile, no hero", "[tiled][errors]") {
    std::string t = tmxMap({{"########", "#@@@@@g#", "#....kX#", "########"}});
    Diagnostic d = onlyErrorOf(t, "heroes.tmx");
    CHECK(positionOf(d) == positionOf(t, "5,12"));  // the fifth hero's gid in the CSV
    CHECK(d.message == "fifth hero at tile 5,1 (the first is at tile 1,1; at most 4: one per player)");
    // Four are the players' starts, in reading order.
    const Level four = tiledLevel(tmxMap({{"#######", "#@.@.g#", "#@..@X#", "#######"}}), "four.tmx");
    CHECK(four.heroX == 1);
    CHECK(four.heroY == 2);
    CHECK(four.moreHeroStarts == std::vector<std::array<int, 2>>{{3, 2}, {1, 1}, {4, 1}});

    t = tmxMap({{"######", "#@#..#", "#...X#", "######"}, {"      ", "  $   ", "      ", "      "}});
    d = onlyErrorOf(t, "onwall.tmx");
    CHECK(d.message == "a treasure on a wall at tile 2,1 (things stand on floor)");
    CHECK(positionOf(d) == positionOf(t, "7", t.find("name=\"layer2\"")));

    t = tmxMap({kRoom, {"      ", "    k ", "      ", "      "}});
    d = onlyErrorOf(t, "twothings.tmx");
    CHECK(d.message == "two things on tile 4,1: key and grunt (one per tile)");

    t = tmxMap({{"######", "#..$g#", "#..kX#", "######"}});
    d = onlyErrorOf(t, "nohero.tmx");
    CHECK(positionOf(d) == positionOf(t, "map version"));
    CHECK(d.message == "no hero: paint one 'hero' tile or place one 'hero' object");
}

TEST_CASE("TMX errors: unknown classes, tiles without a class, gids in no tileset", "[tiled][errors]") {
    std::string t = tmxMap({kRoom}, "", objectLayer("  <object id=\"7\" type=\"gruntt\" x=\"70\" y=\"40\"><point/></object>\n"));
    Diagnostic d = onlyErrorOf(t, "class.tmx");
    CHECK(positionOf(d) == positionOf(t, "gruntt"));
    CHECK(d.message == "unknown class 'gruntt' of object 7 (did you mean grunt?)");
    // The right case is suggested; a class nothing like a name lists them all.
    t = tmxMap({kRoom}, "", objectLayer("  <object id=\"8\" type=\"Ghost\" x=\"70\" y=\"40\"><point/></object>\n"
                                        "  <object id=\"9\" type=\"dragon\" x=\"40\" y=\"40\"><point/></object>\n"));
    std::vector<Diagnostic> classes = errorsOf(t, "case.tmx");
    REQUIRE(classes.size() == 2);
    CHECK(classes[0].message == "unknown class 'Ghost' of object 8 (did you mean ghost? classes are lower case)");
    CHECK(classes[1].message.starts_with("unknown class 'dragon' of object 9 (expected one of: floor, wall, door, exit, hero,"));

    const std::string tileset =
        "<tileset firstgid=\"1\" name=\"own\" tilewidth=\"32\" tileheight=\"32\" tilecount=\"19\" columns=\"8\">\n"
        "  <image source=\"../../assets/tiled/deixis.png\" width=\"256\" height=\"96\"/>\n"
        "  <tile id=\"1\" type=\"walll\"/>\n  <tile id=\"4\" type=\"hero\"/>\n </tileset>";
    t = tmxMap({{"######", "#@...#", "######"}}, "", "", "orientation=\"orthogonal\"", tileset);
    const std::vector<Diagnostic> errors = errorsOf(t, "tileclass.tmx");
    REQUIRE(errors.size() == 2);
    CHECK(positionOf(errors[0]) == positionOf(t, "walll"));  // once, at the tileset, not at each wall cell
    CHECK(errors[0].message == "unknown class 'walll' of tile 1 (did you mean wall?)");
    CHECK(positionOf(errors[1]) == positionOf(t, "1,1,1,2"));  // the first floor cell (tile 0 has no class)
    CHECK(errors[1].message.starts_with("tile 0 of tileset 'own' has no class (tile number 1, first used in layer 'layer1' at "
                                        "tile 2,1; expected one of: floor, wall,"));

    t = tmxMap({kRoom});
    t = replaceFirst(t, ",12,", ",99,");
    d = onlyErrorOf(t, "gid.tmx");
    CHECK(positionOf(d) == positionOf(t, "99"));
    CHECK(d.message == "tile number 99 in layer 'layer1' at tile 4,1 is in no tileset of the map (its tilesets hold tile numbers 1..19)");
}

TEST_CASE("TMX errors: property types, unknown keys and properties, ranges", "[tiled][errors]") {
    std::string t = tmxMap({kRoom}, "  <property name=\"time_limit\" value=\"90\"/>\n  <property name=\"seed\" type=\"float\" value=\"1.5\"/>\n"
                                    "  <property name=\"speeed\" type=\"float\" value=\"1\"/>\n  <property name=\"wm_slots\" type=\"int\" value=\"99\"/>\n");
    std::vector<Diagnostic> errors = errorsOf(t, "types.tmx");
    REQUIRE(errors.size() == 4);
    CHECK(positionOf(errors[0]) == positionOf(t, "90\""));
    CHECK(errors[0].message == "map property 'time_limit' has type string; expected float (change its type in Map > Map Properties)");
    CHECK(positionOf(errors[1]) == positionOf(t, "1.5"));
    CHECK(errors[1].message == "map property 'seed' has type float; expected int (change its type in Map > Map Properties)");
    CHECK(positionOf(errors[2]) == positionOf(t, "speeed"));
    CHECK(errors[2].message.starts_with("map property: unknown key 'speeed'"));
    CHECK(positionOf(errors[3]) == positionOf(t, "99\""));
    CHECK(errors[3].message == "map property: wm_slots = 99 is out of range (expected 1..64)");

    t = tmxMap({kRoom}, "", objectLayer("  <object id=\"1\" type=\"generator.ghost\" x=\"40\" y=\"72\"><point/><properties>\n"
                                        "   <property name=\"cap\" type=\"float\" value=\"2.5\"/>\n"
                                        "   <property name=\"speed\" type=\"int\" value=\"2\"/>\n"
                                        "   <property name=\"interval\" type=\"float\" value=\"0.01\"/>\n  </properties></object>\n"));
    errors = errorsOf(t, "objprops.tmx");
    REQUIRE(errors.size() == 3);
    CHECK(positionOf(errors[0]) == positionOf(t, "2.5"));
    CHECK(errors[0].message == "property 'cap' of a generator.ghost has type float; expected int");
    CHECK(positionOf(errors[1]) == positionOf(t, "speed"));
    CHECK(errors[1].message == "unknown property 'speed' for a generator.ghost (expected interval or cap)");
    CHECK(positionOf(errors[2]) == positionOf(t, "0.01"));
    CHECK(errors[2].message == "interval = 0.01 is out of range (expected 0.05..3600)");
}

TEST_CASE("TMX errors: a misspelt key or property suggests the nearest name, long tokens are cut", "[tiled][errors]") {
    std::string t = tmxMap({kRoom}, "  <property name=\"time_limt\" type=\"float\" value=\"90\"/>\n",
                           objectLayer("  <object id=\"1\" type=\"generator.ghost\" x=\"40\" y=\"72\"><point/><properties>\n"
                                       "   <property name=\"intervall\" type=\"float\" value=\"2\"/>\n  </properties></object>\n"
                                       "  <object id=\"2\" type=\"" + std::string(200, 'q') + "\" x=\"70\" y=\"40\"><point/></object>\n"));
    const std::vector<Diagnostic> errors = errorsOf(t, "typos.tmx");
    REQUIRE(errors.size() == 3);
    CHECK(errors[0].message == "map property: unknown key 'time_limt' (did you mean time_limit?)");
    CHECK(errors[1].message == "unknown property 'intervall' for a generator.ghost (did you mean interval?)");
    CHECK(errors[2].message.starts_with("unknown class '" + std::string(40, 'q') + "...' of object 2 (expected one of:"));
}

TEST_CASE("TMX errors: XML syntax, bad CSV, corrupt compressed data, objects that place nothing", "[tiled][errors]") {
    std::string t = tmxMap({kRoom});
    t = replaceFirst(t, "</layer>", "</layr>");
    Diagnostic d = onlyErrorOf(t, "syntax.tmx");
    CHECK(d.message == "XML syntax error: Start-end tags mismatch");
    CHECK(d.line > 1);

    t = tmxMap({kRoom});
    t = replaceFirst(t, ",12,", ",1x2,");
    d = onlyErrorOf(t, "csv.tmx");
    CHECK(positionOf(d) == positionOf(t, "1x2"));
    CHECK(d.message == "tile layer 'layer1': bad CSV tile data at tile 4,1 (expected comma-separated tile numbers)");

    t = roomWithData("<data encoding=\"base64\" compression=\"zlib\">AAAAAAAAAAAA</data>");
    d = onlyErrorOf(t, "zlib.tmx");
    CHECK(positionOf(d) == positionOf(t, "data encoding"));
    CHECK(d.message == "tile layer 'layer1': corrupt zlib/gzip data");

    t = roomWithData("<data encoding=\"base64\">" + tiled::base64Encode(rawGids({"######"})) + "</data>");
    d = onlyErrorOf(t, "short.tmx");
    CHECK(d.message == "tile layer 'layer1': tile data holds 6 tiles, expected 24 (width x height)");

    t = tmxMap({kRoom}, "", objectLayer("  <object id=\"3\" type=\"grunt\" x=\"0\" y=\"0\"><polygon points=\"0,0 9,9\"/></object>\n"
                                        "  <object id=\"4\" type=\"grunt\" x=\"999\" y=\"40\"><point/></object>\n"
                                        "  <object id=\"5\" x=\"40\" y=\"40\"><point/></object>\n"));
    const std::vector<Diagnostic> errors = errorsOf(t, "shapes.tmx");
    REQUIRE(errors.size() == 3);
    CHECK(errors[0].message == "object 3 is a polygon object, which places nothing (use tile objects, points or rectangles)");
    CHECK(positionOf(errors[1]) == positionOf(t, "object id=\"4\""));
    CHECK(errors[1].message == "object 4 (grunt) at x 999, y 40 lies outside the map (6 x 4 tiles: x 0..192, y 0..128 pixels)");
    CHECK(errors[2].message.starts_with("object 5 has no class"));
}

TEST_CASE("warnings: no exit, or exits walled off", "[tiled][errors]") {
    const std::string walled = tmxMap({{"######", "#@.#X#", "######"}}, "  <property name=\"health_drain\" type=\"float\" value=\"0\"/>\n");
    CHECK(parseLevelFile(walled, fixturePath("walled.tmx")).diagnostics.empty());  // a design check, for `level check`
    const LevelParse p = parseLevelFile(walled, fixturePath("walled.tmx"), LevelChecks::Design);
    REQUIRE(p.level.has_value());
    REQUIRE(p.diagnostics.size() == 1);
    CHECK(p.diagnostics[0].severity == deixis::ai::Severity::Warning);
    CHECK(positionOf(p.diagnostics[0]) == positionOf(walled, "4,2,\n"));  // the exit's cell in the CSV
    CHECK(p.diagnostics[0].message == "exit at tile 4,1 cannot be reached: it is walled in (no path leads there, even through every door)");

    const LevelParse none = parseLevelFile(tmxMap({{"#####", "#@..#", "#####"}}), fixturePath("noexit.tmx"));
    REQUIRE(none.diagnostics.size() == 1);
    CHECK(none.diagnostics[0].message == "no exit tile in the map: the level can only end by death or time limit");
}

// --- JSON ------------------------------------------------------------------------------------------

namespace {

using Json = nlohmann::json;

/// The room as a JSON map (writeTmj), changed by `edit`, dumped with Tiled's one-value-per-line layout.
std::string roomJson(const std::function<void(Json&)>& edit) {
    Json j = Json::parse(writeTmj(levelFrom(roomLvl(), "room.lvl"), "../../assets/tiled/deixis.tsx"));
    edit(j);
    return j.dump(1);
}

}  // namespace

TEST_CASE("a JSON map reads to the level of the .lvl, with data arrays or base64 strings", "[tiled][json]") {
    const Level expected = playable(levelFrom(roomLvl(), "room.lvl"));
    CHECK(playable(tiledLevel(roomJson([](Json&) {}), "room.tmj")) == expected);
    const std::string zstdThings = roomJson([](Json& j) {
        Json& l = j["layers"][1];
        std::string raw;
        for (std::uint32_t g : l["data"].get<std::vector<std::uint32_t>>())
            for (int k = 0; k < 4; ++k) raw.push_back(static_cast<char>((g >> (8 * k)) & 0xFFu));
        l["data"] = tiled::base64Encode(zstd(raw));
        l["encoding"] = "base64";
        l["compression"] = "zstd";
        j["layers"][0]["class"] = "ignored";  // Tiled 1.9 layer classes mean nothing here
    });
    CHECK(playable(tiledLevel(zstdThings, "zstd.json")) == expected);
}

TEST_CASE("JSON errors name the JSON path of the bad value, at its line:col", "[tiled][json][errors]") {
    std::string t = roomJson([](Json& j) { j["orientation"] = "hexagonal"; });
    Diagnostic d = onlyErrorOf(t, "hex.tmj");
    CHECK(positionOf(d) == positionOf(t, "\"hexagonal\""));
    CHECK(d.message == "orientation: orientation 'hexagonal' is not supported: Deixis maps are orthogonal (Map > Map Properties > Orientation)");

    t = roomJson([](Json& j) {
        j["layers"].push_back(Json{{"type", "objectgroup"}, {"name", "o"},
                                   {"objects", Json::array({Json{{"id", 1}, {"type", "gruntt"}, {"x", 40}, {"y", 40}, {"point", true}}})}});
    });
    d = onlyErrorOf(t, "class.json");
    CHECK(positionOf(d) == positionOf(t, "\"gruntt\""));
    CHECK(d.message.starts_with("layers[2].objects[0].type: unknown class 'gruntt' of object 1"));

    t = roomJson([](Json& j) { j["properties"][0]["value"] = "nine"; });
    d = onlyErrorOf(t, "seed.json");
    CHECK(positionOf(d) == positionOf(t, "\"nine\""));
    CHECK(d.message == "properties[0].value: map property 'seed' has type int (given as a string); expected int "
                       "(change its type in Map > Map Properties)");

    t = roomJson([](Json& j) {  // four more heroes: the fifth at tile 2,2
        for (const int cell : {8, 9, 13, 14}) j["layers"][1]["data"][cell] = 5;
    });
    d = onlyErrorOf(t, "heroes.json");
    CHECK(d.message == "layers[1].data[14]: fifth hero at tile 2,2 (the first is at tile 1,1; at most 4: one per player)");
    CHECK(d.line > 0);

    // Bad cells of a data array name the tile (Tiled's column, row) and the layer, not only data[9].
    t = roomJson([](Json& j) { j["layers"][1]["data"][9] = -1; });
    CHECK(onlyErrorOf(t, "negative.json").message ==
          "layers[1].data[9]: expected a tile number (a non-negative integer) at tile 3,1 of layer 'things'");
    t = roomJson([](Json& j) { j["layers"][1]["data"][9] = 99; });
    CHECK(onlyErrorOf(t, "gid.json").message == "layers[1].data[9]: tile number 99 in layer 'things' at tile 3,1 is in no tileset "
                                                "of the map (its tilesets hold tile numbers 1..19)");

    t = roomJson([](Json& j) { j["tilesets"][0]["source"] = "gone.tsj"; });
    d = onlyErrorOf(t, "gone.json");
    CHECK(positionOf(d) == positionOf(t, "\"gone.tsj\""));
    CHECK(d.message == "tilesets[0].source: cannot read tileset 'gone.tsj' (no such file)");

    t = roomJson([](Json& j) { j["infinite"] = true; });
    CHECK(onlyErrorOf(t, "inf.json").message.starts_with("infinite: infinite maps are not supported"));

    d = onlyErrorOf("{\n  \"width\": 3,\n  \"height\" 4\n}\n", "syntax.json");
    CHECK(positionOf(d) == "3:12");
    CHECK(d.message.starts_with("JSON syntax error: syntax error while parsing object separator"));
}

TEST_CASE("jsonPathOffset finds values through objects, arrays, strings and nesting", "[tiled][json]") {
    const std::string text = "{\"a\": [1, {\"b,\\\"]\": [2, 3]}, \"x\"], \"c\": {\"d\": true}}";
    CHECK(tiled::jsonPathOffset(text, "c.d") == text.find("true"));
    CHECK(tiled::jsonPathOffset(text, "a[2]") == text.find("\"x\""));
    CHECK(tiled::jsonPathOffset(text, "a[1]") == text.find("{\"b"));  // skipping a string holding , \" and ]
    CHECK(tiled::jsonPathOffset(text, "a[5]") == tiled::kNoOffset);
    CHECK(tiled::jsonPathOffset(text, "") == 0);
}
