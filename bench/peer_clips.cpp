// CLIPS 6.30 embedded through libclips: the kernel workload as defrules (full, incremental, and with goals).
#include "goal_case.hpp"
#include "peers.hpp"
#include "timer.hpp"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

extern "C" {
#include <clips.h>
}

namespace deixis::bench {

namespace {

// One CLIPS environment, destroyed with its owner (environments are independent engines in 6.30).
struct Environment {
    void* env = CreateEnvironment();
    Environment() = default;
    Environment(const Environment&) = delete;
    Environment& operator=(const Environment&) = delete;
    ~Environment() {
        if (env) DestroyEnvironment(env);
    }
};

// Rule text: positive patterns bind ?x first (CLIPS matches left to right), then the `not`s.
// Salience -stratum makes every rule of a lower stratum fire before any rule that negates its head.
std::string clipsRule(const Workload& w, std::size_t index, bool logical) {
    const Rule& r = w.rules[index];
    std::string out = "(defrule r" + std::to_string(index) + " (declare (salience " +
                      std::to_string(-w.stratum[static_cast<std::size_t>(r.head)]) + ")) ";
    if (logical) out += "(logical ";
    for (int pass = 0; pass < 2; ++pass)
        for (const Literal& l : r.body) {
            if (l.negated != (pass == 1)) continue;
            out += l.negated ? "(not (" : "(";
            out += w.name(l.predicate);
            out += l.negated ? " ?x)) " : " ?x) ";
        }
    if (logical) out += ") ";
    out += "=> (assert (" + w.name(r.head) + " ?x)))";
    return out;
}

std::string buildRules(void* env, const Workload& w, bool logical) {
    for (std::size_t i = 0; i < w.rules.size(); ++i) {
        const std::string text = clipsRule(w, i, logical);
        if (!EnvBuild(env, text.c_str())) return "CLIPS rejected rule " + std::to_string(i) + ": " + text;
    }
    return {};
}

// A fresh environment holding the workload's rules, or false with res.error saying why not.
bool withRules(const Environment& e, const Workload& w, PeerResult& res) {
    if (!e.env) {
        res.error = "CreateEnvironment failed";
        return false;
    }
    res.error = buildRules(e.env, w, false);
    return res.error.empty();
}

// The derived facts now in working memory, as masks per derived predicate.
std::vector<std::uint64_t> derivedMasks(void* env, const Workload& w) {
    std::vector<std::uint64_t> masks(static_cast<std::size_t>(w.derivedPredicates), 0);
    char buf[128];
    for (void* f = EnvGetNextFact(env, nullptr); f; f = EnvGetNextFact(env, f)) {
        EnvGetFactPPForm(env, buf, sizeof buf, f);
        int d = 0;
        int slot = 0;
        // "f-12    (d17 3)"; base facts "(p..)" and "(initial-fact)" do not match.
        const char* text = std::strchr(buf, '(');
        if (text && std::sscanf(text, "(d%d %d)", &d, &slot) == 2 && d >= 0 && d < w.derivedPredicates && slot >= 0 &&
            slot < w.spec.slots)
            masks[static_cast<std::size_t>(d)] |= 1ull << slot;
    }
    return masks;
}

bool matchesReference(void* env, const Workload& w, NpcTick at) {
    std::vector<std::uint64_t> ref;
    referenceClosure(w, at.tick, at.npc, ref);
    const std::vector<std::uint64_t> got = derivedMasks(env, w);
    return std::equal(got.begin(), got.end(), ref.begin() + w.spec.basePredicates);
}

// Asserts base facts through the C API (EnvCreateFact + EnvPutFactSlot + EnvAssert) rather than
// EnvAssertString: the string path spends about 2 us per fact parsing, more than half of a full NPC
// tick here, which is the embedding's cost, not the rule engine's. A predicate no rule mentions has no
// implied deftemplate; its facts can match nothing and go through the string path.
class FactAsserter {
public:
    FactAsserter(void* env, const Workload& w) : env_(env), slots_(w.spec.slots) {
        for (int p = 0; p < w.spec.basePredicates; ++p) {
            const std::string name = w.name(p);
            templates_.push_back(EnvFindDeftemplate(env, name.c_str()));
            for (int s = 0; s < w.spec.slots; ++s) {
                std::string f(1, '(');
                f += name;
                f += ' ';
                f += std::to_string(s);
                f += ')';
                strings_.push_back(std::move(f));
            }
        }
    }
    /// Asserts every base fact of one NPC tick: `(p s)` for each bit s set in base mask p.
    void assertBase(const Workload& w, NpcTick at) {
        for (int p = 0; p < w.spec.basePredicates; ++p) {
            const std::uint64_t m = w.baseMask(at.tick, at.npc, p);
            for (int s = 0; s < w.spec.slots; ++s)
                if (m >> s & 1) assertFact(static_cast<std::size_t>(p * w.spec.slots + s));
        }
    }
    /// Asserts base fact number `bit` = predicate * slots + slot; returns the fact (for EnvRetract).
    void* assertFact(std::size_t bit) {
        void* tmpl = templates_[bit / static_cast<std::size_t>(slots_)];
        if (!tmpl) return EnvAssertString(env_, strings_[bit].c_str());
        void* fact = EnvCreateFact(env_, tmpl);
        void* fields = EnvCreateMultifield(env_, 1);
        SetMFType(fields, 1, INTEGER);
        // Looked up per fact: the integer's reference count belongs to the facts holding it.
        SetMFValue(fields, 1, EnvAddLong(env_, static_cast<long long>(bit % static_cast<std::size_t>(slots_))));
        DATA_OBJECT value;
        SetType(value, MULTIFIELD);
        SetValue(value, fields);
        SetDOBegin(value, 1);
        SetDOEnd(value, 1);
        EnvPutFactSlot(env_, fact, nullptr, &value);  // implied deftemplate: one unnamed multifield slot
        return EnvAssert(env_, fact);
    }

private:
    void* env_;
    int slots_;
    std::vector<void*> templates_;     // per base predicate, null when no rule mentions it
    std::vector<std::string> strings_;
};

}  // namespace

NpcTick peerNpcTick(const Workload& w, int k) {
    return {(k / w.spec.npcs) % w.spec.ticks, k % w.spec.npcs};
}

PeerResult runClipsFull(const Workload& w, int peerNpcTicks, int repetitions) {
    PeerResult res;
    res.engine = "clips";
    res.method = "CLIPS 6.30 libclips, (reset) + assert base facts (EnvCreateFact/EnvAssert) + (run) per NPC tick";
    Environment e;
    if (!withRules(e, w, res)) return res;
    FactAsserter facts(e.env, w);
    auto oneNpcTick = [&](NpcTick at) {
        EnvReset(e.env);
        facts.assertBase(w, at);
        EnvRun(e.env, -1);
    };
    // Warm-up pass doubles as the correctness check of every NPC tick.
    for (int k = 0; k < peerNpcTicks; ++k) {
        const NpcTick at = peerNpcTick(w, k);
        oneNpcTick(at);
        ++res.verifiedNpcTicks;
        if (!matchesReference(e.env, w, at)) ++res.mismatches;
    }
    res.setTimes(timeEachItem(peerNpcTicks, repetitions, [&](int k) { oneNpcTick(peerNpcTick(w, k)); }), peerNpcTicks);
    return res;
}

namespace {

// One CLIPS environment (working memory) per NPC, holding its base facts with the handles to retract them.
struct IncrementalEnvironments {
    const Workload& w;
    std::vector<std::unique_ptr<Environment>> envs;
    std::vector<FactAsserter> asserters;
    std::vector<std::vector<void*>> handles;  // [npc][predicate * slots + slot], null = not asserted

