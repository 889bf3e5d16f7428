// BatchedExecutor: bulk inputs (setMasks, writer(), lanes()) and byteLanes() give setMask's closure; every ISA alike.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "deixis/ai/brain.hpp"
#include "deixis/ai/rules.hpp"
#include "test_rule_gen.hpp"
#include "test_files.hpp"

using namespace deixis::ai;

namespace {

constexpr int kBlock = BatchedExecutor::kBatchBlock;

bool isInput(const PredicateInfo& p) { return p.kind == PredicateKind::Sensory || p.kind == PredicateKind::Nullary; }

template <class L>
void fillLanes(BatchedExecutor& e, const std::vector<std::vector<RuleMask>>& in, int p, RuleMask keep) {
    for (int b = 0; b < e.blocks(); ++b) {
        const std::span<L> lanes = e.lanes<L>(b, p);
        REQUIRE(lanes.size() == static_cast<std::size_t>(kBlock));
        for (int k = 0; k < kBlock && b * kBlock + k < e.npcs(); ++k)
            lanes[static_cast<std::size_t>(k)] = static_cast<L>(in[static_cast<std::size_t>(b * kBlock + k)][static_cast<std::size_t>(p)] & keep);
    }
}

}  // namespace

TEST_CASE("setMasks, writer() and lanes() give the closure setMask gives, at every lane width", "[rules][exec][inputs]") {
    std::mt19937_64 rng(77);
    for (const int slots : {3, 8, 13, 32, 64}) {
        const deixis::test::GenProgram g = deixis::test::generateProgram(4000 + static_cast<std::uint64_t>(slots));
        const CompiledBrain b = compileBrain(g.rules, {});
        REQUIRE(b.ok());
        const int npcs = 2 * kBlock + 77;  // two whole blocks and a partial one
        const int preds = static_cast<int>(b.spec.predicates.size());
        const RuleMask keep = slots >= 64 ? ~RuleMask{0} : (RuleMask{1} << slots) - 1;
        std::vector<std::vector<RuleMask>> in(static_cast<std::size_t>(npcs), std::vector<RuleMask>(static_cast<std::size_t>(preds), 0));
        for (auto& row : in)
            for (int p = 0; p < preds; ++p) {
                const PredicateInfo& info = b.spec.predicates[static_cast<std::size_t>(p)];
                if (info.kind == PredicateKind::Sensory) row[static_cast<std::size_t>(p)] = rng() & rng();
                if (info.kind == PredicateKind::Nullary) row[static_cast<std::size_t>(p)] = (rng() & 1u) ? ~RuleMask{0} : 0;
            }
        BatchedExecutor one(b.program, npcs, slots);     // setMask, one call per mask
        BatchedExecutor column(b.program, npcs, slots);  // setMasks, a column per call
        BatchedExecutor writer(b.program, npcs, slots);  // writer().set
        BatchedExecutor direct(b.program, npcs, slots);  // lanes()
        const BatchedExecutor::MaskWriter w = writer.writer();
        for (int p = 0; p < preds; ++p) {
            if (!isInput(b.spec.predicates[static_cast<std::size_t>(p)])) continue;
            std::vector<RuleMask> col(static_cast<std::size_t>(npcs));
            for (int n = 0; n < npcs; ++n) {
                col[static_cast<std::size_t>(n)] = in[static_cast<std::size_t>(n)][static_cast<std::size_t>(p)];
                one.setMask(n, p, col[static_cast<std::size_t>(n)]);
                w.set(n, p, col[static_cast<std::size_t>(n)]);
            }
            // Uneven pieces crossing block boundaries, one starting before NPC 0 and one running past the end.
            const std::span<const RuleMask> all(col);
            column.setMasks(p, 0, all.subspan(0, 300));
            column.setMasks(p, 300, all.subspan(300, 500));
            column.setMasks(p, 800, all.subspan(800));
            column.setMasks(p, -3, std::span<const RuleMask>(std::vector<RuleMask>(3, ~RuleMask{0})));
            column.setMasks(p, npcs, std::span<const RuleMask>(std::vector<RuleMask>(9, ~RuleMask{0})));
            switch (direct.laneBytes()) {
                case 1: fillLanes<std::uint8_t>(direct, in, p, keep); break;
                case 2: fillLanes<std::uint16_t>(direct, in, p, keep); break;
                case 4: fillLanes<std::uint32_t>(direct, in, p, keep); break;
                default: fillLanes<std::uint64_t>(direct, in, p, keep); break;
            }
        }
        for (BatchedExecutor* e : {&one, &column, &writer, &direct}) e->run();
        for (int n = 0; n < npcs; ++n)
            for (int p = 0; p < preds; ++p) {
                INFO("slots " << slots << " npc " << n << " predicate " << b.spec.predicates[static_cast<std::size_t>(p)].name);
                const RuleMask want = one.mask(n, p);
                REQUIRE(column.mask(n, p) == want);
                REQUIRE(writer.mask(n, p) == want);
                REQUIRE(direct.mask(n, p) == want);
            }
        // lanes() of the wrong width, a block or predicate out of range: empty, never a bad pointer.
        CHECK(direct.lanes<std::uint16_t>(0, 0).size() == (direct.laneBytes() == 2 ? static_cast<std::size_t>(kBlock) : 0u));
        CHECK(direct.lanes<std::uint8_t>(direct.blocks(), 0).empty());
        CHECK(direct.lanes<std::uint8_t>(0, b.program.numRegisters).empty());
        CHECK((direct.byteLanes(0) != nullptr) == (slots <= 8));
    }
}

