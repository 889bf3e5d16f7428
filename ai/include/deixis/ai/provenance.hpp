// Provenance on demand: why an atom of one NPC's closure is true (its proof) or false (what failed), and
// which goals passed strength to a behaviour. Computed from the compiled brain and the masks after the
// fact, so running the brain costs nothing extra.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "deixis/ai/goals.hpp"
#include "deixis/ai/rules.hpp"

namespace deixis::ai {

/// One ground atom of an NPC's closure: a predicate and the working-memory slot it is about (-1 for a
/// nullary atom, which holds of the NPC itself).
struct Atom {
    int predicate = -1;
    int slot = -1;
};

/// How a node of a derivation got its truth.
enum class ProofKind : std::uint8_t {
    Sensor,        ///< written by the host (a Sensory or Nullary predicate): a leaf
    Rule,          ///< true, derived by `rule`: children are that rule's body literals, each with its proof
    Failed,        ///< false, and a rule defines it: children are, per rule, the first body literal that fails
    Undefined,     ///< false because no live rule defines it (closed world): a leaf
    Inconsistent,  ///< the masks say true but no rule's body holds: the masks are not this program's closure
};

/// One node of a derivation tree. A node is an atom, seen as a literal of its parent's rule body (the
/// root is the atom asked about). The literal holds when truth != negated.
///
/// Which proof is shown: when several rules derive a true atom, the node shows the FIRST rule in file
/// order whose body holds and whose positive body atoms were derived before the head (so recursion never
/// proves an atom from itself), and lists the other rules whose bodies hold in `alsoBy` (locations only,
/// not expanded). A false atom shows every rule of its head, each with its first failing body literal
/// (a positive literal that is false, or a negated one whose atom is true), itself explained.
/// Each atom is expanded once per tree: a later occurrence has `repeated` set and no children.
struct ProofNode {
    Atom atom;
    bool negated = false;         ///< this node is the literal `\+ atom` of its parent's rule
    bool truth = false;           ///< the atom's truth at this tick
    ProofKind kind = ProofKind::Sensor;
    int rule = -1;                ///< Rule: index into Program::rules of the rule that derived it
    std::vector<int> alsoBy;      ///< Rule: other rules (Program::rules indices) whose bodies hold too
    int fromRule = -1;            ///< the parent's rule this literal belongs to (-1 at the root)
    int literal = -1;             ///< position of the literal in that rule's body
    bool repeated = false;        ///< explained earlier in the same tree (children left out)
    std::vector<ProofNode> children;

