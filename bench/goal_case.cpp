// Goal propagation benchmark: random acyclic precondition network, batched over all NPCs, checked per NPC.
#include "goal_case.hpp"
#include "timer.hpp"
#include "workload.hpp"

#include <algorithm>
#include <vector>

namespace deixis::bench {

namespace {

// Goal i may name base predicates and later goals (j > i): parents before preconditions, acyclic.
ai::GoalNetworkSpec makeNetwork(const GoalCaseSpec& s, Rng& rng) {
    using namespace deixis::ai;
    GoalNetworkSpec spec;
    spec.predicateCount = s.basePredicates + s.goalPredicates;
    spec.behaviorCount = s.goalPredicates;
    spec.functionCount = 0;
    spec.slots = s.slots;
    spec.file = "<goal-bench>";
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
    return spec;
}

Rng networkRng(const GoalCaseSpec& s) { return Rng{s.seed ^ 0x60a15ull}; }

}  // namespace

ai::GoalNetworkSpec goalCaseNetwork(const GoalCaseSpec& spec) {
    Rng rng = networkRng(spec);
    return makeNetwork(spec, rng);
}

ai::GoalNetworkSpec remapNetwork(const ai::GoalNetworkSpec& spec, const std::vector<int>& map, int predicateCount) {
    ai::GoalNetworkSpec out = spec;
    auto to = [&](int p) { return p < 0 ? p : map[static_cast<std::size_t>(p)]; };
    out.predicateCount = predicateCount;
    for (ai::GoalPredicateSpec& g : out.goals) {
        g.predicate = to(g.predicate);
        for (ai::Precondition& q : g.preconditions) q.predicate = to(q.predicate);
    }
    for (ai::GoalAssertionSpec& a : out.assertions) {
        a.predicate = to(a.predicate);
        a.whenPredicate = to(a.whenPredicate);
    }
    out.predicateNames.clear();
    out.nullary.clear();
    return out;
}

void referenceChoices(const ai::GoalNetworkSpec& spec, const ai::SlotMask* masks, const ai::Tick* lastUsed,
                      std::vector<ai::BehaviorChoice>& out) {
    const std::size_t slots = static_cast<std::size_t>(spec.slots);
    auto bit = [&](int p, std::size_t slot) { return (masks[p] >> slot & 1) != 0; };
    std::vector<float> strength(static_cast<std::size_t>(spec.predicateCount) * slots, 0.0f);
    std::vector<float> behavior(static_cast<std::size_t>(spec.behaviorCount) * slots, 0.0f);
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

std::vector<ai::Tick> randomRecency(int npcs, int slots, std::uint64_t seed) {
    Rng rng{seed ^ 0x7ecull};
    std::vector<ai::Tick> out(static_cast<std::size_t>(npcs) * static_cast<std::size_t>(slots));
    for (ai::Tick& t : out) t = static_cast<ai::Tick>(rng.below(1000));
    return out;
}

namespace {

// Masks of every predicate (goal predicates too: whether a goal already holds) at density 1/2, both as
// NPC-major words (per-NPC evaluate) and predicate-major bytes (the batched layout, up to 8 slots).
struct GoalMasks {
    std::vector<std::vector<ai::SlotMask>> words;  // [tick][npc * predicates + p]
    std::vector<std::vector<std::uint8_t>> bytes;  // [tick][p * npcs + npc]
};

GoalMasks randomMasks(const GoalCaseSpec& s, int predicates, Rng& rng) {
    GoalMasks m;
    const std::size_t npcs = static_cast<std::size_t>(s.npcs);
    const std::size_t preds = static_cast<std::size_t>(predicates);
    const ai::SlotMask all = ai::allSlots(s.slots);
    m.words.assign(static_cast<std::size_t>(s.ticks), std::vector<ai::SlotMask>(npcs * preds));
    for (auto& tick : m.words)
        for (ai::SlotMask& x : tick) x = rng.next() & all;
    if (s.slots <= 8)
        for (const auto& tick : m.words) {
            std::vector<std::uint8_t>& b = m.bytes.emplace_back(npcs * preds);
            for (std::size_t n = 0; n < npcs; ++n)
                for (std::size_t p = 0; p < preds; ++p) b[p * npcs + n] = static_cast<std::uint8_t>(tick[n * preds + p]);
        }
    return m;
}

// Warm-up and check of one tick: every NPC's batched choices equal both evaluate() + best() for it alone
// and the plain reference. Adds the tick's average active behaviors per NPC to res.activeBehaviorsPerNpc.
void checkTick(const ai::GoalNetworkSpec& spec, const ai::GoalNetwork& net, const std::vector<ai::SlotMask>& words,
               const std::vector<ai::Tick>& lastUsed, const std::vector<ai::BehaviorChoice>& choices, GoalCaseResult& res) {
    const std::size_t preds = static_cast<std::size_t>(spec.predicateCount);
    const std::size_t behaviors = static_cast<std::size_t>(spec.behaviorCount);
    const std::size_t npcs = words.size() / preds;
    ai::GoalScratch one = net.makeScratch();
    std::vector<ai::BehaviorChoice> refChoices;
    long active = 0;
    for (std::size_t n = 0; n < npcs; ++n) {
        const ai::Tick* recency = &lastUsed[n * static_cast<std::size_t>(spec.slots)];
        net.evaluate(&words[n * preds], nullptr, nullptr, one);
        referenceChoices(spec, &words[n * preds], recency, refChoices);
        bool same = true;
        for (std::size_t b = 0; b < behaviors; ++b) {
            const ai::BehaviorChoice want = net.best(one, static_cast<int>(b), recency);
            const ai::BehaviorChoice& got = choices[n * behaviors + b];
            const ai::BehaviorChoice& ref = refChoices[b];
            if (want.slot != got.slot || want.strength != got.strength) same = false;
            if (ref.slot != got.slot || ref.strength != got.strength) same = false;
            if (got.active()) ++active;
        }
        ++res.verifiedNpcTicks;
        if (!same) ++res.mismatches;
    }
    res.activeBehaviorsPerNpc += static_cast<int>(active / static_cast<long>(npcs));
}

// evaluateBatch timed per range of 512 NPCs, as a host's thread parts call it (each a fraction of a
// millisecond, so most get one undisturbed run on a shared machine); the 8 MB of choices go past the
// caches. batchOf(t) is the whole batch of tick t.
template <class BatchOf>
ItemBest timeParts(const GoalCaseSpec& s, const ai::GoalNetwork& net, ai::GoalScratch& scratch, BatchOf&& batchOf,
                   std::size_t ticks) {
    constexpr int kPart = 512;
    const std::size_t npcs = static_cast<std::size_t>(s.npcs);
    const std::size_t preds = static_cast<std::size_t>(net.predicateCount());
    const std::size_t behaviors = static_cast<std::size_t>(net.behaviorCount());
    const int parts = (s.npcs + kPart - 1) / kPart;
    ItemBest best(ticks * static_cast<std::size_t>(parts));
    double spent = 0;
    for (int rep = 0; rep < s.repetitions || (spent < 0.3e9 && rep < 200); ++rep)
        for (std::size_t t = 0; t < ticks; ++t)
            for (int part = 0; part < parts; ++part) {
                const std::size_t first = static_cast<std::size_t>(part * kPart);
                ai::GoalBatch b = batchOf(t);
                b.npcs = std::min(kPart, s.npcs - part * kPart);
                if (b.byteMasks != nullptr) {
                    b.byteMasks += first;
                    b.byteMaskStride = npcs;
                } else {
                    b.masks += first * preds;
                }
                b.lastUsed += first * static_cast<std::size_t>(s.slots);
                b.choices += first * behaviors;
                b.streamChoices = true;
                const Stopwatch sw;
                net.evaluateBatch(b, scratch);
                const double wall = sw.wallNs();
                spent += wall;
                best.add(t * static_cast<std::size_t>(parts) + static_cast<std::size_t>(part), wall, sw.cpuNs());
            }
    return best;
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
    Rng rng = networkRng(s);
    const GoalNetworkSpec spec = makeNetwork(s, rng);
    GoalNetworkBuild built = GoalNetwork::build(spec);
    if (!built.network) {
        res.error = "goal case: GoalNetwork::build failed" +
                    (built.diagnostics.empty() ? std::string() : ": " + format(built.diagnostics.front()));
        return res;
    }
    const GoalNetwork& net = *built.network;
    const GoalMasks masks = randomMasks(s, spec.predicateCount, rng);
    const std::size_t npcs = static_cast<std::size_t>(s.npcs);
    const std::size_t preds = static_cast<std::size_t>(spec.predicateCount);
    std::vector<Tick> lastUsed(npcs * static_cast<std::size_t>(s.slots));
    for (Tick& t : lastUsed) t = static_cast<Tick>(rng.below(1000));

    const std::size_t behaviors = static_cast<std::size_t>(s.goalPredicates);
    std::vector<BehaviorChoice> choices(npcs * behaviors);
    GoalScratch scratch = net.makeScratch();
    auto batchOf = [&](std::size_t t) {
        GoalBatch b;
        b.npcs = s.npcs;
        if (!masks.bytes.empty()) {
            b.byteMasks = masks.bytes[t].data();
        } else {
            b.masks = masks.words[t].data();
            b.maskStride = preds;
        }
        b.lastUsed = lastUsed.data();
        b.choices = choices.data();
        return b;
    };

    for (std::size_t t = 0; t < masks.words.size(); ++t) {
        net.evaluateBatch(batchOf(t), scratch);
        checkTick(spec, net, masks.words[t], lastUsed, choices, res);
    }
    res.activeBehaviorsPerNpc /= static_cast<int>(masks.words.size());

    const ItemBest best = timeParts(s, net, scratch, batchOf, masks.words.size());
    const double npcTicks = static_cast<double>(npcs * masks.words.size());
    res.nsPerNpcTick = best.wall() / npcTicks;
    res.cpuNsPerNpcTick = best.cpu() / npcTicks;
    res.ok = true;
    return res;
}

}  // namespace deixis::bench