TEST_CASE("setMasks from bytes: bit i is slot i, and slots above the lane's bits are cleared", "[rules][exec][inputs]") {
    const CompiledBrain b = compileBrain(":- sensor(a/1).\n:- sensor(c/1).\n:- output(d/1).\nd(X) :- a(X), \\+ c(X).\n", {});
    REQUIRE(b.ok());
    const int a = b.spec.findPredicate("a");
    const int c = b.spec.findPredicate("c");
    const int d = b.spec.findPredicate("d");
    for (const int slots : {5, 8, 16}) {
        BatchedExecutor e(b.program, 600, slots);
        std::vector<std::uint8_t> as(600), cs(600);
        for (int n = 0; n < 600; ++n) {
            as[static_cast<std::size_t>(n)] = static_cast<std::uint8_t>(n * 37);
            cs[static_cast<std::size_t>(n)] = static_cast<std::uint8_t>(n * 11);
        }
        e.setMasks(a, 0, std::span<const std::uint8_t>(as));
        e.setMasks(c, 0, std::span<const std::uint8_t>(cs));
        e.run();
        const RuleMask keep = (RuleMask{1} << slots) - 1;
        for (int n = 0; n < 600; ++n) {
            INFO("slots " << slots << " npc " << n);
            REQUIRE(e.mask(n, a) == (as[static_cast<std::size_t>(n)] & keep));
            REQUIRE(e.mask(n, d) == (as[static_cast<std::size_t>(n)] & ~cs[static_cast<std::size_t>(n)] & keep));
        }
    }
}

