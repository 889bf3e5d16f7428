// The NPCs' shared hero field: one BFS from every living hero over a window around them, rebuilt when a hero changes cell.
#include "npc/npc_navigation.hpp"

#include <algorithm>
#include <functional>

namespace deixis::game {

void HeroField::update(const World& world, int radius) {
    sources_.clear();
    players_.clear();
    for (int h = 0; h < world.players(); ++h) {
        const HeroView hero = world.hero(h);
        if (!hero.alive) continue;
        sources_.push_back(World::cellOf(hero.position));
        players_.push_back(static_cast<std::uint8_t>(h));
    }
    // One hero: a square window centred on it. Several: their bounding box grown by the same margin.
    CellRect window{0, 0, 2 * radius + 1, 2 * radius + 1};
    if (!sources_.empty()) {
        int x0 = sources_[0].x, y0 = sources_[0].y, x1 = x0, y1 = y0;
        for (const CellPos c : sources_) {
            x0 = std::min(x0, c.x);
            y0 = std::min(y0, c.y);
            x1 = std::max(x1, c.x);
            y1 = std::max(y1, c.y);
        }
        window = {x0 - radius, y0 - radius, x1 - x0 + 2 * radius + 1, y1 - y0 + 2 * radius + 1};
    }
    // Same walls, same hero cells, same window: the same field (it used to be rebuilt every tick).
    const bool alive = !sources_.empty();
    if (version_ == world.grid().version() && sources_ == built_ && alive_ == alive && window.width == window_.width &&
        window.height == window_.height && (!alive || (window.x0 == window_.x0 && window.y0 == window_.y0)))
        return;
    alive_ = alive;
    version_ = world.grid().version();
    built_ = sources_;
    window_ = window;
    FieldSpec spec;
    spec.window = window;
    field_.build(world.grid(), sources_, spec);
    if (sources_.size() > 1) label(world.grid());
    else labels_.clear();
}

void HeroField::label(const Grid& grid) {
    // Cells in order of distance (a counting sort), each labelled as its downhill neighbour: that
    // neighbour is one step nearer, so it was labelled before.
    const CellRect& w = window_;
    auto cell = [&](int x, int y) { return static_cast<std::size_t>((y - w.y0) * w.width + (x - w.x0)); };
    labels_.assign(static_cast<std::size_t>(w.width) * static_cast<std::size_t>(w.height), kNoHero);
    std::uint16_t far = 0;
    order_.clear();
    for (int y = w.y0; y < w.y0 + w.height; ++y)
        for (int x = w.x0; x < w.x0 + w.width; ++x)
            if (const std::uint16_t d = at(x, y); d != kUnreachable) {
                far = std::max(far, d);
                order_.push_back(static_cast<int>(cell(x, y)));
            }
    std::vector<int>& start = buckets_;
    start.assign(static_cast<std::size_t>(far) + 2, 0);
    for (const int i : order_) ++start[static_cast<std::size_t>(at(w.x0 + i % w.width, w.y0 + i / w.width)) + 1];
    for (std::size_t d = 1; d < start.size(); ++d) start[d] += start[d - 1];
    std::vector<int>& sorted = sorted_;
    sorted.resize(order_.size());
    for (const int i : order_) sorted[static_cast<std::size_t>(start[at(w.x0 + i % w.width, w.y0 + i / w.width)]++)] = i;
    for (std::size_t s = sources_.size(); s-- > 0;)  // the first player wins a cell two heroes share
        if (w.contains(sources_[s].x, sources_[s].y)) labels_[cell(sources_[s].x, sources_[s].y)] = players_[s];
    for (const int i : sorted) {
        const int x = w.x0 + i % w.width, y = w.y0 + i / w.width;
        if (at(x, y) == 0) continue;
        const CellPos n = downhill(grid, x, y);
        if (w.contains(n.x, n.y)) labels_[static_cast<std::size_t>(i)] = labels_[cell(n.x, n.y)];
    }
}

std::uint16_t HeroField::at(int x, int y) const { return field_.at(x, y); }

std::uint8_t HeroField::leadsTo(int x, int y) const {
    if (labels_.empty()) return alive_ && at(x, y) != kUnreachable ? players_.front() : kNoHero;
    if (!window_.contains(x, y)) return kNoHero;
    return labels_[static_cast<std::size_t>((y - window_.y0) * window_.width + (x - window_.x0))];
}

CellPos HeroField::downhill(const Grid& grid, int x, int y) const {
    const std::uint16_t here = at(x, y);
    if (here == kUnreachable || here == 0) return {x, y};
    return bestNeighbour(x, y, here, [&](int cx, int cy) { return at(cx, cy); },
                         [&](int cx, int cy) { return grid.walkable(cx, cy); }, std::less<std::uint16_t>());
}

CellPos HeroField::uphill(const Grid& grid, int x, int y) const {
    const std::uint16_t here = at(x, y);
    if (here == kUnreachable) return {x, y};
    // Outside the window reads as unreachable: no information there, not "far".
    return bestNeighbour(x, y, here, [&](int cx, int cy) { return at(cx, cy); },
                         [&](int cx, int cy) { return grid.walkable(cx, cy); },
                         [](std::uint16_t d, std::uint16_t best) { return d != kUnreachable && d > best; });
}

}  // namespace deixis::game
