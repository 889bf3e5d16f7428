// Playing a sweep's runs: one Simulation and one seeded autopilot per run, runs shared out to worker threads.
#include "sweep/sweep_run.hpp"

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <thread>

#include "core/hex.hpp"
#include "input/autopilot.hpp"
#include "level/level_schema.hpp"
#include "sim/simulation.hpp"

namespace deixis::app {

namespace {

constexpr std::uint32_t kUndecidedCap = 60 * 60 * 60;  // a level without a time limit: one hour at most

double rounded(float v) { return std::round(static_cast<double>(v) * 100.0) / 100.0; }

nlohmann::ordered_json deathOf(const game::RunStats& s) {
    if (!s.heroDied) return nullptr;
    nlohmann::ordered_json d;
    d["cause"] = game::causeName(s.deathCause);
    d["by"] = s.deathCause == game::Cause::Drain ? "drain" : game::monsterKindName(s.deathBy);
    d["at"] = {rounded(s.deathPosition.x), rounded(s.deathPosition.y)};
    return d;
}

/// Plays one run to its end: one autopilot per hero, each with a style of its own from the run's seed
/// (player 1's is the one-player sweep's, so a one-player run is what it always was).
void playToEnd(game::Simulation& sim, std::uint64_t seed, std::uint32_t limit) {
    if (sim.players() == 1) {
        game::AutopilotState pilot(seed);
        while (sim.outcome() == game::Outcome::Running && sim.tickCount() < limit) sim.tick(game::autopilot(sim.world(), pilot));
        return;
    }
    std::vector<game::AutopilotState> pilots;
    for (int p = 0; p < sim.players(); ++p) pilots.push_back(game::AutopilotState::forPlayer(seed, p));
    while (sim.outcome() == game::Outcome::Running && sim.tickCount() < limit) {
        game::PlayerInputs in{};
        for (int p = 0; p < sim.players(); ++p)
            in[static_cast<std::size_t>(p)] = game::autopilot(sim.world(), pilots[static_cast<std::size_t>(p)], p);
        sim.tickPlayers(in);
    }
}

nlohmann::ordered_json playOne(const game::RunFiles& files, const std::string& levelName, int run, std::uint64_t seed,
                               std::uint32_t maxTicks, int players) {
    game::Level level = files.level;
    level.params.seed = seed;
    game::Simulation sim(level, files.brains, {}, players);
    playToEnd(sim, seed, maxTicks ? maxTicks : kUndecidedCap);

    const game::RunStats& stats = sim.stats();
    const game::HeroView hero = sim.world().hero();
    nlohmann::ordered_json damage = nlohmann::ordered_json::object();
    for (int k = 0; k < game::kMonsterKindCount; ++k)
        damage[game::monsterKindName(static_cast<game::MonsterKind>(k))] = stats.damageByKind[static_cast<std::size_t>(k)];
    nlohmann::ordered_json behaviors = nlohmann::ordered_json::object();
    for (const auto& [name, n] : sim.npcs().behaviorTicks()) behaviors[name] = n;
    nlohmann::ordered_json hurts = nlohmann::ordered_json::array();
    for (const game::HeroHurt& h : stats.hurts) hurts.push_back({rounded(h.position.x), rounded(h.position.y), h.amount});
    nlohmann::ordered_json j;
    j["level"] = levelName;
    j["run"] = run;
    j["seed"] = seed;
    j["outcome"] = game::outcomeName(sim.outcome());
    j["ticks"] = sim.tickCount();
    j["score"] = hero.score;
    j["health"] = hero.health;
    j["damage_by_kind"] = damage;
    j["behavior_ticks"] = behaviors;
    j["treasure"] = stats.treasureCollected;
    j["kills"] = stats.monstersKilled;
    j["loot_stolen"] = stats.lootStolen;
    j["blocks_broken"] = stats.blocksBroken;
    j["hash"] = game::hashHex(sim.lastHash());
    j["death"] = deathOf(stats);
    j["hurts"] = hurts;
    if (players > 1) {  // co-op: every hero's end (a one-player line stays as it was)
        nlohmann::ordered_json heroes = nlohmann::ordered_json::array();
        for (int p = 0; p < players; ++p) {
            const game::HeroView h = sim.world().hero(p);
            heroes.push_back({{"alive", h.alive}, {"score", h.score}, {"health", h.health},
                              {"kills", stats.heroes[static_cast<std::size_t>(p)].monstersKilled}});
        }
        j["players"] = players;
        j["heroes"] = heroes;
    }
    return j;
}

/// The progress line: runs done of the total and an ETA, on a terminal redrawn in place, else one line
/// every tenth of the runs.
class Progress {
public:
    explicit Progress(std::size_t total) : total_(total), tty_(isatty(2) != 0), start_(Clock::now()) {}
    void show(std::size_t done, bool last) {
        const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
        const double eta = done ? elapsed / static_cast<double>(done) * static_cast<double>(total_ - done) : 0.0;
        if (!tty_ && !last && done * 10 / std::max<std::size_t>(total_, 1) == shownTenth_) return;
        shownTenth_ = done * 10 / std::max<std::size_t>(total_, 1);
        std::fprintf(stderr, "%ssweep: %zu/%zu runs, %.0f s, ETA %.0f s%s", tty_ ? "\r" : "", done, total_, elapsed, eta,
                     tty_ && !last ? "   " : "\n");
        std::fflush(stderr);
    }

private:
    using Clock = std::chrono::steady_clock;
    std::size_t total_;
    bool tty_;
    Clock::time_point start_;
    std::size_t shownTenth_ = 0;
};

}  // namespace

std::unique_ptr<game::RunFiles> withLevelKey(const game::RunFiles& base, const std::string& key, const std::string& value,
                                             std::string* why) {
    auto files = std::make_unique<game::RunFiles>(base);
    if (const std::optional<game::KeyProblem> p = game::setHeaderKey(files->level, key, value)) {
        if (why) *why = p->message;
        return nullptr;
    }
    if (key == "wm_slots" || key.rfind("brain.", 0) == 0) {
        game::RunFilesLoad load = game::loadLevelBrains(files->level);
        if (!load.files) {
            if (why) *why = load.diagnostics.empty() ? "the brains do not compile with " + key + " = " + value
                                                     : ai::format(load.diagnostics.front());
            return nullptr;
        }
        files->brains = load.files->brains;
        files->brainSources = load.files->brainSources;
    }
    return files;
}

std::uint64_t runSeed(std::uint64_t sweepSeed, int run) {
    // splitmix64 of (S, i): neighbouring runs get unrelated seeds, and 0 (the default style) never comes.
    std::uint64_t z = sweepSeed * 0x9e3779b97f4a7c15ull + static_cast<std::uint64_t>(run) + 1;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    z ^= z >> 31;
    return z ? z : 1;
}

std::vector<std::string> pictureNames(const std::vector<std::string>& levels) {
    namespace fs = std::filesystem;
    const std::size_t n = levels.size();
    std::vector<std::string> names(n);
    auto clean = [](std::string s) {
        for (char& c : s)
            if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = '_';
        return s.empty() ? std::string("level") : s;
    };
    // Each rule applies only to the levels whose name the rules before left shared.
    const std::vector<std::function<std::string(std::size_t)>> rules = {
        [&](std::size_t i) { return clean(fs::path(levels[i]).stem().string()); },
        [&](std::size_t i) { return clean(fs::path(levels[i]).filename().string()); },
        [&](std::size_t i) {
            const std::string folder = fs::path(levels[i]).parent_path().filename().string();
            return clean((folder.empty() || folder == "." ? std::string() : folder + "-") + fs::path(levels[i]).filename().string());
        },
        [&](std::size_t i) { return names[i] + "-" + std::to_string(i + 1); },
    };
    std::vector<bool> shared(n, true);
    for (const auto& rule : rules) {
        for (std::size_t i = 0; i < n; ++i)
            if (shared[i]) names[i] = rule(i);
        for (std::size_t i = 0; i < n; ++i) {
            shared[i] = false;
            for (std::size_t j = 0; j < n; ++j) shared[i] = shared[i] || (j != i && names[j] == names[i]);
        }
    }
    return names;
}

std::vector<RunRecord> playSweep(const SweepPlan& plan, const std::vector<std::unique_ptr<game::RunFiles>>& levels, int jobs) {
    std::vector<RunRecord> records;
    for (int l = 0; l < static_cast<int>(plan.levels.size()); ++l)
        for (int r = plan.shard; r < plan.runs; r += plan.shards) records.push_back({l, r, {}});
    const auto started = std::chrono::steady_clock::now();
    std::atomic<std::size_t> next{0}, done{0};
    auto worker = [&] {
        for (std::size_t i; (i = next.fetch_add(1)) < records.size();) {
            RunRecord& rec = records[i];
            rec.line = playOne(*levels[static_cast<std::size_t>(rec.level)], plan.levels[static_cast<std::size_t>(rec.level)],
                               rec.run, runSeed(plan.seed, rec.run), plan.ticks, plan.players);
            done.fetch_add(1);
        }
    };
    std::vector<std::thread> threads;
    for (int t = 1; t < std::max(1, jobs); ++t) threads.emplace_back(worker);
    Progress progress(records.size());
    std::thread mine(worker);  // this thread reports progress while the others and `mine` play
    while (done.load() < records.size()) {
        progress.show(done.load(), false);
        std::this_thread::sleep_for(std::chrono::milliseconds(250));
    }
    mine.join();
    for (std::thread& t : threads) t.join();
    progress.show(done.load(), true);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    std::fprintf(stderr, "sweep: %zu runs in %.1f s on %d job%s: %.2f runs/s\n", records.size(), seconds, std::max(1, jobs),
                 jobs > 1 ? "s" : "", seconds > 0 ? static_cast<double>(records.size()) / seconds : 0.0);
    return records;
}

}  // namespace deixis::app
