// The two ways `deixis play` runs a session: in a window, or headless.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "play_session.hpp"

namespace deixis::render {
class RenderContext;
}

namespace deixis::app {

/// What wraps a level in the window (the arcade shell: pause menu, a campaign's carried score, what
/// follows the end); see level_shell.hpp.
class LevelShell;

/// The window loop: keys (arrows/WASD, space, E, P, R, F1, F12, Esc), clicks, live editing, 60 Hz.
/// With a `shell`, every event goes to it first, it holds the level still while its menus are up,
/// draws over each frame and says when the loop ends (Esc and P then open its pause menu).
int playWindow(PlaySession& session, render::RenderContext& ctx, LevelShell* shell = nullptr);

/// Headless: as fast as possible to the tick count (then the screenshot); with --watch, paced at 60
/// ticks per second of real time with live editing, until --ticks of real time or SIGINT/SIGTERM.
int playHeadless(PlaySession& session, std::uint32_t ticks);

/// A watched start (a window, or --watch) whose files do not load: shows their problems (the terminal,
/// and a panel over the level standing still: in the window, or a PNG on SIGUSR1 headless), watches
/// every file the load tried, and loads again on each save. The files once they load (`warnings` set to
/// that load's), or null when stopped first (Esc, the window closed, SIGINT/SIGTERM).
std::unique_ptr<game::RunFiles> waitForValidFiles(const PlayOptions& options, game::RunFilesLoad failed,
                                                  render::RenderContext* window, std::vector<ai::Diagnostic>& warnings);

/// Writes what the context shows now as a PNG; false with the reason printed.
bool saveFramebuffer(render::RenderContext& ctx, const std::string& path);

}  // namespace deixis::app
