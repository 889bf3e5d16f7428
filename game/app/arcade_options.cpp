// The arcade's options on `deixis play`: --campaign [FILE], --scores FILE, --name NAME, and what they exclude.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <filesystem>

#include "arcade.hpp"
#include "command.hpp"

namespace deixis::app {

namespace {
std::string gCampaignArg;  // --campaign's value (CLI11 binds a plain string; checkArcadeOptions reads it)
}

void addArcadeOptions(CLI::App& cli, PlayOptions& opt) {
    cli.add_option("--campaign", gCampaignArg,
                   "[FILE] play a campaign: its levels in order, score and health carried (default levels/campaign.txt)")
        ->expected(0, 1);
    cli.add_option("--scores", opt.scoresPath,
                   "high-score table FILE (JSON); headless and recorded runs write one only when given (a window: "
                   "$XDG_DATA_HOME/deixis/scores.json)");
    cli.add_option("--name", opt.name, "the three letters a headless run's high score goes under (default BOT)");
}

std::optional<int> checkArcadeOptions(const CLI::App& cli, PlayOptions& opt) {
    if (cli.get_option("--campaign")->count() == 0) return std::nullopt;
    opt.campaign = gCampaignArg;
    if (game::isLevelFileName(gCampaignArg)) {  // its map lines would each be a campaign error
        std::fprintf(stderr, "deixis play: --campaign takes a campaign file (one level a line), not the level '%s': "
                             "deixis play LEVEL plays one\n", gCampaignArg.c_str());
        return kExitUsage;
    }
    const char* why = opt.levelGiven            ? "give a LEVEL or --campaign, not both"
                      : !opt.recordPath.empty() ? "--record"
                      : !opt.inputPath.empty()  ? "--input"
                      : !opt.statsPath.empty()  ? "--stats"
                      : !opt.trace.empty()      ? "--trace"
                                                : nullptr;
    if (!why) return std::nullopt;
    if (opt.levelGiven) std::fprintf(stderr, "deixis play: %s (try deixis play --help)\n", why);
    else std::fprintf(stderr, "deixis play: %s takes one level, --campaign plays several: play the level alone\n", why);
    return kExitUsage;
}

std::string levelTitle(const std::string& name, const std::string& path) {
    return name.empty() ? std::filesystem::path(path).filename().string() : name;
}

}  // namespace deixis::app
