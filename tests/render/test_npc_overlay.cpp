// The window's NPC inspection: F1 draws each thinking monster's working memory; a click shows its mind.
#include <catch2/catch.hpp>

#include "input/autopilot.hpp"
#include "level/level.hpp"
#include "headless.hpp"
#include "render/context.hpp"
#include "render/npc_overlay.hpp"
#include "render/renderer.hpp"
#include "sim/run_files.hpp"
#include "sim/simulation.hpp"

#include <memory>
#include <string>

using namespace deixis;

using deixis::test::Headless;

namespace {

/// The dungeon with its brains, after two seconds of autopilot play: monsters have things in mind.
struct ThinkingDungeon {
    std::unique_ptr<game::RunFiles> files;
    std::unique_ptr<game::Simulation> sim;
    const game::World* world = nullptr;
    ThinkingDungeon() {
        game::RunFilesLoad load = game::loadRunFiles(std::string(DEIXIS_SOURCE_DIR) + "/levels/dungeon.lvl");
        for (const ai::Diagnostic& d : load.diagnostics) FAIL_CHECK(ai::format(d));
        REQUIRE(load.files);
        files = std::move(load.files);
        sim = std::make_unique<game::Simulation>(files->level, files->brains);
        world = &sim->world();
        game::AutopilotState pilot;
        for (int t = 0; t < 120; ++t) sim->tick(game::autopilot(*world, pilot));
    }
};


}  // namespace

TEST_CASE("F1 draws a line from every thinking monster to each object it holds in mind", "[render][npc]") {
    ThinkingDungeon d;
    const game::NpcSystem& npcs = d.sim->npcs();
    std::size_t held = 0;
    for (const game::EntityId id : d.world->monsters())
        if (d.world->alive(id)) held += npcs.memoryOf(*d.world, id.index).size();
    REQUIRE(held > 0);

    Headless h;
    render::drawNpcOverlay(*d.sim, *h.renderer);
    h.renderer->draw(*d.world, 640, 360, {});
    const render::RenderStats with = h.renderer->stats();
    CHECK(with.lineVertices == 2 * held);  // one line (two vertices) per working-memory entry
    CHECK(with.glError == 0);
}

TEST_CASE("clicking a monster shows its working memory, masks and goals for the current tick", "[render][npc]") {
    ThinkingDungeon d;
    game::EntityId target;
    for (const game::EntityId id : d.world->monsters())
        if (d.world->alive(id)) target = id;
    REQUIRE(target.valid());
    const game::EntityView m = d.world->entity(target);

    // A click on the body picks it; a click in an empty corner of the wall picks nothing.
    const std::optional<std::uint32_t> picked = render::pickMonster(*d.world, {m.position.x + 0.2f, m.position.y});
    REQUIRE(picked);
    CHECK(d.world->entity(*picked).position.x == Approx(m.position.x).margin(1.0));
    CHECK_FALSE(render::pickMonster(*d.world, {0.5f, 0.5f}));

    const std::string text = render::inspectorText(*d.sim, *picked);
    CHECK(text.find(game::monsterKindName(d.world->entity(*picked).monsterKind)) != std::string::npos);
    CHECK(text.find("hero") != std::string::npos);  // every shipped brain senses hero/1

    Headless h;
    h.renderer->draw(*d.world, 640, 360, {});
    const render::RenderStats plain = h.renderer->stats();
    REQUIRE(render::drawInspector(*d.sim, *h.renderer, *picked, 0.3f));
    h.renderer->draw(*d.world, 640, 360, {});
    CHECK(h.renderer->stats().overlayInstances > plain.overlayInstances + text.size() / 2);
    CHECK(h.renderer->stats().glError == 0);
}

namespace {

/// A room packed with a crowd of 200 grunts (20 x 10 of them) around the hero, with their brains,
/// after half a second of thinking: far more labels than fit.
struct Crowd {
    std::unique_ptr<game::RunFiles> files;
    std::unique_ptr<game::Simulation> sim;
    Crowd() {
        std::string text = "name = crowd\nhealth_drain = 0\nhero_health = 100000\nmap:\n";
        const int w = 36, h = 18;
        for (int y = 0; y < h; ++y) {
            std::string row(static_cast<std::size_t>(w), '.');
            row.front() = row.back() = '#';
            if (y == 0 || y == h - 1) row.assign(static_cast<std::size_t>(w), '#');
            if (y >= 4 && y < 14)
                for (int x = 8; x < 28; ++x) row[static_cast<std::size_t>(x)] = 'g';
            if (y == 2) row[3] = '@';
            if (y == 16) row[34] = 'X';
            text += row + "\n";
        }
        game::LevelParse p = game::parseLevel(text, std::string(DEIXIS_SOURCE_DIR) + "/tests/levels/crowd.lvl");
        REQUIRE(p.level);
        game::RunFilesLoad load = game::loadLevelBrains(*p.level);
        REQUIRE(load.files);
        files = std::move(load.files);
        sim = std::make_unique<game::Simulation>(files->level, files->brains);
        for (int t = 0; t < 30; ++t) sim->tick({});
    }
};

/// Bright (text) pixels inside a box of a frame.
int inkIn(const render::Image& img, const render::LabelBox& b) {
    int ink = 0;
    for (int y = static_cast<int>(b.y0); y < static_cast<int>(b.y1); ++y)
        for (int x = static_cast<int>(b.x0); x < static_cast<int>(b.x1); ++x) {
            const std::uint8_t* p = &img.rgba[(static_cast<std::size_t>(y) * static_cast<std::size_t>(img.width) + static_cast<std::size_t>(x)) * 4];
            ink += p[0] > 180 && p[1] > 180 && p[2] > 180;
        }
    return ink;
}

}  // namespace

