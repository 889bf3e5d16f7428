// `deixis-bench kernel`: the rule kernel of every engine on one workload, in one run, checked, in ns per NPC tick.
#include "app/cli_parse.hpp"
#include "bench.hpp"
#include "goal_case.hpp"
#include "peers.hpp"
#include "timer.hpp"
#include "workload.hpp"

#include <deixis/ai/rules.hpp>
#include <deixis/ai/working_memory.hpp>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

namespace deixis::bench {

namespace {

constexpr double kMinTimedNs = 0.3e9;  // keep repeating cheap engines until this much was timed
constexpr int kMaxRepetitions = 200;
constexpr double kItemNs = 50e3;        // shortest measured item (see measureProject)

struct KernelOptions {
    WorkloadSpec spec;
    int peerNpcTicks = 20;   // NPC ticks the slow peers run per repetition
    int naiveNpcs = 500;     // NPCs the naive evaluator runs (it is ~1000x slower than batched)
    int repetitions = 5;     // timed repetitions after one warm-up; the best is kept
    bool json = false;
    bool quick = false;
    bool peers = true;
};

// One row of the report. Project engines fill inputNs (writing the sensory masks through the API);
// ns is the closure alone, inputs already in place, which is what the targets are about.
struct Row {
    PeerResult r;
    int npcs = 0;            // NPCs the engine ran on
    double inputNs = -1;     // per NPC tick, -1 when not measured separately
    bool peer = false;
};

// Bytes of working memory per NPC as WorkingMemoryPool stores it (structure of arrays): per slot a
// handle, a last-use tick, interest and valence; per NPC the occupied, pinned and changed masks.
std::size_t workingMemoryBytesPerNpc(int slots) {
    return static_cast<std::size_t>(slots) * (sizeof(ai::Handle) + sizeof(ai::Tick) + 2 * sizeof(float)) +
           3 * sizeof(ai::SlotMask);
}

// Compiles the workload with the project compiler and maps workload predicates to brain registers.
struct CompiledWorkload {
    ai::CompiledBrain brain;
    std::vector<int> reg;  // workload predicate -> predicate index in brain.spec
    std::string error;
};

CompiledWorkload compileWorkload(const Workload& w) {
    CompiledWorkload c;
    ai::CompileOptions options;
    options.fileName = "<kernel-workload>";
    c.brain = ai::compileBrain(brainSource(w), options);
    if (!c.brain.ok()) {
        for (const ai::Diagnostic& d : c.brain.diagnostics)
            if (d.severity == ai::Severity::Error) {
                c.error = "the project compiler rejected the workload: " + ai::format(d);
                break;
            }
        return c;
    }
    for (int p = 0; p < w.predicateCount(); ++p) {
        const int idx = c.brain.spec.findPredicate(w.name(p));
        if (idx < 0) {
            c.error = "compiled brain lost predicate " + w.name(p);
            return c;
        }
        c.reg.push_back(idx);
    }
    return c;
}

// Runs one project engine: `load(tick)` writes the inputs of every NPC, `run()` computes the closure,
// `derived(npc, p)` reads a result. Verifies every NPC of every tick against the reference, then
// times `repetitions` (or more) passes over all ticks and keeps each tick's best.
template <class Load, class Run, class Derived>
Row measureProject(const std::string& engine, const std::string& method, const Workload& w, int npcs,
                   int repetitions, Load&& load, Run&& run, Derived&& derived,
                   std::vector<std::vector<std::uint64_t>>* keep = nullptr) {
    Row row;
    row.r.engine = engine;
    row.r.method = method;
    row.npcs = npcs;
    std::vector<std::uint64_t> ref;
    double firstRunNs = 0;
    for (int t = 0; t < w.spec.ticks; ++t) {  // warm-up pass, checked
        load(t);
        const Stopwatch warm;
        run();
        if (t == w.spec.ticks - 1) firstRunNs = warm.wallNs();
        for (int n = 0; n < npcs; ++n) {
            referenceClosure(w, t, n, ref);
            bool same = true;
            for (int p = w.spec.basePredicates; p < w.predicateCount(); ++p) {
                const std::uint64_t got = derived(n, p);
                if (got != ref[static_cast<std::size_t>(p)]) same = false;
                if (keep) (*keep)[static_cast<std::size_t>(t * npcs + n)].push_back(got);
            }
            ++row.r.verifiedNpcTicks;
            if (!same) ++row.r.mismatches;
        }
    }
    // At least `repetitions` passes, more while they are cheap (up to kMinTimedNs of runs): on a shared
    // machine a longer series is likelier to give every tick one undisturbed run.
    const std::size_t ticks = static_cast<std::size_t>(w.spec.ticks);
    // With few NPCs one run can take a microsecond or less, where reading the clocks (the thread CPU
    // clock is a system call) would dominate: rerun the same tick (idempotent: the closure is recomputed
    // from the inputs) so each measured item lasts about kItemNs, short enough to fit a time slice.
    const int inner = static_cast<int>(std::clamp(kItemNs / std::max(firstRunNs, 1.0), 1.0, 4096.0));
    ItemBest bestRun(ticks);
    ItemBest bestLoad(ticks);
    double spent = 0;
    for (int rep = 0; rep < repetitions || (spent < kMinTimedNs && rep < kMaxRepetitions); ++rep) {
        for (std::size_t t = 0; t < ticks; ++t) {
            const Stopwatch loadClock;
            load(static_cast<int>(t));
            const double loadNs = loadClock.wallNs();
            bestLoad.add(t, loadNs, loadNs);
            const Stopwatch runClock;
            for (int i = 0; i < inner; ++i) run();
            const double runNs = runClock.wallNs();
            bestRun.add(t, runNs / inner, runClock.cpuNs() / inner);
            spent += runNs;
        }
    }
    const double npcTicks = static_cast<double>(npcs) * w.spec.ticks;
    row.r.npcTicks = npcs * w.spec.ticks;
    row.r.nsPerNpcTick = bestRun.wall() / npcTicks;
    row.r.cpuNsPerNpcTick = bestRun.cpu() / npcTicks;
    row.inputNs = bestLoad.wall() / npcTicks;
    row.r.ok = true;
    return row;
}

std::string fmtNs(double ns) {
    char buf[64];
    if (ns >= 1e6)
        std::snprintf(buf, sizeof buf, "%.3f ms", ns / 1e6);
    else if (ns >= 1e4)
        std::snprintf(buf, sizeof buf, "%.2f us", ns / 1e3);
    else
        std::snprintf(buf, sizeof buf, "%.1f ns", ns);
    return buf;
}

std::string fmtRatio(double x) {
    char buf[64];
    if (x >= 100)
        std::snprintf(buf, sizeof buf, "%.0fx", x);
    else
        std::snprintf(buf, sizeof buf, "%.2fx", x);
    return buf;
}

// 1-minute load average: the machine is shared, and a busy one inflates every wall-clock figure.
double loadAverage() {
    double load = -1;
    if (std::FILE* f = std::fopen("/proc/loadavg", "r")) {
        if (std::fscanf(f, "%lf", &load) != 1) load = -1;
        std::fclose(f);
    }
    return load;
}

const Row* findRow(const std::vector<Row>& rows, const std::string& engine) {
    for (const Row& r : rows)
        if (r.r.engine == engine && r.r.ok) return &r;
    return nullptr;
}

}  // namespace

int runKernelBench(int argc, char** argv) {
    KernelOptions o;
    CLI::App app{"deixis-bench kernel: role-passing rule executors vs a naive evaluator, CLIPS 6.30 and "
                 "SWI-Prolog on one random workload, in ns per NPC tick",
                 "deixis-bench kernel"};
    app.add_option("--npcs", o.spec.npcs, "NPCs sharing the brain (1..)")->capture_default_str();
    app.add_option("--rules", o.spec.rules, "rules (Horn clauses)")->capture_default_str();
    app.add_option("--conjuncts", o.spec.conjuncts, "body literals per rule")->capture_default_str();
    app.add_option("--slots", o.spec.slots, "working-memory slots per NPC (1..64)")->capture_default_str();
    app.add_option("--seed", o.spec.seed, "workload seed")->capture_default_str();
    app.add_option("--ticks", o.spec.ticks, "pre-generated ticks of facts (10% change per tick)")->capture_default_str();
    app.add_option("--peer-npcs", o.peerNpcTicks, "NPC ticks CLIPS and SWI-Prolog run per repetition")->capture_default_str();
    app.add_option("--naive-npcs", o.naiveNpcs, "NPCs the naive evaluator runs")->capture_default_str();
    app.add_option("--reps", o.repetitions, "timed repetitions after a warm-up (best kept)")->capture_default_str();
    app.add_flag("--json", o.json, "print one JSON object instead of the table");
    app.add_flag("--quick", o.quick, "tiny sizes for a smoke test (a few seconds); explicit options still win");
    bool noPeers = false;
    app.add_flag("--no-peers", noPeers, "skip CLIPS and SWI-Prolog");
    // The same parse (help, one-line usage errors) as the deixis subcommands: users run `./deixis bench`.
    if (const std::optional<int> rc = app::parseCommandLine(app, argc, argv, "bench kernel")) return *rc;
    o.peers = !noPeers;
    if (o.quick) {
        auto unless = [&](const char* name, auto& field, auto value) {
            if (app.count(name) == 0) field = value;
        };
        unless("--npcs", o.spec.npcs, 100);
        unless("--rules", o.spec.rules, 100);
        unless("--ticks", o.spec.ticks, 3);
        unless("--peer-npcs", o.peerNpcTicks, 3);
        unless("--naive-npcs", o.naiveNpcs, 100);
        unless("--reps", o.repetitions, 2);
    }
    if (std::string err = validateSpec(o.spec); !err.empty()) {
        std::fprintf(stderr, "deixis bench kernel: %s\n", err.c_str());
        return kBenchUsage;
    }
    if (o.peerNpcTicks < 1 || o.naiveNpcs < 1 || o.repetitions < 1) {
        std::fprintf(stderr, "deixis bench kernel: --peer-npcs, --naive-npcs and --reps must be at least 1\n");
        return kBenchUsage;
    }
    auto progress = [&](const char* what) {
        if (!o.json) std::fprintf(stderr, "kernel: %s\n", what);
    };

    progress("generating the workload");
    const Workload w = generateWorkload(o.spec);
    const int npcs = o.spec.npcs;
    const int base = o.spec.basePredicates;
    CompiledWorkload cw = compileWorkload(w);
    if (!cw.error.empty()) {
        std::fprintf(stderr, "deixis bench kernel: %s\n", cw.error.c_str());
        return kBenchCheckFailed;
    }
    const ai::Program& program = cw.brain.program;
    const std::vector<int>& reg = cw.reg;
    std::vector<Row> rows;

    // batched: every NPC in one predicate-major batch.
    progress("batched");
    ai::BatchedExecutor batched(program, npcs, o.spec.slots);
    rows.push_back(measureProject(
        "batched",
        "ai::BatchedExecutor, all NPCs in " + std::to_string(ai::BatchedExecutor::kBatchBlock) + "-NPC predicate-major blocks",
        w, npcs, o.repetitions,
        [&](int t) {
            for (int n = 0; n < npcs; ++n)
                for (int p = 0; p < base; ++p) batched.setMask(n, reg[static_cast<std::size_t>(p)], w.baseMask(t, n, p));
        },
        [&] { batched.run(); }, [&](int n, int p) { return batched.mask(n, reg[static_cast<std::size_t>(p)]); }));

    // scalar: one NPC at a time over its own register file (the host owns the state, as the API allows).
    progress("scalar");
    {
        const std::size_t regs = static_cast<std::size_t>(program.numRegisters);
        std::vector<ai::RuleMask> files(regs * static_cast<std::size_t>(npcs), 0);
        const ai::RuleMask slotMask = w.slotMask();
        rows.push_back(measureProject(
            "scalar", "ai::ScalarExecutor::run per NPC over its own register file (64-bit words)", w, npcs,
            o.repetitions,
            [&](int t) {
                for (int n = 0; n < npcs; ++n) {
                    ai::RuleMask* f = &files[static_cast<std::size_t>(n) * regs];
                    for (int p = 0; p < base; ++p) f[reg[static_cast<std::size_t>(p)]] = w.baseMask(t, n, p);
                }
            },
            [&] {
                for (int n = 0; n < npcs; ++n) ai::ScalarExecutor::run(program, &files[static_cast<std::size_t>(n) * regs]);
            },
            [&](int n, int p) {
                return files[static_cast<std::size_t>(n) * regs + static_cast<std::size_t>(reg[static_cast<std::size_t>(p)])] &
                       slotMask;
            }));
    }

    // naive: one object at a time, on fewer NPCs; its answers are kept to check the others against it.
    progress("naive");
    const int naiveNpcs = std::min(o.naiveNpcs, npcs);
    std::vector<std::vector<std::uint64_t>> naiveAnswers(static_cast<std::size_t>(naiveNpcs * o.spec.ticks));
    {
        std::vector<std::unique_ptr<ai::NaiveExecutor>> naive;
        for (int n = 0; n < naiveNpcs; ++n) naive.push_back(std::make_unique<ai::NaiveExecutor>(program, o.spec.slots));
        rows.push_back(measureProject(
            "naive", "ai::NaiveExecutor, a bool per (predicate, slot), rules to fixpoint per stratum", w, naiveNpcs,
            std::min(o.repetitions, 3),
            [&](int t) {
                for (int n = 0; n < naiveNpcs; ++n)
                    for (int p = 0; p < base; ++p)
                        naive[static_cast<std::size_t>(n)]->setMask(reg[static_cast<std::size_t>(p)], w.baseMask(t, n, p));
            },
            [&] {
                for (auto& e : naive) e->run();
            },
            [&](int n, int p) { return naive[static_cast<std::size_t>(n)]->mask(reg[static_cast<std::size_t>(p)]); },
            &naiveAnswers));
    }
    // The project executors against naive, NPC by NPC, on the NPCs naive ran (last tick state).
    int disagreeWithNaive = 0;
    {
        const int t = o.spec.ticks - 1;
        for (int n = 0; n < naiveNpcs; ++n) {
            const auto& want = naiveAnswers[static_cast<std::size_t>(t * naiveNpcs + n)];
            for (int p = base; p < w.predicateCount(); ++p)
                if (batched.mask(n, reg[static_cast<std::size_t>(p)]) != want[static_cast<std::size_t>(p - base)]) {
                    ++disagreeWithNaive;
                    break;
                }
        }
    }

    if (o.peers) {
        progress("clips (reset + assert + run)");
        rows.push_back({runClipsFull(w, o.peerNpcTicks, o.repetitions), 0, -1, true});
        progress("clips_incremental");
        rows.push_back({runClipsIncremental(w, o.peerNpcTicks, o.repetitions), 0, -1, true});
        progress("swipl (forward chaining)");
        rows.push_back({runSwipl(w, o.peerNpcTicks, o.repetitions, false), 0, -1, true});
        progress("swipl_tabled");
        rows.push_back({runSwipl(w, o.peerNpcTicks, o.repetitions, true), 0, -1, true});
    }

    progress("goal propagation");
    GoalCaseSpec gs;
    gs.npcs = npcs;
    gs.slots = o.spec.slots;
    gs.seed = o.spec.seed;
    gs.repetitions = o.repetitions;
    const GoalCaseResult goals = runGoalCase(gs);

    // AI state per NPC: rule registers (batched layout) plus working memory; and for a 30-predicate brain.
    const std::size_t ruleBytes = batched.bytesPerNpc();
    const std::size_t wmBytes = workingMemoryBytesPerNpc(o.spec.slots);
    std::size_t small30Bytes = 0;
    {
        WorkloadSpec s30;
        s30.basePredicates = 20;
        s30.rules = 20;
        s30.rulesPerHead = 2;
        s30.conjuncts = 3;
        s30.npcs = 1;
        s30.ticks = 2;
        s30.slots = o.spec.slots;
        s30.seed = o.spec.seed;
        const Workload w30 = generateWorkload(s30);
        const CompiledWorkload c30 = compileWorkload(w30);
        if (c30.error.empty()) {
            ai::BatchedExecutor e30(c30.brain.program, ai::BatchedExecutor::kBatchBlock, o.spec.slots);
            small30Bytes = e30.bytesPerNpc() + wmBytes;
        }
    }

    // ---- report -----------------------------------------------------------------------------------
    const Row* b = findRow(rows, "batched");
    const Row* clips = findRow(rows, "clips");
    const Row* swipl = findRow(rows, "swipl");
    bool wrong = disagreeWithNaive > 0 || goals.mismatches > 0;
    bool failed = !goals.ok || small30Bytes == 0;
    for (const Row& r : rows) {
        if (r.r.mismatches > 0) wrong = true;
        if (!r.r.ok) failed = true;
    }

    if (o.json) {
        nlohmann::ordered_json j;
        j["rules"] = o.spec.rules;
        j["conjuncts"] = o.spec.conjuncts;
        j["npcs"] = npcs;
        j["slots"] = o.spec.slots;
        j["results"] = nlohmann::ordered_json::array();
        for (const Row& r : rows) {
            nlohmann::ordered_json e;
            e["engine"] = r.r.engine;
            if (r.r.ok) {
                e["ns_per_npc_tick"] = r.r.nsPerNpcTick;
                e["cpu_ns_per_npc_tick"] = r.r.cpuNsPerNpcTick;
                if (r.inputNs >= 0) e["input_ns_per_npc_tick"] = r.inputNs;
                if (!r.peer) e["npcs"] = r.npcs;
                e["npc_ticks"] = r.r.npcTicks;
                e["verified_npc_ticks"] = r.r.verifiedNpcTicks;
                e["mismatches"] = r.r.mismatches;
                if (b) e["x_batched"] = r.r.nsPerNpcTick / b->r.nsPerNpcTick;
            } else {
                e["error"] = r.r.error;
            }
            e["method"] = r.r.method;
            j["results"].push_back(e);
        }
        j["ai_state_bytes_per_npc"] = ruleBytes + wmBytes;
        j["ai_state"] = {{"rule_registers_bytes", ruleBytes},
                         {"working_memory_bytes", wmBytes},
                         {"brain30_bytes_per_npc", small30Bytes}};
        nlohmann::ordered_json g;
        g["goal_predicates"] = gs.goalPredicates;
        g["preconditions"] = gs.preconditions;
        g["npcs"] = gs.npcs;
        if (goals.ok) {
            g["ns_per_npc_tick"] = goals.nsPerNpcTick;
            g["cpu_ns_per_npc_tick"] = goals.cpuNsPerNpcTick;
            g["active_behaviors_per_npc"] = goals.activeBehaviorsPerNpc;
            g["verified_npc_ticks"] = goals.verifiedNpcTicks;
            g["mismatches"] = goals.mismatches;
        } else {
            g["error"] = goals.error;
        }
        j["goals"] = g;
        j["base_predicates"] = base;
        j["derived_predicates"] = w.derivedPredicates;
        j["strata"] = w.strata;
        j["seed"] = o.spec.seed;
        j["ticks"] = o.spec.ticks;
        j["instructions"] = program.instrs.size();
        j["shared_prefixes"] = program.sharedPrefixes;
        j["disagree_with_naive"] = disagreeWithNaive;
        if (b) {
            nlohmann::ordered_json tg;
            tg["batched_ns_per_npc_tick_max"] = 100;
            tg["batched_ns_per_npc_tick"] = b->r.nsPerNpcTick;
            if (clips) tg["x_clips"] = clips->r.nsPerNpcTick / b->r.nsPerNpcTick;
            if (swipl) tg["x_swipl"] = swipl->r.nsPerNpcTick / b->r.nsPerNpcTick;
            if (clips) tg["x_clips_cpu"] = clips->r.cpuNsPerNpcTick / b->r.cpuNsPerNpcTick;
            if (swipl) tg["x_swipl_cpu"] = swipl->r.cpuNsPerNpcTick / b->r.cpuNsPerNpcTick;
            tg["min_x_peers"] = 10000;
            tg["brain30_bytes_max"] = 1024;
            j["targets"] = tg;
        }
        j["load_average"] = loadAverage();
        j["correct"] = !wrong;
        std::printf("%s\n", j.dump(2).c_str());
    } else {
        std::printf("kernel: %d rules x %d conjuncts, %d base + %d derived predicates, %d strata, %d slots, "
                    "seed %llu; %d instructions (%d shared prefixes)\n",
                    o.spec.rules, o.spec.conjuncts, base, w.derivedPredicates, w.strata, o.spec.slots,
                    static_cast<unsigned long long>(o.spec.seed), static_cast<int>(program.instrs.size()),
                    program.sharedPrefixes);
        std::printf("\n%-18s %12s %12s %11s %11s %11s %9s %6s  %s\n", "engine", "ns/NPC tick", "(cpu)",
                    "x batched", "clips/this", "swipl/this", "NPC ticks", "wrong", "input ns/NPC tick");
        for (const Row& r : rows) {
            if (!r.r.ok) {
                std::printf("%-18s unavailable: %s\n", r.r.engine.c_str(), r.r.error.c_str());
                continue;
            }
            const double ns = r.r.nsPerNpcTick;
            std::printf("%-18s %12s %12s %11s %11s %11s %9d %6d  %s\n", r.r.engine.c_str(), fmtNs(ns).c_str(),
                        fmtNs(r.r.cpuNsPerNpcTick).c_str(),
                        b ? fmtRatio(ns / b->r.nsPerNpcTick).c_str() : "-",
                        clips ? fmtRatio(clips->r.nsPerNpcTick / ns).c_str() : "-",
                        swipl ? fmtRatio(swipl->r.nsPerNpcTick / ns).c_str() : "-", r.r.npcTicks, r.r.mismatches,
                        r.inputNs >= 0 ? fmtNs(r.inputNs).c_str() : "");
        }
        std::printf("\nnpcs: batched/scalar %d, naive %d; project executors disagreeing with naive: %d NPCs\n", npcs,
                    naiveNpcs, disagreeWithNaive);
        for (const Row& r : rows)
            if (r.r.ok) std::printf("  %-18s %s\n", r.r.engine.c_str(), r.r.method.c_str());
        std::printf("\nAI state per NPC: %zu bytes (rule registers %zu + working memory %zu); 30-predicate brain: %zu "
                    "bytes (target <= 1024)\n",
                    ruleBytes + wmBytes, ruleBytes, wmBytes, small30Bytes);
        if (goals.ok)
            std::printf("goal propagation (%d goals x %d preconditions, %d NPCs): %s per NPC tick (cpu %s), %d active "
                        "behaviors per NPC, %d mismatches\n",
                        gs.goalPredicates, gs.preconditions, gs.npcs, fmtNs(goals.nsPerNpcTick).c_str(),
                        fmtNs(goals.cpuNsPerNpcTick).c_str(),
                        goals.activeBehaviorsPerNpc, goals.mismatches);
        else
            std::printf("goal propagation: unavailable: %s\n", goals.error.c_str());
        std::printf("load average during the run: %.2f (each figure: per tick, the best of several repetitions)\n",
                    loadAverage());
        if (b) {
            std::printf("targets: batched %.1f ns per NPC tick (<= 100)", b->r.nsPerNpcTick);
            if (clips)
                std::printf(", clips %.0fx (cpu %.0fx; >= 10000)", clips->r.nsPerNpcTick / b->r.nsPerNpcTick,
                            clips->r.cpuNsPerNpcTick / b->r.cpuNsPerNpcTick);
            if (swipl)
                std::printf(", swipl %.0fx (cpu %.0fx; >= 10000)", swipl->r.nsPerNpcTick / b->r.nsPerNpcTick,
                            swipl->r.cpuNsPerNpcTick / b->r.cpuNsPerNpcTick);
            std::printf("\n");
        }
    }
    if (wrong) {
        std::fprintf(stderr, "deixis bench kernel: an engine computed a different closure than the reference (see "
                             "mismatches)\n");
        return kBenchCheckFailed;
    }
    if (failed) {
        for (const Row& r : rows)
            if (!r.r.ok) std::fprintf(stderr, "deixis bench kernel: %s: %s\n", r.r.engine.c_str(), r.r.error.c_str());
        if (!goals.ok) std::fprintf(stderr, "deixis bench kernel: %s\n", goals.error.c_str());
        if (small30Bytes == 0) std::fprintf(stderr, "deixis bench kernel: the 30-predicate brain did not compile\n");
        return kBenchCheckFailed;
    }
    return kBenchOk;
}

}  // namespace deixis::bench
