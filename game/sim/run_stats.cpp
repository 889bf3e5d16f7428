// Counting a run's totals from the world's events.
#include "sim/run_stats.hpp"

namespace deixis::game {

namespace {

HeroTally* tallyOf(RunStats& s, EntityId hero) {
    for (HeroTally& t : s.heroes)
        if (t.hero == hero) return &t;
    return nullptr;
}

void countDeath(RunStats& s, const WorldEvent& e) {
    if (e.subjectKind == EntityKind::Monster && e.byKind == EntityKind::Hero && e.cause != Cause::Ghost)
        if (HeroTally* t = tallyOf(s, e.by)) ++t->monstersKilled;
    if (e.subjectKind == EntityKind::Generator && e.byKind == EntityKind::Hero)
        if (HeroTally* t = tallyOf(s, e.by)) ++t->generatorsDestroyed;
    if (e.subjectKind == EntityKind::Hero)
        if (HeroTally* t = tallyOf(s, e.subject)) {
            t->died = true;
            t->deathCause = e.cause;
        }
    switch (e.subjectKind) {
        case EntityKind::Monster:
            if (e.cause == Cause::Bolt || e.cause == Cause::Crushed || e.cause == Cause::Trampled) ++s.monstersKilled;
            if (e.cause == Cause::Crushed) ++s.monstersCrushed;
            break;
        case EntityKind::Generator: ++s.generatorsDestroyed; break;
        case EntityKind::Treasure: s.treasureCollected += e.cause == Cause::PickedUp ? 1 : 0; break;
        case EntityKind::Food: s.foodEaten += e.cause == Cause::PickedUp ? 1 : 0; break;
        case EntityKind::Potion: s.potionsTaken += e.cause == Cause::PickedUp ? 1 : 0; break;
        case EntityKind::Key: s.keysCollected += e.cause == Cause::PickedUp ? 1 : 0; break;
        case EntityKind::Door: ++s.doorsOpened; break;
        case EntityKind::Block: s.blocksBroken += e.cause == Cause::Broken ? 1 : 0; break;
        case EntityKind::Hero:
            s.heroDied = true;
            s.deathCause = e.cause;
            s.deathBy = e.byMonster;
            s.deathPosition = e.position;
            break;
        default: break;
    }
}

void countTheft(RunStats& s, const WorldEvent& e) {
    ++s.lootStolen;
    if (e.subjectKind != EntityKind::Hero) return;  // off the floor
    HeroTally* t = tallyOf(s, e.subject);
    if (!t) return;
    ++t->timesRobbed;
    // A theft from a hero takes a key (amount 1) when it has one, else treasure_score points.
    if (e.amount == 1) ++t->keysRobbed;
    else t->pointsRobbed += e.amount;
}

void countDamage(RunStats& s, const WorldEvent& e, std::uint32_t tick) {
    // A bolt names its shooter, trampling the powered hero: damage dealt is credited to that hero.
    if (e.byKind == EntityKind::Hero && (e.subjectKind == EntityKind::Monster || e.subjectKind == EntityKind::Generator))
        if (HeroTally* t = tallyOf(s, e.by)) t->damageDealt += e.amount;
    if (e.subjectKind != EntityKind::Hero) return;
    if (e.cause == Cause::Drain) {
        s.drainTaken += e.amount;
        return;
    }
    s.damageTaken += e.amount;
    if (HeroTally* t = tallyOf(s, e.subject)) t->damageTaken += e.amount;
    if (e.byKind == EntityKind::Monster) s.damageByKind[static_cast<std::size_t>(e.byMonster)] += e.amount;
    s.hurts.push_back({tick, e.position, e.amount, e.cause, e.byMonster});
}

}  // namespace

void RunStats::count(std::span<const WorldEvent> events, std::uint32_t tick) {
    for (const WorldEvent& e : events) {
        switch (e.kind) {
            case EventKind::Spawned:
                if (e.subjectKind == EntityKind::Monster && (e.cause == Cause::Generator || e.cause == Cause::Hatched))
                    ++monstersSpawned;
                if (e.subjectKind == EntityKind::Bolt) ++boltsFired;
                break;
            case EventKind::Died: countDeath(*this, e); break;
            case EventKind::BlockPushed: ++blocksPushed; break;
            case EventKind::LootTaken: countTheft(*this, e); break;
            case EventKind::DamageDealt: countDamage(*this, e, tick); break;
        }
    }
}

}  // namespace deixis::game
