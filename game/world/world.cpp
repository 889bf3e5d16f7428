// The world's facade: building a level's entities in file order, the phases of a tick, control between ticks, the hash.
#include "world/world.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "level/monster_kinds.hpp"
#include "entity_kinds.hpp"
#include "world_rules.hpp"
#include "world_state.hpp"

namespace deixis::game {

const char* entityKindName(EntityKind kind) { return entityKindDef(kind).name; }

const char* outcomeName(Outcome outcome) {
    switch (outcome) {
        case Outcome::Running: return "running";
        case Outcome::Completed: return "completed";
        case Outcome::Died: return "died";
        case Outcome::TimeUp: return "time_up";
    }
    return "?";
}

namespace {

/// The chunk activation margin for a level's speeds: the fastest mover's step (bolts, the hero,
/// monsters of the fastest kind) plus 0.5 m of reach and 0.5 m of slack, never under kActivationMargin.
float activationMargin(const GameParams& p) {
    float fastest = std::fmax(p.heroSpeed, p.boltSpeed);
    for (const MonsterKindDef& k : kMonsterKinds) fastest = std::fmax(fastest, p.monsterSpeed * k.speedScale);
    return std::fmax(kActivationMargin, 1.0f + fastest * kTickSeconds);
}

EntityKind placedKind(Cell cell) {
    switch (cell) {
        case Cell::Key: return EntityKind::Key;
        case Cell::Treasure: return EntityKind::Treasure;
        case Cell::Food: return EntityKind::Food;
        case Cell::Potion: return EntityKind::Potion;
        case Cell::Block: return EntityKind::Block;
        case Cell::Egg: return EntityKind::Egg;
        case Cell::Monster: return EntityKind::Monster;
        case Cell::Generator: return EntityKind::Generator;
        default: return EntityKind::Door;  // terrain: not placed as an entity
    }
}

}  // namespace

std::vector<CellPos> heroStarts(const Level& level, int players) {
    std::vector<CellPos> out{{level.heroX, level.heroY}};
    for (const auto& [x, y] : level.moreHeroStarts)
        if (static_cast<int>(out.size()) < players) out.push_back({x, y});
    if (static_cast<int>(out.size()) >= players) return out;
    // 0 open, 1 passable but not a start (items, other starts), 2 closed (walls, doors, solid things).
    const auto cells = static_cast<std::size_t>(level.width * level.height);
    std::vector<std::uint8_t> state(cells, 0);
    auto at = [&](int x, int y) { return static_cast<std::size_t>(y * level.width + x); };
    for (int y = 0; y < level.height; ++y)
        for (int x = 0; x < level.width; ++x)
            if (level.tile(x, y) != Tile::Floor) state[at(x, y)] = level.tile(x, y) == Tile::Exit ? 1 : 2;
    for (const Placement& p : level.placements) {
        const EntityKind k = placedKind(p.cell);
        state[at(p.x, p.y)] = entityKindDef(k).blocksWalkers || k == EntityKind::Door ? 2 : 1;
    }
    for (const CellPos c : out) state[at(c.x, c.y)] = 1;
    std::vector<std::uint8_t> seen(cells, 0);
    std::vector<CellPos> todo{out.front()};
    seen[at(out.front().x, out.front().y)] = 1;
    for (std::size_t next = 0; next < todo.size() && static_cast<int>(out.size()) < players; ++next) {
        const CellPos c = todo[next];
        for (int k = 0; k < 4; ++k) {
            const int x = c.x + kNeighbourDx[k], y = c.y + kNeighbourDy[k];
            if (x < 0 || y < 0 || x >= level.width || y >= level.height || seen[at(x, y)] || state[at(x, y)] == 2) continue;
            seen[at(x, y)] = 1;
            todo.push_back({x, y});
            if (state[at(x, y)] == 0 && static_cast<int>(out.size()) < players) out.push_back({x, y});
        }
    }
    return out;
}

World::World(const Level& level, int players) : level_(level), state_(std::make_unique<WorldState>(level_, entities_)) {
    WorldState& w = *state_;
    // Bodies in file order: the heroes in player order, the doors (top row first), then the placements
    // as the file has them.
    for (const CellPos start : heroStarts(level, std::clamp(players, 1, kMaxPlayers))) {
        const std::uint32_t hero = w.create(EntityKind::Hero, MonsterKind::Grunt, cellCenter(start), Cause::Level);
        HeroRow row;
        row.entity = entities_.idAt(hero);
        w.heroes.push_back(row);
    }
    for (int y = level.height - 1; y >= 0; --y)
        for (int x = 0; x < level.width; ++x)
            if (level.tile(x, y) == Tile::Door) w.create(EntityKind::Door, MonsterKind::Grunt, cellCenter({x, y}), Cause::Level);
    for (const Placement& p : level.placements) {
        const EntityKind kind = placedKind(p.cell);
        if (kind == EntityKind::Door) continue;
        const MonsterKind mk = kind == EntityKind::Egg ? MonsterKind::SnoBee : p.kind;
        const std::uint32_t i = w.create(kind, mk, cellCenter({p.x, p.y}), Cause::Level);
        if (kind != EntityKind::Generator) continue;
        // A Tiled object's own interval and cap; unset keeps the level-wide values create set.
        GeneratorRow schedule = entities_.generators()[i];
        if (p.generatorInterval) {
            schedule.interval = std::max(1, secondsToTicks(*p.generatorInterval));
            entities_.setTimer(i, schedule.interval);
        }
        if (p.generatorCap) schedule.cap = *p.generatorCap;
        entities_.setSchedule(i, schedule);
    }
}

World::~World() = default;

void World::assertUnlocked() const { assert(!locked_ && "the world is locked: a parallel part may only read it"); }

// --- Phases --------------------------------------------------------------------------------------------

void World::beginTick() {
    assertUnlocked();
    WorldState& w = *state_;
    w.events.clear();
    // A tool's kills between ticks happen as the tick begins, so their Died events are this tick's.
    for (const EntityId id : w.toolKills)
        if (alive(id)) w.kill(id.index, Cause::Removed, {});
    w.toolKills.clear();
}

void World::applyInput(TickInput input) {
    PlayerInputs inputs{};
    inputs[0] = input;
    applyInputs(inputs);
}

void World::applyInputs(const PlayerInputs& inputs) {
    assertUnlocked();
    // In player order, so two bolts fired in one tick are born in that order.
    for (std::size_t p = 0; p < state_->heroes.size(); ++p)
        if (state_->heroes[p].alive) rules::heroInput(*state_, state_->heroes[p], inputs[p]);
}

int World::playerAt(std::uint32_t index) const {
    const HeroTable& heroes = state_->heroes;
    for (std::size_t p = 0; p < heroes.size(); ++p)
        if (heroes[p].alive && heroes[p].entity.index == index) return static_cast<int>(p);
    return -1;
}

void World::physics(TaskPool* pool) {
    assertUnlocked();
    WorldState& w = *state_;
    rules::updateLod(w, pool);
    w.physics.beginStep(w.tick, activationMargin(w.params), w.heroSlots());
    rules::solveBesideLodMoves(w, pool);  // b2World::Step, and the monsters out of it on the grid
    w.physics.endStep();
    for (const std::uint32_t i : entities_.movers())  // sliding ice has its own list
        if (entities_.kind(i) != EntityKind::Block) w.index.moving.move(i, entities_.position(i).x, entities_.position(i).y);
}

void World::mechanics() {
    assertUnlocked();
    WorldState& w = *state_;
    // Last tick's hurt flash ends, for the few it was set on (a pass over every slot would cost the
    // world's size each tick). A slot reused since holds a new entity: clearing it again is harmless.
    for (const std::uint32_t i : w.hurt) entities_.setFlags(i, 0, kFlagHurt);
    w.hurt.clear();
    for (HeroRow& h : w.heroes) {
        h.hurtBy = Cause::None;
        h.hurtActor = {};
    }
    rules::boltHits(w);
    for (HeroRow& h : w.heroes) rules::heroTouches(w, h);
    rules::updateBlocks(w);
    rules::updateTimers(w);
    rules::updateHeroes(w);
    w.applyBirths();  // the one point where entities appear and slots are freed
    ++w.tick;
    if (w.outcome == Outcome::Running && w.params.timeLimit > 0.0f && static_cast<int>(w.tick) >= secondsToTicks(w.params.timeLimit))
        w.outcome = Outcome::TimeUp;
}

const std::vector<WorldEvent>& World::events() const { return state_->events; }
const Grid& World::grid() const { return state_->grid; }
std::uint32_t World::tickCount() const { return state_->tick; }
Outcome World::outcome() const { return state_->outcome; }
const HeroTable& World::heroes() const { return state_->heroes; }

// --- Control -------------------------------------------------------------------------------------------

Rng& World::rng() {
    assertUnlocked();
    return state_->rng;
}
const Rng& World::rng() const { return state_->rng; }

void World::setVelocity(EntityId id, Vec2 velocity) {
    assertUnlocked();
    if (alive(id)) state_->physics.setVelocity(id.index, velocity);
}

void World::applyForce(EntityId id, Vec2 force) {
    assertUnlocked();
    if (alive(id)) state_->physics.applyForce(id.index, force);
}

void World::setFacing(EntityId id, Vec2 facing) {
    assertUnlocked();
    if (alive(id)) entities_.setFacing(id.index, facing);
}

void World::setFlags(EntityId id, std::uint32_t set, std::uint32_t clear) {
    assertUnlocked();
    if (!alive(id)) return;
    entities_.setFlags(id.index, set, clear);
    if (set & kFlagHurt) state_->hurt.push_back(id.index);  // so that mechanics() clears it like its own
}

void World::requestSpawn(EntityKind kind, MonsterKind monsterKind, Vec2 position) {
    assertUnlocked();
    state_->pendingSpawns.push_back(spawnRequest(kind, monsterKind, position, {}, Cause::None));
}

void World::requestKill(EntityId id) {
    assertUnlocked();
    if (alive(id) && entities_.kind(id.index) != EntityKind::Hero) state_->toolKills.push_back(id);
}

bool World::stealLoot(EntityId thief, EntityId item) {
    assertUnlocked();
    WorldState& w = *state_;
    if (!alive(thief) || entities_.kind(thief.index) != EntityKind::Monster || (entities_.flags(thief.index) & kFlagCarrying))
        return false;
    if (alive(item) && entities_.kind(item.index) == EntityKind::Hero) return robHero(thief, item);
    if (!alive(item) || !(kindBit(entities_.kind(item.index)) & (kindBit(EntityKind::Treasure) | kindBit(EntityKind::Key))))
        return false;
    // The item is gone at once, so a second thief this tick finds it dead.
    w.report(EventKind::LootTaken, Cause::Stolen, item.index, w.actorAt(thief.index));
    entities_.setFlags(thief.index, kFlagCarrying, 0);
    entities_.setLoot(thief.index, entities_.kind(item.index));
    w.kill(item.index, Cause::Stolen, w.actorAt(thief.index));
    return true;
}

int World::joinPlayer() {
    assertUnlocked();
    WorldState& w = *state_;
    if (w.heroes.size() >= static_cast<std::size_t>(kMaxPlayers) || w.outcome != Outcome::Running) return -1;
    const auto anchor = std::find_if(w.heroes.begin(), w.heroes.end(), [](const HeroRow& h) { return h.alive; });
    if (anchor == w.heroes.end()) return -1;
    const std::optional<CellPos> cell = freeCellNear(cellOf(entities_.position(anchor->entity.index)));
    if (!cell) return -1;
    const std::uint32_t hero = w.create(EntityKind::Hero, MonsterKind::Grunt, cellCenter(*cell), Cause::Joined);
    HeroRow row;
    row.entity = entities_.idAt(hero);
    w.heroes.push_back(row);
    return static_cast<int>(w.heroes.size()) - 1;
}

std::optional<CellPos> World::freeCellNear(CellPos from) const {
    const Grid& g = grid();
    std::vector<std::uint8_t> seen(static_cast<std::size_t>(width() * height()), 0);
    auto at = [&](CellPos c) { return static_cast<std::size_t>(c.y * width() + c.x); };
    std::vector<CellPos> todo{from};
    seen[at(from)] = 1;
    std::vector<Neighbor> near;
    for (std::size_t next = 0; next < todo.size(); ++next) {
        for (int k = 0; k < 4; ++k) {
            const CellPos c{todo[next].x + kNeighbourDx[k], todo[next].y + kNeighbourDy[k]};
            if (!g.inside(c.x, c.y) || seen[at(c)] || !g.walkable(c.x, c.y)) continue;
            seen[at(c)] = 1;
            todo.push_back(c);
            if (g.tile(c.x, c.y) != Tile::Floor) continue;  // an exit would end the level at once
            queryRadius(cellCenter(c), 1.0f, kAllKinds, near);
            if (near.empty()) return c;
        }
    }
    return std::nullopt;
}

bool World::robHero(EntityId thief, EntityId heroId) {
    // Gauntlet's thief: a key if the hero has one (keys open the way on), else a treasure's worth of
    // its score; the thief carries it as it would a key or treasure from the floor, and drops it where
    // it dies, for any hero to take back.
    WorldState& w = *state_;
    HeroRow* hero = w.heroRowOf(heroId.index);
    if (!hero || hero->entity != heroId || !hero->alive) return false;
    EntityKind taken = EntityKind::Key;
    std::int32_t amount = 1;
    if (hero->keys > 0) {
        --hero->keys;
    } else if (w.params.treasureScore > 0 && hero->score >= w.params.treasureScore) {
        hero->score -= w.params.treasureScore;
        taken = EntityKind::Treasure;
        amount = w.params.treasureScore;
    } else {
        return false;  // nothing on it worth taking
    }
    w.report(EventKind::LootTaken, Cause::Stolen, heroId.index, w.actorAt(thief.index), amount);
    entities_.setFlags(thief.index, kFlagCarrying, 0);
    entities_.setLoot(thief.index, taken);
    return true;
}

bool World::breakBlock(EntityId by, EntityId block) {
    assertUnlocked();
    if (!alive(block) || entities_.kind(block.index) != EntityKind::Block) return false;
    state_->kill(block.index, Cause::Broken, alive(by) ? state_->actorAt(by.index) : EventActor{});
    return true;
}

// --- Hashing -------------------------------------------------------------------------------------------

void World::hashInto(Hasher& h, TaskPool* pool) const { hashWorld(h, true, pool); }
void World::hashIntoUncached(Hasher& h) const { hashWorld(h, false, nullptr); }

void World::hashWorld(Hasher& h, bool useCache, TaskPool* pool) const {
    assertUnlocked();
    const WorldState& w = *state_;
    h.u32(w.tick);
    h.u32(static_cast<std::uint32_t>(w.outcome));
    h.u64(w.rng.state());
    h.u64(w.rng.increment());
    for (const HeroRow& hero : w.heroes) {
        h.i32(hero.score);
        h.i32(hero.keys);
        h.i32(hero.poweredTicks);
        h.i32(hero.fireCooldown);
        h.i32(hero.drainTicks);
        h.u32(hero.usePressed ? 1u : 0u);
    }
    h.i32(w.doorsOpened);
    h.u32(entities_.capacity());
    entities_.hashInto(h, useCache, pool);
}

std::vector<EntityState> World::entityStates() const {
    std::vector<EntityState> out;
    for (std::uint32_t i = 0; i < entities_.capacity(); ++i)
        if (entities_.aliveAt(i)) out.push_back({entity(i), entities_.entityHash(i)});
    return out;
}

int World::box2dBodyCount() const { return state_->physics.bodyCount(); }

}  // namespace deixis::game
