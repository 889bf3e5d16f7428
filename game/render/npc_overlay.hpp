// Click-to-inspect for the play window: pick the monster under the mouse, show its mind for the current tick.
#pragma once

#include <cstdint>
#include <optional>

#include "render/scene.hpp"

namespace deixis::game {
class World;
}
namespace deixis::render {

class Renderer;

/// The live monster whose body is nearest to `at` (world metres) within one metre, if any.
std::optional<std::uint32_t> pickMonster(const game::World& world, Point at);

/// Draws the inspected monster's working memory, predicate masks and goal strengths as a column of
/// labels beside it (lineSpacing in metres), plus lines to what it holds in mind. Returns false when
/// it no longer exists (died) or has no mind (the world runs no brains).
bool drawInspector(const game::World& world, Renderer& renderer, std::uint32_t entity, float lineSpacing);

/// The same dump as text, for the terminal (printed once per click).
std::string inspectorText(const game::World& world, std::uint32_t entity);

}  // namespace deixis::render
