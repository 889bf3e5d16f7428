// GoalNetwork::evaluateBatch (the lane kernel) against evaluate() + best() per NPC, bit for bit, on every input.
#include <catch2/catch.hpp>

#include <bit>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "deixis/ai/brain.hpp"
#include "deixis/ai/goals.hpp"
#include "test_files.hpp"

using namespace deixis::ai;

namespace {

GoalNetwork buildOrFail(const GoalNetworkSpec& spec) {
    GoalNetworkBuild b = GoalNetwork::build(spec);
    std::string errors;
    for (const Diagnostic& d : b.diagnostics) errors += format(d) + "\n";
    INFO(errors);
    REQUIRE(b.network.has_value());
    return std::move(*b.network);
}

// A random acyclic network over `preds` predicates exercising every feature: predicate i only has
// preconditions j > i (plain and \+), some nodes without a behavior, behaviors achieving two predicates,
// negative and overflowing strengths, unary / nullary / negated conditions, self goals, scale functions.
GoalNetworkSpec randomNetwork(std::mt19937& rng, int preds, int behaviors, int slots) {
    auto below = [&](int n) { return static_cast<int>(rng() % static_cast<unsigned>(n)); };
    GoalNetworkSpec s;
    s.predicateCount = preds;
    s.behaviorCount = behaviors;
    s.functionCount = 2;
    s.slots = slots;
    s.nullary.assign(static_cast<std::size_t>(preds), 0);
    for (int p = preds - 6; p < preds; ++p)
        if (below(2) == 0) s.nullary[static_cast<std::size_t>(p)] = 1;
    s.nullary[0] = 1;  // a self goal at the top
    const int goals = preds * 2 / 3;
    for (int p = 0; p < goals; ++p) {
        if (below(6) == 0) continue;  // a precondition-only predicate
        GoalPredicateSpec g;
        g.predicate = p;
        const int pres = below(6);
        for (int k = 0; k < pres && p + 1 < preds; ++k)
            g.preconditions.push_back({p + 1 + below(preds - 1 - p), below(3) == 0});
        g.behavior = below(behaviors + 2) - 2 < 0 ? -1 : below(behaviors);
        s.goals.push_back(g);
    }
    const int assertions = 4 + below(10);
    for (int a = 0; a < assertions; ++a) {
        GoalAssertionSpec as;
        as.predicate = below(std::max(1, goals));
        const int kind = below(12);
        as.strength = kind == 0 ? 3.0e38f : kind == 1 ? -2.5e38f : static_cast<float>(below(9) - 3) * (kind == 2 ? 0.1f : 1.0f);
        as.whenPredicate = below(preds);
        as.whenNegated = below(3) == 0;
        as.scaleFunction = below(4) == 0 ? below(2) : -1;
        s.assertions.push_back(as);
    }
    return s;
}

// Everything one batch reads, for `npcs` NPCs of one network, drawn at random.
struct Inputs {
    std::vector<SlotMask> masks;        // NPC-major, stride
    std::size_t stride = 0;
    std::vector<std::uint8_t> bytes;    // predicate-major, byteStride (slots <= 8)
    std::size_t byteStride = 0;
    std::vector<Tick> lastUsed;
    std::vector<SlotMask> occupied;
    std::vector<float> functions;
    std::vector<float> hostGoals;
};

Inputs randomInputs(std::mt19937& rng, const GoalNetworkSpec& s, const GoalNetwork& net, int npcs) {
    Inputs in;
    const auto n = static_cast<std::size_t>(npcs);
    const auto slots = static_cast<std::size_t>(s.slots);
    const SlotMask all = allSlots(s.slots);
    in.stride = static_cast<std::size_t>(s.predicateCount) + 3;  // a wider row than the network reads
    in.masks.assign(n * in.stride, 0);
    in.byteStride = n + 5;
    in.bytes.assign(static_cast<std::size_t>(s.predicateCount) * in.byteStride, 0);
    for (std::size_t k = 0; k < n; ++k)
        for (int p = 0; p < s.predicateCount; ++p) {
            SlotMask m = (rng() & rng() & all) | (rng() % 5 == 0 ? (SlotMask{rng()} << 32) : 0);  // stray high bits
            if (s.nullary[static_cast<std::size_t>(p)]) m = rng() % 2 ? ~SlotMask{0} : 0;
            in.masks[k * in.stride + static_cast<std::size_t>(p)] = m;
            in.bytes[static_cast<std::size_t>(p) * in.byteStride + k] = static_cast<std::uint8_t>(m);
        }
    for (std::size_t i = 0; i < n * slots; ++i) in.lastUsed.push_back(static_cast<Tick>(rng() % 3));  // many ties
    for (std::size_t k = 0; k < n; ++k) in.occupied.push_back(rng() % 4 == 0 ? all : rng() & all);
    const float special[] = {0.0f, -0.0f, 1.0f, 0.5f, -2.0f, 3.0e38f, std::numeric_limits<float>::infinity(),
                             std::numeric_limits<float>::quiet_NaN()};
    for (std::size_t i = 0; i < n * slots * static_cast<std::size_t>(s.functionCount); ++i)
        in.functions.push_back(special[rng() % 8]);
    for (std::size_t i = 0; i < n * slots * static_cast<std::size_t>(net.nodeCount()); ++i)
        in.hostGoals.push_back(rng() % 7 == 0 ? special[rng() % 8] : 0.0f);
    return in;
}

// What the batch must equal: evaluate() + best() per NPC (the per-NPC path evaluateBatch used to be).
std::vector<BehaviorChoice> perNpc(const GoalNetwork& net, const Inputs& in, int npcs, bool hostGoals,
                                   bool functions, bool occupancy) {
    GoalScratch scratch = net.makeScratch();
    const auto slots = static_cast<std::size_t>(net.slots());
    std::vector<BehaviorChoice> out;
    for (std::size_t k = 0; k < static_cast<std::size_t>(npcs); ++k) {
        net.evaluate(&in.masks[k * in.stride],
                     hostGoals ? &in.hostGoals[k * slots * static_cast<std::size_t>(net.nodeCount())] : nullptr,
                     functions ? &in.functions[k * slots * static_cast<std::size_t>(net.functionCount())] : nullptr, scratch,
                     occupancy ? in.occupied[k] : ~SlotMask{0});
        for (int b = 0; b < net.behaviorCount(); ++b) out.push_back(net.best(scratch, b, &in.lastUsed[k * slots]));
    }
    return out;
}

// Same slot and the same strength bits (-0 and NaN included: memcmp-equal floats).
void requireSame(const std::vector<BehaviorChoice>& got, const std::vector<BehaviorChoice>& want, int behaviors) {
    REQUIRE(got.size() == want.size());
    for (std::size_t i = 0; i < got.size(); ++i) {
        INFO("npc " << i / static_cast<std::size_t>(behaviors) << " behavior " << i % static_cast<std::size_t>(behaviors)
                    << ": got slot " << got[i].slot << " strength " << got[i].strength << ", want slot " << want[i].slot
                    << " strength " << want[i].strength);
        REQUIRE(got[i].slot == want[i].slot);
        REQUIRE(std::bit_cast<std::uint32_t>(got[i].strength) == std::bit_cast<std::uint32_t>(want[i].strength));
    }
}

}  // namespace

