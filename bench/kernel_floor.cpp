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
// pass(passes) runs one shape and returns its checksum.
template <class Pass>
std::pair<double, double> floorShape(const KernelOptions& o, Pass&& pass, std::uint64_t& checksum) {
    checksum ^= pass(1);  // warm-up
    constexpr int kItems = 16;
    ItemBest best(kItems);
    double spent = 0;
    for (int rep = 0; rep < o.repetitions || (spent < kMinTimedNs && rep < 200); ++rep)
        for (int k = 0; k < kItems; ++k) {
            const Stopwatch sw;
            checksum ^= pass(kPassesPerItem);
            const double wall = sw.wallNs();
            best.add(static_cast<std::size_t>(k), wall, sw.cpuNs());
            spent += wall;
        }
    const double npcTicks = static_cast<double>(kItems) * kPassesPerItem * ai::BatchedExecutor::kBatchBlock;
    return {best.wall() / npcTicks, best.cpu() / npcTicks};
}

}  // namespace

// The floor is the fastest of its shapes (whole 512-lane blocks per kernel call, run()'s sub-blocks, and
// where the CPU runs it the compiled machine code over 64-byte columns, as run() then does), so neither
// the executor's loop nor the floor's can make the ratio look better than it is.
Row runFloor(const KernelOptions& o, const CompiledWorkload& cw) {
    Row row;
    row.r.engine = "floor";
    row.r.method = "ai::detail::runRuleFloor: the same " + std::to_string(cw.brain.program.instrs.size()) +
                   " instructions through the same kernels for 512-NPC blocks, every register folded into a 4 KB "
                   "window that stays in L1 (same lane operations, no memory traffic); the fastest of whole-block "
                   "and sub-block kernel calls and, where the CPU runs it, the same instructions compiled to "
                   "machine code over 64-byte columns; checksum printed";
    row.npcs = ai::BatchedExecutor::kBatchBlock;
    std::uint64_t checksum = 0;
    const ai::Program& program = cw.brain.program;
    const int slots = o.spec.slots;
    const auto [blockWall, blockCpu] = floorShape(o, [&](int passes) { return ai::detail::runRuleFloor(program, slots, passes, true); }, checksum);
    const auto [subWall, subCpu] = floorShape(o, [&](int passes) { return ai::detail::runRuleFloor(program, slots, passes, false); }, checksum);
    row.r.npcTicks = 16 * kPassesPerItem * ai::BatchedExecutor::kBatchBlock;
    row.r.nsPerNpcTick = std::min(blockWall, subWall);
    row.r.cpuNsPerNpcTick = std::min(blockCpu, subCpu);
    row.parts = {{"whole_block_cpu_ns_per_npc_tick", blockCpu}, {"sub_block_cpu_ns_per_npc_tick", subCpu}};
    if (ai::detail::RuleFloorColumns code(program, slots); code.ok()) {
        const auto [codeWall, codeCpu] = floorShape(o, [&](int passes) { return code.run(passes); }, checksum);
        row.r.nsPerNpcTick = std::min(row.r.nsPerNpcTick, codeWall);
        row.r.cpuNsPerNpcTick = std::min(row.r.cpuNsPerNpcTick, codeCpu);
        row.parts.emplace_back("column_code_cpu_ns_per_npc_tick", codeCpu);
    }
    row.parts.emplace_back("checksum_low32", static_cast<double>(checksum & 0xffffffffu));
    row.r.ok = true;
    return row;
}

}  // namespace deixis::bench
