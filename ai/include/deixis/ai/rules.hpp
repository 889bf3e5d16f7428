// The brain-file language of deixis_ai: parse + check + compile unary Horn rules, and run them per NPC or batched.
#pragma once

// ---------------------------------------------------------------------------------------------------------
// Brain files (`assets/brains/*.pl`) are valid Prolog text: SWI-Prolog can consult them.
//
//   % comments, /* block comments */
//   :- sensor(hero/1).                 % host-written unary predicate (one bit per working-memory slot)
//   :- sensor([visible/1, near/1]).    % a list of indicators works too
//   :- sensor(hurt/0).                 % host-written nullary predicate: broadcast to every slot
//   :- function(distance/1).           % host-written per-slot float (goals may read it; rules may not)
//   :- output(chase/1).                % keep a derived predicate the host reads although no goal needs it
//   :- dynamic hero/1.                 % accepted and ignored (lets SWI-Prolog call sensors with no clauses)
//   :- table chase/1.                  % accepted and ignored
//   sensor(hero/1).                    % the fact forms of sensor/function/output work too (SWI-Prolog
//                                      %   then consults the file without "unknown procedure" errors)
//
//   chase(X) :- hero(X), visible(X), \+ afraid.       % rules: one variable, conjunction, \+ negation
//   afraid :- hurt, \+ powered.                        % nullary rules (body must be nullary too)
//   reachable(X) :- near(X).                           % positive recursion is allowed:
//   reachable(X) :- linked(X), reachable(X).           %   least fixpoint within its stratum
//   p(X) :- q(X) ; r(X).                               % `;` is accepted and split into one clause per branch
//
//   goal(sit_on, 1.0, chair).          % goal on sit_on, strength 1.0, for slots where chair/1 holds
//   goal(look_at, -0.5, true).         % `true`: every slot; negative strength = achieve the negation
//   goal(flee, 2.0, chaser, distance). % strength scaled per slot by a function's value
//   goal(patrol, 1.0, host).           % the host asserts this goal's strengths itself
//   precondition(sit_on, [near, \+ facing_away]).      % ordered: strength flows to the first unsatisfied
//   behavior(goto, near, [resource(legs, 2)]).         % leaf behavior `goto` achieves near/1, uses legs
//
// At most one precondition/2 and one behavior per achieved predicate (a behavior may achieve several).
// loadBrain (brain.hpp) compiles a file and builds its GoalNetwork from goals, preconditions and behaviors.
//
// Semantics: the perfect model of the stratified program under the closed-world assumption. The one
// variable ranges over the NPC's working-memory slots (in `brain eval`: over every constant of FACTS),
// so `p(X) :- \+ q(X).` is true of every slot where q is false (the host ignores empty slots). A nullary
// atom in a body is all-ones or all-zeros across the slots. A nullary head may not depend on a unary
// literal (that would be an existential over slots, which the per-slot word operations cannot express).
//
// Diagnostics (all `file:line:col`, deixis::ai::Diagnostic):
//   errors  : syntax; arity above 1; a name used with two arities; a second variable in a clause; a
//             constant argument in a rule; a nullary head over a unary body; a rule for a sensor or
//             function; a function used in a rule; recursion through negation (names the cycle);
//             malformed or unknown names in goal/precondition/behavior declarations.
//   warnings: a body predicate that is neither a declared sensor nor defined by any rule: it is always
//             false (closed world); an unknown directive (ignored).
// A plain rule file (no declaration at all) needs no sensor list: every predicate that no rule defines
// is a host-written input (Sensory/Nullary), and every predicate is live (nothing is removed as dead).
// In eval mode (`brain eval`) there are no declarations: every predicate is an output, and a body
// predicate that no rule or fact defines is simply empty.
//
// Reserved names (declarations, never rules): goal/3, precondition/2, behavior/3 facts and the
// directives above. `true/0` means "always".
// ---------------------------------------------------------------------------------------------------------

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <memory>
#include <string>
#include <string_view>
#include <span>
#include <vector>

