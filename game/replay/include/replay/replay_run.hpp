// Replays against a live Simulation: record a run (Recorder) and re-simulate one tick by tick (ReplayRunner).
#pragma once

// Recording (`play --record`, `out/last.replay`, and `deixis record`):
//
//     Recorder rec(sim, files);    // sim: a fresh Simulation; files: the RunFiles it was built from
//     while (...) { TickInput in = rec.push(raw); sim.tick(in); rec.afterTick(sim); }
//     std::vector<std::uint8_t> bytes = rec.finish(sim);
//
// Re-simulation (`deixis replay`): parse the file (replay.hpp), check it against this build and the
// files on disk (checkCompatibility, checkBrains), then
//
//     ReplayRunner run(replay, level, brains);
//     while (!run.done()) { run.step(); draw(run.world()); }   // the app owns the clock and the window
//     run.report()  ->  verified, or the first mismatching tick and the entities that differ
//
// Nothing here reads files or the clock; the app passes bytes in and writes bytes out.

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "level/level.hpp"
#include "replay/replay.hpp"
#include "sim/run_files.hpp"
#include "sim/simulation.hpp"
#include "world/world.hpp"

namespace deixis::game {

/// The compact digest of one entity (see EntityDigest): position/angle, velocity, the rest of its view.
std::uint16_t entityDigest(const EntityView& view);
/// Digests of every live entity, sorted by slot index.
std::vector<EntityDigest> entityDigests(const World& world);
/// The checkpoint group digest of a run: bits 0-5 the heroes (their entity state and status: score,
/// keys, power, cooldown), 6-10 all monsters and their minds (NPC memory), 11-15 everything else (other
/// entities, the RNG, the outcome).
std::uint16_t groupDigest(const Simulation& sim);

/// The heroes' scores added up (a replay's score).
std::int64_t totalScore(const World& world);
/// "grunt", "ghost", ... for monsters, the EntityKind name otherwise.
std::string entityLabel(const EntityView& view);

/// Replay-header stamps of a run's brain files: path (relative to the repository when inside it) and
/// the hash of the very bytes that were compiled.
std::vector<FileStamp> brainStamps(const std::vector<BrainSource>& brains);

/// The header a recording of `sim` gets on this build (build id, Box2D version, tick settings).
ReplayHeader makeHeader(const Simulation& sim, std::string levelPath, std::string_view levelBytes,
                        std::vector<FileStamp> brains);

/// The level path a replay written to `replayPath` should name for the level file at `levelFound`, as
/// `replay` reads it: relative to the replay's folder when the level lies in it (or below), else its
/// project path when it lies in the project's levels/ or assets/, else relative to the replay's folder
/// with `..` (`record crypt.lvl --out sub/c.replay` stores `../crypt.lvl`; an absolute level path too).
/// Replay opens a level outside those places only when its bytes match the recorded content hash.
std::string replayLevelPath(const std::string& levelFound, const std::string& replayPath);
/// Empty when a replay at `replayPath` naming its level as `levelPath` will replay; else why not, as a
/// warning to print when recording (a path holding a control character: replay will need --level).
std::string replayLevelWarning(const std::string& levelPath, const std::string& replayPath);

/// Records a live run. The simulation must be fresh (tick 0) when the recorder is made.
class Recorder {
public:
    /// `files`: what `sim` was built from (the level bytes and the brain bytes are stamped); `levelPath`:
    /// what the header names the level by (replayLevelPath).
    Recorder(const Simulation& sim, const RunFiles& files, std::string levelPath,
             std::uint32_t checkpointInterval = kDefaultCheckpointInterval,
             std::uint32_t digestInterval = kDefaultDigestInterval);
    /// Names the stamped brain files as replayLevelPath names the level of a replay at `replayPath` (for
    /// the message of a changed brain; replay finds brains through the level, which names them).
    void nameBrainsFrom(const std::string& replayPath);
    /// Stores the input of the next tick and returns its quantized form: play the simulation on that.
    TickInput push(TickInput raw);
    /// The same for every player of the run (entries past its player count are ignored).
    PlayerInputs pushPlayers(const PlayerInputs& raw);
    /// After sim.joinPlayer() succeeded (between ticks): the new player's stream starts, absent
    /// (kAbsentMove) for the ticks recorded so far. false when `sim` did not just gain one player.
    bool playerJoined(const Simulation& sim);
    /// After sim.tick(): stores the checkpoint hash (every K ticks) and entity digests (every D,
    /// when within kDigestBudget).
    void afterTick(const Simulation& sim);
    /// Ticks recorded so far.
    std::uint32_t ticks() const { return replay_.finalTick; }
    /// Seals the recording with the final hash, outcome and score; returns the file's bytes.
    std::vector<std::uint8_t> finish(const Simulation& sim);
    /// The replay so far (finished after finish()).
    const Replay& replay() const { return replay_; }

private:
    Replay replay_;
    std::vector<std::string> brainFiles_;  // where the stamped brains were read, for nameBrainsFrom
    std::size_t digestBytes_ = 0;  // file bytes of the digests after tick 0
};

/// One entity that differs between a recorded digest and the re-simulated world.
struct EntityDifference {
    std::uint32_t id = 0;        // slot index
    bool missing = false;        // in the recording, not in the re-simulation
    bool extra = false;          // in the re-simulation, not in the recording
    bool position = false, velocity = false, other = false;
    EntityView now;              // the re-simulated state (when !missing)
};

/// Compares a recorded snapshot with the world's entities now.
std::vector<EntityDifference> diffEntities(const EntitySnapshot& recorded, const World& world);

/// One line per difference, e.g. "entity 7 (grunt) position differs (now at 3.25, 4.50)".
std::string describe(const EntityDifference& d);

/// What a re-simulation found.
struct VerifyReport {
    bool ok = true;                    // every hash compared so far matched
    std::uint32_t ticks = 0;           // ticks re-simulated
    std::uint32_t checkpoints = 0;     // checkpoint hashes that matched
    std::uint64_t finalHash = 0;       // hash after the last tick re-simulated
    // First mismatch (when !ok):
    std::uint32_t mismatchTick = 0;    // tick of the first hash that differs (0 = the initial state)
    std::uint32_t lastMatchTick = 0;   // the checkpoint before it that matched
    std::uint64_t expected = 0, actual = 0;
    std::string what;                  // "state hash", "final hash", "outcome", "score"
    bool groupsCompared = false;       // the mismatch was at a checkpoint: which parts differ there
    bool heroDiffers = false, monstersDiffer = false, restDiffers = false;
    std::uint32_t diffTick = 0;        // tick of the entity comparison (next digest at/after the mismatch)
    bool diffed = false;               // an entity comparison was made
    std::vector<EntityDifference> differences;
};

/// Re-simulates a replay on a level. The level and brains must be the recorded ones (the app checks the
/// hashes); the replay's seed replaces the level's.
class ReplayRunner {
public:
    /// stopAtMismatch: stop after the entity comparison that follows the first mismatch (verify);
    /// false keeps playing to the end (window playback of a desynced file still shows something).
    ReplayRunner(const Replay& replay, const Level& level, std::shared_ptr<const BrainSet> brains,
                 NpcOptions options = {}, bool stopAtMismatch = true);
    ~ReplayRunner();

