// Goal propagation benchmark: random acyclic precondition network, batched over all NPCs, checked per NPC.
#include "goal_case.hpp"
#include "timer.hpp"
#include "workload.hpp"

#include <deixis/ai/goals.hpp>

#include <algorithm>
#include <vector>

namespace deixis::bench {

namespace {

// The documented semantics of GoalNetwork (goals.hpp), written out plainly for one NPC: an independent
// answer to check the library against. Goal specs are in index order, and the preconditions of a goal
// only name later goals, so spec order is a topological order (parents first). Strengths are small
// integers, so float sums are exact and the summation order cannot change a bit.
void referenceChoices(const ai::GoalNetworkSpec& spec, const ai::SlotMask* masks, const ai::Tick* lastUsed,
                      std::vector<float>& strength, std::vector<float>& behavior, std::vector<ai::BehaviorChoice>& out) {
    const std::size_t slots = static_cast<std::size_t>(spec.slots);
    auto bit = [&](int p, std::size_t slot) { return (masks[p] >> slot & 1) != 0; };
    strength.assign(static_cast<std::size_t>(spec.predicateCount) * slots, 0.0f);
    behavior.assign(static_cast<std::size_t>(spec.behaviorCount) * slots, 0.0f);
    for (const ai::GoalAssertionSpec& a : spec.assertions)
        for (std::size_t s = 0; s < slots; ++s)
            if (bit(a.whenPredicate, s) != a.whenNegated)
                strength[static_cast<std::size_t>(a.predicate) * slots + s] += a.strength;
    for (const ai::GoalPredicateSpec& g : spec.goals)
        for (std::size_t s = 0; s < slots; ++s) {
            const float v = strength[static_cast<std::size_t>(g.predicate) * slots + s];
            const bool holds = bit(g.predicate, s);
            if (v == 0.0f || (v > 0) == holds) continue;  // inactive or satisfied
            float* act = &behavior[static_cast<std::size_t>(g.behavior) * slots + s];
            if (v < 0) {  // achieve the negation: the behavior itself undoes P
                *act += v;
                continue;
            }
            bool allHold = true;
            for (const ai::Precondition& q : g.preconditions)
                if (bit(q.predicate, s) == q.negated) {  // the first unsatisfied precondition gets it
                    strength[static_cast<std::size_t>(q.predicate) * slots + s] += q.negated ? -v : v;
                    allHold = false;
                    break;
                }
            if (allHold) *act += v;
        }
    out.assign(static_cast<std::size_t>(spec.behaviorCount), ai::BehaviorChoice{});
    for (std::size_t b = 0; b < out.size(); ++b)
        for (std::size_t s = 0; s < slots; ++s) {
            const float v = behavior[b * slots + s];
            if (v == 0.0f) continue;
            ai::BehaviorChoice& c = out[b];
            const float mag = v < 0 ? -v : v;
            const float cur = c.strength < 0 ? -c.strength : c.strength;
            const bool better = !c.active() || mag > cur ||
                                (mag == cur && lastUsed && lastUsed[s] > lastUsed[static_cast<std::size_t>(c.slot)]);
            if (better) c = ai::BehaviorChoice{static_cast<int>(s), v};
        }
}

}  // namespace

GoalCaseResult runGoalCase(const GoalCaseSpec& s) {
    using namespace deixis::ai;
    GoalCaseResult res;
    if (s.slots < 1 || s.slots > kMaxSlots || s.npcs < 1 || s.goalPredicates < 1 ||
        s.preconditions > s.basePredicates) {
        res.error = "goal case: bad sizes";
        return res;
    }
    Rng rng{s.seed ^ 0x60a15ull};
    const int predicates = s.basePredicates + s.goalPredicates;
    GoalNetworkSpec spec;
    spec.predicateCount = predicates;
    spec.behaviorCount = s.goalPredicates;
    spec.functionCount = 0;
    spec.slots = s.slots;
    spec.file = "<goal-bench>";
    // Goal i may name base predicates and later goals (j > i): parents before preconditions, acyclic.
    for (int i = 0; i < s.goalPredicates; ++i) {
        GoalPredicateSpec g;
        g.predicate = s.basePredicates + i;
        g.behavior = i;
        const int later = s.goalPredicates - 1 - i;
        while (static_cast<int>(g.preconditions.size()) < s.preconditions) {
            const bool goal = later > 0 && rng.below(2) == 0;
            const int p = goal ? s.basePredicates + i + 1 + rng.below(later) : rng.below(s.basePredicates);
            const bool negated = rng.below(5) == 0;
            if (std::none_of(g.preconditions.begin(), g.preconditions.end(),
                             [p](const Precondition& q) { return q.predicate == p; }))
                g.preconditions.push_back({p, negated});
        }
        spec.goals.push_back(std::move(g));
    }
    for (int i = 0; i < std::min(s.assertedGoals, s.goalPredicates); ++i) {
        GoalAssertionSpec a;
        a.predicate = s.basePredicates + i;
        a.strength = static_cast<float>(1 + i % 5) * (i % 7 == 6 ? -1.0f : 1.0f);
        a.whenPredicate = rng.below(s.basePredicates);
        spec.assertions.push_back(a);
    }
    GoalNetworkBuild built = GoalNetwork::build(spec);
    if (!built.network) {
        res.error = "goal case: GoalNetwork::build failed" +
                    (built.diagnostics.empty() ? std::string() : ": " + format(built.diagnostics.front()));
        return res;
    }
    const GoalNetwork& net = *built.network;

    // Masks of every predicate (goal predicates too: whether a goal already holds) at density 1/2,
    // both as NPC-major words (per-NPC evaluate) and predicate-major bytes (the batched layout).
    const std::size_t npcs = static_cast<std::size_t>(s.npcs);
    const std::size_t preds = static_cast<std::size_t>(predicates);
    const SlotMask all = allSlots(s.slots);
    std::vector<std::vector<SlotMask>> words(static_cast<std::size_t>(s.ticks), std::vector<SlotMask>(npcs * preds));
    std::vector<std::vector<std::uint8_t>> bytes(static_cast<std::size_t>(s.ticks));
    for (auto& tick : words)
        for (SlotMask& m : tick) m = rng.next() & all;
    const bool byteLayout = s.slots <= 8;
    if (byteLayout)
        for (std::size_t t = 0; t < words.size(); ++t) {
            bytes[t].resize(npcs * preds);
            for (std::size_t n = 0; n < npcs; ++n)
                for (std::size_t p = 0; p < preds; ++p)
                    bytes[t][p * npcs + n] = static_cast<std::uint8_t>(words[t][n * preds + p]);
        }
    std::vector<Tick> lastUsed(npcs * static_cast<std::size_t>(s.slots));
    for (Tick& t : lastUsed) t = static_cast<Tick>(rng.below(1000));

    const std::size_t behaviors = static_cast<std::size_t>(s.goalPredicates);
    std::vector<BehaviorChoice> choices(npcs * behaviors);
    GoalScratch scratch = net.makeScratch();
    auto batchOf = [&](std::size_t t) {
        GoalBatch b;
        b.npcs = s.npcs;
        if (byteLayout) {
            b.byteMasks = bytes[t].data();
        } else {
            b.masks = words[t].data();
            b.maskStride = preds;
        }
        b.lastUsed = lastUsed.data();
        b.choices = choices.data();
        return b;
    };

    // Warm-up and check: every NPC's batched choices equal both evaluate() + best() for it alone and
    // the plain reference above.
    GoalScratch one = net.makeScratch();
    std::vector<float> refStrength;
    std::vector<float> refBehavior;
    std::vector<BehaviorChoice> refChoices;
    long active = 0;
    for (std::size_t t = 0; t < words.size(); ++t) {
        net.evaluateBatch(batchOf(t), scratch);
        for (std::size_t n = 0; n < npcs; ++n) {
            const Tick* recency = &lastUsed[n * static_cast<std::size_t>(s.slots)];
            net.evaluate(&words[t][n * preds], nullptr, nullptr, one);
            referenceChoices(spec, &words[t][n * preds], recency, refStrength, refBehavior, refChoices);
            bool same = true;
            for (std::size_t b = 0; b < behaviors; ++b) {
                const BehaviorChoice want = net.best(one, static_cast<int>(b), recency);
                const BehaviorChoice& got = choices[n * behaviors + b];
                const BehaviorChoice& ref = refChoices[b];
                if (want.slot != got.slot || want.strength != got.strength) same = false;
                if (ref.slot != got.slot || ref.strength != got.strength) same = false;
                if (got.active()) ++active;
            }
            ++res.verifiedNpcTicks;
            if (!same) ++res.mismatches;
        }
    }
    res.activeBehaviorsPerNpc = static_cast<int>(active / static_cast<long>(npcs * words.size()));

    ItemBest best(words.size());
    double spent = 0;
    for (int rep = 0; rep < s.repetitions || (spent < 0.3e9 && rep < 200); ++rep)
        for (std::size_t t = 0; t < words.size(); ++t) {
            const Stopwatch sw;
            net.evaluateBatch(batchOf(t), scratch);
            const double wall = sw.wallNs();
            spent += wall;
            best.add(t, wall, sw.cpuNs());
        }
    const double npcTicks = static_cast<double>(npcs * words.size());
    res.nsPerNpcTick = best.wall() / npcTicks;
    res.cpuNsPerNpcTick = best.cpu() / npcTicks;
    res.ok = true;
    return res;
}

}  // namespace deixis::bench
