// The replay window's timeline along the bottom: where it is, what a click on it means, how it is drawn.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace deixis::render {
class Renderer;
}
namespace deixis::scrub {
class SeekServer;
}

namespace deixis::app {

/// The bar's rectangle in drawable pixels (origin top-left).
struct TimelineRect {
    float x = 0, y = 0, w = 0, h = 0;
    bool contains(float px, float py) const { return px >= x && px <= x + w && py >= y - h && py <= y + h; }
};

/// The timeline of a width x height drawable: a strip along the bottom edge.
TimelineRect timelineRect(int width, int height);

/// The tick under pixel column `px` of a replay of `total` ticks (clamped to the bar's ends).
std::uint32_t timelineTick(const TimelineRect& bar, float px, std::uint32_t total);

/// Draws the bar: the part indexed so far, a marker per pixel column for deaths (red), pickups (gold),
/// damage to the hero (orange) and brain reloads (cyan) in its ticks, the playhead at `at`, and `caption`
/// above it on the left.
void drawTimeline(render::Renderer& renderer, const TimelineRect& bar, const scrub::SeekServer& server, std::uint32_t at,
                  const std::string& caption, int fontScale);

}  // namespace deixis::app
