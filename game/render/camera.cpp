// The camera's math: the whole map when it fits, else following the hero or the heroes' bounding box.
#include "render/camera.hpp"

#include <algorithm>
#include <cmath>

namespace deixis::render {

int hudFontScale(int viewportHeight) { return std::clamp(viewportHeight / 270, 1, 4); }
int hudHeight(int viewportHeight) { return hudFontScale(viewportHeight) * 13; }

namespace {

/// The box (min, max corners) around the living heroes, kHeroMargin wider on every side.
void heroBox(const Scene& scene, Point& lo, Point& hi) {
    lo = hi = scene.heroes.front();
    for (const Point& p : scene.heroes) {
        lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)};
        hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
    }
    lo = {lo.x - Camera::kHeroMargin, lo.y - Camera::kHeroMargin};
    hi = {hi.x + Camera::kHeroMargin, hi.y + Camera::kHeroMargin};
}

/// Shows the whole map at `ppm`, letterboxed and centred in the area below the HUD bar.
void wholeMap(Camera& cam, float ppm, float top, float areaW, float areaH, float mapW, float mapH) {
    cam.pixelsPerMetre = ppm;
    cam.viewLeft = 0;
    cam.viewTop = mapH;
    cam.originX = std::floor((areaW - mapW * ppm) * 0.5f);
    cam.originY = top + std::floor((areaH - mapH * ppm) * 0.5f);
}

}  // namespace

Camera cameraFor(const Scene& scene, int width, int height) {
    Camera cam;
    cam.viewportWidth = std::max(1, width);
    cam.viewportHeight = std::max(1, height);
    const float top = static_cast<float>(hudHeight(cam.viewportHeight));
    const float areaW = static_cast<float>(cam.viewportWidth);
    const float areaH = std::max(1.0f, static_cast<float>(cam.viewportHeight) - top);
    const float mapW = static_cast<float>(std::max(1, scene.mapWidth));
    const float mapH = static_cast<float>(std::max(1, scene.mapHeight));
    const float fit = std::min(areaW / mapW, areaH / mapH);
    if (fit >= Camera::kMinTilePixels) {
        wholeMap(cam, fit, top, areaW, areaH, mapW, mapH);
        return cam;
    }
    float ppm = Camera::kMinTilePixels;
    Point focus = scene.hasHero ? scene.hero : Point{mapW * 0.5f, mapH * 0.5f};
    if (scene.heroes.size() > 1) {
        // Co-op: zoom out until every hero (and a margin) is on screen, but not below the smallest
        // tile; a map that fits at that zoom is shown whole. Follow the middle of the heroes' box.
        Point lo, hi;
        heroBox(scene, lo, hi);
        const float need = std::min(areaW / (hi.x - lo.x), areaH / (hi.y - lo.y));
        ppm = std::clamp(need, Camera::kCoopMinTilePixels, Camera::kMinTilePixels);
        if (ppm <= fit) {
            wholeMap(cam, fit, top, areaW, areaH, mapW, mapH);
            return cam;
        }
        focus = {(lo.x + hi.x) * 0.5f, (lo.y + hi.y) * 0.5f};
    }
    // Follow the focus; on each axis the map is larger than the view, clamp to the map's edges,
    // otherwise centre the map on that axis.
    cam.following = true;
    cam.pixelsPerMetre = ppm;
    const float viewW = areaW / ppm, viewH = areaH / ppm;
    if (viewW >= mapW) {
        cam.viewLeft = 0;
        cam.originX = std::floor((areaW - mapW * ppm) * 0.5f);
    } else {
        cam.viewLeft = std::clamp(focus.x - viewW * 0.5f, 0.0f, mapW - viewW);
        cam.originX = 0;
    }
    if (viewH >= mapH) {
        cam.viewTop = mapH;
        cam.originY = top + std::floor((areaH - mapH * ppm) * 0.5f);
    } else {
        cam.viewTop = std::clamp(focus.y + viewH * 0.5f, viewH, mapH);
        cam.originY = top;
    }
    return cam;
}

}  // namespace deixis::render