#include "deixis/ai/diagnostic.hpp"

namespace deixis::ai {

/// Bit i = slot i of one NPC's working memory (same convention as SlotMask in working_memory.hpp).
using RuleMask = std::uint64_t;

/// Most slots a compiled program can run on (one 64-bit word).
constexpr int kMaxRuleSlots = 64;

/// What writes a predicate's mask.
enum class PredicateKind : std::uint8_t {
    Sensory,   ///< unary, written by the host every tick
    Nullary,   ///< nullary sensor written by the host (setNullary: all slots or none)
    Derived,   ///< computed by rules (unary or nullary); no rule = always false
    Function,  ///< per-slot float written by the host; has no mask, never in a rule
};

/// One row of the predicate table. The index of the row is the predicate's register in a Program.
struct PredicateInfo {
    std::string name;
    int arity = 1;                 ///< 0 or 1
    PredicateKind kind = PredicateKind::Derived;
    bool live = true;              ///< false: no goal/behavior/output needs it, so no code computes it
    int line = 0, col = 0;         ///< first mention in the file
};

/// A literal of a body or precondition list: predicate index, possibly negated (`\+ p`).
struct RuleLiteral {
    int predicate = -1;
    bool negated = false;
};

/// One clause after checking: head :- body (a conjunction of literals). Empty body = always true.
struct Rule {
    int head = -1;
    std::vector<RuleLiteral> body;
    int line = 0, col = 0;         ///< position of the clause head
};

/// goal(Pred, Strength, When[, Function]): assert Strength on Pred for every slot where When holds.
/// When = `true` uses the built-in all-slots predicate '$true'/0; `\+ W` negates; `host` = the host
/// asserts the strengths itself (the declaration only makes Pred a goal).
struct GoalDecl {
    int predicate = -1;
    double strength = 1.0;         ///< any sign; negative = achieve \+ Pred. Usually -10..10
    int when = -1;                 ///< predicate index; -1 = host-asserted
    bool whenNegated = false;
    int scaleFunction = -1;        ///< function index (order of :- function declarations), -1 = unscaled
    int line = 0, col = 0;
};

/// precondition(Pred, [L1, L2, ...]): ordered conditions for achieving Pred.
struct PreconditionDecl {
    int predicate = -1;
    std::vector<RuleLiteral> conditions;
    int line = 0, col = 0;
};

/// resource(Name, Priority) in a behavior declaration.
struct ResourceRequestDecl {
    int resource = -1;             ///< index into BrainSpec::resources
    double priority = 1.0;         ///< larger wins; typical 1..10
};

/// behavior(Name, Achieves, [resource(R, P), ...]).
struct BehaviorDecl {
    std::string name;
    int achieves = -1;             ///< predicate index
    std::vector<ResourceRequestDecl> resources;
    int line = 0, col = 0;
};

/// Everything the host needs to know about a brain, by index, with names for introspection. Plain data.
struct BrainSpec {
    std::vector<PredicateInfo> predicates;
    std::vector<std::string> resources;        ///< distinct resource names in order of first use
    std::vector<GoalDecl> goals;
    std::vector<PreconditionDecl> preconditions;
    std::vector<BehaviorDecl> behaviors;
    std::vector<int> functions;                ///< predicate index of each function, in declaration order

