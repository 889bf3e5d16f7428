// The camera: which part of the map a frame shows, at what zoom (whole map, or following the heroes).
#pragma once

#include "render/scene.hpp"

namespace deixis::render {

/// World metres -> screen pixels (origin top-left, y down, as in screenshots).
///
/// The camera fits the whole map into the area below the HUD bar, letterboxed and centred, so a
/// player sees every monster. When that would make a tile smaller than kMinTilePixels (maps larger
/// than about 80 x 45 tiles in a 1280 x 720 window) it keeps kMinTilePixels per tile and follows
/// the hero instead, clamped so it never shows beyond the map's edge on an axis the map fills.
/// With several living heroes (Scene::heroes) it zooms out as far as kCoopMinTilePixels to keep all
/// of them, with kHeroMargin metres around each, on screen, and follows the centre of their bounding
/// box; heroes further apart than that zoom can show are not held back: the ones at the far ends
/// leave the screen, the camera staying on the centre between them.
struct Camera {
    static constexpr float kMinTilePixels = 16.0f;      // the following camera's zoom (one hero)
    static constexpr float kCoopMinTilePixels = 8.0f;   // the furthest it zooms out for co-op
    static constexpr float kHeroMargin = 3.0f;          // metres kept around every hero, co-op zoom

    float pixelsPerMetre = 1;  // zoom
    float viewLeft = 0;        // world x shown at screen x = originX
    float viewTop = 0;         // world y shown at screen y = originY
    float originX = 0;         // screen pixel of the view's top-left corner
    float originY = 0;
    int viewportWidth = 1, viewportHeight = 1;
    bool following = false;    // true when the map does not fit and the camera follows the hero(es)

    Point worldToScreen(Point world) const {
        return {originX + (world.x - viewLeft) * pixelsPerMetre, originY + (viewTop - world.y) * pixelsPerMetre};
    }
    Point screenToWorld(Point screen) const {
        return {viewLeft + (screen.x - originX) / pixelsPerMetre, viewTop - (screen.y - originY) / pixelsPerMetre};
    }
};

/// The HUD bar's height in pixels for a viewport height (the font scales with the window).
int hudHeight(int viewportHeight);
/// Pixel scale of the 5x7 font for a viewport height: 1 below 540 px, 2 up to 809 px, ... at most 4.
int hudFontScale(int viewportHeight);

/// The camera a frame of `scene` uses in a viewport of width x height pixels.
Camera cameraFor(const Scene& scene, int width, int height);

}  // namespace deixis::render
