// GoalNetwork acceptance tests: the paper's sit-on-chair example, Figure 2, summing, re-firing, targets.
#include <catch2/catch.hpp>

#include <array>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "deixis/ai/goals.hpp"

using namespace deixis::ai;

namespace {

constexpr SlotMask bit(int slot) { return SlotMask{1} << slot; }

GoalNetwork buildOrFail(const GoalNetworkSpec& spec) {
    GoalNetworkBuild b = GoalNetwork::build(spec);
    std::string errors;
    for (const Diagnostic& d : b.diagnostics) errors += format(d) + "\n";
    INFO(errors);
    REQUIRE(b.diagnostics.empty());
    REQUIRE(b.network.has_value());
    return std::move(*b.network);
}

// Section 4/6 of the paper: GoalSitOn with preconditions Near, FacingAwayFrom; behaviors Goto,
// FaceAwayFrom, SitOn. The goal is asserted (strength 1) on every slot holding a chair.
namespace sit {
enum Pred { kSitOn, kNear, kFacingAway, kChair, kPredCount };
enum Beh { kGoto, kFaceAway, kSit, kBehCount };

GoalNetworkSpec spec(float strength = 1.0f) {
    GoalNetworkSpec s;
    s.predicateCount = kPredCount;
    s.behaviorCount = kBehCount;
    s.slots = 8;
    s.goals = {{kSitOn, {{kNear, false}, {kFacingAway, false}}, kSit, {}},
               {kNear, {}, kGoto, {}},
               {kFacingAway, {}, kFaceAway, {}}};
    s.assertions = {{kSitOn, strength, kChair, false, -1, {}}};
    return s;
}
}  // namespace sit

}  // namespace

TEST_CASE("GoalSitOn: goto, then face away, then sit, on the chair's slot", "[goals]") {
    using namespace sit;
    const GoalNetwork net = buildOrFail(spec());
    GoalScratch scratch = net.makeScratch();
    std::array<SlotMask, kPredCount> m{};
    m[kChair] = bit(3);  // the chair sits in slot 3; slot 0 holds something else near us
    m[kNear] = bit(0);

    SECTION("not near: Goto fires on the chair, nothing else") {
        net.evaluate(m.data(), nullptr, nullptr, scratch);
        const BehaviorChoice go = net.best(scratch, kGoto, nullptr);
        CHECK(go.slot == 3);
        CHECK(go.strength == 1.0f);
        CHECK_FALSE(net.best(scratch, kFaceAway, nullptr).active());
        CHECK_FALSE(net.best(scratch, kSit, nullptr).active());
        CHECK(net.strength(scratch, kNear)[3] == 1.0f);
        CHECK(net.strength(scratch, kFacingAway)[3] == 0.0f);  // only the FIRST unsatisfied precondition
    }
    SECTION("near but not facing away: FaceAwayFrom fires") {
        m[kNear] |= bit(3);
        net.evaluate(m.data(), nullptr, nullptr, scratch);
        CHECK_FALSE(net.best(scratch, kGoto, nullptr).active());
        CHECK(net.best(scratch, kFaceAway, nullptr).slot == 3);
        CHECK_FALSE(net.best(scratch, kSit, nullptr).active());
    }
    SECTION("near and facing away: SitOn fires") {
        m[kNear] |= bit(3);
        m[kFacingAway] = bit(3);
        net.evaluate(m.data(), nullptr, nullptr, scratch);
        CHECK_FALSE(net.best(scratch, kGoto, nullptr).active());
        CHECK_FALSE(net.best(scratch, kFaceAway, nullptr).active());
        CHECK(net.best(scratch, kSit, nullptr).slot == 3);
        CHECK(net.best(scratch, kSit, nullptr).strength == 1.0f);
    }
    SECTION("already sitting: the goal is satisfied, every behavior is idle") {
        m[kSitOn] = bit(3);
        net.evaluate(m.data(), nullptr, nullptr, scratch);
        for (int b = 0; b < kBehCount; ++b) CHECK_FALSE(net.best(scratch, b, nullptr).active());
    }
}

