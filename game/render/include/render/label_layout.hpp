// Placing many labels on screen without overlap: the F1 overlay's behaviour labels over a crowd.
#pragma once

#include <vector>

#include "render/scene.hpp"

namespace deixis::render {

/// A rectangle in screen pixels (x right, y down), [x0, x1) x [y0, y1).
struct LabelBox {
    float x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    bool overlaps(const LabelBox& o) const { return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1; }
    bool inside(const LabelBox& area) const { return x0 >= area.x0 && y0 >= area.y0 && x1 <= area.x1 && y1 <= area.y1; }
};

/// A label to place near a body: its size and the body it is about, in pixels.
struct CalloutRequest {
    Point centre;            // the body's centre
    float bodyRadius = 0;    // the body's half size
    float width = 0, height = 0;
};

/// Where a label went: `placed` false when no free spot was near enough (it is not drawn).
struct CalloutPlacement {
    bool placed = false;
    bool moved = false;  // not in its first-choice spot (right above its body): draw a leader line
    LabelBox box;
};

/// Greedy layout: each request in order takes the first free spot among candidates around its body,
/// nearest first (right above it, then below, beside, diagonally, further out, up to a few label heights
/// away), where free means inside `area`, a few pixels clear of every `taken` box and of every label placed
/// before it, and clear of its own body. A label with no free spot is dropped. Earlier requests win the room, so callers put
/// the labels that matter most first. Deterministic; a grid of buckets keeps it near linear.
std::vector<CalloutPlacement> layoutCallouts(const std::vector<CalloutRequest>& requests, const std::vector<LabelBox>& taken,
                                             const LabelBox& area);

}  // namespace deixis::render
