// `deixis why` for one monster at one tick: derivation trees, goal paths and grants, as text and as JSON.
#pragma once

#include <cstdint>
#include <string>

#include "npc/npc_system.hpp"
#include "world/world.hpp"

namespace deixis::game {

/// What is asked about one monster.
struct WhyQuery {
    /// Empty: every active behaviour (with whyNot: every inactive one). Else a predicate atom of its brain
    /// (`prey(0)`, `sees_hero`) or a behaviour, with or without a slot (`chase(0)`, `flee`).
    std::string atom;
    /// The atom (or behaviour) is expected false (inactive): explain what failed. When it is in fact true
    /// the answer says so and explains why it holds instead.
    bool whyNot = false;
    /// Brain files below this directory are named relative to it (`assets/brains/grunt.pl:18`); empty:
    /// as resolved. Usually the working directory.
    std::string relativeTo;
};

/// The answer, or one line saying why there is none (an unknown atom, a dead or unknown entity).
struct WhyAnswer {
    bool ok = false;
    std::string error;  ///< when !ok: one line, no newline
    std::string text;   ///< readable, ends with a newline
    std::string json;   ///< the same content as one JSON object (no newline)
};

/// Explains the monster in entity slot `entityIndex` (the id F1 and --trace show) as its mind stood after
/// the last tick: the masks, goal strengths and grants that tick thought and acted with. The sensor leaves
/// say what perception showed (the object in the slot, its distance, whether it was in sight). Computed
/// from the NPC system's state after the fact: nothing of it runs during a tick.
WhyAnswer explainMonster(const NpcSystem& npcs, const World& world, std::uint32_t entityIndex, const WhyQuery& query);

}  // namespace deixis::game
