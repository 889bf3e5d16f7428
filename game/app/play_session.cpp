// The play session: restarting, stepping, recording, live edits, the frame and what it writes at the end.
#include "play_session.hpp"

#include <cstdlib>
#include <filesystem>

#include "check_watch.hpp"
#include "command.hpp"
#include "play_loops.hpp"
#include "run_report.hpp"
#include "audio/game_audio.hpp"
#include "files/dirs.hpp"
#include "files/files.hpp"
#include "render/context.hpp"
#include "render/npc_overlay.hpp"
#include "render/renderer.hpp"
#include "render/screenshot.hpp"

namespace deixis::app {

namespace {

constexpr std::uint32_t kNoticeTicks = 180;   // a live-editing notice stays up 3 s
constexpr std::size_t kPanelProblems = 6;     // the error panel shows the first few problems

}  // namespace

PlaySession::PlaySession(std::unique_ptr<game::RunFiles> files, PlayOptions options, InputSource source,
                         game::InputScript script, const std::vector<ai::Diagnostic>& warnings)
    : options_(std::move(options)), source_(source), script_(std::move(script)),
      live_(std::make_unique<game::LiveFiles>(std::move(files), options_.seed, warnings)) {
    if (options_.watch) {
        watcher_ = std::make_unique<game::FileWatcher>(live_->watched());
        std::printf("%s: a save reloads it\n", watchingLine(*watcher_).c_str());
        std::fflush(stdout);
    }
    restart();
}

PlaySession::~PlaySession() = default;

bool PlaySession::openTrace() {
    if (options_.trace.empty()) return true;
    const std::string& id = options_.trace[0];
    char* end = nullptr;
    const unsigned long entity = std::strtoul(id.c_str(), &end, 10);
    if (id.empty() || *end != '\0' || entity > 0xffffffffUL) {
        std::fprintf(stderr, "deixis play: --trace expects an NPC id (entity index), not '%s'\n", id.c_str());
        return false;
    }
    traceEntity_ = static_cast<std::uint32_t>(entity);
    std::string why;
    if (!trace_.open(options_.trace[1], &why)) {
        std::fprintf(stderr, "%s\n", why.c_str());
        return false;
    }
    return true;
}

void PlaySession::restart() {
    const game::RunFiles& files = live_->files();
    game::NpcOptions npcOptions;
    npcOptions.threads = options_.threads;  // any count gives the same hashes: recordings do not store it
    sim_ = std::make_unique<game::Simulation>(files.level, files.brains, npcOptions, options_.players);
    // A restart while recording starts the recording over: the file holds the last attempt, the one a
    // replay can reproduce from tick 0.
    recorder_ = options_.recordPath.empty()
                    ? nullptr
                    : std::make_unique<game::Recorder>(*sim_, files, game::replayLevelPath(files.levelFound, options_.recordPath));
    if (recorder_) recorder_->nameBrainsFrom(options_.recordPath);
    // --seed seeds the autopilot's play style too: `play --seed X` replays run X of a sweep.
    pilots_.clear();
    cursors_.clear();
    for (int player = 0; player < sim_->players(); ++player) {
        pilots_.push_back(game::AutopilotState::forPlayer(options_.seed, player));
        cursors_.emplace_back(script_.runsOf(player));
    }
}

int PlaySession::joinPlayer() {
    const int player = sim_->joinPlayer();
    if (player < 0) return -1;
    if (recorder_) recorder_->playerJoined(*sim_);
    static const std::vector<game::InputRun> kNoScript;  // a joined player's input is its controller's
    pilots_.push_back(game::AutopilotState::forPlayer(options_.seed, player));
    cursors_.emplace_back(player < script_.players() ? script_.runsOf(player) : kNoScript);
    return player;
}

bool PlaySession::piloted(int player) const {
    if (player >= options_.players) return false;  // joined mid-level: a controller plays it
    if (options_.piloted != 0) return (options_.piloted >> player) & 1u;
    return source_ == InputSource::Autopilot;
}

game::TickInput PlaySession::nextInput(int player, const HeldKeys& k) {
    const auto p = static_cast<std::size_t>(player);
    if (piloted(player)) return game::autopilot(sim_->world(), pilots_[p], player);
    if (source_ == InputSource::Script) return cursors_[p].next();
    if (source_ != InputSource::Keyboard) return {};  // a player the autopilot leaves alone headless stands
    game::TickInput in;
    const int dx = static_cast<int>(k.right) - static_cast<int>(k.left);
    const int dy = static_cast<int>(k.up) - static_cast<int>(k.down);
    // TickInput directions counter-clockwise from east; index [dy + 1][dx + 1].
    constexpr std::uint8_t kDir[3][3] = {{6, 7, 8}, {5, 0, 1}, {4, 3, 2}};
    in.move = kDir[dy + 1][dx + 1];
    if (k.fire) in.buttons |= game::TickInput::kFire;
    if (k.use) in.buttons |= game::TickInput::kUse;
    return in;
}

void PlaySession::step(const PlayerKeys& keys) {
    ++sessionTicks_;
    game::PlayerInputs raw{};
    for (int player = 0; player < sim_->players(); ++player)
        raw[static_cast<std::size_t>(player)] = nextInput(player, keys[static_cast<std::size_t>(player)]);
    if (audio_) audio_->beforeTick(sim_->tickCount());  // paced (headless --audio): keeps time with the device
    if (recorder_) {
        sim_->tickPlayers(recorder_->pushPlayers(raw));  // the simulation plays the quantized input that is stored
        recorder_->afterTick(*sim_);
    } else {
        sim_->tickPlayers(raw);
    }
    // Sound hears the tick once it is over, as every other reader of events does (see "One tick").
    if (audio_) audio_->afterTick(sim_->world());
    // --trace: one JSON line per tick while the NPC is alive (its working memory, masks, goals, behaviors).
    if (trace_.isOpen()) {
        const std::string line = sim_->npcs().traceJson(sim_->world(), traceEntity_);
        if (!line.empty()) trace_.writeLine("{\"tick\":" + std::to_string(sim_->tickCount()) + ",\"npc\":" + line + "}");
    }
}

void PlaySession::pollEdits() {
    if (!watcher_) return;
    for (const std::string& path : watcher_->poll()) apply(live_->reload(path));
}

void PlaySession::endRecording(const std::string& why) {
    if (!recorder_) return;
    std::string error;
    const std::vector<std::uint8_t> bytes = recorder_->finish(*sim_);
    if (!game::writeFile(options_.recordPath, bytes, &error)) std::fprintf(stderr, "%s\n", error.c_str());
    else
        std::printf("recording %s ended at tick %u: %s (a replay cannot reproduce a live edit; the next restart "
                    "records again)\n",
                    options_.recordPath.c_str(), sim_->tickCount(), why.c_str());
    recorder_.reset();
}

void PlaySession::apply(const game::Edit& edit) {
    for (const ai::Diagnostic& d : edit.diagnostics) std::fprintf(stderr, "%s\n", ai::format(d).c_str());
    const std::uint32_t tick = sim_->tickCount();
    const std::string name = std::filesystem::path(edit.file).filename().string();
    std::size_t warnings = 0;
    for (const ai::Diagnostic& d : edit.diagnostics) warnings += d.severity == ai::Severity::Warning;
    const std::string warned = warnings == 0 ? "" : " (" + std::to_string(warnings) + " warning" + (warnings == 1 ? "" : "s") + ")";
    switch (edit.kind) {
        case game::EditKind::Unchanged:
            // One line per save even when nothing changes: after a broken save, the terminal must not
            // keep saying "not reloaded" once the file is back to what runs.
            if (edit.wasBroken) {
                std::printf("%s: back to the running version at tick %u (nothing to reload)\n", edit.file.c_str(), tick);
                notice_ = name + " is back to the running version";
            } else {
                std::printf("%s: unchanged at tick %u (the same bytes as the running version)\n", edit.file.c_str(), tick);
                notice_ = name + " unchanged";
            }
            noticeTone_ = render::Tone::Good;
            break;
        case game::EditKind::Invalid:
            std::fprintf(stderr, "%s: not reloaded: keeping the last good version (tick %u)\n", edit.file.c_str(), tick);
            notice_ = "error in " + name;
            noticeTone_ = render::Tone::Error;
            break;
        case game::EditKind::BrainReloaded:
            endRecording(edit.file + " reloaded");
            sim_->replaceBrains(edit.brains);
            std::printf("reloaded %s at tick %u%s\n", edit.file.c_str(), tick, warned.c_str());
            notice_ = "reloaded " + name + warned;
            noticeTone_ = warnings ? render::Tone::Warning : render::Tone::Good;
            break;
        case game::EditKind::LevelReloaded: {
            restart();
            const std::size_t before = watcher_->paths().size();
            watcher_->watch(live_->watched());  // the level may name other brains now
            std::printf("reloaded %s at tick %u (level restarted)%s\n", edit.file.c_str(), tick, warned.c_str());
            if (watcher_->paths().size() != before) std::printf("%s\n", watchingLine(*watcher_).c_str());
            notice_ = "reloaded " + name + warned;
            noticeTone_ = warnings ? render::Tone::Warning : render::Tone::Good;
            break;
        }
    }
    std::fflush(stdout);
    noticeUntil_ = static_cast<std::uint32_t>(sessionTicks_) + kNoticeTicks;
}

void addProblems(const std::vector<ai::Diagnostic>& problems, render::Hud& hud) {
    for (std::size_t i = 0; i < problems.size() && i < kPanelProblems; ++i)
        hud.problems.push_back({ai::format(problems[i]),
                                problems[i].severity == ai::Severity::Error ? render::Tone::Error : render::Tone::Warning});
    if (problems.size() > kPanelProblems)
        hud.problems.push_back({"... and " + std::to_string(problems.size() - kPanelProblems) + " more (see the terminal)",
                                render::Tone::Warning});
}

void PlaySession::buildScene(render::Scene& scene) const {
    render::buildScene(sim_->world(), scene);
    addProblems(live_->problems(), scene.hud);
    if (sessionTicks_ < noticeUntil_) {
        scene.hud.notice = notice_;
        scene.hud.noticeTone = noticeTone_;
    }
}

bool PlaySession::writeFrame(render::RenderContext& ctx, render::Renderer& renderer, bool overlay,
                             const std::string& path) const {
    render::Scene scene;
    buildScene(scene);
    if (overlay) render::drawNpcOverlay(*sim_, renderer);
    renderer.draw(scene, ctx.width(), ctx.height(), {});
    return saveFramebuffer(ctx, path);
}

bool saveFramebuffer(render::RenderContext& ctx, const std::string& path) {
    const render::Image image = render::readFramebuffer(ctx.gl(), ctx.width(), ctx.height());
    std::string error;
    if (!render::writePng(path, image, &error)) {
        std::fprintf(stderr, "%s\n", error.c_str());
        return false;
    }
    return true;
}

std::string PlaySession::shotPath() const {
    std::string base = options_.screenshotPath.empty() ? game::ownOutputPath(game::OwnOutput::Picture, "shot.png")
                                                       : options_.screenshotPath;
    if (base.size() > 4 && base.compare(base.size() - 4, 4, ".png") == 0) base.resize(base.size() - 4);
    return base + "-tick" + std::to_string(sim_->tickCount()) + ".png";
}

int PlaySession::finish() {
    std::string error;
    if (recorder_) {
        const std::vector<std::uint8_t> bytes = recorder_->finish(*sim_);
        if (!game::writeFile(options_.recordPath, bytes, &error)) {
            std::fprintf(stderr, "%s\n", error.c_str());
            return kExitUsage;
        }
        recorder_.reset();
    }
    if (!options_.statsPath.empty() && !game::writeFile(options_.statsPath, runReport(*sim_).dump(2) + "\n", &error)) {
        std::fprintf(stderr, "%s\n", error.c_str());
        return kExitUsage;
    }
    return kExitOk;
}

void PlaySession::printSummary(const char* mode) const {
    const game::World& w = sim_->world();
    const game::HeroView hero = w.hero();
    std::printf("play %s (%s): %u ticks, outcome %s, score %d, health %d, final hash 0x%016llx\n",
                options_.levelPath.c_str(), mode, w.tickCount(), game::outcomeName(w.outcome()), hero.score,
                hero.health, static_cast<unsigned long long>(sim_->lastHash()));
    for (int player = 1; player < w.players(); ++player) {
        const game::HeroView h = w.hero(player);
        std::printf("  player %d: score %d, health %d%s\n", player + 1, h.score, h.health, h.alive ? "" : " (dead)");
    }
}

}  // namespace deixis::app
