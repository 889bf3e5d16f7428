// The HUD's two building blocks, shared by the renderer's HUD and the menu card: a pixel panel and a text width.
#pragma once

#include <string_view>

#include "render/renderer.hpp"

namespace deixis::render {

/// A filled screen-space rectangle with its top-left corner at (x, y), in pixels.
Instance panel(float x, float y, float w, float h, Colour colour);
/// The width in pixels of `text` drawn with the HUD's font at glyph scale `scale`.
float textWidth(std::string_view text, int scale);

}  // namespace deixis::render
