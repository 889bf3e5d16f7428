// The arcade's flows in the window: title screen -> campaign or one level -> pause menu, victory, name entry, high scores.
#include <cstdio>
#include <filesystem>

#include "arcade_screens.hpp"
#include "command.hpp"
#include "play_loops.hpp"
#include "play_sound.hpp"
#include "run_load.hpp"
#include "score_table.hpp"
#include "signals.hpp"
#include "render/context.hpp"

namespace deixis::app {

int playArcade(const PlayOptions& options, render::RenderContext& ctx, ArcadeStart start) {
    installStopSignals();
    std::unique_ptr<audio::GameAudio> sound = openSound("play", options.mute, false);
    Arcade arcade(options, ctx, sound.get());
    if (arcade.ok()) arcade.run(start);
    return arcade.exitCode();
}

int playLevelWindow(PlaySession& session, render::RenderContext& ctx, audio::GameAudio* sound) {
    Arcade arcade(session.options(), ctx, sound);
    if (!arcade.ok()) return arcade.exitCode();
    const LevelExit exit = arcade.playOne(session, {});
    if (exit == LevelExit::QuitGame || session.options().ticks) return arcade.exitCode();
    if (exit == LevelExit::Ended) {
        const game::Simulation& sim = session.sim();
        const std::string key = levelTableKey(levelTitle(sim.world().level().name, session.options().levelPath));
        if (arcade.offerScore(key, sim.world().hero().score, sim.tickCount()) == Flow::Quit) return arcade.exitCode();
    }
    arcade.run(ArcadeStart::Title);
    return arcade.exitCode();
}

void Arcade::run(ArcadeStart start) {
    if (start == ArcadeStart::Campaign && campaign(options_.campaign ? *options_.campaign : std::string()) == Flow::Quit) return;
    title();  // until Quit
}

Flow Arcade::title() {
    game::Menu menu("DEIXIS", {"Start campaign", "Choose level", "High scores", "Controls", "Quit"});
    const std::vector<render::HudLine> lines = {
        {"a Gauntlet of monsters that pass their roles", render::Colour{0.6f, 0.75f, 0.95f, 1}}, {""}};
    for (;;) {
        const Flow f = menuScreen("title", menu, lines, "Up/Down choose   Enter select   Esc quit", true);
        if (f != Flow::Chosen) return Flow::Quit;
        Flow next = Flow::Back;
        switch (menu.selected()) {
            case 0: next = campaign(options_.campaign ? *options_.campaign : std::string()); break;
            case 1: next = chooseLevel(); break;
            case 2: next = highScores(); break;
            case 3: next = controls(); break;
            default: return Flow::Quit;
        }
        if (next == Flow::Quit) return Flow::Quit;
    }
}

Flow Arcade::chooseLevel() {
    const std::vector<game::CatalogueEntry> levels = game::levelCatalogue(levelsDir_);
    std::vector<std::string> items;
    for (const game::CatalogueEntry& e : levels) items.push_back(e.loads ? e.name : e.name + " (does not load)");
    items.push_back("Back");
    game::Menu menu("CHOOSE LEVEL", items);
    const Flow f = menuScreen("choose level", menu, {}, "Up/Down choose   Enter play   Esc back");
    if (f != Flow::Chosen || menu.selected() == static_cast<int>(levels.size())) return f == Flow::Quit ? Flow::Quit : Flow::Back;
    // After the level (and its score): back to the title screen.
    return playSingle(levels[static_cast<std::size_t>(menu.selected())].path) == Flow::Quit ? Flow::Quit : Flow::Back;
}

std::unique_ptr<PlaySession> Arcade::session(std::unique_ptr<game::RunFiles> files, const std::string& path,
                                             const std::vector<ai::Diagnostic>& warnings) {
    PlayOptions o = options_;
    o.levelPath = path;
    o.watch = true;  // a window always edits live
    const InputSource source = (o.autopilot && o.piloted == 0) ? InputSource::Autopilot : InputSource::Keyboard;
    auto s = std::make_unique<PlaySession>(std::move(files), o, source, game::InputScript{}, warnings);
    s->setAudio(sound_);
    return s;
}

LevelExit Arcade::playOne(PlaySession& session, const LevelFrame& frame) {
    PauseMenuShell shell(session, frame);
    traceScreen("level " + session.options().levelPath);
    const int rc = playWindow(session, ctx_, &shell);
    if (rc != kExitOk) rc_ = rc;
    // A bounded run (--ticks), a stop signal or the loop's own end: the game ends with the level.
    if (shell.exit() == LevelExit::Playing || session.options().ticks) return LevelExit::QuitGame;
    return shell.exit();
}

Flow Arcade::playSingle(const std::string& path) {
    game::RunFilesLoad load = game::loadRunFiles(path);
    printDiagnostics(load.diagnostics, true);
    if (!load.files) {
        game::Menu menu(std::filesystem::path(path).filename().string() + " DOES NOT LOAD", {"Back"});
        return problems("level", load.diagnostics, menu) == Flow::Quit ? Flow::Quit : Flow::Back;
    }
    std::unique_ptr<PlaySession> s = session(std::move(load.files), path, load.diagnostics);
    const LevelExit exit = playOne(*s, {});
    if (exit == LevelExit::QuitGame) return Flow::Quit;
    if (exit == LevelExit::QuitToTitle) return Flow::Back;
    const game::Simulation& sim = s->sim();
    return offerScore(levelTableKey(levelTitle(sim.world().level().name, path)), sim.world().hero().score, sim.tickCount());
}

Flow Arcade::campaign(const std::string& file) {
    const std::string path = file.empty() ? game::shippedCampaignPath() : file;
    const game::CampaignLoad cl = game::loadCampaign(path);
    printDiagnostics(cl.diagnostics, true);
    if (!cl.campaign) {
        game::Menu menu("THE CAMPAIGN DOES NOT LOAD", {"Back"});
        return problems("campaign", cl.diagnostics, menu) == Flow::Quit ? Flow::Quit : Flow::Back;
    }
    return campaignLevels(*cl.campaign);
}

Flow Arcade::campaignLevels(const game::Campaign& c) {
    const std::size_t count = c.levels.size();
    LevelFrame frame;
    frame.campaign = true;
    int health = -1;
    std::uint64_t ticks = 0;
    for (std::size_t i = 0; i < count; ++i) {
        frame.label = "LEVEL " + std::to_string(i + 1) + "/" + std::to_string(count);
        game::RunFilesLoad load = loadCampaignLevel(c, i, health);
        if (!load.files) {
            game::Menu menu(frame.label + " DOES NOT LOAD", {"Skip level", "Quit to title"});
            const Flow f = problems("campaign level", load.diagnostics, menu);
            if (f == Flow::Quit) return Flow::Quit;
            if (f == Flow::Chosen && menu.selected() == 0) continue;  // skipped: the score and health go on
            return Flow::Back;
        }
        std::unique_ptr<PlaySession> s = session(std::move(load.files), c.levels[i].path, load.diagnostics);
        const LevelExit exit = playOne(*s, frame);
        if (exit == LevelExit::QuitGame) return Flow::Quit;
        if (exit == LevelExit::QuitToTitle) return Flow::Back;
        const game::Simulation& sim = s->sim();
        for (int p = 0; p < sim.players(); ++p) frame.carried[static_cast<std::size_t>(p)] += sim.world().hero(p).score;
        ticks += sim.tickCount();
        health = carriedHealthOf(sim);
        if (sim.outcome() != game::Outcome::Completed) return offerScore(campaignTableKey(c.name), frame.carried[0], ticks);
    }
    game::Menu menu("VICTORY", {"Continue"});
    const std::vector<render::HudLine> lines = {{"Every level of the campaign cleared."},
                                                {"FINAL SCORE " + std::to_string(frame.carried[0]), render::Colour{1.0f, 0.85f, 0.3f, 1}},
                                                {"TIME " + std::to_string(ticks / 60 / 60) + ":" + (ticks / 60 % 60 < 10 ? "0" : "") +
                                                 std::to_string(ticks / 60 % 60)}};
    if (menuScreen("victory", menu, lines, "Enter: continue") == Flow::Quit) return Flow::Quit;
    return offerScore(campaignTableKey(c.name), frame.carried[0], ticks);
}

Flow Arcade::offerScore(const std::string& key, std::int64_t score, std::uint64_t ticks) {
    if (scoresPath_.empty()) return Flow::Back;
    const scores::HighScores tables = readScores(scoresPath_);
    if (!scores::qualifies(tables.table(key), score, ticks)) return highScores(key, -1);
    const std::optional<std::string> name = enterName(key, score);
    if (!name) return Flow::Quit;
    const int rank = saveScore(scoresPath_, key, {*name, score, ticks, todayUtc()});
    return highScores(key, rank);
}

}  // namespace deixis::app
