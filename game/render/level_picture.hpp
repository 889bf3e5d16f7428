// A small level drawn offscreen as the game draws it, at a fixed zoom: what the tileset sheet and the icon crop.
#pragma once

#include <optional>
#include <string>

#include "level/level.hpp"
#include "render/renderer.hpp"
#include "render/screenshot.hpp"

namespace deixis::render {

/// The picture and the camera that drew it (Camera::worldToScreen finds a tile's pixels).
struct LevelPicture {
    Image image;
    Camera camera;
};

/// Draws `level` at tick 0 offscreen (OSMesa), tileSize pixels per tile (1 m), with no HUD and no
/// animation phase, so the same level always gives the same pixels. nullopt with a one-line reason
/// when no GL context can be made.
std::optional<LevelPicture> renderLevelPicture(const game::Level& level, int tileSize, std::string* error);

/// Copies a width x height block of `from` at (fromX, fromY) into `to` at (toX, toY), every pixel made
/// opaque (things are drawn on their floor).
void copyOpaque(const Image& from, int fromX, int fromY, Image& to, int toX, int toY, int width, int height);

}  // namespace deixis::render
