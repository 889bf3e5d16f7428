// What the monsters think, drawn over the game: the F1 overlay and click-to-inspect for the play window.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "render/scene.hpp"

namespace deixis::game {
class Simulation;
class World;
}  // namespace deixis::game
namespace deixis::render {

class Renderer;

/// Whose labels get the room first when a crowd leaves too little for all of them.
struct OverlayFocus {
    std::optional<Point> point;            // world metres: the mouse cursor in a window; unset: the hero
    std::optional<std::uint32_t> selected;  // the monster being inspected: always labelled first
};

/// The F1 overlay: for every monster, a line to each object in its working memory (coloured by kind) and
/// its active behavior plus `#id` (the id --trace takes) as a label. A monster without a mind (its kind
/// has no brain) shows its kind and heading instead. The labels are laid out so that none overlaps
/// another (Renderer::addCallout): the selected monster's first, then by distance from the focus point,
/// moved aside with a leader line where it is crowded, left out where nothing is free (the nearest ones
/// are always readable; move the cursor to read others). Fills the renderer's debug layer; call once per
/// frame before Renderer::draw.
void drawNpcOverlay(const game::Simulation& sim, Renderer& renderer, const OverlayFocus& focus = {});

/// The F1 overlay as data: the lines and callouts drawNpcOverlay adds, in the order it adds them, so a
/// process that has no window (the replay's seek runner) can compute it and the window draw it later.
struct OverlayOps {
    struct Line {
        Point a, b;
        Colour colour;
    };
    struct Callout {
        Point centre;
        float radius = 0;
        std::string text;
        Colour colour;
    };
    std::vector<Line> lines;
    std::vector<Callout> callouts;
    /// Adds everything to the renderer's debug layer (as drawNpcOverlay does).
    void drawInto(Renderer& renderer) const;
};
/// Computes the F1 overlay of `sim` into `ops` (cleared first).
void collectNpcOverlay(const game::Simulation& sim, OverlayOps& ops, const OverlayFocus& focus = {});
/// The lines from the monster in slot `entity` to what it holds in working memory (the inspector's).
std::vector<OverlayOps::Line> memoryLines(const game::Simulation& sim, std::uint32_t entity);

/// The live monster whose body is nearest to `at` (world metres) within one metre, if any.
std::optional<std::uint32_t> pickMonster(const game::World& world, Point at);

/// Draws the inspected monster's working memory, predicate masks and goal strengths as a column of
/// labels beside it (lineSpacing in metres), plus lines to what it holds in mind. Returns false when
/// it no longer exists (died) or has no mind.
bool drawInspector(const game::Simulation& sim, Renderer& renderer, std::uint32_t entity, float lineSpacing);

/// The same dump as text, for the terminal (printed once per click).
std::string inspectorText(const game::Simulation& sim, std::uint32_t entity);

}  // namespace deixis::render
