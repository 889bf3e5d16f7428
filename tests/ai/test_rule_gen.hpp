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

namespace detail {

/// The generator's state: one RNG drawn in a fixed order, and the predicates of the program so far.
/// Deterministic across platforms: only mt19937_64 draws reduced with %, no std distributions.
class ProgramGenerator {
public:
    ProgramGenerator(std::uint64_t seed, const GenOptions& opt) : seed_(seed), opt_(opt), rng_(seed * 0x9E3779B97F4A7C15ull + 12345u) {}

    GenProgram run() {
        makePredicates();
        clauses_.assign(preds_.size(), false);
        g_.rules = cat("% generated, seed ", std::to_string(seed_), "\n");
        for (std::size_t h = 0; h < preds_.size(); ++h)
            if (preds_[h].derived) writeRules(static_cast<int>(h));
        writeFacts();
        for (const Pred& p : preds_) g_.predicates.emplace_back(p.name, p.arity);
        g_.hasClauses = clauses_;
        return g_;
    }

private:
    struct Pred {
        std::string name;
        int arity;
        int level;  // 0 = base (facts only)
        bool derived;
    };

    int pick(std::uint64_t n) { return static_cast<int>(rng_() % n); }
    bool chance(int percent) { return pick(100) < percent; }
    template <class V>
    const auto& pickFrom(const V& v) { return v[static_cast<std::size_t>(pick(v.size()))]; }

    // Base predicates (unary b*, nullary n*), then 1..maxLevels strata of derived ones (d*, m*).
    void makePredicates() {
        const int baseU = 1 + pick(6), baseN = pick(3), levels = 1 + pick(static_cast<std::uint64_t>(opt_.maxLevels));
        for (int i = 0; i < baseU; ++i) preds_.push_back({cat("b", std::to_string(i)), 1, 0, false});
        for (int i = 0; i < baseN; ++i) preds_.push_back({cat("n", std::to_string(i)), 0, 0, false});
        int du = 0, dn = 0;
        for (int l = 1; l <= levels; ++l) {
            const int cu = 1 + pick(4), cn = pick(3) == 0 ? 1 : 0;
            for (int i = 0; i < cu; ++i) preds_.push_back({cat("d", std::to_string(du++)), 1, l, true});
            for (int i = 0; i < cn; ++i) preds_.push_back({cat("m", std::to_string(dn++)), 0, l, true});
        }
    }

    std::vector<int> candidates(int arity, int maxLevel) const {
        std::vector<int> c;
        for (std::size_t i = 0; i < preds_.size(); ++i)
            if (preds_[i].arity == arity && preds_[i].level <= maxLevel) c.push_back(static_cast<int>(i));
        return c;
    }

    std::string atom(int p) const {
        const Pred& pr = preds_[static_cast<std::size_t>(p)];
        return cat(pr.name, pr.arity ? "(X)" : "");
    }

    // A rule body for head hp: positive literals up to its stratum, negated ones strictly below.
    std::vector<std::string> body(const Pred& hp) {
        std::vector<std::string> lits;
        if (hp.arity == 1) {
            // First literal positive unary so X is bound before any \+ (Prolog's left-to-right reading).
            const std::vector<int> first = candidates(1, hp.level);
            std::string l1 = atom(pickFrom(first));
            if (chance(10)) l1 = cat("(", l1, " ; ", atom(pickFrom(first)), ")");
            lits.push_back(l1);
        }
        const int extra = hp.arity == 1 ? pick(4) : pick(3);
        for (int k = 0; k < extra; ++k) {
            const int arity = hp.arity == 0 ? 0 : (chance(25) ? 0 : 1);
            bool neg = chance(35);
            std::vector<int> c = candidates(arity, neg ? hp.level - 1 : hp.level);
            if (c.empty()) {
                neg = false;
                c = candidates(arity, hp.level);
            }
            if (c.empty()) continue;
            lits.push_back(cat(neg ? "\\+ " : "", atom(pickFrom(c))));
        }
        return lits;
    }

    void writeRules(int h) {
        const int nRules = 1 + pick(3);
        for (int r = 0; r < nRules; ++r) {
            const std::vector<std::string> lits = body(preds_[static_cast<std::size_t>(h)]);
            const std::string head = atom(h);
            if (lits.empty()) {
                g_.rules += cat(head, ".\n");
            } else {
                g_.rules += cat(head, " :- ");
                for (std::size_t k = 0; k < lits.size(); ++k) g_.rules += cat(k ? ", " : "", lits[k]);
                g_.rules += ".\n";
            }
            clauses_[static_cast<std::size_t>(h)] = true;
        }
    }

    // Objects (some quoted with a space), then facts: every base predicate, a derived one now and then.
    void writeFacts() {
        const int n = 1 + pick(static_cast<std::uint64_t>(opt_.maxObjects));
        g_.objects = n;
        std::vector<std::string> obj;
        for (int i = 0; i < n; ++i) obj.push_back(chance(5) ? cat("'O ", std::to_string(i), "'") : cat("o", std::to_string(i)));
        static const int kDensity[] = {5, 20, 50, 80};
        for (std::size_t p = 0; p < preds_.size(); ++p) {
            const Pred& pp = preds_[p];
            if (pp.derived && !chance(8)) continue;
            if (pp.arity == 0) {
                if (chance(50)) {
                    g_.facts += cat(pp.name, ".\n");
                    clauses_[p] = true;
                }
                continue;
            }
            const int d = kDensity[pick(4)] / (pp.derived ? 4 : 1);
            for (int i = 0; i < n; ++i)
                if (pick(100) < d) {
                    g_.facts += cat(pp.name, "(", obj[static_cast<std::size_t>(i)], ").\n");
                    clauses_[p] = true;
                }
        }
    }

    std::uint64_t seed_;
    GenOptions opt_;
    std::mt19937_64 rng_;
    std::vector<Pred> preds_;
    std::vector<bool> clauses_;
    GenProgram g_;
};

}  // namespace detail

/// A random stratified program from a seed: the same seed gives the same text on every platform.
inline GenProgram generateProgram(std::uint64_t seed, const GenOptions& opt = {}) {
    return detail::ProgramGenerator(seed, opt).run();
}

}  // namespace deixis::test
