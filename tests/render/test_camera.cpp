// The camera's math: co-op zoom-out keeps every living hero on screen, then follows their centre.
#include <catch2/catch.hpp>

#include <algorithm>

#include "render/camera.hpp"

namespace deixis::render {
namespace {

constexpr int kW = 1280, kH = 720;

Scene bigMap(std::vector<Point> heroes) {
    Scene scene;
    scene.mapWidth = 300;
    scene.mapHeight = 200;
    scene.hasHero = !heroes.empty();
    scene.heroes = heroes;
    if (!heroes.empty()) scene.hero = heroes.front();
    return scene;
}

bool onScreen(const Camera& cam, Point p) {
    const Point s = cam.worldToScreen(p);
    return s.x >= 0 && s.x <= static_cast<float>(kW) && s.y >= static_cast<float>(hudHeight(kH)) && s.y <= static_cast<float>(kH);
}

}  // namespace

TEST_CASE("two heroes close together: the one-hero zoom, centred between them", "[render][camera]") {
    const Camera cam = cameraFor(bigMap({{100, 100}, {110, 100}}), kW, kH);
    CHECK(cam.following);
    CHECK(cam.pixelsPerMetre == Approx(Camera::kMinTilePixels));
    const Point mid = cam.worldToScreen({105, 100});
    CHECK(mid.x == Approx(kW * 0.5f).margin(1.0f));
}

TEST_CASE("heroes further apart than a screen: the camera zooms out to keep them all on it", "[render][camera]") {
    const std::vector<Point> heroes{{100, 100}, {200, 100}, {130, 125}, {120, 90}};
    const Camera cam = cameraFor(bigMap(heroes), kW, kH);
    CHECK(cam.following);
    CHECK(cam.pixelsPerMetre < Camera::kMinTilePixels);
    CHECK(cam.pixelsPerMetre >= Camera::kCoopMinTilePixels);
    for (const Point& p : heroes) CHECK(onScreen(cam, p));
    // 106 m of heroes and margins across 1280 px (the 41 m of height would allow more).
    CHECK(cam.pixelsPerMetre == Approx(1280.0f / 106.0f));
}

TEST_CASE("at the smallest tile the camera follows the heroes' centre and the far ones leave the screen",
          "[render][camera]") {
    const std::vector<Point> heroes{{20, 100}, {280, 100}};
    const Camera cam = cameraFor(bigMap(heroes), kW, kH);
    CHECK(cam.pixelsPerMetre == Approx(Camera::kCoopMinTilePixels));
    const Point centre = cam.worldToScreen({150, 100});
    CHECK(centre.x == Approx(kW * 0.5f).margin(1.0f));
    CHECK_FALSE(onScreen(cam, heroes[0]));
    CHECK_FALSE(onScreen(cam, heroes[1]));
}

TEST_CASE("a map that fits at the co-op zoom is shown whole, one hero keeps the old camera", "[render][camera]") {
    Scene scene = bigMap({{2, 2}, {138, 78}});
    scene.mapWidth = 140;  // 9.1 px per tile would show it all
    scene.mapHeight = 80;
    Camera cam = cameraFor(scene, kW, kH);
    CHECK_FALSE(cam.following);
    CHECK(cam.pixelsPerMetre == Approx(std::min(1280.0f / 140.0f, (720.0f - static_cast<float>(hudHeight(kH))) / 80.0f)));
    // One hero (or one left alive): 16 px per tile around it, as before co-op.
    scene.heroes = {{2, 2}};
    cam = cameraFor(scene, kW, kH);
    CHECK(cam.following);
    CHECK(cam.pixelsPerMetre == Approx(Camera::kMinTilePixels));
}

}  // namespace deixis::render
