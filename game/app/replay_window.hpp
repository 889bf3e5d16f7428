// `deixis replay FILE` in a window: a scrubbable replay (timeline, stepping, speeds, seeking) whose frames
// and minds come from a SeekServer; click a monster to read its mind and why.
#pragma once

#include <optional>
#include <string>

#include "replay/replay.hpp"
#include "scrub/seek_server.hpp"

namespace deixis::app {

struct ReplayWindowOptions {
    std::string file;
    bool overlay = false;    // F1 on from the start
    bool mute = false;
    bool paused = false;     // start paused at tick 0
    std::string panelJson;   // write the view's state (tick, monsters on screen, the clicked mind) here
    std::string screenshot;  // F12 writes the frame here (default replay_tick_N.png)
};

/// Runs the window until Esc or close (or, untouched, a little after the end). nullopt when no window
/// can open (the caller re-simulates headless instead).
std::optional<int> runReplayWindow(const ReplayWindowOptions& options, const game::Replay& replay,
                                   scrub::SeekServer& server);

}  // namespace deixis::app
