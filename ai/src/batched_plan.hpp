// The batched executor's schedule: every register renamed onto a small per-block scratch by its live range.
#pragma once

#include <cstdint>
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

/// keep: derived predicates whose masks run() writes back (the others stay in the scratch); keepAll:
/// every predicate of the program.
ClosurePlan planClosure(const Program& program, std::span<const int> keep, bool keepAll);

}  // namespace deixis::ai::detail
