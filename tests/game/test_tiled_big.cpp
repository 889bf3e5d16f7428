// Big Tiled maps: base64 layers decoded one at a time, and a cap on what a small file may decode to.
#include <catch2/catch.hpp>

#include <zlib.h>

#include <string>

#include "level/level_file.hpp"
#include "level/tiled_map.hpp"

using namespace deixis::game;
using deixis::ai::format;

namespace {

/// zlib, then base64, of `cells` tile numbers all equal to `gid`.
std::string packedLayer(std::size_t cells, std::uint32_t gid) {
    std::string raw(cells * 4, '\0');
    for (std::size_t i = 0; i < cells; ++i) raw[i * 4] = static_cast<char>(gid);
    uLongf size = compressBound(static_cast<uLong>(raw.size()));
    std::string packed(size, '\0');
    REQUIRE(compress2(reinterpret_cast<Bytef*>(packed.data()), &size, reinterpret_cast<const Bytef*>(raw.data()),
                      static_cast<uLong>(raw.size()), 9) == Z_OK);
    packed.resize(size);
    return tiled::base64Encode(packed);
}

/// A side x side map: layer 0 floor with the hero at tile 1,1 painted by an object, then `empty` layers
/// of nothing, each `data` (one line per element, so line numbers count layers).
std::string bigMap(int side, int empty, const std::string& emptyData) {
    std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<map orientation=\"orthogonal\" width=\"" + std::to_string(side) +
                      "\" height=\"" + std::to_string(side) + "\" tilewidth=\"32\" tileheight=\"32\" infinite=\"0\">\n"
                      " <tileset firstgid=\"1\" name=\"t\" tilecount=\"2\">\n  <tile id=\"0\" type=\"floor\"/>\n"
                      "  <tile id=\"1\" type=\"wall\"/>\n </tileset>\n";
    const std::size_t cells = static_cast<std::size_t>(side) * static_cast<std::size_t>(side);
    out += " <layer name=\"floor\" width=\"" + std::to_string(side) + "\" height=\"" + std::to_string(side) +
           "\">\n  <data encoding=\"base64\" compression=\"zlib\">" + packedLayer(cells, 1) + "</data>\n </layer>\n";
    for (int k = 0; k < empty; ++k)
        out += " <layer name=\"empty" + std::to_string(k) + "\" width=\"" + std::to_string(side) + "\" height=\"" +
               std::to_string(side) + "\">\n  <data encoding=\"base64\" compression=\"zlib\">" + emptyData + "</data>\n </layer>\n";
    out += " <objectgroup name=\"things\">\n  <object id=\"1\" type=\"hero\" x=\"40\" y=\"40\"><point/></object>\n </objectgroup>\n</map>\n";
    return out;
}

}  // namespace

TEST_CASE("a small map of many compressed layers that would decode to gigabytes is refused at the layer past the cap",
          "[tiled][errors][memory]") {
    // 65 layers of 4096 x 4096 empty tiles: ~6 MB of file, 4.2 GiB of tile numbers decoded. The cap
    // (64 such layers) is checked on the layers' sizes before anything is inflated: refused at once.
    const std::string empty = packedLayer(std::size_t{4096} * 4096, 0);
    const std::string map = bigMap(4096, 64, empty);
    CHECK(map.size() < 8'000'000);
    const LevelParse parsed = parseLevelFile(map, "hostile.tmx");
    CHECK_FALSE(parsed.level);
    REQUIRE(parsed.diagnostics.size() == 1);
    // Layer k's <data> is on line 7 + 3 (k + 1) + 1: the floor layer, then empty0 .. empty63.
    CHECK(format(parsed.diagnostics[0]) ==
          "hostile.tmx:200:4: error: tile layer 'empty63': the map's tile layers would decode to more than 1073741824 tiles "
          "(64 layers of 4096 x 4096); this layer and the rest are refused");
}

TEST_CASE("many small layers within the cap decode one by one into the same level as one layer", "[tiled][memory]") {
    const std::string empty = packedLayer(64 * 64, 0);
    const LevelParse one = parseLevelFile(bigMap(64, 0, empty), "one.tmx");
    const LevelParse many = parseLevelFile(bigMap(64, 200, empty), "many.tmx");
    REQUIRE(one.level);
    REQUIRE(many.level);
    CHECK(many.level->tiles == one.level->tiles);
    CHECK(many.level->heroX == one.level->heroX);
    CHECK(many.level->heroY == one.level->heroY);
}

TEST_CASE("a corrupt compressed layer is the map's one error, decoded late or not", "[tiled][errors]") {
    // Layers are decoded when painted, but a map whose tile data is bad reports that alone, as when the
    // readers decoded every layer first: here with another error (the orientation), and without.
    std::string map = bigMap(8, 1, "AAAA");
    for (int pass = 0; pass < 2; ++pass) {
        const LevelParse parsed = parseLevelFile(map, "two.tmx");
        CHECK_FALSE(parsed.level);
        REQUIRE(parsed.diagnostics.size() == 1);
        CHECK(format(parsed.diagnostics[0]) == "two.tmx:11:4: error: tile layer 'empty0': corrupt zlib/gzip data");
        if (pass == 0) map.replace(map.find("orthogonal"), 10, "isometric");
    }
}
