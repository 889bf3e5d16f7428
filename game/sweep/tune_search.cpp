// The tuning search: range ends and middle first, then a safeguarded regula falsi on noisy win rates.
#include "sweep/tune_search.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "sweep/sweep_summary.hpp"

namespace deixis::app {

namespace {

/// A pooled value with its estimate and Wilson interval.
struct Point {
    double value = 0;
    int runs = 0, wins = 0;
    double p = 0, lo = 0, hi = 0;
};

Point pointOf(const TuneStep& s) {
    const auto [lo, hi] = wilson95(s.wins, s.runs);
    return {s.value, s.runs, s.wins, s.runs ? static_cast<double>(s.wins) / s.runs : 0.0, lo, hi};
}

std::string num(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
}

/// "generator_interval = 0.9 (83% [75-88%])".
std::string at(const TuneSpec& spec, const Point& p) { return spec.name + " = " + num(p.value) + " (" + rateText(p.wins, p.runs) + ")"; }

TuneDecision decision(TuneVerdict verdict, const Point& p, int direction, std::string reason) {
    return {verdict, p.value, p.runs, p.wins, direction, std::move(reason)};
}

TuneDecision measure(double value, int runs, int direction, std::string reason) {
    return {TuneVerdict::Measure, value, runs, 0, direction, std::move(reason)};
}

/// Runs to add at `p` so that its interval could fit the band if the estimate holds (normal
/// approximation), at least a step's worth and at most as many as it has (doubling).
int moreRuns(const TuneSpec& spec, const Point& p) {
    const double room = spec.tolerance - std::abs(p.p - spec.target);
    if (room <= 0) return spec.runsPerStep;
    const double variance = std::max(p.p * (1 - p.p), 0.01);
    const double needed = std::ceil(1.96 * 1.96 * variance / (room * room)) - p.runs;
    return static_cast<int>(std::clamp(needed, static_cast<double>(spec.runsPerStep), static_cast<double>(std::max(p.runs, spec.runsPerStep))));
}

bool disjointFromBand(const TuneSpec& spec, const Point& p) {
    return p.lo > spec.target + spec.tolerance || p.hi < spec.target - spec.tolerance;
}

}  // namespace

std::string rateText(int wins, int runs) {
    const auto [lo, hi] = wilson95(wins, runs);
    char buf[48];
    std::snprintf(buf, sizeof buf, "%.0f%% [%.0f-%.0f%%]", runs ? 100.0 * wins / runs : 0.0, 100 * lo, 100 * hi);
    return buf;
}

std::string tuneSpecProblem(const TuneSpec& spec) {
    if (!(spec.lo < spec.hi)) return "the range " + num(spec.lo) + ".." + num(spec.hi) + " is empty (expected LO < HI)";
    if (!(spec.target > 0 && spec.target < 1)) return "target " + num(spec.target) + " is not a win rate (expected a number between 0 and 1, e.g. 0.6)";
    if (!(spec.tolerance > 0 && spec.tolerance <= 0.5)) return "tolerance " + num(spec.tolerance) + " is out of range (expected more than 0, at most 0.5)";
    if (spec.runsPerStep < 1 || spec.maxRuns < 1) return "runs per step and max runs must be at least 1";
    return {};
}

double tuneResolution(const TuneSpec& spec) {
    if (spec.resolution > 0) return spec.resolution;
    if (spec.integer) return 1;
    return std::clamp(std::pow(10.0, std::round(std::log10((spec.hi - spec.lo) / 1000))), 1e-4, 1e3);
}

std::vector<TuneStep> pooledSteps(const std::vector<TuneStep>& done) {
    std::vector<TuneStep> pooled;
    for (const TuneStep& s : done) {
        auto it = std::find_if(pooled.begin(), pooled.end(), [&](const TuneStep& p) { return p.value == s.value; });
        if (it == pooled.end()) pooled.push_back(s);
        else {
            it->runs += s.runs;
            it->wins += s.wins;
        }
    }
    std::sort(pooled.begin(), pooled.end(), [](const TuneStep& a, const TuneStep& b) { return a.value < b.value; });
    return pooled;
}

TuneDecision nextTuneStep(const TuneSpec& spec, const std::vector<TuneStep>& done) {
    const double res = tuneResolution(spec);
    auto snap = [&](double x) { return std::clamp(std::round(x / res) * res, spec.lo, spec.hi); };
    int used = 0;
    for (const TuneStep& s : done) used += s.runs;
    const int left = spec.maxRuns - used;
    std::vector<Point> points;
    for (const TuneStep& s : pooledSteps(done)) points.push_back(pointOf(s));
    const auto distance = [&](const Point& p) { return std::abs(p.p - spec.target); };
    const auto best = [&](const std::vector<Point>& among) {
        return *std::min_element(among.begin(), among.end(), [&](const Point& a, const Point& b) {
            return distance(a) != distance(b) ? distance(a) < distance(b) : a.runs > b.runs;
        });
    };
    const auto find = [&](double v) -> const Point* {
        for (const Point& p : points)
            if (p.value == v) return &p;
        return nullptr;
    };

    // Done: a value whose interval lies inside the band (the closest estimate if several).
    std::vector<Point> inside;
    for (const Point& p : points)
        if (p.lo >= spec.target - spec.tolerance && p.hi <= spec.target + spec.tolerance) inside.push_back(p);
    const Point* endLo = find(spec.lo);
    const Point* endHi = find(spec.hi);
    const int seen = endLo && endHi ? (endHi->p > endLo->p ? 1 : endHi->p < endLo->p ? -1 : 0) : 0;
    if (!inside.empty()) return decision(TuneVerdict::Found, best(inside), seen, "its 95% interval lies inside the band");
    const auto ask = [&](double value, int runs, int direction, std::string reason) {
        if (left <= 0)
            return decision(TuneVerdict::BudgetSpent, best(points), direction,
                            "all " + std::to_string(spec.maxRuns) + " runs of --max-runs are spent before an interval fitted inside the band");
        return measure(value, std::max(1, std::min(runs, left)), direction, std::move(reason));
    };

    // The range ends and the middle: the direction of the effect, and whether the target is inside.
    const double mid = snap((spec.lo + spec.hi) / 2);
    const std::pair<double, const char*> first[] = {{spec.lo, "the low end of the range"},
                                                    {spec.hi, "the high end of the range"},
                                                    {mid, "the middle of the range"}};
    for (const auto& [v, what] : first)
        if (!find(v)) return ask(v, spec.runsPerStep, 0, what);
    const Point pl = *find(spec.lo), ph = *find(spec.hi), pm = *find(mid);
    const bool clear = pl.hi < ph.lo || ph.hi < pl.lo;
    int d = ph.p > pl.p ? 1 : ph.p < pl.p ? -1 : 0;
    const std::string ends = at(spec, pl) + ", " + at(spec, pm) + ", " + at(spec, ph);
    if (!clear && ((pm.lo > pl.hi && pm.lo > ph.hi) || (pm.hi < pl.lo && pm.hi < ph.lo)))
        return decision(TuneVerdict::NotMonotone, best(points), 0,
                        "the win rate is not monotone in the range: " + ends + "; narrow --range to one side");
    if (clear)
        for (std::size_t i = 0; i < points.size(); ++i)
            for (std::size_t j = i + 1; j < points.size(); ++j)
                if (d > 0 ? points[i].lo > points[j].hi : points[i].hi < points[j].lo)
                    return decision(TuneVerdict::NotMonotone, best(points), d,
                                    "the win rate is not monotone in the range: " + at(spec, points[i]) + " but " +
                                        at(spec, points[j]) + ", against the direction of the range ends; narrow --range");
    if (d == 0) d = 1;  // the ends do not differ at all: any direction will do for the bracket
    const auto g = [&](const Point& p) { return d * (p.p - spec.target); };

    // Both ends on one side of the target: unreachable when the nearer end is clearly outside the band.
    if ((g(pl) < 0) == (g(ph) < 0)) {
        const Point& near = distance(pl) <= distance(ph) ? pl : ph;
        if (disjointFromBand(spec, near)) {
            const bool above = near.p > spec.target;
            return decision(TuneVerdict::Unreachable, near, d,
                            "even at " + spec.name + " = " + num(near.value) + " the autopilot wins " + rateText(near.wins, near.runs) +
                                ", " + (above ? "above" : "below") + " the target " + num(spec.target) + " +- " + num(spec.tolerance) +
                                " (" + ends + (clear ? "" : ": the rate hardly changes across the range") + "); widen --range or change another key");
        }
        return ask(near.value, moreRuns(spec, near), d, "more runs at the range end nearest the target, " + at(spec, near));
    }

    // The bracket: the largest value clearly below the target (by direction) and the smallest value
    // above it clearly above; a range end where none is clearly so.
    const auto below = [&](const Point& p) { return d > 0 ? p.hi < spec.target : p.lo > spec.target; };
    const auto above = [&](const Point& p) { return d > 0 ? p.lo > spec.target : p.hi < spec.target; };
    const Point* a = &points.front();
    for (const Point& p : points)
        if (below(p) && p.value > a->value) a = &p;
    const Point* b = &points.back();
    for (const Point& p : points)
        if (above(p) && p.value > a->value && p.value < b->value) b = &p;

    // Inside the bracket every rate is compatible with the target within noise: a line fitted to all
    // of them (weighted by runs) says where the crossing is better than any one value's estimate can.
    // Only rates within a quarter of the target where there are two such values: the curve is nearer a
    // line there than out at the range ends.
    int local = 0;
    for (const Point& p : points) local += p.value >= a->value && p.value <= b->value && distance(p) <= 0.25;
    double sw = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (const Point& p : points)
        if (p.value >= a->value && p.value <= b->value && (local < 2 || distance(p) <= 0.25)) {
            sw += p.runs, sx += p.runs * p.value, sy += p.runs * p.p;
            sxx += p.runs * p.value * p.value, sxy += p.runs * p.value * p.p;
        }
    const double mx = sx / sw, my = sy / sw, vxx = sxx / sw - mx * mx;
    const double slope = vxx > 0 ? (sxy / sw - mx * my) / vxx : 0;
    const bool fitted = slope * d > 0;
    const auto fit = [&](double v) { return my + slope * (v - mx); };

    // A value the line puts near the target and whose own interval holds it: more runs there.
    const Point* c = nullptr;
    for (const Point& p : points)
        if (fitted && p.value >= a->value && p.value <= b->value && p.lo <= spec.target && p.hi >= spec.target &&
            std::abs(fit(p.value) - spec.target) <= spec.tolerance / 3 && (!c || p.runs > c->runs))
            c = &p;
    if (c) return ask(c->value, moreRuns(spec, *c), d, "more runs at " + at(spec, *c) + ": its interval is wider than the band");

    const double margin = (b->value - a->value) / 6;  // the bracket shrinks by a sixth at least
    const double x = snap(fitted ? std::clamp(mx + (spec.target - my) / slope, a->value + margin, b->value - margin)
                                 : (a->value + b->value) / 2);
    if (const Point* m = find(x); m && x > a->value && x < b->value)
        return ask(m->value, moreRuns(spec, *m), d, "more runs at the fitted crossing, " + at(spec, *m));
    if (x <= a->value || x >= b->value) {
        const Point n = distance(*a) <= distance(*b) ? *a : *b;
        if (disjointFromBand(spec, n))
            return decision(TuneVerdict::Unreachable, n, d,
                            "the win rate jumps over the band between " + at(spec, *a) + " and " + at(spec, *b) +
                                ": no value on the grid of " + num(res) + " gives " + num(spec.target) + " +- " + num(spec.tolerance));
        return ask(n.value, moreRuns(spec, n), d, "more runs at " + at(spec, n) + ", its neighbours on the grid are measured");
    }
    return ask(x, spec.runsPerStep, d,
               std::string(fitted ? "the fitted crossing" : "the middle") + " between " + at(spec, *a) + " and " + at(spec, *b));
}

}  // namespace deixis::app
