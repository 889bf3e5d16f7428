// The autopilot hero: shoots what it sees, pushes ice at sno-bees, follows a planned path to the best pickup, then the exit.
#include "input/autopilot.hpp"

#include <algorithm>
#include <cmath>

namespace deixis::game {

namespace {

constexpr float kTan22_5 = 0.41421356f;     // boundary between a straight and a diagonal direction
constexpr int kPlanRadius = kAutopilotPlanRadius;
constexpr std::uint64_t kStyleStream = 0x5171e5ull;  // the stream a seed's style is drawn from
constexpr int kStuckTicks = 90;             // ticks in one cell while heading somewhere before a sidestep
constexpr int kSidestepTicks = 20;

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

/// Shooting: turn to face a visible monster (or generator) in range, then fire while it stays roughly
/// in the line of fire. Returns true when it filled `out`.
bool shoot(const World& world, AutopilotState& st, const HeroView& hero, TickInput& out) {
    if (hero.poweredTicks > 0) return false;  // powered: trample instead of shooting
    const KindMask kinds = kindBit(EntityKind::Monster) |
                           (st.style.shootGenerators ? kindBit(EntityKind::Generator) | kindBit(EntityKind::Egg) : 0);
    world.queryRadius(hero.position, st.style.shootRange, kinds, st.nearby);
    int checked = 0;
    for (const Neighbor& n : st.nearby) {
        if (++checked > st.style.shotChecks) break;  // a few line-of-sight casts per tick at most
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

/// Whether a sno-bee stands down the lane from cell `from` (exclusive) in direction (dx, dy), up to
/// 8 cells, with open floor until it. `monsters` holds the monsters near the hero.
bool snoBeeDownLane(const World& world, const std::vector<Neighbor>& monsters, CellPos from, int dx, int dy) {
    for (int d = 1; d <= 8; ++d) {
        const int x = from.x + dx * d, y = from.y + dy * d;
        if (!world.grid().walkable(x, y)) return false;
        for (const Neighbor& m : monsters)
            if (world.monsterKindAt(m.id.index) == MonsterKind::SnoBee && World::cellOf(world.positionAt(m.id.index)) == CellPos{x, y})
                return true;
    }
    return false;
}

/// Pengo move: a resting ice block right next to the hero, with a sno-bee further along that row or
/// column and nothing in between, gets pushed.
bool pushBlock(const World& world, AutopilotState& st, const HeroView& hero, TickInput& out) {
    const Grid& grid = world.grid();
    const CellPos hc = World::cellOf(hero.position);
    const std::uint8_t dirs[4] = {1, 3, 5, 7};
    const int ddx[4] = {1, 0, -1, 0}, ddy[4] = {0, 1, 0, -1};
    bool candidate[4] = {};
    bool any = false;
    for (int k = 0; k < 4; ++k) {
        if (!grid.occupied(hc.x + ddx[k], hc.y + ddy[k])) continue;
        world.queryRadius(World::cellCenter({hc.x + ddx[k], hc.y + ddy[k]}), 0.2f, kindBit(EntityKind::Block), st.nearby);
        candidate[k] = !st.nearby.empty() && !(world.flagsAt(st.nearby.front().id.index) & kFlagSliding);
        any = any || candidate[k];
    }
    if (!any) return false;
    // The lanes reach 9 cells from the hero's cell: one query finds every monster that could be in them.
    world.queryRadius(hero.position, 10.5f, kindBit(EntityKind::Monster), st.nearby);
    for (int k = 0; k < 4; ++k) {
        if (!candidate[k] || !snoBeeDownLane(world, st.nearby, {hc.x + ddx[k], hc.y + ddy[k]}, ddx[k], ddy[k])) continue;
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

/// A short sidestep in a random direction after standing in one cell too long while heading
/// somewhere. Returns true when it filled `out`.
bool unstick(AutopilotState& st, CellPos hc, TickInput& out) {
    if (hc == st.lastCell && st.goalKind >= 0)
        ++st.stuckTicks;
    else
        st.stuckTicks = 0;
    if (hc != st.lastCell) ++st.walkedSinceExitCheck;
    st.lastCell = hc;
    if (st.unstickTicks > 0) {
        --st.unstickTicks;
        out.move = st.unstickDir;
        return true;
    }
    if (st.stuckTicks <= kStuckTicks) return false;
    st.stuckTicks = 0;
    st.unstickTicks = kSidestepTicks;
    st.unstickDir = static_cast<std::uint8_t>(st.rng.below(8) + 1);
    st.path.clear();  // the plan got it stuck: make a new one afterwards
    out.move = st.unstickDir;
    return true;
}

// --- Planning ----------------------------------------------------------------------------------------

/// One goal a plan considers.
struct Pick {
    bool found = false;
    bool exit = false;
    float cost = 1e30f;
    int rank = 0;  // place of its kind in style.preference (ties)
    EntityKind kind = EntityKind::Treasure;
    EntityId id;
    CellPos cell;
    Vec2 pos;
};

bool hungry(const AutopilotStyle& s, const HeroView& hero, const GameParams& P) {
    return static_cast<float>(hero.health) < s.eatBelow * static_cast<float>(P.heroHealth);
}

/// The path-cost weight of a pickup kind for this hero now; negative when it is not worth a trip.
float weightOf(const AutopilotStyle& s, const HeroView& hero, const GameParams& P, EntityKind kind) {
    switch (kind) {
        case EntityKind::Food:
            if (hero.health > P.heroMaxHealth - P.foodHealth / 2) return -1;  // would waste it
            return hungry(s, hero, P) ? s.hungryFoodWeight : s.foodWeight;
        case EntityKind::Key: return hero.keys == 0 ? s.keyWeight : s.spareKeyWeight;
        case EntityKind::Potion: return s.potionWeight;
        case EntityKind::Treasure: return s.treasureWeight;
        default: return -1;
    }
}

/// Weighs the pickup in slot `index` by its path length in st.field and keeps it in `best` if cheaper.
void consider(const World& world, AutopilotState& st, const HeroView& hero, std::uint32_t index, Pick& best) {
    const EntityKind kind = world.kindAt(index);
    const Vec2 p = world.positionAt(index);
    const CellPos c = World::cellOf(p);
    const std::uint16_t d = st.field.at(c.x, c.y);
    const float weight = weightOf(st.style, hero, world.params(), kind);
    if (d == DistanceField::kUnreachable || weight < 0) return;
    float cost = static_cast<float>(d) * weight;
    if (st.style.roam > 0) {
        const float dx = p.x - hero.position.x, dy = p.y - hero.position.y;
        const float len = std::sqrt(dx * dx + dy * dy);
        if (len > 1e-3f) cost *= 1.0f - st.style.roam * (dx * st.style.heading.x + dy * st.style.heading.y) / len;
    }
    if (world.idAt(index) == st.goalId) cost *= st.style.stickiness;  // no dithering between two goals
    if (st.style.jitter > 0) cost *= 1.0f + st.style.jitter * (st.rng.unit() - 0.5f);
    const int rank = static_cast<int>(std::find(st.style.preference.begin(), st.style.preference.end(), kind) -
                                      st.style.preference.begin());
    if (best.found && !(cost < best.cost || (cost == best.cost && rank < best.rank))) return;
    best = {true, false, cost, rank, kind, world.idAt(index), c, p};
}

/// The BFS of a plan: from the hero's cell over `window` (empty = the whole map), through doors when it
/// holds a key, never through an exit, and (keepAway) around the monsters near the hero.
void search(const World& world, AutopilotState& st, const HeroView& hero, CellPos hc, CellRect window, bool keepAway) {
    FieldSpec spec;
    spec.window = window;
    spec.throughDoors = hero.keys > 0;
    spec.stopAtExits = true;
    st.field.prepare(world.grid(), spec);
    const int a = st.style.keepAway;
    if (keepAway && a > 0) {
        world.queryRadius(hero.position, static_cast<float>(kPlanRadius) * 1.5f, kindBit(EntityKind::Monster), st.nearby);
        for (const Neighbor& m : st.nearby) {
            const CellPos mc = World::cellOf(world.positionAt(m.id.index));
            for (int dy = -a; dy <= a; ++dy)
                for (int dx = -a; dx <= a; ++dx)
                    if (CellPos{mc.x + dx, mc.y + dy} != hc) st.field.block(mc.x + dx, mc.y + dy);
        }
    }
    st.sources.assign(1, hc);
    st.field.spread(st.sources);
}

/// BFS steps to the nearest exit in st.field, or kUnreachable.
std::uint16_t exitSteps(AutopilotState& st) {
    std::uint16_t best = DistanceField::kUnreachable;
    for (const CellPos& e : st.exits) best = std::min(best, st.field.at(e.x, e.y));
    return best;
}

/// Whether the clock says to leave now, `steps` BFS steps from the exit.
bool timeToLeave(const World& world, const AutopilotStyle& s, int steps) {
    const GameParams& P = world.params();
    if (P.timeLimit <= 0 || steps < 0 || steps >= DistanceField::kUnreachable) return false;
    const float secondsLeft = P.timeLimit - static_cast<float>(world.tickCount()) * kTickSeconds;
    return secondsLeft < static_cast<float>(steps) / P.heroSpeed * s.exitMargin + s.exitSlack;
}

/// Whether the clock says to leave for an exit outside the plan's window. The World's shared exit
/// field (no doors; a full-map BFS whenever the grid changed) is read only when an upper bound on the
/// distance, the last reading plus one step per cell walked since, says it might be time. A block
/// that closes a corridor since the reading can make the bound short; doors only ever open.
bool leaveForFarExit(const World& world, AutopilotState& st, CellPos hc) {
    if (world.params().timeLimit <= 0 || st.exits.empty() || world.tickCount() < st.exitRecheckTick) return false;
    if (st.exitSteps >= 0 && !timeToLeave(world, st.style, st.exitSteps + st.walkedSinceExitCheck)) return false;
    const std::uint16_t steps = world.field(FieldTarget::Exit).at(hc.x, hc.y);
    st.walkedSinceExitCheck = 0;
    st.exitSteps = steps == DistanceField::kUnreachable ? -1 : steps;
    if (st.exitSteps < 0) st.exitRecheckTick = world.tickCount() + 300;  // behind doors, or none: look again later
    return timeToLeave(world, st.style, st.exitSteps);
}

/// One plan over `window` (empty = the whole map): the best goal in it, the exit when nothing else is
/// reachable or time runs short. `leave` is set when time runs short but the exit is not in the window.
Pick choose(const World& world, AutopilotState& st, const HeroView& hero, CellPos hc, CellRect window, bool& leave) {
    Pick best;
    // A cautious style first plans around the monsters; when that leaves nothing, it plans straight.
    const int passes = st.style.keepAway > 0 ? 2 : 1;
    for (int pass = 0; pass < passes && !best.found; ++pass) {
        search(world, st, hero, hc, window, pass == 0 && st.style.keepAway > 0);
        if (!window.empty()) {
            // Pickups near the hero come from the world's spatial query; the window's corners lie a
            // little outside its circle, and what lies beyond the window reads as unreachable anyway.
            world.queryRadius(hero.position, static_cast<float>(window.width / 2) * 1.415f + 1.0f, kPickupKinds, st.nearby);
            for (const Neighbor& n : st.nearby) consider(world, st, hero, n.id.index, best);
        } else {
            for (std::uint32_t i = 0; i < world.entityCapacity(); ++i)
                if (world.aliveAt(i) && (kPickupKinds & kindBit(world.kindAt(i)))) consider(world, st, hero, i, best);
        }
        const std::uint16_t steps = exitSteps(st);
        if (steps != DistanceField::kUnreachable && (!best.found || timeToLeave(world, st.style, steps))) {
            CellPos exitCell = hc;
            for (const CellPos& e : st.exits)
                if (st.field.at(e.x, e.y) == steps) {
                    exitCell = e;
                    break;
                }
            best = {true, true, 0, 0, EntityKind::Treasure, EntityId{}, exitCell, World::cellCenter(exitCell)};
        } else if (steps == DistanceField::kUnreachable && !window.empty()) {
            leave = leaveForFarExit(world, st, hc);
        }
    }
    return best;
}

/// Makes `pick` the goal and the field's path to it the plan.
void adopt(const World& world, AutopilotState& st, const HeroView& hero, const Pick& pick) {
    st.goalKind = pick.exit ? kExitGoal : static_cast<std::int32_t>(pick.kind);
    st.goal = pick.cell;
    st.goalId = pick.exit ? EntityId{} : pick.id;
    st.goalPos = pick.pos;
    st.field.pathFrom(pick.cell.x, pick.cell.y, st.path);
    std::reverse(st.path.begin(), st.path.end());
    st.pathStep = 0;
    st.pathGridVersion = world.grid().version();
    st.planKeys = hero.keys;
    st.planHungry = hungry(st.style, hero, world.params());
}

/// Plans: a window around the hero first, a window four times wider when that holds nothing (or the
/// exit is due and out of it), the whole map last. With `keepIfNothingNear`, a plan that is merely
/// due keeps its far goal when the first window holds nothing, instead of searching wider again.
void plan(const World& world, AutopilotState& st, const HeroView& hero, CellPos hc, bool keepIfNothingNear) {
    const Grid& grid = world.grid();
    st.nextPlanTick = world.tickCount() + static_cast<std::uint32_t>(std::max(1, st.style.replanTicks));
    const int radii[2] = {kPlanRadius, 4 * kPlanRadius};
    for (int ring = 0; ring < 3; ++ring) {
        CellRect window;  // empty: the whole map
        if (ring < 2) window = {hc.x - radii[ring], hc.y - radii[ring], 2 * radii[ring] + 1, 2 * radii[ring] + 1};
        const bool wholeMap = ring == 2 || (window.x0 <= 0 && window.y0 <= 0 && window.x0 + window.width >= grid.width() &&
                                            window.y0 + window.height >= grid.height());
        if (wholeMap) window = CellRect{};
        bool leave = false;
        const Pick pick = choose(world, st, hero, hc, window, leave);
        std::uint32_t& searches = ring == 0 ? st.localPlans : wholeMap ? st.mapPlans : st.widePlans;
        ++searches;
        if (pick.found && (!leave || pick.exit || wholeMap)) {
            adopt(world, st, hero, pick);
            return;
        }
        if (ring == 0 && !pick.found && !leave && keepIfNothingNear) return;
        if (wholeMap) break;
    }
    st.goalKind = -1;  // nothing reachable: hold position (and keep shooting) until the next plan
    st.goalId = EntityId{};
    st.path.clear();
}

// --- Following the plan ------------------------------------------------------------------------------

enum class PlanStatus { Valid, Due, Invalid };

/// Whether the path from the hero's position on it to the goal is still open (the grid changed).
bool pathOpen(const Grid& grid, const AutopilotState& st, bool throughDoors) {
    auto open = [&](int x, int y) { return throughDoors ? grid.walkableThroughDoors(x, y) : grid.walkable(x, y); };
    for (std::size_t i = st.pathStep + 1; i < st.path.size(); ++i) {
        const CellPos a = st.path[i - 1], b = st.path[i];
        if (!open(b.x, b.y)) return false;
        if (a.x != b.x && a.y != b.y && !(open(b.x, a.y) && open(a.x, b.y))) return false;
    }
    return true;
}

/// Where the plan stands this tick; finds the hero's cell on the path (it may cut a corner or be
/// knocked back a cell).
PlanStatus checkPlan(const World& world, AutopilotState& st, const HeroView& hero, CellPos hc) {
    if (st.goalKind < 0) return world.tickCount() >= st.nextPlanTick ? PlanStatus::Invalid : PlanStatus::Valid;
    if (st.path.empty()) return PlanStatus::Invalid;
    if (st.goalKind != kExitGoal &&
        (!world.alive(st.goalId) || World::cellOf(world.positionAt(st.goalId.index)) != st.goal))
        return PlanStatus::Invalid;
    const std::size_t from = st.pathStep > 0 ? st.pathStep - 1 : 0;
    const std::size_t to = std::min(st.path.size(), st.pathStep + 4);
    std::size_t i = from;
    while (i < to && st.path[i] != hc) ++i;
    if (i == to) return PlanStatus::Invalid;
    st.pathStep = i;
    if (world.grid().version() != st.pathGridVersion) {
        if (!pathOpen(world.grid(), st, hero.keys > 0)) return PlanStatus::Invalid;
        st.pathGridVersion = world.grid().version();
    }
    if (hero.keys != st.planKeys || hungry(st.style, hero, world.params()) != st.planHungry) return PlanStatus::Due;
    return world.tickCount() >= st.nextPlanTick ? PlanStatus::Due : PlanStatus::Valid;
}

/// Steers along the path: to the centre of the next cell on it, or onto the goal itself at the end.
void follow(const AutopilotState& st, const HeroView& hero, TickInput& out) {
    const Vec2 aim = st.pathStep + 1 < st.path.size() ? World::cellCenter(st.path[st.pathStep + 1]) : st.goalPos;
    out.move = quantize(aim.x - hero.position.x, aim.y - hero.position.y);
}

void findExits(const World& world, AutopilotState& st) {
    const Grid& grid = world.grid();
    st.exits.clear();
    for (int y = 0; y < grid.height(); ++y)
        for (int x = 0; x < grid.width(); ++x)
            if (grid.tile(x, y) == Tile::Exit) st.exits.push_back({x, y});
    st.exitsKnown = true;
}

}  // namespace

AutopilotStyle AutopilotStyle::fromSeed(std::uint64_t seed) {
    AutopilotStyle s;
    if (seed == 0) return s;
    Rng r(seed, kStyleStream);
    // One draw per statement: the order of the draws is the style's definition.
    auto range = [&r](float lo, float hi) { return lo + (hi - lo) * r.unit(); };
    s.eatBelow = range(0.25f, 0.8f);
    s.hungryFoodWeight = range(0.1f, 0.6f);
    s.foodWeight = range(0.8f, 3.0f);
    s.shootRange = range(3.5f, 9.0f);
    s.shotChecks = 2 + static_cast<int>(r.below(7));
    s.shootGenerators = r.below(4) != 0;
    s.treasureWeight = range(0.6f, 1.6f);
    s.keyWeight = range(0.5f, 1.4f);
    s.spareKeyWeight = range(1.2f, 3.0f);
    s.potionWeight = range(0.5f, 2.5f);
    s.keepAway = static_cast<int>(r.below(3));
    s.stickiness = range(0.6f, 0.95f);
    s.jitter = range(0.0f, 0.4f);
    s.replanTicks = 15 + static_cast<int>(r.below(31));
    s.exitMargin = range(1.2f, 2.2f);
    s.exitSlack = range(3.0f, 12.0f);
    s.roam = range(0.0f, 0.6f);
    const float hx = range(-1.0f, 1.0f);
    const float hy = range(-1.0f, 1.0f);
    const float norm = std::sqrt(hx * hx + hy * hy);
    if (norm > 1e-3f) s.heading = {hx / norm, hy / norm};
    for (std::size_t i = s.preference.size(); i > 1; --i)
        std::swap(s.preference[i - 1], s.preference[r.below(static_cast<std::uint32_t>(i))]);
    return s;
}

AutopilotState::AutopilotState(std::uint64_t seed) : style(AutopilotStyle::fromSeed(seed)) {
    rng.reseed(seed, kAutopilotStream);
}

AutopilotState AutopilotState::forPlayer(std::optional<std::uint64_t> seed, int player) {
    AutopilotState st = seed ? AutopilotState(*seed) : AutopilotState{};
    if (player > 0) st.rng.reseed(seed.value_or(0), kAutopilotStream + 2 * static_cast<std::uint64_t>(player));
    return st;
}

TickInput autopilot(const World& world, AutopilotState& st, int player) {
    TickInput out;
    ++st.decisions;
    if (world.outcome() != Outcome::Running) return out;
    if (player < 0 || player >= world.players() || !world.hero(player).alive) return out;
    if (!st.exitsKnown) findExits(world, st);
    const HeroView hero = world.hero(player);
    const CellPos hc = World::cellOf(hero.position);

    if (shoot(world, st, hero, out)) return out;
    if (pushBlock(world, st, hero, out)) return out;
    if (unstick(st, hc, out)) return out;
    if (!world.grid().inside(hc.x, hc.y)) return out;

    PlanStatus status = checkPlan(world, st, hero, hc);
    if (status == PlanStatus::Due && st.goalKind == kExitGoal) status = PlanStatus::Valid;  // once leaving, it leaves
    if (status != PlanStatus::Valid) plan(world, st, hero, hc, status == PlanStatus::Due);
    if (st.goalKind >= 0 && !st.path.empty()) follow(st, hero, out);
    return out;
}

}  // namespace deixis::game
