// Rule executors: naive, scalar and batched agree bit for bit; fixpoints, broadcast, CSE, dead code, brains.
#include <catch2/catch.hpp>

#include <algorithm>
#include <random>
#include <string>

#include "deixis/ai/brain.hpp"
#include "deixis/ai/rules.hpp"
#include "test_rule_gen.hpp"

using namespace deixis::ai;

namespace {

CompiledBrain plain(const std::string& text) {
    CompiledBrain b = compileBrain(text, {});
    INFO((b.diagnostics.empty() ? std::string() : format(b.diagnostics[0])));
    REQUIRE(b.ok());
    return b;
}

RuleMask lowBits(int slots) { return slots >= 64 ? ~RuleMask{0} : (RuleMask{1} << slots) - 1; }

bool isInput(const PredicateInfo& p) { return p.kind == PredicateKind::Sensory || p.kind == PredicateKind::Nullary; }

}  // namespace

TEST_CASE("executors: naive, scalar and batched agree on random programs", "[rules][exec]") {
    std::mt19937_64 rng(2024);
    int programs = 0, checkedMasks = 0;
    for (std::uint64_t seed = 1000; seed < 1120; ++seed) {
        deixis::test::GenProgram g = deixis::test::generateProgram(seed);
        CompiledBrain b = plain(g.rules);
        const int slots = 1 + static_cast<int>(rng() % 64);
        // NPC counts around the block size: partial blocks and several blocks.
        const int npcs = seed % 3 == 0 ? 1 : seed % 3 == 1 ? 37 : BatchedExecutor::kBatchBlock + 45;
        BatchedExecutor batched(b.program, npcs, slots);
        std::vector<std::vector<RuleMask>> inputs(static_cast<std::size_t>(npcs));
        for (int n = 0; n < npcs; ++n)
            for (std::size_t p = 0; p < b.spec.predicates.size(); ++p) {
                RuleMask m = 0;
                if (b.spec.predicates[p].kind == PredicateKind::Sensory) m = rng() & rng();
                if (b.spec.predicates[p].kind == PredicateKind::Nullary) m = (rng() & 1u) ? ~RuleMask{0} : 0;
                inputs[static_cast<std::size_t>(n)].push_back(m);
                if (isInput(b.spec.predicates[p])) batched.setMask(n, static_cast<int>(p), m);
            }
        batched.run();
        for (int n = 0; n < npcs; n += (n < 40 ? 1 : 97)) {
            ScalarExecutor scalar(b.program);
            NaiveExecutor naive(b.program, slots);
            for (std::size_t p = 0; p < b.spec.predicates.size(); ++p)
                if (isInput(b.spec.predicates[p])) {
                    scalar.setMask(static_cast<int>(p), inputs[static_cast<std::size_t>(n)][p]);
                    naive.setMask(static_cast<int>(p), inputs[static_cast<std::size_t>(n)][p]);
                }
            scalar.run();
            naive.run();
            for (std::size_t p = 0; p < b.spec.predicates.size(); ++p) {
                INFO("seed " << seed << " npc " << n << " slots " << slots << " predicate " << b.spec.predicates[p].name);
                const RuleMask want = naive.mask(static_cast<int>(p));
                REQUIRE((scalar.mask(static_cast<int>(p)) & lowBits(slots)) == want);
                REQUIRE(batched.mask(n, static_cast<int>(p)) == want);
                ++checkedMasks;
            }
        }
        ++programs;
    }
    CHECK(programs == 120);
    CHECK(checkedMasks > 10000);
}

TEST_CASE("executors: a second run after new inputs recomputes everything", "[rules][exec]") {
    CompiledBrain b = plain("r(X) :- s(X).\nr(X) :- link(X), r(X).\nq(X) :- s(X), \\+ t(X).\n");
    const int s = b.spec.findPredicate("s"), t = b.spec.findPredicate("t"), q = b.spec.findPredicate("q");
    BatchedExecutor ex(b.program, 3, 8);
    ex.setMask(2, s, 0b1111);
    ex.setMask(2, t, 0b0101);
    ex.run();
    CHECK(ex.mask(2, q) == 0b1010);
    ex.setMask(2, s, 0b0001);  // inputs shrink: derived masks must shrink too (nothing sticks)
    ex.run();
    CHECK(ex.mask(2, q) == 0);
    CHECK(ex.mask(2, b.spec.findPredicate("r")) == 0b0001);
    CHECK(ex.mask(0, q) == 0);
}

