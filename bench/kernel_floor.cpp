// The kernel benchmark's floor row: the closure's lane operations with no memory traffic (ai::detail::runRuleFloor).
#include "kernel_bench.hpp"
#include "timer.hpp"

#include <algorithm>
#include <string>
#include <utility>

namespace deixis::bench {

namespace {
constexpr int kPassesPerItem = 8;  // ~0.1 ms per timed item: long beside a clock read, short beside a time slice
constexpr double kMinTimedNs = 0.3e9;

// How it stays honest: runRuleFloor runs the brain's own instruction list through BatchedExecutor's own
// kernels (picked at run time, called through pointers), over a full 512-lane block, so every (operand,
// lane) operation run() does on a block happens here too; only the register numbers are folded into a
// 4 KB window, so every load and store hits L1. Its checksum of the window is printed, so the compiler
// must do every pass. Per NPC tick = one pass / 512.
// Best of each item over the repetitions, ns per NPC tick {wall, cpu}; checksum accumulated.
std::pair<double, double> floorShape(const KernelOptions& o, const CompiledWorkload& cw, bool wholeBlocks, std::uint64_t& checksum) {
    checksum ^= ai::detail::runRuleFloor(cw.brain.program, o.spec.slots, 1, wholeBlocks);  // warm-up
    constexpr int kItems = 16;
    ItemBest best(kItems);
    double spent = 0;
    for (int rep = 0; rep < o.repetitions || (spent < kMinTimedNs && rep < 200); ++rep)
        for (int k = 0; k < kItems; ++k) {
            const Stopwatch sw;
            checksum ^= ai::detail::runRuleFloor(cw.brain.program, o.spec.slots, kPassesPerItem, wholeBlocks);
            const double wall = sw.wallNs();
            best.add(static_cast<std::size_t>(k), wall, sw.cpuNs());
            spent += wall;
        }
    const double npcTicks = static_cast<double>(kItems) * kPassesPerItem * ai::BatchedExecutor::kBatchBlock;
    return {best.wall() / npcTicks, best.cpu() / npcTicks};
}

}  // namespace

// The floor is the faster of its two shapes (whole 512-lane blocks per call, or run()'s sub-blocks), so
// neither the executor's loop nor the floor's can make the ratio look better than it is.
Row runFloor(const KernelOptions& o, const CompiledWorkload& cw) {
    Row row;
    row.r.engine = "floor";
    row.r.method = "ai::detail::runRuleFloor: the same " + std::to_string(cw.brain.program.instrs.size()) +
                   " instructions through the same kernels for 512-NPC blocks, every register folded into a 4 KB "
                   "window that stays in L1 (same lane operations, no memory traffic); the faster of whole-block "
                   "and sub-block calls; checksum printed";
    row.npcs = ai::BatchedExecutor::kBatchBlock;
    std::uint64_t checksum = 0;
    const auto [blockWall, blockCpu] = floorShape(o, cw, true, checksum);
    const auto [subWall, subCpu] = floorShape(o, cw, false, checksum);
    row.r.npcTicks = 16 * kPassesPerItem * ai::BatchedExecutor::kBatchBlock;
    row.r.nsPerNpcTick = std::min(blockWall, subWall);
    row.r.cpuNsPerNpcTick = std::min(blockCpu, subCpu);
    row.parts = {{"whole_block_cpu_ns_per_npc_tick", blockCpu}, {"sub_block_cpu_ns_per_npc_tick", subCpu},
                 {"checksum_low32", static_cast<double>(checksum & 0xffffffffu)}};
    row.r.ok = true;
    return row;
}

}  // namespace deixis::bench