TEST_CASE("evaluateBatch equals evaluate + best per NPC on random networks and inputs, bit for bit", "[goals][batch]") {
    std::mt19937 rng(7);
    int activeChoices = 0, overflowed = 0, compared = 0;
    for (int round = 0; round < 120; ++round) {
        const int slots = 1 + round % 10;  // 1..8 take the lane kernel, 9 and 10 the per-NPC path
        const int preds = 12 + static_cast<int>(rng() % 30);
        const int behaviors = 1 + static_cast<int>(rng() % 8);
        const GoalNetworkSpec spec = randomNetwork(rng, preds, behaviors, slots);
        const GoalNetwork net = buildOrFail(spec);
        const int sizes[] = {1, 63, 64, 65, 130, 200};
        const int npcs = sizes[round % 6];
        const Inputs in = randomInputs(rng, spec, net, npcs);
        const bool hostGoals = round % 3 == 0;
        const bool functions = round % 4 != 1;
        const bool occupancy = round % 5 != 2;
        const std::vector<BehaviorChoice> want = perNpc(net, in, npcs, hostGoals, functions, occupancy);
        for (const BehaviorChoice& c : want) {
            activeChoices += c.active();
            overflowed += c.active() && !std::isfinite(c.strength);
        }

        GoalBatch batch;
        batch.npcs = npcs;
        batch.lastUsed = in.lastUsed.data();
        batch.occupied = occupancy ? in.occupied.data() : nullptr;
        batch.functions = functions ? in.functions.data() : nullptr;
        batch.hostGoals = hostGoals ? in.hostGoals.data() : nullptr;
        std::vector<BehaviorChoice> got(want.size(), BehaviorChoice{7, 7.0f});  // stale values must be overwritten
        batch.choices = got.data();
        GoalScratch scratch = net.makeScratch();
        INFO("round " << round << " slots " << slots << " npcs " << npcs);

        batch.masks = in.masks.data();
        batch.maskStride = in.stride;
        net.evaluateBatch(batch, scratch);
        requireSame(got, want, behaviors);

        // The same scratch again, from predicate-major bytes: nothing may linger from the first call.
        if (slots <= 8) {
            std::fill(got.begin(), got.end(), BehaviorChoice{7, 7.0f});
            batch.masks = nullptr;
            batch.byteMasks = in.bytes.data();
            batch.byteMaskStride = in.byteStride;
            net.evaluateBatch(batch, scratch);
            requireSame(got, want, behaviors);
        }
        ++compared;
    }
    CHECK(compared == 120);
    CHECK(activeChoices > 2000);  // the networks are not idle
    CHECK(overflowed > 0);        // sums that overflow to inf were exercised
}

