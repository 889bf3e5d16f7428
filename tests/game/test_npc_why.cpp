// deixis why on the shipped brains in play: every explanation agrees with what the NPC system computed.
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include <string>

#include "deixis/ai/provenance.hpp"
#include "input/autopilot.hpp"
#include "npc/npc_why.hpp"
#include "sim_fixture.hpp"

using namespace deixis;
using namespace deixis::game;

namespace {

Level dungeon() {
    const std::string rel = "levels/dungeon.lvl";
    return testing::levelFrom(testing::readSource(rel), std::string(DEIXIS_SOURCE_DIR) + "/" + rel);
}

/// No node of a JSON proof tree says the masks disagree with the rules.
bool consistent(const nlohmann::json& node) {
    if (node.value("kind", "") == "inconsistent") return false;
    for (const auto& c : node["children"])
        if (!consistent(c)) return false;
    return true;
}

}  // namespace

TEST_CASE("why agrees with the NPC system for every monster of the dungeon (grunts, ghosts, thieves)", "[why][npc]") {
    const Level level = dungeon();
    std::unique_ptr<Simulation> sim = testing::thinking(level);
    AutopilotState pilot;
    int explained = 0, active = 0;
    for (int t = 1; t <= 900; ++t) {
        sim->tick(autopilot(sim->world(), pilot));
        if (t % 45 != 0) continue;
        const World& world = sim->world();
        for (std::uint32_t e = 0; e < world.entityCapacity(); ++e) {
            const auto [pop, npc] = sim->npcs().mindOf(world, e);
            if (!pop) continue;
            const WhyAnswer a = explainMonster(sim->npcs(), world, e, {});
            INFO("entity " << e << " tick " << t << "\n" << a.text);
            REQUIRE(a.ok);
            const nlohmann::json j = nlohmann::json::parse(a.json);
            CHECK(j["entity"] == e);
            CHECK(j["tick"] == t);
            ++explained;
            // Every behaviour the goal network chose is explained, on its target slot, by a path that reaches it.
            const int nb = pop->brain().behaviorCount();
            int chosen = 0;
            for (int b = 0; b < nb; ++b) chosen += pop->choices[static_cast<std::size_t>(npc * nb + b)].active() ? 1 : 0;
            REQUIRE(j["behaviors"].size() == static_cast<std::size_t>(chosen));
            for (const auto& be : j["behaviors"]) {
                ++active;
                CHECK(be["chosen"] == true);
                bool reaches = false;
                for (const auto& p : be["paths"]) reaches = reaches || p["end"] == "reaches";
                CHECK(reaches);
                for (const auto& c : be["conditions"]) {
                    CHECK(c["truth"] == true);
                    CHECK(consistent(c));
                }
            }
            // Every atom of the brain on every slot: proofs and failures from the executor's own masks.
            const ai::BrainSpec& spec = pop->brain().brain.spec;
            std::vector<ai::RuleMask> masks;
            for (int p = 0; p < pop->stride; ++p) masks.push_back(pop->executor->mask(npc, p));
            for (int p = 0; p < static_cast<int>(spec.predicates.size()); ++p) {
                const ai::PredicateInfo& info = spec.predicates[static_cast<std::size_t>(p)];
                if (info.kind != ai::PredicateKind::Derived || !info.live) continue;
                for (int s = 0; s < (info.arity ? pop->slots : 1); ++s) {
                    const ai::ProofNode n = ai::explainAtom(spec, pop->brain().brain.program, masks, pop->slots, {p, info.arity ? s : -1});
                    CHECK(n.kind != ai::ProofKind::Inconsistent);
                    CHECK(n.truth == ai::atomTruth(masks, {p, info.arity ? s : -1}));
                }
            }
        }
    }
    CHECK(explained > 100);
    CHECK(active >= explained);  // every monster does something (wandering at least)
}

TEST_CASE("why refuses what is not there with one line", "[why][npc]") {
    const Level level = dungeon();
    std::unique_ptr<Simulation> sim = testing::thinking(level);
    testing::run(*sim, 10);
    const World& world = sim->world();
    CHECK(explainMonster(sim->npcs(), world, 0, {}).error == "entity 0 is a hero, not a monster with a brain");
    CHECK(explainMonster(sim->npcs(), world, 100000, {}).error == "no live monster with id 100000");
    std::uint32_t grunt = 0;
    for (std::uint32_t e = 0; e < world.entityCapacity() && !grunt; ++e)
        if (world.aliveAt(e) && world.kindAt(e) == EntityKind::Monster && world.monsterKindAt(e) == MonsterKind::Grunt) grunt = e;
    REQUIRE(grunt > 0);
    WhyQuery q;
    q.atom = "prey(12)";
    CHECK(explainMonster(sim->npcs(), world, grunt, q).error == "atom 'prey(12)': slot 12 is past the last slot (7)");
    q.atom = "chase(x)";
    CHECK(explainMonster(sim->npcs(), world, grunt, q).error == "atom 'chase(x)': the argument must be a slot number 0..7");
    q.atom = "sees_hero";
    const WhyAnswer a = explainMonster(sim->npcs(), world, grunt, q);
    REQUIRE(a.ok);
    CHECK(a.text.find("sees_hero is ") != std::string::npos);
}
