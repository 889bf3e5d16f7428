// `deixis play` in an SDL2 window: events, a fixed 60 Hz simulation on an accumulator, one frame per refresh.
#include <SDL2/SDL.h>

#include <algorithm>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "command.hpp"
#include "level_shell.hpp"
#include "play_loops.hpp"
#include "play_sound.hpp"
#include "signals.hpp"
#include "render/context.hpp"
#include "render/gamepads.hpp"
#include "render/npc_overlay.hpp"
#include "render/renderer.hpp"

namespace deixis::app {

namespace {

/// What the window's keys and clicks asked for, between two frames.
struct WindowState {
    bool paused = false, quit = false, overlay = false, shot = false;
    std::uint32_t inspected = game::EntityId::kNone;  // the monster last clicked: its mind is drawn beside it
    LevelShell* shell = nullptr;  // the arcade shell's menus, or none
    render::Gamepads* pads = nullptr;  // joined players' controllers let go on a restart
};

void handleKey(PlaySession& session, WindowState& ws, SDL_Keycode key) {
    const std::uint32_t tick = session.sim().tickCount();
    switch (key) {
        case SDLK_ESCAPE: ws.quit = true; break;
        case SDLK_p:
            if (ws.shell) {  // a controller's Start: the shell's pause menu
                ws.shell->pause();
                return;
            }
            ws.paused = !ws.paused;
            std::printf("%s at tick %u\n", ws.paused ? "paused" : "resumed", tick);
            break;
        case SDLK_F1:
            ws.overlay = !ws.overlay;
            std::printf("overlay %s at tick %u\n", ws.overlay ? "on" : "off", tick);
            break;
        case SDLK_F12: ws.shot = true; break;
        case SDLK_r:
            session.restart();
            if (ws.pads) ws.pads->releaseFrom(session.sim().players());
            ws.inspected = game::EntityId::kNone;
            std::printf("restarted %s at tick %u\n", session.options().levelPath.c_str(), tick);
            break;
        default:
            handleSoundKey(session.audio(), key, tick);  // M, -, =: prints its own line
            return;
    }
    std::fflush(stdout);
}

void handleClick(PlaySession& session, WindowState& ws, const SDL_MouseButtonEvent& b, render::RenderContext& ctx,
                 const render::Renderer& renderer) {
    // Window coordinates -> drawable pixels (high-DPI) -> world metres via the last frame's camera.
    int winW = 1, winH = 1;
    SDL_GetWindowSize(SDL_GetWindowFromID(b.windowID), &winW, &winH);
    const render::Point px{static_cast<float>(b.x) * static_cast<float>(ctx.width()) / static_cast<float>(std::max(winW, 1)),
                           static_cast<float>(b.y) * static_cast<float>(ctx.height()) / static_cast<float>(std::max(winH, 1))};
    ws.inspected = render::pickMonster(session.sim().world(), renderer.camera().screenToWorld(px)).value_or(game::EntityId::kNone);
    if (ws.inspected != game::EntityId::kNone)
        std::printf("tick %u: %s", session.sim().tickCount(), render::inspectorText(session.sim(), ws.inspected).c_str());
}

/// Whose F1 labels get the room first: the inspected monster, then those nearest the mouse cursor while
/// it is over the window (else nearest the hero), through the last frame's camera.
render::OverlayFocus overlayFocus(const WindowState& ws, render::RenderContext& ctx, const render::Renderer& renderer) {
    render::OverlayFocus focus;
    if (ws.inspected != game::EntityId::kNone) focus.selected = ws.inspected;
    if (SDL_Window* window = SDL_GetMouseFocus()) {
        int x = 0, y = 0, winW = 1, winH = 1;
        SDL_GetMouseState(&x, &y);
        SDL_GetWindowSize(window, &winW, &winH);
        const render::Point px{static_cast<float>(x) * static_cast<float>(ctx.width()) / static_cast<float>(std::max(winW, 1)),
                               static_cast<float>(y) * static_cast<float>(ctx.height()) / static_cast<float>(std::max(winH, 1))};
        focus.point = renderer.camera().screenToWorld(px);
    }
    return focus;
}

/// The keys each player holds. One player: arrows or WASD, space fires, E uses. Two or more share the
/// keyboard: player 1 WASD + space (fire) / E (use), player 2 arrows + right Ctrl (fire) / right Shift
/// (use); players 3 and 4 have no keys (the autopilot can drive them: --autopilot 3-4).
PlayerKeys heldKeys(int players) {
    const Uint8* k = SDL_GetKeyboardState(nullptr);
    PlayerKeys keys{};
    HeldKeys& one = keys[0];
    const bool shared = players == 1;
    one.right = k[SDL_SCANCODE_D] || (shared && k[SDL_SCANCODE_RIGHT]);
    one.left = k[SDL_SCANCODE_A] || (shared && k[SDL_SCANCODE_LEFT]);
    one.up = k[SDL_SCANCODE_W] || (shared && k[SDL_SCANCODE_UP]);
    one.down = k[SDL_SCANCODE_S] || (shared && k[SDL_SCANCODE_DOWN]);
    one.fire = k[SDL_SCANCODE_SPACE];
    one.use = k[SDL_SCANCODE_E];
    if (shared) return keys;
    HeldKeys& two = keys[1];
    two.right = k[SDL_SCANCODE_RIGHT];
    two.left = k[SDL_SCANCODE_LEFT];
    two.up = k[SDL_SCANCODE_UP];
    two.down = k[SDL_SCANCODE_DOWN];
    two.fire = k[SDL_SCANCODE_RCTRL];
    two.use = k[SDL_SCANCODE_RSHIFT];
    return keys;
}

/// Adds what each claimed controller holds to its player's keys (a player can use both).
void addPads(const render::Gamepads& pads, int players, PlayerKeys& keys) {
    for (int p = 0; p < players; ++p) {
        const render::PadState s = pads.state(p);
        if (!s.connected) continue;
        HeldKeys& k = keys[static_cast<std::size_t>(p)];
        k.right = k.right || s.dx > 0;
        k.left = k.left || s.dx < 0;
        k.up = k.up || s.dy > 0;
        k.down = k.down || s.dy < 0;
        k.fire = k.fire || s.fire;
        k.use = k.use || s.use;
    }
}

/// A controller's event: players joining and leaving, Start as P, Back as R.
void handlePad(PlaySession& session, WindowState& ws, render::Gamepads& pads, const SDL_Event& ev) {
    // Controllers take the players without keys first (3, 4), then the keyboard's from the last (2, 1),
    // never one the autopilot drives.
    // The keyboard's players are the run's first ones (a hero who joined mid-level has only its pad).
    const int players = session.sim().players();
    const int keyed = session.options().players == 1 ? 1 : 2;
    std::vector<int> order;
    for (int p = keyed; p < players; ++p) order.push_back(p);
    for (int p = keyed - 1; p >= 0; --p) order.push_back(p);
    std::erase_if(order, [&](int p) { return session.piloted(p); });
    const render::Gamepads::Event g = pads.handle(ev, order, [&] { return session.joinPlayer(); });
    const std::uint32_t tick = session.sim().tickCount();
    using Action = render::Gamepads::Action;
    switch (g.action) {
        case Action::None: return;
        case Action::Joined: std::printf("controller joined as player %d at tick %u\n", g.player + 1, tick); break;
        case Action::Added: std::printf("player %d joined at tick %u\n", g.player + 1, tick); break;
        case Action::Resumed: std::printf("controller of player %d back at tick %u\n", g.player + 1, tick); break;
        case Action::Lost: std::printf("controller of player %d unplugged at tick %u: its hero stands\n", g.player + 1, tick); break;
        case Action::NoFreePlayer:
            std::printf("no free player for this controller (four heroes play, or no free floor next to player 1)\n");
            break;
        case Action::Pause: handleKey(session, ws, SDLK_p); return;
        case Action::Restart: handleKey(session, ws, SDLK_r); return;
    }
    std::fflush(stdout);
}

/// Frames per second, averaged over half a second.
struct FpsMeter {
    Uint64 start = SDL_GetPerformanceCounter();
    int frames = 0;
    float fps = 0;
    void frame(Uint64 now, double freq) {
        ++frames;
        const double span = static_cast<double>(now - start) / freq;
        if (span < 0.5) return;
        fps = static_cast<float>(frames / span);
        frames = 0;
        start = now;
    }
};

}  // namespace

int playWindow(PlaySession& session, render::RenderContext& ctx, LevelShell* shell) {
    std::string error;
    std::unique_ptr<render::Renderer> renderer = render::Renderer::create(ctx.gl(), &error);
    if (!renderer) {
        std::fprintf(stderr, "deixis play: %s\n", error.c_str());
        return kExitUsage;
    }
    const std::optional<std::uint32_t> ticks = session.options().ticks;
    const double freq = static_cast<double>(SDL_GetPerformanceFrequency());
    Uint64 last = SDL_GetPerformanceCounter();
    FpsMeter fps;
    double accumulator = 0;
    WindowState ws;
    ws.overlay = session.options().overlay;
    ws.shell = shell;
    render::Scene scene;
    render::Gamepads pads;
    ws.pads = &pads;
    if (std::string why; !pads.open(&why)) std::fprintf(stderr, "deixis play: %s\n", why.c_str());

    while (!ws.quit && !stopRequested()) {
        // Input events: quitting, pausing, restarting, inspecting. Movement is sampled per tick below.
        for (SDL_Event ev; SDL_PollEvent(&ev);) {
            if (shell && shell->event(ev)) continue;
            if (ev.type == SDL_QUIT) ws.quit = true;
            if (ev.type == SDL_KEYDOWN && !ev.key.repeat) handleKey(session, ws, ev.key.keysym.sym);
            if (ev.type == SDL_MOUSEBUTTONDOWN && ev.button.button == SDL_BUTTON_LEFT) handleClick(session, ws, ev.button, ctx, *renderer);
            handlePad(session, ws, pads, ev);
        }
        session.pollEdits();  // between ticks: saved brains swap in, a saved level restarts

        // Update: as many fixed ticks as real time allows (at most a quarter second of catch-up).
        const Uint64 now = SDL_GetPerformanceCounter();
        accumulator = std::min(accumulator + static_cast<double>(now - last) / freq, 0.25);
        last = now;
        PlayerKeys keys = heldKeys(session.options().players);
        addPads(pads, session.sim().players(), keys);
        while (accumulator >= static_cast<double>(game::kTickSeconds)) {
            accumulator -= static_cast<double>(game::kTickSeconds);
            if (ws.paused || session.ended() || (shell && shell->holding())) continue;
            if (ticks && session.sim().tickCount() >= *ticks) break;
            session.step(keys);
        }
        // A bounded run (tests, demos) ends at its tick count or when the game is decided.
        if (ticks && (session.sim().tickCount() >= *ticks || session.ended())) ws.quit = true;
        if (shell && shell->finished()) ws.quit = true;

        // Draw
        session.buildScene(scene);
        if (shell) shell->decorate(scene);
        if (ws.paused && scene.hud.status.empty()) scene.hud.status = "PAUSED";
        if (ws.overlay) render::drawNpcOverlay(session.sim(), *renderer, overlayFocus(ws, ctx, *renderer));
        if (ws.inspected != game::EntityId::kNone) {
            const float spacing = static_cast<float>(render::hudFontScale(ctx.height()) * 9) /
                                  std::max(renderer->camera().pixelsPerMetre, 1.0f);
            if (!render::drawInspector(session.sim(), *renderer, ws.inspected, spacing)) ws.inspected = game::EntityId::kNone;
        }
        renderer->draw(scene, ctx.width(), ctx.height(), {fps.fps, true, -1});
        if (ws.shot || takeScreenshotRequest()) {  // F12 or SIGUSR1: this frame, named by its tick
            const std::string path = session.shotPath();
            if (saveFramebuffer(ctx, path)) std::printf("screenshot %s at tick %u\n", path.c_str(), session.sim().tickCount());
            std::fflush(stdout);
            ws.shot = false;
        }
        if (ws.quit && !session.options().screenshotPath.empty()) saveFramebuffer(ctx, session.options().screenshotPath);
        ctx.present();
        fps.frame(now, freq);
    }
    renderer.reset();
    const int rc = session.finish();
    session.printSummary("window");
    return rc;
}

}  // namespace deixis::app