TEST_CASE("Re-firing: near is clobbered after face-away started, goto fires again next tick", "[goals]") {
    using namespace sit;
    const GoalNetwork net = buildOrFail(spec());
    GoalScratch scratch = net.makeScratch();
    std::array<SlotMask, kPredCount> m{};
    m[kChair] = bit(1);

    std::vector<int> fired;  // behavior chosen each tick
    auto tick = [&] {
        net.evaluate(m.data(), nullptr, nullptr, scratch);
        int chosen = -1;
        for (int b = 0; b < kBehCount; ++b)
            if (net.best(scratch, b, nullptr).active()) chosen = b;
        fired.push_back(chosen);
    };
    tick();                  // far away: goto
    m[kNear] = bit(1);
    tick();                  // arrived: face away
    tick();                  // still turning
    m[kNear] = 0;            // pushed away from the chair mid-turn
    tick();                  // goto again, no recovery transition written anywhere
    m[kNear] = bit(1);
    m[kFacingAway] = bit(1);  // turning finished while it walked back
    tick();
    CHECK(fired == std::vector<int>{kGoto, kFaceAway, kFaceAway, kGoto, kSit});
}

// Figure 2 of the paper: holding and sitting. LookingAwayFrom has no behavior of its own: sitting asks
// for \+ looking_at, which propagates a NEGATIVE strength to looking_at, whose behavior (look_at) then
// receives a negative strength, i.e. "look away from it".
namespace fig2 {
enum Pred { kHolding, kHandAt, kNear, kFacing, kLookingAt, kSittingOn, kFacingAway, kWantBall, kWantSit, kPredCount };
enum Beh { kGrasp, kReach, kGoto, kTurnTo, kLookAt, kSit, kTurnAway, kBehCount };

GoalNetworkSpec spec() {
    GoalNetworkSpec s;
    s.predicateCount = kPredCount;
    s.behaviorCount = kBehCount;
    s.predicateNames = {"holding", "hand_at", "near", "facing", "looking_at", "sitting_on", "facing_away", "want_ball", "want_sit"};
    s.goals = {
        {kHolding, {{kHandAt, false}}, kGrasp, {}},
        {kHandAt, {{kNear, false}, {kFacing, false}, {kLookingAt, false}}, kReach, {}},
        {kNear, {{kLookingAt, false}}, kGoto, {}},  // walk where you look
        {kFacing, {}, kTurnTo, {}},
        {kLookingAt, {}, kLookAt, {}},
        {kSittingOn, {{kNear, false}, {kFacingAway, false}, {kLookingAt, true}}, kSit, {}},
        {kFacingAway, {}, kTurnAway, {}},
    };
    s.assertions = {{kHolding, 2.0f, kWantBall, false, -1, {}}, {kSittingOn, 1.0f, kWantSit, false, -1, {}}};
    return s;
}
}  // namespace fig2

