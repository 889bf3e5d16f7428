// ArbiterPool tests: the paper's chased NPC (8.2.2), no starvation, hold quanta, determinism.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <vector>

#include "deixis/ai/arbiter.hpp"

using namespace deixis::ai;

namespace {

enum Resource { kLegs, kGaze, kHands, kResourceCount };
enum Behavior { kFlee, kLookAt, kWander, kBehaviorCount };

ArbiterPool makePool(int npcs, int gazeQuantum = 1) {
    ArbiterDef def;
    def.npcs = npcs;
    def.behaviors = kBehaviorCount;
    def.resources = {{"legs", 1}, {"gaze", gazeQuantum}, {"hands", 1}};
    return ArbiterPool(def);
}

}  // namespace

TEST_CASE("Chased NPC: flee keeps the legs every tick while the gaze alternates with the chaser", "[arbiter]") {
    ArbiterPool arbiter = makePool(1);
    constexpr int kDestination = 3;  // slot of the place flee runs to
    constexpr int kChaser = 5;       // slot of the chaser
    // Flee (goal strength 2) wants the legs and the gaze on its destination; look-at (1) wants the chaser.
    const std::vector<ResourceRequest> requests = {
        {kFlee, kLegs, 2.0f, kDestination}, {kFlee, kGaze, 2.0f, kDestination}, {kLookAt, kGaze, 1.0f, kChaser}};

    int legsToFlee = 0;
    int gazeAtDestination = 0;
    int gazeAtChaser = 0;
    int longestWithoutChaser = 0;
    int sinceChaser = 0;
    std::array<ResourceGrant, kResourceCount> grants{};
    for (int tick = 0; tick < 60; ++tick) {
        arbiter.arbitrate(0, requests, grants);
        legsToFlee += grants[kLegs].behavior == kFlee && grants[kLegs].slot == kDestination;
        if (grants[kGaze].behavior == kFlee) {
            CHECK(grants[kGaze].slot == kDestination);
            ++gazeAtDestination;
            longestWithoutChaser = std::max(longestWithoutChaser, ++sinceChaser);
        } else {
            REQUIRE(grants[kGaze].behavior == kLookAt);
            CHECK(grants[kGaze].slot == kChaser);
            ++gazeAtChaser;
            sinceChaser = 0;
        }
        CHECK(grants[kHands].behavior == -1);  // nobody asked: idle
    }
    CHECK(legsToFlee == 60);  // the NPC never stops running
    CHECK(gazeAtDestination >= 12);
    CHECK(gazeAtChaser >= 12);
    CHECK(gazeAtDestination == 40);  // 2:1 priorities, 2:1 share
    CHECK(gazeAtChaser == 20);
    CHECK(longestWithoutChaser <= 2);  // it glances back every third tick
}

TEST_CASE("A lone low-priority request is served within a bounded wait against a high-priority one", "[arbiter]") {
    ArbiterPool arbiter = makePool(1);
    const std::vector<ResourceRequest> requests = {{kFlee, kHands, 100.0f, 0}, {kWander, kHands, 1.0f, 1}};
    std::array<ResourceGrant, kResourceCount> grants{};
    int served = 0;
    int wait = 0;
    int longestWait = 0;
    for (int tick = 0; tick < 1010; ++tick) {
        arbiter.arbitrate(0, requests, grants);
        if (grants[kHands].behavior == kWander) {
            ++served;
            wait = 0;
        } else {
            longestWait = std::max(longestWait, ++wait);
        }
    }
    CHECK(served == 10);          // 1/101 of the ticks
    CHECK(longestWait <= 101);    // ceil(total / own priority)
    CHECK(longestWait >= 99);     // and the high priority really dominates
}

