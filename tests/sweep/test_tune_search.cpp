// The tuning search on synthetic win-rate curves whose true crossing is known.
#include <catch2/catch.hpp>

#include <cmath>
#include <functional>
#include <random>

#include "sweep/sweep_summary.hpp"
#include "sweep/tune_search.hpp"

using namespace deixis::app;

namespace {

struct Outcome {
    TuneDecision last;
    std::vector<TuneStep> steps;
    int runs = 0;
};

/// Runs the search to its end against `curve` (the true win rate at a value), drawing wins binomially.
Outcome search(const TuneSpec& spec, const std::function<double(double)>& curve, std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    Outcome out;
    for (int guard = 0; guard < 10000; ++guard) {
        out.last = nextTuneStep(spec, out.steps);
        if (out.last.verdict != TuneVerdict::Measure) break;
        REQUIRE(out.last.runs >= 1);
        std::binomial_distribution<int> draw(out.last.runs, curve(out.last.value));
        out.steps.push_back({out.last.value, out.last.runs, draw(rng)});
        out.runs += out.last.runs;
    }
    return out;
}

/// The dungeon's shape: the win rate rises with the spawn interval (fewer monsters), crossing 0.6 at 0.768.
double dungeonLike(double interval) { return 1 / (1 + std::exp(-(interval - 0.7) * 6)); }

}  // namespace

TEST_CASE("tuning finds the crossing of a known rising curve within the tolerance", "[sweep][tune]") {
    TuneSpec spec;
    spec.name = "generator_interval";
    spec.lo = 0.1;
    spec.hi = 3;
    spec.target = 0.6;
    spec.tolerance = 0.05;
    spec.maxRuns = 2000;
    int found = 0, close = 0;
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
        const Outcome o = search(spec, dungeonLike, seed);
        CHECK(o.runs <= spec.maxRuns);
        if (o.last.verdict != TuneVerdict::Found) continue;
        ++found;
        CHECK(o.last.direction == 1);
        const auto [lo, hi] = wilson95(o.last.wins, o.last.runs);
        CHECK(lo >= 0.55);
        CHECK(hi <= 0.65);
        if (std::abs(dungeonLike(o.last.value) - 0.6) <= 0.05) ++close;
    }
    // About 400 to 1,000 runs at one value are needed for a ±0.05 interval: 2,000 runs mostly suffice,
    // and a value found is near the true crossing (a 95% interval misses now and then, no more).
    CHECK(found >= 13);
    CHECK(close >= found - 1);
}

TEST_CASE("tuning a rising integer curve lands on a whole value near the crossing", "[sweep][tune]") {
    TuneSpec spec;
    spec.name = "hero_health";
    spec.lo = 10;
    spec.hi = 400;
    spec.integer = true;
    spec.target = 0.7;
    spec.tolerance = 0.06;
    const auto curve = [](double hp) { return std::min(0.98, hp / 300.0); };  // crossing at 210
    const Outcome o = search(spec, curve, 7);
    REQUIRE(o.last.verdict == TuneVerdict::Found);
    CHECK(o.last.value == std::round(o.last.value));
    CHECK(std::abs(curve(o.last.value) - 0.7) <= 0.06);
    CHECK(o.last.direction == 1);
    // Seeded: the same steps again.
    CHECK(search(spec, curve, 7).steps.size() == o.steps.size());
}

TEST_CASE("a target the range cannot reach is reported with the nearest end and its rate", "[sweep][tune]") {
    TuneSpec spec;
    spec.name = "generator_interval";
    spec.lo = 0.05;
    spec.hi = 1;
    spec.target = 0.5;
    const Outcome o = search(spec, [](double v) { return 0.9 + 0.05 * v; }, 3);
    REQUIRE(o.last.verdict == TuneVerdict::Unreachable);
    CHECK(o.last.value == 0.05);
    CHECK(o.last.reason.find("even at generator_interval = 0.05 the autopilot wins") != std::string::npos);
    CHECK(o.last.reason.find("above the target") != std::string::npos);
    CHECK(o.runs <= 3 * spec.runsPerStep);  // the ends and the middle tell
}

TEST_CASE("a win rate that jumps over the band between two whole values is unreachable", "[sweep][tune]") {
    TuneSpec spec;
    spec.lo = 1;
    spec.hi = 9;
    spec.integer = true;
    spec.target = 0.5;
    const Outcome o = search(spec, [](double v) { return v < 4.5 ? 0.1 : 0.9; }, 5);
    REQUIRE(o.last.verdict == TuneVerdict::Unreachable);
    CHECK(o.last.reason.find("jumps over the band") != std::string::npos);
}

TEST_CASE("a hump in the middle of the range is reported as not monotone", "[sweep][tune]") {
    TuneSpec spec;
    spec.lo = 0;
    spec.hi = 2;
    spec.target = 0.5;
    const Outcome o = search(spec, [](double v) { return 0.9 - 0.8 * std::abs(v - 1); }, 11);
    REQUIRE(o.last.verdict == TuneVerdict::NotMonotone);
    CHECK(o.last.reason.find("not monotone") != std::string::npos);
}

TEST_CASE("the search never plays more than --max-runs and says when they are spent", "[sweep][tune]") {
    TuneSpec spec;
    spec.lo = 0.1;
    spec.hi = 3;
    spec.target = 0.6;
    spec.tolerance = 0.01;  // needs about 9,000 runs at the crossing
    spec.runsPerStep = 50;
    spec.maxRuns = 700;
    const Outcome o = search(spec, dungeonLike, 2);
    CHECK(o.last.verdict == TuneVerdict::BudgetSpent);
    CHECK(o.runs == 700);
    CHECK(std::abs(o.last.value - 0.7676) < 0.3);  // the best so far is near the crossing
}

TEST_CASE("tuning specs outside their ranges are refused", "[sweep][tune]") {
    TuneSpec spec;
    CHECK(tuneSpecProblem(spec).empty());
    spec.target = 1.5;
    CHECK(tuneSpecProblem(spec).find("not a win rate") != std::string::npos);
    spec.target = 0.5;
    spec.tolerance = 0;
    CHECK(tuneSpecProblem(spec).find("tolerance") != std::string::npos);
    spec.tolerance = 0.05;
    spec.lo = 2;
    CHECK(tuneSpecProblem(spec).find("empty") != std::string::npos);
    TuneSpec whole;
    whole.lo = 1;
    whole.hi = 100000;
    whole.integer = true;
    CHECK(tuneResolution(whole) == 1);
    CHECK(tuneResolution(TuneSpec{"x", 0.1, 3}) == Approx(0.001));
}
