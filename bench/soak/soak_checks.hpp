// The soak benchmark's invariants: each check on a world, an NPC system or a pair of hashes, and the counts of what broke.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "sim/simulation.hpp"

namespace deixis::bench {

/// What the soak checks, one counter each (`deixis bench soak` prints them; all must stay zero).
enum class Violation : std::uint8_t {
    Nonfinite,           // a NaN or Inf in an entity's position or velocity
    OutsideMap,          // an entity's centre outside 0..width x 0..height metres
    CountMismatch,       // live entities of a kind differ from what the Spawned and Died events add up to
    PopulationMismatch,  // an NPC population's live count differs from the world's monsters of its kind
    HashMismatch,        // the lockstep twin run reached another state hash
    HashCache,           // the cached state hash differs from the one rehashed from scratch
    RssGrowth,           // resident memory grew past the limit after the warm-up
};
inline constexpr int kViolationKinds = 7;
/// "nonfinite", "outside_map", "count_mismatch", "population_mismatch", "hash_mismatch", "hash_cache", "rss_growth".
const char* violationName(Violation kind);

/// Violations by kind, and the first of each kind in words (where, what), for the report.
struct Violations {
    std::array<std::uint64_t, kViolationKinds> count{};
    std::array<std::string, kViolationKinds> first;

    void add(Violation kind, std::string what);
    std::uint64_t operator[](Violation kind) const { return count[static_cast<std::size_t>(kind)]; }
    std::uint64_t total() const;
};

// --- The checks, each on its own (tests feed them broken states) -------------------------------------

/// The first live entity whose position or velocity has a NaN or an Inf, in words; nullopt when none.
std::optional<std::string> findNonfinite(const game::World& world);
/// The first live entity whose centre lies outside the map (0..width, 0..height metres); nullopt when
/// none. Non-finite positions are findNonfinite's, not counted twice here.
std::optional<std::string> findOutsideMap(const game::World& world);
/// An NPC population whose live count differs from the world's live monsters of its kind; nullopt when
/// every kind with a brain agrees. Valid between the sense phase and the end of act: the population takes
/// in the last tick's births and deaths at the sense (NpcSystem::track), the world makes new ones in
/// physics and mechanics.
std::optional<std::string> findPopulationMismatch(const game::NpcSystem& npcs, const game::World& world);

/// Live entities per kind as the world's events add them up: every Spawned adds one of its kind, every
/// Died takes one away (a dead hero's too: it leaves the world).
class EventCounts {
public:
    /// Forgets everything: zero of every kind (then add the level's spawns, a new world's events()).
    void reset() { expected_.fill(0); }
    void add(std::span<const game::WorldEvent> events);
    /// The first kind whose live count in `world` differs from the events' sum, in words; nullopt when
    /// all agree. After a difference the counts start again from the world's, so one lost or invented
    /// event counts once, not on every later tick.
    std::optional<std::string> mismatch(const game::World& world);
    std::int64_t expected(game::EntityKind kind) const { return expected_[static_cast<std::size_t>(kind)]; }

private:
    std::array<std::int64_t, game::kEntityKindCount> expected_{};
};

/// The checks of one soak, tick by tick: each adds at most one violation of its kind per tick, with
/// the run and tick in the first one's words.
class SoakChecker {
public:
    /// A new run: `world` as just built, its events() the level's spawns.
    void beginRun(const game::World& world);
    /// After the sense phase of a tick (a TickObserver's Sense): the NPC populations against the world.
    void afterSense(const game::Simulation& sim);
    /// After a tick: checkEntities, then checkCounts.
    void afterTick(const game::Simulation& sim);
    /// Every live entity finite and inside the map.
    void checkEntities(const game::World& world);
    /// The tick's events (world.events()) added to the counts, then compared with the live entities.
    /// Once per tick: the events of a tick are those since its beginTick.
    void checkCounts(const game::World& world);
    /// The twin's hash of the same tick; true when they agree (false: a violation counted).
    bool compareTwin(std::uint64_t hash, std::uint64_t twinHash, std::uint32_t tick);
    /// The cached state hash against the uncached one; true when they agree.
    bool compareCache(std::uint64_t cached, std::uint64_t uncached, std::uint32_t tick);
    /// A violation found outside the tick (RSS growth at the end).
    void add(Violation kind, std::string what) { violations_.add(kind, std::move(what)); }

    const Violations& violations() const { return violations_; }
    int runs() const { return runs_; }

private:
    std::string where(std::uint32_t tick) const;
    Violations violations_;
    EventCounts counts_;
    int runs_ = 0;
};

// --- Resident memory ----------------------------------------------------------------------------------

/// This process's resident set in bytes (/proc/self/statm), 0 when unreadable.
std::uint64_t residentBytes();
/// The most it has ever been (VmHWM of /proc/self/status), 0 when unreadable.
std::uint64_t peakResidentBytes();

/// RSS samples of a run, and how much they grew after the warm-up.
///
/// growth() compares two windows of samples rather than two samples: the median of the first tenth of
/// the samples after the warm-up (the baseline) with the median of the last tenth. A world's heap rises
/// and falls with what lives in it (a generator burst, a restart building fresh worlds), so one sample
/// can sit on a spike; a median of many does not, while a leak, which grows with time, moves the whole
/// last window above the first.
class RssTrack {
public:
    /// Samples at ticks before `warmupTicks` are kept (peak, CSV) but not judged.
    explicit RssTrack(std::uint64_t warmupTicks) : warmup_(warmupTicks) {}
    /// Room for `count` samples, written once now: the samples of a long soak are memory too, and
    /// taken as they come they would be growth of their own.
    void reserve(std::size_t count);
    void sample(std::uint64_t tick, std::uint64_t bytes);

    struct Sample {
        std::uint64_t tick = 0, bytes = 0;
    };
    const std::vector<Sample>& samples() const { return samples_; }
    /// Samples after the warm-up.
    std::size_t judged() const;
    /// Median of the first tenth of the judged samples (at least one); 0 without any.
    std::uint64_t baseline() const;
    /// Median of the last tenth; 0 without any.
    std::uint64_t end() const;
    /// end() - baseline(), negative when memory went back; 0 with fewer than two judged samples.
    std::int64_t growth() const;

private:
    std::uint64_t windowMedian(bool last) const;
    std::uint64_t warmup_;
    std::vector<Sample> samples_;
};

}  // namespace deixis::bench
