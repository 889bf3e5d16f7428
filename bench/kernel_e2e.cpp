// The kernel benchmark's end-to-end row: sensors in, closure, goals, each behavior's slot, for the library.
#include "kernel_bench.hpp"
#include "timer.hpp"

#include <algorithm>
#include <numeric>
#include <span>

namespace deixis::bench {

ai::GoalNetworkSpec endToEndNetwork(const Workload& w, const GoalCaseSpec& shape) {
    GoalCaseSpec s = shape;
    s.basePredicates = w.spec.basePredicates;
    s.goalPredicates = std::min(shape.goalPredicates, w.derivedPredicates);
    s.preconditions = std::min(shape.preconditions, s.basePredicates);
    s.slots = w.spec.slots;
    // Goal i is derived predicate i * derived / goals: spread over the strata, each one distinct.
    std::vector<int> map(static_cast<std::size_t>(s.basePredicates + s.goalPredicates));
    std::iota(map.begin(), map.begin() + s.basePredicates, 0);
    for (int g = 0; g < s.goalPredicates; ++g)
        map[static_cast<std::size_t>(s.basePredicates + g)] = w.spec.basePredicates + g * w.derivedPredicates / s.goalPredicates;
    return remapNetwork(goalCaseNetwork(s), map, w.predicateCount());
}

std::vector<int> goalReads(const ai::GoalNetworkSpec& spec) {
    std::vector<int> out;
    for (const ai::GoalPredicateSpec& g : spec.goals) {
        out.push_back(g.predicate);
        for (const ai::Precondition& c : g.preconditions) out.push_back(c.predicate);
    }
    for (const ai::GoalAssertionSpec& a : spec.assertions) {
        out.push_back(a.predicate);
        if (a.whenPredicate >= 0) out.push_back(a.whenPredicate);
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
}

namespace {

// The path a host runs every tick, in the game's order (NpcSystem: a sense phase, then a think phase):
// the host senses each executor block (kBatchBlock NPCs; untimed: sensing is not the library's) and
// writes its sensor columns; then per block, as a thread's part of the NPCs would, its closure and its
// goals, read in place from its lanes while they are in cache. Each step is timed, and the whole.
struct Path {
    static constexpr int kBlock = ai::BatchedExecutor::kBatchBlock;
    const Workload& w;
    const std::vector<int>& reg;
    ai::BatchedExecutor exec;
    const ai::GoalNetwork& net;
    SensorColumns columns = sensorColumns(w);
    std::vector<ai::Tick> lastUsed;
    // The compact output (GoalBatch::active): each NPC's active choices, a few of its behaviors; room for
    // all of them, of which each tick writes only the active ones. The act phase reads these.
    std::vector<ai::ActiveChoice> active;
    std::vector<int> activeEnd;
    ai::GoalScratch scratch = net.makeScratch();
    std::vector<int> allPredicates;       // beyond 8 slots: what copyMasks copies for the goals
    std::vector<ai::RuleMask> rows;

    // The executor writes back what the goals read (keep), nothing else of the closure.
    Path(const Workload& work, const CompiledWorkload& cw, const ai::GoalNetwork& network, const std::vector<int>& keep)
        : w(work), reg(cw.reg), exec(cw.brain.program, work.spec.npcs, work.spec.slots, keep), net(network),
          lastUsed(randomRecency(work.spec.npcs, work.spec.slots, work.spec.seed)),
          active(static_cast<std::size_t>(work.spec.npcs) * static_cast<std::size_t>(network.behaviorCount()) + 1000),
          activeEnd(static_cast<std::size_t>(work.spec.npcs)) {
        if (exec.laneBytes() != 1) {
            allPredicates.resize(static_cast<std::size_t>(cw.brain.program.numPredicates));
            std::iota(allPredicates.begin(), allPredicates.end(), 0);
            rows.resize(allPredicates.size() * static_cast<std::size_t>(work.spec.npcs));
        }
    }
    int first(int block) const { return block * kBlock; }
    int count(int block) const { return std::min(kBlock, w.spec.npcs - first(block)); }
    std::vector<ai::RuleMask> sensed = std::vector<ai::RuleMask>(static_cast<std::size_t>(w.spec.basePredicates * kBlock));
    // Up to 8 slots a sensor's mask is one byte, and a host senses into 8-bit columns (the executor's own
    // lane width: setMasks then copies bytes, with no narrowing); more slots take 64-bit masks.
    bool bytes = exec.laneBytes() == 1;
    std::vector<std::uint8_t> sensedBytes = std::vector<std::uint8_t>(sensed.size());
    // What the host's sensing of one block leaves in its buffer (untimed: sensing is not the library's).
    void sense(int t, int block) {
        const ai::RuleMask* from = columns.column(t, block, 0);
        if (bytes)
            std::transform(from, from + sensed.size(), sensedBytes.begin(), [](ai::RuleMask m) { return static_cast<std::uint8_t>(m); });
        else
            std::copy(from, from + sensed.size(), sensed.begin());
    }
    void input(int block) {
        const std::size_t n = static_cast<std::size_t>(count(block));
        for (int p = 0; p < w.spec.basePredicates; ++p) {
            const std::size_t at = static_cast<std::size_t>(p * kBlock);
            if (bytes)
                exec.setMasks(reg[static_cast<std::size_t>(p)], first(block), std::span<const std::uint8_t>(sensedBytes.data() + at, n));
            else
                exec.setMasks(reg[static_cast<std::size_t>(p)], first(block), std::span<const ai::RuleMask>(sensed.data() + at, n));
        }
    }
    void closure(int block) { exec.run(first(block), first(block) + count(block)); }
    void goals(int block) {
        const std::size_t behaviors = static_cast<std::size_t>(net.behaviorCount());
        const std::size_t slots = static_cast<std::size_t>(w.spec.slots);
        const std::size_t at = static_cast<std::size_t>(first(block));
        ai::GoalBatch batch;
        batch.npcs = count(block);
        if (exec.laneBytes() == 1) {
            batch.byteMasks = exec.byteLanes(block);
            batch.byteMaskStride = kBlock;
        } else {
            exec.copyMasks(allPredicates, rows.data(), allPredicates.size(), first(block), first(block) + count(block));
            batch.masks = rows.data() + at * allPredicates.size();
            batch.maskStride = allPredicates.size();
        }
        batch.lastUsed = lastUsed.data() + at * slots;
        batch.active = active.data() + at * behaviors;  // each block's list from its first NPC's room
        batch.activeEnd = activeEnd.data() + at;
        net.evaluateBatch(batch, scratch);
    }
};

// Every NPC of tick t against the reference closure and the reference goal semantics.
void verifyTick(const Path& path, const ai::GoalNetworkSpec& reference, int t, Row& row, long& active) {
    std::vector<std::uint64_t> closure;
    std::vector<ai::BehaviorChoice> want;
    const std::size_t behaviors = static_cast<std::size_t>(reference.behaviorCount);
    std::vector<ai::BehaviorChoice> got(behaviors);
    for (int n = 0; n < path.w.spec.npcs; ++n) {
        referenceClosure(path.w, t, n, closure);
        referenceChoices(reference, closure.data(), &path.lastUsed[static_cast<std::size_t>(n) * static_cast<std::size_t>(path.w.spec.slots)], want);
        // The NPC's list, back to one choice per behavior: ascending behaviors, each active, in range.
        const int block = n / Path::kBlock;
        const std::size_t base = static_cast<std::size_t>(block * Path::kBlock);
        const int from = n % Path::kBlock == 0 ? 0 : path.activeEnd[static_cast<std::size_t>(n) - 1];
        const int to = path.activeEnd[static_cast<std::size_t>(n)];
        std::fill(got.begin(), got.end(), ai::BehaviorChoice{});
        bool same = from <= to && static_cast<std::size_t>(to) <= static_cast<std::size_t>(path.count(block)) * behaviors;
        int previous = -1;
        for (int i = from; same && i < to; ++i) {
            const ai::ActiveChoice& a = path.active[base * behaviors + static_cast<std::size_t>(i)];
            same = a.behavior > previous && static_cast<std::size_t>(a.behavior) < behaviors && a.choice.active();
            if (same) got[static_cast<std::size_t>(a.behavior)] = a.choice;
            previous = a.behavior;
        }
        for (std::size_t b = 0; b < behaviors; ++b) {
            if (got[b].slot != want[b].slot || got[b].strength != want[b].strength) same = false;
            active += got[b].active();
        }
        ++row.r.verifiedNpcTicks;
        if (!same) ++row.r.mismatches;
    }
}

}  // namespace

Row runEndToEnd(const KernelOptions& o, const Workload& w, const CompiledWorkload& cw, const GoalCaseSpec& shape) {
    Row row;
    row.r.engine = "end_to_end";
    row.npcs = o.spec.npcs;
    const ai::GoalNetworkSpec reference = endToEndNetwork(w, shape);
    const ai::GoalNetworkSpec remapped = remapNetwork(reference, cw.reg, static_cast<int>(cw.brain.spec.predicates.size()));
    const ai::GoalNetworkBuild built = ai::GoalNetwork::build(remapped);
    if (!built.network) {
        row.r.error = "end to end: GoalNetwork::build failed" +
                      (built.diagnostics.empty() ? std::string() : ": " + ai::format(built.diagnostics.front()));
        return row;
    }
    Path path(w, cw, *built.network, goalReads(remapped));
    row.r.method = std::string("sense phase: setMasks (a call per sensor column, ") +
                   (path.exec.laneBytes() == 1 ? "8-bit masks up to 8 slots" : "64-bit masks") +
                   ") of each 512-NPC block just sensed; think phase, "
                   "per block: BatchedExecutor::run (writing back only the predicates the goals read) + "
                   "GoalNetwork::evaluateBatch on the block's lanes (byteLanes), " + std::to_string(reference.goals.size()) +
                   " goals x " + std::to_string(shape.preconditions) + " preconditions on derived predicates, every "
                   "active behavior's slot (GoalBatch::active: the active choices, NPC by NPC)";
    const int blocks = path.exec.blocks();
    long active = 0;
    for (int t = 0; t < w.spec.ticks; ++t) {  // warm-up pass, checked
        for (int b = 0; b < blocks; ++b) {
            path.sense(t, b);
            path.input(b);
        }
        for (int b = 0; b < blocks; ++b) {
            path.closure(b);
            path.goals(b);
        }
        verifyTick(path, reference, t, row, active);
    }
    // Items of (tick, block), for the sense phase and for the think phase: short enough (a fraction of a
    // millisecond) that most get one undisturbed run. The whole is the sum of the two phases. The think
    // phase's parts are timed in other repetitions than the whole, so the whole does not pay for its
    // parts' clock reads (the thread CPU clock is a system call in a VM: about 8 ns per NPC tick here).
    const std::size_t items = static_cast<std::size_t>(w.spec.ticks * blocks);
    ItemBest input(items), think(items), closure(items), goals(items);
    double spent = 0;
    for (int rep = 0; rep < std::max(2, o.repetitions) || (spent < 0.3e9 && rep < 200); ++rep)
        for (int t = 0; t < w.spec.ticks; ++t) {
            for (int b = 0; b < blocks; ++b) {
                path.sense(t, b);
                const Stopwatch in;
                path.input(b);
                input.add(static_cast<std::size_t>(t * blocks + b), in.wallNs(), in.cpuNs());
            }
            for (int b = 0; b < blocks; ++b) {
                const std::size_t item = static_cast<std::size_t>(t * blocks + b);
                const Stopwatch both;
                if (rep % 2 == 0) {
                    path.closure(b);
                    path.goals(b);
                    const double wall = both.wallNs();
                    think.add(item, wall, both.cpuNs());
                    spent += wall;
                } else {
                    Stopwatch part;
                    path.closure(b);
                    closure.add(item, part.wallNs(), part.cpuNs());
                    part = Stopwatch();
                    path.goals(b);
                    goals.add(item, part.wallNs(), part.cpuNs());
                    spent += both.wallNs();
                }
            }
        }
    verifyTick(path, reference, w.spec.ticks - 1, row, active);  // and the state after the timed runs
    const double npcTicks = static_cast<double>(o.spec.npcs) * w.spec.ticks;
    row.r.npcTicks = o.spec.npcs * w.spec.ticks;
    row.r.nsPerNpcTick = (input.wall() + think.wall()) / npcTicks;
    row.r.cpuNsPerNpcTick = (input.cpu() + think.cpu()) / npcTicks;
    row.inputNs = input.wall() / npcTicks;
    row.inputCpuNs = input.cpu() / npcTicks;
    row.parts = {{"closure_ns_per_npc_tick", closure.wall() / npcTicks},
                 {"closure_cpu_ns_per_npc_tick", closure.cpu() / npcTicks},
                 {"goals_ns_per_npc_tick", goals.wall() / npcTicks},
                 {"goals_cpu_ns_per_npc_tick", goals.cpu() / npcTicks},
                 {"active_behaviors_per_npc", static_cast<double>(active) / row.r.verifiedNpcTicks}};
    row.r.ok = true;
    return row;
}

}  // namespace deixis::bench
