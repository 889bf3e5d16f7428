// Headless (OSMesa) renderer tests: pixels land where the camera says, screenshots round-trip, 10k monsters.
#include <catch2/catch.hpp>

#include "headless.hpp"
#include "render/context.hpp"
#include "render/npc_overlay.hpp"
#include "sim/run_files.hpp"
#include "sim/simulation.hpp"
#include "render/font.hpp"
#include "render/renderer.hpp"
#include "render/scene.hpp"
#include "render/screenshot.hpp"
#include "level/level.hpp"
#include "world/world.hpp"

#include <stb/stb_image.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

using namespace deixis;
using render::Colour;
using render::Image;
using render::Point;

using deixis::test::Headless;

namespace {

std::string readText(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

game::Level fixtureLevel() {
    const std::string path = std::string(DEIXIS_SOURCE_DIR) + "/tests/levels/render_small.lvl";
    const game::LevelParse parsed = game::parseLevel(readText(path), path);
    for (const auto& d : parsed.diagnostics) UNSCOPED_INFO(ai::format(d));
    REQUIRE(parsed.level.has_value());
    return *parsed.level;
}


// Largest channel difference between a pixel and a palette colour (alpha ignored), in 0..255.
int colourDistance(Image::Rgba px, Colour c) {
    auto ch = [](float v) { return static_cast<int>(std::lround(v * 255.0f)); };
    return std::max({std::abs(px.r - ch(c.r)), std::abs(px.g - ch(c.g)), std::abs(px.b - ch(c.b))});
}

Image::Rgba pixelAtWorld(const Image& img, const render::Camera& cam, Point world) {
    const Point s = cam.worldToScreen(world);
    return img.at(static_cast<int>(std::floor(s.x)), static_cast<int>(std::floor(s.y)));
}

std::string describe(Image::Rgba px) {
    return std::to_string(px.r) + "," + std::to_string(px.g) + "," + std::to_string(px.b);
}

constexpr int kTolerance = 28;  // anti-aliasing and top-left lighting near a body's centre

}  // namespace

TEST_CASE("OSMesa gives a GL 3.3+ core context with a renderer string", "[render]") {
    std::string error;
    auto context = render::createOsmesaContext(64, 48, &error);
    INFO(error);
    REQUIRE(context);
    CHECK(context->width() == 64);
    CHECK(context->height() == 48);
    const GLubyte* renderer = context->gl().GetString(GL_RENDERER);
    REQUIRE(renderer != nullptr);
    GLint major = 0;
    context->gl().GetIntegerv(GL_MAJOR_VERSION, &major);
    CHECK(major >= 3);
    CHECK(context->description().find("OSMesa") != std::string::npos);
}

TEST_CASE("the hero, walls and monsters appear in their colours where the camera puts them", "[render]") {
    const game::Level level = fixtureLevel();
    game::World world(level);
    Headless h(480, 320);
    h.renderer->draw(world, 480, 320, {});
    REQUIRE(h.renderer->stats().glError == 0);
    const Image img = h.frame();
    const render::Camera& cam = h.renderer->camera();

    // The whole 12 x 7 map fits below the HUD bar, letterboxed.
    CHECK_FALSE(cam.following);
    const Point topLeft = cam.worldToScreen({0, static_cast<float>(level.height)});
    const Point bottomRight = cam.worldToScreen({static_cast<float>(level.width), 0});
    CHECK(topLeft.x >= 0);
    CHECK(topLeft.y >= static_cast<float>(render::hudHeight(320)));
    CHECK(bottomRight.x <= 480.0f);
    CHECK(bottomRight.y <= 320.0f);

    const game::HeroView hero = world.hero();
    REQUIRE(hero.alive);
    const auto heroPx = pixelAtWorld(img, cam, {hero.position.x, hero.position.y});
    INFO("hero pixel " << describe(heroPx));
    CHECK(colourDistance(heroPx, render::palette::kHero) <= kTolerance);

    const auto wallPx = pixelAtWorld(img, cam, {0.5f, 0.5f});  // bottom-left corner tile is wall
    INFO("wall pixel " << describe(wallPx));
    CHECK(colourDistance(wallPx, render::palette::kWall) <= kTolerance);

    // An empty floor tile next to the hero start (row 2 from the top is blank).
    const auto floorPx = pixelAtWorld(img, cam, {5.5f, static_cast<float>(level.height) - 2.5f});
    const bool isFloor = colourDistance(floorPx, render::palette::kFloor) <= 8 ||
                         colourDistance(floorPx, render::palette::kFloorAlt) <= 8;
    INFO("floor pixel " << describe(floorPx));
    CHECK(isFloor);

    // Every monster kind has its own body colour at its centre.
    int monstersSeen = 0;
    for (const game::EntityId id : world.monsters()) {
        const game::EntityView m = world.entity(id);
        const auto px = pixelAtWorld(img, cam, {m.position.x, m.position.y});
        const Colour expected = render::palette::kMonster[static_cast<int>(m.monsterKind)];
        INFO(game::monsterKindName(m.monsterKind) << " pixel " << describe(px));
        CHECK(colourDistance(px, expected) <= kTolerance);
        ++monstersSeen;
    }
    CHECK(monstersSeen == 4);

    // The letterbox outside the map is the background colour.
    if (topLeft.x >= 2) CHECK(colourDistance(img.at(0, 300), render::palette::kBackground) <= 2);
}

TEST_CASE("a fleeing monster looks different from a hunting one", "[render]") {
    const game::Level level = fixtureLevel();
    game::World world(level);
    REQUIRE_FALSE(world.monsters().empty());
    const game::EntityId grunt = world.monsters().front();
    Headless h(480, 320);

    h.renderer->draw(world, 480, 320, {});
    const game::EntityView g = world.entity(grunt);
    const auto before = pixelAtWorld(h.frame(), h.renderer->camera(), {g.position.x, g.position.y});

    world.setFlags(grunt, game::kFlagAfraid, 0);
    h.renderer->draw(world, 480, 320, {});
    const auto after = pixelAtWorld(h.frame(), h.renderer->camera(), {g.position.x, g.position.y});
    INFO("before " << describe(before) << " after " << describe(after));
    CHECK(colourDistance(after, render::palette::kAfraid) <= kTolerance);
    CHECK(colourDistance(after, render::palette::kMonster[static_cast<int>(g.monsterKind)]) > 60);
}

TEST_CASE("a screenshot round-trips through PNG with its size and pixels", "[render][screenshot]") {
    const game::Level level = fixtureLevel();
    game::World world(level);
    Headless h(200, 120);
    h.renderer->draw(world, 200, 120, {});
    const Image img = h.frame();
    REQUIRE(img.width == 200);
    REQUIRE(img.height == 120);

    const std::string path = std::string(DEIXIS_BINARY_DIR) + "/test-out/render/roundtrip.png";
    std::filesystem::remove(path);
    std::string error;
    REQUIRE(render::writePng(path, img, &error));
    REQUIRE(std::filesystem::exists(path));
    CHECK(std::filesystem::file_size(path) > 200);

    int w = 0, hgt = 0, n = 0;
    unsigned char* data = stbi_load(path.c_str(), &w, &hgt, &n, 4);
    REQUIRE(data != nullptr);
    CHECK(w == 200);
    CHECK(hgt == 120);
    // Top-down in both: the HUD bar at the top of the screenshot is the top of the PNG.
    int diffs = 0;
    for (std::size_t i = 0; i < img.rgba.size(); ++i) diffs += data[i] != img.rgba[i];
    stbi_image_free(data);
    CHECK(diffs == 0);

    CHECK_FALSE(render::writePng(path, Image{}, &error));
    CHECK(error.find("roundtrip.png") != std::string::npos);
}

TEST_CASE("10,000 monsters draw in one instanced call without a GL error", "[render][batch]") {
    render::Scene scene;
    scene.mapWidth = scene.mapHeight = 100;
    for (int y = 0; y < 100; ++y)
        for (int x = 0; x < 100; ++x) {
            render::Instance t;
            t.x = static_cast<float>(x) + 0.5f;
            t.y = static_cast<float>(y) + 0.5f;
            t.halfW = t.halfH = 0.5f;
            t.colour = render::palette::kFloor;
            t.shape = static_cast<float>(render::Shape::Floor);
            scene.tiles.push_back(t);
            render::Instance m = t;
            m.halfW = m.halfH = 0.35f / render::kBodyFraction;
            m.shape = static_cast<float>(static_cast<int>(render::Shape::Grunt) + (x + y) % 4);
            m.colour = render::palette::kMonster[(x + y) % 4];
            scene.entities.push_back(m);
        }
    REQUIRE(scene.entities.size() == 10000);
    Headless h(800, 800);
    h.renderer->draw(scene, 800, 800, {});
    const render::RenderStats& stats = h.renderer->stats();
    CHECK(stats.glError == 0);
    CHECK(stats.entityDrawCalls == 1);
    CHECK(stats.entityInstances == 10000);
    CHECK(stats.drawCalls <= 3);  // tiles, entities, HUD
    const Image img = h.frame();
    // The monster in tile (37, 52) is drawn in its kind's colour.
    const auto px = pixelAtWorld(img, h.renderer->camera(), {37.5f, 52.5f});
    INFO(describe(px));
    CHECK(colourDistance(px, render::palette::kMonster[(37 + 52) % 4]) <= kTolerance);
}

TEST_CASE("debug lines and labels are drawn on top, for one frame", "[render][debug]") {
    const game::Level level = fixtureLevel();
    game::World world(level);
    Headless h(480, 320);
    const Colour red{1, 0, 0, 1};
    const float midY = static_cast<float>(level.height) - 2.5f;  // the blank second row
    h.renderer->addLine({1.5f, midY}, {10.5f, midY}, red);
    h.renderer->addLabel({6.0f, 2.5f}, "chase", Colour{1, 1, 1, 1});
    h.renderer->draw(world, 480, 320, {});
    CHECK(h.renderer->stats().lineVertices == 2);
    Image img = h.frame();
    const render::Camera cam = h.renderer->camera();
    const Point mid = cam.worldToScreen({6.0f, midY});
    int redPixels = 0;
    for (int dy = -1; dy <= 1; ++dy) {
        const auto px = img.at(static_cast<int>(mid.x), static_cast<int>(mid.y) + dy);
        redPixels += px.r > 200 && px.g < 60 && px.b < 60;
    }
    CHECK(redPixels >= 1);

    // The label's text shows white pixels just above its anchor.
    const Point anchor = cam.worldToScreen({6.0f, 2.5f});
    int white = 0;
    for (int y = static_cast<int>(anchor.y) - 10; y < static_cast<int>(anchor.y); ++y)
        for (int x = static_cast<int>(anchor.x) - 16; x < static_cast<int>(anchor.x) + 16; ++x) {
            const auto px = img.at(x, y);
            white += px.r > 230 && px.g > 230 && px.b > 230;
        }
    CHECK(white > 10);

    // Next frame without new calls: the line is gone.
    h.renderer->draw(world, 480, 320, {});
    CHECK(h.renderer->stats().lineVertices == 0);
    img = h.frame();
    const auto px = img.at(static_cast<int>(mid.x), static_cast<int>(mid.y));
    CHECK_FALSE((px.r > 200 && px.g < 60 && px.b < 60));
}

TEST_CASE("a map too large to fit is followed around the hero, clamped to its edges", "[render][camera]") {
    render::Scene scene;
    scene.mapWidth = 300;
    scene.mapHeight = 200;
    scene.hasHero = true;
    scene.hero = {150.0f, 100.0f};
    render::Camera cam = render::cameraFor(scene, 1280, 720);
    CHECK(cam.following);
    CHECK(cam.pixelsPerMetre == Approx(render::Camera::kMinTilePixels));
    const Point hero = cam.worldToScreen(scene.hero);
    CHECK(hero.x == Approx(640.0f).margin(1.0f));
    const float hud = static_cast<float>(render::hudHeight(720));
    CHECK(hero.y == Approx(hud + (720.0f - hud) * 0.5f).margin(1.0f));
    const Point back = cam.screenToWorld(hero);
    CHECK(back.x == Approx(scene.hero.x));
    CHECK(back.y == Approx(scene.hero.y));

    scene.hero = {1.0f, 1.0f};  // bottom-left corner: the view stops at the map's edge
    cam = render::cameraFor(scene, 1280, 720);
    const Point corner = cam.worldToScreen({0.0f, 0.0f});
    CHECK(corner.x == Approx(0.0f));
    CHECK(corner.y == Approx(720.0f));

    scene.mapWidth = 20;  // a small map fits and is centred
    scene.mapHeight = 10;
    cam = render::cameraFor(scene, 1280, 720);
    CHECK_FALSE(cam.following);
    const Point left = cam.worldToScreen({0.0f, 5.0f}), right = cam.worldToScreen({20.0f, 5.0f});
    CHECK((left.x + right.x) * 0.5f == Approx(640.0f).margin(1.0f));
}

TEST_CASE("every printable glyph of the HUD font has ink, and look-alikes differ", "[render][font]") {
    for (int c = render::kFirstGlyph + 1; c <= render::kLastGlyph; ++c) {
        int ink = 0;
        for (int y = 0; y < render::kGlyphHeight; ++y)
            for (int x = 0; x < render::kGlyphWidth; ++x) ink += render::glyphPixel(static_cast<char>(c), x, y);
        INFO("glyph '" << static_cast<char>(c) << "'");
        CHECK(ink > 0);
    }
    auto same = [](char a, char b) {
        for (int y = 0; y < render::kGlyphHeight; ++y)
            if (render::glyphRows(a)[y] != render::glyphRows(b)[y]) return false;
        return true;
    };
    CHECK_FALSE(same('0', 'O'));
    CHECK_FALSE(same('1', 'l'));
    CHECK_FALSE(same('5', 'S'));
    CHECK(same('\x7f', '?'));  // outside 32..126 draws as '?'
}

TEST_CASE("the F1 overlay labels every monster without a mind with its kind and heading", "[render][debug]") {
    const game::Level level = fixtureLevel();
    game::Simulation sim(level, nullptr);  // no brains: the monsters have no minds to show
    const game::World& world = sim.world();
    Headless h(480, 320);
    render::drawNpcOverlay(sim, *h.renderer);
    h.renderer->draw(world, 480, 320, {});
    const render::RenderStats with = h.renderer->stats();
    h.renderer->draw(world, 480, 320, {});
    const render::RenderStats without = h.renderer->stats();
    // One heading line and one label ("grunt #7": at least 4 glyphs) per monster.
    CHECK(with.lineVertices == 2 * world.monsters().size());
    CHECK(with.overlayInstances > without.overlayInstances + 4 * world.monsters().size());
    CHECK(with.glError == 0);
}

TEST_CASE("drawing a run, its overlay included, never changes its state hash", "[render]") {
    const game::Level level = fixtureLevel();
    const game::RunFilesLoad load = game::loadLevelBrains(level);
    REQUIRE(load.files);
    game::Simulation drawn(level, load.files->brains), undrawn(level, load.files->brains);
    Headless h(320, 200);
    for (int t = 0; t < 30; ++t) {
        render::drawNpcOverlay(drawn, *h.renderer);
        h.renderer->draw(drawn.world(), 320, 200, {});
        drawn.tick({1, 0});
        undrawn.tick({1, 0});
        REQUIRE(drawn.stateHash() == undrawn.stateHash());
    }
}

TEST_CASE("long live-editing messages wrap at spaces to the panel's width, nothing lost", "[render][hud]") {
    const std::string message = "levels/crypt/grunt.pl:35:21: warning: visibel/1 is neither a sensor nor defined by a "
                                "rule: it is always false";
    const std::vector<std::string> lines = render::wrapLines(message, 40);
    REQUIRE(lines.size() >= 3);
    std::string joined;
    for (std::size_t i = 0; i < lines.size(); ++i) {
        INFO(lines[i]);
        CHECK(lines[i].size() <= 40);
        if (i > 0) CHECK(lines[i].starts_with("  "));  // continuation lines are indented
        joined += (i > 0 ? " " : "") + lines[i].substr(i > 0 ? 2 : 0);
    }
    CHECK(joined == message);  // every word, in order
    CHECK(lines[0] == "levels/crypt/grunt.pl:35:21: warning:");
    CHECK(lines[1] == "  visibel/1 is neither a sensor nor");
    CHECK(render::wrapLines("short", 40) == std::vector<std::string>{"short"});
    // A word longer than a line is cut where the line ends.
    CHECK(render::wrapLines(std::string(50, 'x'), 20) ==
          std::vector<std::string>{std::string(20, 'x'), "  " + std::string(18, 'x'), "  " + std::string(12, 'x')});
}