TEST_CASE("Every lane kernel (plain C++, SSE2, AVX2, AVX-512) gives the same bits", "[goals][batch]") {
    std::mt19937 rng(21);
    for (int round = 0; round < 24; ++round) {
        const int slots = 1 + round % 8;
        const GoalNetworkSpec spec = randomNetwork(rng, 20 + round, 5, slots);
        const GoalNetwork net = buildOrFail(spec);
        const int npcs = 64 + round * 7;
        const Inputs in = randomInputs(rng, spec, net, npcs);
        const std::vector<BehaviorChoice> want = perNpc(net, in, npcs, round % 2 == 0, true, true);
        for (int kernel = 1; kernel <= 4; ++kernel) {
            INFO("round " << round << " kernel " << kernel);
            detail::useLaneKernel(kernel);
            std::vector<BehaviorChoice> got(want.size());
            GoalScratch scratch = net.makeScratch();
            GoalBatch batch;
            batch.npcs = npcs;
            batch.byteMasks = in.bytes.data();
            batch.byteMaskStride = in.byteStride;
            batch.lastUsed = in.lastUsed.data();
            batch.occupied = in.occupied.data();
            batch.functions = in.functions.data();
            batch.hostGoals = round % 2 == 0 ? in.hostGoals.data() : nullptr;
            batch.choices = got.data();
            net.evaluateBatch(batch, scratch);
            detail::useLaneKernel(0);
            requireSame(got, want, net.behaviorCount());
        }
    }
}

TEST_CASE("evaluateBatch on part of the NPCs, as threads split them, writes only that part", "[goals][batch]") {
    std::mt19937 rng(11);
    const GoalNetworkSpec spec = randomNetwork(rng, 30, 6, 8);
    const GoalNetwork net = buildOrFail(spec);
    constexpr int kNpcs = 300;
    const Inputs in = randomInputs(rng, spec, net, kNpcs);
    const std::vector<BehaviorChoice> want = perNpc(net, in, kNpcs, false, false, true);
    std::vector<BehaviorChoice> got(want.size(), BehaviorChoice{7, 7.0f});
    GoalScratch a = net.makeScratch();
    GoalScratch b = net.makeScratch();
    // Two parts with their own scratch, the first ending inside a lane block.
    for (const auto& [first, last, scratch] : {std::tuple{0, 100, &a}, std::tuple{100, kNpcs, &b}}) {
        GoalBatch batch;
        batch.npcs = last - first;
        batch.masks = in.masks.data() + static_cast<std::size_t>(first) * in.stride;
        batch.maskStride = in.stride;
        batch.lastUsed = in.lastUsed.data() + static_cast<std::size_t>(first) * 8;
        batch.occupied = in.occupied.data() + first;
        batch.choices = got.data() + static_cast<std::size_t>(first) * 6;
        net.evaluateBatch(batch, *scratch);
    }
    requireSame(got, want, 6);
}

