// The kernel benchmark's workload: random acyclic unary rules with negation, and per-NPC per-tick base facts.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace deixis::bench {

/// splitmix64: tiny, fast, and the same stream on every compiler (std distributions are not). Every
/// generated workload of the benchmarks draws from one of these.
struct Rng {
    std::uint64_t state;
    std::uint64_t next() {
        std::uint64_t z = (state += 0x9e3779b97f4a7c15ull);
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
        return z ^ (z >> 31);
    }
    int below(int n) { return static_cast<int>(next() % static_cast<std::uint64_t>(n)); }
    bool chance(double p) { return static_cast<double>(next() >> 11) * 0x1.0p-53 < p; }
};

/// Everything that shapes the workload. Defaults are the seed's headline case (issue 3, "Benchmark").
struct WorkloadSpec {
    int rules = 1000;            // Horn clauses
    int conjuncts = 5;           // body literals per clause
    int basePredicates = 64;     // sensory predicates the host writes every tick
    int rulesPerHead = 2;        // clauses sharing one head (a disjunction), so derived = rules / rulesPerHead
    int slots = 8;               // working-memory slots per NPC (1..64)
    int npcs = 10000;            // NPCs sharing the brain
    int ticks = 4;               // pre-generated ticks of facts, cycled by the benchmark
    std::uint64_t seed = 1;      // everything random comes from this one seed
    double negationRate = 0.3;   // chance that a body literal (other than the first) is negated
    double derivedRate = 0.3;    // chance that a body literal names an earlier derived predicate
    double factDensity = 0.5;    // chance that a base fact holds for a slot in tick 0
    double changeRate = 0.1;     // share of the (predicate, slot) base facts flipped between ticks
};

/// One body literal: predicate index (see Workload) and whether it is under `\+`.
struct Literal {
    int predicate = 0;
    bool negated = false;
};

/// One clause `head(X) :- body...`. The first literal is always positive, so every rule is safe
/// (X is bound by a positive literal) in Prolog, CLIPS and the project alike.
struct Rule {
    int head = 0;
    std::vector<Literal> body;
};

/// Predicates are numbered base first ([0, basePredicates), names p0..), then derived
/// ([basePredicates, predicateCount()), names d0..). A rule only uses predicates numbered below its
/// head, so the program is acyclic (it stratifies; strata come from the negations).
struct Workload {
    WorkloadSpec spec;
    int derivedPredicates = 0;
    std::vector<Rule> rules;            // sorted by head
    std::vector<int> stratum;           // per predicate: 0 for base, else 1 + the negation depth below it
    int strata = 0;                     // number of distinct strata of derived predicates
    std::vector<std::uint64_t> facts;   // [(tick * npcs + npc) * basePredicates + p] = slot mask of p

    int predicateCount() const { return spec.basePredicates + derivedPredicates; }
    bool isBase(int predicate) const { return predicate < spec.basePredicates; }
    std::string name(int predicate) const;
    std::uint64_t slotMask() const { return spec.slots >= 64 ? ~0ull : (1ull << spec.slots) - 1; }
    std::uint64_t baseMask(int tick, int npc, int predicate) const {
        return facts[(static_cast<std::size_t>(tick) * static_cast<std::size_t>(spec.npcs) +
                      static_cast<std::size_t>(npc)) * static_cast<std::size_t>(spec.basePredicates) +
                     static_cast<std::size_t>(predicate)];
    }
};

/// Builds the rules and the facts. Deterministic in spec (own splitmix64 stream, no std distributions).
Workload generateWorkload(const WorkloadSpec& spec);

/// Checks a spec; returns an empty string when usable, else what is wrong (one line).
std::string validateSpec(const WorkloadSpec& spec);

/// The rules as a Prolog/brain file: `d3(X) :- p1(X), \+ d0(X), p7(X).`, one clause per line.
std::string prologRules(const Workload& w);

/// A brain file for the project compiler: the rules plus `:- sensor(p0/1).` and
/// `:- output(d0/1).` lines, so every derived predicate is live (nothing may be dropped as dead code).
std::string brainSource(const Workload& w);

/// The independent reference: masks of every predicate (base then derived) for one NPC tick,
/// computed literal by literal in head order. Every engine's answer is compared against this.
void referenceClosure(const Workload& w, int tick, int npc, std::vector<std::uint64_t>& masks);

}  // namespace deixis::bench