    /// Index of predicate `name`, or -1.
    int findPredicate(std::string_view name) const;
    /// Index of resource `name`, or -1.
    int findResource(std::string_view name) const;
};

/// One instruction of the flat program: dst = (p1 & p2 & ... ) & ~(n1 | n2 | ...), or `dst |= ...` when
/// accumulate. Operands are register indices in Program::operands[firstOperand ..], positives first.
/// With no positive operand the conjunction starts from all ones. At most kMaxInstrOperands operands.
struct Instr {
    std::uint32_t dst = 0;
    std::uint32_t firstOperand = 0;
    std::uint8_t numPositive = 0;
    std::uint8_t numNegative = 0;
    bool accumulate = false;       ///< or-store into dst instead of store
    bool clear = false;            ///< dst = 0 (operands ignored)
};

/// Longest operand list of one Instr; longer conjunctions are split through temporaries.
constexpr int kMaxInstrOperands = 6;

/// A run of instructions for one stratum component. A recursive block is repeated until none of its
/// heads changes (monotone, so at most slots * heads + 1 passes).
struct ProgramBlock {
    std::uint32_t firstInstr = 0;
    std::uint32_t numInstrs = 0;
    bool recursive = false;
    std::vector<std::uint32_t> heads;  ///< predicate registers the block defines
};

/// The compiled, straight-line form of a rule set. Registers [0, numPredicates) are the predicate masks
/// (same indices as BrainSpec::predicates), [numPredicates, numRegisters) are shared temporaries.
struct Program {
    int numPredicates = 0;
    int numRegisters = 0;
    std::vector<Instr> instrs;
    std::vector<std::uint32_t> operands;
    std::vector<ProgramBlock> blocks;
    std::vector<Rule> rules;           ///< the live rules, in stratum order (naive executor, peers, dumps)
    std::vector<int> ruleStratum;      ///< stratum of each rule (0 = lowest, +1 per negation), for salience in peers
    std::vector<int> ruleBlock;        ///< index into blocks of each rule
    int sharedPrefixes = 0;            ///< conjunction prefixes computed once and reused (CSE)
    int deadRules = 0;                 ///< rules removed because nothing needs their head

    /// Readable listing: one instruction per line, `r12 = hero & visible & ~afraid`.
    std::string dump(const BrainSpec& spec) const;
};

/// How to compile (Box2D-style definition struct).
struct CompileOptions {
    std::string fileName = "<brain>";  ///< used in diagnostics
    /// Eval mode: no declarations expected, every predicate is an output, undefined = empty (no warning).
    bool evalMode = false;
};

/// Result of compileBrain. When ok() is false, spec/program are incomplete and must not be run.
struct CompiledBrain {
    BrainSpec spec;
    Program program;
    std::vector<Diagnostic> diagnostics;  ///< errors and warnings in file order
    bool ok() const { return !hasErrors(diagnostics); }
};

/// Parse, check, stratify and compile a brain file held in memory. Never throws on bad input.
CompiledBrain compileBrain(std::string_view source, const CompileOptions& options = {});

/// One NPC at a time, each mask a uint64_t word (bit i = slot i), up to 64 slots. Owns one register file.
class ScalarExecutor {
public:
    /// The program must outlive the executor.
    explicit ScalarExecutor(const Program& program);
    /// Host writes a sensory mask (or a nullary one: 0 or ~0).
    void setMask(int predicate, RuleMask mask) { regs_[static_cast<std::size_t>(predicate)] = mask; }
    void setNullary(int predicate, bool value) { setMask(predicate, value ? ~RuleMask{0} : 0); }
    /// Mask of any predicate after run() (all 64 bits; bits of unused slots are meaningless).
    RuleMask mask(int predicate) const { return regs_[static_cast<std::size_t>(predicate)]; }
    /// Compute every derived predicate from the current inputs.
    void run();
    /// Run over an external register file of program.numRegisters words (for hosts that own the state).
    static void run(const Program& program, RuleMask* registers);

private:
    const Program* program_;
    std::vector<RuleMask> regs_;
};

/// Reference evaluator, one object (slot) at a time: a plain bool per atom, rules iterated to fixpoint
/// per stratum, straight from Program::rules. Slow by design: the baseline the benchmark compares with.
class NaiveExecutor {
public:
    /// `slots` objects per NPC (1..64). The program must outlive the executor.
    NaiveExecutor(const Program& program, int slots);
    void setMask(int predicate, RuleMask mask);
    void setNullary(int predicate, bool value) { setMask(predicate, value ? ~RuleMask{0} : 0); }
    /// Mask after run(), restricted to the low `slots` bits.
    RuleMask mask(int predicate) const;
    void run();

private:
    const Program* program_;
    int slots_;
    std::vector<std::uint8_t> truth_;  // [slot][predicate]
};

namespace detail {
struct ClosurePlan;  // the executor's schedule (batched_plan.hpp, private)
struct ColumnProgram;  // the schedule compiled to machine code (exec_jit.hpp, private)
}

/// All NPCs sharing a brain at once. Layout: blocks of kBatchBlock NPCs, inside a block predicate-major
/// (`lane[predicate][npc]`). run() computes the closure of 256 bytes of lanes at a time (256 NPCs up to
/// 8 slots) in a per-thread scratch that stays in cache: the registers are renamed onto scratch rows by
/// live range, so the scratch holds what is alive at once (400 rows, 100 KB, for 1000 rules), not every
/// register. Only sensor rows are read from the block and only kept predicates written back; temporaries
/// and unkept derived predicates never reach memory. Every instruction is one branch-free loop over the
/// lanes that GCC vectorizes (SSE2 baseline; AVX2 and AVX-512 copies are picked at run time when the CPU
/// has them; all bitwise integer code, so results are identical). Measured by `deixis bench kernel`
/// against its floor_ns_per_npc_tick (see the README's benchmark section).
/// Lane width follows the slot count: 1 byte up to 8 slots, then 2, 4, 8 bytes.
/// Memory: numPredicates * laneBytes per NPC, rounded up to whole blocks.
class BatchedExecutor {
public:
    /// NPCs per block (lanes processed by one instruction).
    static constexpr int kBatchBlock = 512;