TEST_CASE("Streamed choices (asked for, or an output of 4 MB and more) are the same choices", "[goals][batch]") {
    std::mt19937 rng(17);
    const GoalNetworkSpec spec = randomNetwork(rng, 60, 96, 8);
    const GoalNetwork net = buildOrFail(spec);
    constexpr int kNpcs = 5500;  // 5500 x 96 behaviors x 8 bytes: past the 4 MB threshold
    const Inputs in = randomInputs(rng, spec, net, kNpcs);
    const std::vector<BehaviorChoice> want = perNpc(net, in, kNpcs, false, true, true);
    GoalScratch scratch = net.makeScratch();
    for (const auto& [npcs, stream] : {std::pair{kNpcs, false}, std::pair{77, true}}) {
        std::vector<BehaviorChoice> got(static_cast<std::size_t>(npcs) * 96, BehaviorChoice{7, 7.0f});
        GoalBatch batch;
        batch.npcs = npcs;
        batch.masks = in.masks.data();
        batch.maskStride = in.stride;
        batch.lastUsed = in.lastUsed.data();
        batch.occupied = in.occupied.data();
        batch.functions = in.functions.data();
        batch.choices = got.data() + 0;
        batch.streamChoices = stream;
        net.evaluateBatch(batch, scratch);
        requireSame(got, std::vector<BehaviorChoice>(want.begin(), want.begin() + static_cast<std::ptrdiff_t>(got.size())), 96);
    }
}

TEST_CASE("evaluateBatch with a scratch made for another network resizes it and stays exact", "[goals][batch]") {
    std::mt19937 rng(5);
    const GoalNetworkSpec small = randomNetwork(rng, 14, 2, 8);
    const GoalNetworkSpec large = randomNetwork(rng, 40, 8, 8);
    const GoalNetwork netSmall = buildOrFail(small);
    const GoalNetwork netLarge = buildOrFail(large);
    const Inputs in = randomInputs(rng, large, netLarge, 90);
    GoalScratch scratch = netSmall.makeScratch();
    GoalBatch batch;
    batch.npcs = 90;
    batch.masks = in.masks.data();
    batch.maskStride = in.stride;
    batch.lastUsed = in.lastUsed.data();
    std::vector<BehaviorChoice> got(90 * 8);
    batch.choices = got.data();
    netLarge.evaluateBatch(batch, scratch);
    requireSame(got, perNpc(netLarge, in, 90, false, false, false), 8);
    GoalScratch empty;
    netLarge.evaluateBatch(batch, empty);
    requireSame(got, perNpc(netLarge, in, 90, false, false, false), 8);
}

TEST_CASE("evaluateBatch equals the per-NPC path on the shipped brains", "[goals][batch][brains]") {
    const std::filesystem::path dir = std::filesystem::path(DEIXIS_SOURCE_DIR) / "assets" / "brains";
    std::mt19937 rng(3);
    int brains = 0;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
        if (entry.path().extension() != ".pl") continue;
        INFO(entry.path().string());
        const Brain brain = loadBrain(deixis::test::readFile(entry.path()), {}, 8);
        REQUIRE(brain.ok());
        GoalNetworkSpec spec = goalNetworkSpec(brain.spec, 8);
        const GoalNetwork& net = *brain.goals;
        const Inputs in = randomInputs(rng, spec, net, 333);
        const std::vector<BehaviorChoice> want = perNpc(net, in, 333, false, false, true);
        std::vector<BehaviorChoice> got(want.size());
        GoalScratch scratch = net.makeScratch();
        GoalBatch batch;
        batch.npcs = 333;
        batch.masks = in.masks.data();
        batch.maskStride = in.stride;
        batch.lastUsed = in.lastUsed.data();
        batch.occupied = in.occupied.data();
        batch.choices = got.data();
        net.evaluateBatch(batch, scratch);
        requireSame(got, want, net.behaviorCount());
        ++brains;
    }
    CHECK(brains >= 4);
}

