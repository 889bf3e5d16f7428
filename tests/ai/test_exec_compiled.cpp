// BatchedExecutor's closure compiled to machine code: the kernels' bits on random brains, every lane width.
#include <catch2/catch.hpp>

#include <random>
#include <vector>

#include "deixis/ai/brain.hpp"
#include "deixis/ai/rules.hpp"
#include "test_rule_gen.hpp"

using namespace deixis::ai;

namespace {

constexpr int kBlock = BatchedExecutor::kBatchBlock;

bool isInput(const PredicateInfo& p) { return p.kind == PredicateKind::Sensory || p.kind == PredicateKind::Nullary; }

// Every mask of every NPC after run() with the given kernels (useRuleKernels), from the same inputs.
std::vector<RuleMask> closureWith(int kernels, const CompiledBrain& b, int npcs, int slots, const std::vector<RuleMask>& in,
                                  std::size_t* scratch = nullptr) {
    detail::useRuleKernels(kernels);
    BatchedExecutor e(b.program, npcs, slots);
    const int preds = static_cast<int>(b.spec.predicates.size());
    for (int n = 0; n < npcs; ++n)
        for (int p = 0; p < preds; ++p)
            if (isInput(b.spec.predicates[static_cast<std::size_t>(p)]))
                e.setMask(n, p, in[static_cast<std::size_t>(n) * static_cast<std::size_t>(preds) + static_cast<std::size_t>(p)]);
    e.run();
    if (scratch) *scratch = e.scratchBytes();
    detail::useRuleKernels(0);
    std::vector<RuleMask> out;
    for (int n = 0; n < npcs; ++n)
        for (int p = 0; p < preds; ++p) out.push_back(e.mask(n, p));
    return out;
}

}  // namespace

TEST_CASE("The compiled closure gives the AVX-512 kernels' masks, recursive brains and partial blocks included", "[rules][exec][compiled]") {
    std::mt19937_64 rng(99);
    int recursive = 0;
    for (std::uint64_t seed = 7000; seed < 7040; ++seed) {
        const deixis::test::GenProgram g = deixis::test::generateProgram(seed);
        const CompiledBrain b = compileBrain(g.rules, {});
        REQUIRE(b.ok());
        for (const ProgramBlock& blk : b.program.blocks) recursive += blk.recursive ? 1 : 0;
        const int slots = std::vector<int>{1, 7, 8, 9, 16, 31, 33, 64}[seed % 8];
        // Two blocks and a part: the last block's columns past its NPCs are never run.
        const int npcs = 2 * kBlock + 1 + static_cast<int>(seed % 70);
        const int preds = static_cast<int>(b.spec.predicates.size());
        std::vector<RuleMask> in(static_cast<std::size_t>(npcs) * static_cast<std::size_t>(preds), 0);
        for (int n = 0; n < npcs; ++n)
            for (int p = 0; p < preds; ++p) {
                const PredicateInfo& info = b.spec.predicates[static_cast<std::size_t>(p)];
                RuleMask& m = in[static_cast<std::size_t>(n) * static_cast<std::size_t>(preds) + static_cast<std::size_t>(p)];
                if (info.kind == PredicateKind::Sensory) m = rng() & rng();
                if (info.kind == PredicateKind::Nullary) m = (rng() & 1u) ? ~RuleMask{0} : 0;
            }
        std::size_t kernelScratch = 0, codeScratch = 0;
        const std::vector<RuleMask> kernels = closureWith(4 - 1, b, npcs, slots, in, &kernelScratch);
        const std::vector<RuleMask> code = closureWith(4, b, npcs, slots, in, &codeScratch);
        INFO("seed " << seed << " slots " << slots << " npcs " << npcs);
        REQUIRE(code.size() == kernels.size());
        for (std::size_t i = 0; i < code.size(); ++i) {
            INFO("npc " << i / static_cast<std::size_t>(preds) << " predicate " << b.spec.predicates[i % static_cast<std::size_t>(preds)].name);
            REQUIRE(code[i] == kernels[i]);
        }
        // Where the CPU runs it, the compiled closure works in 64-byte columns: a quarter of the kernels' scratch.
        if (detail::RuleFloorColumns(b.program, slots).ok()) CHECK(codeScratch * 4 == kernelScratch);
    }
    CHECK(recursive > 0);
}

TEST_CASE("The floor's compiled shape runs the same code each time and depends on the brain", "[rules][exec][compiled]") {
    const deixis::test::GenProgram g1 = deixis::test::generateProgram(7100), g2 = deixis::test::generateProgram(7101);
    const CompiledBrain b1 = compileBrain(g1.rules, {}), b2 = compileBrain(g2.rules, {});
    REQUIRE(b1.ok());
    REQUIRE(b2.ok());
    detail::RuleFloorColumns a(b1.program, 8), again(b1.program, 8), other(b2.program, 8);
    if (!a.ok()) {
        WARN("this CPU has no AVX-512F: the compiled closure is not used here");
        return;
    }
    const std::uint64_t sum = a.run(3);
    CHECK(sum == again.run(3));
    CHECK(sum != other.run(3));
}
