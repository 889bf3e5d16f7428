// The arcade in a window (private to the app): the screens' loops (title_screen.cpp) and the flows between them (arcade.cpp).
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "arcade.hpp"
#include "level_shell.hpp"
#include "shell/menu_input.hpp"
#include "render/gamepads.hpp"
#include "render/renderer.hpp"
#include "shell/campaign.hpp"
#include "shell/menu.hpp"

namespace deixis::app {

/// Where a screen or a flow leads: on (a choice was made), back to the screen before, or out of the game.
enum class Flow { Chosen, Back, Quit };

class Arcade {
public:
    Arcade(const PlayOptions& options, render::RenderContext& ctx, audio::GameAudio* sound);
    ~Arcade();
    bool ok() const { return renderer_ != nullptr; }
    int exitCode() const { return rc_; }

    // --- flows (arcade.cpp) ---
    /// The title screen until Quit; with `start` Campaign the shipped (or --campaign) campaign first.
    void run(ArcadeStart start);
    /// One level in the window under the pause menu; how it left.
    LevelExit playOne(PlaySession& session, const LevelFrame& frame);
    /// After a decided game: name entry when `score` makes table `key`, the save, the table shown.
    Flow offerScore(const std::string& key, std::int64_t score, std::uint64_t ticks);

private:
    Flow title();
    Flow chooseLevel();
    Flow playSingle(const std::string& path);
    Flow campaign(const std::string& file);
    Flow campaignLevels(const game::Campaign& campaign);
    std::unique_ptr<PlaySession> session(std::unique_ptr<game::RunFiles> files, const std::string& path,
                                         const std::vector<ai::Diagnostic>& warnings);

    // --- screens (title_screen.cpp) ---
    /// What a screen does with a key: nullopt to stay, a Flow to leave with.
    using KeyHandler = std::function<std::optional<Flow>(game::MenuKey)>;
    /// Shows `card` (refilled by `fill` each frame) until `onKey` leaves; Quit when the window closes.
    Flow screen(const std::function<void(render::HudMenu&)>& fill, const KeyHandler& onKey);
    /// A menu: Up/Down choose, Enter picks (Chosen, menu.selected()), Esc goes back.
    Flow menuScreen(const std::string& ui, game::Menu& menu, const std::vector<render::HudLine>& lines, const std::string& footer,
                    bool banner = false);
    Flow highScores(std::string focusKey = {}, int highlight = -1);
    Flow controls();
    /// Arcade name entry; the three letters, or nullopt when the window closed.
    std::optional<std::string> enterName(const std::string& key, std::int64_t score);
    /// A level or campaign that did not load: its problems, then `items` (Chosen with the item picked).
    Flow problems(const std::string& title, const std::vector<ai::Diagnostic>& diagnostics, game::Menu& menu);
    void screenshot(const std::string& ui);

    PlayOptions options_;
    render::RenderContext& ctx_;
    audio::GameAudio* sound_;
    std::unique_ptr<render::Renderer> renderer_;
    render::Gamepads pads_;
    game::MenuInput input_;
    render::Scene scene_;
    // The still picture behind the menus: the tutorial at tick 0 (none when it does not load).
    std::unique_ptr<game::RunFiles> backdropFiles_;
    std::unique_ptr<game::Simulation> backdrop_;
    std::string scoresPath_;  // empty: this run leaves the high scores alone
    std::string levelsDir_;
    int rc_ = 0;
};

}  // namespace deixis::app
