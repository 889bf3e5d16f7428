// The autopilot hero: BFS over tiles to the best pickup, shooting what it sees, pushing ice at sno-bees, then the exit.
#include "input/autopilot.hpp"

#include <cmath>

namespace deixis::game {

namespace {

constexpr float kShootRange = 7.0f;     // m: monsters closer than this and visible get shot at
constexpr float kTan22_5 = 0.41421356f;  // boundary between a straight and a diagonal direction

/// The TickInput direction (1..8) nearest to a vector, without trigonometry (exact and portable).
std::uint8_t quantize(float dx, float dy) {
    const float ax = std::fabs(dx), ay = std::fabs(dy);
    if (ax < 1e-6f && ay < 1e-6f) return 0;
    if (ay <= ax * kTan22_5) return dx > 0 ? 1 : 5;
    if (ax <= ay * kTan22_5) return dy > 0 ? 3 : 7;
    if (dx > 0) return dy > 0 ? 2 : 8;
    return dy > 0 ? 4 : 6;
}

bool facingIs(Vec2 facing, std::uint8_t dir) {
    const MoveVector m = moveVector(dir);
    return std::fabs(facing.x - m.x) < 1e-3f && std::fabs(facing.y - m.y) < 1e-3f;
}

/// Distance from point d (relative to the shooter) to the ray along direction `dir`; negative ahead
/// distances count as misses.
float missDistance(std::uint8_t dir, float dx, float dy) {
    const MoveVector m = moveVector(dir);
    const float ahead = dx * m.x + dy * m.y;
    if (ahead <= 0) return 1e9f;
    return std::fabs(dx * m.y - dy * m.x);
}

/// Shooting: turn to face a visible monster or generator in range, then fire while it stays roughly
/// in the line of fire. Returns true when it filled `out`.
bool shoot(const World& world, AutopilotState& st, const HeroView& hero, TickInput& out) {
    if (hero.poweredTicks > 0) return false;  // powered: trample instead of shooting
    world.queryRadius(hero.position, kShootRange,
                      kindBit(EntityKind::Monster) | kindBit(EntityKind::Generator) | kindBit(EntityKind::Egg), st.nearby);
    int checked = 0;
    for (const Neighbor& n : st.nearby) {
        if (++checked > 6) break;  // a few line-of-sight casts per tick at most
        const Vec2 p = world.positionAt(n.id.index);
        const float dx = p.x - hero.position.x, dy = p.y - hero.position.y;
        const std::uint8_t dir = quantize(dx, dy);
        const float tolerance = n.kind == EntityKind::Monster ? 0.45f : 0.5f;
        if (missDistance(dir, dx, dy) > tolerance && n.distance > 1.8f) continue;
        if (!world.lineOfSight(hero.position, p)) continue;
        out.buttons |= TickInput::kFire;
        // Stand still once facing the target (a bolt flies where the hero faces); otherwise turn.
        out.move = facingIs(hero.facing, dir) ? 0 : dir;
        return true;
    }
    return false;
}

/// Pengo move: an ice block right next to the hero, with a sno-bee further along that row or column
/// and nothing in between, gets pushed.
bool pushBlock(const World& world, AutopilotState& st, const HeroView& hero, TickInput& out) {
    const Grid& grid = world.grid();
    const CellPos hc = World::cellOf(hero.position);
    const std::uint8_t dirs[4] = {1, 3, 5, 7};
    const int ddx[4] = {1, 0, -1, 0}, ddy[4] = {0, 1, 0, -1};
    for (int k = 0; k < 4; ++k) {
        const CellPos bc{hc.x + ddx[k], hc.y + ddy[k]};
        if (!grid.occupied(bc.x, bc.y)) continue;
        world.queryRadius(World::cellCenter(bc), 0.2f, kindBit(EntityKind::Block), st.nearby);
        if (st.nearby.empty() || (world.flagsAt(st.nearby.front().id.index) & kFlagSliding)) continue;
        // Is there a sno-bee down the lane (up to 8 cells) with open floor until it?
        bool target = false;
        for (int d = 1; d <= 8 && !target; ++d) {
            const int x = bc.x + ddx[k] * d, y = bc.y + ddy[k] * d;
            if (!grid.walkable(x, y)) break;
            for (const EntityId m : world.monsters()) {
                if (world.monsterKindAt(m.index) != MonsterKind::SnoBee) continue;
                const CellPos mc = World::cellOf(world.positionAt(m.index));
                if (mc.x == x && mc.y == y) {
                    target = true;
                    break;
                }
            }
        }
        if (!target) continue;
        const float across = ddx[k] != 0 ? std::fabs(hero.position.y - (static_cast<float>(hc.y) + 0.5f))
                                          : std::fabs(hero.position.x - (static_cast<float>(hc.x) + 0.5f));
        if (across > 0.4f) continue;
        if (facingIs(hero.facing, dirs[k]) && !(st.decisions & 1u)) {
            out.buttons |= TickInput::kUse;  // every other tick, so each press is a fresh edge
            out.move = 0;
        } else {
            out.move = dirs[k];
        }
        return true;
    }
    return false;
}

}  // namespace

TickInput autopilot(const World& world, AutopilotState& st) {
    TickInput out;
    ++st.decisions;
    if (world.outcome() != Outcome::Running) return out;
    const HeroView hero = world.hero();
    const Grid& grid = world.grid();
    const GameParams& P = world.params();
    const CellPos hc = World::cellOf(hero.position);

    if (shoot(world, st, hero, out)) return out;
    if (pushBlock(world, st, hero, out)) return out;

    // Unstick: a short deterministic sidestep after standing in one cell too long while heading somewhere.
    if (hc == st.lastCell && st.goalKind >= 0)
        ++st.stuckTicks;
    else
        st.stuckTicks = 0;
    st.lastCell = hc;
    if (st.unstickTicks > 0) {
        --st.unstickTicks;
        out.move = st.unstickDir;
        return out;
    }
    if (st.stuckTicks > 90) {
        st.stuckTicks = 0;
        st.unstickTicks = 20;
        st.unstickDir = static_cast<std::uint8_t>((st.decisions * 3u) % 8u + 1u);
        out.move = st.unstickDir;
        return out;
    }

    // BFS from the hero over walkable cells (through doors when it holds a key); exits are only
    // entered on purpose, so it never finishes the level by stumbling over one.
    const int w = grid.width(), h = grid.height();
    const std::size_t cells = static_cast<std::size_t>(w * h);
    st.dist.assign(cells, -1);
    st.parent.assign(cells, -1);
    st.queue.clear();
    if (!grid.inside(hc.x, hc.y)) return out;
    const bool throughDoors = hero.keys > 0;
    auto walk = [&](int x, int y) {
        if (!(throughDoors ? grid.walkableThroughDoors(x, y) : grid.walkable(x, y))) return false;
        return true;
    };
    const int start = grid.index(hc.x, hc.y);
    st.dist[static_cast<std::size_t>(start)] = 0;
    st.queue.push_back(start);
    for (std::size_t head = 0; head < st.queue.size(); ++head) {
        const int i = st.queue[head];
        const int x = i % w, y = i / w;
        if (i != start && grid.tile(x, y) == Tile::Exit) continue;  // do not path through exits
        for (int k = 0; k < 8; ++k) {
            if (!stepAllowed(walk, x, y, k)) continue;
            const int j = grid.index(x + kNeighbourDx[k], y + kNeighbourDy[k]);
            if (st.dist[static_cast<std::size_t>(j)] >= 0) continue;
            st.dist[static_cast<std::size_t>(j)] = st.dist[static_cast<std::size_t>(i)] + 1;
            st.parent[static_cast<std::size_t>(j)] = i;
            st.queue.push_back(j);
        }
    }

    // Pick the goal: the cheapest pickup by path length, weighted by what the hero needs now.
    float best = 1e30f;
    int bestCell = -1;
    std::int32_t bestKind = -1;
    Vec2 bestPos{};
    for (std::uint32_t i = 0; i < world.entityCapacity(); ++i) {
        if (!world.aliveAt(i)) continue;
        const EntityKind k = world.kindAt(i);
        if (!(kPickupKinds & kindBit(k))) continue;
        const Vec2 p = world.positionAt(i);
        const CellPos c = World::cellOf(p);
        if (!grid.inside(c.x, c.y)) continue;
        const int d = st.dist[static_cast<std::size_t>(grid.index(c.x, c.y))];
        if (d < 0) continue;
        float cost = static_cast<float>(d);
        switch (k) {
            case EntityKind::Food:
                if (hero.health > P.heroMaxHealth - P.foodHealth / 2) continue;  // would waste it
                cost *= hero.health < P.heroHealth / 2 ? 0.25f : 1.5f;
                break;
            case EntityKind::Key: cost *= hero.keys == 0 ? 0.8f : 1.5f; break;
            case EntityKind::Potion: cost *= 1.2f; break;
            default: break;
        }
        if (k == static_cast<EntityKind>(st.goalKind) && c == st.goal) cost *= 0.8f;  // hysteresis: no dithering
        if (cost < best) {
            best = cost;
            bestCell = grid.index(c.x, c.y);
            bestKind = static_cast<std::int32_t>(k);
            bestPos = p;
        }
    }
    // The exit when nothing is left, or when the clock says so.
    int exitCell = -1;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const int i = grid.index(x, y);
            if (grid.tile(x, y) == Tile::Exit && st.dist[static_cast<std::size_t>(i)] >= 0 &&
                (exitCell < 0 || st.dist[static_cast<std::size_t>(i)] < st.dist[static_cast<std::size_t>(exitCell)]))
                exitCell = i;
        }
    if (exitCell >= 0) {
        const float secondsLeft = P.timeLimit > 0 ? P.timeLimit - static_cast<float>(world.tickCount()) * kTickSeconds : 1e9f;
        const float secondsToExit = static_cast<float>(st.dist[static_cast<std::size_t>(exitCell)]) / P.heroSpeed * 1.5f + 5.0f;
        if (bestCell < 0 || secondsLeft < secondsToExit) {
            bestCell = exitCell;
            bestKind = kExitGoal;
            bestPos = World::cellCenter({exitCell % w, exitCell / w});
        }
    }
    if (bestCell < 0) {
        st.goalKind = -1;
        return out;  // nothing reachable: hold position (and keep shooting, above)
    }
    st.goalKind = bestKind;
    st.goal = {bestCell % w, bestCell / w};

    // Follow the path: aim at the centre of the first cell on it (or the item itself when there).
    Vec2 aim = bestPos;
    if (bestCell != start) {
        int c = bestCell;
        while (st.parent[static_cast<std::size_t>(c)] != start && st.parent[static_cast<std::size_t>(c)] >= 0)
            c = st.parent[static_cast<std::size_t>(c)];
        aim = World::cellCenter({c % w, c / w});
    }
    out.move = quantize(aim.x - hero.position.x, aim.y - hero.position.y);
    return out;
}

}  // namespace deixis::game