TEST_CASE("Figure 2: reach, grasp and sit, LookingAwayFrom as a negative goal on LookingAt", "[goals]") {
    using namespace fig2;
    const GoalNetwork net = buildOrFail(spec());
    GoalScratch scratch = net.makeScratch();
    std::array<SlotMask, kPredCount> m{};
    m[kWantBall] = bit(0);  // ball in slot 0
    m[kWantSit] = bit(1);   // chair in slot 1

    SECTION("nothing established: both goals bottom out in looking at their objects, the ball wins") {
        net.evaluate(m.data(), nullptr, nullptr, scratch);
        // holding -> hand_at -> near (first unsatisfied) -> looking_at; sitting_on -> near -> looking_at.
        CHECK(net.strength(scratch, kNear)[0] == 2.0f);
        CHECK(net.strength(scratch, kNear)[1] == 1.0f);
        const BehaviorChoice look = net.best(scratch, kLookAt, nullptr);
        CHECK(look.slot == 0);
        CHECK(look.strength == 2.0f);
        CHECK(net.behaviorStrength(scratch, kLookAt)[1] == 1.0f);
        CHECK_FALSE(net.best(scratch, kGoto, nullptr).active());
    }
    SECTION("looking at the ball: goto the ball; reach once near and facing; grasp once the hand is there") {
        m[kLookingAt] = bit(0);
        net.evaluate(m.data(), nullptr, nullptr, scratch);
        CHECK(net.best(scratch, kGoto, nullptr).slot == 0);
        m[kNear] = bit(0);
        net.evaluate(m.data(), nullptr, nullptr, scratch);
        CHECK(net.best(scratch, kTurnTo, nullptr).slot == 0);
        m[kFacing] = bit(0);
        net.evaluate(m.data(), nullptr, nullptr, scratch);
        CHECK(net.best(scratch, kReach, nullptr).slot == 0);
        CHECK_FALSE(net.best(scratch, kTurnTo, nullptr).active());
        m[kHandAt] = bit(0);
        net.evaluate(m.data(), nullptr, nullptr, scratch);
        CHECK(net.best(scratch, kGrasp, nullptr).slot == 0);
        CHECK(net.best(scratch, kGrasp, nullptr).strength == 2.0f);
    }
    SECTION("at the chair, facing away but still staring at it: look_at gets -1 (look away), then sit") {
        m[kWantBall] = 0;
        m[kNear] = bit(1);
        m[kFacingAway] = bit(1);
        m[kLookingAt] = bit(1);
        net.evaluate(m.data(), nullptr, nullptr, scratch);
        CHECK(net.strength(scratch, kLookingAt)[1] == -1.0f);
        const BehaviorChoice look = net.best(scratch, kLookAt, nullptr);
        CHECK(look.slot == 1);
        CHECK(look.strength == -1.0f);  // the sign says: achieve NOT looking_at
        CHECK_FALSE(net.best(scratch, kSit, nullptr).active());
        m[kLookingAt] = 0;  // looked away
        net.evaluate(m.data(), nullptr, nullptr, scratch);
        CHECK_FALSE(net.best(scratch, kLookAt, nullptr).active());  // negative goal satisfied: nothing to do
        CHECK(net.best(scratch, kSit, nullptr).slot == 1);
    }
}

TEST_CASE("A negative goal goes to the behavior, not to the preconditions of achieving the predicate", "[goals]") {
    using namespace sit;
    GoalNetworkSpec s = spec();
    s.assertions = {{kSitOn, -3.0f, kChair, false, -1, {}}};  // get OFF the chair
    const GoalNetwork net = buildOrFail(s);
    GoalScratch scratch = net.makeScratch();
    std::array<SlotMask, kPredCount> m{};
    m[kChair] = bit(2);
    m[kSitOn] = bit(2);
    net.evaluate(m.data(), nullptr, nullptr, scratch);
    CHECK(net.best(scratch, kSit, nullptr).slot == 2);
    CHECK(net.best(scratch, kSit, nullptr).strength == -3.0f);
    CHECK_FALSE(net.best(scratch, kGoto, nullptr).active());
    m[kSitOn] = 0;  // already standing: satisfied
    net.evaluate(m.data(), nullptr, nullptr, scratch);
    CHECK_FALSE(net.best(scratch, kSit, nullptr).active());
}

