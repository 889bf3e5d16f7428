// The soak benchmark's invariants: finite and inside the map, counts that follow the events, twins that agree, flat memory.
#include "soak/soak_checks.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace deixis::bench {

namespace {

using game::EntityKind;
using game::World;

std::string num(float v) {
    char b[32];
    std::snprintf(b, sizeof b, "%g", static_cast<double>(v));
    return b;
}

std::string describe(const World& w, std::uint32_t i) {
    std::string s = "entity " + std::to_string(i) + " (" + game::entityKindName(w.kindAt(i));
    if (w.kindAt(i) == EntityKind::Monster) s += std::string(" ") + game::monsterKindName(w.monsterKindAt(i));
    const game::Vec2 p = w.positionAt(i), v = w.velocityAt(i);
    return s + ") at (" + num(p.x) + ", " + num(p.y) + "), velocity (" + num(v.x) + ", " + num(v.y) + ")";
}

bool finite(game::Vec2 v) { return std::isfinite(v.x) && std::isfinite(v.y); }

}  // namespace

const char* violationName(Violation kind) {
    static constexpr const char* kNames[kViolationKinds] = {"nonfinite",  "outside_map",   "count_mismatch", "population_mismatch",
                                                            "hash_mismatch", "hash_cache", "rss_growth"};
    return kNames[static_cast<int>(kind)];
}

void Violations::add(Violation kind, std::string what) {
    const auto k = static_cast<std::size_t>(kind);
    if (count[k]++ == 0) first[k] = std::move(what);
}

std::uint64_t Violations::total() const {
    std::uint64_t sum = 0;
    for (std::uint64_t c : count) sum += c;
    return sum;
}

std::optional<std::string> findNonfinite(const World& world) {
    for (std::uint32_t i = 0; i < world.entityCapacity(); ++i)
        if (world.aliveAt(i) && (!finite(world.positionAt(i)) || !finite(world.velocityAt(i)))) return describe(world, i);
    return std::nullopt;
}

std::optional<std::string> findOutsideMap(const World& world) {
    const auto w = static_cast<float>(world.width()), h = static_cast<float>(world.height());
    for (std::uint32_t i = 0; i < world.entityCapacity(); ++i) {
        if (!world.aliveAt(i)) continue;
        const game::Vec2 p = world.positionAt(i);
        if (finite(p) && !(p.x >= 0 && p.x <= w && p.y >= 0 && p.y <= h))
            return describe(world, i) + ", map " + std::to_string(world.width()) + " x " + std::to_string(world.height());
    }
    return std::nullopt;
}

std::optional<std::string> findPopulationMismatch(const game::NpcSystem& npcs, const World& world) {
    const std::array<int, game::kMonsterKindCount> live = world.monsterCounts();
    for (int k = 0; k < game::kMonsterKindCount; ++k) {
        const auto kind = static_cast<game::MonsterKind>(k);
        const game::NpcPopulation* p = npcs.population(kind);
        if (p && p->live != live[static_cast<std::size_t>(k)])
            return std::string(game::monsterKindName(kind)) + ": " + std::to_string(p->live) + " NPCs think, the world has " +
                   std::to_string(live[static_cast<std::size_t>(k)]) + " live";
    }
    return std::nullopt;
}

void EventCounts::add(std::span<const game::WorldEvent> events) {
    for (const game::WorldEvent& e : events) {
        const auto k = static_cast<std::size_t>(e.subjectKind);
        if (e.kind == game::EventKind::Spawned) ++expected_[k];
        if (e.kind == game::EventKind::Died) --expected_[k];
    }
}

std::optional<std::string> EventCounts::mismatch(const World& world) {
    std::array<std::int64_t, game::kEntityKindCount> live{};
    for (std::uint32_t i = 0; i < world.entityCapacity(); ++i)
        if (world.aliveAt(i)) ++live[static_cast<std::size_t>(world.kindAt(i))];
    if (live == expected_) return std::nullopt;
    std::string what;
    for (int k = 0; k < game::kEntityKindCount; ++k)
        if (live[static_cast<std::size_t>(k)] != expected_[static_cast<std::size_t>(k)]) {
            what = std::string(game::entityKindName(static_cast<EntityKind>(k))) + ": " +
                   std::to_string(live[static_cast<std::size_t>(k)]) + " live, the events add up to " +
                   std::to_string(expected_[static_cast<std::size_t>(k)]);
            break;
        }
    expected_ = live;
    return what;
}

