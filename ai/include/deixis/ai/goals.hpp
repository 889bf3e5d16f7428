// Prioritized goals (paper sections 6 and 8.1.2): per-slot strength vectors passed down ordered preconditions.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "deixis/ai/diagnostic.hpp"
#include "deixis/ai/working_memory.hpp"

namespace deixis::ai {

/// Where a declaration came from in the brain file, so build errors point at it. 0 = unknown.
struct SourcePos {
    int line = 0;
    int col = 0;
};

/// One entry of a goal predicate's ordered precondition list. `negated` = `\+ Q`: the precondition holds
/// when Q is false, and achieving it means achieving not-Q (a negative strength on Q).
struct Precondition {
    int predicate = -1;  // predicate index in the brain
    bool negated = false;
};

/// A predicate that can be a goal: its ordered preconditions and the behavior (action) that achieves it.
/// Predicates used as preconditions need no spec of their own; without one they have no preconditions
/// and no behavior (their strength is still computed and shown by introspection).
struct GoalPredicateSpec {
    int predicate = -1;
    std::vector<Precondition> preconditions;  // in order: strength goes to the first unsatisfied one
    int behavior = -1;                        // behavior index achieving this predicate, -1 = none
    SourcePos pos;
};

/// A goal asserted on a predicate every tick, with a strength per slot:
/// strength * (function value of the slot, when scaleFunction >= 0) on each slot where `whenPredicate`
/// holds (or does not hold, when whenNegated). whenPredicate = -1 means the host asserts it instead,
/// through GoalNetwork::evaluate's hostGoals input (the spec then only declares the predicate a goal).
struct GoalAssertionSpec {
    int predicate = -1;
    float strength = 0.0f;    // may be negative: achieve the negation. Usually -10..10
    int whenPredicate = -1;   // slots the goal applies to; -1 = host-asserted
    bool whenNegated = false;
    int scaleFunction = -1;   // index into the NPC's float functions, -1 = unscaled
    SourcePos pos;
};

/// Everything a GoalNetwork is built from, all by index. Names are optional and only used in messages.
struct GoalNetworkSpec {
    int predicateCount = 0;   // size of the brain's predicate table (masks arrays are this long)
    int behaviorCount = 0;
    int functionCount = 0;    // float functions per slot the NPC has (FloatFunctions::count)
    int slots = kDefaultSlots;
    std::vector<GoalPredicateSpec> goals;
    std::vector<GoalAssertionSpec> assertions;
    std::string file;                         // brain file name for diagnostics
    std::vector<std::string> predicateNames;  // optional, for messages (index -> name)
    /// Optional, per predicate: 1 = nullary (a fact about the NPC itself, not about a slot's object).
    /// A goal asserted on a nullary predicate is a *self goal*: it lands on slot 0 alone, whether or not
    /// that slot holds an object, whenever its condition holds (a nullary condition: it is true; a unary
    /// one: it holds for some occupied slot). That is how "nothing in mind: wander" works with empty
    /// memory. Empty vector = no predicate is nullary.
    std::vector<std::uint8_t> nullary;
};

/// The chosen target of one behavior: the slot with the largest |strength|. slot = -1: inactive.
struct BehaviorChoice {
    int slot = -1;
    float strength = 0.0f;  // > 0 achieve the predicate, < 0 achieve its negation
    bool active() const { return slot >= 0; }
};

/// One behavior an NPC chose a target for (GoalBatch's compact output): the behavior and its choice.
struct ActiveChoice {
    int behavior = -1;
    BehaviorChoice choice;  // always active here
};

struct GoalNetworkBuild;

/// Per-call working arrays of GoalNetwork::evaluate (strength per network node and per behavior, one float
/// per slot). Make one with GoalNetwork::makeScratch and reuse it: evaluate never allocates.
/// The active masks record which slots received a contribution; strengths outside them are exactly 0, so
/// a call only clears and scans what the previous one touched (most goals are idle most of the time).
/// evaluateBatch uses the lane arrays instead (and leaves the per-NPC arrays unspecified).
struct GoalScratch {
    std::vector<float> nodeStrength;      // [node][slot]
    std::vector<float> behaviorStrength;  // [behavior][slot]
    std::vector<SlotMask> nodeActive;     // [node]: slots with a contribution
    std::vector<SlotMask> behaviorActive; // [behavior]: slots with a contribution
    std::vector<SlotMask> maskRow;        // evaluateBatch with byteMasks and more than 8 slots: one NPC's masks
    std::vector<float> lanes;             // evaluateBatch up to 8 slots: [row][kGoalLaneBlock NPCs][8 slots]
                                          //   (rows: the nodes that can reach a behavior, then the behaviors;
                                          //   stale between blocks, see laneNpcs; the first 64-byte aligned float is used)
    std::vector<std::uint64_t> laneNpcs;  // [row]: bit k = NPC k of the block has a contribution on that row (its entry counts)
    std::vector<std::uint8_t> laneConstant;  // [node row]: 1 = its entries are one strength, not in `lanes` (all 0 between calls)
    std::vector<std::uint8_t> laneBytes;  // evaluateBatch: per-block byte columns (one byte of slot bits per NPC)
    std::vector<BehaviorChoice> laneChoices;         // evaluateBatch: one block's choices, all inactive between calls
    std::vector<ActiveChoice> laneList;              // evaluateBatch, compact output: [NPC of the block][behaviors]
    std::vector<int> laneListCount;                  //   entries of each NPC's list (all 0 between calls)
};

/// NPCs evaluateBatch takes through the network at once (up to 8 slots): one 64-bit word says which of
/// them a goal node touches, so a node visits only those, with no per-NPC branch.
inline constexpr int kGoalLaneBlock = 64;

/// Inputs and outputs of GoalNetwork::evaluateBatch (all NPCs sharing a brain). Pointers not marked
/// "required" may be null. Exactly one of masks / byteMasks must be given, and at least one of the two
/// outputs: the dense `choices` (every behavior of every NPC) and/or the compact `active` + `activeEnd`
/// (only the active choices; a host whose NPCs act on a few of many behaviors reads and writes far less).
struct GoalBatch {
    int npcs = 0;                           // in
    const SlotMask* masks = nullptr;        // in: NPC n's predicate p mask at masks[n * maskStride + p]
    std::size_t maskStride = 0;             // in: usually predicateCount
    const std::uint8_t* byteMasks = nullptr;// in: predicate-major bytes, [p * byteMaskStride + n] (slots <= 8 only)
    std::size_t byteMaskStride = 0;         // in: 0 = npcs. BatchedExecutor::byteLanes gives kBatchBlock
    const Tick* lastUsed = nullptr;         // in: [n * slots + slot] (WorkingMemoryPool layout); null = no recency
    const SlotMask* occupied = nullptr;     // in: [n] slots holding objects (WorkingMemoryPool::occupiedRow());
                                            //     null = every slot. Asserted goals never land outside it.
    const float* hostGoals = nullptr;       // in: [n * nodeCount * slots + node * slots + slot]
    const float* functions = nullptr;       // in: [n * functionCount * slots + f * slots + slot]
    BehaviorChoice* choices = nullptr;      // out: [n * behaviorCount + b], every behavior (inactive: slot -1)
    /// out, compact: NPC n's active choices, in ascending behavior order, are active[activeEnd[n - 1] ..
    /// activeEnd[n]) (from 0 for n = 0), each the same choice `choices` would hold. Room for
    /// npcs * behaviorCount entries must be there (each NPC may have every behavior active); entries past
    /// activeEnd[npcs - 1] may be overwritten. Both pointers or neither (one alone: the call writes nothing).
    ActiveChoice* active = nullptr;
    int* activeEnd = nullptr;               // out, with `active`: [n]
    /// in: write choices with non-temporal stores, past the caches. For outputs far larger than a cache
    /// that are not read back at once (thousands of NPCs x dozens of behaviors); it halves their memory
    /// traffic. Calls writing 4 MB or more do it anyway. Same results either way.
    bool streamChoices = false;
};

namespace detail {
/// evaluateBatch's form of a network (internal; built once by GoalNetwork::build). Only nodes from which
/// strength can reach a behavior get a lane row: a node with neither preconditions nor a behavior (a sensor
/// named as a precondition) is where strength ends, and its strength is never part of a choice.
struct LaneNode {
    int predicate = -1;
    int behavior = -1;   // -1 = none
    int row = -1;        // lane row of this node
    int firstPre = 0;    // range into LaneProgram::pres
    int preCount = 0;
    /// +1: every strength it can receive is > 0 (plain preconditions of other nodes, positive unscaled
    /// goals), -1: every one is < 0 (negated preconditions, negative unscaled goals), 0: either. When
    /// known (and no host goals), a slot's sign is "received something": no per-NPC sign test is needed.
    int sign = 0;
    /// The only node whose strength reaches its behavior (the usual case: one behavior per predicate):
    /// the behavior's slot is picked right there, with no behavior row to sum into.
    bool soleSource = false;
};
struct LanePre {
    int predicate = -1;
    int childRow = -1;   // -1: the precondition's node leads to no behavior (only its mask matters)
    bool negated = false;
};
struct LaneAssertion {
    int row = -1;
    float strength = 0.0f;
    int whenPredicate = -1;
    int scaleFunction = -1;
    bool whenNegated = false;
    bool self = false;
    bool nullaryWhen = false;
};
struct LaneProgram {
    std::vector<LaneNode> nodes;            // topological order, rows 0..rows-1 in the same order
    std::vector<LanePre> pres;
    std::vector<LaneAssertion> assertions;  // declaration order; those on row-less nodes are left out
    std::vector<int> nodeRow;               // network node -> lane row or -1 (hostGoals are per node)
    std::vector<int> predicates;            // every predicate whose mask the lanes read, ascending
    std::vector<char> soleBehavior;         // per behavior: 1 = reached from one node only (see soleSource)
    /// Choices are made in node order (sole sources), then for the other behaviors in ascending order. When
    /// that order of behaviors ascends, every NPC's compact list is made sorted and needs no sort.
    bool listsMadeSorted = false;
    int rows = 0;                           // node rows; behavior b's row is rows + b
};

/// Which lane kernel evaluateBatch runs: 0 = the fastest this CPU has (the default), 1 = plain C++,
/// 2 = SSE2, 3 = AVX2, 4 = AVX2 with AVX-512F loops over whole blocks (ignored when the CPU or build
/// lacks it). All give the same bits; this exists so tests can check that on one machine. Not thread-safe: call it while no evaluateBatch runs.
void useLaneKernel(int which);
}  // namespace detail

/// The compiled goal network of one brain, shared by all NPCs using it (immutable after build).
///
/// Per tick and NPC, evaluate() starts from the asserted strengths and walks the goal predicates in
/// topological order (parents before preconditions). For each slot with nonzero strength s on predicate P:
/// - *Satisfied*: P is satisfied for the slot when s > 0 and P's bit is set, or s < 0 and it is clear
///   (a negative strength asks for not-P). A satisfied goal propagates nothing.
/// - *Positive, unsatisfied*: s goes to the FIRST unsatisfied precondition in order (`Q` unsatisfied when
///   Q's bit is clear, `\+ Q` when it is set; `\+ Q` passes -s to Q). When all preconditions hold, P's
///   behavior gets s on that slot.
/// - *Negative, unsatisfied*: the preconditions are how to achieve P, not how to undo it, so they get
///   nothing; P's behavior gets s directly (sign negative: "undo P", e.g. look away for LookingAt).
/// - *Summing*: a predicate that several goals pass strength to receives the SUM, before its own
///   satisfaction test (so +2 from one parent and -1 from another nets +1). A behavior achieving several
///   predicates likewise gets the sum.
/// - *Cycles* among preconditions make the order undefined: build() rejects them, naming the cycle.
/// - *Empty slots* hold nobody: brain-asserted goals are limited to the occupied slots the host passes
///   (default: all), since a negated or nullary condition is true of an empty slot too. Self goals (on a
///   nullary predicate, see GoalNetworkSpec::nullary) are about the NPC, not an object: they use slot 0
///   as their one lane, occupied or not, and their behavior's target slot means nothing.
/// - *Layout*: evaluate() keeps flat arrays, one float row per node and behavior; at 8 slots propagation is
///   branch-free (masks select whole lanes), other sizes loop over set bits. evaluateBatch() up to 8 slots
///   runs blocks of kGoalLaneBlock NPCs through the network node by node (8 float lanes per NPC and node,
///   SSE2, or AVX2 and AVX-512F when the CPU has them: the same IEEE additions in the same order, no fused
///   multiply-add), visiting only the NPCs a node received strength for, or all of a block's entries at
///   once when most of them did. Beyond 8 slots it runs evaluate() per NPC. All
///   of these agree bit for bit on every input, overflowing sums included (tested).
/// Re-firing when a precondition is clobbered needs no state: every tick recomputes from the masks.
///
/// best(): the slot with the highest |strength|; ties by recency (larger lastUsed first), then lower slot
/// index. Strength exactly 0 on every slot = inactive (slot -1). Summation order is fixed (topological,
/// then precondition order), so results are bit-for-bit reproducible.
class GoalNetwork {
public:
    /// Validate and compile. Errors: index out of range, a predicate with two precondition specs,
    /// precondition cycles (message names the predicates on the cycle), bad slot count.
    static GoalNetworkBuild build(const GoalNetworkSpec& spec);