TEST_CASE("Summing: a precondition shared by two goals receives the sum of their strengths", "[goals]") {
    enum { kAttack, kTalk, kNear, kEnemy, kFriend, kN };
    GoalNetworkSpec s;
    s.predicateCount = kN;
    s.behaviorCount = 3;  // 0 goto, 1 strike, 2 chat
    s.goals = {{kAttack, {{kNear, false}}, 1, {}}, {kTalk, {{kNear, false}}, 2, {}}, {kNear, {}, 0, {}}};
    s.assertions = {{kAttack, 2.0f, kEnemy, false, -1, {}}, {kTalk, 0.5f, kFriend, false, -1, {}}};
    const GoalNetwork net = buildOrFail(s);
    GoalScratch scratch = net.makeScratch();
    std::array<SlotMask, kN> m{};
    m[kEnemy] = bit(4) | bit(5);
    m[kFriend] = bit(5);  // slot 5 is both (a traitor): near gets 2 + 0.5 there
    net.evaluate(m.data(), nullptr, nullptr, scratch);
    CHECK(net.strength(scratch, kNear)[4] == 2.0f);
    CHECK(net.strength(scratch, kNear)[5] == 2.5f);
    const BehaviorChoice go = net.best(scratch, 0, nullptr);
    CHECK(go.slot == 5);
    CHECK(go.strength == 2.5f);

    SECTION("opposite signs net out before the satisfaction test") {
        std::vector<float> host(static_cast<std::size_t>(net.nodeCount() * net.slots()), 0.0f);
        host[static_cast<std::size_t>(net.node(kNear) * net.slots() + 5)] = -2.5f;  // host: stay away from 5
        net.evaluate(m.data(), host.data(), nullptr, scratch);
        CHECK(net.strength(scratch, kNear)[5] == 0.0f);
        CHECK(net.best(scratch, 0, nullptr).slot == 4);
    }
}

TEST_CASE("Two goals on different slots: the behavior takes the stronger, equal strength goes to recency", "[goals]") {
    using namespace sit;
    GoalNetworkSpec s = spec();
    s.assertions.clear();
    s.assertions.push_back({kSitOn, 0.0f, -1, false, -1, {}});  // host-asserted goal
    const GoalNetwork net = buildOrFail(s);
    GoalScratch scratch = net.makeScratch();
    std::array<SlotMask, kPredCount> m{};
    std::vector<float> host(static_cast<std::size_t>(net.nodeCount() * net.slots()), 0.0f);
    float* sitOn = host.data() + net.node(kSitOn) * net.slots();

    sitOn[2] = 1.0f;
    sitOn[6] = 1.5f;
    net.evaluate(m.data(), host.data(), nullptr, scratch);
    CHECK(net.best(scratch, kGoto, nullptr).slot == 6);

    sitOn[6] = 1.0f;  // a tie
    net.evaluate(m.data(), host.data(), nullptr, scratch);
    std::array<Tick, 8> lastUsed{};
    CHECK(net.best(scratch, kGoto, lastUsed.data()).slot == 2);  // equal recency: lower slot
    lastUsed[6] = 40;
    lastUsed[2] = 39;
    CHECK(net.best(scratch, kGoto, lastUsed.data()).slot == 6);  // slot 6 was targeted more recently
    lastUsed[2] = 41;
    CHECK(net.best(scratch, kGoto, lastUsed.data()).slot == 2);
    CHECK(net.best(scratch, kGoto, nullptr).slot == 2);  // no recency given: slot index
}

TEST_CASE("Goal strength scaled by a per-slot function", "[goals]") {
    using namespace sit;
    GoalNetworkSpec s = spec();
    s.functionCount = 2;
    s.assertions = {{kSitOn, 2.0f, kChair, false, 1, {}}};  // strength * comfort(X)
    const GoalNetwork net = buildOrFail(s);
    GoalScratch scratch = net.makeScratch();
    std::array<SlotMask, kPredCount> m{};
    m[kChair] = bit(0) | bit(1);
    std::vector<float> functions(16, 0.0f);
    functions[8 + 0] = 0.25f;  // function 1, slot 0
    functions[8 + 1] = 0.75f;  // function 1, slot 1
    net.evaluate(m.data(), nullptr, functions.data(), scratch);
    CHECK(net.strength(scratch, kSitOn)[0] == 0.5f);
    CHECK(net.strength(scratch, kSitOn)[1] == 1.5f);
    CHECK(net.best(scratch, kGoto, nullptr).slot == 1);
}

