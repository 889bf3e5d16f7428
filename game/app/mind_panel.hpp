// The replay window's side panel: the clicked monster's working memory, masks, goals and grants, and `why`.
#pragma once

#include <cstdint>

#include "scrub/scrub_frame.hpp"

namespace deixis::render {
class Renderer;
}

namespace deixis::app {

/// Draws the panel of monster `npc` at the right of a width x height drawable: the inspector's dump and
/// the derivation text of `deixis why` (the same strings: scrub::makeMind computes both), scrolled by
/// `scroll` lines. `mind` null or of another tick: says it is on its way.
void drawMindPanel(render::Renderer& renderer, int width, int height, std::uint32_t npc, std::uint32_t tick,
                   const scrub::Mind* mind, int scroll);

}  // namespace deixis::app
