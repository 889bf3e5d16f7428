// A tune step's sweep played as shards of `deixis sweep` through GNU parallel (--sshlogin), as sweep's fan-out.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace deixis::app {

/// Where and how wide a tune's steps fan out (tune --sshlogin, --shards, --jobs).
struct FanOut {
    std::vector<std::string> sshlogins;  // GNU parallel's --sshlogin values (":" is this machine)
    int shards = 8;                      // shards per step
    int jobsPerHost = 1;                 // parallel --jobs: shards running at once on each host
    std::string workDir;                 // the tune's DIR: DIR/fanout/stepN/shardI hold the shards
    bool on() const { return !sshlogins.empty(); }
};

/// One step's sweep, as `sweep` would play it unsharded.
struct FanOutStep {
    int index = 0;                 // the step's number (its folder)
    std::string level;             // as given to tune
    std::string key, value;        // played with `--set key=value`
    int runs = 0;
    std::uint64_t seed = 0;        // the sweep seed: run r plays runSeed(seed, r), whichever shard has it
    std::uint32_t ticks = 0;       // 0: until decided
    int players = 1;
};

/// Runs `parallel --sshlogin ... deixis sweep LEVEL --set KEY=VALUE --shard {}/K ...` (an argument vector,
/// no shell here; parallel --quote keeps every word one word on the hosts), then counts the shards'
/// wins. The same runs on the same seeds as the unsharded sweep, so the same number. nullopt (and a
/// printed line) when parallel fails or a shard is incomplete. Each host needs this project built at
/// the same path as here; the level goes along (--basefile) and the shards come back (--return).
std::optional<int> playShards(const FanOut& fan, const FanOutStep& step);

}  // namespace deixis::app
