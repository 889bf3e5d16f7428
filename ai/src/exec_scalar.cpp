// The one-NPC-at-a-time executor: the flat program over uint64_t words, bit i = slot i.
#include "deixis/ai/rules.hpp"

namespace deixis::ai {

ScalarExecutor::ScalarExecutor(const Program& program)
    : program_(&program), regs_(static_cast<std::size_t>(program.numRegisters), 0) {}

// (A variant with every instruction padded to kMaxInstrOperands operands, branch-free, measured the
// same 4.7 us per NPC tick at 1000 rules x 5 conjuncts: the operand-count branches predict well.)
void ScalarExecutor::run() { run(*program_, regs_.data()); }

namespace {
inline void exec(const Program& p, const Instr& in, RuleMask* r) {
    if (in.clear) {
        r[in.dst] = 0;
        return;
    }
    const std::uint32_t* op = p.operands.data() + in.firstOperand;
    RuleMask acc = ~RuleMask{0};
    for (int k = 0; k < in.numPositive; ++k) acc &= r[op[k]];
    for (int k = 0; k < in.numNegative; ++k) acc &= ~r[op[in.numPositive + k]];
    r[in.dst] = in.accumulate ? (r[in.dst] | acc) : acc;
}
}  // namespace

void ScalarExecutor::run(const Program& program, RuleMask* registers) {
    std::vector<RuleMask> before;
    for (const ProgramBlock& blk : program.blocks) {
        const Instr* first = program.instrs.data() + blk.firstInstr;
        if (!blk.recursive) {
            for (std::uint32_t i = 0; i < blk.numInstrs; ++i) exec(program, first[i], registers);
            continue;
        }
        // Monotone (every head only accumulates), so each pass adds a bit or ends the loop.
        const std::size_t maxPasses = blk.heads.size() * kMaxRuleSlots + 2;
        before.resize(blk.heads.size());
        bool changed = true;
        for (std::size_t pass = 0; changed && pass < maxPasses; ++pass) {
            for (std::size_t h = 0; h < blk.heads.size(); ++h) before[h] = registers[blk.heads[h]];
            for (std::uint32_t i = 0; i < blk.numInstrs; ++i) {
                if (pass > 0 && first[i].clear) continue;  // the clears start the fixpoint, once
                exec(program, first[i], registers);
            }
            changed = pass == 0;
            for (std::size_t h = 0; h < blk.heads.size(); ++h) changed = changed || before[h] != registers[blk.heads[h]];
        }
    }
}

}  // namespace deixis::ai
