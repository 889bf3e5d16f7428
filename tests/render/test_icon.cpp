// The game's icon: drawn by its renderer, the hero, a treasure, a ghost and a grunt, one per quarter.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <string>

#include "render/icon.hpp"
#include "render/scene.hpp"

using namespace deixis;

namespace {

/// The pixel at the centre of quarter (qx, qy) of a square icon (0, 0 is the top-left quarter).
render::Image::Rgba quarterCentre(const render::Image& icon, int qx, int qy) {
    return icon.at(icon.width / 4 + qx * icon.width / 2, icon.height / 4 + qy * icon.height / 2);
}

int channel(float c) { return static_cast<int>(c * 255.0f + 0.5f); }

/// Whether a drawn pixel is near a palette colour (shading and llvmpipe leave a few levels of slack).
bool near(render::Image::Rgba p, render::Colour c) {
    const int tolerance = 40;
    return std::abs(p.r - channel(c.r)) < tolerance && std::abs(p.g - channel(c.g)) < tolerance &&
           std::abs(p.b - channel(c.b)) < tolerance;
}

}  // namespace

TEST_CASE("the icon shows the hero and a treasure above a ghost and a grunt, opaque, at every size", "[render][icon]") {
    for (const int size : {64, 128, 256, 65}) {
        INFO("size " << size);
        std::string why;
        const std::optional<render::Image> icon = render::renderIcon(size, &why);
        INFO(why);
        REQUIRE(icon.has_value());
        CHECK(icon->width == size);
        CHECK(icon->height == size);
        bool opaque = true;
        for (std::size_t i = 3; i < icon->rgba.size(); i += 4) opaque = opaque && icon->rgba[i] == 255;
        CHECK(opaque);
        CHECK(near(quarterCentre(*icon, 0, 0), render::palette::kHero));
        CHECK(near(quarterCentre(*icon, 1, 1), render::palette::kMonster[static_cast<std::size_t>(game::MonsterKind::Grunt)]));
        // The other two are neither floor nor each other's colour: the treasure is yellow, the ghost pale.
        const render::Image::Rgba treasure = quarterCentre(*icon, 1, 0), ghost = quarterCentre(*icon, 0, 1);
        CHECK(treasure.r > 150);
        CHECK(treasure.g > 120);
        CHECK(treasure.b < 100);
        CHECK(ghost.r > 150);
        CHECK(ghost.b > 150);
    }
}

TEST_CASE("an icon size outside 16..1024 pixels is refused with the range", "[render][icon]") {
    std::string why;
    CHECK_FALSE(render::renderIcon(8, &why).has_value());
    CHECK(why == "the icon size must be 16..1024 pixels");
    CHECK_FALSE(render::renderIcon(2048, &why).has_value());
}
