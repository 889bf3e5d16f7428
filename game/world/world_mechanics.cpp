// The game mechanics of a tick: the hero's input, bolts, ice blocks, contacts, pickups, doors, damage, timers.
#include "world/world.hpp"

#include <algorithm>
#include <box2d/box2d.h>
#include <cmath>

#include "world/world_internal.hpp"

namespace deixis::game {

using namespace world_detail;

void World::applyInput(TickInput input) {
    const GameParams& P = level_.params;
    b2Body* body = body_[heroIndex_];
    const MoveVector m = moveVector(input.move);
    if (input.move >= 1 && input.move <= 8) facing_[heroIndex_] = {m.x, m.y};
    invalidateHash(heroIndex_);
    // Top-down friction by velocity control: the velocity follows the stick with bounded acceleration,
    // so the hero starts and stops crisply but collisions still push it.
    const b2Vec2 v = body->GetLinearVelocity();
    const b2Vec2 target(m.x * P.heroSpeed, m.y * P.heroSpeed);
    b2Vec2 dv = target - v;
    const float maxDv = P.heroAccel * kTickSeconds;
    const float len = dv.Length();
    if (len > maxDv) dv *= maxDv / len;
    body->SetLinearVelocity(v + dv);

    if (fireCooldown_ > 0) --fireCooldown_;
    if ((input.buttons & TickInput::kFire) && fireCooldown_ == 0) fireBolt();
    const bool use = (input.buttons & TickInput::kUse) != 0;
    if (use && !usePressed_) tryPush();
    usePressed_ = use;
}

void World::fireBolt() {
    const GameParams& P = level_.params;
    const Vec2 f = facing_[heroIndex_];
    const Vec2 hp = positionAt(heroIndex_);
    const float off = radius_[heroIndex_] + kBoltRadius + 0.02f;
    const Vec2 start{hp.x + f.x * off, hp.y + f.y * off};
    const std::uint32_t b = createEntity(EntityKind::Bolt, MonsterKind::Grunt, start, Cause::Fired);
    body_[b]->SetLinearVelocity(b2Vec2(f.x * P.boltSpeed, f.y * P.boltSpeed));
    facing_[b] = f;
    timer_[b] = std::max(1, static_cast<int>(std::lround(static_cast<double>(P.boltRange / P.boltSpeed) * kTickRate)));
    invalidateHash(b);
    fireCooldown_ = std::max(1, secondsToTicks(P.fireInterval));
}

void World::tryPush() {
    // Pengo: the hero shoves the ice block in the next tile in its (4-way) facing direction. A block
    // with room slides; a block wedged against something shatters.
    const Vec2 hp = positionAt(heroIndex_);
    const std::uint8_t dir = cardinal(facing_[heroIndex_]);
    const CellPos step = cardinalStep(dir);
    const CellPos hc = cellOf(hp);
    const CellPos bc{hc.x + step.x, hc.y + step.y};
    if (!grid_.inside(bc.x, bc.y)) return;
    const std::uint32_t b = cellOwner_[static_cast<std::size_t>(grid_.index(bc.x, bc.y))];
    if (b == EntityId::kNone || !aliveAt(b) || kind_[b] != EntityKind::Block || (flags_[b] & kFlagSliding)) return;
    const Vec2 bp = positionAt(b);
    const float along = std::fabs(step.x != 0 ? bp.x - hp.x : bp.y - hp.y);
    const float across = std::fabs(step.x != 0 ? bp.y - hp.y : bp.x - hp.x);
    if (along > kSquareHalf + radius_[heroIndex_] + 0.2f || across > 0.6f) return;
    const CellPos next{bc.x + step.x, bc.y + step.y};
    const bool terrainFree = grid_.inside(next.x, next.y) && grid_.tile(next.x, next.y) != Tile::Wall &&
                             grid_.tile(next.x, next.y) != Tile::Door;
    const std::uint32_t owner = terrainFree ? cellOwner_[static_cast<std::size_t>(grid_.index(next.x, next.y))] : EntityId::kNone;
    const bool ownerBlocks = owner != EntityId::kNone && aliveAt(owner) && kind_[owner] != EntityKind::Egg;
    report(EventKind::BlockPushed, Cause::None, b, actorAt(heroIndex_));
    if (!terrainFree || ownerBlocks) {
        destroyEntity(b, Cause::Shattered, actorAt(heroIndex_));
        return;
    }
    // Leave the cell: while sliding the block is a moving obstacle, not part of the grid.
    grid_.vacate(bc.x, bc.y);
    cellOwner_[static_cast<std::size_t>(grid_.index(bc.x, bc.y))] = EntityId::kNone;
    flags_[b] |= kFlagSliding;
    startSliding(b);  // before SetLinearVelocity, which a static body ignores; touches b for what follows
    slideDir_[b] = dir;
    timer_[b] = 0;
    facing_[b] = {static_cast<float>(step.x), static_cast<float>(step.y)};
    body_[b]->SetLinearVelocity(b2Vec2(static_cast<float>(step.x) * level_.params.blockSpeed,
                                       static_cast<float>(step.y) * level_.params.blockSpeed));
}



void World::mechanics() {
    // Last tick's hurt flash ends, for the few it was set on (a pass over every slot would cost the
    // world's size each tick). A slot reused since holds a new entity: clearing it again is harmless.
    for (const std::uint32_t i : hurt_) {
        flags_[i] &= ~kFlagHurt;
        invalidateHash(i);
    }
    hurt_.clear();
    heroHurtBy_ = Cause::None;
    heroHurtActor_ = {};
    processContacts();
    heroTouches();
    updateBlocks();
    updateTimers();
    updateHero();
    flushPending();
    ++tick_;
    const GameParams& P = level_.params;
    if (outcome_ == Outcome::Running && P.timeLimit > 0.0f && static_cast<int>(tick_) >= secondsToTicks(P.timeLimit))
        outcome_ = Outcome::TimeUp;
}

void World::updateTimers() {
    // One pass in slot order over what has a timer: bolts fizzle, generators spawn, eggs hatch,
    // monsters rearm. New entities are queued and created after the pass, so the pass never sees its
    // own spawns, and no slot is reused during it (a copy of the list, since entities die during it).
    timedScan_.assign(timed_.begin(), timed_.end());
    for (const std::uint32_t i : timedScan_) {
        if (!alive_[i]) continue;
        switch (kind_[i]) {  // every case writes a timer or cooldown: invalidateHash(i) in each
            case EntityKind::Bolt:
                invalidateHash(i);
                if (--timer_[i] <= 0) destroyEntity(i, Cause::Fizzled, Actor{});
                break;
            case EntityKind::Monster:
                if (cooldown_[i] > 0) --cooldown_[i];
                invalidateHash(i);
                break;
            case EntityKind::Egg:
                invalidateHash(i);
                if (--timer_[i] <= 0) {
                    const Vec2 p = positionAt(i);
                    destroyEntity(i, Cause::Hatched, Actor{});
                    pendingSpawns_.push_back({EntityKind::Monster, MonsterKind::SnoBee, p, {}, Cause::Hatched});
                }
                break;
            case EntityKind::Generator:
                invalidateHash(i);
                if (--timer_[i] <= 0) {
                    timer_[i] = spawnInterval_[i];
                    spawnFromGenerator(i);
                }
                break;
            default: break;
        }
    }
}

void World::updateHero() {
    // Potion time, the slow drain, and how the run ends.
    const GameParams& P = level_.params;
    if (poweredTicks_ > 0) --poweredTicks_;
    if (poweredTicks_ > 0)
        flags_[heroIndex_] |= kFlagPowered;
    else
        flags_[heroIndex_] &= ~kFlagPowered;
    if (P.healthDrain > 0.0f) {
        const int interval = std::max(1, static_cast<int>(std::lround(kTickRate / static_cast<double>(P.healthDrain))));
        if (++drainTicks_ >= interval) {
            drainTicks_ = 0;
            hurtHero(1, Cause::Drain, {});
        }
    }
    const CellPos hc = cellOf(positionAt(heroIndex_));
    if (health_[heroIndex_] <= 0) {
        health_[heroIndex_] = 0;
        outcome_ = Outcome::Died;
        report(EventKind::Died, heroHurtBy_, heroIndex_, heroHurtActor_);
    } else if (grid_.tile(hc.x, hc.y) == Tile::Exit) {
        outcome_ = Outcome::Completed;
    }
    invalidateHash(heroIndex_);  // flags, health (and in heroTouches: health, hurt) of the hero
}

void World::hurtHero(std::int32_t damage, Cause cause, Actor by) {
    health_[heroIndex_] -= damage;
    heroHurtBy_ = cause;
    heroHurtActor_ = by;
    report(EventKind::DamageDealt, cause, heroIndex_, by, damage);
}

void World::spawnFromGenerator(std::uint32_t g) {
    const GameParams& P = level_.params;
    const EntityId gid = idAt(g);
    int children = 0;
    for (const EntityId m : monsters_)
        if (parent_[m.index] == gid) ++children;
    for (const Pending& p : pendingSpawns_)
        if (p.parent == gid) ++children;
    if (children >= spawnCap_[g]) return;
    const CellPos c = cell_[g];
    const std::uint32_t start = rng_.below(8);
    for (std::uint32_t k = 0; k < 8; ++k) {
        const int d = static_cast<int>((start + k) % 8);
        const CellPos s{c.x + kNeighbourDx[d], c.y + kNeighbourDy[d]};
        if (!grid_.walkable(s.x, s.y) || !cellFreeForSpawn(s, P.monsterRadius)) continue;
        pendingSpawns_.push_back({EntityKind::Monster, monsterKind_[g], cellCenter(s), gid, Cause::Generator});
        return;
    }
}

bool World::cellFreeForSpawn(CellPos c, float radius) const {
    const Vec2 p = cellCenter(c);
    static thread_local std::vector<Neighbor> near;
    queryRadius(p, radius * 2.0f + 0.05f, kindBit(EntityKind::Hero) | kindBit(EntityKind::Monster) | kindBit(EntityKind::Block), near);
    if (!near.empty()) return false;
    for (const Pending& q : pendingSpawns_)
        if (cellOf(q.position) == c) return false;
    return true;
}

void World::processContacts() {
    // Only bolts use the buffered begin-contact events (they die on the first thing they touch);
    // sorted by the pair of ids so the order never depends on Box2D's internal pair order.
    auto& ev = listener_->events;
    std::sort(ev.begin(), ev.end(), [](const ContactListener::Event& x, const ContactListener::Event& y) {
        return x.a != y.a ? x.a < y.a : x.b < y.b;
    });
    const GameParams& P = level_.params;
    for (const ContactListener::Event& e : ev) {
        EntityId bolt, other;
        if (e.a.valid() && alive(e.a) && kind_[e.a.index] == EntityKind::Bolt) {
            bolt = e.a;
            other = e.b;
        } else if (e.b.valid() && alive(e.b) && kind_[e.b.index] == EntityKind::Bolt) {
            bolt = e.b;
            other = e.a;
        } else {
            continue;
        }
        if (other.valid() && !alive(other)) continue;  // hit something already gone this tick
        destroyEntity(bolt.index, Cause::Fizzled, Actor{});
        if (!other.valid()) continue;  // a wall
        const std::uint32_t o = other.index;
        const Actor shooter = actorAt(heroIndex_);
        switch (kind_[o]) {
            case EntityKind::Monster: damageMonster(o, P.boltDamage, Cause::Bolt, shooter); break;
            case EntityKind::Generator:
                health_[o] -= P.boltDamage;
                markHurt(o);
                report(EventKind::DamageDealt, Cause::Bolt, o, shooter, P.boltDamage);
                if (health_[o] <= 0) {
                    destroyEntity(o, Cause::Bolt, shooter);
                    score_ += P.generatorScore;
                }
                break;
            case EntityKind::Egg:
                destroyEntity(o, Cause::Bolt, shooter);
                score_ += P.killScore;
                break;
            default: break;  // blocks and doors just stop bolts
        }
    }
    ev.clear();
}

void World::heroTouches() {
    // Everything touching the hero after the step, sorted by id: melee, pickups, doors.
    static thread_local std::vector<EntityId> touching;
    touching.clear();
    b2Body* heroBody = body_[heroIndex_];
    for (b2ContactEdge* edge = heroBody->GetContactList(); edge; edge = edge->next) {
        if (!edge->contact->IsTouching()) continue;
        const std::uint32_t o = otherEntity(edge->contact, heroBody);
        if (o != EntityId::kNone && aliveAt(o)) touching.push_back(idAt(o));
    }
    // Pickups have no fixture. A Box2D sensor contact's touching state is its b2TestOverlap at the
    // start of the step that just ran (b2Contact::Update runs in Collide, before the solver moves
    // anything), so the same test at the same transforms picks the same pickups on the same tick.
    const b2Shape* heroShape = heroBody->GetFixtureList()->GetShape();
    b2CircleShape pickup;
    pickup.m_radius = kPickupRadius;
    const b2Transform& at = *heroStepStart_;
    const float reach = heroShape->m_radius + kPickupRadius + 0.01f;  // more than the test's tolerance
    resting_.forEachWithin(at.p.x, at.p.y, reach, kPickupKinds, [&](const StaticIndex::Record& r, float) {
        const b2Transform xf(b2Vec2(r.x, r.y), b2Rot(0.0f));
        if (b2TestOverlap(heroShape, 0, &pickup, 0, at, xf)) touching.push_back({r.index, r.generation});
    });
    std::sort(touching.begin(), touching.end());
    touching.erase(std::unique(touching.begin(), touching.end()), touching.end());
    const GameParams& P = level_.params;
    std::int32_t& hp = health_[heroIndex_];
    const Actor hero = actorAt(heroIndex_);
    for (const EntityId id : touching) {
        if (!alive(id)) continue;
        const std::uint32_t o = id.index;
        switch (kind_[o]) {
            case EntityKind::Monster:
                if (poweredTicks_ > 0) {
                    damageMonster(o, health_[o], Cause::Trampled, hero);  // a powered hero tramples monsters
                } else if (monsterKind_[o] == MonsterKind::Ghost) {
                    hurtHero(P.ghostDamage, Cause::Ghost, actorAt(o));  // ghosts spend themselves in one hit
                    markHurt(heroIndex_);
                    destroyEntity(o, Cause::Ghost, hero);
                } else if (cooldown_[o] == 0) {
                    hurtHero(P.monsterDamage, Cause::Melee, actorAt(o));
                    markHurt(heroIndex_);
                    cooldown_[o] = std::max(1, secondsToTicks(P.monsterHitInterval));
                    invalidateHash(o);
                }
                break;
            case EntityKind::Treasure:
                score_ += P.treasureScore;
                destroyEntity(o, Cause::PickedUp, hero);
                break;
            case EntityKind::Food:
                hp = std::min(P.heroMaxHealth, hp + P.foodHealth);
                destroyEntity(o, Cause::PickedUp, hero);
                break;
            case EntityKind::Key:
                ++keys_;
                destroyEntity(o, Cause::PickedUp, hero);
                break;
            case EntityKind::Potion:
                poweredTicks_ = std::max(poweredTicks_, secondsToTicks(P.potionTime));
                destroyEntity(o, Cause::PickedUp, hero);
                break;
            case EntityKind::Door:
                if (keys_ > 0) {
                    --keys_;
                    openDoor(o);
                }
                break;
            default: break;
        }
    }
}

void World::openDoor(std::uint32_t door) {
    // A key opens the whole connected door (4-neighbour run of door tiles), as in Gauntlet.
    std::vector<CellPos> todo{cell_[door]};
    while (!todo.empty()) {
        const CellPos c = todo.back();
        todo.pop_back();
        if (grid_.tile(c.x, c.y) != Tile::Door) continue;
        const std::uint32_t owner = cellOwner_[static_cast<std::size_t>(grid_.index(c.x, c.y))];
        grid_.setTile(c.x, c.y, Tile::Floor);
        if (owner != EntityId::kNone && aliveAt(owner) && kind_[owner] == EntityKind::Door)
            destroyEntity(owner, Cause::Opened, actorAt(heroIndex_));
        ++doorsOpened_;
        for (int k = 0; k < 4; ++k) todo.push_back({c.x + kNeighbourDx[k], c.y + kNeighbourDy[k]});
    }
}

void World::damageMonster(std::uint32_t i, std::int32_t damage, Cause cause, Actor by) {
    const GameParams& P = level_.params;
    health_[i] -= std::max(1, damage);
    markHurt(i);
    report(EventKind::DamageDealt, cause, i, by, std::max(1, damage));
    if (health_[i] > 0) return;
    const Vec2 p = positionAt(i);
    const bool carrying = (flags_[i] & kFlagCarrying) != 0;
    destroyEntity(i, cause, by);
    score_ += cause == Cause::Crushed ? P.killScore * 5 : P.killScore;
    // A thief drops its loot where it dies (a treasure, whatever it took).
    if (carrying) pendingSpawns_.push_back({EntityKind::Treasure, MonsterKind::Grunt, p, {}, Cause::Dropped});
}

void World::updateBlocks() {
    const GameParams& P = level_.params;
    // Only the sliding blocks, in slot order (as a scan of every slot would visit them); a copy, since
    // a block that stops or breaks leaves sliding_ during the loop.
    slidingScan_.assign(sliding_.begin(), sliding_.end());
    std::sort(slidingScan_.begin(), slidingScan_.end());
    for (const std::uint32_t b : slidingScan_) {
        if (!alive_[b] || kind_[b] != EntityKind::Block || !(flags_[b] & kFlagSliding)) continue;
        const CellPos step = cardinalStep(slideDir_[b]);
        // Crush monsters it runs into; a hero in front stops it (a block never squeezes the hero into a
        // wall). Only what lies ahead counts: the hero who just pushed it is still touching its back.
        bool hitHero = false;
        static thread_local std::vector<EntityId> victims;
        victims.clear();
        const Vec2 bp = positionAt(b);
        for (b2ContactEdge* edge = body_[b]->GetContactList(); edge; edge = edge->next) {
            if (!edge->contact->IsTouching()) continue;
            const std::uint32_t o = otherEntity(edge->contact, body_[b]);
            if (o == EntityId::kNone || !aliveAt(o)) continue;
            const Vec2 op = positionAt(o);
            const float ahead = (op.x - bp.x) * static_cast<float>(step.x) + (op.y - bp.y) * static_cast<float>(step.y);
            if (ahead <= 0.25f) continue;
            if (kind_[o] == EntityKind::Monster) victims.push_back(idAt(o));
            if (kind_[o] == EntityKind::Hero) hitHero = true;
        }
        std::sort(victims.begin(), victims.end());
        for (const EntityId v : victims)
            if (alive(v)) damageMonster(v.index, health_[v.index], Cause::Crushed, actorAt(b));
        CellPos c = cell_[b];
        auto stopAt = [&](CellPos at) {
            positions_[b] = cellCenter(at);
            flags_[b] &= ~kFlagSliding;
            slideDir_[b] = 0;
            cell_[b] = at;
            grid_.occupy(at.x, at.y);
            cellOwner_[static_cast<std::size_t>(grid_.index(at.x, at.y))] = b;
            stopSliding(b);  // at rest again: back on its chunk body and in the resting index
        };
        if (hitHero) {
            stopAt(c);
            continue;
        }
        const Vec2 cc = cellCenter(c);
        const float progress = (bp.x - cc.x) * static_cast<float>(step.x) + (bp.y - cc.y) * static_cast<float>(step.y);
        if (progress < 1.0f) continue;
        c = {c.x + step.x, c.y + step.y};
        cell_[b] = c;
        invalidateHash(b);
        // Eggs in the way are crushed as the block passes over them.
        if (grid_.inside(c.x, c.y)) {
            const std::uint32_t owner = cellOwner_[static_cast<std::size_t>(grid_.index(c.x, c.y))];
            if (owner != EntityId::kNone && aliveAt(owner) && kind_[owner] == EntityKind::Egg) {
                destroyEntity(owner, Cause::Crushed, actorAt(b));
                score_ += P.killScore * 5;
            }
        }
        const CellPos next{c.x + step.x, c.y + step.y};
        bool blocked = !grid_.inside(next.x, next.y) || grid_.tile(next.x, next.y) == Tile::Wall ||
                       grid_.tile(next.x, next.y) == Tile::Door;
        if (!blocked) {
            const std::uint32_t owner = cellOwner_[static_cast<std::size_t>(grid_.index(next.x, next.y))];
            blocked = owner != EntityId::kNone && aliveAt(owner) && kind_[owner] != EntityKind::Egg;
        }
        if (blocked) stopAt(c);
    }
}


}  // namespace deixis::game
