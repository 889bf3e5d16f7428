// Introspection tests: one NPC's memory, masks, goals, behaviors and grants dumped as text and as JSON.
#include <catch2/catch.hpp>

#include <array>
#include <optional>
#include <vector>

#include <nlohmann/json.hpp>  // header-only; only checks that the hand-written JSON parses

#include "deixis/ai/introspect.hpp"

using namespace deixis::ai;

namespace {

enum Pred { kSitOn, kNear, kFacingAway, kChair, kPredCount };
enum Beh { kGoto, kFaceAway, kSit, kBehCount };

struct Scene {
    WorkingMemoryPool memory;
    FloatFunctions functions;
    std::optional<GoalNetwork> goals;
    GoalScratch scratch;
    ArbiterPool arbiter;
    std::array<SlotMask, kPredCount> masks{};
    std::array<ResourceGrant, 2> grants{};
    NameTable names;

    Scene() {
        WorkingMemoryDef wd;
        wd.npcs = 2;
        wd.slots = 4;
        memory = WorkingMemoryPool(wd);
        functions = FloatFunctions(2, 4, 1, 0.0f);
        // Object 7 (a threat) is worth more than 42, so it loads first, into slot 0.
        memory.offer(1, std::vector<Appraisal>{{42, 0.5f, 0.25f}, {7, 1.0f, -1.0f}}, 3);
        memory.pin(1, 0);
        memory.markUsed(1, 1, 9);
        functions.set(1, 0, 0, 2.5f);

        GoalNetworkSpec spec;
        spec.predicateCount = kPredCount;
        spec.behaviorCount = kBehCount;
        spec.slots = 4;
        spec.goals = {{kSitOn, {{kNear, false}, {kFacingAway, false}}, kSit, {}},
                      {kNear, {}, kGoto, {}},
                      {kFacingAway, {}, kFaceAway, {}}};
        spec.assertions = {{kSitOn, 1.5f, kChair, false, -1, {}}};
        goals = std::move(GoalNetwork::build(spec).network);
        REQUIRE(goals.has_value());
        scratch = goals->makeScratch();
        masks[kChair] = 0b01;
        masks[kNear] = 0b11;
        goals->evaluate(masks.data(), nullptr, functions.row(1), scratch);

        ArbiterDef ad;
        ad.npcs = 2;
        ad.behaviors = kBehCount;
        ad.resources = {{"legs", 1}, {"gaze", 1}};
        arbiter = ArbiterPool(ad);
        const std::vector<ResourceRequest> req = {{kFaceAway, 0, 1.5f, 0}};  // resource 0 = legs
        arbiter.arbitrate(1, req, grants);

        names.predicates = {"sit_on", "near", "facing_away", "chair"};
        names.behaviors = {"goto", "face_away", "sit"};
        names.functions = {"distance"};
    }
    NpcView view() const {
        NpcView v;
        v.npc = 1;
        v.tick = 12;
        v.memory = &memory;
        v.masks = masks;
        v.goals = &*goals;
        v.scratch = &scratch;
        v.grants = grants;
        v.arbiter = &arbiter;
        v.functions = &functions;
        return v;
    }
};

}  // namespace

TEST_CASE("Text dump shows slots, masks, goal strengths, the chosen behavior and grants", "[introspect]") {
    const Scene scene;
    CHECK(dumpText(scene.view(), scene.names) ==
          "npc 1 tick 12\n"
          "memory (4 slots):\n"
          "  slot 0: handle 7 last_used 3 pinned interest 1 valence -1 distance=2.5\n"
          "  slot 1: handle 42 last_used 9 interest 0.5 valence 0.25 distance=0\n"
          "  slot 2: empty\n"
          "  slot 3: empty\n"
          "predicates:\n"
          "  near: 0 1\n"
          "  chair: 0\n"
          "goals:\n"
          "  sit_on: [1.5 0 0 0]\n"
          "  facing_away: [1.5 0 0 0]\n"
          "behaviors:\n"
          "  face_away -> slot 0 strength 1.5 (chosen)\n"
          "resources:\n"
          "  legs: face_away slot 0 priority 1.5\n"
          "  gaze: idle\n");
}

TEST_CASE("JSON dump carries the same content and parses", "[introspect]") {
    const Scene scene;
    const std::string json = dumpJson(scene.view(), scene.names);
    CHECK(json ==
          R"({"npc":1,"tick":12,"slots":[)"
          R"({"slot":0,"handle":7,"last_used":3,"pinned":true,"interest":1,"valence":-1,"functions":{"distance":2.5}},)"
          R"({"slot":1,"handle":42,"last_used":9,"pinned":false,"interest":0.5,"valence":0.25,"functions":{"distance":0}},)"
          R"({"slot":2,"handle":0,"last_used":0,"pinned":false,"interest":0,"valence":0,"functions":{"distance":0}},)"
          R"({"slot":3,"handle":0,"last_used":0,"pinned":false,"interest":0,"valence":0,"functions":{"distance":0}}],)"
          R"("predicates":{"near":[0,1],"chair":[0]},)"
          R"("goals":{"sit_on":[1.5,0,0,0],"facing_away":[1.5,0,0,0]},)"
          R"("behaviors":[{"name":"face_away","slot":0,"strength":1.5}],)"
          R"("chosen":{"name":"face_away","slot":0,"strength":1.5},)"
          R"("resources":[{"name":"legs","behavior":"face_away","slot":0,"priority":1.5},)"
          R"({"name":"gaze","behavior":null,"slot":-1,"priority":0}]})");
    const nlohmann::json parsed = nlohmann::json::parse(json);
    CHECK(parsed["chosen"]["name"] == "face_away");
    CHECK(parsed["slots"][0]["pinned"] == true);
}

TEST_CASE("Partial views omit sections, unnamed things get index names", "[introspect]") {
    NpcView v;
    v.npc = 3;
    std::array<SlotMask, 3> masks = {0, 0b100, 0};
    v.masks = masks;
    const NameTable none;
    CHECK(dumpText(v, none) == "npc 3 tick 0\npredicates:\n  p1: 2\n");
    CHECK(dumpJson(v, none) == R"({"npc":3,"tick":0,"predicates":{"p1":[2]}})");

    SECTION("handles beyond 2^53 are strings, so JSON readers do not round them") {
        WorkingMemoryDef wd;
        wd.npcs = 1;
        wd.slots = 1;
        WorkingMemoryPool wm(wd);
        wm.load(0, 0xfedcba9876543210ull, 1);
        NpcView w;
        w.memory = &wm;
        const std::string json = dumpJson(w, none);
        CHECK(json.find(R"("handle":"18364758544493064720")") != std::string::npos);
        CHECK(nlohmann::json::parse(json)["slots"][0]["handle"] == "18364758544493064720");
    }
}

TEST_CASE("JSON strings are escaped", "[introspect]") {
    std::string out;
    appendJsonString(out, std::string("a\"b\\c\nd\te\x01\x7f", 11) + "\xc3\xa9");
    CHECK(out == "\"a\\\"b\\\\c\\nd\\te\\u0001\\u007f\xc3\xa9\"");
    CHECK(nlohmann::json::parse(out) == "a\"b\\c\nd\te\x01\x7f\xc3\xa9");

    NameTable odd;
    odd.predicates = {"we\"ird"};
    std::array<SlotMask, 1> masks = {1};
    NpcView v;
    v.masks = masks;
    CHECK(dumpJson(v, odd) == R"({"npc":0,"tick":0,"predicates":{"we\"ird":[0]}})");
}
