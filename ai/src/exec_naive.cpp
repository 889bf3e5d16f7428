// The reference evaluator: one object at a time, a bool per atom, rules iterated to fixpoint per stratum.
#include "deixis/ai/rules.hpp"

namespace deixis::ai {

NaiveExecutor::NaiveExecutor(const Program& program, int slots)
    : program_(&program),
      slots_(slots < 1 ? 1 : (slots > kMaxRuleSlots ? kMaxRuleSlots : slots)),
      truth_(static_cast<std::size_t>(slots_) * static_cast<std::size_t>(program.numPredicates), 0) {}

void NaiveExecutor::setMask(int predicate, RuleMask mask) {
    const auto n = static_cast<std::size_t>(program_->numPredicates);
    for (int s = 0; s < slots_; ++s)
        truth_[static_cast<std::size_t>(s) * n + static_cast<std::size_t>(predicate)] = (mask >> s) & 1u;
}

RuleMask NaiveExecutor::mask(int predicate) const {
    const auto n = static_cast<std::size_t>(program_->numPredicates);
    RuleMask m = 0;
    for (int s = 0; s < slots_; ++s)
        if (truth_[static_cast<std::size_t>(s) * n + static_cast<std::size_t>(predicate)]) m |= RuleMask{1} << s;
    return m;
}

void NaiveExecutor::run() {
    const Program& p = *program_;
    const auto n = static_cast<std::size_t>(p.numPredicates);
    for (int s = 0; s < slots_; ++s) {
        std::uint8_t* t = truth_.data() + static_cast<std::size_t>(s) * n;
        // Derived predicates start false: closed world, least fixpoint.
        for (const ProgramBlock& blk : p.blocks)
            for (std::uint32_t h : blk.heads) t[h] = 0;
        std::size_t r0 = 0;
        for (std::size_t b = 0; b < p.blocks.size(); ++b) {
            std::size_t r1 = r0;
            while (r1 < p.rules.size() && p.ruleBlock[r1] == static_cast<int>(b)) ++r1;
            bool changed = true;
            while (changed) {
                changed = false;
                for (std::size_t r = r0; r < r1; ++r) {
                    const Rule& rule = p.rules[r];
                    if (t[rule.head]) continue;
                    bool holds = true;
                    for (const RuleLiteral& l : rule.body)
                        if (static_cast<bool>(t[l.predicate]) == l.negated) {
                            holds = false;
                            break;
                        }
                    if (holds) {
                        t[rule.head] = 1;
                        changed = true;
                    }
                }
            }
            r0 = r1;
        }
    }
}

}  // namespace deixis::ai
