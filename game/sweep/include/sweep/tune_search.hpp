// The tuning search: from the steps measured so far, where to measure next or why to stop (no I/O).
#pragma once

#include <string>
#include <vector>

namespace deixis::app {

/// One measured step: `runs` runs at parameter value `value`, of which `wins` were won.
struct TuneStep {
    double value = 0;
    int runs = 0;
    int wins = 0;
};

/// What is searched (Box2D-style definition struct).
struct TuneSpec {
    std::string name = "the value";  // the parameter, as messages name it ("generator_interval")
    double lo = 0, hi = 1;           // the range searched, lo < hi
    double target = 0.5;             // the win rate asked for, in (0, 1)
    double tolerance = 0.05;         // the 95% interval must lie inside target +- tolerance
    int runsPerStep = 64;            // runs of a new value (a value measured again gets more, see below)
    int maxRuns = 2000;              // runs of the whole search at most
    bool integer = false;            // only whole values (an Int key)
    double resolution = 0;           // values are multiples of this (0: chosen from the range; 1 when integer)
};

enum class TuneVerdict {
    Measure,      // play `runs` more runs at `value`
    Found,        // `value`'s interval lies inside the band
    Unreachable,  // the whole range is on one side of the band, or the rate jumps over it between two neighbours
    NotMonotone,  // the win rate goes up and down inside the range: bisection cannot be trusted
    BudgetSpent,  // maxRuns used up; `value` is the best so far
};

/// The search's answer. For every verdict but Measure, `value`, `runs`, `wins` are the best value and
/// all runs measured there (pooled over its steps).
struct TuneDecision {
    TuneVerdict verdict = TuneVerdict::Measure;
    double value = 0;
    int runs = 0;
    int wins = 0;
    int direction = 0;   // +1 the win rate rises with the value, -1 it falls, 0 not known (yet)
    std::string reason;  // one line for people: why this step, or why the search stopped
};

/// Why `spec` cannot be searched (empty when it can): lo >= hi, target outside (0, 1), tolerance
/// outside (0, 0.5], runsPerStep or maxRuns below 1.
std::string tuneSpecProblem(const TuneSpec& spec);

/// The value grid of the search: spec.resolution, or for floats the power of ten nearest to a
/// thousandth of the range (0.0001 .. 1000), for integers 1.
double tuneResolution(const TuneSpec& spec);

/// The next decision, a pure function of `spec` and the steps so far (so a search resumed from its
/// step files goes on exactly as it would have). First the two range ends and the middle are measured
/// (the direction of the effect, and whether the target is inside); then a safeguarded regula falsi on
/// the bracket around the target (point estimates pick the side); a value whose interval holds the
/// target and whose estimate is near it gets more runs, as many as its interval needs to fit the band
/// (at most doubling). Steps at the same value are pooled.
TuneDecision nextTuneStep(const TuneSpec& spec, const std::vector<TuneStep>& done);

/// The steps pooled by value, in ascending value order.
std::vector<TuneStep> pooledSteps(const std::vector<TuneStep>& done);

/// "91% [88-94%]": a rate with its Wilson interval, for messages.
std::string rateText(int wins, int runs);

}  // namespace deixis::app