TEST_CASE("Negated condition on an assertion: flee from every slot that is not a friend", "[goals]") {
    enum { kAway, kFriend, kVisible, kN };
    GoalNetworkSpec s;
    s.predicateCount = kN;
    s.behaviorCount = 1;
    s.slots = 4;
    s.goals = {{kAway, {}, 0, {}}};
    s.assertions = {{kAway, 1.0f, kFriend, true, -1, {}}};
    const GoalNetwork net = buildOrFail(s);
    GoalScratch scratch = net.makeScratch();
    std::array<SlotMask, kN> m{};
    m[kFriend] = bit(0) | bit(2);
    net.evaluate(m.data(), nullptr, nullptr, scratch);
    const std::span<const float> away = net.strength(scratch, kAway);
    CHECK(std::vector<float>(away.begin(), away.end()) == std::vector<float>{0, 1, 0, 1});

    SECTION("empty slots are nobody: no goal lands on them") {
        net.evaluate(m.data(), nullptr, nullptr, scratch, /*occupied=*/bit(0) | bit(1) | bit(2));
        const std::span<const float> held = net.strength(scratch, kAway);
        CHECK(std::vector<float>(held.begin(), held.end()) == std::vector<float>{0, 1, 0, 0});
        CHECK(net.best(scratch, 0, nullptr).slot == 1);
    }
}

TEST_CASE("Self goals on nullary predicates fire with empty memory, on one lane", "[goals]") {
    // wander achieves the nullary content/0; roam is asserted when \+ busy (nullary) or on any seen hero.
    enum { kContent, kBusy, kHero, kFar, kN };
    GoalNetworkSpec s;
    s.predicateCount = kN;
    s.behaviorCount = 2;  // 0 wander (achieves content), 1 flee (achieves far)
    s.slots = 8;
    s.nullary = {1, 1, 0, 0};
    s.goals = {{kContent, {}, 0, {}}, {kFar, {}, 1, {}}};
    s.assertions = {{kContent, 0.3f, kBusy, true, -1, {}}, {kFar, 2.0f, kBusy, true, -1, {}}};
    const GoalNetwork net = buildOrFail(s);
    GoalScratch scratch = net.makeScratch();
    std::array<SlotMask, kN> m{};

    // Nothing in memory: the self goal still fires (slot 0 is its lane), the object goal does not.
    net.evaluate(m.data(), nullptr, nullptr, scratch, /*occupied=*/0);
    const std::span<const float> content = net.strength(scratch, kContent);
    CHECK(std::vector<float>(content.begin(), content.end()) == std::vector<float>{0.3f, 0, 0, 0, 0, 0, 0, 0});
    CHECK(net.best(scratch, 0, nullptr).slot == 0);
    CHECK_FALSE(net.best(scratch, 1, nullptr).active());

    // Slots 3 and 5 held: the object goal lands there only; the self goal stays one lane.
    net.evaluate(m.data(), nullptr, nullptr, scratch, bit(3) | bit(5));
    CHECK(net.best(scratch, 1, nullptr).slot == 3);
    const std::span<const float> again = net.strength(scratch, kContent);
    CHECK(std::vector<float>(again.begin(), again.end()) == std::vector<float>{0.3f, 0, 0, 0, 0, 0, 0, 0});

    // Busy (nullary, all bits): neither fires; content satisfied (its bits set): wander idles.
    m[kBusy] = ~SlotMask{0};
    net.evaluate(m.data(), nullptr, nullptr, scratch, 0);
    CHECK_FALSE(net.best(scratch, 0, nullptr).active());
    m[kBusy] = 0;
    m[kContent] = ~SlotMask{0};
    net.evaluate(m.data(), nullptr, nullptr, scratch, 0);
    CHECK_FALSE(net.best(scratch, 0, nullptr).active());

    SECTION("a unary condition makes a self goal fire when some occupied slot satisfies it") {
        GoalNetworkSpec u = s;
        u.assertions = {{kContent, 1.0f, kHero, false, -1, {}}};
        const GoalNetwork un = buildOrFail(u);
        GoalScratch us = un.makeScratch();
        std::array<SlotMask, kN> mu{};
        mu[kHero] = bit(6);
        un.evaluate(mu.data(), nullptr, nullptr, us, /*occupied=*/bit(2));  // the hero bit is on an empty slot
        CHECK_FALSE(un.best(us, 0, nullptr).active());
        un.evaluate(mu.data(), nullptr, nullptr, us, bit(2) | bit(6));
        CHECK(un.best(us, 0, nullptr).slot == 0);
    }
}

