// The kernel benchmark's project engines (batched, scalar, naive): inputs, closure, each NPC tick verified.
#include "kernel_bench.hpp"
#include "timer.hpp"

#include <algorithm>
#include <cstdio>
#include <memory>
#include <span>
#include <tuple>

namespace deixis::bench {

namespace {

constexpr double kMinTimedNs = 0.3e9;  // keep repeating cheap engines until this much was timed
constexpr int kMaxRepetitions = 200;
constexpr double kItemNs = 50e3;        // shortest measured item (see measureProject)

// Runs one project engine: `load(tick)` writes the inputs of every NPC, `run()` computes the closure,
// `derived(npc, p)` reads a result. Verifies every NPC of every tick against the reference, then
// times `repetitions` (or more) passes over all ticks and keeps each tick's best.
// `returned` (workload predicate index -> 1) limits the check to the predicates the engine hands back
// (null: all derived ones).
template <class Load, class Run, class Derived>
Row measureProject(const std::string& engine, const std::string& method, const Workload& w, int npcs,
                   int repetitions, Load&& load, Run&& run, Derived&& derived,
                   std::vector<std::vector<std::uint64_t>>* keep = nullptr, const std::vector<char>* returned = nullptr) {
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
                if (returned && !(*returned)[static_cast<std::size_t>(p)]) continue;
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
            bestLoad.add(t, loadClock.wallNs(), loadClock.cpuNs());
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
    row.inputCpuNs = bestLoad.cpu() / npcTicks;
    row.r.ok = true;
    return row;
}

// ns per NPC tick of `load(tick)` alone, each tick's best of the repetitions.
template <class Load>
double timeInput(const Workload& w, int repetitions, Load&& load) {
    const std::size_t ticks = static_cast<std::size_t>(w.spec.ticks);
    ItemBest best(ticks);
    double spent = 0;
    for (int rep = 0; rep < repetitions || (spent < kMinTimedNs / 3 && rep < kMaxRepetitions); ++rep)
        for (std::size_t t = 0; t < ticks; ++t) {
            const Stopwatch clock;
            load(static_cast<int>(t));
            const double ns = clock.wallNs();
            best.add(t, ns, ns);
            spent += ns;
        }
    return best.wall() / (static_cast<double>(w.spec.npcs) * w.spec.ticks);
}

// The row's input figure: a host that has just sensed one block writes its 64 columns, one call each.
// Sensing leaves them in cache, so the bench copies a block's columns into the host's buffer (untimed)
// before timing the calls: items of (tick, block). Returns {wall, cpu} ns per NPC tick.
std::pair<double, double> hotInput(const KernelOptions& o, const CompiledWorkload& cw,
                                   const SensorColumns& columns, ai::BatchedExecutor& batched) {
    constexpr int kBlock = ai::BatchedExecutor::kBatchBlock;
    const int base = o.spec.basePredicates;
    const int blocks = batched.blocks();
    std::vector<ai::RuleMask> sensed(static_cast<std::size_t>(base * kBlock));
    ItemBest best(static_cast<std::size_t>(o.spec.ticks * blocks));
    double spent = 0;
    for (int rep = 0; rep < o.repetitions || (spent < kMinTimedNs / 3 && rep < kMaxRepetitions); ++rep)
        for (int t = 0; t < o.spec.ticks; ++t)
            for (int b = 0; b < blocks; ++b) {
                std::copy(columns.column(t, b, 0), columns.column(t, b, 0) + sensed.size(), sensed.begin());
                const std::size_t count = static_cast<std::size_t>(std::min(kBlock, o.spec.npcs - b * kBlock));
                const Stopwatch clock;
                for (int p = 0; p < base; ++p)
                    batched.setMasks(cw.reg[static_cast<std::size_t>(p)], b * kBlock,
                                     std::span<const ai::RuleMask>(sensed.data() + static_cast<std::size_t>(p * kBlock), count));
                const double wall = clock.wallNs();
                best.add(static_cast<std::size_t>(t * blocks + b), wall, clock.cpuNs());
                spent += wall;
            }
    const double npcTicks = static_cast<double>(o.spec.npcs) * o.spec.ticks;
    return {best.wall() / npcTicks, best.cpu() / npcTicks};
}

// batched: every NPC in one predicate-major executor that writes back only what the goals read (keep).
// Its inputs go in a column per call (setMasks, the row's input figure); the other two ways a host can
// write them are timed on the same data too.
Row batchedRow(const KernelOptions& o, const Workload& w, const CompiledWorkload& cw, ai::BatchedExecutor& batched,
               const std::vector<int>& keep) {
    const int npcs = o.spec.npcs;
    const int base = o.spec.basePredicates;
    const std::vector<int>& reg = cw.reg;
    const SensorColumns columns = sensorColumns(w);
    constexpr int kBlock = ai::BatchedExecutor::kBatchBlock;
    auto bulk = [&](int t) {  // one call per predicate per block
        for (int b = 0; b < batched.blocks(); ++b) {
            const std::size_t count = static_cast<std::size_t>(std::min(kBlock, npcs - b * kBlock));
            for (int p = 0; p < base; ++p)
                batched.setMasks(reg[static_cast<std::size_t>(p)], b * kBlock, std::span<const ai::RuleMask>(columns.column(t, b, p), count));
        }
    };
    std::vector<char> returned(static_cast<std::size_t>(w.predicateCount()), 0);
    for (int p = 0; p < w.predicateCount(); ++p)
        returned[static_cast<std::size_t>(p)] = std::binary_search(keep.begin(), keep.end(), reg[static_cast<std::size_t>(p)]) ? 1 : 0;
    Row row = measureProject(
        "batched",
        "ai::BatchedExecutor, all NPCs in " + std::to_string(ai::BatchedExecutor::kBatchBlock) +
            "-NPC predicate-major blocks, each closure in an L1 scratch, writing back the " + std::to_string(keep.size()) +
            " predicates the goals read (each verified); input: setMasks, one call per sensor column of a block just sensed",
        w, npcs, o.repetitions, bulk, [&] { batched.run(); },
        [&](int n, int p) { return batched.mask(n, reg[static_cast<std::size_t>(p)]); }, nullptr, &returned);
    // The load above read the columns of a whole tick, 20 MB over the ticks: as often from memory as from
    // the shared cache. Reported, but the row's figure is the API's cost on masks just sensed.
    row.parts.emplace_back("input_cold_ns_per_npc_tick", row.inputNs);
    std::tie(row.inputNs, row.inputCpuNs) = hotInput(o, cw, columns, batched);
    std::vector<std::vector<std::uint8_t>> bytes;  // the same columns as a host with 8-bit masks keeps them
    for (const std::vector<ai::RuleMask>& tick : columns.ticks) bytes.emplace_back(tick.begin(), tick.end());
    if (batched.slots() <= 8)
        row.parts.emplace_back("input_bytes_ns_per_npc_tick", timeInput(w, o.repetitions, [&](int t) {
            const std::vector<std::uint8_t>& tick = bytes[static_cast<std::size_t>(t)];
            for (int b = 0; b < batched.blocks(); ++b) {
                const std::size_t count = static_cast<std::size_t>(std::min(kBlock, npcs - b * kBlock));
                for (int p = 0; p < base; ++p)
                    batched.setMasks(reg[static_cast<std::size_t>(p)], b * kBlock,
                                     std::span<const std::uint8_t>(tick.data() + (columns.column(t, b, p) - columns.ticks[static_cast<std::size_t>(t)].data()), count));
            }
        }));
    const ai::BatchedExecutor::MaskWriter writer = batched.writer();
    row.parts.emplace_back("input_writer_ns_per_npc_tick", timeInput(w, o.repetitions, [&](int t) {
        for (int n = 0; n < npcs; ++n)
            for (int p = 0; p < base; ++p) writer.set(n, reg[static_cast<std::size_t>(p)], w.baseMask(t, n, p));
    }));
    row.parts.emplace_back("input_set_mask_ns_per_npc_tick", timeInput(w, o.repetitions, [&](int t) {
        for (int n = 0; n < npcs; ++n)
            for (int p = 0; p < base; ++p) batched.setMask(n, reg[static_cast<std::size_t>(p)], w.baseMask(t, n, p));
    }));
    return row;
}

// batched_all: the same executor writing back every predicate (as the game's NpcSystem builds it):
// every derived mask of every NPC verified, and the cost of streaming all of them out.
Row batchedAllRow(const KernelOptions& o, const Workload& w, const CompiledWorkload& cw, ai::BatchedExecutor& batched) {
    const SensorColumns columns = sensorColumns(w);
    constexpr int kBlock = ai::BatchedExecutor::kBatchBlock;
    const std::vector<int>& reg = cw.reg;
    return measureProject(
        "batched_all", "ai::BatchedExecutor writing back every predicate's mask; input as batched", w, o.spec.npcs,
        o.repetitions,
        [&](int t) {
            for (int b = 0; b < batched.blocks(); ++b) {
                const std::size_t count = static_cast<std::size_t>(std::min(kBlock, o.spec.npcs - b * kBlock));
                for (int p = 0; p < o.spec.basePredicates; ++p)
                    batched.setMasks(reg[static_cast<std::size_t>(p)], b * kBlock, std::span<const ai::RuleMask>(columns.column(t, b, p), count));
            }
        },
        [&] { batched.run(); }, [&](int n, int p) { return batched.mask(n, reg[static_cast<std::size_t>(p)]); });
}

// scalar: one NPC at a time over its own register file (the host owns the state, as the API allows).
Row scalarRow(const KernelOptions& o, const Workload& w, const CompiledWorkload& cw) {
    const ai::Program& program = cw.brain.program;
    const std::vector<int>& reg = cw.reg;
    const int npcs = o.spec.npcs;
    const std::size_t regs = static_cast<std::size_t>(program.numRegisters);
    std::vector<ai::RuleMask> files(regs * static_cast<std::size_t>(npcs), 0);
    const ai::RuleMask slotMask = w.slotMask();
    return measureProject(
        "scalar", "ai::ScalarExecutor::run per NPC over its own register file (64-bit words)", w, npcs, o.repetitions,
        [&](int t) {
            for (int n = 0; n < npcs; ++n) {
                ai::RuleMask* f = &files[static_cast<std::size_t>(n) * regs];
                for (int p = 0; p < o.spec.basePredicates; ++p) f[reg[static_cast<std::size_t>(p)]] = w.baseMask(t, n, p);
            }
        },
        [&] {
            for (int n = 0; n < npcs; ++n) ai::ScalarExecutor::run(program, &files[static_cast<std::size_t>(n) * regs]);
        },
        [&](int n, int p) {
            return files[static_cast<std::size_t>(n) * regs + static_cast<std::size_t>(reg[static_cast<std::size_t>(p)])] & slotMask;
        });
}

// naive: one object at a time, on fewer NPCs; its answers (last tick) are compared with batched's.
Row naiveRow(const KernelOptions& o, const Workload& w, const CompiledWorkload& cw, const ai::BatchedExecutor& batched,
             int& disagree) {
    const std::vector<int>& reg = cw.reg;
    const int naiveNpcs = std::min(o.naiveNpcs, o.spec.npcs);
    std::vector<std::vector<std::uint64_t>> answers(static_cast<std::size_t>(naiveNpcs * o.spec.ticks));
    std::vector<std::unique_ptr<ai::NaiveExecutor>> naive;
    for (int n = 0; n < naiveNpcs; ++n) naive.push_back(std::make_unique<ai::NaiveExecutor>(cw.brain.program, o.spec.slots));
    Row row = measureProject(
        "naive", "ai::NaiveExecutor, a bool per (predicate, slot), rules to fixpoint per stratum", w, naiveNpcs,
        std::min(o.repetitions, 3),
        [&](int t) {
            for (int n = 0; n < naiveNpcs; ++n)
                for (int p = 0; p < o.spec.basePredicates; ++p)
                    naive[static_cast<std::size_t>(n)]->setMask(reg[static_cast<std::size_t>(p)], w.baseMask(t, n, p));
        },
        [&] {
            for (auto& e : naive) e->run();
        },
        [&](int n, int p) { return naive[static_cast<std::size_t>(n)]->mask(reg[static_cast<std::size_t>(p)]); }, &answers);
    disagree = 0;
    const int t = o.spec.ticks - 1;
    for (int n = 0; n < naiveNpcs; ++n) {
        const auto& want = answers[static_cast<std::size_t>(t * naiveNpcs + n)];
        for (int p = o.spec.basePredicates; p < w.predicateCount(); ++p)
            if (batched.mask(n, reg[static_cast<std::size_t>(p)]) != want[static_cast<std::size_t>(p - o.spec.basePredicates)]) {
                ++disagree;
                break;
            }
    }
    return row;
}

}  // namespace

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

SensorColumns sensorColumns(const Workload& w) {
    constexpr int kBlock = ai::BatchedExecutor::kBatchBlock;
    const int blocks = (w.spec.npcs + kBlock - 1) / kBlock;
    SensorColumns out;
    out.basePredicates = w.spec.basePredicates;
    out.ticks.resize(static_cast<std::size_t>(w.spec.ticks));
    for (int t = 0; t < w.spec.ticks; ++t) {
        out.ticks[static_cast<std::size_t>(t)].assign(static_cast<std::size_t>(blocks * w.spec.basePredicates * kBlock), 0);
        for (int n = 0; n < w.spec.npcs; ++n)
            for (int p = 0; p < w.spec.basePredicates; ++p)
                const_cast<ai::RuleMask*>(out.column(t, n / kBlock, p))[n % kBlock] = w.baseMask(t, n, p);
    }
    return out;
}

std::vector<Row> runProjectEngines(const KernelOptions& o, const Workload& w, const CompiledWorkload& cw,
                                   const std::vector<int>& keep, int& disagreeWithNaive) {
    auto progress = [&](const char* what) {
        if (!o.json) std::fprintf(stderr, "kernel: %s\n", what);
    };
    std::vector<Row> rows;
    progress("batched");
    ai::BatchedExecutor kept(cw.brain.program, o.spec.npcs, o.spec.slots, keep);
    rows.push_back(batchedRow(o, w, cw, kept, keep));
    progress("batched_all");
    ai::BatchedExecutor batched(cw.brain.program, o.spec.npcs, o.spec.slots);
    rows.push_back(batchedAllRow(o, w, cw, batched));
    progress("scalar");
    rows.push_back(scalarRow(o, w, cw));
    progress("naive");
    rows.push_back(naiveRow(o, w, cw, batched, disagreeWithNaive));
    return rows;
}

}  // namespace deixis::bench
