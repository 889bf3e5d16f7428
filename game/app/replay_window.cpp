// The scrubbable replay window: frames from the seek server, a timeline, keys to step and seek, speeds,
// click-to-inspect with the mind and `why` of the clicked monster at the tick shown.
#include "replay_window.hpp"

#include <SDL2/SDL.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>
#include <memory>
#include <sstream>

#include "cli/exit_codes.hpp"
#include "files/files.hpp"
#include "mind_panel.hpp"
#include "play_sound.hpp"
#include "render/context.hpp"
#include "render/renderer.hpp"
#include "render/screenshot.hpp"
#include "timeline.hpp"

namespace deixis::app {

namespace {

constexpr double kSpeeds[] = {0.125, 0.25, 0.5, 1, 2, 4, 8, 16};
constexpr int kNormalSpeed = 3;
constexpr std::uint32_t kCacheRadius = 2400;  // frames kept either side of the playhead (~25 MB on the dungeon)

struct View {
    std::uint32_t at = 0;    // the tick shown (or about to be, once its frame arrives)
    bool playing = true;
    int speed = kNormalSpeed;
    double ticksDue = 0;     // playback's fractional ticks
    bool overlay = false;
    bool touched = false;    // any key or click: the window then stays open at the end
    bool quit = false;
    bool shot = false;
    std::optional<std::uint32_t> selected;
    int panelScroll = 0;
    std::map<std::uint32_t, scrub::Frame> frames;
    std::uint32_t streamFrom = 0, streamCount = 0;  // the frame request in flight
    bool streamOpen = false;
    std::optional<scrub::Mind> mind;
    bool mindPending = false;
    std::uint32_t mindTick = 0, mindNpc = 0;  // what the pending or last mind request asked
    std::string lastError;
};

void seek(View& v, std::int64_t tick, std::uint32_t total) {
    v.at = static_cast<std::uint32_t>(std::clamp<std::int64_t>(tick, 0, total));
    v.ticksDue = 0;
    v.touched = true;
}

void onKey(View& v, const SDL_KeyboardEvent& k, std::uint32_t total, audio::GameAudio* sound) {
    const bool shift = (k.keysym.mod & KMOD_SHIFT) != 0;
    const std::int64_t at = v.at;
    v.touched = v.touched || k.keysym.sym != SDLK_ESCAPE;
    switch (k.keysym.sym) {
        case SDLK_ESCAPE: v.quit = true; break;
        case SDLK_SPACE: v.playing = !v.playing, v.ticksDue = 0; break;
        case SDLK_LEFT:
            if (shift) seek(v, at - 60, total);
            else if (!v.playing) seek(v, at - 1, total);
            break;
        case SDLK_RIGHT:
            if (shift) seek(v, at + 60, total);
            else if (!v.playing) seek(v, at + 1, total);
            break;
        case SDLK_PAGEUP: seek(v, at - 600, total); break;
        case SDLK_PAGEDOWN: seek(v, at + 600, total); break;
        case SDLK_HOME: seek(v, 0, total); break;
        case SDLK_END: seek(v, total, total); break;
        case SDLK_LEFTBRACKET: v.speed = std::max(0, v.speed - 1); break;
        case SDLK_RIGHTBRACKET: v.speed = std::min(static_cast<int>(std::size(kSpeeds)) - 1, v.speed + 1); break;
        case SDLK_F1: v.overlay = !v.overlay; break;
        case SDLK_F12: v.shot = true; break;
        default:
            if (!k.repeat) handleSoundKey(sound, k.keysym.sym, v.at);
    }
}

/// Window coordinates -> drawable pixels (high-DPI).
render::Point toPixels(const SDL_MouseButtonEvent& b, render::RenderContext& ctx) {
    int winW = 1, winH = 1;
    SDL_GetWindowSize(SDL_GetWindowFromID(b.windowID), &winW, &winH);
    return {static_cast<float>(b.x) * static_cast<float>(ctx.width()) / static_cast<float>(std::max(winW, 1)),
            static_cast<float>(b.y) * static_cast<float>(ctx.height()) / static_cast<float>(std::max(winH, 1))};
}

/// A click on the timeline seeks; elsewhere it picks the monster under it in the frame shown (or none).
void onClick(View& v, render::Point px, render::RenderContext& ctx, const render::Renderer& renderer,
             const scrub::Frame* shown, std::uint32_t total) {
    v.touched = true;
    const TimelineRect bar = timelineRect(ctx.width(), ctx.height());
    if (bar.contains(px.x, px.y)) {
        seek(v, timelineTick(bar, px.x, total), total);
        return;
    }
    if (!shown) return;
    const render::Point w = renderer.camera().screenToWorld(px);
    std::optional<std::uint32_t> best;
    float bestD2 = 1.0f;  // one metre, as in play (render::pickMonster)
    for (const scrub::MonsterSpot& m : shown->monsters) {
        const float d2 = (m.x - w.x) * (m.x - w.x) + (m.y - w.y) * (m.y - w.y);
        if (d2 < bestD2) bestD2 = d2, best = m.id;
    }
    v.selected = best;
    v.panelScroll = 0;
    v.mind.reset();
}

void handleEvents(View& v, render::RenderContext& ctx, const render::Renderer& renderer, const scrub::Frame* shown,
                  std::uint32_t total, audio::GameAudio* sound) {
    for (SDL_Event e; SDL_PollEvent(&e);) {
        if (e.type == SDL_QUIT) v.quit = true;
        if (e.type == SDL_KEYDOWN) onKey(v, e.key, total, sound);
        if (e.type == SDL_MOUSEBUTTONDOWN && e.button.button == SDL_BUTTON_LEFT)
            onClick(v, toPixels(e.button, ctx), ctx, renderer, shown, total);
        if (e.type == SDL_MOUSEWHEEL) v.panelScroll = std::max(0, v.panelScroll - 3 * e.wheel.y);
    }
}

/// Keeps the frames around the playhead coming: asks for the first missing one (and what playback will
/// need next) unless the stream in flight brings it; takes in what arrived; forgets far frames.
void supplyFrames(View& v, scrub::SeekServer& server, std::uint32_t total) {
    const auto ahead = static_cast<std::uint32_t>(v.playing ? kSpeeds[v.speed] * 60 * 2 : 0);
    std::optional<std::uint32_t> missing;
    for (std::uint32_t t = v.at; t <= std::min(total, v.at + ahead); ++t)
        if (!v.frames.count(t)) {
            missing = t;
            break;
        }
    const bool inFlight = missing && v.streamOpen && *missing >= v.streamFrom && *missing < v.streamFrom + v.streamCount;
    if (missing && !inFlight) {
        v.streamFrom = *missing;
        v.streamCount = std::max<std::uint32_t>(240, 2 * ahead);
        v.streamOpen = true;
        server.requestFrames(v.streamFrom, v.streamCount);
    }
    scrub::SeekServer::Received got;
    if (!server.pump(missing && !v.frames.count(v.at) ? 5 : 0, got)) v.lastError = "the seek processes ended";
    for (scrub::Frame& f : got.frames) v.frames[f.tick] = std::move(f);
    for (scrub::Mind& m : got.minds) {
        v.mind = std::move(m);
        v.mindPending = false;
    }
    if (got.framesEnded) v.streamOpen = false;
    if (!got.errors.empty()) v.lastError = got.errors.back(), v.mindPending = false, v.streamOpen = false;
    while (!v.frames.empty() && v.frames.begin()->first + kCacheRadius < v.at) v.frames.erase(v.frames.begin());
    while (!v.frames.empty() && v.frames.rbegin()->first > v.at + kCacheRadius) v.frames.erase(std::prev(v.frames.end()));
}

/// Playback: advances over the frames there are (never past one not yet arrived), playing their sounds.
void advance(View& v, double seconds, std::uint32_t total, audio::GameAudio* sound) {
    if (!v.playing) return;
    v.ticksDue += seconds * 60.0 * kSpeeds[v.speed];
    while (v.ticksDue >= 1.0 && v.at < total && v.frames.count(v.at + 1)) {
        ++v.at;
        v.ticksDue -= 1.0;
        if (sound && kSpeeds[v.speed] <= 2) sound->play(v.frames[v.at].cues);
    }
    if (v.ticksDue > 8.0) v.ticksDue = 8.0;  // a stall does not turn into a jump
}

/// Asks for the selected monster's mind at the tick shown, one request at a time.
void supplyMind(View& v, scrub::SeekServer& server) {
    if (!v.selected || v.mindPending) return;
    if (v.mind && v.mind->tick == v.at && v.mind->npc == *v.selected) return;
    if (!v.frames.count(v.at)) return;  // ask once the tick itself is shown
    v.mindTick = v.at, v.mindNpc = *v.selected, v.mindPending = true;
    server.requestMind(v.at, *v.selected);
}

std::string caption(const View& v, const scrub::SeekServer& server, const scrub::Frame* shown, std::uint32_t total) {
    char buf[200];
    const double speed = kSpeeds[v.speed];
    std::snprintf(buf, sizeof buf, "TICK %u/%u  %.1f S  %s%dX  %s  %s", v.at, total, v.at / 60.0, speed < 1 ? "1/" : "",
                  static_cast<int>(speed < 1 ? 1 / speed : speed), v.playing ? "PLAYING" : "PAUSED",
                  !shown || shown->tick != v.at ? "SEEKING..." : server.frameVerified(*shown) ? "STATE CHECKED" : "NOT YET INDEXED");
    std::string s = buf;
    if (!server.indexDone()) s += "  INDEXING " + std::to_string(server.indexedTicks() * 100 / std::max(1u, total)) + "%";
    if (const auto d = server.desyncTick()) s += "  DESYNC AT TICK " + std::to_string(*d);
    if (!v.lastError.empty()) s += "  " + v.lastError;
    return s;
}

/// Writes the panel file when what it says changed (the test reads it while the window runs).
void writePanelJson(const ReplayWindowOptions& o, const View& v, const scrub::Frame* shown, const render::Renderer& renderer,
                    std::string& written) {
    if (o.panelJson.empty() || !shown) return;
    nlohmann::json j = {{"tick", shown->tick}, {"playing", v.playing}, {"monsters", nlohmann::json::array()}};
    for (const scrub::MonsterSpot& m : shown->monsters) {
        const render::Point p = renderer.camera().worldToScreen({m.x, m.y});
        j["monsters"].push_back({{"id", m.id}, {"x", p.x}, {"y", p.y}});
    }
    j["selected"] = v.selected ? nlohmann::json(*v.selected) : nlohmann::json(nullptr);
    if (v.mind && v.selected && v.mind->npc == *v.selected) {
        j["mind"] = {{"tick", v.mind->tick}, {"npc", v.mind->npc}, {"ok", v.mind->ok}, {"error", v.mind->error},
                     {"inspector", v.mind->inspector}};
        j["mind"]["why"] = v.mind->ok ? nlohmann::json::parse(v.mind->whyJson, nullptr, false) : nlohmann::json(nullptr);
    }
    const std::string text = j.dump() + "\n";
    if (text == written) return;
    written = text;
    std::string error;
    if (!game::writeFile(o.panelJson, text, &error)) std::fprintf(stderr, "%s\n", error.c_str());
}

void screenshot(const ReplayWindowOptions& o, const View& v, render::RenderContext& ctx) {
    const std::string path = o.screenshot.empty() ? "replay_tick_" + std::to_string(v.at) + ".png" : o.screenshot;
    std::string error;
    if (render::writePng(path, render::readFramebuffer(ctx.gl(), ctx.width(), ctx.height()), &error))
        std::printf("wrote %s (tick %u)\n", path.c_str(), v.at);
    else
        std::fprintf(stderr, "%s\n", error.c_str());
    std::fflush(stdout);
}

/// One frame: the scene of the tick shown, the F1 overlay, the selected monster's lines and panel, the bar.
void drawView(View& v, render::Renderer& renderer, render::RenderContext& ctx, const scrub::SeekServer& server,
              const scrub::Frame* shown, render::Scene& scene, double fps) {
    const std::uint32_t total = server.totalTicks();
    if (shown) {
        scene = shown->scene;
        if (shown->tiles) scene.tiles = *shown->tiles;
        if (v.overlay) shown->overlay.drawInto(renderer);
    }
    if (v.selected && v.mind && v.mind->npc == *v.selected)
        for (const render::OverlayOps::Line& l : v.mind->memory) renderer.addLine(l.a, l.b, l.colour);
    const int scale = render::hudFontScale(ctx.height());
    drawTimeline(renderer, timelineRect(ctx.width(), ctx.height()), server, v.at, caption(v, server, shown, total), scale);
    if (v.selected) drawMindPanel(renderer, ctx.width(), ctx.height(), *v.selected, v.at, v.mind ? &*v.mind : nullptr, v.panelScroll);
    render::FrameInfo info;
    info.framesPerSecond = static_cast<float>(fps);
    renderer.draw(scene, ctx.width(), ctx.height(), info);
}

int finish(const View& v, const scrub::SeekServer& server, const game::Replay& replay, const std::string& file) {
    if (const auto d = server.desyncTick()) {
        std::fprintf(stderr, "%s: error: desync at tick %u: this build does not reproduce the replay\n", file.c_str(), *d);
        return kExitCheckFailed;
    }
    const std::optional<std::uint64_t> last = server.linearHash(replay.finalTick);
    if (server.indexDone() && last && *last == replay.finalHash && v.at == replay.finalTick && !v.touched)
        std::printf("verified %u ticks, %zu checkpoints, final hash 0x%016llx\n", replay.finalTick, replay.checkpoints.size(),
                    static_cast<unsigned long long>(*last));  // the index passed every one, as headless verify says
    else
        std::printf("stopped at tick %u of %u\n", v.at, replay.finalTick);
    return kExitOk;
}

}  // namespace

std::optional<int> runReplayWindow(const ReplayWindowOptions& o, const game::Replay& replay, scrub::SeekServer& server) {
    std::string error;
    render::WindowDef def;
    def.title = "Deixis replay - " + o.file;
    std::unique_ptr<render::RenderContext> ctx = render::createSdlWindowContext(def, &error);
    std::unique_ptr<render::Renderer> renderer;
    if (ctx) renderer = render::Renderer::create(ctx->gl(), &error);
    if (!ctx || !renderer) {
        std::fprintf(stderr, "deixis replay: no window (%s); re-simulating headless\n", error.c_str());
        return std::nullopt;
    }
    const std::unique_ptr<audio::GameAudio> sound = openSound("replay", o.mute, /*paced=*/false);
    View v;
    v.overlay = o.overlay;
    v.playing = !o.paused;
    const std::uint32_t total = server.totalTicks();
    render::Scene scene;
    const scrub::Frame* shown = nullptr;
    using Clock = std::chrono::steady_clock;
    auto last = Clock::now();
    double fps = 0;
    int holdFrames = 60;  // untouched, the last frame stays up a moment before the window closes (as before)
    std::string lastPanel;
    while (!v.quit && holdFrames > 0) {
        handleEvents(v, *ctx, *renderer, shown, total, sound.get());
        const auto now = Clock::now();
        const double dt = std::chrono::duration<double>(now - last).count();
        last = now;
        if (dt > 0) fps = 0.9 * fps + 0.1 / dt;
        supplyFrames(v, server, total);
        advance(v, dt, total, sound.get());
        supplyMind(v, server);
        if (const auto it = v.frames.find(v.at); it != v.frames.end()) shown = &it->second;
        else if (shown && !v.frames.count(shown->tick)) shown = nullptr;  // evicted: keep the scene drawn last
        drawView(v, *renderer, *ctx, server, shown, scene, fps);
        if (v.shot) screenshot(o, v, *ctx), v.shot = false;
        ctx->present();
        writePanelJson(o, v, shown && shown->tick == v.at ? shown : nullptr, *renderer, lastPanel);
        if (!v.touched && v.at == total && shown && shown->tick == total) --holdFrames;
    }
    return finish(v, server, replay, o.file);
}

}  // namespace deixis::app