TEST_CASE("Precondition cycles and bad indices are rejected with positioned errors", "[goals]") {
    GoalNetworkSpec s;
    s.file = "brains/loop.pl";
    s.predicateCount = 4;
    s.behaviorCount = 1;
    s.predicateNames = {"eat", "cook", "shop", "rest"};
    s.goals = {{0, {{1, false}}, -1, {3, 1}}, {1, {{2, false}}, -1, {4, 1}}, {2, {{0, true}}, -1, {5, 1}},
               {3, {}, 0, {6, 1}}};

    GoalNetworkBuild b = GoalNetwork::build(s);
    REQUIRE_FALSE(b.network.has_value());
    REQUIRE(b.diagnostics.size() == 1);
    CHECK(format(b.diagnostics[0]) == "brains/loop.pl:3:1: error: preconditions form a cycle: eat -> cook -> shop -> eat");

    SECTION("self-precondition") {
        s.goals = {{3, {{3, false}}, 0, {7, 2}}};
        b = GoalNetwork::build(s);
        REQUIRE(b.diagnostics.size() == 1);
        CHECK(format(b.diagnostics[0]) == "brains/loop.pl:7:2: error: preconditions form a cycle: rest -> rest");
    }
    SECTION("a cycle hanging below an acyclic goal names only the cycle") {
        s.goals = {{3, {{1, false}}, 0, {2, 1}}, {1, {{2, false}}, -1, {4, 1}}, {2, {{1, false}}, -1, {5, 1}}};
        b = GoalNetwork::build(s);
        REQUIRE(b.diagnostics.size() == 1);
        CHECK(format(b.diagnostics[0]) == "brains/loop.pl:4:1: error: preconditions form a cycle: cook -> shop -> cook");
    }
    SECTION("out-of-range behavior, precondition, function; duplicate spec") {
        s.goals = {{0, {{9, false}}, 5, {1, 1}}, {0, {}, -1, {2, 1}}};
        s.assertions = {{1, 1.0f, 2, false, 3, {8, 4}}};
        b = GoalNetwork::build(s);
        REQUIRE_FALSE(b.network.has_value());
        std::vector<std::string> lines;
        for (const Diagnostic& d : b.diagnostics) lines.push_back(format(d));
        CHECK(lines == std::vector<std::string>{
                           "brains/loop.pl:1:1: error: behavior index 5 of 'eat' out of range",
                           "brains/loop.pl:1:1: error: precondition index 9 of 'eat' out of range",
                           "brains/loop.pl:2:1: error: preconditions of 'eat' are declared twice (first at line 1)",
                           "brains/loop.pl:8:4: error: function index 3 out of range",
                       });
    }
    SECTION("diamond (shared precondition) is not a cycle") {
        s.goals = {{0, {{1, false}, {2, false}}, -1, {}}, {1, {{3, false}}, -1, {}}, {2, {{3, false}}, -1, {}}};
        b = GoalNetwork::build(s);
        CHECK(b.diagnostics.empty());
        REQUIRE(b.network.has_value());
        CHECK(b.network->nodeCount() == 4);
        CHECK(b.network->nodePredicate(3) == 3);  // the shared leaf comes after both parents
    }
}