TEST_CASE("Goals read the closure in place through byteLanes, with the choices of copyMasks", "[rules][exec][inputs][goals]") {
    const std::filesystem::path path = std::filesystem::path(DEIXIS_SOURCE_DIR) / "assets" / "brains" / "thief.pl";
    const Brain brain = loadBrain(deixis::test::readFile(path), {}, 8);
    REQUIRE(brain.ok());
    const GoalNetwork& net = *brain.goals;
    const int npcs = 3 * kBlock - 100;
    const int preds = static_cast<int>(brain.spec.predicates.size());
    BatchedExecutor e(brain.program, npcs, 8);
    std::mt19937_64 rng(9);
    const BatchedExecutor::MaskWriter w = e.writer();
    for (int n = 0; n < npcs; ++n)
        for (int p = 0; p < preds; ++p) {
            const PredicateInfo& info = brain.spec.predicates[static_cast<std::size_t>(p)];
            if (info.kind == PredicateKind::Sensory) w.set(n, p, rng() & 0xffu);
            if (info.kind == PredicateKind::Nullary) w.setNullary(n, p, (rng() & 3u) == 0);
        }
    e.run();
    std::vector<Tick> lastUsed(static_cast<std::size_t>(npcs) * 8);
    for (Tick& t : lastUsed) t = static_cast<Tick>(rng() % 4);
    const std::size_t behaviors = static_cast<std::size_t>(net.behaviorCount());

    // The usual way: every predicate copied out NPC-major, then one batch.
    std::vector<int> all(static_cast<std::size_t>(preds));
    for (int p = 0; p < preds; ++p) all[static_cast<std::size_t>(p)] = p;
    std::vector<RuleMask> rows(static_cast<std::size_t>(npcs * preds));
    e.copyMasks(all, rows.data(), static_cast<std::size_t>(preds), 0, npcs);
    std::vector<BehaviorChoice> want(static_cast<std::size_t>(npcs) * behaviors);
    GoalScratch scratch = net.makeScratch();
    GoalBatch batch;
    batch.npcs = npcs;
    batch.masks = rows.data();
    batch.maskStride = static_cast<std::size_t>(preds);
    batch.lastUsed = lastUsed.data();
    batch.choices = want.data();
    net.evaluateBatch(batch, scratch);

    // In place: one batch per executor block, reading its lanes.
    std::vector<BehaviorChoice> got(want.size());
    for (int blk = 0; blk < e.blocks(); ++blk) {
        const int first = blk * kBlock;
        GoalBatch inPlace;
        inPlace.npcs = std::min(kBlock, npcs - first);
        inPlace.byteMasks = e.byteLanes(blk);
        inPlace.byteMaskStride = kBlock;
        inPlace.lastUsed = lastUsed.data() + static_cast<std::size_t>(first) * 8;
        inPlace.choices = got.data() + static_cast<std::size_t>(first) * behaviors;
        net.evaluateBatch(inPlace, scratch);
    }
    int active = 0;
    for (std::size_t i = 0; i < want.size(); ++i) {
        INFO("npc " << i / behaviors << " behavior " << i % behaviors);
        REQUIRE(got[i].slot == want[i].slot);
        REQUIRE(got[i].strength == want[i].strength);
        active += want[i].active();
    }
    CHECK(active > npcs);
}

TEST_CASE("Every rule kernel set (SSE2, AVX2, AVX-512, compiled code) computes the naive executor's closure", "[rules][exec]") {
    std::mt19937_64 rng(123);
    for (std::uint64_t seed = 5000; seed < 5030; ++seed) {
        const deixis::test::GenProgram g = deixis::test::generateProgram(seed);
        const CompiledBrain b = compileBrain(g.rules, {});
        REQUIRE(b.ok());
        const int slots = 1 + static_cast<int>(seed % 64);
        const int npcs = kBlock + 3;
        const int preds = static_cast<int>(b.spec.predicates.size());
        std::vector<std::vector<RuleMask>> in(static_cast<std::size_t>(npcs), std::vector<RuleMask>(static_cast<std::size_t>(preds), 0));
        for (auto& row : in)
            for (int p = 0; p < preds; ++p) {
                const PredicateInfo& info = b.spec.predicates[static_cast<std::size_t>(p)];
                if (info.kind == PredicateKind::Sensory) row[static_cast<std::size_t>(p)] = rng() & rng();
                if (info.kind == PredicateKind::Nullary) row[static_cast<std::size_t>(p)] = (rng() & 1u) ? ~RuleMask{0} : 0;
            }
        for (int kernels = 1; kernels <= 4; ++kernels) {
            detail::useRuleKernels(kernels);
            BatchedExecutor e(b.program, npcs, slots);
            for (int n = 0; n < npcs; ++n)
                for (int p = 0; p < preds; ++p)
                    if (isInput(b.spec.predicates[static_cast<std::size_t>(p)])) e.setMask(n, p, in[static_cast<std::size_t>(n)][static_cast<std::size_t>(p)]);
            e.run();
            detail::useRuleKernels(0);
            for (int n = 0; n < npcs; n += 37) {
                NaiveExecutor naive(b.program, slots);
                for (int p = 0; p < preds; ++p)
                    if (isInput(b.spec.predicates[static_cast<std::size_t>(p)])) naive.setMask(p, in[static_cast<std::size_t>(n)][static_cast<std::size_t>(p)]);
                naive.run();
                for (int p = 0; p < preds; ++p) {
                    INFO("seed " << seed << " kernels " << kernels << " slots " << slots << " npc " << n << " predicate "
                                 << b.spec.predicates[static_cast<std::size_t>(p)].name);
                    REQUIRE(e.mask(n, p) == naive.mask(p));
                }
            }
        }
    }
}
