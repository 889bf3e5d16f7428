// SimpleMonsters: chase along the shared hero distance field, search, wander with the world RNG, flee when powered.
#include "world/monsters.hpp"

#include <cmath>

namespace deixis::game {

namespace {

constexpr std::int32_t kSearchTicks = 180;  // how long a monster keeps tracking a hero it lost sight of

Vec2 normalized(Vec2 v) {
    const float l = std::sqrt(v.x * v.x + v.y * v.y);
    return l > 1e-6f ? Vec2{v.x / l, v.y / l} : Vec2{0, 0};
}

}  // namespace

void SimpleMonsters::sense(const World& world) {
    const std::uint32_t cap = world.entityCapacity();
    if (memory_.size() < cap) {
        memory_.resize(cap);
        mode_.resize(cap, Mode::Wander);
    }
    const Vec2 hp = world.hero().position;
    const float r = world.params().perceptionRadius;
    const auto tick = static_cast<std::int32_t>(world.tickCount());
    for (const EntityId id : world.monsters()) {
        Memory& m = memory_[id.index];
        if (m.id != id) {
            m = Memory{};
            m.id = id;
            mode_[id.index] = Mode::Wander;
        }
        const Vec2 p = world.positionAt(id.index);
        const float dx = hp.x - p.x, dy = hp.y - p.y;
        m.seesHero = dx * dx + dy * dy <= r * r && world.lineOfSight(p, hp);
        if (m.seesHero) m.lastSeenTick = tick;
    }
}

void SimpleMonsters::think(const World& world) {
    const bool powered = world.hero().poweredTicks > 0;
    const auto tick = static_cast<std::int32_t>(world.tickCount());
    for (const EntityId id : world.monsters()) {
        const Memory& m = memory_[id.index];
        const bool recent = tick - m.lastSeenTick < kSearchTicks;
        Mode mode = Mode::Wander;
        if (powered && recent)
            mode = Mode::Flee;
        else if (m.seesHero)
            mode = Mode::Chase;
        else if (recent)
            mode = Mode::Search;
        mode_[id.index] = mode;
    }
}

void SimpleMonsters::act(World& world) {
    const Grid& grid = world.grid();
    const Vec2 hp = world.hero().position;
    const DistanceField* heroField = nullptr;  // built on first need, once per tick for everyone
    for (const EntityId id : world.monsters()) {
        Memory& m = memory_[id.index];
        const Mode mode = mode_[id.index];
        const MonsterKind kind = world.monsterKindAt(id.index);
        const float speed = world.monsterSpeed(kind);
        const Vec2 p = world.positionAt(id.index);
        const CellPos c = World::cellOf(p);
        Vec2 dir{0, 0};
        float pace = 1.0f;
        if (mode == Mode::Chase && kind == MonsterKind::Ghost) {
            dir = normalized({hp.x - p.x, hp.y - p.y});  // ghosts fly straight at what they see
        } else if (mode == Mode::Chase || mode == Mode::Search || mode == Mode::Flee) {
            if (!heroField) heroField = &world.field(FieldTarget::Hero);
            const CellPos next = mode == Mode::Flee ? heroField->uphill(grid, c.x, c.y) : heroField->downhill(grid, c.x, c.y);
            if (next == c) {
                dir = normalized({hp.x - p.x, hp.y - p.y});
                if (mode == Mode::Flee) dir = {-dir.x, -dir.y};
            } else {
                dir = normalized({static_cast<float>(next.x) + 0.5f - p.x, static_cast<float>(next.y) + 0.5f - p.y});
            }
        } else {
            // Wander: keep a heading for a while; pick a new one (world RNG, slot order) when the time
            // is up or the next cell that way is blocked.
            const MoveVector w = moveVector(m.wanderDir);
            const CellPos ahead = World::cellOf({p.x + w.x * 0.6f, p.y + w.y * 0.6f});
            if (--m.wanderTicks <= 0 || m.wanderDir == 0 || !grid.walkable(ahead.x, ahead.y)) {
                const std::uint32_t d = world.rng().below(8);
                m.wanderDir = static_cast<std::uint8_t>(d + 1);
                const std::uint32_t t = world.rng().below(90);
                m.wanderTicks = 30 + static_cast<std::int32_t>(t);
            }
            const MoveVector nw = moveVector(m.wanderDir);
            dir = {nw.x, nw.y};
            pace = 0.5f;
        }
        const Vec2 v = world.velocityAt(id.index);
        const Vec2 want{dir.x * speed * pace, dir.y * speed * pace};
        // Ease toward the wanted velocity: monsters turn quickly but bump and jostle believably.
        world.setVelocity(id, {v.x + (want.x - v.x) * 0.3f, v.y + (want.y - v.y) * 0.3f});
        if (dir.x != 0.0f || dir.y != 0.0f) world.setFacing(id, dir);
        world.setFlags(id, mode == Mode::Flee ? kFlagAfraid : 0u, mode == Mode::Flee ? 0u : kFlagAfraid);
    }
}

void SimpleMonsters::hashInto(Hasher& hasher) const {
    for (std::size_t i = 0; i < memory_.size(); ++i) {
        const Memory& m = memory_[i];
        if (!m.id.valid()) continue;
        hasher.u32(m.id.index);
        hasher.u32(m.id.generation);
        hasher.u32(m.seesHero ? 1u : 0u);
        hasher.i32(m.lastSeenTick);
        hasher.u32(m.wanderDir);
        hasher.i32(m.wanderTicks);
        hasher.u32(static_cast<std::uint32_t>(mode_[i]));
    }
}

}  // namespace deixis::game