    /// `npcs` NPCs of `slots` slots (1..64). All masks start at 0. The program must outlive the executor.
    /// run() writes back every predicate's mask (mask(), byteLanes() and copyMasks() see all of them).
    BatchedExecutor(const Program& program, int npcs, int slots = 8);
    /// The same, writing back only the derived predicates in `keep` (those the host's goals read): the
    /// masks of the other derived predicates stay 0 in the block's lanes. Sensors are always kept.
    BatchedExecutor(const Program& program, int npcs, int slots, std::span<const int> keep);
    int npcs() const { return npcs_; }
    int slots() const { return slots_; }
    /// Host writes a sensory mask of one NPC (bits >= slots are dropped). One call per mask: for many
    /// masks per tick prefer setMasks (a column at a time) or lanes()/writer() (direct stores).
    void setMask(int npc, int predicate, RuleMask mask);
    void setNullary(int npc, int predicate, bool value) { setMask(npc, predicate, value ? ~RuleMask{0} : 0); }

    // ---- Writing inputs at memory speed ---------------------------------------------------------------
    // NPC n's mask of predicate p lives in block n / kBatchBlock, lane n % kBatchBlock, of laneBytes()
    // bytes; a block's lanes of one predicate are contiguous, and its predicates follow each other. A host
    // that senses predicate by predicate writes a column per call (setMasks); one that senses NPC by NPC
    // stores straight into the lanes (writer()); one that computes masks in place fills lanes() itself.
    // None of them allocates or checks more than the range once; results are those of setMask.
    // Measured (`deixis bench kernel`, 64 sensors, 8 slots, 10k NPCs), per NPC tick: setMasks from a block's
    // columns just sensed ~10 ns (from 8-bit columns ~3 ns); writer() ~90 ns, because NPC-major stores
    // transpose into predicate-major lanes (64 cache lines per NPC); setMask ~170-220 ns.

