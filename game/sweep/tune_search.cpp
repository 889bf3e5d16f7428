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

/// What every phase of the search reads: the spec, the steps pooled by value, the runs left.
struct Search {
    const TuneSpec& spec;
    double res = 1;
    int left = 0;
    std::vector<Point> points;

    double snap(double x) const { return std::clamp(std::round(x / res) * res, spec.lo, spec.hi); }
    double distance(const Point& p) const { return std::abs(p.p - spec.target); }
    /// The point nearest the target (more runs first on a tie).
    Point best(const std::vector<Point>& among) const {
        return *std::min_element(among.begin(), among.end(), [&](const Point& a, const Point& b) {
            return distance(a) != distance(b) ? distance(a) < distance(b) : a.runs > b.runs;
        });
    }
    const Point* find(double v) const {
        for (const Point& p : points)
            if (p.value == v) return &p;
        return nullptr;
    }
    /// Measure there, or stop when the budget is spent.
    TuneDecision ask(double value, int runs, int direction, std::string reason) const {
        if (left <= 0)
            return decision(TuneVerdict::BudgetSpent, best(points), direction,
                            "all " + std::to_string(spec.maxRuns) + " runs of --max-runs are spent before an interval fitted inside the band");
        return measure(value, std::max(1, std::min(runs, left)), direction, std::move(reason));
    }
};

/// The bracket phase (the range ends lie on both sides of the target, direction d): more runs at a
/// value the fitted line puts near the target, else the fitted crossing inside the bracket.
TuneDecision bracketStep(const Search& s, int d) {
    const TuneSpec& spec = s.spec;
    const std::vector<Point>& points = s.points;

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
    for (const Point& p : points) local += p.value >= a->value && p.value <= b->value && s.distance(p) <= 0.25;
    double sw = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (const Point& p : points)
        if (p.value >= a->value && p.value <= b->value && (local < 2 || s.distance(p) <= 0.25)) {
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
    if (c) return s.ask(c->value, moreRuns(spec, *c), d, "more runs at " + at(spec, *c) + ": its interval is wider than the band");

    const double margin = (b->value - a->value) / 6;  // the bracket shrinks by a sixth at least
    const double x = s.snap(fitted ? std::clamp(mx + (spec.target - my) / slope, a->value + margin, b->value - margin)
                                 : (a->value + b->value) / 2);
    if (const Point* m = s.find(x); m && x > a->value && x < b->value)
        return s.ask(m->value, moreRuns(spec, *m), d, "more runs at the fitted crossing, " + at(spec, *m));
    if (x <= a->value || x >= b->value) {
        const Point n = s.distance(*a) <= s.distance(*b) ? *a : *b;
        if (disjointFromBand(spec, n))
            return decision(TuneVerdict::Unreachable, n, d,
                            "the win rate jumps over the band between " + at(spec, *a) + " and " + at(spec, *b) +
                                ": no value on the grid of " + num(s.res) + " gives " + num(spec.target) + " +- " + num(spec.tolerance));
        return s.ask(n.value, moreRuns(spec, n), d, "more runs at " + at(spec, n) + ", its neighbours on the grid are measured");
    }
    return s.ask(x, spec.runsPerStep, d,
               std::string(fitted ? "the fitted crossing" : "the middle") + " between " + at(spec, *a) + " and " + at(spec, *b));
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
    int used = 0;
    for (const TuneStep& st : done) used += st.runs;
    Search s{spec, tuneResolution(spec), spec.maxRuns - used, {}};
    for (const TuneStep& st : pooledSteps(done)) s.points.push_back(pointOf(st));
    const std::vector<Point>& points = s.points;

    // Done: a value whose interval lies inside the band (the closest estimate if several).
    std::vector<Point> inside;
    for (const Point& p : points)
        if (p.lo >= spec.target - spec.tolerance && p.hi <= spec.target + spec.tolerance) inside.push_back(p);
    const Point* endLo = s.find(spec.lo);
    const Point* endHi = s.find(spec.hi);
    const int seen = endLo && endHi ? (endHi->p > endLo->p ? 1 : endHi->p < endLo->p ? -1 : 0) : 0;
    if (!inside.empty()) return decision(TuneVerdict::Found, s.best(inside), seen, "its 95% interval lies inside the band");

    // The range ends and the middle: the direction of the effect, and whether the target is inside.
    const double mid = s.snap((spec.lo + spec.hi) / 2);
    const std::pair<double, const char*> first[] = {{spec.lo, "the low end of the range"},
                                                    {spec.hi, "the high end of the range"},
                                                    {mid, "the middle of the range"}};
    for (const auto& [v, what] : first)
        if (!s.find(v)) return s.ask(v, spec.runsPerStep, 0, what);
    const Point pl = *s.find(spec.lo), ph = *s.find(spec.hi), pm = *s.find(mid);
    const bool clear = pl.hi < ph.lo || ph.hi < pl.lo;
    int d = ph.p > pl.p ? 1 : ph.p < pl.p ? -1 : 0;
    const std::string ends = at(spec, pl) + ", " + at(spec, pm) + ", " + at(spec, ph);
    if (!clear && ((pm.lo > pl.hi && pm.lo > ph.hi) || (pm.hi < pl.lo && pm.hi < ph.lo)))
        return decision(TuneVerdict::NotMonotone, s.best(points), 0,
                        "the win rate is not monotone in the range: " + ends + "; narrow --range to one side");
    if (clear)
        for (std::size_t i = 0; i < points.size(); ++i)
            for (std::size_t j = i + 1; j < points.size(); ++j)
                if (d > 0 ? points[i].lo > points[j].hi : points[i].hi < points[j].lo)
                    return decision(TuneVerdict::NotMonotone, s.best(points), d,
                                    "the win rate is not monotone in the range: " + at(spec, points[i]) + " but " +
                                        at(spec, points[j]) + ", against the direction of the range ends; narrow --range");
    if (d == 0) d = 1;  // the ends do not differ at all: any direction will do for the bracket
    const auto g = [&](const Point& p) { return d * (p.p - spec.target); };

    // Both ends on one side of the target: unreachable when the nearer end is clearly outside the band.
    if ((g(pl) < 0) == (g(ph) < 0)) {
        const Point& near = s.distance(pl) <= s.distance(ph) ? pl : ph;
        if (disjointFromBand(spec, near)) {
            const bool above = near.p > spec.target;
            return decision(TuneVerdict::Unreachable, near, d,
                            "even at " + spec.name + " = " + num(near.value) + " the autopilot wins " + rateText(near.wins, near.runs) +
                                ", " + (above ? "above" : "below") + " the target " + num(spec.target) + " +- " + num(spec.tolerance) +
                                " (" + ends + (clear ? "" : ": the rate hardly changes across the range") + "); widen --range or change another key");
        }
        return s.ask(near.value, moreRuns(spec, near), d, "more runs at the range end nearest the target, " + at(spec, near));
    }
    return bracketStep(s, d);
}


}  // namespace deixis::app
