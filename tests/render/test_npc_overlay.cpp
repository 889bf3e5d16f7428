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
