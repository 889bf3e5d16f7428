// CLIPS 6.30 embedded through libclips: the kernel workload as defrules, full and incremental modes.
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
    if (!e.env) {
        res.error = "CreateEnvironment failed";
        return res;
    }
    if (std::string err = buildRules(e.env, w, false); !err.empty()) {
        res.error = err;
        return res;
    }
    FactAsserter facts(e.env, w);
    auto oneNpcTick = [&](NpcTick at) {
        EnvReset(e.env);
        for (int p = 0; p < w.spec.basePredicates; ++p) {
            const std::uint64_t m = w.baseMask(at.tick, at.npc, p);
            for (int s = 0; s < w.spec.slots; ++s)
                if (m >> s & 1) facts.assertFact(static_cast<std::size_t>(p * w.spec.slots + s));
        }
        EnvRun(e.env, -1);
    };
    // Warm-up pass doubles as the correctness check of every NPC tick.
    for (int k = 0; k < peerNpcTicks; ++k) {
        const NpcTick at = peerNpcTick(w, k);
        oneNpcTick(at);
        ++res.verifiedNpcTicks;
        if (!matchesReference(e.env, w, at)) ++res.mismatches;
    }
    ItemBest best(static_cast<std::size_t>(peerNpcTicks));
    for (int rep = 0; rep < repetitions; ++rep)
        for (int k = 0; k < peerNpcTicks; ++k) {
            const Stopwatch sw;
            oneNpcTick(peerNpcTick(w, k));
            best.add(static_cast<std::size_t>(k), sw.wallNs(), sw.cpuNs());
        }
    res.npcTicks = peerNpcTicks;
    res.nsPerNpcTick = best.wall() / peerNpcTicks;
    res.cpuNsPerNpcTick = best.cpu() / peerNpcTicks;
    res.ok = true;
    return res;
}

PeerResult runClipsIncremental(const Workload& w, int peerNpcTicks, int repetitions) {
    PeerResult res;
    res.engine = "clips_incremental";
    if (w.spec.ticks < 2) {
        res.error = "incremental mode needs at least 2 ticks of facts";
        return res;
    }
    // One environment (working memory) per NPC; each walks the ticks 0,1,..,T-1,T-2,..,1,0,1,...
    // so every step changes exactly the generated 10% of its base facts.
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
    const std::size_t bits = static_cast<std::size_t>(w.spec.basePredicates * w.spec.slots);
    std::vector<std::unique_ptr<Environment>> envs;
    std::vector<FactAsserter> asserters;
    asserters.reserve(static_cast<std::size_t>(npcs));
    std::vector<std::vector<void*>> handles(static_cast<std::size_t>(npcs), std::vector<void*>(bits, nullptr));
    for (int n = 0; n < npcs; ++n) {
        envs.push_back(std::make_unique<Environment>());
        void* env = envs.back()->env;
        if (!env) {
            res.error = "CreateEnvironment failed";
            return res;
        }
        if (std::string err = buildRules(env, w, true); !err.empty()) {
            res.error = err;
            return res;
        }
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
    // The changed bits of every step, computed up front: a host knows its sensory deltas for free.
    auto changes = [&](int n, int from, int to) {
        std::vector<std::size_t> out;
        for (int p = 0; p < w.spec.basePredicates; ++p) {
            const std::uint64_t diff = w.baseMask(from, n, p) ^ w.baseMask(to, n, p);
            for (int s = 0; s < w.spec.slots; ++s)
                if (diff >> s & 1) out.push_back(static_cast<std::size_t>(p * w.spec.slots + s));
        }
        return out;
    };
    int step = 0;  // global step counter: the state of every environment is tickAt(step)
    auto oneStep = [&](int n, const std::vector<std::size_t>& changed) {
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
    };
    ItemBest best(static_cast<std::size_t>(steps * npcs));  // item = (position in a pass, NPC)
    auto pass = [&](bool verify) {
        for (int s = 0; s < steps; ++s, ++step) {
            const int from = tickAt(step);
            const int to = tickAt(step + 1);
            std::vector<std::vector<std::size_t>> changed;
            for (int n = 0; n < npcs; ++n) changed.push_back(changes(n, from, to));
            for (int n = 0; n < npcs; ++n) {
                const Stopwatch sw;
                oneStep(n, changed[static_cast<std::size_t>(n)]);
                if (!verify) best.add(static_cast<std::size_t>(s * npcs + n), sw.wallNs(), sw.cpuNs());
            }
            if (verify)
                for (int n = 0; n < npcs; ++n) {
                    ++res.verifiedNpcTicks;
                    if (!matchesReference(envs[static_cast<std::size_t>(n)]->env, w, {to, n})) ++res.mismatches;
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

}  // namespace deixis::bench
