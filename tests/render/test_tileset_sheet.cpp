// The Tiled tileset picture: drawn by the game's renderer, one legend entry per tile, equal to the committed PNG.
#include <catch2/catch.hpp>

#include <stb/stb_image.h>

#include <cmath>
#include <cstdlib>
#include <string>

#include "level/level_file.hpp"
#include "level/level_schema.hpp"
#include "render/scene.hpp"
#include "render/tileset_sheet.hpp"

using namespace deixis;

namespace {

/// The mean colour of tile i of an RGBA sheet with 8 columns of 32 px.
render::Colour tileMean(const render::Image& sheet, int i) {
    const int x0 = (i % 8) * 32, y0 = (i / 8) * 32;
    double r = 0, g = 0, b = 0;
    for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 32; ++x) {
            const render::Image::Rgba p = sheet.at(x0 + x, y0 + y);
            r += p.r;
            g += p.g;
            b += p.b;
        }
    const double n = 32.0 * 32.0 * 255.0;
    return {static_cast<float>(r / n), static_cast<float>(g / n), static_cast<float>(b / n), 1};
}

}  // namespace

TEST_CASE("the tileset sheet draws every legend entry on floor and matches the committed assets/tiled/deixis.png", "[render][tileset]") {
    std::string why;
    const std::optional<render::Image> sheet = render::renderTilesetSheet(32, 8, &why);
    INFO(why);
    REQUIRE(sheet.has_value());
    CHECK(sheet->width == 256);
    CHECK(sheet->height == 32 * game::tilesetRows(8));

    // Each tile shows its thing: the floor tile is plain floor, every other one differs from it, and
    // monsters and generators carry their kind's body colour.
    const render::Colour floor = tileMean(*sheet, 0);
    CHECK(std::abs(floor.r - render::palette::kFloor.r) < 0.02f);
    for (std::size_t i = 1; i < game::legendNames().size(); ++i) {
        INFO(game::legendNames()[i].name);
        const render::Colour c = tileMean(*sheet, static_cast<int>(i));
        CHECK(std::abs(c.r - floor.r) + std::abs(c.g - floor.g) + std::abs(c.b - floor.b) > 0.03f);
    }
    const render::Colour grunt = tileMean(*sheet, 11), thief = tileMean(*sheet, 13);
    CHECK(grunt.r > grunt.g);
    CHECK(thief.g > thief.r);

    // The committed PNG is this picture (regenerate with: deixis level tileset assets/tiled).
    int w = 0, h = 0, channels = 0;
    const std::string png = std::string(DEIXIS_SOURCE_DIR) + "/assets/tiled/deixis.png";
    unsigned char* pixels = stbi_load(png.c_str(), &w, &h, &channels, 4);
    REQUIRE(pixels != nullptr);
    REQUIRE(w == sheet->width);
    REQUIRE(h == sheet->height);
    int off = 0;
    for (std::size_t i = 0; i < sheet->rgba.size(); ++i) off += std::abs(int(pixels[i]) - int(sheet->rgba[i])) > 8 ? 1 : 0;
    stbi_image_free(pixels);
    CHECK(off < static_cast<int>(sheet->rgba.size() / 100));  // llvmpipe versions may differ by a few edge pixels
}