    int slots() const { return slots_; }
    int predicateCount() const { return predicateCount_; }
    int behaviorCount() const { return behaviorCount_; }
    int functionCount() const { return functionCount_; }
    /// Predicates taking part in the network (goals, preconditions, asserted), in topological order.
    int nodeCount() const { return static_cast<int>(nodePredicate_.size()); }
    /// Node of a predicate (for hostGoals indexing and strength()), -1 when it is not in the network.
    int node(int predicate) const;
    /// Predicate of a node.
    int nodePredicate(int node) const { return nodePredicate_[static_cast<std::size_t>(node)]; }
    /// Behavior achieving a predicate, -1 if none.
    int behaviorOf(int predicate) const;

    /// Working arrays sized for this network.
    GoalScratch makeScratch() const;

    /// One NPC. masks: predicateCount masks (bit i = slot i). hostGoals: nodeCount*slots strengths added
    /// to the asserted ones, or null. functions: functionCount*slots values, or null (scale treated as 1).
    /// occupied: the slots holding objects (WorkingMemoryPool::occupied); brain-asserted goals are limited
    /// to them, so `\+ friend` or a nullary condition never sends a behavior to an empty slot.
    /// Non-finite host strengths or scaled strengths count as 0. Results stay in `scratch` until the next call.
    void evaluate(const SlotMask* masks, const float* hostGoals, const float* functions, GoalScratch& scratch,
                  SlotMask occupied = ~SlotMask{0}) const;

