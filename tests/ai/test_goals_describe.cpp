// GoalNetwork::describe: the canonical text of a built network; equal texts exactly when the networks agree.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "deixis/ai/brain.hpp"
#include "deixis/ai/goals.hpp"
#include "test_files.hpp"

using namespace deixis::ai;

namespace {

constexpr const char* kHeader = ":- sensor([hero/1, near/1, far/1, friend/1, hurt/0]).\n"
                                "behavior(chase, near, [resource(legs, 2)]).\n"
                                "behavior(flee, far, [resource(legs, 3)]).\n";

// The network of a brain text, described with the brain's own names.
std::string dumpOf(const std::string& text) {
    const Brain b = loadBrain(text, {}, 8);
    std::string errors;
    for (const Diagnostic& d : b.diagnostics) errors += format(d) + "\n";
    INFO(text << errors);
    REQUIRE(b.ok());
    std::vector<std::string> predicates;
    std::vector<std::string> behaviors;
    for (const PredicateInfo& p : b.spec.predicates) predicates.push_back(p.name);
    for (const BehaviorDecl& d : b.spec.behaviors) behaviors.push_back(d.name);
    return describe(*b.goals, predicates, behaviors);
}

}  // namespace

TEST_CASE("describe lists nodes in topological order and every asserted goal with all its fields", "[goals][describe]") {
    const std::string dump = dumpOf(std::string(kHeader) +
                                    "prey(X) :- hero(X), \\+ hurt.\n"
                                    "goal(near, 2.0, prey).\n"
                                    "goal(far, -0.5, \\+ friend).\n"
                                    "goal(hurt, 0.3, true).\n"
                                    "precondition(near, [\\+ far, hero]).\n");
    CHECK(dump ==
          "goal network: 8 slots, 7 predicates, 2 behaviors, 0 functions, 4 nodes, 3 asserted goals\n"
          "node 0 near#1 behavior chase#0 preconditions [\\+ far#2, hero#0]\n"
          "node 1 hero#0 behavior none preconditions []\n"
          "node 2 far#2 behavior flee#1 preconditions []\n"
          "node 3 hurt#4 behavior none preconditions []\n"
          "goal 0 near#1 strength 2 when prey#5 (unary condition) object goal scale none\n"
          "goal 1 far#2 strength -0.5 when \\+ friend#3 (unary condition) object goal scale none\n"
          "goal 2 hurt#4 strength 0.3 when $true#6 (nullary condition) self goal scale none\n");
}

TEST_CASE("describe tells apart networks that differ in anything evaluation reads", "[goals][describe]") {
    const std::string base = std::string(kHeader) + "goal(near, 1, friend).\n";
    SECTION("a negated condition") {
        CHECK(dumpOf(std::string(kHeader) + "goal(near, 1, \\+ friend).\n") != dumpOf(base));
    }
    SECTION("the same text twice is the same network") { CHECK(dumpOf(base) == dumpOf(base)); }
    SECTION("strength, to the last bit") {
        const float next = std::nextafter(1.0f, 2.0f);
        char buf[64];
        std::snprintf(buf, sizeof buf, "%.9g", static_cast<double>(next));
        CHECK(dumpOf(std::string(kHeader) + "goal(near, " + buf + ", friend).\n") != dumpOf(base));
    }
    SECTION("precondition order and negation") {
        const std::string a = dumpOf(base + "precondition(near, [hero, far]).\n");
        CHECK(a != dumpOf(base + "precondition(near, [far, hero]).\n"));
        CHECK(a != dumpOf(base + "precondition(near, [hero, \\+ far]).\n"));
    }
    SECTION("the order of asserted goals (the order strengths are summed in)") {
        CHECK(dumpOf(base + "goal(far, 2, hero).\n") != dumpOf(std::string(kHeader) + "goal(far, 2, hero).\ngoal(near, 1, friend).\n"));
    }
    SECTION("self goal and nullary condition flags") {
        const std::string self = dumpOf(std::string(kHeader) + "goal(hurt, 1, friend).\n");
        CHECK(self.find("when friend#3 (unary condition) self goal") != std::string::npos);
        const std::string nullaryWhen = dumpOf(std::string(kHeader) + "goal(near, 1, hurt).\n");
        CHECK(nullaryWhen.find("when hurt#4 (nullary condition) object goal") != std::string::npos);
    }
    SECTION("a scale function") {
        const std::string scaled = dumpOf(std::string(kHeader) + ":- function(interest/1).\ngoal(near, 1, friend, interest).\n");
        CHECK(scaled.find("scale f0") != std::string::npos);
        CHECK(scaled != dumpOf(base));
    }
}

TEST_CASE("describe without names falls back to indices, still canonical", "[goals][describe]") {
    GoalNetworkSpec s;
    s.predicateCount = 3;
    s.behaviorCount = 1;
    s.goals = {{0, {{1, true}}, 0, {}}};
    s.assertions = {{0, 1.5f, 2, false, -1, {}}};
    const GoalNetworkBuild b = GoalNetwork::build(s);
    REQUIRE(b.network.has_value());
    CHECK(b.network->describe({}, {}) ==
          "goal network: 8 slots, 3 predicates, 1 behaviors, 0 functions, 2 nodes, 1 asserted goals\n"
          "node 0 p0#0 behavior b0#0 preconditions [\\+ p1#1]\n"
          "node 1 p1#1 behavior none preconditions []\n"
          "goal 0 p0#0 strength 1.5 when p2#2 (unary condition) object goal scale none\n");
}

TEST_CASE("describe of a shipped brain's network lists each of its goals", "[goals][describe][brains]") {
    const std::filesystem::path path = std::filesystem::path(DEIXIS_SOURCE_DIR) / "assets" / "brains" / "grunt.pl";
    const std::string text = deixis::test::readFile(path);
    const Brain b = loadBrain(text, {}, 8);
    REQUIRE(b.ok());
    std::vector<std::string> names;
    for (const PredicateInfo& p : b.spec.predicates) names.push_back(p.name);
    std::vector<std::string> behaviors;
    for (const BehaviorDecl& d : b.spec.behaviors) behaviors.push_back(d.name);
    // The network built from goalNetworkSpec (as `deixis brain` sees it) and the one loadBrain holds agree.
    const GoalNetworkBuild rebuilt = GoalNetwork::build(goalNetworkSpec(b.spec, 8));
    REQUIRE(rebuilt.network.has_value());
    const std::string dump = rebuilt.network->describe(names, behaviors);
    CHECK(dump == b.goals->describe(names, behaviors));
    INFO(dump);
    // goal(struck, 2.0, prey). goal(near, 1.0, last_seen). ... each one, in order.
    const char* goals[] = {"goal 0 struck#", "goal 1 near#", "goal 2 far#", "goal 3 watched#", "goal 4 sees_hero#"};
    std::size_t at = 0;
    for (const char* g : goals) {
        const std::size_t found = dump.find(g, at);
        CHECK(found != std::string::npos);
        at = found == std::string::npos ? at : found;
    }
    CHECK(dump.find(" strength 2 when prey#") != std::string::npos);
    CHECK(dump.find("sees_hero#") != std::string::npos);
    CHECK(dump.find("(nullary condition) self goal") != std::string::npos);  // sees_hero, when true
    CHECK(dump.find("behavior attack#1 preconditions [near#") != std::string::npos);
    // A different brain is a different network.
    CHECK(dumpOf(deixis::test::readFile(path.parent_path() / "ghost.pl")) != dump);
}
