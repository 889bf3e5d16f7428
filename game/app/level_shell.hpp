// What wraps a level in the window: the pause menu (P or Esc), a campaign's carried score, the card at the level's end.
#pragma once

#include <SDL2/SDL.h>

#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "shell/menu_input.hpp"
#include "play_session.hpp"
#include "shell/menu.hpp"

namespace deixis::render {
struct Scene;
}

namespace deixis::app {

/// The hooks playWindow calls (play_loops.hpp).
class LevelShell {
public:
    virtual ~LevelShell() = default;
    /// Every event, first; true when the shell took it (the level's loop then ignores it).
    virtual bool event(const SDL_Event& ev) = 0;
    /// A controller's Start on a claimed controller.
    virtual void pause() = 0;
    /// Whether the level stands still this frame.
    virtual bool holding() const = 0;
    /// Draws over the frame: menus, the carried score.
    virtual void decorate(render::Scene& scene) = 0;
    /// Whether the level's loop ends now.
    virtual bool finished() = 0;
};

/// How a level left the window.
enum class LevelExit { Playing, Ended, QuitToTitle, QuitGame };

/// What the level is to the shell: its place in a campaign, what carries into it.
struct LevelFrame {
    std::string label;                                  // "LEVEL 2/3" in a campaign, else empty
    std::array<std::int64_t, game::kMaxPlayers> carried{};  // score carried in, per player
    bool campaign = false;                              // a win goes on to the next level by itself
};

/// The arcade's level shell. P or Esc opens the pause menu: Resume, Restart level, Quit to title (Q in
/// it quits the game at once). A decided level shows a card with the score; Enter (or, for a won
/// campaign level, 3 s) goes on. Each change prints a `ui ...` line on stdout, and pausing and resuming
/// print `paused at tick N` / `resumed at tick N` as before.
class PauseMenuShell : public LevelShell {
public:
    PauseMenuShell(PlaySession& session, LevelFrame frame);
    bool event(const SDL_Event& ev) override;
    void pause() override;
    bool holding() const override { return menu_.has_value(); }
    void decorate(render::Scene& scene) override;
    bool finished() override;
    LevelExit exit() const { return exit_; }
    /// Player `p`'s score: carried in plus this level's.
    std::int64_t total(int p) const;

private:
    void open();
    void close();
    void choose();
    bool endKey(const SDL_Event& ev);

    PlaySession& session_;
    LevelFrame frame_;
    game::MenuInput input_;
    std::optional<game::Menu> menu_;
    LevelExit exit_ = LevelExit::Playing;
    Uint64 endedAt_ = 0;  // SDL_GetTicks64() + 1 when the level was first seen decided, 0 before
};

/// Prints one `ui SCREEN: item | item | ...` line (what the tests of the window read) and flushes.
void traceScreen(const std::string& screen, const game::Menu* menu = nullptr);

}  // namespace deixis::app
