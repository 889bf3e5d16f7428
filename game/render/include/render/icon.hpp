// The game's icon (desktop menus, hicolor theme): a few tiles of a level drawn by the game's own renderer.
#pragma once

#include <optional>
#include <string>

#include "render/screenshot.hpp"

namespace deixis::render {

inline constexpr int kIconMinSize = 16;    // pixels: below this the tiles are blurs
inline constexpr int kIconMaxSize = 1024;  // pixels: the largest size a desktop asks for

/// Renders the icon offscreen (OSMesa), `size` pixels square (kIconMinSize..kIconMaxSize): a 2 x 2
/// tile room of the game, the hero and a treasure above, a grunt and a ghost below, on the floor.
/// Opaque. nullopt with a one-line reason when no GL context can be made.
std::optional<Image> renderIcon(int size, std::string* error);

}  // namespace deixis::render
