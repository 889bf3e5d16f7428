// `deixis play` on files that do not load yet (a window, or --watch): the problems shown, and a wait for the fix.
#include <SDL2/SDL.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <thread>

#include "check_watch.hpp"
#include "play_loops.hpp"
#include "run_load.hpp"
#include "signals.hpp"
#include "files/files.hpp"
#include "files/watch.hpp"
#include "level/level_file.hpp"
#include "render/context.hpp"
#include "render/renderer.hpp"

namespace deixis::app {

namespace {

constexpr int kShotWidth = 1280;  // a headless screenshot of the wait, as a headless run's frames
constexpr int kShotHeight = 720;

/// What the wait shows: the problems of the last attempt, over the level standing still when it parses.
class WaitPicture {
public:
    WaitPicture(std::string levelPath, const game::RunFilesLoad& load) : levelPath_(std::move(levelPath)) { update(load); }

    void update(const game::RunFilesLoad& load) {
        problems_ = load.diagnostics;
        sim_.reset();
        // The level alone (its brains may be what is broken): monsters without a mind stand still.
        std::string why;
        const std::optional<std::string> bytes = game::readFile(game::locate(levelPath_), &why);
        if (!bytes) return;
        game::LevelParse parsed = game::parseLevelFile(*bytes, game::locate(levelPath_));
        if (parsed.level) sim_ = std::make_unique<game::Simulation>(*parsed.level, nullptr);
    }

    void draw(render::Renderer& renderer, render::RenderContext& ctx) const {
        render::Scene scene;
        if (sim_) render::buildScene(sim_->world(), scene);
        if (scene.hud.levelName.empty()) scene.hud.levelName = std::filesystem::path(levelPath_).filename().string();
        scene.hud.status = "WAITING FOR A FIX";
        scene.hud.problemsTitle = "LIVE EDIT: NOTHING RUNS YET: SAVE A FIX TO START";
        addProblems(problems_, scene.hud);
        renderer.draw(scene, ctx.width(), ctx.height(), {0, true, 0});
    }

private:
    std::string levelPath_;
    std::vector<ai::Diagnostic> problems_;
    std::unique_ptr<game::Simulation> sim_;
};

/// Where a screenshot of the wait goes: next to --screenshot (or out/shot.png), "-waiting".
std::string waitShotPath(const PlayOptions& options) {
    std::string base = options.screenshotPath.empty() ? "out/shot.png" : options.screenshotPath;
    if (base.size() > 4 && base.compare(base.size() - 4, 4, ".png") == 0) base.resize(base.size() - 4);
    return base + "-waiting.png";
}

/// Draws the wait into `ctx` and writes it (F12, SIGUSR1).
void shoot(const WaitPicture& picture, render::Renderer& renderer, render::RenderContext& ctx, const PlayOptions& options) {
    picture.draw(renderer, ctx);
    const std::string path = waitShotPath(options);
    if (saveFramebuffer(ctx, path)) std::printf("screenshot %s (waiting for a fix)\n", path.c_str());
    std::fflush(stdout);
}

}  // namespace

std::unique_ptr<game::RunFiles> waitForValidFiles(const PlayOptions& options, game::RunFilesLoad failed,
                                                  render::RenderContext* window, std::vector<ai::Diagnostic>& warnings) {
    const std::string& levelPath = options.levelPath;
    game::FileWatcher watcher(failed.watch);
    std::printf("%s: nothing runs yet; %s: a save that fixes it starts the game\n", ai::printable(levelPath).c_str(),
                watchingLine(watcher).c_str());
    std::fflush(stdout);
    WaitPicture picture(levelPath, failed);
    std::string error;
    std::unique_ptr<render::Renderer> renderer = window ? render::Renderer::create(window->gl(), &error) : nullptr;
    std::unique_ptr<render::RenderContext> offscreen;  // headless: made on the first SIGUSR1
    std::unique_ptr<render::Renderer> offscreenRenderer;
    bool quit = false, shot = false;
    while (!quit && !stopRequested()) {
        if (window) {
            for (SDL_Event ev; SDL_PollEvent(&ev);) {
                if (ev.type == SDL_QUIT || (ev.type == SDL_KEYDOWN && ev.key.keysym.sym == SDLK_ESCAPE)) quit = true;
                if (ev.type == SDL_KEYDOWN && ev.key.keysym.sym == SDLK_F12 && !ev.key.repeat) shot = true;
            }
        }
        if (const std::vector<std::string> saved = watcher.poll(); !saved.empty()) {
            game::RunFilesLoad load = game::loadRunFiles(levelPath);
            printDiagnostics(load.diagnostics, true);
            for (const std::string& s : saved)
                std::fprintf(load.files ? stdout : stderr, "%s: %s\n", ai::printable(s).c_str(),
                             load.files ? "saved: the files are valid now, starting" : "saved: still not valid, waiting for a fix");
            if (load.files) {
                warnings = load.diagnostics;
                return std::move(load.files);
            }
            if (load.watch != watcher.paths()) {  // a level fixed far enough to name other brains
                watcher.watch(load.watch);
                std::printf("%s\n", watchingLine(watcher).c_str());
            }
            picture.update(load);
            std::fflush(stdout);
        }
        shot = takeScreenshotRequest() || shot;
        if (window && renderer) {
            if (shot) shoot(picture, *renderer, *window, options);
            picture.draw(*renderer, *window);
            window->present();
        } else if (shot) {
            if (!offscreen) offscreen = render::createOsmesaContext(kShotWidth, kShotHeight, &error);
            if (offscreen && !offscreenRenderer) offscreenRenderer = render::Renderer::create(offscreen->gl(), &error);
            if (offscreenRenderer) shoot(picture, *offscreenRenderer, *offscreen, options);
            else std::fprintf(stderr, "deixis play: cannot render headless: %s\n", error.c_str());
        }
        shot = false;
        std::this_thread::sleep_for(std::chrono::milliseconds(window ? 15 : 50));
    }
    offscreenRenderer.reset();  // before their contexts
    renderer.reset();
    return nullptr;
}

}  // namespace deixis::app