TEST_CASE("executors: positive recursion is the least fixpoint", "[rules][exec]") {
    // a = b & c, b = a | s: the least model is a = s & c, b = s. A self-supporting loop stays false.
    CompiledBrain b = plain("a(X) :- b(X), c(X).\nb(X) :- a(X).\nb(X) :- s(X).\nloop(X) :- loop(X), c(X).\n"
                            "after(X) :- c(X), \\+ a(X).\n");
    const int a = b.spec.findPredicate("a"), bb = b.spec.findPredicate("b"), c = b.spec.findPredicate("c"),
              s = b.spec.findPredicate("s"), loop = b.spec.findPredicate("loop"), after = b.spec.findPredicate("after");
    bool recursive = false;
    for (const ProgramBlock& blk : b.program.blocks) recursive = recursive || blk.recursive;
    CHECK(recursive);
    for (int engine = 0; engine < 3; ++engine) {
        RuleMask ma, mb, ml, mf;
        if (engine == 0) {
            BatchedExecutor ex(b.program, 1, 8);
            ex.setMask(0, s, 0b0110);
            ex.setMask(0, c, 0b1100);
            ex.run();
            ma = ex.mask(0, a), mb = ex.mask(0, bb), ml = ex.mask(0, loop), mf = ex.mask(0, after);
        } else if (engine == 1) {
            ScalarExecutor ex(b.program);
            ex.setMask(s, 0b0110);
            ex.setMask(c, 0b1100);
            ex.run();
            ma = ex.mask(a) & 0xff, mb = ex.mask(bb) & 0xff, ml = ex.mask(loop) & 0xff, mf = ex.mask(after) & 0xff;
        } else {
            NaiveExecutor ex(b.program, 8);
            ex.setMask(s, 0b0110);
            ex.setMask(c, 0b1100);
            ex.run();
            ma = ex.mask(a), mb = ex.mask(bb), ml = ex.mask(loop), mf = ex.mask(after);
        }
        INFO("engine " << engine);
        CHECK(ma == 0b0100);
        CHECK(mb == 0b0110);
        CHECK(ml == 0);
        CHECK(mf == 0b1000);
    }
}

TEST_CASE("executors: nullary atoms broadcast to every slot", "[rules][exec]") {
    CompiledBrain b = plain("alarm :- hurt, \\+ safe.\nflee(X) :- enemy(X), alarm.\ncalm(X) :- enemy(X), \\+ alarm.\n");
    const int hurt = b.spec.findPredicate("hurt"), enemy = b.spec.findPredicate("enemy");
    BatchedExecutor ex(b.program, 2, 8);
    ex.setNullary(0, hurt, true);
    ex.setMask(0, enemy, 0b101);
    ex.setMask(1, enemy, 0b011);
    ex.run();
    CHECK(ex.mask(0, b.spec.findPredicate("alarm")) == 0xff);
    CHECK(ex.mask(0, b.spec.findPredicate("flee")) == 0b101);
    CHECK(ex.mask(0, b.spec.findPredicate("calm")) == 0);
    CHECK(ex.mask(1, b.spec.findPredicate("alarm")) == 0);
    CHECK(ex.mask(1, b.spec.findPredicate("flee")) == 0);
    CHECK(ex.mask(1, b.spec.findPredicate("calm")) == 0b011);
}

TEST_CASE("compiler: identical conjunction prefixes are computed once", "[rules][compile]") {
    CompiledBrain shared = plain("x(X) :- a(X), b(X), c(X).\ny(X) :- a(X), b(X), d(X).\nz(X) :- a(X), b(X), \\+ e(X).\n");
    CHECK(shared.program.sharedPrefixes == 1);
    // 1 instruction for a & b, then one per rule that reads the temporary: 2 operands each, not 3.
    CHECK(shared.program.instrs.size() == 4);
    CHECK(shared.program.operands.size() == 2 + 3 * 2);
    CHECK(shared.program.dump(shared.spec).find("x = t") != std::string::npos);
    CompiledBrain none = plain("x(X) :- a(X), b(X).\ny(X) :- c(X), d(X).\n");
    CHECK(none.program.sharedPrefixes == 0);
}

TEST_CASE("compiler: predicates no goal, behavior or output needs are removed", "[rules][compile]") {
    CompiledBrain b = compileBrain(
        ":- sensor([hero/1, visible/1, near/1]).\n"
        "chase(X) :- hero(X), visible(X).\n"
        "unused(X) :- hero(X), near(X).\n"
        "also_unused(X) :- unused(X).\n"
        ":- output(seen/1).\n"
        "seen(X) :- visible(X).\n"
        "goal(near, 1.0, chase).\n"
        "behavior(goto, near, [resource(legs, 1)]).\n",
        {});
    REQUIRE(b.ok());
    CHECK(b.program.deadRules == 2);
    CHECK_FALSE(b.spec.predicates[static_cast<std::size_t>(b.spec.findPredicate("unused"))].live);
    CHECK_FALSE(b.spec.predicates[static_cast<std::size_t>(b.spec.findPredicate("also_unused"))].live);
    CHECK(b.spec.predicates[static_cast<std::size_t>(b.spec.findPredicate("chase"))].live);
    CHECK(b.spec.predicates[static_cast<std::size_t>(b.spec.findPredicate("seen"))].live);
    CHECK(b.program.rules.size() == 2);
    CHECK(b.program.instrs.size() == 2);
}

