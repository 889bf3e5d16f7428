// The *.replay file format: header, run-length coded TickInputs, state-hash checkpoints; bytes in, bytes out.
#pragma once

// ---------------------------------------------------------------------------------------------------
// For `play --record FILE`, `out/last.replay` and `deixis record`: use the Simulation-aware Recorder in
// "replay/replay_run.hpp", not the raw format below. The whole API is four calls:
//
//     #include "replay/replay_run.hpp"
//     deixis::game::Recorder rec(sim, files, levelPath);    // sim: a fresh Simulation built from files
//     ...every tick:
//     deixis::game::TickInput in = rec.push(rawInput);      // quantized: play the run on THIS input
//     sim.tick(in);
//     rec.afterTick(sim);                                   // checkpoint hashes every K ticks
//     ...at the end:
//     std::vector<std::uint8_t> bytes = rec.finish(sim);    // write them to the file yourself
//
// files (sim/run_files.hpp) holds the exact level and brain bytes the run was built from (their hashes
// go into the header, so a changed level or brain is refused on replay); levelPath is what the header
// names the level by (replayLevelPath). The simulation does no file I/O.
// ---------------------------------------------------------------------------------------------------
//
// Layout (all integers little-endian; no floats anywhere, not even as text):
//
//   offset size  field
//   0      8     magic "DXREPLAY"
//   8      2     format version (kReplayFormatVersion)
//   10     2     flags, 0
//   12     4     payload length P in bytes
//   16     P     payload (below)
//   16+P   8     checksum: FNV-1a 64 of bytes [0, 16+P)
//
// Payload, in order (str = u16 length + bytes, var = unsigned LEB128):
//   str  build id (DEIXIS_BUILD_ID: version, compiler, arch, fp flags)
//   u16  Box2D major, u16 minor, u16 revision
//   str  level path as given, u64 level content hash (FNV-1a 64 of the file's bytes)
//   u16  brain count, then per brain: str path, u64 content hash
//   u64  seed
//   u16  tick rate (Hz), u16 velocity iterations, u16 position iterations
//   u32  checkpoint interval K (ticks), u32 entity digest interval D (ticks, a multiple of K, 0 = none)
//   u64  state hash at tick 0 (after the world is built, before any input)
//   u32  final tick T (number of ticks simulated)
//   u8   player count N, 1..4 (versions 2 and 3; a version 1 file has one player)
//   N x  (u32 input stream length in bytes, then the input stream), player 1 first; each stream:
//        records; one record = one byte `m | b << 4 | r << 6` (m = move 0..8, b = buttons 0..3,
//        r = run length 1..3) or, when r = 0, that byte followed by a var run length (>= 4).
//        Each stream's runs add up to exactly T ticks. Typical play costs well under one byte per tick.
//        A player who joined mid-level opens its stream with m = 15 (kAbsentMove, b = 0) for the ticks
//        before its join; players join in order.
//   u32  checkpoint count C = T / K, then C x (u64 state hash, u16 group digest) after tick K, 2K, ...,
//        C*K. The group digest (bits 0-5 hero, 6-10 monsters, 11-15 everything else: other entities,
//        RNG) lets verify say at the very first mismatching checkpoint which part of the world differs.
//   u32  digest count, then per digest, coded against the previous digest (the first against nothing):
//        u32 tick, var count of changed-or-new entities, each: var id delta (first id absolute),
//        u16 field-group digest (bits 0-5 position/angle, 6-10 velocity, 11-15 the rest: health,
//        state flags, timers); then var count of removed entities, each a var id delta.
//        A digest is taken at tick 0, at T, and every D ticks while the digests stay within a size
//        budget (kDigestBudget bytes per recorded tick): small levels get one per checkpoint, crowded
//        ones fewer. They let verify say which entity and which part of it differs, at ~3 bytes per
//        moving entity per digest (resting items cost nothing after tick 0).
//   u64  final state hash (after tick T), u8 outcome, i64 score
//
// Versioning: any change to this layout, or to what its state hashes cover, bumps kReplayFormatVersion.
// Version 3 has version 2's layout; its hashes take in the minds one NPC record at a time
// (MindHash::PerNpc, so the hash phase runs on every NPC thread), where versions 1 and 2 chained every
// record (MindHash::Chained: ReplayRunner verifies them that way). Version 1 (one input stream, no
// player count) is still read, as a one-player replay; older or newer versions are refused by name.
// Recordings are always written in the current version.

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "deixis/ai/diagnostic.hpp"
#include "core/tick_input.hpp"  // TickInput, InputRun