namespace {

// A random acyclic network: predicate i may only have preconditions j > i; goals asserted on 0..7 when
// one of 16..23 holds, some scaled by function 0.
GoalNetworkSpec randomSpec(std::mt19937& rng, int preds, int behaviors, int slots) {
    GoalNetworkSpec s;
    s.predicateCount = preds;
    s.behaviorCount = behaviors;
    s.functionCount = 1;
    s.slots = slots;
    for (int p = 0; p < 16; ++p) {
        GoalPredicateSpec g;
        g.predicate = p;
        const int pres = static_cast<int>(rng() % 4);
        for (int k = 0; k < pres; ++k)
            g.preconditions.push_back({p + 1 + static_cast<int>(rng() % static_cast<unsigned>(preds - 1 - p)), rng() % 3 == 0});
        g.behavior = static_cast<int>(rng() % static_cast<unsigned>(behaviors + 1)) - 1;
        s.goals.push_back(g);
    }
    for (int a = 0; a < 6; ++a)
        s.assertions.push_back({static_cast<int>(rng() % 8), static_cast<float>(static_cast<int>(rng() % 9) - 3),
                                16 + static_cast<int>(rng() % 8), rng() % 2 == 0, a % 3 == 0 ? 0 : -1, {}});
    return s;
}

}  // namespace

TEST_CASE("Batched evaluation equals one-NPC evaluation, for u64 and predicate-major byte masks", "[goals]") {
    constexpr int kPreds = 24;
    constexpr int kBehaviors = 10;
    constexpr int kNpcs = 57;
    std::mt19937 rng(1234);
    const GoalNetworkSpec s = randomSpec(rng, kPreds, kBehaviors, 8);
    const GoalNetwork net = buildOrFail(s);

    std::vector<SlotMask> masks(static_cast<std::size_t>(kNpcs * kPreds));
    std::vector<std::uint8_t> bytes(masks.size());
    std::vector<Tick> lastUsed(static_cast<std::size_t>(kNpcs * 8));
    std::vector<float> functions(static_cast<std::size_t>(kNpcs * 8));
    for (int n = 0; n < kNpcs; ++n) {
        for (int p = 0; p < kPreds; ++p) {
            const auto m = static_cast<std::uint8_t>(rng());
            masks[static_cast<std::size_t>(n * kPreds + p)] = m;
            bytes[static_cast<std::size_t>(p * kNpcs + n)] = m;
        }
        for (int i = 0; i < 8; ++i) {
            lastUsed[static_cast<std::size_t>(n * 8 + i)] = rng() % 4;
            functions[static_cast<std::size_t>(n * 8 + i)] = static_cast<float>(rng() % 5) * 0.5f;
        }
    }

    GoalScratch scratch = net.makeScratch();
    std::vector<BehaviorChoice> single(static_cast<std::size_t>(kNpcs * kBehaviors));
    int active = 0;
    for (int n = 0; n < kNpcs; ++n) {
        net.evaluate(&masks[static_cast<std::size_t>(n * kPreds)], nullptr, &functions[static_cast<std::size_t>(n * 8)], scratch);
        for (int b = 0; b < kBehaviors; ++b) {
            single[static_cast<std::size_t>(n * kBehaviors + b)] = net.best(scratch, b, &lastUsed[static_cast<std::size_t>(n * 8)]);
            active += single[static_cast<std::size_t>(n * kBehaviors + b)].active();
        }
    }
    CHECK(active > kNpcs);  // the workload is not trivially idle

    auto same = [&](const std::vector<BehaviorChoice>& got) {
        for (std::size_t i = 0; i < single.size(); ++i) {
            INFO("npc " << i / kBehaviors << " behavior " << i % kBehaviors);
            REQUIRE(got[i].slot == single[i].slot);
            REQUIRE(got[i].strength == single[i].strength);
        }
    };
    GoalBatch batch;
    batch.npcs = kNpcs;
    batch.lastUsed = lastUsed.data();
    batch.functions = functions.data();
    std::vector<BehaviorChoice> out(single.size());
    batch.choices = out.data();

    batch.masks = masks.data();
    batch.maskStride = kPreds;
    net.evaluateBatch(batch, scratch);
    same(out);

    // With every slot occupied the occupancy input changes nothing.
    const std::vector<SlotMask> full(kNpcs, allSlots(8));
    batch.occupied = full.data();
    std::fill(out.begin(), out.end(), BehaviorChoice{});
    net.evaluateBatch(batch, scratch);
    same(out);
    batch.occupied = nullptr;

    std::fill(out.begin(), out.end(), BehaviorChoice{});
    batch.masks = nullptr;
    batch.byteMasks = bytes.data();
    net.evaluateBatch(batch, scratch);
    same(out);
}