TEST_CASE("F1 labels over a crowd of 200 monsters never overlap, and each one drawn can be read", "[render][npc]") {
    Crowd c;
    REQUIRE(c.sim->world().monsters().size() == 200);
    Headless h(1280, 720);
    render::drawNpcOverlay(*c.sim, *h.renderer);
    h.renderer->draw(c.sim->world(), 1280, 720, {});
    const render::RenderStats& stats = h.renderer->stats();
    const std::vector<render::LabelBox>& boxes = h.renderer->calloutBoxes();
    CHECK(stats.calloutsPlaced + stats.calloutsDropped == 200);
    CHECK(stats.calloutsPlaced == boxes.size());
    CHECK(boxes.size() >= 40);  // a good part of the crowd is labelled ...
    CHECK(stats.calloutsDropped > 0);  // ... and the rest is left out rather than piled up
    CHECK(stats.leaderLines > 0);
    const render::LabelBox screen{0, static_cast<float>(render::hudHeight(720)), 1280, 720};
    for (std::size_t i = 0; i < boxes.size(); ++i) {
        CHECK(boxes[i].inside(screen));
        for (std::size_t j = i + 1; j < boxes.size(); ++j)
            if (boxes[i].overlaps(boxes[j])) FAIL_CHECK("labels " << i << " and " << j << " overlap");
    }
    const render::Image frame = h.frame();
    std::string error;
    render::writePng(std::string(DEIXIS_BINARY_DIR) + "/test-out/overlay_crowd.png", frame, &error);
    int unreadable = 0;
    for (const render::LabelBox& b : boxes) unreadable += inkIn(frame, b) < 10;
    CHECK(unreadable == 0);  // every label shown has its text in it, nothing drawn over it
    CHECK(h.renderer->stats().glError == 0);
}

TEST_CASE("F1 labels go first to the inspected monster, then to those nearest the cursor", "[render][npc]") {
    Crowd c;
    const game::World& world = c.sim->world();
    // The monster farthest from the hero, at the crowd's far corner: the cursor is on it.
    game::EntityId far;
    float best = -1;
    const game::HeroView hero = world.hero();
    for (const game::EntityId id : world.monsters()) {
        const game::EntityView m = world.entity(id);
        const float d = (m.position.x - hero.position.x) * (m.position.x - hero.position.x) +
                        (m.position.y - hero.position.y) * (m.position.y - hero.position.y);
        if (d > best) {
            best = d;
            far = id;
        }
    }
    const game::EntityView m = world.entity(far);
    Headless h(1280, 720);
    render::OverlayFocus focus;
    focus.point = render::Point{m.position.x, m.position.y};
    render::drawNpcOverlay(*c.sim, *h.renderer, focus);
    h.renderer->draw(world, 1280, 720, {});
    REQUIRE_FALSE(h.renderer->calloutBoxes().empty());
    // Its label is the first, right above its body.
    const render::LabelBox first = h.renderer->calloutBoxes().front();
    const render::Point at = h.renderer->camera().worldToScreen({m.position.x, m.position.y});
    CHECK((first.x0 + first.x1) * 0.5f == Approx(at.x).margin(2));
    CHECK(first.y1 <= at.y - m.radius * h.renderer->camera().pixelsPerMetre);
    CHECK(first.y1 >= at.y - m.radius * h.renderer->camera().pixelsPerMetre - 3);

    // The inspected one comes before the cursor's.
    game::EntityId other = world.monsters().front();
    if (other == far) other = world.monsters().back();
    focus.selected = other.index;
    render::drawNpcOverlay(*c.sim, *h.renderer, focus);
    h.renderer->draw(world, 1280, 720, {});
    const render::Point o = h.renderer->camera().worldToScreen({world.entity(other).position.x, world.entity(other).position.y});
    const render::LabelBox sel = h.renderer->calloutBoxes().front();
    CHECK((sel.x0 + sel.x1) * 0.5f == Approx(o.x).margin(2));
}
