// Internal: evaluateBatch up to 8 slots, blocks of kGoalLaneBlock NPCs through the network node by node.
#pragma once

#include <cstddef>
#include <cstdint>

#include "deixis/ai/goals.hpp"

namespace deixis::ai::detail {

/// All-ones / all-zeros bit patterns per lane for every 8-bit mask, so "add where the mask is set" is an
/// AND and an add. An AND, not a multiply by 0/1: inf * 0 would put NaN on the lanes the mask leaves out.
struct LaneTable {
    alignas(32) std::uint32_t lanes[256][8];
    constexpr LaneTable() : lanes{} {
        for (int m = 0; m < 256; ++m)
            for (int i = 0; i < 8; ++i) lanes[m][i] = ((m >> i) & 1) ? ~std::uint32_t{0} : 0u;
    }
};
inline constexpr LaneTable kLaneMasks;

/// Floats per lane row: kGoalLaneBlock NPCs x 8 slots.
inline constexpr std::size_t kLaneRowFloats = static_cast<std::size_t>(kGoalLaneBlock) * 8;

/// GoalScratch::lanes size for a program (node rows and behavior rows, plus room to align to 64 bytes).
inline std::size_t laneFloats(const LaneProgram& program, int behaviors) {
    return static_cast<std::size_t>(program.rows + behaviors) * kLaneRowFloats + 16;
}

/// GoalScratch::laneBytes size: byte columns of one block (signs, routing, occupancy, staged masks, slots
/// with strength per node row), aligned.
/// Byte columns are always 64 bytes (the kernel's B64), whatever the block size up to 64.
inline constexpr std::size_t kColumnBytes = 64;
static_assert(kGoalLaneBlock >= 1 && kGoalLaneBlock <= 64, "one 64-bit word of NPCs per row");
inline std::size_t laneByteCount(const LaneProgram& program, int predicates) {
    return kColumnBytes * static_cast<std::size_t>(7 + predicates + program.rows) + 64;
}

/// What one block of NPCs is evaluated with: the network's shape, the caller's batch, the scratch rows.
struct LaneRun {
    const LaneProgram* program = nullptr;
    const GoalBatch* batch = nullptr;
    int slots = 8;                 // 1..8
    int nodes = 0;                 // GoalNetwork::nodeCount (hostGoals rows)
    int behaviors = 0;
    int functions = 0;
    float* rows = nullptr;         // 64-byte aligned, (program->rows + behaviors) rows; an NPC's entry of a
                                   //   row means something only while its npcsOf bit is set (never cleared)
    std::uint64_t* npcsOf = nullptr;  // per row, all 0 on entry and exit
    std::uint8_t* bytes = nullptr;    // 64-byte aligned, laneByteCount bytes
    BehaviorChoice* choices = nullptr;  // kGoalLaneBlock * behaviors, all inactive on entry and exit
    bool streamChoices = false;       // the output is far larger than a cache: write it past the caches
    bool dense = true;                // batch.choices is given: the block buffer `choices` is filled
    ActiveChoice* list = nullptr;     // compact output (batch.active), else null: [64][behaviors], each
                                      //   NPC's active choices as they are made
    int* listCount = nullptr;         // [64] entries of each list, all 0 on entry and exit
};

/// GoalNetwork::evaluateBatch for slots <= 8 (the caller checked the batch).
void evaluateLanes(const LaneProgram& program, const GoalNetwork& network, const GoalBatch& batch,
                   GoalScratch& scratch);

// One implementation per instruction set (goals_lanes.inl), all with the same results.
namespace generic { void runBlocks(const LaneRun& run); }
namespace sse2 { void runBlocks(const LaneRun& run); }
namespace avx2 { void runBlocks(const LaneRun& run); }
namespace avx512 { void runBlocks(const LaneRun& run); }

}  // namespace deixis::ai::detail
