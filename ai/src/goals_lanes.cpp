// evaluateBatch up to 8 slots: the block kernel compiled for plain C++, SSE2 and AVX2, picked at run time.
#include "goals_lanes.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstring>

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#define DEIXIS_LANES_X86 1
#endif

namespace deixis::ai::detail {

// fillInactive writes BehaviorChoice{} as the 64-bit pattern 0x00000000ffffffff (slot -1, then +0.0f).
static_assert(sizeof(BehaviorChoice) == 8 && offsetof(BehaviorChoice, slot) == 0 && offsetof(BehaviorChoice, strength) == 4);

#define DEIXIS_LANES_NS generic
#define DEIXIS_LANES_ISA 0
#include "goals_lanes.inl"
#undef DEIXIS_LANES_NS
#undef DEIXIS_LANES_ISA

#ifdef DEIXIS_LANES_X86
#define DEIXIS_LANES_NS sse2
#define DEIXIS_LANES_ISA 1
#include "goals_lanes.inl"
#undef DEIXIS_LANES_NS
#undef DEIXIS_LANES_ISA

// GCC takes a target for a whole region; clang (the fuzz build) takes an attribute applied to every
// function of the region, methods and lambdas included.
#ifdef __clang__
#pragma clang attribute push(__attribute__((target("avx2"))), apply_to = function)
#else
#pragma GCC push_options
#pragma GCC target("avx2")
#endif
#define DEIXIS_LANES_NS avx2
#define DEIXIS_LANES_ISA 2
#include "goals_lanes.inl"
#undef DEIXIS_LANES_NS
#undef DEIXIS_LANES_ISA
#ifdef __clang__
#pragma clang attribute pop
#else
#pragma GCC pop_options
#endif

// AVX-512F for the loops over a whole block (two NPCs per instruction) and BW for its byte columns (one
// register each), AVX2 for one NPC's lanes.
#ifdef __clang__
#pragma clang attribute push(__attribute__((target("avx2,avx512f,avx512bw"))), apply_to = function)
#else
#pragma GCC push_options
#pragma GCC target("avx2,avx512f,avx512bw")
#endif
#define DEIXIS_LANES_NS avx512
#define DEIXIS_LANES_ISA 3
#include "goals_lanes.inl"
#undef DEIXIS_LANES_NS
#undef DEIXIS_LANES_ISA
#ifdef __clang__
#pragma clang attribute pop
#else
#pragma GCC pop_options
#endif
#endif

namespace {

// Outputs this large are written with non-temporal stores: they would not stay in a core's cache anyway
// (a game's NPCs of one brain write a few hundred KB at most, read back at once, and keep normal stores).
constexpr std::size_t kStreamChoiceBytes = std::size_t{4} << 20;

using RunBlocks = void (*)(const LaneRun&);

RunBlocks pickKernel(int which) {
#ifdef DEIXIS_LANES_X86
    const bool avx = __builtin_cpu_supports("avx2");
    const bool avx512 = avx && __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw");
    if (which == 1) return &generic::runBlocks;
    if (which == 2 || !avx) return &sse2::runBlocks;
    if (which == 3 || !avx512) return &avx2::runBlocks;
    return &avx512::runBlocks;
#else
    (void)which;
    return &generic::runBlocks;
#endif
}

RunBlocks& kernel() {
    static RunBlocks k = pickKernel(0);
    return k;
}

}  // namespace

void useLaneKernel(int which) { kernel() = pickKernel(which); }

void evaluateLanes(const LaneProgram& program, const GoalNetwork& network, const GoalBatch& batch,
                   GoalScratch& scratch) {
    const std::size_t floats = laneFloats(program, network.behaviorCount());
    const std::size_t rows = static_cast<std::size_t>(program.rows + network.behaviorCount());
    // A scratch made for another network (or default-constructed): size it once, all zeros.
    if (scratch.lanes.size() < floats) scratch.lanes.assign(floats, 0.0f);
    if (scratch.laneNpcs.size() < rows) scratch.laneNpcs.assign(rows, 0);
    const std::size_t bytes = laneByteCount(program, network.predicateCount());
    if (scratch.laneBytes.size() < bytes) scratch.laneBytes.assign(bytes, 0);
    LaneRun run;
    run.program = &program;
    run.batch = &batch;
    run.slots = network.slots();
    run.nodes = network.nodeCount();
    run.behaviors = network.behaviorCount();
    run.functions = network.functionCount();
    const std::uintptr_t address = reinterpret_cast<std::uintptr_t>(scratch.lanes.data());
    run.rows = scratch.lanes.data() + ((64 - address % 64) % 64) / sizeof(float);
    run.npcsOf = scratch.laneNpcs.data();
    const std::size_t choices = static_cast<std::size_t>(kGoalLaneBlock) * static_cast<std::size_t>(network.behaviorCount());
    if (scratch.laneChoices.size() < choices) scratch.laneChoices.assign(choices, BehaviorChoice{});
    run.choices = scratch.laneChoices.data();
    run.dense = batch.choices != nullptr;
    if (batch.active != nullptr) {
        if (scratch.laneList.size() < choices) scratch.laneList.assign(choices, ActiveChoice{});
        if (scratch.laneListCount.size() < static_cast<std::size_t>(kGoalLaneBlock)) scratch.laneListCount.assign(kGoalLaneBlock, 0);
        run.list = scratch.laneList.data();
        run.listCount = scratch.laneListCount.data();
    }
    run.streamChoices = batch.streamChoices || static_cast<std::size_t>(batch.npcs) * static_cast<std::size_t>(network.behaviorCount()) *
                            sizeof(BehaviorChoice) >= kStreamChoiceBytes;
    const std::uintptr_t byteAddress = reinterpret_cast<std::uintptr_t>(scratch.laneBytes.data());
    run.bytes = scratch.laneBytes.data() + (64 - byteAddress % 64) % 64;
    // Per node row, all 0 between calls (like laneNpcs), so a scratch left by another network serves too.
    if (scratch.laneConstant.size() < static_cast<std::size_t>(program.rows)) scratch.laneConstant.assign(static_cast<std::size_t>(program.rows), 0);
    run.constant = scratch.laneConstant.data();
    run.constants = run.rows + rows * kLaneRowFloats;
    kernel()(run);
}

}  // namespace deixis::ai::detail
