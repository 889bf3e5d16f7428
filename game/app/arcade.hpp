// The arcade shell around `deixis play`: a campaign headless or in the window, the title screen and its menus.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "play_session.hpp"
#include "shell/campaign.hpp"

namespace CLI {
class App;
}
namespace deixis::render {
class RenderContext;
}
namespace deixis::audio {
class GameAudio;
}

namespace deixis::app {

/// --campaign [FILE], --scores FILE, --name NAME on `deixis play`.
void addArcadeOptions(CLI::App& cli, PlayOptions& options);
/// After parsing: sets options.campaign; an exit code (with the reason printed) for combinations that
/// cannot work (a LEVEL and --campaign; --campaign with the one-level --record, --input, --stats, --trace).
std::optional<int> checkArcadeOptions(const CLI::App& cli, PlayOptions& options);
/// A level's table name: its `name`, else its file name.
std::string levelTitle(const std::string& name, const std::string& path);

/// `play --campaign [FILE] --headless`: every level with the autopilot, in order, while they are won;
/// one line per level (outcome, score, ticks) and an end line on stdout. Exit code 0 once the campaign
/// has been played (won or lost); 1 or 2 (invalid or unreadable) when the campaign file or one of its
/// levels does not load, its diagnostics printed first.
int playCampaignHeadless(const PlayOptions& options);

/// What the window opens on: the title screen, or the campaign (--campaign in a window).
enum class ArcadeStart { Title, Campaign };
/// The arcade in a window: the title screen (Start campaign, Choose level, High scores, Controls, Quit)
/// and everything it leads to, until Quit or the window closes. Exit code 0, or a level's finish() error.
int playArcade(const PlayOptions& options, render::RenderContext& ctx, ArcadeStart start);

/// `deixis play LEVEL` in a window: the level under the pause menu, then its high score (name entry)
/// and the title screen, unless a bounded run (--ticks) or Q / the window closing ended it.
int playLevelWindow(PlaySession& session, render::RenderContext& ctx, audio::GameAudio* sound);

/// A campaign's level read and compiled, with the carried health (carriedStartHealth) as its
/// hero_health when `carriedHealth` >= 0. The level's diagnostics, and on failure one line naming the
/// campaign line, are printed.
game::RunFilesLoad loadCampaignLevel(const game::Campaign& campaign, std::size_t index, int carriedHealth);

/// The healthiest living hero's health at the end of a level (what carries into the next).
int carriedHealthOf(const game::Simulation& sim);

}  // namespace deixis::app