TEST_CASE("A hold quantum keeps the gaze steady for several ticks, without losing fairness", "[arbiter]") {
    ArbiterPool arbiter = makePool(1, 6);
    const std::vector<ResourceRequest> requests = {{kFlee, kGaze, 2.0f, 3}, {kLookAt, kGaze, 1.0f, 5}};
    std::array<ResourceGrant, kResourceCount> grants{};
    std::vector<int> holders;
    for (int tick = 0; tick < 240; ++tick) {
        arbiter.arbitrate(0, requests, grants);
        holders.push_back(grants[kGaze].behavior);
    }
    // Runs of the same holder: every complete run lasts at least the quantum.
    int run = 1;
    int shortest = 1000;
    for (std::size_t i = 1; i < holders.size(); ++i) {
        if (holders[i] == holders[i - 1]) {
            ++run;
        } else {
            shortest = std::min(shortest, run);
            run = 1;
        }
    }
    CHECK(shortest >= 6);
    const auto chaser = std::count(holders.begin(), holders.end(), static_cast<int>(kLookAt));
    CHECK(chaser >= 60);   // at least a quarter of the time
    CHECK(chaser <= 110);  // and still less than half: priorities count

    SECTION("a holder that stops asking loses the resource at once") {
        const int before = arbiter.holder(0, kGaze);
        const int other = before == kFlee ? kLookAt : kFlee;
        const std::vector<ResourceRequest> only = {{other, kGaze, 1.0f, 0}};
        arbiter.arbitrate(0, only, grants);
        CHECK(grants[kGaze].behavior == other);
        CHECK(arbiter.heldTicks(0, kGaze) == 1);
    }
}

TEST_CASE("Requests are deduplicated per behavior, invalid ones ignored, idle credit forgotten", "[arbiter]") {
    ArbiterPool arbiter = makePool(2);
    std::array<ResourceGrant, kResourceCount> grants{};
    const std::vector<ResourceRequest> messy = {
        {kWander, kLegs, 1.0f, 6}, {kWander, kLegs, 3.0f, 4}, {kWander, kLegs, 3.0f, 2},  // best: priority 3, slot 2
        {kLookAt, kLegs, 0.0f, 1},                                                          // zero = no request
        {kLookAt, kLegs, -5.0f, 1},                                                         // negative: ignored
        {7, kLegs, 9.0f, 1},                                                                // unknown behavior
        {kFlee, 9, 9.0f, 1},                                                                // unknown resource
    };
    arbiter.arbitrate(1, messy, grants);
    CHECK(grants[kLegs].behavior == kWander);
    CHECK(grants[kLegs].slot == 2);
    CHECK(grants[kLegs].priority == 3.0f);
    CHECK(grants[kGaze].behavior == -1);
    CHECK(arbiter.holder(0, kLegs) == -1);  // NPC 0 untouched

    // Wander is denied for a while and accumulates credit, then stops asking: its credit is dropped,
    // so it cannot come back later and monopolize the resource with banked credit.
    const std::vector<ResourceRequest> both = {{kFlee, kLegs, 5.0f, 0}, {kWander, kLegs, 1.0f, 0}};
    arbiter.arbitrate(1, both, grants);
    CHECK(grants[kLegs].behavior == kFlee);
    CHECK(arbiter.credit(1, kLegs, kWander) > 0.0f);
    const std::vector<ResourceRequest> fleeOnly = {{kFlee, kLegs, 5.0f, 0}};
    arbiter.arbitrate(1, fleeOnly, grants);
    CHECK(arbiter.credit(1, kLegs, kWander) == 0.0f);

    arbiter.reset(1);
    CHECK(arbiter.holder(1, kLegs) == -1);
    CHECK(arbiter.credit(1, kLegs, kFlee) == 0.0f);
}

TEST_CASE("Arbitration is deterministic and per-NPC", "[arbiter]") {
    ArbiterPool a = makePool(3);
    ArbiterPool b = makePool(3);
    std::array<ResourceGrant, kResourceCount> ga{};
    std::array<ResourceGrant, kResourceCount> gb{};
    for (int tick = 0; tick < 200; ++tick) {
        // Priorities vary with the tick, as goal strengths do.
        const std::vector<ResourceRequest> r = {{kFlee, kGaze, 1.0f + static_cast<float>(tick % 7), 1},
                                                {kLookAt, kGaze, 2.5f, 2},
                                                {kWander, kGaze, static_cast<float>(tick % 3), 3}};
        for (int npc = 0; npc < 3; ++npc) {
            a.arbitrate(npc, r, ga);
            b.arbitrate(npc, r, gb);
            REQUIRE(ga[kGaze].behavior == gb[kGaze].behavior);
            REQUIRE(ga[kGaze].slot == gb[kGaze].slot);
        }
        REQUIRE(a.holder(0, kGaze) == a.holder(2, kGaze));
    }
    // Equal credit and priority: the lower behavior index wins.
    ArbiterPool c = makePool(1);
    const std::vector<ResourceRequest> tie = {{kWander, kHands, 1.0f, 0}, {kLookAt, kHands, 1.0f, 1}};
    c.arbitrate(0, tie, ga);
    CHECK(ga[kHands].behavior == kLookAt);
    c.arbitrate(0, tie, ga);
    CHECK(ga[kHands].behavior == kWander);
}