    /// True when every recorded tick ran, or a mismatch was reported and stopAtMismatch is set.
    bool done() const { return done_; }
    /// Runs one tick with the recorded input and checks what the replay stores for that tick.
    void step();
    /// Runs to done().
    void run();
    const Simulation& sim() const { return *sim_; }
    const World& world() const { return sim_->world(); }
    const VerifyReport& report() const { return report_; }
    /// Ticks the replay holds.
    std::uint32_t totalTicks() const { return replay_->finalTick; }

private:
    void mismatch(std::uint32_t tick, std::uint64_t expected, std::uint64_t actual, std::string what);
    void compareSnapshot(const EntitySnapshot& s);

    const Replay* replay_;
    Level level_;
    std::unique_ptr<Simulation> sim_;
    std::vector<InputCursor> cursors_;  // one per player
    std::size_t nextSnapshot_ = 0;
    bool stopAtMismatch_;
    bool done_ = false;
    VerifyReport report_;
};

/// Reasons a replay cannot be re-simulated on this build with these files, in the order checked.
struct Compatibility {
    bool ok = true;
    bool forcible = false;   // --force may try anyway (changed level, other build)
    std::string message;     // one line, what differs
};
/// Compares the replay's header with this build (build id ignoring sanitizers, Box2D version, tick
/// rate, iterations) and with the level bytes found on disk.
/// The iterations are the level's (velocity_iterations, position_iterations; the defaults when the
/// level is not at hand).
Compatibility checkCompatibility(const ReplayHeader& header, std::string_view levelBytes,
                                 int velocityIterations = kVelocityIterations, int positionIterations = kPositionIterations);
/// Compares the replay's brain stamps with the brain files found now (forcible when they differ).
Compatibility checkBrains(const ReplayHeader& header, const std::vector<BrainSource>& brains);
/// The build id with the parts that do not change floating-point results removed ("+san").
std::string comparableBuildId(std::string_view buildId);

}  // namespace deixis::game
