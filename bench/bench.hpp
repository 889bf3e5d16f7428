// Entry points of the deixis-bench subcommands (`deixis-bench kernel|frame|pilot|soak|audio ...`, run by `./deixis bench`).
#pragma once

#include <string>

namespace deixis::bench {

/// Exit codes, as every deixis command (docs/architecture.md): 0 ok, 1 a check failed (an engine computed a wrong closure), 2 bad usage.
enum BenchExit : int { kBenchOk = 0, kBenchCheckFailed = 1, kBenchUsage = 2 };

/// `kernel`: role-passing executors vs naive, CLIPS and SWI-Prolog on one rule workload (bench/kernel.cpp).
/// argv[0] is "kernel".
int runKernelBench(int argc, char** argv);

/// `frame`: whole-game ticks, mean ms per tick per phase (bench/frame.cpp). argv[0] is "frame".
int runFrameBench(int argc, char** argv);

/// `pilot`: the autopilot's cost on a large generated map, as a ratio to the same run with the hero idle
/// (bench/pilot.cpp). argv[0] is "pilot".
int runPilotBench(int argc, char** argv);

/// `soak`: simulated minutes of a crowded arena with a lockstep twin, invariants checked every tick and
/// resident memory for growth; exit 1 when any check failed (bench/soak.cpp). argv[0] is "soak".
int runSoakBench(int argc, char** argv);

/// `audio`: sound's cost per tick on the simulation thread and per buffer in the mixer (bench/audio.cpp).
/// argv[0] is "audio".
int runAudioBench(int argc, char** argv);

/// `seek`: indexing and seeking a 10-minute dungeon replay (fork-based checkpoints), seek and `why`
/// latencies against the targets (bench/seek.cpp). argv[0] is "seek".
int runSeekBench(int argc, char** argv);
/// `deixis-bench level_memory`: time and peak RSS of reading big zlib Tiled maps (level_memory.cpp).
int runLevelMemoryBench(int argc, char** argv);
/// Writes a side x side TMX map of `layers` zlib tile layers to `path`; an error, or "".
std::string writeBigTmx(const std::string& path, int side, int layers);

}  // namespace deixis::bench
