// The kernel benchmark's pieces: options, result rows, the compiled workload, and the steps runKernelBench calls.
#pragma once

#include "goal_case.hpp"
#include "peers.hpp"
#include "workload.hpp"

#include <deixis/ai/rules.hpp>

#include <cstddef>
#include <string>
#include <vector>

namespace deixis::bench {

struct KernelOptions {
    WorkloadSpec spec;
    int peerNpcTicks = 20;   // NPC ticks the slow peers run per repetition
    int naiveNpcs = 500;     // NPCs the naive evaluator runs (it is ~1000x slower than batched)
    int repetitions = 5;     // timed repetitions after one warm-up; the best is kept
    bool json = false;
    bool quick = false;
    bool peers = true;
};

/// One row of the report. Project engines fill inputNs (writing the sensory masks through the API);
/// ns is the closure alone, inputs already in place, which is what the kernel targets are about.
struct Row {
    PeerResult r;
    int npcs = 0;            // NPCs the engine ran on
    double inputNs = -1;     // per NPC tick, -1 when not measured separately
    double inputCpuNs = -1;  // the same on the thread's CPU clock
    bool peer = false;
    /// Further figures of the row, per NPC tick, in report order (e.g. the other input paths, the parts of
    /// the end-to-end path): name, wall ns.
    std::vector<std::pair<std::string, double>> parts;
};

/// The workload compiled by the project compiler, and the map from workload predicates to brain registers.
struct CompiledWorkload {
    ai::CompiledBrain brain;
    std::vector<int> reg;  // workload predicate -> predicate index in brain.spec
    std::string error;
};
CompiledWorkload compileWorkload(const Workload& w);

/// The sensor data a host hands the engine each tick, as a sensing pass that fills one executor block's
/// columns at a time would leave it: per tick, per block of kBatchBlock NPCs, per base predicate, the
/// block's kBatchBlock masks (zero past the last NPC).
struct SensorColumns {
    std::vector<std::vector<ai::RuleMask>> ticks;  // [tick][(block * basePredicates + p) * kBatchBlock + k]
    int basePredicates = 0;
    /// Predicate p's masks of block b at tick t.
    const ai::RuleMask* column(int t, int b, int p) const {
        return ticks[static_cast<std::size_t>(t)].data() +
               (static_cast<std::size_t>(b) * static_cast<std::size_t>(basePredicates) + static_cast<std::size_t>(p)) *
                   ai::BatchedExecutor::kBatchBlock;
    }
};
SensorColumns sensorColumns(const Workload& w);

/// batched (writing back only `keep`, the derived predicates the goals read; with its three input paths),
/// batched_all (writing back every predicate), scalar and naive, each verified against the reference: every
/// predicate an engine returns, every NPC tick. disagreeWithNaive: NPCs whose closure (batched_all's)
/// differs from naive's (last tick).
std::vector<Row> runProjectEngines(const KernelOptions& o, const Workload& w, const CompiledWorkload& cw,
                                   const std::vector<int>& keep, int& disagreeWithNaive);

/// The floor: the closure's lane operations on data that stays in L1 (kernel_floor.cpp says how).
Row runFloor(const KernelOptions& o, const CompiledWorkload& cw);

/// Every predicate a goal network reads (goals, their preconditions, assertions' conditions), ascending.
std::vector<int> goalReads(const ai::GoalNetworkSpec& spec);

/// The end-to-end network: the goal case's shape over the workload's predicates (sensors = base predicates,
/// goal i = a derived predicate spread over the strata). Workload indices (for references and peers).
ai::GoalNetworkSpec endToEndNetwork(const Workload& w, const GoalCaseSpec& shape);

/// The library's whole path per tick: sensors through setMasks, run(), evaluateBatch on the executor's
/// lanes, every behavior's slot. Checked against referenceClosure + referenceChoices on every NPC tick.
Row runEndToEnd(const KernelOptions& o, const Workload& w, const CompiledWorkload& cw, const GoalCaseSpec& shape);

/// Everything the report prints.
struct KernelReport {
    const KernelOptions* options = nullptr;
    const Workload* workload = nullptr;
    const ai::Program* program = nullptr;
    std::vector<Row> rows;
    int disagreeWithNaive = 0;
    GoalCaseSpec goalSpec;
    GoalCaseResult goals;
    std::size_t ruleBytes = 0, wmBytes = 0, small30Bytes = 0;
    std::size_t scratchBytes = 0;  // the executor's per-thread scratch (kept in L1)
    int keptPredicates = 0;        // predicates batched writes back (what the goals read)
    double loadAverage = -1;
};

/// One goal of the issues (a bar on a measured value), as `bench frame` reports them. Times are the
/// thread's CPU time (the machine is shared; wall-clock figures are reported beside them).
struct Target {
    std::string name;   // JSON key
    std::string text;   // one line for the table
    double value = 0;
    double bar = 0;
    bool atMost = true;  // value <= bar, or value >= bar
    bool met = false;
};
std::vector<Target> kernelTargets(const KernelReport& r);

/// The SSE/AVX/FMA flags of /proc/cpuinfo (empty where there is none), for the report.
std::string cpuVectorExtensions();

/// Whether any engine was wrong (exit 1) or failed to run (exit 1, after printing what).
bool anyWrong(const KernelReport& r);
bool anyFailed(const KernelReport& r);

void printJson(const KernelReport& r);
void printTable(const KernelReport& r);

}  // namespace deixis::bench
