// The replay window's mind panel: text from scrub::Mind laid out in a column at the right.
#include "mind_panel.hpp"

#include <algorithm>
#include <sstream>
#include <string>
#include <vector>

#include "render/font.hpp"
#include "render/renderer.hpp"

namespace deixis::app {

namespace {

std::vector<std::string> panelLines(std::uint32_t npc, std::uint32_t tick, const scrub::Mind* mind, std::size_t columns) {
    std::vector<std::string> lines;
    auto add = [&](const std::string& text) {
        std::istringstream in(text);
        for (std::string line; std::getline(in, line);)
            for (std::string& w : render::wrapLines(line, columns)) lines.push_back(std::move(w));
    };
    if (!mind || mind->npc != npc) {
        add("#" + std::to_string(npc) + ": thinking back to tick " + std::to_string(tick) + "...");
        return lines;
    }
    if (!mind->ok) {
        add("#" + std::to_string(npc) + " at tick " + std::to_string(mind->tick) + ": " + mind->error);
        return lines;
    }
    if (mind->tick != tick) add("(tick " + std::to_string(mind->tick) + "; tick " + std::to_string(tick) + " on its way)");
    add("MIND");
    add(mind->inspector);
    add("");
    add("WHY (as deixis why --npc " + std::to_string(npc) + " --tick " + std::to_string(mind->tick) + ")");
    add(mind->whyText);
    return lines;
}

}  // namespace

void drawMindPanel(render::Renderer& renderer, int width, int height, std::uint32_t npc, std::uint32_t tick,
                   const scrub::Mind* mind, int scroll) {
    const int scale = std::max(1, render::hudFontScale(height) - 1);  // smaller than the HUD: much to read
    const float s = static_cast<float>(scale);
    const float lineH = (render::kGlyphHeight + 3) * s;
    const float w = std::max(200.0f, static_cast<float>(width) * 0.42f);
    const float x = static_cast<float>(width) - w, top = static_cast<float>(render::hudHeight(height)) + 4 * s;
    const float bottom = static_cast<float>(height) - 30.0f * static_cast<float>(render::hudFontScale(height));
    renderer.addScreenPanel(x, top, w, bottom - top, {0.02f, 0.02f, 0.05f, 0.85f});
    const auto columns = static_cast<std::size_t>(std::max(10.0f, (w - 8 * s) / (render::kGlyphAdvance * s)));
    const std::vector<std::string> lines = panelLines(npc, tick, mind, columns);
    const auto rows = static_cast<std::size_t>(std::max(1.0f, (bottom - top - 8 * s) / lineH));
    const std::size_t first = std::min<std::size_t>(static_cast<std::size_t>(std::max(0, scroll)), lines.size());
    float y = top + 4 * s;
    for (std::size_t i = first; i < lines.size() && i < first + rows; ++i, y += lineH) {
        const bool heading = lines[i] == "MIND" || lines[i].rfind("WHY (", 0) == 0;
        renderer.addScreenText(x + 4 * s, y, scale, lines[i], heading ? render::Colour{1.0f, 0.85f, 0.4f, 1} : render::Colour{0.92f, 0.92f, 0.95f, 1});
    }
    if (first + rows < lines.size())
        renderer.addScreenText(x + 4 * s, bottom - lineH, scale, "... (mouse wheel: more)", {0.6f, 0.6f, 0.7f, 1});
}

}  // namespace deixis::app
