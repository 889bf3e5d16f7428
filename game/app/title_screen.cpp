// The arcade's screens in the window: one loop that draws a menu card and reads keys, and the cards built on it.
#include <SDL2/SDL.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>

#include "arcade_screens.hpp"
#include "command.hpp"
#include "play_loops.hpp"
#include "play_sound.hpp"
#include "score_table.hpp"
#include "signals.hpp"
#include "files/dirs.hpp"
#include "render/context.hpp"
#include "render/font.hpp"

namespace deixis::app {

namespace {

constexpr Uint32 kMenuFrameMs = 15;  // menus need no more than ~60 frames a second (Xvfb has no vsync)

const render::Colour kDim{0.6f, 0.6f, 0.7f, 1};

}  // namespace

Arcade::Arcade(const PlayOptions& options, render::RenderContext& ctx, audio::GameAudio* sound)
    : options_(options), ctx_(ctx), sound_(sound), scoresPath_(scoresPathFor(options, true)),
      levelsDir_((std::filesystem::path(game::dataDir()) / "levels").string()) {
    std::string error;
    renderer_ = render::Renderer::create(ctx.gl(), &error);
    if (!renderer_) {
        std::fprintf(stderr, "deixis play: %s\n", error.c_str());
        rc_ = kExitUsage;
    }
    if (std::string why; !pads_.open(&why)) std::fprintf(stderr, "deixis play: %s\n", why.c_str());
    game::RunFilesLoad load = game::loadRunFiles((std::filesystem::path(levelsDir_) / "tutorial.lvl").string());
    if (load.files) {  // never ticked: a picture of the first level under the dimmed menus
        backdropFiles_ = std::move(load.files);
        backdrop_ = std::make_unique<game::Simulation>(backdropFiles_->level, backdropFiles_->brains);
    }
}

Arcade::~Arcade() { renderer_.reset(); }  // before the window's context

void Arcade::screenshot(const std::string& ui) {
    std::string name = ui;
    for (char& c : name)  // "shot-high-scores.png": the card's title, as a file name
        c = c == ' ' || c == '/' ? '-' : static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    const std::string path = game::ownOutputPath(game::OwnOutput::Picture, "shot-" + name + ".png");
    if (saveFramebuffer(ctx_, path)) std::printf("screenshot %s\n", path.c_str());
    std::fflush(stdout);
}

Flow Arcade::screen(const std::function<void(render::HudMenu&)>& fill, const KeyHandler& onKey) {
    bool shot = false;
    while (!stopRequested()) {
        for (SDL_Event ev; SDL_PollEvent(&ev);) {
            if (ev.type == SDL_QUIT) return Flow::Quit;
            if (ev.type == SDL_KEYDOWN && ev.key.keysym.sym == SDLK_F12) shot = true;
            if (ev.type == SDL_KEYDOWN && !ev.key.repeat && handleSoundKey(sound_, ev.key.keysym.sym, 0)) continue;
            pads_.handle(ev, {});  // controllers come and go; in menus any of them navigates
            if (const std::optional<game::MenuKey> k = input_.key(ev))
                if (const std::optional<Flow> out = onKey(*k)) return *out;
        }
        if (backdrop_) render::buildScene(backdrop_->world(), scene_);
        else scene_.clear();
        fill(scene_.hud.menu);
        renderer_->draw(scene_, ctx_.width(), ctx_.height(), {0, false, -1});
        if (shot || takeScreenshotRequest()) screenshot(scene_.hud.menu.title);
        shot = false;
        ctx_.present();
        SDL_Delay(kMenuFrameMs);
    }
    return Flow::Quit;
}

Flow Arcade::menuScreen(const std::string& ui, game::Menu& menu, const std::vector<render::HudLine>& lines,
                        const std::string& footer, bool banner) {
    traceScreen(ui, &menu);
    return screen(
        [&](render::HudMenu& card) {
            card.title = menu.title();
            card.banner = banner;
            card.lines = lines;
            card.items = menu.items();
            card.selected = menu.selected();
            card.footer = footer;
        },
        [&](game::MenuKey k) -> std::optional<Flow> {
            if (k == game::MenuKey::Select) return Flow::Chosen;
            if (k == game::MenuKey::Back) return Flow::Back;
            if (menu.move(k)) traceScreen("select " + menu.current());
            return std::nullopt;
        });
}

Flow Arcade::highScores(std::string focusKey, int highlight) {
    std::vector<std::string> keys;
    const game::CampaignLoad cl = game::loadCampaign(options_.campaign && !options_.campaign->empty() ? *options_.campaign
                                                                                                      : game::shippedCampaignPath());
    keys.push_back(campaignTableKey(cl.campaign ? cl.campaign->name : "campaign"));
    for (const game::CatalogueEntry& e : game::levelCatalogue(levelsDir_))
        if (e.loads) keys.push_back(levelTableKey(e.name));
    if (!focusKey.empty() && std::find(keys.begin(), keys.end(), focusKey) == keys.end()) keys.insert(keys.begin(), focusKey);
    std::size_t at = focusKey.empty() ? 0 : static_cast<std::size_t>(std::find(keys.begin(), keys.end(), focusKey) - keys.begin());
    const scores::HighScores tables = scoresPath_.empty() ? scores::HighScores{} : readScores(scoresPath_);
    traceScreen("high scores " + keys[at]);
    return screen(
        [&](render::HudMenu& card) {
            card.title = "HIGH SCORES";
            card.lines.push_back({tableTitle(keys[at]) + "   (" + std::to_string(at + 1) + "/" + std::to_string(keys.size()) + ")",
                                  render::Colour{0.55f, 0.85f, 1.0f, 1}});
            for (render::HudLine& l : tableLines(tables.table(keys[at]), keys[at] == focusKey ? highlight : -1)) card.lines.push_back(l);
            if (scoresPath_.empty()) card.lines.push_back({"(this run keeps no scores: --scores FILE)", kDim});
            card.footer = "Left/Right: another table   Enter/Esc: back";
        },
        [&](game::MenuKey k) -> std::optional<Flow> {
            if (k == game::MenuKey::Select || k == game::MenuKey::Back) return Flow::Back;
            if (k == game::MenuKey::Left || k == game::MenuKey::Right) {
                at = (at + (k == game::MenuKey::Right ? 1 : keys.size() - 1)) % keys.size();
                traceScreen("high scores " + keys[at]);
            }
            return std::nullopt;
        });
}

Flow Arcade::controls() {
    static const char* const kLines[] = {
        "Arrows / WASD    move (8 directions)",
        "Space            fire",
        "E                push ice, use",
        "P / Esc          pause: Resume, Restart level, Quit to title",
        "Esc then Q       quit the game at once",
        "R                restart the level",
        "M, -, =          mute, volume down, volume up",
        "F1               what the monsters think",
        "F12              screenshot",
        "",
        "Two players: player 1 WASD + Space/E, player 2 arrows + right Ctrl/Shift",
        "Controllers: Start joins and pauses, A fires, B uses, Back restarts",
        "Menus: arrows/WASD or d-pad/stick, Enter or A, Esc or B to go back",
    };
    std::vector<render::HudLine> lines;
    for (const char* l : kLines) lines.push_back({l});
    game::Menu menu("CONTROLS", {"Back"});
    return menuScreen("controls", menu, lines, "Enter/Esc: back") == Flow::Quit ? Flow::Quit : Flow::Back;
}

std::optional<std::string> Arcade::enterName(const std::string& key, std::int64_t score) {
    game::NameEntry entry;
    traceScreen("name entry " + key + ", score " + std::to_string(score));
    const Flow f = screen(
        [&](render::HudMenu& card) {
            card.title = "NEW HIGH SCORE";
            card.lines.push_back({tableTitle(key) + ": " + std::to_string(score), render::Colour{0.55f, 0.85f, 1.0f, 1}});
            card.lines.push_back({""});
            const std::string name = entry.name();
            card.lines.push_back({std::string("        ") + name[0] + "  " + name[1] + "  " + name[2], render::Colour{1.0f, 0.95f, 0.5f, 1}});
            card.lines.push_back({std::string(8 + 3 * static_cast<std::size_t>(entry.cursor()), ' ') + "^"});
            card.footer = "Up/Down: letter   Left/Right: move   Enter: next / done";
        },
        [&](game::MenuKey k) -> std::optional<Flow> {
            if (entry.key(k)) return Flow::Chosen;
            return std::nullopt;
        });
    if (f == Flow::Quit) return std::nullopt;
    traceScreen("name " + entry.name());
    return entry.name();
}

Flow Arcade::problems(const std::string& title, const std::vector<ai::Diagnostic>& diagnostics, game::Menu& menu) {
    std::vector<render::HudLine> lines;
    const std::size_t columns = static_cast<std::size_t>(ctx_.width() / (render::kGlyphAdvance * render::hudFontScale(ctx_.height())) - 8);
    for (std::size_t i = 0; i < diagnostics.size() && i < 8; ++i)
        for (std::string& l : render::wrapLines(ai::format(diagnostics[i]), columns))
            lines.push_back({l, diagnostics[i].severity == ai::Severity::Error ? render::Colour{1.0f, 0.5f, 0.45f, 1}
                                                                                 : render::Colour{1.0f, 0.72f, 0.2f, 1}});
    if (diagnostics.size() > 8) lines.push_back({"... and " + std::to_string(diagnostics.size() - 8) + " more (see the terminal)", kDim});
    return menuScreen("problems " + title, menu, lines, "Up/Down choose  Enter select");
}

}  // namespace deixis::app
