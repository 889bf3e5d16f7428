// The shipped Tiled tileset's picture: every legend entry drawn by the game's own renderer, one tile each.
#pragma once

#include <optional>
#include <string>

#include "render/screenshot.hpp"

namespace deixis::render {

/// Renders the tileset sheet offscreen (OSMesa): tile i (row-major, `columns` per row) is legend name
/// i of game::legendNames() as the game draws it on floor, tileSize pixels square. nullopt with a
/// one-line reason when no GL context can be made.
std::optional<Image> renderTilesetSheet(int tileSize, int columns, std::string* error);

}  // namespace deixis::render
