// The level shell of the window (level_shell.hpp): pause menu, carried score, the card when a level is decided.
#include <cstdio>

#include "level_shell.hpp"
#include "render/scene.hpp"

namespace deixis::app {

namespace {

constexpr Uint64 kAutoAdvanceMs = 3000;  // a won campaign level goes on by itself after this

const char* outcomeTitle(game::Outcome o) {
    switch (o) {
        case game::Outcome::Completed: return "LEVEL COMPLETE";
        case game::Outcome::Died: return "YOU DIED";
        case game::Outcome::TimeUp: return "TIME UP";
        case game::Outcome::Running: break;
    }
    return "";
}

}  // namespace

void traceScreen(const std::string& screen, const game::Menu* menu) {
    std::string line = "ui " + screen;
    if (menu && !menu->items().empty()) {
        line += ":";
        for (std::size_t i = 0; i < menu->items().size(); ++i) line += (i ? " | " : " ") + menu->items()[i];
    }
    std::printf("%s\n", line.c_str());
    std::fflush(stdout);
}

PauseMenuShell::PauseMenuShell(PlaySession& session, LevelFrame frame) : session_(session), frame_(std::move(frame)) {}

std::int64_t PauseMenuShell::total(int p) const {
    return frame_.carried[static_cast<std::size_t>(p)] + session_.sim().world().hero(p).score;
}

void PauseMenuShell::open() {
    menu_.emplace("PAUSED", std::vector<std::string>{"Resume", "Restart level", "Quit to title"});
    std::printf("paused at tick %u\n", session_.sim().tickCount());
    traceScreen("pause", &*menu_);
}

void PauseMenuShell::close() {
    menu_.reset();
    std::printf("resumed at tick %u\n", session_.sim().tickCount());
    std::fflush(stdout);
}

void PauseMenuShell::pause() {
    if (session_.ended()) return;
    if (menu_) close();
    else open();
}

void PauseMenuShell::choose() {
    const int item = menu_->selected();
    if (item == 0) {
        close();
    } else if (item == 1) {
        const std::uint32_t tick = session_.sim().tickCount();
        menu_.reset();
        session_.restart();
        std::printf("restarted %s at tick %u\n", session_.options().levelPath.c_str(), tick);
        traceScreen("level " + session_.options().levelPath);
    } else {
        exit_ = LevelExit::QuitToTitle;
        traceScreen("quit to title");
    }
}

bool PauseMenuShell::endKey(const SDL_Event& ev) {
    const std::optional<game::MenuKey> k = input_.key(ev);
    if (k == game::MenuKey::Select || k == game::MenuKey::Back) exit_ = LevelExit::Ended;
    return ev.type == SDL_KEYDOWN || ev.type == SDL_CONTROLLERBUTTONDOWN;
}

bool PauseMenuShell::event(const SDL_Event& ev) {
    if (ev.type == SDL_QUIT) {
        exit_ = LevelExit::QuitGame;
        return false;  // the loop quits as it always did
    }
    if (session_.ended()) return endKey(ev);
    // A controller's Start stays with the controllers (it claims a player, or pauses and resumes via pause()).
    if (ev.type == SDL_CONTROLLERBUTTONDOWN && ev.cbutton.button == SDL_CONTROLLER_BUTTON_START) return false;
    if (!menu_) {
        if (ev.type != SDL_KEYDOWN || ev.key.repeat) return false;
        if (ev.key.keysym.sym != SDLK_ESCAPE && ev.key.keysym.sym != SDLK_p) return false;
        open();
        return true;
    }
    if (ev.type == SDL_KEYDOWN && (ev.key.keysym.sym == SDLK_q || ev.key.keysym.sym == SDLK_p)) {
        if (ev.key.keysym.sym == SDLK_p) {
            close();
        } else {
            exit_ = LevelExit::QuitGame;
            traceScreen("quit");
        }
        return true;
    }
    if (const std::optional<game::MenuKey> k = input_.key(ev)) {
        if (*k == game::MenuKey::Back) close();
        else if (*k == game::MenuKey::Select) choose();
        else if (menu_->move(*k)) traceScreen("select " + menu_->current());
    }
    // While the menu is up it has every key and button; controllers still come and go.
    return ev.type == SDL_KEYDOWN || ev.type == SDL_KEYUP || ev.type == SDL_CONTROLLERBUTTONDOWN ||
           ev.type == SDL_CONTROLLERBUTTONUP || ev.type == SDL_CONTROLLERAXISMOTION || ev.type == SDL_MOUSEBUTTONDOWN;
}

void PauseMenuShell::decorate(render::Scene& scene) {
    render::Hud& hud = scene.hud;
    hud.score = static_cast<std::int32_t>(total(0));
    for (std::size_t p = 0; p < hud.players.size(); ++p) hud.players[p].score = static_cast<std::int32_t>(total(static_cast<int>(p)));
    if (!frame_.label.empty()) hud.levelName = frame_.label + "  " + hud.levelName;
    if (menu_) {
        hud.status.clear();
        hud.menu.title = menu_->title();
        hud.menu.items = menu_->items();
        hud.menu.selected = menu_->selected();
        hud.menu.footer = "Up/Down choose  Enter select  Esc resume  Q quit the game";
        return;
    }
    if (!session_.ended()) return;
    const game::Outcome o = session_.sim().outcome();
    hud.status.clear();
    hud.menu.title = outcomeTitle(o);
    if (frame_.campaign && o != game::Outcome::Completed)
        hud.menu.lines.push_back({"GAME OVER at " + frame_.label, render::Colour{1.0f, 0.45f, 0.4f, 1}});
    hud.menu.lines.push_back({"SCORE " + std::to_string(total(0)) + "   TICKS " + std::to_string(session_.sim().tickCount())});
    const bool next = frame_.campaign && o == game::Outcome::Completed;
    hud.menu.footer = next ? "Enter: next level" : "Enter: continue";
}

bool PauseMenuShell::finished() {
    if (session_.ended() && endedAt_ == 0) {
        endedAt_ = SDL_GetTicks64() + 1;
        traceScreen(std::string("level end: ") + game::outcomeName(session_.sim().outcome()) + ", score " + std::to_string(total(0)));
    }
    if (endedAt_ != 0 && frame_.campaign && session_.sim().outcome() == game::Outcome::Completed &&
        SDL_GetTicks64() + 1 - endedAt_ >= kAutoAdvanceMs)
        exit_ = LevelExit::Ended;
    return exit_ != LevelExit::Playing;
}

}  // namespace deixis::app