TEST_CASE("The 8-slot fast path agrees with the general path", "[goals]") {
    // The same networks at 8 and 9 slots, the 9th slot always empty: slots 0..7 must agree bit for bit.
    std::mt19937 rng(99);
    for (int round = 0; round < 20; ++round) {
        const std::uint32_t seed = rng();
        std::mt19937 a(seed);
        std::mt19937 b(seed);
        const GoalNetwork n8 = buildOrFail(randomSpec(a, 24, 10, 8));
        const GoalNetwork n9 = buildOrFail(randomSpec(b, 24, 10, 9));
        GoalScratch s8 = n8.makeScratch();
        GoalScratch s9 = n9.makeScratch();
        std::vector<SlotMask> masks(24);
        for (SlotMask& m : masks) m = rng() & 0xffu;
        std::vector<float> f8(8);
        std::vector<float> f9(9, 0.0f);
        for (int i = 0; i < 8; ++i) f8[static_cast<std::size_t>(i)] = f9[static_cast<std::size_t>(i)] = static_cast<float>(rng() % 4);
        n8.evaluate(masks.data(), nullptr, f8.data(), s8);
        n9.evaluate(masks.data(), nullptr, f9.data(), s9, allSlots(8));  // slot 8 holds nothing
        for (int p = 0; p < 24; ++p) {
            const std::span<const float> x = n8.strength(s8, p);
            const std::span<const float> y = n9.strength(s9, p);
            REQUIRE(x.size() + (y.empty() ? 0 : 1) == y.size());
            for (std::size_t i = 0; i < x.size(); ++i) REQUIRE(x[i] == y[i]);
        }
        for (int beh = 0; beh < 10; ++beh) {
            REQUIRE(n8.best(s8, beh, nullptr).slot == n9.best(s9, beh, nullptr).slot);
            REQUIRE(n8.best(s8, beh, nullptr).strength == n9.best(s9, beh, nullptr).strength);
        }
    }
}

TEST_CASE("Non-finite scaled strengths count as no goal and do not spill into other slots", "[goals]") {
    using namespace sit;
    GoalNetworkSpec s = spec();
    s.functionCount = 1;
    s.assertions = {{kSitOn, 1.0f, kChair, false, 0, {}}};
    const GoalNetwork net = buildOrFail(s);
    GoalScratch scratch = net.makeScratch();
    std::array<SlotMask, kPredCount> m{};
    m[kChair] = bit(0) | bit(1);
    const float inf = std::numeric_limits<float>::infinity();
    std::vector<float> functions = {inf, 0.5f, 0, 0, 0, 0, 0, 0};
    net.evaluate(m.data(), nullptr, functions.data(), scratch);
    const std::span<const float> go = net.behaviorStrength(scratch, kGoto);
    CHECK(std::vector<float>(go.begin(), go.end()) == std::vector<float>{0, 0.5f, 0, 0, 0, 0, 0, 0});
    CHECK(net.best(scratch, kGoto, nullptr).slot == 1);

    GoalNetworkSpec bad = spec();
    bad.assertions = {{kSitOn, std::numeric_limits<float>::quiet_NaN(), kChair, false, -1, {}}};
    CHECK_FALSE(GoalNetwork::build(bad).network.has_value());
}