    // Builds the environments with tick 0's facts, runs them and checks each; returns an error or "".
    std::string setUp(int npcs, PeerResult& res) {
        const std::size_t bits = static_cast<std::size_t>(w.spec.basePredicates * w.spec.slots);
        asserters.reserve(static_cast<std::size_t>(npcs));
        handles.assign(static_cast<std::size_t>(npcs), std::vector<void*>(bits, nullptr));
        for (int n = 0; n < npcs; ++n) {
            envs.push_back(std::make_unique<Environment>());
            void* env = envs.back()->env;
            if (!env) return "CreateEnvironment failed";
            if (std::string err = buildRules(env, w, true); !err.empty()) return err;
            EnvReset(env);
            asserters.emplace_back(env, w);
            for (int p = 0; p < w.spec.basePredicates; ++p) {
                const std::uint64_t m = w.baseMask(0, n, p);
                for (int s = 0; s < w.spec.slots; ++s) {
                    const std::size_t b = static_cast<std::size_t>(p * w.spec.slots + s);
                    if (m >> s & 1) handles[static_cast<std::size_t>(n)][b] = asserters.back().assertFact(b);
                }
            }
            EnvRun(env, -1);
            ++res.verifiedNpcTicks;
            if (!matchesReference(env, w, {0, n})) ++res.mismatches;
        }
        return {};
    }
    // The base facts of NPC n that differ between two ticks (a host knows its sensory deltas for free).
    std::vector<std::size_t> changes(int n, int from, int to) const {
        std::vector<std::size_t> out;
        for (int p = 0; p < w.spec.basePredicates; ++p) {
            const std::uint64_t diff = w.baseMask(from, n, p) ^ w.baseMask(to, n, p);
            for (int s = 0; s < w.spec.slots; ++s)
                if (diff >> s & 1) out.push_back(static_cast<std::size_t>(p * w.spec.slots + s));
        }
        return out;
    }
    // Retracts or asserts the changed facts and runs the NPC's environment.
    void step(int n, const std::vector<std::size_t>& changed) {
        void* env = envs[static_cast<std::size_t>(n)]->env;
        std::vector<void*>& h = handles[static_cast<std::size_t>(n)];
        for (std::size_t b : changed) {
            if (h[b]) {
                EnvRetract(env, h[b]);
                h[b] = nullptr;
            } else {
                h[b] = asserters[static_cast<std::size_t>(n)].assertFact(b);
            }
        }
        EnvRun(env, -1);
    }
};

}  // namespace

PeerResult runClipsIncremental(const Workload& w, int peerNpcTicks, int repetitions) {
    PeerResult res;
    res.engine = "clips_incremental";
    if (w.spec.ticks < 2) {
        res.error = "incremental mode needs at least 2 ticks of facts";
        return res;
    }
    // Each environment walks the ticks 0,1,..,T-1,T-2,..,1,0,1,... so every step changes exactly the
    // generated 10% of its base facts.
    const int npcs = std::max(1, std::min({peerNpcTicks, w.spec.npcs, 8}));
    const int steps = std::max(1, (peerNpcTicks + npcs - 1) / npcs);
    res.method = "CLIPS 6.30 libclips, " + std::to_string(npcs) +
                 " environments (one per NPC), retract/assert the changed base facts + (run), logical "
                 "support for truth maintenance";
    const int period = 2 * (w.spec.ticks - 1);
    auto tickAt = [&](int step) {
        const int p = step % period;
        return p < w.spec.ticks ? p : period - p;
    };
    IncrementalEnvironments e{w, {}, {}, {}};
    if (std::string err = e.setUp(npcs, res); !err.empty()) {
        res.error = err;
        return res;
    }
    int step = 0;  // global step counter: the state of every environment is tickAt(step)
    ItemBest best(static_cast<std::size_t>(steps * npcs));  // item = (position in a pass, NPC)
    auto pass = [&](bool verify) {
        for (int s = 0; s < steps; ++s, ++step) {
            const int to = tickAt(step + 1);
            std::vector<std::vector<std::size_t>> changed;
            for (int n = 0; n < npcs; ++n) changed.push_back(e.changes(n, tickAt(step), to));
            for (int n = 0; n < npcs; ++n) {
                const Stopwatch sw;
                e.step(n, changed[static_cast<std::size_t>(n)]);
                if (!verify) best.add(static_cast<std::size_t>(s * npcs + n), sw.wallNs(), sw.cpuNs());
            }
            if (verify)
                for (int n = 0; n < npcs; ++n) {
                    ++res.verifiedNpcTicks;
                    if (!matchesReference(e.envs[static_cast<std::size_t>(n)]->env, w, {to, n})) ++res.mismatches;
                }
        }
    };
    pass(true);  // warm-up, checking every NPC tick
    for (int rep = 0; rep < repetitions; ++rep) pass(false);
    pass(true);  // and the state after the timed runs is still exact
    res.npcTicks = npcs * steps;
    res.nsPerNpcTick = best.wall() / res.npcTicks;
    res.cpuNsPerNpcTick = best.cpu() / res.npcTicks;
    res.ok = true;
    return res;
}

namespace {

// Salience bands of the end-to-end program: rules of the closure use 0 down to -strata; then come
// the asserted goals, then node j of the network at kNodeSalience - j (parents before preconditions),
// then the choices. Merging a contribution into its node's sum outranks everything, so a node's sum is
// complete before any rule of lower salience reads it.
constexpr int kMergeSalience = 10000;
constexpr int kAssertSalience = -1000;
constexpr int kNodeSalience = -2000;
constexpr int kChoiceSalience = -9000;

// Concatenation by appending: GCC 12 warns falsely (-Wrestrict) on `"literal" + std::string`.
template <class... Parts>
std::string cat(const Parts&... parts) {
    std::string out;
    (out += ... += parts);
    return out;
}

std::string salience(int s) { return cat(" (declare (salience ", std::to_string(s), ")) "); }

std::string floatText(float v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.9g", static_cast<double>(v));
    std::string out = buf;
    if (out.find_first_of(".eEn") == std::string::npos) out += ".0";  // a CLIPS float, not an integer
    return out;
}

// Sums: (add N S V From) into the one (str N S Sum); (badd B S V From) into (bstr B S Sum).
std::vector<std::string> mergeRules() {
    std::vector<std::string> out;
    for (const std::string k : {"str", "bstr"}) {
        const std::string add = k == "str" ? "add" : "badd";
        out.push_back(cat("(defrule merge-", k, salience(kMergeSalience), "?a <- (", add, " ?n ?s ?v ?) ?t <- (", k,
                          " ?n ?s ?w) => (retract ?a ?t) (assert (", k, " ?n ?s (+ ?w ?v))))"));
        out.push_back(cat("(defrule first-", k, salience(kMergeSalience - 1), "?a <- (", add, " ?n ?s ?v ?) (not (", k,
                          " ?n ?s ?)) => (retract ?a) (assert (", k, " ?n ?s ?v)))"));
    }
    // Of a behavior's slots: the largest |V|, then the more recent slot, then the lower one.
    out.push_back(cat("(defrule choose", salience(kChoiceSalience),
                      "(bstr ?b ?s ?v&:(<> ?v 0)) (used ?s ?t) (not (and (bstr ?b ?s2&~?s ?v2&:(<> ?v2 0)) (used ?s2 "
                      "?t2&:(or (> (abs ?v2) (abs ?v)) (and (= (abs ?v2) (abs ?v)) (or (> ?t2 ?t) (and (= ?t2 ?t) (< ?s2 "
                      "?s)))))))) => (assert (choice ?b ?s ?v)))"));
    return out;
}

// One rule per way a node's strength on a slot can go (goals.hpp): to precondition i (the first one not
// holding), to the behavior (all hold, or a negative strength on a slot where the predicate holds).
std::vector<std::string> nodeRules(const Workload& w, const ai::GoalNetworkSpec& net) {
    std::vector<char> isNode(static_cast<std::size_t>(net.predicateCount), 0);
    for (const ai::GoalPredicateSpec& g : net.goals) isNode[static_cast<std::size_t>(g.predicate)] = 1;
    auto holds = [&](const ai::Precondition& q, bool wanted) {
        const std::string atom = cat("(", w.name(q.predicate), " ?s)");
        return wanted != q.negated ? cat(atom, " ") : cat("(not ", atom, ") ");
    };
    std::vector<std::string> out;
    for (std::size_t j = 0; j < net.goals.size(); ++j) {
        const ai::GoalPredicateSpec& g = net.goals[j];
        const std::string p = w.name(g.predicate);
        const std::string rank = salience(kNodeSalience - static_cast<int>(j));
        const std::string head = cat(rank, "(str ", p, " ?s ?v&:(> ?v 0)) (not (", p, " ?s)) ");
        const std::string id = cat("g", std::to_string(j));
        std::string before;  // the preconditions ahead of this one, holding
        for (std::size_t i = 0; i < g.preconditions.size(); ++i) {
            const ai::Precondition& q = g.preconditions[i];
            if (isNode[static_cast<std::size_t>(q.predicate)])
                out.push_back(cat("(defrule ", id, "p", std::to_string(i), head, before, holds(q, false), "=> (assert (add ",
                                  w.name(q.predicate), " ?s ", q.negated ? "(- 0 ?v)" : "?v", " ", p, ")))"));
            before += holds(q, true);
        }
        if (g.behavior < 0) continue;
        const std::string b = cat("b", std::to_string(g.behavior));
        out.push_back(cat("(defrule ", id, "b", head, before, "=> (assert (badd ", b, " ?s ?v ", p, ")))"));
        out.push_back(cat("(defrule ", id, "u", rank, "(str ", p, " ?s ?v&:(< ?v 0)) (", p, " ?s) => (assert (badd ", b,
                          " ?s ?v ", p, ")))"));
    }
    for (std::size_t i = 0; i < net.assertions.size(); ++i) {
        const ai::GoalAssertionSpec& a = net.assertions[i];
        if (!isNode[static_cast<std::size_t>(a.predicate)]) continue;  // strength nothing reads
        const std::string when = cat("(", w.name(a.whenPredicate), " ?s)");
        out.push_back(cat("(defrule a", std::to_string(i), salience(kAssertSalience),
                          a.whenNegated ? cat("(slot ?s) (not ", when, ")") : when, " => (assert (add ", w.name(a.predicate),
                          " ?s ", floatText(a.strength), " a", std::to_string(i), ")))"));
    }
    return out;
}

// The (choice B S V) facts now in working memory, as one choice per behavior.
std::vector<ai::BehaviorChoice> choicesIn(void* env, int behaviors) {
    std::vector<ai::BehaviorChoice> out(static_cast<std::size_t>(behaviors));
    char buf[160];
    for (void* f = EnvGetNextFact(env, nullptr); f; f = EnvGetNextFact(env, f)) {
        EnvGetFactPPForm(env, buf, sizeof buf, f);
        const char* text = std::strchr(buf, '(');
        int b = 0, slot = 0;
        double v = 0;
        if (text && std::sscanf(text, "(choice b%d %d %lf)", &b, &slot, &v) == 3 && b >= 0 && b < behaviors)
            out[static_cast<std::size_t>(b)] = {slot, static_cast<float>(v)};
    }
    return out;
}

}  // namespace

PeerResult runClipsEndToEnd(const Workload& w, const ai::GoalNetworkSpec& network, const std::vector<ai::Tick>& lastUsed,
                            int peerNpcTicks, int repetitions) {
    PeerResult res;
    res.engine = "clips_end_to_end";
    res.method = cat("CLIPS 6.30 libclips, (reset) + assert base facts and slot recency + (run) per NPC tick: the rules, then ",
                     std::to_string(network.goals.size()),
                     " goal nodes as rules over strength facts (salience in topological order, sums merged per node and "
                     "slot), then one choice per behavior");
    Environment e;
    if (!withRules(e, w, res)) return res;
    std::vector<std::string> goalRules = mergeRules();
    for (std::string& r : nodeRules(w, network)) goalRules.push_back(std::move(r));
    std::string slots = "(deffacts slots";
    for (int s = 0; s < w.spec.slots; ++s) slots += cat(" (slot ", std::to_string(s), ")");
    goalRules.push_back(slots + ")");
    for (const std::string& text : goalRules)
        if (!EnvBuild(e.env, text.c_str())) {
            res.error = cat("CLIPS rejected: ", text);
            return res;
        }
    FactAsserter facts(e.env, w);
    auto oneNpcTick = [&](NpcTick at) {
        EnvReset(e.env);
        facts.assertBase(w, at);
        for (int s = 0; s < w.spec.slots; ++s) {
            const std::string used =
                cat("(used ", std::to_string(s), " ", std::to_string(lastUsed[static_cast<std::size_t>(at.npc * w.spec.slots + s)]), ")");
            EnvAssertString(e.env, used.c_str());
        }
        EnvRun(e.env, -1);
    };
    std::vector<std::uint64_t> closure;
    std::vector<ai::BehaviorChoice> want;
    for (int k = 0; k < peerNpcTicks; ++k) {  // warm-up pass doubles as the check of every NPC tick
        const NpcTick at = peerNpcTick(w, k);
        oneNpcTick(at);
        referenceClosure(w, at.tick, at.npc, closure);
        referenceChoices(network, closure.data(), &lastUsed[static_cast<std::size_t>(at.npc * w.spec.slots)], want);
        const std::vector<ai::BehaviorChoice> got = choicesIn(e.env, network.behaviorCount);
        bool same = matchesReference(e.env, w, at);
        for (std::size_t b = 0; b < want.size(); ++b)
            if (got[b].slot != want[b].slot || got[b].strength != want[b].strength) same = false;
        ++res.verifiedNpcTicks;
        if (!same) ++res.mismatches;
    }
    res.setTimes(timeEachItem(peerNpcTicks, repetitions, [&](int k) { oneNpcTick(peerNpcTick(w, k)); }), peerNpcTicks);
    return res;
}

}  // namespace deixis::bench
