// Introspection: one NPC's working memory, masks, goal strengths, chosen behaviors and grants as text or JSON.
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "deixis/ai/arbiter.hpp"
#include "deixis/ai/functions.hpp"
#include "deixis/ai/goals.hpp"
#include "deixis/ai/working_memory.hpp"

namespace deixis::ai {

/// Names for everything addressed by index. Missing names print as "p3", "b2", "r1", "f0".
struct NameTable {
    std::vector<std::string> predicates;
    std::vector<std::string> behaviors;
    std::vector<std::string> resources;  // empty: taken from the ArbiterPool's ResourceDefs when given
    std::vector<std::string> functions;
};

/// What to dump for one NPC at one tick. Every part is optional (null/empty = section omitted), so the
/// game's --trace, the debug overlay and tests can show whatever they have.
struct NpcView {
    int npc = 0;                              // index into the pools below
    Tick tick = 0;                            // shown, not interpreted
    const WorkingMemoryPool* memory = nullptr;
    std::span<const SlotMask> masks;          // predicateCount masks of this NPC
    const GoalNetwork* goals = nullptr;       // with scratch: strengths after GoalNetwork::evaluate
    const GoalScratch* scratch = nullptr;
    std::span<const ResourceGrant> grants;    // index = resource
    const ArbiterPool* arbiter = nullptr;     // for resource names and credits
    const FloatFunctions* functions = nullptr;  // per-slot values of this NPC, shown per slot
};

/// Human-readable multi-line dump (ends with a newline). Deterministic: fixed order, fixed float format.
/// Shows: each slot's handle, last-used tick and pin; each predicate with the slots it holds for (only
/// non-empty ones); each goal predicate's nonzero strengths; each active behavior's target slot and
/// strength, the strongest first (that is the "chosen" behavior); each resource's holder and slot.
std::string dumpText(const NpcView& view, const NameTable& names);

/// The same content as one JSON object (no trailing newline):
/// {"npc":0,"tick":12,"slots":[{"slot":0,"handle":7,"last_used":10,"pinned":false,"interest":0.5,
///  "valence":0}],"predicates":{"near":[0]},"goals":{"sit_on":[1,0,...]},
///  "behaviors":[{"name":"goto","slot":0,"strength":1}],"chosen":{"name":"goto","slot":0,"strength":1},
///  "resources":[{"name":"legs","behavior":"flee","slot":2,"priority":2}]}
/// Handles are emitted as numbers (exact up to 2^53; larger handles as strings). Floats use %.9g.
std::string dumpJson(const NpcView& view, const NameTable& names);

/// Append `text` to `out` as a JSON string literal (quotes, backslash, control characters escaped as
/// \n, \t, \uXXXX; bytes >= 0x80 copied through, so valid UTF-8 stays valid).
void appendJsonString(std::string& out, std::string_view text);

}  // namespace deixis::ai
