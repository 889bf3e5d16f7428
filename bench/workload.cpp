// Generates the kernel benchmark's rules and facts, prints them as Prolog, and evaluates the reference closure.
#include "workload.hpp"

#include <algorithm>
#include <numeric>

namespace deixis::bench {

std::string validateSpec(const WorkloadSpec& s) {
    if (s.slots < 1 || s.slots > 64) return "--slots must be between 1 and 64";
    if (s.npcs < 1) return "--npcs must be at least 1";
    if (s.rules < 1) return "--rules must be at least 1";
    if (s.conjuncts < 1) return "--conjuncts must be at least 1";
    if (s.basePredicates < s.conjuncts) return "need at least as many base predicates as conjuncts";
    if (s.rulesPerHead < 1) return "rules per head must be at least 1";
    if (s.ticks < 2) return "--ticks must be at least 2 (facts change between ticks)";
    return {};
}

std::string Workload::name(int predicate) const {
    // Appended, not `"p" + std::to_string(..)`: GCC 12 gives a false -Wrestrict on that at -O3.
    std::string out(1, isBase(predicate) ? 'p' : 'd');
    out += std::to_string(isBase(predicate) ? predicate : predicate - spec.basePredicates);
    return out;
}

Workload generateWorkload(const WorkloadSpec& spec) {
    Workload w;
    w.spec = spec;
    w.derivedPredicates = (spec.rules + spec.rulesPerHead - 1) / spec.rulesPerHead;
    Rng rng{spec.seed};

    w.stratum.assign(static_cast<std::size_t>(w.predicateCount()), 0);
    w.rules.reserve(static_cast<std::size_t>(spec.rules));
    for (int r = 0; r < spec.rules; ++r) {
        Rule rule;
        rule.head = spec.basePredicates + r / spec.rulesPerHead;
        const int derivedBelow = rule.head - spec.basePredicates;
        // Distinct predicates in one body: `p(X), \+ p(X)` or `p(X), p(X)` would only test the parser.
        while (static_cast<int>(rule.body.size()) < spec.conjuncts) {
            const bool derived = derivedBelow > 0 && rng.chance(spec.derivedRate);
            const int p = derived ? spec.basePredicates + rng.below(derivedBelow) : rng.below(spec.basePredicates);
            const bool negated = !rule.body.empty() && rng.chance(spec.negationRate);
            const bool seen = std::any_of(rule.body.begin(), rule.body.end(),
                                          [p](const Literal& l) { return l.predicate == p; });
            if (!seen) rule.body.push_back({p, negated});
        }
        int& s = w.stratum[static_cast<std::size_t>(rule.head)];
        for (const Literal& l : rule.body)
            s = std::max(s, w.stratum[static_cast<std::size_t>(l.predicate)] + (l.negated ? 1 : 0));
        w.rules.push_back(std::move(rule));
    }
    w.strata = 1 + *std::max_element(w.stratum.begin(), w.stratum.end());

    // Facts: tick 0 at factDensity, then each tick flips exactly changeRate of the (predicate, slot)
    // bits of every NPC, chosen without repetition, as a moving world would.
    const int bits = spec.basePredicates * spec.slots;
    const int flips = static_cast<int>(spec.changeRate * bits + 0.5);
    const std::size_t perTick = static_cast<std::size_t>(spec.npcs) * static_cast<std::size_t>(spec.basePredicates);
    w.facts.assign(perTick * static_cast<std::size_t>(spec.ticks), 0);
    const std::uint64_t mask = w.slotMask();
    for (std::size_t i = 0; i < perTick; ++i) {
        std::uint64_t m = 0;
        for (int s = 0; s < spec.slots; ++s)
            if (rng.chance(spec.factDensity)) m |= 1ull << s;
        w.facts[i] = m & mask;
    }
    std::vector<int> order(static_cast<std::size_t>(bits));
    for (int t = 1; t < spec.ticks; ++t) {
        std::uint64_t* prev = &w.facts[perTick * static_cast<std::size_t>(t - 1)];
        std::uint64_t* cur = &w.facts[perTick * static_cast<std::size_t>(t)];
        std::copy(prev, prev + perTick, cur);
        for (int npc = 0; npc < spec.npcs; ++npc) {
            std::iota(order.begin(), order.end(), 0);
            std::uint64_t* row = cur + static_cast<std::size_t>(npc) * static_cast<std::size_t>(spec.basePredicates);
            for (int k = 0; k < flips; ++k) {  // partial Fisher-Yates: the first `flips` of a shuffle
                const int j = k + rng.below(bits - k);
                std::swap(order[static_cast<std::size_t>(k)], order[static_cast<std::size_t>(j)]);
                const int bit = order[static_cast<std::size_t>(k)];
                row[bit / spec.slots] ^= 1ull << (bit % spec.slots);
            }
        }
    }
    return w;
}

std::string prologRules(const Workload& w) {
    std::string out = "% Kernel benchmark brain: " + std::to_string(w.spec.rules) + " rules of " +
                      std::to_string(w.spec.conjuncts) + " conjuncts, seed " + std::to_string(w.spec.seed) +
                      ", " + std::to_string(w.strata) + " strata.\n";
    for (const Rule& r : w.rules) {
        out += w.name(r.head) + "(X) :- ";
        for (std::size_t i = 0; i < r.body.size(); ++i) {
            if (i) out += ", ";
            if (r.body[i].negated) out += "\\+ ";
            out += w.name(r.body[i].predicate) + "(X)";
        }
        out += ".\n";
    }
    return out;
}

std::string brainSource(const Workload& w) {
    std::string out;
    for (int p = 0; p < w.predicateCount(); ++p)
        out += (w.isBase(p) ? ":- sensor(" : ":- output(") + w.name(p) + "/1).\n";
    return out + prologRules(w);
}

void referenceClosure(const Workload& w, int tick, int npc, std::vector<std::uint64_t>& masks) {
    masks.assign(static_cast<std::size_t>(w.predicateCount()), 0);
    for (int p = 0; p < w.spec.basePredicates; ++p) masks[static_cast<std::size_t>(p)] = w.baseMask(tick, npc, p);
    // Rules are sorted by head and only read lower-numbered predicates, so one pass is the closure.
    const std::uint64_t all = w.slotMask();
    for (const Rule& r : w.rules) {
        std::uint64_t body = all;
        for (const Literal& l : r.body) {
            const std::uint64_t m = masks[static_cast<std::size_t>(l.predicate)];
            body &= l.negated ? ~m : m;
        }
        masks[static_cast<std::size_t>(r.head)] |= body & all;
    }
}

}  // namespace deixis::bench