namespace {

// A compact output back to one choice per behavior, checking its form on the way: each NPC's entries
// after the previous NPC's, in ascending behavior order, every one active and in range.
std::vector<BehaviorChoice> expand(const std::vector<ActiveChoice>& active, const std::vector<int>& end, int npcs, int behaviors) {
    std::vector<BehaviorChoice> dense(static_cast<std::size_t>(npcs) * static_cast<std::size_t>(behaviors));
    int from = 0;
    for (int n = 0; n < npcs; ++n) {
        const int to = end[static_cast<std::size_t>(n)];
        INFO("npc " << n << " entries " << from << ".." << to);
        REQUIRE(from <= to);
        REQUIRE(to - from <= behaviors);
        int previous = -1;
        for (int i = from; i < to; ++i) {
            const ActiveChoice& a = active[static_cast<std::size_t>(i)];
            REQUIRE(a.behavior > previous);
            REQUIRE(a.behavior < behaviors);
            REQUIRE(a.choice.active());
            dense[static_cast<std::size_t>(n) * static_cast<std::size_t>(behaviors) + static_cast<std::size_t>(a.behavior)] = a.choice;
            previous = a.behavior;
        }
        from = to;
    }
    return dense;
}

}  // namespace

TEST_CASE("The compact output lists exactly the active choices of the dense output, on every kernel", "[goals][batch][compact]") {
    std::mt19937 rng(29);
    int listed = 0;
    for (int round = 0; round < 90; ++round) {
        const int slots = 1 + round % 10;  // 9 and 10: the per-NPC path
        const int behaviors = 1 + static_cast<int>(rng() % 70);
        const GoalNetworkSpec spec = randomNetwork(rng, 14 + static_cast<int>(rng() % 40), behaviors, slots);
        const GoalNetwork net = buildOrFail(spec);
        const int sizes[] = {1, 63, 64, 65, 130, 200};
        const int npcs = sizes[round % 6];
        const Inputs in = randomInputs(rng, spec, net, npcs);
        const bool hostGoals = round % 3 == 0;
        const std::vector<BehaviorChoice> want = perNpc(net, in, npcs, hostGoals, true, true);
        const std::size_t room = static_cast<std::size_t>(npcs) * static_cast<std::size_t>(behaviors);
        for (int kernel = slots <= 8 ? 1 : 0; kernel <= 4; ++kernel) {
            for (const bool alsoDense : {false, true}) {
                INFO("round " << round << " slots " << slots << " npcs " << npcs << " behaviors " << behaviors << " kernel "
                              << kernel << (alsoDense ? " with the dense output" : ""));
                detail::useLaneKernel(kernel);
                std::vector<ActiveChoice> active(room, ActiveChoice{7, BehaviorChoice{7, 7.0f}});  // stale entries
                std::vector<int> end(static_cast<std::size_t>(npcs), -7);
                std::vector<BehaviorChoice> dense(alsoDense ? room : 0, BehaviorChoice{7, 7.0f});
                GoalScratch scratch = net.makeScratch();
                GoalBatch batch;
                batch.npcs = npcs;
                if (slots <= 8 && round % 2 == 0) {
                    batch.byteMasks = in.bytes.data();
                    batch.byteMaskStride = in.byteStride;
                } else {
                    batch.masks = in.masks.data();
                    batch.maskStride = in.stride;
                }
                batch.lastUsed = in.lastUsed.data();
                batch.occupied = in.occupied.data();
                batch.functions = in.functions.data();
                batch.hostGoals = hostGoals ? in.hostGoals.data() : nullptr;
                batch.active = active.data();
                batch.activeEnd = end.data();
                if (alsoDense) batch.choices = dense.data();
                net.evaluateBatch(batch, scratch);
                // The same scratch again: nothing may linger in the per-block lists.
                net.evaluateBatch(batch, scratch);
                detail::useLaneKernel(0);
                requireSame(expand(active, end, npcs, behaviors), want, behaviors);
                if (alsoDense) requireSame(dense, want, behaviors);
                listed += end.back();
            }
        }
    }
    CHECK(listed > 5000);  // the lists are not empty
}