    /// Goal strength vector of a predicate after evaluate (slots floats), empty if not in the network.
    std::span<const float> strength(const GoalScratch& scratch, int predicate) const;
    /// Strength vector of a behavior after evaluate (slots floats).
    std::span<const float> behaviorStrength(const GoalScratch& scratch, int behavior) const;
    /// The behavior's target after evaluate; lastUsed = the NPC's slots recency ticks, or null.
    BehaviorChoice best(const GoalScratch& scratch, int behavior, const Tick* lastUsed) const;

    /// All NPCs sharing this brain: evaluate + best() for every behavior, into batch.choices and/or the
    /// compact batch.active list (the same slots and the same strength bits, about 10x faster at 100
    /// goals). Disjoint ranges of NPCs may be evaluated on several threads at once, each with its own
    /// scratch. The closure can be read in place:
    /// byteMasks = BatchedExecutor::byteLanes(block), byteMaskStride = kBatchBlock, one call per block.
    void evaluateBatch(const GoalBatch& batch, GoalScratch& scratch) const;

    /// Canonical text of the network, one line per fact: a header (slots, sizes), every node in topological
    /// order with its behavior and ordered preconditions (`\+` for negated ones), every brain-asserted goal
    /// in declaration order with its strength (shortest text that reads back as the same float), condition
    /// (`\+` when negated), self-goal flag, nullary-condition flag and scale function. Names come from the
    /// arguments (missing or empty: `p<index>`, `b<index>`); every name is followed by `#index`, so two
    /// built networks are the same network (same tables, same evaluation) exactly when their descriptions
    /// are equal, whatever names are passed.
    std::string describe(const std::vector<std::string>& predicateNames,
                         const std::vector<std::string>& behaviorNames) const;

private:
    GoalNetwork() = default;
    friend struct GoalNetworkCompiler;  // build(): fills the private tables
    void evaluateBatchPerNpc(const GoalBatch& batch, GoalScratch& scratch) const;
    void propagate(const SlotMask* masks, const float* hostGoals, const float* functions, SlotMask occupied,
                   GoalScratch& scratch) const;
    template <int S>  // S = slots known at compile time (8, the default), or 0 = any
    void propagateFor(const SlotMask* masks, const float* hostGoals, const float* functions, SlotMask occupied,
                      GoalScratch& scratch) const;

