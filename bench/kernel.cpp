// `deixis-bench kernel`: every engine on one workload in one run, checked, in ns per NPC tick (steps: kernel_*.cpp).
#include "cli/cli_parse.hpp"
#include "bench.hpp"
#include "kernel_bench.hpp"

#include <deixis/ai/working_memory.hpp>

#include <CLI/CLI.hpp>

#include <cstdio>
#include <optional>
#include <string>

namespace deixis::bench {

namespace {

// Bytes of working memory per NPC as WorkingMemoryPool stores it (structure of arrays): per slot a
// handle, a last-use tick, interest and valence; per NPC the occupied, pinned and changed masks.
std::size_t workingMemoryBytesPerNpc(int slots) {
    return static_cast<std::size_t>(slots) * (sizeof(ai::Handle) + sizeof(ai::Tick) + 2 * sizeof(float)) +
           3 * sizeof(ai::SlotMask);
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

// The command line; an exit code when the run must stop here (help, usage error).
std::optional<int> parseOptions(int argc, char** argv, KernelOptions& o) {
    CLI::App app{"deixis-bench kernel: role-passing rule executors vs a naive evaluator, CLIPS 6.30 and "
                 "SWI-Prolog on one random workload, goals and the whole action-selection path, in ns per NPC tick",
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
    if (const std::optional<int> rc = app::parseCommandLine(app, argc, argv, "bench kernel")) return rc;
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
    return std::nullopt;
}

Row peerRow(PeerResult r) {
    Row row;
    row.r = std::move(r);
    row.peer = true;
    return row;
}

// CLIPS (full, incremental, end to end) and SWI-Prolog (forward chaining, tabled).
void runPeers(const KernelOptions& o, const Workload& w, const GoalCaseSpec& shape, std::vector<Row>& rows) {
    auto progress = [&](const char* what) {
        if (!o.json) std::fprintf(stderr, "kernel: %s\n", what);
    };
    progress("clips (reset + assert + run)");
    rows.push_back(peerRow(runClipsFull(w, o.peerNpcTicks, o.repetitions)));
    progress("clips_incremental");
    rows.push_back(peerRow(runClipsIncremental(w, o.peerNpcTicks, o.repetitions)));
    progress("clips_end_to_end (rules + goal facts)");
    const std::vector<ai::Tick> recency = randomRecency(o.spec.npcs, o.spec.slots, o.spec.seed);
    rows.push_back(peerRow(runClipsEndToEnd(w, endToEndNetwork(w, shape), recency, o.peerNpcTicks, o.repetitions)));
    progress("swipl (forward chaining)");
    rows.push_back(peerRow(runSwipl(w, o.peerNpcTicks, o.repetitions, false)));
    progress("swipl_tabled");
    rows.push_back(peerRow(runSwipl(w, o.peerNpcTicks, o.repetitions, true)));
}

// AI state of a small brain (30 predicates: 20 sensors, 20 rules over 10 heads) with working memory.
std::size_t small30BytesPerNpc(const KernelOptions& o, std::size_t wmBytes) {
    WorkloadSpec s30;
    s30.basePredicates = 20;
    s30.rules = 20;
    s30.rulesPerHead = 2;
    s30.conjuncts = 3;
    s30.npcs = 1;
    s30.ticks = 2;
    s30.slots = o.spec.slots;
    s30.seed = o.spec.seed;
    const CompiledWorkload c30 = compileWorkload(generateWorkload(s30));
    if (!c30.error.empty()) return 0;
    const ai::BatchedExecutor e30(c30.brain.program, ai::BatchedExecutor::kBatchBlock, o.spec.slots);
    return e30.bytesPerNpc() + wmBytes;
}

}  // namespace

int runKernelBench(int argc, char** argv) {
    KernelOptions o;
    if (const std::optional<int> rc = parseOptions(argc, argv, o)) return *rc;
    auto progress = [&](const char* what) {
        if (!o.json) std::fprintf(stderr, "kernel: %s\n", what);
    };
    progress("generating the workload");
    const Workload w = generateWorkload(o.spec);
    const CompiledWorkload cw = compileWorkload(w);
    if (!cw.error.empty()) {
        std::fprintf(stderr, "deixis bench kernel: %s\n", cw.error.c_str());
        return kBenchCheckFailed;
    }
    KernelReport report;
    report.options = &o;
    report.workload = &w;
    report.program = &cw.brain.program;
    report.goalSpec.npcs = o.spec.npcs;
    report.goalSpec.slots = o.spec.slots;
    report.goalSpec.seed = o.spec.seed;
    report.goalSpec.repetitions = o.repetitions;
    // What the goals read: the only derived predicates batched (and end_to_end) write back to memory.
    const std::vector<int> keep =
        goalReads(remapNetwork(endToEndNetwork(w, report.goalSpec), cw.reg, static_cast<int>(cw.brain.spec.predicates.size())));
    progress("floor (the same lane operations in L1)");
    report.rows.push_back(runFloor(o, cw));
    std::vector<Row> project = runProjectEngines(o, w, cw, keep, report.disagreeWithNaive);
    report.rows.insert(report.rows.end(), project.begin(), project.end());
    report.keptPredicates = static_cast<int>(keep.size());
    report.scratchBytes = ai::BatchedExecutor(cw.brain.program, 1, o.spec.slots, keep).scratchBytes();
    progress("end to end (sensors, closure, goals, slots)");
    report.rows.push_back(runEndToEnd(o, w, cw, report.goalSpec));
    if (o.peers) runPeers(o, w, report.goalSpec, report.rows);
    progress("goal propagation");
    report.goals = runGoalCase(report.goalSpec);
    report.ruleBytes = ai::BatchedExecutor(cw.brain.program, 1, o.spec.slots).bytesPerNpc();
    report.wmBytes = workingMemoryBytesPerNpc(o.spec.slots);
    report.small30Bytes = small30BytesPerNpc(o, report.wmBytes);
    report.loadAverage = loadAverage();

    if (o.json)
        printJson(report);
    else
        printTable(report);
    if (anyWrong(report)) {
        std::fprintf(stderr, "deixis bench kernel: an engine computed a different answer than the reference (see "
                             "mismatches)\n");
        return kBenchCheckFailed;
    }
    if (anyFailed(report)) {
        for (const Row& r : report.rows)
            if (!r.r.ok) std::fprintf(stderr, "deixis bench kernel: %s: %s\n", r.r.engine.c_str(), r.r.error.c_str());
        if (!report.goals.ok) std::fprintf(stderr, "deixis bench kernel: %s\n", report.goals.error.c_str());
        if (report.small30Bytes == 0) std::fprintf(stderr, "deixis bench kernel: the 30-predicate brain did not compile\n");
        return kBenchCheckFailed;
    }
    return kBenchOk;
}

}  // namespace deixis::bench
