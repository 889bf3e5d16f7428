// Names of event kinds and causes (logs, stats keys).
#include "world/events.hpp"

namespace deixis::game {

const char* eventKindName(EventKind kind) {
    switch (kind) {
        case EventKind::Spawned: return "spawned";
        case EventKind::Died: return "died";
        case EventKind::BlockPushed: return "block_pushed";
        case EventKind::LootTaken: return "loot_taken";
        case EventKind::DamageDealt: return "damage_dealt";
    }
    return "?";
}

const char* causeName(Cause cause) {
    switch (cause) {
        case Cause::None: return "none";
        case Cause::Level: return "level";
        case Cause::Generator: return "generator";
        case Cause::Hatched: return "hatched";
        case Cause::Fired: return "fired";
        case Cause::Dropped: return "dropped";
        case Cause::Bolt: return "bolt";
        case Cause::Crushed: return "crushed";
        case Cause::Trampled: return "trampled";
        case Cause::Melee: return "melee";
        case Cause::Ghost: return "ghost";
        case Cause::Drain: return "drain";
        case Cause::PickedUp: return "picked_up";
        case Cause::Stolen: return "stolen";
        case Cause::Opened: return "opened";
        case Cause::Broken: return "broken";
        case Cause::Shattered: return "shattered";
        case Cause::Fizzled: return "fizzled";
        case Cause::Removed: return "removed";
        case Cause::Joined: return "joined";
    }
    return "?";
}

}  // namespace deixis::game