    struct Node {
        int predicate = -1;
        int firstPre = 0;  // range into prePredicate_/preNegated_
        int preCount = 0;
        int behavior = -1;
    };
    struct Assertion {
        int node = -1;
        float strength = 0.0f;
        int whenPredicate = -1;
        bool whenNegated = false;
        int scaleFunction = -1;
        bool self = false;           // goal on a nullary predicate: one lane (slot 0), ignores occupancy
        bool nullaryWhen = false;    // the condition is nullary: it holds on every slot or none
    };

    int slots_ = kDefaultSlots;
    int predicateCount_ = 0;
    int behaviorCount_ = 0;
    int functionCount_ = 0;
    std::vector<Node> nodes_;              // topological order
    std::vector<int> nodePredicate_;       // node -> predicate
    std::vector<int> predicateNode_;       // predicate -> node or -1
    std::vector<int> prePredicate_;        // flattened preconditions: predicate index
    std::vector<int> preNode_;             // flattened preconditions: node index
    std::vector<std::uint8_t> preNegated_; // flattened preconditions: 1 = \+
    std::vector<Assertion> assertions_;    // brain-asserted goals (whenPredicate >= 0)
    std::vector<int> usedPredicates_;      // every predicate whose mask propagate() reads, ascending
    detail::LaneProgram lanes_;            // evaluateBatch's form (up to 8 slots)
};

/// GoalNetwork::describe as a free function: the network's canonical text (see there).
std::string describe(const GoalNetwork& network, const std::vector<std::string>& predicateNames,
                     const std::vector<std::string>& behaviorNames);

/// Result of GoalNetwork::build: a network, or the reasons there is none (positioned when the specs carry pos).
struct GoalNetworkBuild {
    std::optional<GoalNetwork> network;
    std::vector<Diagnostic> diagnostics;
};

}  // namespace deixis::ai
