// The replay window's timeline: layout, click to tick, and drawing with the seek index's markers.
#include "timeline.hpp"

#include <algorithm>
#include <cmath>

#include "render/font.hpp"
#include "render/renderer.hpp"
#include "scrub/seek_server.hpp"

namespace deixis::app {

TimelineRect timelineRect(int width, int height) {
    const float scale = static_cast<float>(render::hudFontScale(height));
    const float h = 10.0f * scale;
    const float margin = 8.0f * scale;
    return {margin, static_cast<float>(height) - h - 4.0f * scale, std::max(1.0f, static_cast<float>(width) - 2 * margin), h};
}

std::uint32_t timelineTick(const TimelineRect& bar, float px, std::uint32_t total) {
    const float f = std::clamp((px - bar.x) / bar.w, 0.0f, 1.0f);
    return static_cast<std::uint32_t>(std::lround(f * static_cast<float>(total)));
}

void drawTimeline(render::Renderer& renderer, const TimelineRect& bar, const scrub::SeekServer& server, std::uint32_t at,
                  const std::string& caption, int fontScale) {
    const std::uint32_t total = std::max<std::uint32_t>(1, server.totalTicks());
    const float s = static_cast<float>(fontScale);
    const float captionH = (render::kGlyphHeight + 4) * s;
    renderer.addScreenPanel(bar.x - 4 * s, bar.y - captionH - 2 * s, bar.w + 8 * s, bar.h + captionH + 6 * s,
                            {0.02f, 0.02f, 0.04f, 0.82f});
    renderer.addScreenPanel(bar.x, bar.y, bar.w, bar.h, {0.16f, 0.16f, 0.22f, 1});
    const float indexed = bar.w * static_cast<float>(server.indexedTicks()) / static_cast<float>(total);
    renderer.addScreenPanel(bar.x, bar.y, indexed, bar.h, {0.25f, 0.27f, 0.38f, 1});
    // One column per pixel: the union of its ticks' markers, each kind in its own quarter of the bar.
    const int columns = std::max(1, static_cast<int>(bar.w));
    const std::uint32_t indexedTicks = server.indexedTicks();
    constexpr render::Colour kColours[4] = {{1.0f, 0.25f, 0.2f, 1}, {1.0f, 0.85f, 0.2f, 1}, {1.0f, 0.55f, 0.1f, 1}, {0.3f, 0.9f, 1.0f, 1}};
    for (int c = 0; c < columns; ++c) {
        const auto from = static_cast<std::uint32_t>(static_cast<double>(c) * total / columns);
        const auto to = std::min(indexedTicks, static_cast<std::uint32_t>(static_cast<double>(c + 1) * total / columns));
        std::uint8_t bits = 0;
        for (std::uint32_t t = from; t < to; ++t) bits |= server.markers(t);
        for (int k = 0; k < 4; ++k)
            if (bits & (1u << k))
                renderer.addScreenPanel(bar.x + static_cast<float>(c), bar.y + bar.h * static_cast<float>(k) / 4.0f, 1.0f,
                                        bar.h / 4.0f, kColours[k]);
    }
    const float head = bar.x + bar.w * static_cast<float>(at) / static_cast<float>(total);
    renderer.addScreenPanel(head - s, bar.y - 2 * s, 2 * s, bar.h + 4 * s, {1, 1, 1, 1});
    renderer.addScreenText(bar.x, bar.y - captionH, fontScale, caption);
}

}  // namespace deixis::app
