// A `deixis play` session: the run, its inputs, recording, live editing, and what it writes at the end.
#pragma once

#include <array>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "files/files.hpp"
#include "files/watch.hpp"
#include "input/autopilot.hpp"
#include "input/input_script.hpp"
#include "render/scene.hpp"
#include "replay/replay_run.hpp"
#include "sim/live_files.hpp"
#include "sim/simulation.hpp"

namespace deixis::render {
class RenderContext;
class Renderer;
}  // namespace deixis::render
namespace deixis::audio {
class GameAudio;
}

namespace deixis::app {

struct PlayOptions {
    std::string levelPath = "levels/tutorial.lvl";
    bool headless = false;
    bool autopilot = false;
    bool watch = false;  // live editing (always on in a window)
    std::optional<std::uint32_t> ticks;
    std::string recordPath, screenshotPath, statsPath, inputPath;
    int threads = 1;
    bool overlay = false;  // F1 overlay on from the start (window) / drawn into the screenshot (headless)
    std::optional<std::uint64_t> seed;
    std::vector<std::string> trace;  // --trace NPC_ID FILE
    int players = 1;                 // --players N: heroes in play (1..4)
    std::uint32_t piloted = 0;       // with autopilot: which players it drives (bit p-1); 0 = every one
    bool mute = false;   // --mute: sound starts muted (M toggles)
    bool audio = false;  // --audio: headless with sound, paced by the audio device's clock
    // The arcade shell (arcade.hpp): a campaign, and where high scores go.
    bool levelGiven = false;             // a LEVEL on the command line (else a window opens the title screen)
    std::optional<std::string> campaign;  // --campaign [FILE] ("" = the shipped one)
    std::string scoresPath;              // --scores FILE: the table a headless or recorded run may write
    std::string name = "BOT";            // --name: the three letters a headless run's score goes under
};

/// Where the hero's input comes from each tick: the keyboard (window only), the autopilot or a script.
enum class InputSource { Keyboard, Autopilot, Script };

/// The live-editing panel's lines for `problems` (errors red, warnings amber), the first few of them.
void addProblems(const std::vector<ai::Diagnostic>& problems, render::Hud& hud);

/// The keys a player holds this tick (the window samples them; headless runs hold none).
struct HeldKeys {
    bool left = false, right = false, up = false, down = false, fire = false, use = false;
};
/// What every player holds this tick, player 1 first.
using PlayerKeys = std::array<HeldKeys, game::kMaxPlayers>;

/// One play session. The simulation is rebuilt on restart (R) and when a saved level reloads; brains
/// saved while it runs are swapped in between two ticks. Everything here runs in the app's loop, never
/// inside a tick.
class PlaySession {
public:
    /// `warnings` are the start-up load's: shown in the live-editing panel until their file is saved again.
    PlaySession(std::unique_ptr<game::RunFiles> files, PlayOptions options, InputSource source, game::InputScript script,
                const std::vector<ai::Diagnostic>& warnings = {});
    ~PlaySession();

    /// --trace NPC_ID FILE; false with the reason printed when it cannot be set up.
    bool openTrace();
    /// A fresh simulation at tick 0 (R). A recording starts over with it.
    void restart();
    /// One tick on the session's input sources (`keys` for the players on the keyboard).
    void step(const PlayerKeys& keys);
    /// Whether the autopilot drives player `player` (0-based). Never a player who joined mid-level.
    bool piloted(int player) const;
    /// A player joins mid-level (a controller's Start with no free player): game::Simulation::joinPlayer,
    /// and a recording records the join. Returns the new player (0-based) or -1 (four play, the run
    /// is decided or at tick 0, or no free floor next to player 1).
    int joinPlayer();
    /// Live editing: checks the watched files and applies what changed (between two ticks). Every save
    /// prints one line: `reloaded FILE at tick N` or `FILE: unchanged ...` on stdout, or its diagnostics
    /// and `FILE: not reloaded ...` on stderr. No-op unless watching.
    void pollEdits();
    /// Writes the replay and stats (once, at the end). Returns an exit code.
    int finish();
    /// One line: level, mode, ticks, outcome, score, health, final hash.
    void printSummary(const char* mode) const;

    /// Scene of the current state for drawing, with the live-editing panel and notice filled in.
    void buildScene(render::Scene& scene) const;
    /// Draws the current frame (overlay when `overlay`) into `ctx` and writes it as a PNG. false + a
    /// printed reason on failure.
    bool writeFrame(render::RenderContext& ctx, render::Renderer& renderer, bool overlay, const std::string& path) const;
    /// The path of an on-demand screenshot (F12, SIGUSR1): next to --screenshot, with the tick.
    std::string shotPath() const;

    /// Sound: each finished tick's events go to `audio` (null: silent). Not owned.
    void setAudio(audio::GameAudio* audio) { audio_ = audio; }
    audio::GameAudio* audio() const { return audio_; }

    const game::Simulation& sim() const { return *sim_; }
    const PlayOptions& options() const { return options_; }
    InputSource source() const { return source_; }
    bool watching() const { return watcher_ != nullptr; }
    bool ended() const { return sim_->outcome() != game::Outcome::Running; }

private:
    game::TickInput nextInput(int player, const HeldKeys& keys);
    void apply(const game::Edit& edit);
    void endRecording(const std::string& why);

    PlayOptions options_;
    InputSource source_;
    game::InputScript script_;
    std::unique_ptr<game::LiveFiles> live_;
    std::unique_ptr<game::FileWatcher> watcher_;
    std::unique_ptr<game::Simulation> sim_;
    std::unique_ptr<game::Recorder> recorder_;
    game::LineFile trace_;
    std::uint32_t traceEntity_ = 0;
    std::vector<game::AutopilotState> pilots_;  // one per player (used for the piloted ones)
    std::vector<game::InputCursor> cursors_;    // one per player (scripts)
    std::string notice_;           // last live-editing event, shown for a few seconds
    render::Tone noticeTone_ = render::Tone::Good;
    std::uint32_t noticeUntil_ = 0;  // session ticks
    std::uint64_t sessionTicks_ = 0;
    audio::GameAudio* audio_ = nullptr;
};

}  // namespace deixis::app