TEST_CASE("brain: one call gives rules plus a goal network that sequences sit-on-chair", "[rules][brain]") {
    // The paper's GoalSitOn example: goto until near, face away, then sit; recomputed every tick.
    Brain brain = loadBrain(
        ":- sensor([chair/1, near/1, facing_away/1, sitting_on/1]).\n"
        ":- sensor(tired/0).\n"
        "wants_seat(X) :- chair(X), tired.\n"
        "goal(sitting_on, 1.0, wants_seat).\n"
        "precondition(sitting_on, [near, facing_away]).\n"
        "behavior(goto, near, [resource(legs, 1)]).\n"
        "behavior(turn, facing_away, [resource(legs, 1)]).\n"
        "behavior(sit, sitting_on, [resource(legs, 1)]).\n",
        {}, 8);
    INFO((brain.diagnostics.empty() ? std::string() : format(brain.diagnostics[0])));
    REQUIRE(brain.ok());
    const BrainSpec& s = brain.spec;
    const int chair = s.findPredicate("chair"), near = s.findPredicate("near"), face = s.findPredicate("facing_away"),
              tired = s.findPredicate("tired");
    auto chosen = [&](RuleMask nearMask, RuleMask faceMask) {
        ScalarExecutor ex(brain.program);
        ex.setMask(chair, 0b100);  // slot 2 holds a chair
        ex.setMask(near, nearMask);
        ex.setMask(face, faceMask);
        ex.setNullary(tired, true);
        ex.run();
        std::vector<SlotMask> masks(s.predicates.size());
        for (std::size_t p = 0; p < masks.size(); ++p) masks[p] = ex.mask(static_cast<int>(p)) & 0xff;
        GoalScratch scratch = brain.goals->makeScratch();
        brain.goals->evaluate(masks.data(), nullptr, nullptr, scratch);
        std::string active;
        for (std::size_t b = 0; b < s.behaviors.size(); ++b) {
            BehaviorChoice c = brain.goals->best(scratch, static_cast<int>(b), nullptr);
            if (c.active()) active += s.behaviors[b].name + "@" + std::to_string(c.slot) + " ";
        }
        return active;
    };
    CHECK(chosen(0, 0) == "goto@2 ");
    CHECK(chosen(0b100, 0) == "turn@2 ");
    CHECK(chosen(0b100, 0b100) == "sit@2 ");
    CHECK(chosen(0, 0b100) == "goto@2 ");  // near clobbered mid-sequence: goto fires again
}

TEST_CASE("executors: a batched executor that keeps some predicates returns the same masks for those", "[rules][exec]") {
    // The closure runs in a scratch; only the kept derived predicates come back (the others read 0).
    std::mt19937_64 rng(77);
    int compared = 0;
    for (std::uint64_t seed = 2000; seed < 2040; ++seed) {
        CompiledBrain b = plain(deixis::test::generateProgram(seed).rules);
        const int slots = 1 + static_cast<int>(rng() % 64);
        const int npcs = BatchedExecutor::kBatchBlock + 300;  // a whole block, then a partial one
        std::vector<int> keep;
        for (std::size_t p = 0; p < b.spec.predicates.size(); ++p)
            if (b.spec.predicates[p].kind == PredicateKind::Derived && rng() % 2 == 0) keep.push_back(static_cast<int>(p));
        BatchedExecutor all(b.program, npcs, slots), some(b.program, npcs, slots, keep);
        for (int n = 0; n < npcs; ++n)
            for (std::size_t p = 0; p < b.spec.predicates.size(); ++p) {
                const PredicateInfo& info = b.spec.predicates[p];
                if (!isInput(info)) continue;
                const RuleMask m = info.kind == PredicateKind::Nullary ? ((rng() & 1u) ? ~RuleMask{0} : 0) : rng() & rng();
                all.setMask(n, static_cast<int>(p), m);
                some.setMask(n, static_cast<int>(p), m);
            }
        all.run();
        some.run();
        for (int n = 0; n < npcs; n += 7)
            for (std::size_t p = 0; p < b.spec.predicates.size(); ++p) {
                INFO("seed " << seed << " npc " << n << " predicate " << b.spec.predicates[p].name);
                const bool kept = std::find(keep.begin(), keep.end(), static_cast<int>(p)) != keep.end();
                if (isInput(b.spec.predicates[p]) || kept) {
                    REQUIRE(some.mask(n, static_cast<int>(p)) == all.mask(n, static_cast<int>(p)));
                    ++compared;
                } else if (b.spec.predicates[p].kind == PredicateKind::Derived) {
                    REQUIRE(some.mask(n, static_cast<int>(p)) == 0);
                }
            }
        CHECK(some.scratchBytes() <= all.scratchBytes());
    }
    CHECK(compared > 1000);
}
