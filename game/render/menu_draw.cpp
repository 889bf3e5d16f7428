// The arcade shell's menu card (Hud::menu): a dimmed frame, a centred card of title, text lines, items and key hints.
#include "hud_shapes.hpp"
#include "render/font.hpp"
#include "render/renderer.hpp"

#include <algorithm>
#include <cmath>

namespace deixis::render {

namespace {

/// One row of the card: its text at a glyph scale, centred or from the card's left, highlighted or not.
struct Row {
    std::string text;
    int scale = 1;
    Colour colour;
    bool centred = true;
    bool selected = false;
    float gapAfter = 0;  // extra pixels below the row
};

constexpr Colour kTitle{1.0f, 0.85f, 0.3f, 1};
constexpr Colour kItem{0.82f, 0.82f, 0.88f, 1};
constexpr Colour kSelected{1.0f, 0.95f, 0.5f, 1};
constexpr Colour kFooter{0.6f, 0.6f, 0.7f, 1};

std::vector<Row> menuRows(const HudMenu& menu, int s, float maxWidth) {
    std::vector<Row> rows;
    // The title as large as fits: a banner four times the text scale (title screen), else twice.
    int big = menu.banner ? s * 4 : s * 2;
    while (big > s && textWidth(menu.title, big) > maxWidth) --big;
    rows.push_back({menu.title, big, kTitle, true, false, 6.0f * static_cast<float>(s)});
    for (const HudLine& l : menu.lines) rows.push_back({l.text, s, l.colour, false, false, 0});
    if (!menu.lines.empty()) rows.back().gapAfter = 6.0f * static_cast<float>(s);
    const int itemScale = std::max(s, s + s / 2);
    for (std::size_t i = 0; i < menu.items.size(); ++i) {
        const bool sel = static_cast<int>(i) == menu.selected;
        rows.push_back({(sel ? "> " : "  ") + menu.items[i] + (sel ? " <" : "  "), itemScale, sel ? kSelected : kItem, true, sel,
                        2.0f * static_cast<float>(s)});
    }
    if (!menu.footer.empty()) {
        rows.back().gapAfter += 6.0f * static_cast<float>(s);
        rows.push_back({menu.footer, s, kFooter, true, false, 0});
    }
    return rows;
}

}  // namespace

void Renderer::hudMenu(const HudMenu& menu, float w, float h, int s) {
    if (menu.title.empty()) return;
    const float fs = static_cast<float>(s);
    const float pad = 10.0f * fs;
    overlay_.push_back(panel(0, 0, w, h, Colour{0, 0, 0, 0.62f}));  // the frame behind, dimmed
    const std::vector<Row> rows = menuRows(menu, s, w - 2 * pad);
    float cardW = 0, cardH = 0, linesW = 0;
    for (const Row& r : rows) {
        cardW = std::max(cardW, textWidth(r.text, r.scale));
        if (!r.centred) linesW = std::max(linesW, textWidth(r.text, r.scale));
        cardH += static_cast<float>((kGlyphHeight + 3) * r.scale) + r.gapAfter;
    }
    cardW = std::min(cardW + 2 * pad, w);
    cardH += 2 * pad;
    const float x0 = std::floor((w - cardW) * 0.5f), y0 = std::floor(std::max(0.0f, (h - cardH) * 0.5f));
    overlay_.push_back(panel(x0, y0, cardW, cardH, Colour{0.05f, 0.05f, 0.09f, 0.98f}));
    overlay_.push_back(panel(x0, y0, cardW, 2.0f * fs, kTitle));  // a gold rule along the top edge
    // Left-aligned lines (tables) share one left edge, so their columns line up under each other.
    const float linesX = std::floor((w - linesW) * 0.5f);
    float y = y0 + pad;
    for (const Row& r : rows) {
        const float tw = textWidth(r.text, r.scale);
        const float x = r.centred ? std::floor((w - tw) * 0.5f) : linesX;
        const float rowH = static_cast<float>((kGlyphHeight + 3) * r.scale);
        if (r.selected) overlay_.push_back(panel(x0 + 4.0f * fs, y - 2.0f * fs, cardW - 8.0f * fs, rowH, Colour{0.25f, 0.2f, 0.05f, 0.9f}));
        pushText(overlay_, x, y, r.scale, r.text, r.colour);
        y += rowH + r.gapAfter;
    }
}

}  // namespace deixis::render
