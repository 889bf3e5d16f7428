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

/// Floats of a constant row (LaneRun::constants): two NPCs' lanes, what one 512-bit load reads.
inline constexpr std::size_t kConstantFloats = 16;

/// GoalScratch::lanes size for a program (node rows and behavior rows, each node row's constant, plus room
/// to align to 64 bytes).
inline std::size_t laneFloats(const LaneProgram& program, int behaviors) {
    return static_cast<std::size_t>(program.rows + behaviors) * kLaneRowFloats +
           static_cast<std::size_t>(program.rows) * kConstantFloats + 16;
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
    // A node row whose only contribution so far is one unscaled asserted goal is not written out: each of
    // its NPCs' entries is that strength on the NPC's active slots (Block::activeOf) and +0.0 on the
    // others, so its node reads the strength from one place, with a step of 0 between NPCs.
    std::uint8_t* constant = nullptr;  // per node row: 1 = constant, all 0 on entry and exit
    float* constants = nullptr;        // per node row: kConstantFloats copies of its strength, 64-byte aligned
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
