// `deixis play --campaign` headless: the levels in order with the autopilot, what carries between them, one line each.
#include <algorithm>
#include <cstdio>

#include "arcade.hpp"
#include "command.hpp"
#include "run_load.hpp"
#include "score_table.hpp"
#include "signals.hpp"

namespace deixis::app {

namespace {

constexpr std::uint32_t kUntimedLevelTicks = 36'000;  // a level without time_limit: 10 minutes at most

/// How long a headless campaign level may run: --ticks, else until its time limit decides it.
std::uint32_t levelTickCap(const PlayOptions& options, const game::Level& level) {
    if (options.ticks) return *options.ticks;
    const float limit = level.params.timeLimit;
    return limit > 0 ? static_cast<std::uint32_t>(limit * static_cast<float>(game::kTickRate)) + 1 : kUntimedLevelTicks;
}

}  // namespace

int carriedHealthOf(const game::Simulation& sim) {
    int best = 0;
    for (int p = 0; p < sim.players(); ++p) {
        const game::HeroView h = sim.world().hero(p);
        if (h.alive) best = std::max(best, static_cast<int>(h.health));
    }
    return best;
}

game::RunFilesLoad loadCampaignLevel(const game::Campaign& campaign, std::size_t index, int carriedHealth) {
    const game::CampaignLevel& entry = campaign.levels[index];
    game::RunFilesLoad load = game::loadRunFiles(entry.path);
    printDiagnostics(load.diagnostics, true);
    if (!load.files) {  // the campaign's line too, on the terminal and on the window's problem card
        load.diagnostics.push_back({campaign.file, entry.line, entry.col, ai::Severity::Error,
                                    "level " + std::to_string(index + 1) + " of " + std::to_string(campaign.levels.size()) + " (" +
                                        entry.entry + ") did not load: the campaign stops here"});
        std::fprintf(stderr, "%s\n", ai::format(load.diagnostics.back()).c_str());
        return load;
    }
    if (carriedHealth >= 0) {
        game::GameParams& params = load.files->level.params;
        params.heroHealth = game::carriedStartHealth(carriedHealth, params);
    }
    return load;
}

int playCampaignHeadless(const PlayOptions& options) {
    const std::string file = options.campaign->empty() ? game::shippedCampaignPath() : *options.campaign;
    game::CampaignLoad cl = game::loadCampaign(file);
    printDiagnostics(cl.diagnostics, true);
    if (!cl.campaign) return cl.exitCode;
    const game::Campaign& campaign = *cl.campaign;
    const std::size_t count = campaign.levels.size();
    std::array<std::int64_t, game::kMaxPlayers> carried{};
    int health = -1;
    std::uint64_t ticks = 0;
    std::size_t played = 0;
    std::string end = "completed";
    installStopSignals();
    for (std::size_t i = 0; i < count && !stopRequested(); ++i) {
        game::RunFilesLoad load = loadCampaignLevel(campaign, i, health);
        if (!load.files) return load.exitCode;
        PlayOptions levelOptions = options;
        levelOptions.levelPath = campaign.levels[i].path;
        const std::uint32_t cap = levelTickCap(levelOptions, load.files->level);
        PlaySession session(std::move(load.files), levelOptions, InputSource::Autopilot, {}, load.diagnostics);
        while (session.sim().tickCount() < cap && !session.ended() && !stopRequested()) session.step({});
        const game::Simulation& sim = session.sim();
        const game::Outcome outcome = sim.outcome();
        const std::int64_t levelScore = sim.world().hero().score;
        for (int p = 0; p < sim.players(); ++p) carried[static_cast<std::size_t>(p)] += sim.world().hero(p).score;
        ticks += sim.tickCount();
        ++played;
        health = carriedHealthOf(sim);
        std::printf("campaign level %zu/%zu %s: %s, score %lld (total %lld), health %d, %u ticks\n", i + 1, count,
                    levelOptions.levelPath.c_str(), game::outcomeName(outcome), static_cast<long long>(levelScore),
                    static_cast<long long>(carried[0]), sim.world().hero().health, sim.tickCount());
        std::fflush(stdout);
        if (outcome != game::Outcome::Completed) {
            end = outcome == game::Outcome::Running ? "stopped undecided" : game::outcomeName(outcome);
            break;
        }
    }
    if (stopRequested() && end == "completed" && played < count) end = "stopped";
    std::printf("campaign %s: %s, %zu/%zu levels, score %lld, %llu ticks\n", campaign.file.c_str(), end.c_str(), played, count,
                static_cast<long long>(carried[0]), static_cast<unsigned long long>(ticks));
    if (!options.scoresPath.empty())
        saveScore(options.scoresPath, campaignTableKey(campaign.name),
                  {scores::arcadeName(options.name), carried[0], ticks, todayUtc()});
    return kExitOk;
}

}  // namespace deixis::app
