// The batched executor's schedule: every register renamed onto a small per-block scratch by its live range.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <vector>

#include "deixis/ai/rules.hpp"

namespace deixis::ai::detail {

/// RowCopy::predicate of an input that starts from zero rather than from storage.
constexpr std::uint32_t kZeroRow = ~0u;

/// A predicate's storage row and the scratch row that holds it while a block runs.
struct RowCopy {
    std::uint32_t predicate = 0;
    std::uint32_t row = 0;
};

/// The program with every register renamed to a scratch row. Two registers share a row only when their
/// live ranges (first write .. last read, or write-out) do not overlap, so the scratch holds the largest
/// number of registers alive at once, not all of them: for the 1000-rule bench brain it fits the L1 cache
/// at 64 lanes. Inputs (sensors, and any predicate read before an instruction writes it) are copied in
/// before the first instruction; a kept derived predicate is copied out once the program block that
/// computes it is done. Nothing else of the closure ever leaves the scratch.
struct ClosurePlan {
    std::vector<Instr> instrs;            // as Program::instrs, dst a scratch row
    std::vector<std::uint32_t> operands;  // scratch rows
    std::vector<ProgramBlock> blocks;     // as Program::blocks, heads scratch rows
    std::vector<RowCopy> inputs;          // copied into the scratch first
    std::vector<RowCopy> outputs;         // copied out after block k: [outputStart[k], outputStart[k + 1])
    std::vector<std::uint32_t> outputStart;
    std::uint32_t rows = 0;               // scratch rows in use
    std::size_t maxHeads = 0;             // most heads of one recursive block (its fixpoint test's copy)
};

/// Bytes of one NPC's mask in a lane: the narrowest unsigned type that holds `slots` bits.
constexpr std::size_t laneBytesFor(int slots) { return slots <= 8 ? 1 : slots <= 16 ? 2 : slots <= 32 ? 4 : 8; }

/// The rule floor's window contents (runRuleFloor and RuleFloorColumns fill theirs alike): byte i, or the
/// low bits of a wider lane.
constexpr std::uint64_t floorFill(std::size_t i) { return 0x9e3779b97f4a7c15ull * (i + 1) >> 17; }

/// A recursive program block run to its fixpoint, by the kernels and by the compiled code alike:
/// pass(first) runs the block once (first: the first pass, with its clears), and passes repeat while a
/// head's `bytes` at row(head) change. Monotone, so each pass adds a bit or ends the loop. `before`
/// holds heads.size() * bytes.
template <class Row, class Pass>
void runToFixpoint(const std::vector<std::uint32_t>& heads, std::size_t bytes, unsigned char* before, Row row, Pass pass) {
    const std::size_t maxPasses = heads.size() * kMaxRuleSlots + 2;
    bool changed = true;
    for (std::size_t p = 0; changed && p < maxPasses; ++p) {
        for (std::size_t h = 0; h < heads.size(); ++h) std::memcpy(before + h * bytes, row(heads[h]), bytes);
        pass(p == 0);
        changed = p == 0;
        for (std::size_t h = 0; h < heads.size() && !changed; ++h)
            changed = std::memcmp(before + h * bytes, row(heads[h]), bytes) != 0;
    }
}

/// keep: derived predicates whose masks run() writes back (the others stay in the scratch); keepAll:
/// every predicate of the program.
ClosurePlan planClosure(const Program& program, std::span<const int> keep, bool keepAll);

}  // namespace deixis::ai::detail
