// Entry point of deixis-bench: dispatches `kernel`, `frame`, `pilot`, `soak`, `audio` and `level_memory` (see bench.hpp).
#include "bench.hpp"

#include <cstdio>
#include <cstring>

namespace {

void printUsage(std::FILE* out) {
    std::fprintf(out,
                 "usage: deixis-bench <benchmark> [options]   (deixis-bench <benchmark> --help for options)\n\n"
                 "benchmarks:\n"
                 "  kernel   rule executors (batched, scalar, naive) vs CLIPS and SWI-Prolog, ns per NPC tick\n"
                 "  frame    whole game ticks with many NPCs\n"
                 "  pilot    the autopilot's cost on a large map, against the hero standing still\n"
                 "  soak     simulated minutes of a crowded arena, invariants checked every tick, memory kept flat\n"
                 "  audio    what sound costs: per tick on the simulation thread, per buffer in the mixer\n"
                 "  seek     indexing a 10-minute dungeon replay, then seeking in it and asking why, against the targets\n"
                 "  level_memory  time and peak memory of reading big zlib Tiled maps (1, 4, 32 layers)\n");
}

}  // namespace

int main(int argc, char** argv) {
    using namespace deixis::bench;
    if (argc < 2) {
        printUsage(stderr);
        return kBenchUsage;
    }
    const char* name = argv[1];
    if (!std::strcmp(name, "--help") || !std::strcmp(name, "-h") || !std::strcmp(name, "help")) {
        printUsage(stdout);
        return kBenchOk;
    }
    if (!std::strcmp(name, "kernel")) return runKernelBench(argc - 1, argv + 1);
    if (!std::strcmp(name, "frame")) return runFrameBench(argc - 1, argv + 1);
    if (!std::strcmp(name, "pilot")) return runPilotBench(argc - 1, argv + 1);
    if (!std::strcmp(name, "soak")) return runSoakBench(argc - 1, argv + 1);
    if (!std::strcmp(name, "audio")) return runAudioBench(argc - 1, argv + 1);
    if (!std::strcmp(name, "seek")) return runSeekBench(argc - 1, argv + 1);
    if (!std::strcmp(name, "level_memory")) return runLevelMemoryBench(argc - 1, argv + 1);
    std::fprintf(stderr, "deixis-bench: unknown benchmark '%s' (try deixis-bench --help)\n", name);
    return kBenchUsage;
}