void SoakChecker::beginRun(const World& world) {
    ++runs_;
    counts_.reset();
    counts_.add(world.events());
    if (std::optional<std::string> m = counts_.mismatch(world)) violations_.add(Violation::CountMismatch, where(0) + *m);
}

std::string SoakChecker::where(std::uint32_t tick) const {
    return "run " + std::to_string(runs_) + ", tick " + std::to_string(tick) + ": ";
}

void SoakChecker::afterSense(const game::Simulation& sim) {
    if (std::optional<std::string> m = findPopulationMismatch(sim.npcs(), sim.world()))
        violations_.add(Violation::PopulationMismatch, where(sim.tickCount()) + *m);
}

void SoakChecker::afterTick(const game::Simulation& sim) {
    checkEntities(sim.world());
    checkCounts(sim.world());
}

void SoakChecker::checkEntities(const World& world) {
    const std::uint32_t tick = world.tickCount();
    if (std::optional<std::string> m = findNonfinite(world)) violations_.add(Violation::Nonfinite, where(tick) + *m);
    if (std::optional<std::string> m = findOutsideMap(world)) violations_.add(Violation::OutsideMap, where(tick) + *m);
}

void SoakChecker::checkCounts(const World& world) {
    counts_.add(world.events());
    if (std::optional<std::string> m = counts_.mismatch(world)) violations_.add(Violation::CountMismatch, where(world.tickCount()) + *m);
}

namespace {

std::string hex(std::uint64_t v) {
    char b[24];
    std::snprintf(b, sizeof b, "%016llx", static_cast<unsigned long long>(v));
    return b;
}

}  // namespace

bool SoakChecker::compareTwin(std::uint64_t hash, std::uint64_t twinHash, std::uint32_t tick) {
    if (hash == twinHash) return true;
    violations_.add(Violation::HashMismatch, where(tick) + "hash " + hex(hash) + ", the twin's " + hex(twinHash));
    return false;
}

bool SoakChecker::compareCache(std::uint64_t cached, std::uint64_t uncached, std::uint32_t tick) {
    if (cached == uncached) return true;
    violations_.add(Violation::HashCache, where(tick) + "cached hash " + hex(cached) + ", rehashed " + hex(uncached));
    return false;
}

std::uint64_t residentBytes() {
    std::ifstream in("/proc/self/statm");
    std::uint64_t size = 0, resident = 0;
    if (!(in >> size >> resident)) return 0;
    return resident * static_cast<std::uint64_t>(sysconf(_SC_PAGESIZE));
}

std::uint64_t peakResidentBytes() {
    std::ifstream in("/proc/self/status");
    for (std::string line; std::getline(in, line);)
        if (line.starts_with("VmHWM:")) {
            std::istringstream words(line.substr(6));
            std::uint64_t kb = 0;
            words >> kb;
            return kb * 1024;
        }
    return 0;
}

void RssTrack::reserve(std::size_t count) {
    // resize writes every element (so its pages are resident), clear keeps the capacity.
    samples_.resize(count);
    samples_.clear();
}

void RssTrack::sample(std::uint64_t tick, std::uint64_t bytes) { samples_.push_back({tick, bytes}); }

std::size_t RssTrack::judged() const {
    return static_cast<std::size_t>(std::count_if(samples_.begin(), samples_.end(), [&](const Sample& s) { return s.tick >= warmup_; }));
}

std::uint64_t RssTrack::windowMedian(bool last) const {
    std::vector<std::uint64_t> after;
    for (const Sample& s : samples_)
        if (s.tick >= warmup_) after.push_back(s.bytes);
    if (after.empty()) return 0;
    const std::size_t n = std::max<std::size_t>(1, after.size() / 10);
    std::vector<std::uint64_t> window(last ? after.end() - static_cast<std::ptrdiff_t>(n) : after.begin(),
                                      last ? after.end() : after.begin() + static_cast<std::ptrdiff_t>(n));
    std::nth_element(window.begin(), window.begin() + static_cast<std::ptrdiff_t>(n / 2), window.end());
    return window[n / 2];
}

std::uint64_t RssTrack::baseline() const { return windowMedian(false); }
std::uint64_t RssTrack::end() const { return windowMedian(true); }

std::int64_t RssTrack::growth() const {
    if (judged() < 2) return 0;
    return static_cast<std::int64_t>(end()) - static_cast<std::int64_t>(baseline());
}

}  // namespace deixis::bench
