// The batched executor's schedule: live ranges of the registers, and a linear scan packing them onto scratch rows.
#include "batched_plan.hpp"

#include <algorithm>
#include <climits>
#include <functional>
#include <queue>
#include <utility>

namespace deixis::ai::detail {

namespace {

// Live range of a register in instruction positions; -1 = copied in before instruction 0.
struct Range {
    int start = INT_MAX;
    int end = -1;
    int lastDefBlock = -1;
    bool input = false;
};

// Where each register is first written and last read, in program order. Inside a recursive block every
// instruction runs again on the next pass, so any register it touches lives through the whole block.
std::vector<Range> liveRanges(const Program& program) {
    std::vector<Range> r(static_cast<std::size_t>(program.numRegisters));
    for (std::size_t b = 0; b < program.blocks.size(); ++b) {
        const ProgramBlock& blk = program.blocks[b];
        const int first = static_cast<int>(blk.firstInstr), last = first + static_cast<int>(blk.numInstrs) - 1;
        auto read = [&](std::uint32_t reg, int at) {
            Range& x = r[reg];
            if (x.start == INT_MAX) {  // read before any write: the host's (or always zero) mask
                x.start = -1;
                x.input = true;
            }
            x.end = std::max(x.end, at);
        };
        for (int i = first; i <= last; ++i) {
            const Instr& in = program.instrs[static_cast<std::size_t>(i)];
            if (!in.clear) {
                for (int k = 0; k < in.numPositive + in.numNegative; ++k)
                    read(program.operands[in.firstOperand + static_cast<std::uint32_t>(k)], i);
                if (in.accumulate) read(in.dst, i);
            }
            Range& d = r[in.dst];
            if (d.start == INT_MAX) d.start = i;
            d.end = std::max(d.end, i);
            d.lastDefBlock = static_cast<int>(b);
        }
        if (!blk.recursive) continue;
        for (int i = first; i <= last; ++i) {
            const Instr& in = program.instrs[static_cast<std::size_t>(i)];
            auto widen = [&](std::uint32_t reg) {
                Range& x = r[reg];
                if (!x.input) x.start = std::min(x.start, first);
                x.end = std::max(x.end, last);
            };
            widen(in.dst);
            if (!in.clear)
                for (int k = 0; k < in.numPositive + in.numNegative; ++k)
                    widen(program.operands[in.firstOperand + static_cast<std::uint32_t>(k)]);
        }
    }
    return r;
}

// Linear scan: ranges by start, each takes the lowest row whose last range ended before it starts.
std::vector<std::uint32_t> packRows(const std::vector<Range>& ranges, std::uint32_t& rows) {
    std::vector<std::uint32_t> order;
    for (std::uint32_t i = 0; i < ranges.size(); ++i)
        if (ranges[i].start != INT_MAX) order.push_back(i);
    std::stable_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return ranges[a].start < ranges[b].start; });
    using Busy = std::pair<int, std::uint32_t>;  // (end, row)
    std::priority_queue<Busy, std::vector<Busy>, std::greater<>> busy;
    std::priority_queue<std::uint32_t, std::vector<std::uint32_t>, std::greater<>> free;
    std::vector<std::uint32_t> row(ranges.size(), ~0u);
    rows = 0;
    for (std::uint32_t reg : order) {
        const Range& x = ranges[reg];
        while (!busy.empty() && busy.top().first < x.start) {
            free.push(busy.top().second);
            busy.pop();
        }
        std::uint32_t at = rows;
        if (!free.empty()) {
            at = free.top();
            free.pop();
        } else {
            ++rows;
        }
        row[reg] = at;
        busy.push({x.end, at});
    }
    return row;
}

}  // namespace

ClosurePlan planClosure(const Program& program, std::span<const int> keep, bool keepAll) {
    std::vector<Range> ranges = liveRanges(program);
    std::vector<char> kept(static_cast<std::size_t>(program.numRegisters), keepAll ? 1 : 0);
    for (int r = program.numPredicates; r < program.numRegisters; ++r) kept[static_cast<std::size_t>(r)] = 0;
    for (int p : keep)
        if (p >= 0 && p < program.numPredicates) kept[static_cast<std::size_t>(p)] = 1;
    // A kept predicate is written out after the last block that computes it: it lives until then.
    auto blockEnd = [&](int b) {
        const ProgramBlock& blk = program.blocks[static_cast<std::size_t>(b)];
        return static_cast<int>(blk.firstInstr + blk.numInstrs) - 1;
    };
    for (std::size_t r = 0; r < ranges.size(); ++r)
        if (kept[r] && ranges[r].lastDefBlock >= 0) ranges[r].end = std::max(ranges[r].end, blockEnd(ranges[r].lastDefBlock));

    ClosurePlan plan;
    const std::vector<std::uint32_t> row = packRows(ranges, plan.rows);
    plan.instrs = program.instrs;
    for (Instr& in : plan.instrs) in.dst = row[in.dst];
    plan.operands.reserve(program.operands.size());
    for (std::uint32_t reg : program.operands) plan.operands.push_back(row[reg] == ~0u ? 0 : row[reg]);
    plan.blocks = program.blocks;
    for (ProgramBlock& blk : plan.blocks) {
        for (std::uint32_t& h : blk.heads) h = row[h];
        if (blk.recursive) plan.maxHeads = std::max(plan.maxHeads, blk.heads.size());
    }
    // A temporary is always written before it is read; were one not, it starts from zero (kZeroRow).
    for (std::uint32_t r = 0; r < ranges.size(); ++r)
        if (ranges[r].input) plan.inputs.push_back({r < static_cast<std::uint32_t>(program.numPredicates) ? r : kZeroRow, row[r]});
    plan.outputStart.assign(program.blocks.size() + 1, 0);
    std::vector<std::vector<RowCopy>> out(program.blocks.size());
    for (std::uint32_t r = 0; r < static_cast<std::uint32_t>(program.numPredicates); ++r)
        if (kept[r] && ranges[r].lastDefBlock >= 0)
            out[static_cast<std::size_t>(ranges[r].lastDefBlock)].push_back({r, row[r]});
    for (std::size_t b = 0; b < out.size(); ++b) {
        plan.outputStart[b] = static_cast<std::uint32_t>(plan.outputs.size());
        plan.outputs.insert(plan.outputs.end(), out[b].begin(), out[b].end());
    }
    plan.outputStart.back() = static_cast<std::uint32_t>(plan.outputs.size());
    return plan;
}

}  // namespace deixis::ai::detail
