// Simulation level of detail: monsters far from every hero leave the Box2D step and move on the grid.
#include <algorithm>
#include <atomic>
#include <cmath>

#include "world_rules.hpp"

namespace deixis::game::rules {

namespace {

/// How far from a blocked cell a monster out of the step keeps its centre: its radius less this, so
/// the slight overlap Box2D leaves a body pressed against a wall (its linear slop, more in a crowd's
/// squeeze) does not pin it when it leaves the step.
constexpr float kLodWallMargin = 0.05f;

/// The distance from p to the nearest cell a walker may not stand on (walls, closed doors, resting
/// ice, generators, eggs; outside the map), looking no farther than `reach` (which it returns when
/// nothing is that near). Cell (x, y) is the square [x, x + 1) x [y, y + 1), as Box2D's wall boxes.
float wallClearance(const Grid& g, Vec2 p, float reach) {
    const int x0 = static_cast<int>(std::floor(p.x - reach)), x1 = static_cast<int>(std::floor(p.x + reach));
    const int y0 = static_cast<int>(std::floor(p.y - reach)), y1 = static_cast<int>(std::floor(p.y + reach));
    float best2 = reach * reach;
    for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) {
            if (g.walkable(x, y)) continue;
            const float fx = static_cast<float>(x), fy = static_cast<float>(y);
            const float dx = p.x - std::clamp(p.x, fx, fx + 1.0f), dy = p.y - std::clamp(p.y, fy, fy + 1.0f);
            best2 = std::fmin(best2, dx * dx + dy * dy);
        }
    return std::sqrt(best2);
}

/// Squared distance from p to the nearest hero, or a negative number when no hero is in play.
float nearestHero2(const WorldState& w, Vec2 p) {
    float best = -1.0f;
    for (const HeroRow& h : w.heroes) {
        if (!h.alive) continue;
        const Vec2 q = w.entities.position(h.entity.index);
        const float dx = p.x - q.x, dy = p.y - q.y;
        const float d2 = dx * dx + dy * dy;
        if (best < 0.0f || d2 < best) best = d2;
    }
    return best;
}

/// One tick of a monster out of the step: its velocity as steering set it, integrated as Box2D would
/// (position += velocity * dt), stopped by the grid instead of fixtures. A move that would bring the
/// centre nearer a blocked cell than the radius (less the margin) is tried along each axis alone, the
/// blocked component of the velocity dropped, as a body sliding along a wall; a monster already nearer
/// than that may move only where it gets no nearer. So it never passes through a wall.
void moveOnGrid(WorldState& w, std::uint32_t i) {
    const Vec2 p = w.entities.position(i);
    Vec2 v = w.entities.velocity(i);
    if (v.x == 0.0f && v.y == 0.0f) return;
    const float keep = std::fmax(0.0f, w.entities.radius(i) - kLodWallMargin);
    const float need = std::fmin(keep, wallClearance(w.grid, p, keep));
    const Vec2 d{v.x * kTickSeconds, v.y * kTickSeconds};
    auto clear = [&](Vec2 q) { return wallClearance(w.grid, q, keep) >= need; };
    Vec2 to{p.x + d.x, p.y + d.y};
    if (!clear(to)) {
        if (const Vec2 xOnly{p.x + d.x, p.y}; d.x != 0.0f && clear(xOnly)) {
            to = xOnly;
            v.y = 0.0f;
        } else if (const Vec2 yOnly{p.x, p.y + d.y}; d.y != 0.0f && clear(yOnly)) {
            to = yOnly;
            v.x = 0.0f;
        } else {
            to = p;
            v = {};
        }
    }
    w.entities.syncMover(i, to, v);
}

/// Runs fn(begin, end) over the movers roster: in the pool's contiguous parts, or at once.
template <typename Fn>
void overMovers(const WorldState& w, TaskPool* pool, Fn fn) {
    const int n = static_cast<int>(w.entities.movers().size());
    if (!pool) {
        fn(0, n);
        return;
    }
    pool->run([&](int part) {
        const auto [begin, end] = TaskPool::range(n, part, pool->threads());
        fn(begin, end);
    });
}

}  // namespace

void updateLod(WorldState& w, TaskPool* pool) {
    const float radius = w.params.lodRadius;
    if (!(radius > 0.0f)) return;
    if (std::none_of(w.heroes.begin(), w.heroes.end(), [](const HeroRow& h) { return h.alive; })) return;
    const float rejoin2 = radius * radius;
    const float leave = radius + kLodHysteresis, leave2 = leave * leave;
    const std::vector<std::uint32_t>& movers = w.entities.movers();
    std::vector<std::uint8_t>& change = w.scratch.lodChange;
    change.assign(movers.size(), 0);
    // Who changes: read-only, each part writes its own run of `change`.
    overMovers(w, pool, [&](int begin, int end) {
        for (int k = begin; k < end; ++k) {
            const std::uint32_t i = movers[static_cast<std::size_t>(k)];
            if (w.entities.kind(i) != EntityKind::Monster) continue;
            const float d2 = nearestHero2(w, w.entities.position(i));
            const bool far = (w.entities.flags(i) & kFlagLod) != 0;
            if (!far && d2 > leave2) change[static_cast<std::size_t>(k)] = 1;
            if (far && d2 < rejoin2) change[static_cast<std::size_t>(k)] = 2;
        }
    });
    // The changes, in slot order (the movers roster), on this thread: Box2D's body list, and so its pair
    // order, follows the order bodies are destroyed and made, the same for any thread count.
    for (std::size_t k = 0; k < movers.size(); ++k) {
        const std::uint32_t i = movers[k];
        if (change[k] == 1) {
            w.physics.leaveStep(i);
            w.entities.setFlags(i, kFlagLod, 0);
        } else if (change[k] == 2) {
            w.physics.rejoinStep(i);
            w.entities.setFlags(i, 0, kFlagLod);
        }
    }
}

void solveBesideLodMoves(WorldState& w, TaskPool* pool) {
    if (!(w.params.lodRadius > 0.0f)) {
        w.physics.solve();
        return;
    }
    const std::vector<std::uint32_t>& movers = w.entities.movers();
    const int n = static_cast<int>(movers.size());
    auto moveRange = [&](int begin, int end) {
        for (int k = begin; k < end; ++k) {
            const std::uint32_t i = movers[static_cast<std::size_t>(k)];
            if (w.entities.kind(i) == EntityKind::Monster && (w.entities.flags(i) & kFlagLod)) moveOnGrid(w, i);
        }
    };
    if (!pool) {
        w.physics.solve();
        moveRange(0, n);
        return;
    }
    // Chunks of 512 movers (whole cache lines of their rows) taken in turn by whoever is free: the
    // step is one thread's, and the moves fill the others' time and then the caller's.
    constexpr int kChunk = 512;
    std::atomic<int> next{0};
    pool->run([&](int part) {
        if (part == 0) w.physics.solve();
        for (int c = next.fetch_add(1, std::memory_order_relaxed); c * kChunk < n; c = next.fetch_add(1, std::memory_order_relaxed))
            moveRange(c * kChunk, std::min(n, (c + 1) * kChunk));
    });
}

}  // namespace deixis::game::rules
