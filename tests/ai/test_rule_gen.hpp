// Test helper: random stratified unary rule programs with facts, from a seed (oracle and executor tests).
#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <utility>
#include <vector>

namespace deixis::test {

/// Concatenation by appending (GCC 12 -O3 reports a false -Wrestrict on `"literal" + std::string`).
template <class... Parts>
std::string cat(const Parts&... parts) {
    std::string s;
    ((s += parts), ...);
    return s;
}

/// A generated program: rule text, fact text, and every predicate it mentions.
struct GenProgram {
    std::string rules;
    std::string facts;
    std::vector<std::pair<std::string, int>> predicates;  // name, arity
    std::vector<bool> hasClauses;                         // per predicate: a rule or a fact defines it
    int objects = 0;
};

/// Knobs of the generator; defaults give 1..300 objects, 1..4 strata, negation, positive and mutual
/// recursion, nullary atoms, `;` and facts on derived predicates now and then.
struct GenOptions {
    int maxObjects = 300;
    int maxLevels = 4;
};

/// Deterministic across platforms: only mt19937_64 draws reduced with %, no std distributions.
inline GenProgram generateProgram(std::uint64_t seed, const GenOptions& opt = {}) {
    std::mt19937_64 rng(seed * 0x9E3779B97F4A7C15ull + 12345u);
    auto pick = [&](std::uint64_t n) { return static_cast<int>(rng() % n); };
    auto chance = [&](int percent) { return pick(100) < percent; };

    struct Pred {
        std::string name;
        int arity;
        int level;    // 0 = base (facts only)
        bool derived;
    };
    std::vector<Pred> preds;
    const int baseU = 1 + pick(6), baseN = pick(3), levels = 1 + pick(static_cast<std::uint64_t>(opt.maxLevels));
    for (int i = 0; i < baseU; ++i) preds.push_back({cat("b", std::to_string(i)), 1, 0, false});
    for (int i = 0; i < baseN; ++i) preds.push_back({cat("n", std::to_string(i)), 0, 0, false});
    int du = 0, dn = 0;
    for (int l = 1; l <= levels; ++l) {
        int cu = 1 + pick(4), cn = pick(3) == 0 ? 1 : 0;
        for (int i = 0; i < cu; ++i) preds.push_back({cat("d", std::to_string(du++)), 1, l, true});
        for (int i = 0; i < cn; ++i) preds.push_back({cat("m", std::to_string(dn++)), 0, l, true});
    }
    auto candidates = [&](int arity, int maxLevel) {
        std::vector<int> c;
        for (std::size_t i = 0; i < preds.size(); ++i)
            if (preds[i].arity == arity && preds[i].level <= maxLevel) c.push_back(static_cast<int>(i));
        return c;
    };
    auto atom = [&](int p) { return cat(preds[static_cast<std::size_t>(p)].name, preds[static_cast<std::size_t>(p)].arity ? "(X)" : ""); };

    GenProgram g;
    std::vector<bool> clauses(preds.size(), false);
    g.rules = cat("% generated, seed ", std::to_string(seed), "\n");
    for (std::size_t h = 0; h < preds.size(); ++h) {
        const Pred& hp = preds[h];
        if (!hp.derived) continue;
        const int nRules = 1 + pick(3);
        for (int r = 0; r < nRules; ++r) {
            std::vector<std::string> lits;
            if (hp.arity == 1) {
                // First literal positive unary so X is bound before any \+ (Prolog's left-to-right reading).
                auto first = candidates(1, hp.level);
                std::string l1 = atom(first[static_cast<std::size_t>(pick(first.size()))]);
                if (chance(10)) {
                    std::string l2 = atom(first[static_cast<std::size_t>(pick(first.size()))]);
                    l1 = cat("(", l1, " ; ", l2, ")");
                }
                lits.push_back(l1);
            }
            const int extra = hp.arity == 1 ? pick(4) : pick(3);
            for (int k = 0; k < extra; ++k) {
                int arity = hp.arity == 0 ? 0 : (chance(25) ? 0 : 1);
                bool neg = chance(35);
                auto c = candidates(arity, neg ? hp.level - 1 : hp.level);
                if (c.empty()) {
                    neg = false;
                    c = candidates(arity, hp.level);
                }
                if (c.empty()) continue;
                lits.push_back(cat(neg ? "\\+ " : "", atom(c[static_cast<std::size_t>(pick(c.size()))])));
            }
            std::string head = atom(static_cast<int>(h));
            if (lits.empty()) {
                g.rules += cat(head, ".\n");
            } else {
                g.rules += cat(head, " :- ");
                for (std::size_t k = 0; k < lits.size(); ++k) g.rules += cat(k ? ", " : "", lits[k]);
                g.rules += ".\n";
            }
            clauses[h] = true;
        }
    }

    const int n = 1 + pick(static_cast<std::uint64_t>(opt.maxObjects));
    g.objects = n;
    std::vector<std::string> obj;
    for (int i = 0; i < n; ++i) obj.push_back(chance(5) ? cat("'O ", std::to_string(i), "'") : cat("o", std::to_string(i)));
    static const int kDensity[] = {5, 20, 50, 80};
    for (std::size_t p = 0; p < preds.size(); ++p) {
        const Pred& pp = preds[p];
        bool factsHere = !pp.derived || chance(8);
        if (!factsHere) continue;
        if (pp.arity == 0) {
            if (chance(50)) {
                g.facts += cat(pp.name, ".\n");
                clauses[p] = true;
            }
            continue;
        }
        const int d = kDensity[pick(4)] / (pp.derived ? 4 : 1);
        for (int i = 0; i < n; ++i)
            if (pick(100) < d) {
                g.facts += cat(pp.name, "(", obj[static_cast<std::size_t>(i)], ").\n");
                clauses[p] = true;
            }
    }
    for (std::size_t p = 0; p < preds.size(); ++p) g.predicates.emplace_back(preds[p].name, preds[p].arity);
    g.hasClauses = clauses;
    return g;
}

}  // namespace deixis::test