namespace deixis::game {

inline constexpr char kReplayMagic[8] = {'D', 'X', 'R', 'E', 'P', 'L', 'A', 'Y'};
inline constexpr std::uint16_t kReplayFormatVersion = 3;
/// The oldest format version this build still reads.
inline constexpr std::uint16_t kOldestReplayFormatVersion = 1;
/// Default ticks between state-hash checkpoints (one second at 60 Hz).
inline constexpr std::uint32_t kDefaultCheckpointInterval = 60;
/// Default ticks between per-entity digests: as often as the checkpoints, budget permitting.
inline constexpr std::uint32_t kDefaultDigestInterval = 60;
/// Bytes per recorded tick the per-entity digests (after tick 0) may use on average: the size/precision
/// trade-off of a desync report, keeping whole files under ~2 bytes per tick.
inline constexpr double kDigestBudget = 1.0;

/// The move value of an input record for a player who has not joined yet (4 bits; directions use 0..8).
/// Only at the start of player 2..N's stream, without buttons: a player who joined mid-level (a
/// controller's Start) is absent until its join tick. Files without it read as before.
inline constexpr std::uint8_t kAbsentMove = 15;

/// FNV-1a 64 over bytes: level/brain content hashes and the file checksum.
std::uint64_t contentHash(std::span<const std::uint8_t> bytes);
std::uint64_t contentHash(std::string_view bytes);

/// A file the replay depends on, by the path the level names it with and the hash of its bytes.
struct FileStamp {
    std::string path;
    std::uint64_t hash = 0;
    friend bool operator==(const FileStamp&, const FileStamp&) = default;
};

/// How the recorded run ended (mirrors World's outcome; stored as one byte).
enum class ReplayOutcome : std::uint8_t { Running = 0, Completed = 1, Died = 2, TimeUp = 3 };
const char* outcomeName(ReplayOutcome outcome);

/// Everything needed to rebuild the same world: settings struct, filled by the recorder.
struct ReplayHeader {
    std::string buildId;                 // DEIXIS_BUILD_ID of the recording build
    std::uint16_t box2dMajor = 0, box2dMinor = 0, box2dRevision = 0;
    std::string levelPath;               // as the user typed it
    std::uint64_t levelHash = 0;         // contentHash of the level file's bytes
    std::vector<FileStamp> brains;       // brain files the level uses, in the level's order
    std::uint64_t seed = 0;
    std::uint16_t tickRate = 60;         // Hz
    std::uint16_t velocityIterations = 8;
    std::uint16_t positionIterations = 3;
    std::uint32_t checkpointInterval = kDefaultCheckpointInterval;  // K, ticks, >= 1
    std::uint32_t digestInterval = kDefaultDigestInterval;          // D, ticks, multiple of K or 0
    friend bool operator==(const ReplayHeader&, const ReplayHeader&) = default;
};


/// A compact digest of one entity's state: three small hashes, so a mismatch can name the part.
struct EntityDigest {
    std::uint32_t id = 0;       // the world's stable entity id
    std::uint16_t digest = 0;   // bits 0-5 position/angle, 6-10 velocity, 11-15 other state
    friend bool operator==(const EntityDigest&, const EntityDigest&) = default;
};

/// All entity digests at one tick, sorted by id.
struct EntitySnapshot {
    std::uint32_t tick = 0;
    std::vector<EntityDigest> entities;
    friend bool operator==(const EntitySnapshot&, const EntitySnapshot&) = default;
};

/// The state after one checkpoint tick.
struct Checkpoint {
    std::uint64_t hash = 0;    // World::stateHash
    std::uint16_t groups = 0;  // bits 0-5 hero, 6-10 monsters, 11-15 the rest (see groupDigest)
    friend bool operator==(const Checkpoint&, const Checkpoint&) = default;
};

/// One decoded replay. `inputs` sums to finalTick; checkpoints[i] is the state after tick (i+1)*K.
struct Replay {
    /// The version the file was read in (a new recording: the current one; a version 1 file reads as 2,
    /// the same run with its one player implied). Before 3 its state hashes chain the minds
    /// (MindHash::Chained); serializing keeps that (writes 2).
    std::uint16_t formatVersion = kReplayFormatVersion;
    ReplayHeader header;
    std::uint64_t initialHash = 0;
    std::uint32_t finalTick = 0;
    std::vector<InputRun> inputs;                  // player 1's
    std::vector<std::vector<InputRun>> moreInputs;  // players 2..N, in order (empty: a one-player run)
    std::vector<Checkpoint> checkpoints;
    std::vector<EntitySnapshot> snapshots;
    std::uint64_t finalHash = 0;
    ReplayOutcome outcome = ReplayOutcome::Running;
    std::int64_t score = 0;
    /// Heroes in the recorded run.
    int players() const { return 1 + static_cast<int>(moreInputs.size()); }
    /// The runs of player `player` (0-based, < players()).
    const std::vector<InputRun>& inputsOf(int player) const {
        return player == 0 ? inputs : moreInputs[static_cast<std::size_t>(player - 1)];
    }
    /// Ticks before player `player` joined (0: played from the start): its leading kAbsentMove run.
    std::uint32_t joinTick(int player) const {
        const std::vector<InputRun>& runs = inputsOf(player);
        return !runs.empty() && runs.front().input.move == kAbsentMove ? runs.front().count : 0;
    }
    /// Heroes at tick 0 (the others joined later, in player order).
    int startingPlayers() const {
        int n = 1;
        while (n < players() && joinTick(n) == 0) ++n;
        return n;
    }
    friend bool operator==(const Replay&, const Replay&) = default;
};

/// The problem classes a parse can report; the CLI maps them to exit codes and messages.
enum class ReplayError { None, NotAReplay, Version, Truncated, Corrupt };

/// Result of parsing: a replay, or one error naming the file and what is wrong.
struct ReplayParse {
    std::optional<Replay> replay;
    ReplayError kind = ReplayError::None;
    ai::Diagnostic error;  // meaningful when !replay
};

/// Serializes a replay (checksum included). Never fails; inputs are written as given.
std::vector<std::uint8_t> encodeReplay(const Replay& replay);
/// Parses bytes; every length is bounds-checked, the checksum verified, all values range-checked.
ReplayParse parseReplay(std::span<const std::uint8_t> bytes, std::string_view fileName);

/// Bytes one snapshot takes in the file when it follows `previous` (nullptr for the first).
std::size_t encodedSnapshotSize(const EntitySnapshot* previous, const EntitySnapshot& now);

/// The input stream coding alone (exposed for size measurements and tests).
std::vector<std::uint8_t> encodeInputs(const std::vector<InputRun>& runs);

}  // namespace deixis::game
