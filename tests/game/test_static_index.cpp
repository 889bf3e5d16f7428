// Tests that World's query index and state-hash cache are invisible: same answers as Box2D, same hashes as from scratch.
#include <catch2/catch.hpp>

#include <algorithm>
#include <bit>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "scenarios/arena.hpp"
#include "npc/npc_system.hpp"
#include "core/rng.hpp"
#include "world/static_index.hpp"
#include "world/world.hpp"
#include "sim_fixture.hpp"

namespace deixis::game {
namespace {

using testing::levelFrom;
using testing::readSource;
using testing::thinking;

/// A random hero that also goes out of its way to shove ice: it often walks toward the nearest block,
/// and when a resting block is in a 4-neighbour cell it sometimes turns to it and presses use on the
/// next tick (the push happens on the press).
/// It asks Box2D (the reference), never the index under test, what is around.
class HeroDriver {
public:
    explicit HeroDriver(std::uint64_t seed) : rng_(seed, 0x5eed) {}

    TickInput next(const World& world) {
        TickInput in;
        if (pushNext_) {
            pushNext_ = false;
            in.buttons = TickInput::kUse;
            return in;
        }
        const CellPos hc = World::cellOf(world.hero().position);
        const std::uint8_t dirs[4] = {1, 3, 5, 7};
        const int dx[4] = {1, 0, -1, 0}, dy[4] = {0, 1, 0, -1};
        const std::uint32_t start = rng_.below(4);
        for (std::uint32_t n = 0; n < 4; ++n) {
            const std::uint32_t k = (start + n) % 4;
            const CellPos bc{hc.x + dx[k], hc.y + dy[k]};
            if (!world.grid().occupied(bc.x, bc.y)) continue;
            world.queryRadiusBox2D(World::cellCenter(bc), 0.2f, kindBit(EntityKind::Block), near_);
            if (near_.empty() || (world.flagsAt(near_.front().id.index) & kFlagSliding)) continue;
            if (rng_.below(3) != 0) break;
            in.move = dirs[k];  // face it this tick, push on the next
            pushNext_ = true;
            return in;
        }
        if (--hold_ <= 0) {
            move_ = static_cast<std::uint8_t>(rng_.below(9));
            hold_ = 4 + static_cast<int>(rng_.below(40));
            // Half the time head for the nearest resting block instead, so pushes happen everywhere.
            const Vec2 hp = world.hero().position;
            world.queryRadiusBox2D(hp, 6.0f, kindBit(EntityKind::Block), near_);
            for (const Neighbor& n : near_) {
                if (rng_.below(2) == 0 || (world.flagsAt(n.id.index) & kFlagSliding)) break;
                const Vec2 bp = world.positionAt(n.id.index);
                const float ex = bp.x - hp.x, ey = bp.y - hp.y;
                move_ = std::fabs(ex) >= std::fabs(ey) ? (ex > 0 ? 1 : 5) : (ey > 0 ? 3 : 7);
                hold_ = 2 + static_cast<int>(rng_.below(10));
                break;
            }
        }
        in.move = move_;
        if (rng_.below(10) == 0) in.buttons |= TickInput::kFire;
        if (rng_.below(25) == 0) in.buttons |= TickInput::kUse;
        return in;
    }

private:
    Rng rng_;
    std::uint8_t move_ = 0;
    int hold_ = 0;
    bool pushNext_ = false;
    std::vector<Neighbor> near_;
};

Level shippedLevel(const std::string& name) { return levelFrom(readSource("levels/" + name), name); }


bool sameNeighbor(const Neighbor& a, const Neighbor& b) {
    return a.id == b.id && a.kind == b.kind && std::bit_cast<std::uint32_t>(a.distance) == std::bit_cast<std::uint32_t>(b.distance);
}

/// The first difference between two query results (id, kind, distance bit pattern), for the failure message.
std::string firstDifference(const std::vector<Neighbor>& got, const std::vector<Neighbor>& want) {
    // (ostringstream rather than string concatenation: GCC 12 warns falsely on `"lit" + std::string`.)
    std::ostringstream s;
    auto show = [&s](const Neighbor& n) {
        s << '#' << n.id.index << 'g' << n.id.generation << ' ' << entityKindName(n.kind) << " d=" << n.distance;
    };
    for (std::size_t i = 0; i < std::max(got.size(), want.size()); ++i) {
        if (i >= got.size()) {
            s << "missing [" << i << "] ";
            show(want[i]);
            break;
        }
        if (i >= want.size()) {
            s << "extra [" << i << "] ";
            show(got[i]);
            break;
        }
        if (!sameNeighbor(got[i], want[i])) {
            s << "at [" << i << "] got ";
            show(got[i]);
            s << ", Box2D ";
            show(want[i]);
            break;
        }
    }
    return s.str();
}

/// What the query checks saw, so a test can insist the interesting cases really happened.
struct Coverage {
    long queries = 0;
    long found = 0;         // results over all queries
    long slidingFound = 0;  // of which sliding blocks
    long offCentreLoot = 0; // treasure found away from a cell centre (spawned like a thief's loot)
    long slidingKilled = 0; // sliding blocks killed by request (they leave the sliding list, not the index)
};

/// Compares queryRadius with the Box2D reference for many random centres, radii and kind masks, plus
/// centres on entities (radius 0 and radius = the distance to another entity: the d2 == r2 edge) and
/// with `wholeMap`, one query over the whole map (every entity's membership and position at once).
void checkQueries(const World& world, Rng& rng, Coverage& cov, const char* phase, bool wholeMap) {
    static std::vector<Neighbor> got, want;
    std::vector<std::uint32_t> live;
    for (std::uint32_t i = 0; i < world.entityCapacity(); ++i)
        if (world.aliveAt(i)) live.push_back(i);
    const float w = static_cast<float>(world.width()), h = static_cast<float>(world.height());
    auto one = [&](Vec2 c, float r, KindMask kinds) {
        world.queryRadius(c, r, kinds, got);
        world.queryRadiusBox2D(c, r, kinds, want);
        // The message is built only on a mismatch: this runs a few hundred thousand times.
        if (got.size() != want.size() || !std::equal(got.begin(), got.end(), want.begin(), sameNeighbor))
            FAIL(phase << " tick " << world.tickCount() << " centre (" << c.x << ", " << c.y << ") radius " << r
                       << " kinds 0x" << std::hex << kinds << std::dec << ": " << firstDifference(got, want));
        ++cov.queries;
        cov.found += static_cast<long>(got.size());
        for (const Neighbor& n : got) {
            if (n.kind == EntityKind::Block && (world.flagsAt(n.id.index) & kFlagSliding)) ++cov.slidingFound;
            if (n.kind == EntityKind::Treasure) {
                const Vec2 p = world.positionAt(n.id.index);
                if (!(p == World::cellCenter(World::cellOf(p)))) ++cov.offCentreLoot;
            }
        }
    };
    auto randomKinds = [&]() -> KindMask {
        switch (rng.below(4)) {
            case 0: return kAllKinds;
            case 1: return kindBit(static_cast<EntityKind>(rng.below(kEntityKindCount)));
            case 2: return rng.below(kAllKinds + 1);
            default: return kAllKinds & ~(kindBit(EntityKind::Hero) | kindBit(EntityKind::Monster) | kindBit(EntityKind::Bolt));
        }
    };
    for (int q = 0; q < 12; ++q) {
        const Vec2 c{-2.0f + rng.unit() * (w + 4.0f), -2.0f + rng.unit() * (h + 4.0f)};
        one(c, rng.unit() * 12.0f, randomKinds());
    }
    for (int q = 0; q < 6 && !live.empty(); ++q) {
        const Vec2 c = world.positionAt(live[rng.below(static_cast<std::uint32_t>(live.size()))]);
        const Vec2 o = world.positionAt(live[rng.below(static_cast<std::uint32_t>(live.size()))]);
        const float dx = o.x - c.x, dy = o.y - c.y;
        one(c, 0.0f, randomKinds());
        one(c, std::sqrt(dx * dx + dy * dy), randomKinds());
        one(c, rng.unit() * 9.0f, randomKinds());
    }
    one(world.hero().position, 8.0f, kAllKinds);
    if (wholeMap) one({w * 0.5f, h * 0.5f}, w + h, kAllKinds);
}

/// What a controller may do between act and physics, at random: spawn pickups anywhere (off the cell
/// grid, as a shot thief's loot), eggs on free cells, and kill any entity but the hero (sliding
/// blocks included). Returns whether it asked for a sliding block's death.
bool poke(World& world, Rng& rng) {
    const float w = static_cast<float>(world.width()), h = static_cast<float>(world.height());
    const EntityKind pickups[4] = {EntityKind::Treasure, EntityKind::Food, EntityKind::Key, EntityKind::Potion};
    world.requestSpawn(pickups[rng.below(4)], MonsterKind::Grunt, {1.0f + rng.unit() * (w - 2.0f), 1.0f + rng.unit() * (h - 2.0f)});
    const CellPos c{static_cast<int>(rng.below(static_cast<std::uint32_t>(world.width()))),
                    static_cast<int>(rng.below(static_cast<std::uint32_t>(world.height())))};
    if (rng.below(4) == 0 && world.grid().walkable(c.x, c.y)) world.requestSpawn(EntityKind::Egg, MonsterKind::SnoBee, World::cellCenter(c));
    const std::uint32_t victim = rng.below(world.entityCapacity());
    if (world.aliveAt(victim)) world.requestKill(world.idAt(victim));
    if (rng.below(2) == 0)
        for (std::uint32_t i = 0; i < world.entityCapacity(); ++i)
            if (world.aliveAt(i) && world.kindAt(i) == EntityKind::Block && (world.flagsAt(i) & kFlagSliding)) {
                world.requestKill(world.idAt(i));
                return true;
            }
    return false;
}

/// Runs `ticks` ticks, checking queries where the game makes them: after applyInput (perception in
/// sense), after physics (spawns flushed, bodies stepped) and after the whole tick; pokes between act
/// and physics, as an NPC's requests would land.
Coverage runQueryChecks(Simulation& sim, int ticks, std::uint64_t seed, bool poking) {
    struct Checks final : TickObserver {
        World& world;
        Rng rng;
        bool poking;
        int tick = 0;
        Coverage cov;
        Checks(World& w, std::uint64_t seed, bool p) : world(w), rng(seed * 7919 + 13, 0xface), poking(p) {}
        void phaseDone(TickPhase phase) override {
            switch (phase) {
                case TickPhase::Input: checkQueries(world, rng, cov, "after input", false); break;
                case TickPhase::Act:
                    if (poking && tick % 4 == 0 && poke(world, rng)) ++cov.slidingKilled;
                    break;
                case TickPhase::Physics: checkQueries(world, rng, cov, "after physics", false); break;
                case TickPhase::Hash: checkQueries(world, rng, cov, "after tick", true); break;
                default: break;
            }
        }
    } checks(sim.world(), seed, poking);
    HeroDriver hero(seed);
    std::vector<EntityId> scan;
    const World& world = sim.world();
    for (int t = 0; t < ticks && sim.outcome() == Outcome::Running; ++t) {
        checks.tick = t;
        sim.tick(hero.next(world), &checks);
        // monsters() is maintained by sorted insertion: it must equal a slot-order scan.
        scan.clear();
        for (std::uint32_t i = 0; i < world.entityCapacity(); ++i)
            if (world.aliveAt(i) && world.kindAt(i) == EntityKind::Monster) scan.push_back(world.idAt(i));
        REQUIRE(world.monsters() == scan);
    }
    return checks.cov;
}

TEST_CASE("StaticIndex: queries equal a brute-force scan under random inserts, moves and removals", "[static_index]") {
    Rng rng(42, 1);
    const int w = 37, h = 21;  // not multiples of the chunk side
    StaticIndex index(w, h);
    struct Item {
        bool in = false;
        std::uint32_t generation = 0;
        std::uint8_t kind = 0;
        float x = 0, y = 0;
    };
    std::vector<Item> items(300);
    std::vector<std::uint32_t> got, want;
    for (int step = 0; step < 4000; ++step) {
        const std::uint32_t i = rng.below(static_cast<std::uint32_t>(items.size()));
        Item& it = items[i];
        if (it.in && rng.below(2) == 0) {
            // A move: often a small step (mostly within the chunk), sometimes a jump across the map.
            if (rng.below(3) == 0) {
                it.x = -3.0f + rng.unit() * (w + 6.0f);
                it.y = -3.0f + rng.unit() * (h + 6.0f);
            } else {
                it.x += rng.unit() - 0.5f;
                it.y += rng.unit() - 0.5f;
            }
            index.move(i, it.x, it.y);
            REQUIRE(index.record(i).x == it.x);
            REQUIRE(index.record(i).y == it.y);
            REQUIRE(index.record(i).generation == it.generation);
        } else if (it.in) {
            REQUIRE(index.remove(i));
            REQUIRE_FALSE(index.remove(i));
            it.in = false;
        } else {
            // Some positions outside the map: they go to the edge chunks and must still be found.
            it = {true, it.generation + 1, static_cast<std::uint8_t>(rng.below(kEntityKindCount)),
                  -3.0f + rng.unit() * (w + 6.0f), -3.0f + rng.unit() * (h + 6.0f)};
            index.insert(i, it.generation, it.kind, it.x, it.y);
            REQUIRE(index.record(i).generation == it.generation);
        }
        REQUIRE(index.contains(i) == it.in);
        const float cx = -5.0f + rng.unit() * (w + 10.0f), cy = -5.0f + rng.unit() * (h + 10.0f);
        const float r = rng.below(20) == 0 ? INFINITY : rng.unit() * 15.0f;
        const std::uint32_t kinds = rng.below(kAllKinds + 1);
        got.clear();
        index.forEachWithin(cx, cy, r, kinds, [&](const StaticIndex::Record& rec, float d) {
            REQUIRE(rec.generation == items[rec.index].generation);
            const float dx = rec.x - cx, dy = rec.y - cy;
            REQUIRE(std::bit_cast<std::uint32_t>(d) == std::bit_cast<std::uint32_t>(std::sqrt(dx * dx + dy * dy)));
            got.push_back(rec.index);
        });
        want.clear();
        std::size_t count = 0;
        for (std::uint32_t k = 0; k < items.size(); ++k) {
            const Item& e = items[k];
            if (!e.in) continue;
            ++count;
            const float dx = e.x - cx, dy = e.y - cy;
            if ((kinds >> e.kind & 1u) && dx * dx + dy * dy <= r * r) want.push_back(k);
        }
        std::sort(got.begin(), got.end());
        REQUIRE(got == want);
        REQUIRE(index.size() == count);
    }
}

TEST_CASE("queryRadius equals the Box2D reference in random arenas with thinking NPCs", "[static_index][world]") {
    struct Case {
        int npcs, objects;
        std::uint64_t seed;
    };
    const Case cases[] = {{40, 300, 1}, {120, 1200, 2}, {20, 2500, 3}};
    Coverage total;
    int pushes = 0;
    for (const Case& c : cases) {
        ArenaSpec spec;
        spec.npcs = c.npcs;
        spec.worldObjects = c.objects;
        spec.seed = c.seed;
        auto sim = thinking(buildArena(spec));
        INFO("arena npcs " << c.npcs << " objects " << c.objects << " seed " << c.seed);
        const Coverage cov = runQueryChecks(*sim, 300, c.seed, true);
        total.queries += cov.queries;
        total.found += cov.found;
        total.slidingFound += cov.slidingFound;
        total.offCentreLoot += cov.offCentreLoot;
        total.slidingKilled += cov.slidingKilled;
        pushes += sim->stats().blocksPushed;  // (a hero mobbed by grunts may not reach any block)
    }
    CHECK(total.found > total.queries);  // the comparisons were mostly about non-empty answers
    CHECK(pushes > 0);
    CHECK(total.slidingFound > 0);       // sliding blocks were in range and compared
    CHECK(total.offCentreLoot > 0);      // loot dropped by a shot thief, off the cell grid
    CHECK(total.slidingKilled > 0);
}

TEST_CASE("queryRadius equals the Box2D reference on the shipped levels", "[static_index][world]") {
    // icefield: pushes, sliding, crushed eggs and sno-bees; dungeon: generators, doors, keys, thieves.
    for (const char* name : {"icefield.lvl", "dungeon.lvl", "tutorial.lvl"}) {
        INFO(name);
        auto sim = thinking(shippedLevel(name));
        const Coverage cov = runQueryChecks(*sim, 900, 11, false);
        CHECK(cov.found > cov.queries);
        if (std::string(name) == "icefield.lvl") {
            CHECK(sim->stats().blocksPushed > 0);
            CHECK(cov.slidingFound > 0);
        }
    }
}

TEST_CASE("things at rest add no Box2D bodies: the step walks moving things and a few chunk bodies", "[static_index][world]") {
    // 25% of the objects are ice blocks: as bodies of their own they would be hundreds, then thousands.
    int bodies[2] = {};
    for (const int size : {0, 1}) {
        ArenaSpec spec;
        spec.npcs = 50;
        spec.worldObjects = size == 0 ? 1000 : 20000;
        spec.seed = 4;
        const Level level = buildArena(spec);
        auto sim = thinking(level);
        testing::run(*sim, 30);
        const int movers = 1 + static_cast<int>(sim->world().monsters().size());  // hero and monsters
        const int chunks = ((level.width + 7) / 8) * ((level.height + 7) / 8);    // one per 8 m chunk at most
        bodies[size] = sim->world().box2dBodyCount();
        INFO("objects " << spec.worldObjects << ", bodies " << bodies[size] << ", movers " << movers);
        CHECK(bodies[size] <= 1 + movers + chunks);  // + the walls' body
        CHECK(bodies[size] > 1 + movers);            // the chunks around the monsters have bodies
    }
    INFO("bodies at 1,000 objects: " << bodies[0] << ", at 20,000: " << bodies[1]);
    CHECK(bodies[1] < bodies[0] + 50);  // 4,750 more blocks, far from the monsters: next to no bodies more
}

TEST_CASE("a sliding ice block has a Box2D body of its own only while it slides", "[static_index][world][blocks]") {
    auto sim = thinking(levelFrom("health_drain = 0\nmap:\n##########\n#@=......#\n##########\n"));
    World& world = sim->world();
    const std::uint32_t b = testing::firstOf(world, EntityKind::Block);
    sim->tick({});
    const int resting = world.box2dBodyCount();  // walls, hero, the chunk around them
    sim->tick({0, TickInput::kUse});
    REQUIRE((world.flagsAt(b) & kFlagSliding) != 0);
    CHECK(world.box2dBodyCount() == resting + 1);
    CHECK(world.velocityAt(b).x > 0.0f);
    for (int t = 0; t < 90 && (world.flagsAt(b) & kFlagSliding); ++t) sim->tick({});
    REQUIRE((world.flagsAt(b) & kFlagSliding) == 0);
    CHECK(world.box2dBodyCount() == resting);
    CHECK(world.velocityAt(b).x == 0.0f);
    CHECK(world.positionAt(b).x == 8.5f);
    // Back at rest it is solid again: the hero walking at it stops against it.
    for (int t = 0; t < 120; ++t) sim->tick({1, 0});
    CHECK(world.hero().position.x < 8.0f - world.params().heroRadius + 0.02f);
}

TEST_CASE("far from anything that moves, resting things have no fixtures yet stop what comes at them", "[static_index][world]") {
    const std::string row(46, '.');
    SECTION("a long walk ends against an ice block") {
        auto sim = testing::mindless(levelFrom("health_drain = 0\nmap:\n" + std::string(50, '#') + "\n#@" + row + "=#\n" +
                                               std::string(50, '#') + "\n"));
        World& w = sim->world();
        sim->tick({});
        CHECK(w.box2dBodyCount() == 3);  // walls, hero, the hero's chunk: the block's chunk is far
        for (int t = 0; t < 900; ++t) sim->tick({1, 0});
        CHECK(w.hero().position.x > 47.0f);
        CHECK(w.hero().position.x < 48.0f - w.params().heroRadius + 0.02f);  // against the block in cell 48
    }
    SECTION("a long shot hits a generator") {
        auto sim = testing::mindless(levelFrom("health_drain = 0\nbolt_range = 60\ngenerator_cap = 0\nmap:\n" +
                                               std::string(50, '#') + "\n#@" + row + "G#\n" + std::string(50, '#') + "\n"));
        World& w = sim->world();
        const std::uint32_t g = testing::firstOf(w, EntityKind::Generator);
        const std::int32_t health = w.healthAt(g);
        sim->tick({1, 0});                              // face east
        sim->tick({0, TickInput::kFire});               // one bolt, 46 m to fly
        CHECK(w.box2dBodyCount() == 4);                 // walls, hero, the bolt, the hero's chunk
        for (int t = 0; t < 300; ++t) sim->tick({});
        CHECK(w.healthAt(g) == health - w.params().boltDamage);
    }
    SECTION("a shot at the fastest bolt_speed a level may set hits a generator too") {
        auto sim = testing::mindless(levelFrom("health_drain = 0\nbolt_range = 60\nbolt_speed = 100\ngenerator_cap = 0\nmap:\n" +
                                               std::string(50, '#') + "\n#@" + row + "G#\n" + std::string(50, '#') + "\n"));
        World& w = sim->world();
        const std::uint32_t g = testing::firstOf(w, EntityKind::Generator);
        const std::int32_t health = w.healthAt(g);
        sim->tick({1, 0});
        sim->tick({0, TickInput::kFire});
        for (int t = 0; t < 120; ++t) sim->tick({});
        CHECK(w.healthAt(g) == health - w.params().boltDamage);
    }
    SECTION("line of sight sees resting ice whose chunk has no fixtures") {
        const std::string wall(50, '#'), open(48, '.');
        auto sim = testing::mindless(levelFrom("health_drain = 0\nmap:\n" + wall + "\n#@" + open.substr(1) + "#\n#" +
                                               open.substr(0, 23) + "=" + open.substr(24) + "#\n#" + open + "#\n" + wall + "\n"));
        World& w = sim->world();
        sim->tick({});
        REQUIRE(w.box2dBodyCount() == 3);
        const std::uint32_t b = testing::firstOf(w, EntityKind::Block);
        REQUIRE(w.positionAt(b).x == 24.5f);
        CHECK_FALSE(w.lineOfSight({20.5f, 2.5f}, {28.5f, 2.5f}));
        CHECK(w.lineOfSight({20.5f, 2.5f}, {28.5f, 2.5f}, b));
        CHECK(w.lineOfSight({20.5f, 3.5f}, {28.5f, 3.5f}));
        CHECK_FALSE(w.lineOfSight({24.5f, 1.5f}, {24.5f, 3.5f}));  // across it
    }
}

/// Ticks phase by phase, comparing the cached state hash with a from-scratch one after every phase
/// (each stateHash call also refreshes the cache, so a write that forgets to invalidate shows up at
/// the next comparison whatever phase it happens in).
void checkHashCache(Simulation& sim, int ticks, std::uint64_t seed, bool poking) {
    struct Checks final : TickObserver {
        Simulation& sim;
        Rng rng;
        bool poking;
        int tick = 0;
        Checks(Simulation& s, std::uint64_t seed, bool p) : sim(s), rng(seed + 1, 0xbeef), poking(p) {}
        void phaseDone(TickPhase phase) override {
            if (phase == TickPhase::Act && poking && tick % 4 == 0) poke(sim.world(), rng);
            if (phase == TickPhase::Hash) REQUIRE(sim.lastHash() == sim.stateHashUncached());
            else REQUIRE(sim.stateHash() == sim.stateHashUncached());
        }
    } checks(sim, seed, poking);
    HeroDriver hero(seed);
    for (int t = 0; t < ticks && sim.outcome() == Outcome::Running; ++t) {
        INFO("tick " << sim.tickCount());
        checks.tick = t;
        sim.tick(hero.next(sim.world()), &checks);
    }
}

TEST_CASE("cached stateHash equals a from-scratch hash every phase of every tick", "[static_index][hash]") {
    for (const char* name : {"tutorial.lvl", "dungeon.lvl", "icefield.lvl"}) {
        INFO(name);
        auto sim = thinking(shippedLevel(name));
        checkHashCache(*sim, 2000, 5, false);
        if (std::string(name) == "icefield.lvl") CHECK(sim->stats().blocksPushed > 0);
    }
    // An arena with thieves, spawns and kills by request; pushes happen too unless grunts mob the hero.
    ArenaSpec spec;
    spec.npcs = 150;
    spec.worldObjects = 1500;
    spec.seed = 9;
    auto arena = thinking(buildArena(spec));
    checkHashCache(*arena, 1000, 6, true);
    CHECK(arena->stats().monstersKilled > 0);
}

TEST_CASE("cached stateHash sees NPC writes to resting entities", "[static_index][hash]") {
    auto sim = thinking(shippedLevel("tutorial.lvl"));
    World& world = sim->world();
    const std::uint32_t t = testing::firstOf(world, EntityKind::Treasure);
    REQUIRE(t != EntityId::kNone);
    const std::uint64_t before = sim->stateHash();  // caches the treasure's hash
    world.setFlags(world.idAt(t), kFlagAfraid, 0);
    const std::uint64_t flagged = sim->stateHash();
    CHECK(flagged != before);
    CHECK(flagged == sim->stateHashUncached());
    world.setFacing(world.idAt(t), {0, 1});
    const std::uint64_t turned = sim->stateHash();
    CHECK(turned != flagged);
    CHECK(turned == sim->stateHashUncached());
    world.setFlags(world.idAt(t), 0, kFlagAfraid);
    world.setFacing(world.idAt(t), {1, 0});
    CHECK(sim->stateHash() == before);
    // The hurt flash is cleared by mechanics() on every slot without invalidating: a hurt entity must
    // not be cached.
    world.setFlags(world.idAt(t), kFlagHurt, 0);
    CHECK(sim->stateHash() == sim->stateHashUncached());
    sim->tick({});
    CHECK((world.flagsAt(t) & kFlagHurt) == 0);
    CHECK(sim->lastHash() == sim->stateHashUncached());
}

}  // namespace
}  // namespace deixis::game