TEST_CASE("Compact outputs of NPC ranges, as threads split them, each start at their own first entry", "[goals][batch][compact]") {
    std::mt19937 rng(31);
    const GoalNetworkSpec spec = randomNetwork(rng, 40, 9, 8);
    const GoalNetwork net = buildOrFail(spec);
    constexpr int kNpcs = 300;
    const Inputs in = randomInputs(rng, spec, net, kNpcs);
    const std::vector<BehaviorChoice> want = perNpc(net, in, kNpcs, false, false, true);
    GoalScratch scratch = net.makeScratch();
    for (const auto& [first, last] : {std::pair{0, 100}, std::pair{100, 229}, std::pair{229, kNpcs}}) {
        const int npcs = last - first;
        std::vector<ActiveChoice> active(static_cast<std::size_t>(npcs) * 9);
        std::vector<int> end(static_cast<std::size_t>(npcs));
        GoalBatch batch;
        batch.npcs = npcs;
        batch.masks = in.masks.data() + static_cast<std::size_t>(first) * in.stride;
        batch.maskStride = in.stride;
        batch.lastUsed = in.lastUsed.data() + static_cast<std::size_t>(first) * 8;
        batch.occupied = in.occupied.data() + first;
        batch.active = active.data();
        batch.activeEnd = end.data();
        net.evaluateBatch(batch, scratch);
        requireSame(expand(active, end, npcs, 9),
                    std::vector<BehaviorChoice>(want.begin() + first * 9, want.begin() + last * 9), 9);
    }
}

TEST_CASE("Half a compact output (a list without its ends, or the reverse) writes nothing", "[goals][batch][compact]") {
    std::mt19937 rng(37);
    const GoalNetworkSpec spec = randomNetwork(rng, 30, 5, 8);
    const GoalNetwork net = buildOrFail(spec);
    const Inputs in = randomInputs(rng, spec, net, 70);
    GoalScratch scratch = net.makeScratch();
    std::vector<ActiveChoice> active(70 * 5, ActiveChoice{7, BehaviorChoice{7, 7.0f}});
    std::vector<int> end(70, -7);
    std::vector<BehaviorChoice> dense(70 * 5, BehaviorChoice{7, 7.0f});
    GoalBatch batch;
    batch.npcs = 70;
    batch.masks = in.masks.data();
    batch.maskStride = in.stride;
    batch.choices = dense.data();
    batch.active = active.data();
    net.evaluateBatch(batch, scratch);
    batch.active = nullptr;
    batch.activeEnd = end.data();
    net.evaluateBatch(batch, scratch);
    for (const BehaviorChoice& c : dense) REQUIRE(c.slot == 7);
    for (const ActiveChoice& a : active) REQUIRE(a.behavior == 7);
    for (int e : end) REQUIRE(e == -7);
}

TEST_CASE("A scratch left by a wider network gives a narrower one, host goals and all, the same choices", "[goals][batch]") {
    // Lane rows are never cleared between blocks or calls: what an 8-slot network leaves in them must
    // not leak into the slots a 3-slot network does not have, nor into its NPCs that hold no strength.
    std::mt19937 rng(41);
    for (int round = 0; round < 30; ++round) {
        INFO("round " << round);
        const GoalNetworkSpec wide = randomNetwork(rng, 40, 8, 8);
        const GoalNetworkSpec narrow = randomNetwork(rng, 40, 8, 3);
        const GoalNetwork netWide = buildOrFail(wide);
        const GoalNetwork netNarrow = buildOrFail(narrow);
        const Inputs inWide = randomInputs(rng, wide, netWide, 64);
        const Inputs inNarrow = randomInputs(rng, narrow, netNarrow, 64);
        GoalScratch scratch = netWide.makeScratch();
        for (const auto& [net, in, host] : {std::tuple{&netWide, &inWide, false}, std::tuple{&netNarrow, &inNarrow, true}}) {
            GoalBatch batch;
            batch.npcs = 64;
            batch.masks = in->masks.data();
            batch.maskStride = in->stride;
            batch.lastUsed = in->lastUsed.data();
            batch.functions = in->functions.data();
            batch.hostGoals = host ? in->hostGoals.data() : nullptr;
            std::vector<BehaviorChoice> got(64 * 8);
            batch.choices = got.data();
            net->evaluateBatch(batch, scratch);
            requireSame(got, perNpc(*net, *in, 64, host, true, false), 8);
        }
    }
}