    /// Whether the literal this node stands for holds (truth, or !truth when negated).
    bool holds() const { return truth != negated; }
};

/// Truth of an atom in `masks` (one mask per predicate, bit i = slot i; a nullary atom reads bit 0).
bool atomTruth(std::span<const RuleMask> masks, Atom atom);

/// The derivation of `atom` in one NPC's closure: a proof when it is true, the failures when it is false
/// (see ProofNode). `masks` holds program.numPredicates masks (more are ignored) after the closure ran;
/// `slots` is the NPC's slot count (1..64). An atom outside the tables gives an Undefined leaf.
ProofNode explainAtom(const BrainSpec& spec, const Program& program, std::span<const RuleMask> masks, int slots,
                      Atom atom);

/// Result of parseAtom: an atom, or one line saying what is wrong with the text.
struct AtomParse {
    Atom atom;
    bool ok = false;
    std::string error;
};
/// Reads `name` or `name(SLOT)` (SLOT a decimal slot number below `slots`) against the brain's predicates:
/// unknown names, a unary predicate without a slot, a nullary one with a slot, a function and a
/// predicate the brain never computes (no goal, behaviour or output needs it) are errors.
AtomParse parseAtom(const BrainSpec& spec, std::string_view text, int slots);

/// `name` as a brain file writes it ('$true' is `true`).
std::string predicateLabel(const BrainSpec& spec, int predicate);
/// `name(S)`, `name` for a nullary atom, or `\+ name(S)` when negated.
std::string atomLabel(const BrainSpec& spec, Atom atom, bool negated = false);
/// A rule as a brain file writes it, with X as its variable: `prey(X) :- hero(X), \+ hero_powered.`
std::string ruleText(const BrainSpec& spec, const Rule& rule);

// --- Goals: where a behaviour's strength on a slot came from --------------------------------------------

/// One predicate on a goal path, as GoalNetwork::evaluate saw it on the path's slot.
struct GoalStep {
    int predicate = -1;
    float strength = 0.0f;   ///< the predicate's total strength on the slot (every source summed)
    bool holds = false;      ///< its truth on the slot
    int precondition = -1;   ///< its position in the previous step's precondition list (-1: the goal's own predicate)
    bool negated = false;    ///< a `\+ P` precondition: it was passed the negated strength
};

/// How far a goal's strength got along a path towards the behaviour.
enum class PathEnd : std::uint8_t {
    Reaches,      ///< the behaviour received this goal's strength on the slot
    NotAsserted,  ///< the goal does not apply to the slot: its condition is false, the slot is empty, or
                  ///< it is a self goal (on a nullary predicate: slot 0 only) asked about another slot
    Satisfied,    ///< the step at `at` already holds (or, wanted false, is false): nothing flows on
    Diverted,     ///< the step at `at` passed its strength to an earlier unsatisfied precondition
    Undone,       ///< the step at `at` wants its negation: its strength went to its own behaviour instead
    Zero,         ///< the step at `at` has no strength on the slot (contributions summed to 0)
};

/// One static chain goal -> precondition -> ... -> the behaviour's predicate, evaluated on one slot.
struct GoalPath {
    int goal = -1;                 ///< index into BrainSpec::goals
    float contribution = 0.0f;     ///< what the goal asserted on the slot (strength x scale; 0 when not asserted)
    Atom condition;                ///< the atom that made the goal apply (predicate -1 when none did)
    bool conditionNegated = false; ///< the goal's condition is `\+ W`: it applies where W is false
    std::vector<GoalStep> steps;   ///< from the goal's predicate down to the behaviour's
    PathEnd end = PathEnd::NotAsserted;
    int at = -1;                   ///< the step where it stopped (Satisfied, Diverted, Undone, Zero)
    int divertedTo = -1;           ///< Diverted: the precondition (index into that step's list) that took it
};

/// Why a behaviour has (or lacks) strength on one slot.
struct BehaviorExplanation {
    int behavior = -1;
    int slot = 0;
    float strength = 0.0f;         ///< the behaviour's total strength on the slot
    BehaviorChoice choice;         ///< the behaviour's target this tick (best slot over all slots)
    std::vector<GoalPath> paths;   ///< every static path from a goal to the behaviour (at most kMaxGoalPaths)
    bool truncated = false;        ///< more paths exist than were listed
};

/// Paths listed per behaviour at most (goal networks are small; this only bounds pathological ones).
inline constexpr int kMaxGoalPaths = 64;

/// Inputs of explainBehavior: one NPC after GoalNetwork::evaluate.
struct GoalInputs {
    const BrainSpec* spec = nullptr;
    const GoalNetwork* network = nullptr;
    const GoalScratch* scratch = nullptr;   ///< after network->evaluate on these masks
    std::span<const SlotMask> masks;        ///< the predicate masks evaluate read
    SlotMask occupied = ~SlotMask{0};       ///< the slots holding objects (as passed to evaluate)
    const float* functions = nullptr;       ///< functionCount * slots values (as passed to evaluate), or null
    const Tick* lastUsed = nullptr;         ///< the NPC's slot recency (for the choice's tie-break), or null
};

/// Every static goal path to `behavior`, evaluated on `slot`, and the behaviour's strength and choice.
BehaviorExplanation explainBehavior(const GoalInputs& in, int behavior, int slot);

/// Index of behaviour `name` in the spec, or -1.
int findBehavior(const BrainSpec& spec, std::string_view name);

}  // namespace deixis::ai