    /// Bytes per lane: 1 up to 8 slots, 2 up to 16, 4 up to 32, else 8.
    int laneBytes() const { return laneBytes_; }
    /// Blocks of kBatchBlock NPCs (the last one may be partly used).
    int blocks() const { return numBlocks_; }
    /// Predicate `predicate`'s masks of NPCs [first, first + masks.size()), in one call (bits >= slots are
    /// dropped). Any range works; one block's column (first a multiple of kBatchBlock, kBatchBlock masks)
    /// is one contiguous narrowing copy. NPCs outside [0, npcs()) are ignored.
    void setMasks(int predicate, int first, std::span<const RuleMask> masks);
    /// The same from 8-bit masks (any slot count: bit i = slot i; slots above 8 are cleared).
    void setMasks(int predicate, int first, std::span<const std::uint8_t> masks);
    /// One block's lanes of one predicate, for a host that writes them itself: element k is NPC
    /// block * kBatchBlock + k. L must be the unsigned type of laneBytes() bytes (std::uint8_t up to 8
    /// slots), else the span is empty. Bits above slots() must be 0 (they would leak into the closure's
    /// unused lanes, never into masks the executor returns, but keep them clear).
    template <class L>
    std::span<L> lanes(int block, int predicate) {
        if (sizeof(L) != static_cast<std::size_t>(laneBytes_) || block < 0 || block >= numBlocks_ || predicate < 0 ||
            predicate >= rows_)
            return {};
        return {reinterpret_cast<L*>(laneAddress(block, predicate)), static_cast<std::size_t>(kBatchBlock)};
    }
    /// Read-only view of every register of one block for slots <= 8 (else null): predicate p of NPC
    /// block * kBatchBlock + k at [p * kBatchBlock + k]. After run(), pass it to GoalNetwork::evaluateBatch
    /// as GoalBatch::byteMasks with byteMaskStride = kBatchBlock: goals then read the closure in place.
    const std::uint8_t* byteLanes(int block) const {
        if (laneBytes_ != 1 || block < 0 || block >= numBlocks_) return nullptr;
        return storage_.data() + static_cast<std::size_t>(block) * static_cast<std::size_t>(rows_) * kBatchBlock;
    }

    /// Inline stores into the lanes, for a host that writes NPC by NPC: set() is setMask without the call
    /// (a shift, a multiply-add and one store). Valid while the executor lives; copy it freely.
    class MaskWriter {
    public:
        void set(int npc, int predicate, RuleMask mask) const {
            const auto n = static_cast<std::size_t>(static_cast<unsigned>(npc));
            const std::size_t at = ((n / kBatchBlock) * registers_ + static_cast<std::size_t>(predicate)) * kBatchBlock +
                                   n % kBatchBlock;
            mask &= keep_;
            switch (laneBytes_) {
                case 1: base_[at] = static_cast<std::uint8_t>(mask); break;
                case 2: store<std::uint16_t>(at, mask); break;
                case 4: store<std::uint32_t>(at, mask); break;
                default: store<std::uint64_t>(at, mask); break;
            }
        }
        void setNullary(int npc, int predicate, bool value) const { set(npc, predicate, value ? ~RuleMask{0} : 0); }

    private:
        friend class BatchedExecutor;
        template <class L>
        void store(std::size_t at, RuleMask mask) const {
            const L v = static_cast<L>(mask);
            std::memcpy(base_ + at * sizeof(L), &v, sizeof v);
        }
        unsigned char* base_ = nullptr;
        std::size_t registers_ = 0;
        RuleMask keep_ = 0;
        int laneBytes_ = 1;
    };
    /// A MaskWriter for this executor (bits >= slots are dropped, as with setMask).
    MaskWriter writer();
    /// Mask of one NPC after run(), restricted to the low `slots` bits.
    RuleMask mask(int npc, int predicate) const;
    /// Bulk mask(): for NPCs [first, last) and each of `predicates`, rows[npc * rowStride + predicate] =
    /// mask(npc, predicate). One pass per predicate over contiguous lanes, for hosts that keep an NPC-major
    /// copy of the derived masks (far cheaper than one mask() call per NPC and predicate).
    void copyMasks(std::span<const int> predicates, RuleMask* rows, std::size_t rowStride, int first, int last) const;
    /// Compute every derived predicate of every NPC.
    void run();
    /// The same for the blocks (kBatchBlock NPCs each) holding NPCs [first, last) only. Calls on ranges
    /// that share no block touch disjoint memory, so threads may run them at once: split on multiples of
    /// kBatchBlock. Results are identical to run().
    void run(int first, int last);
    /// AI rule state per NPC in bytes (every predicate's lane; temporaries live in the scratch only).
    std::size_t bytesPerNpc() const;
    /// Bytes of the per-thread scratch run() computes a sub-block in (kept in the L1 cache).
    std::size_t scratchBytes() const;

private:
    BatchedExecutor(const Program& program, int npcs, int slots, std::span<const int> keep, bool keepAll);
    unsigned char* laneAddress(int block, int predicate) {
        return storage_.data() + (static_cast<std::size_t>(block) * static_cast<std::size_t>(rows_) +
                                  static_cast<std::size_t>(predicate)) * kBatchBlock * static_cast<std::size_t>(laneBytes_);
    }
    template <class Source>
    void setColumn(int predicate, int first, std::span<const Source> masks);

    const Program* program_;
    int npcs_;
    int slots_;
    int laneBytes_;
    int numBlocks_;
    int rows_;                            // predicate rows per block (Program::numPredicates)
    std::shared_ptr<const detail::ClosurePlan> plan_;
    std::shared_ptr<const detail::ColumnProgram> columns_;  // null where the CPU or OS cannot run it
    std::vector<unsigned char> storage_;  // lanes of laneBytes_ (operator new aligns to 16)
    std::vector<std::uint32_t> offsets_;  // operand scratch row * sub-block lanes, precomputed
};

namespace detail {
/// Which kernels BatchedExecutor runs: 0 = the widest this CPU has (the default), 1 = SSE2, 2 = AVX2,
/// 3 = AVX-512, 4 = the closure compiled to AVX-512 machine code when the executor is made (x86-64 Linux;
/// capped at what the CPU has). All give the same bits; this exists so tests can check that on one
/// machine. Not thread-safe: call it while no executor runs.
void useRuleKernels(int which);
/// The floor's shape of the compiled code: every instruction of `program` as machine code over one
/// 64-byte column, registers folded into the same 4 KB window as runRuleFloor. Compiled once; run(passes)
/// runs it for each column of a block `passes` times and returns a checksum of the window. ok() is false
/// where the compiled code cannot run (then BatchedExecutor::run does not use it either).
class RuleFloorColumns {
public:
    RuleFloorColumns(const Program& program, int slots);
    ~RuleFloorColumns();
    bool ok() const { return code_ != nullptr; }
    std::uint64_t run(int passes);

private:
    std::unique_ptr<ColumnProgram> code_;
    std::vector<unsigned char> storage_;
    unsigned char* window_ = nullptr;
    std::size_t columns_ = 0;
};
/// The rule kernel's compute floor, for `deixis bench kernel`: every instruction of `program`, in order,
/// for one block of BatchedExecutor::kBatchBlock lanes (of `slots`' lane width), `passes` times, with
/// run()'s kernels (fully unrolled for their lane count, picked at run time, called through pointers)
/// and operand counts, but every register folded into a 4 KB window that never leaves the L1 cache: the
/// same lane operations as run() on one block with no memory traffic. wholeBlocks: each instruction over
/// the whole block in one call; else run()'s own sub-block loop. Recursive blocks run one pass. Returns a
/// checksum of the window, so no pass can be optimised away.
std::uint64_t runRuleFloor(const Program& program, int slots, int passes, bool wholeBlocks);
}  // namespace detail

/// Which executor `brain eval` uses (all give identical results; tests compare them).
enum class EvalEngine { Batched, Scalar, Naive };

/// Result of evalRulesAndFacts: the closure lines or positioned diagnostics.
struct EvalResult {
    std::vector<std::string> lines;        ///< every true atom, `pred(obj).`, sorted by byte order
    std::vector<Diagnostic> diagnostics;
    bool ok() const { return !hasErrors(diagnostics); }
};

/// `brain eval`: RULES (rules only) and FACTS (ground facts `p(obj).` and `q.`); the universe is every
/// constant of FACTS, processed 64 objects per chunk. Atoms print as SWI-Prolog's writeq would.
EvalResult evalRulesAndFacts(std::string_view rules, std::string_view rulesFile, std::string_view facts,
                             std::string_view factsFile, EvalEngine engine = EvalEngine::Batched);

}  // namespace deixis::ai
