// The tuning search's picture: pooled win rates with interval bars, the target band, the chosen value.
#include "sweep/tune_plot.hpp"

#include <algorithm>
#include <cstdio>

#include "files/gnuplot.hpp"
#include "sweep/sweep_summary.hpp"

namespace deixis::app {

bool writeTunePlot(const std::string& path, const TunePlot& plot, const std::vector<TuneStep>& steps) {
    const std::vector<TuneStep> pooled = pooledSteps(steps);
    double lo = plot.chosenValue, hi = plot.chosenValue;
    std::string data = "$steps << EOD\n";
    for (const TuneStep& s : pooled) {
        const auto [a, b] = wilson95(s.wins, s.runs);
        char line[128];
        std::snprintf(line, sizeof line, "%.9g %.4f %.4f %.4f %d\n", s.value, s.runs ? static_cast<double>(s.wins) / s.runs : 0.0,
                      a, b, s.runs);
        data += line;
        lo = std::min(lo, s.value);
        hi = std::max(hi, s.value);
    }
    data += "EOD\n";
    const double pad = (hi - lo) * 0.05 + 1e-9;
    char setup[512];
    std::snprintf(setup, sizeof setup,
                  "set xrange [%.9g:%.9g]\nset yrange [0:1.05]\n"
                  "set object 1 rect from graph 0, first %.4f to graph 1, first %.4f fc rgb '#a0d8a0' fs solid 0.35 noborder behind\n"
                  "set arrow 1 from graph 0, first %.4f to graph 1, first %.4f nohead dt 2 lc rgb '#208020'\n"
                  "set arrow 2 from first %.9g, graph 0 to first %.9g, graph 1 nohead lw 2 lc rgb '#c03030' front\n"
                  "set label 1 '%s %.6g' at first %.9g, graph 0.04 left offset 0.6,0 tc rgb '#c03030' front\n",
                  lo - pad, hi + pad, plot.target - plot.tolerance, plot.target + plot.tolerance, plot.target, plot.target,
                  plot.chosenValue, plot.chosenValue, plot.chosen ? "chosen" : "best so far", plot.chosenValue, plot.chosenValue);
    const std::string script = "set terminal pngcairo size 900,540 font 'sans,11' noenhanced\n"
                               "set output " + game::gnuplotString(path) + "\n" +
                               "set title " + game::gnuplotString(plot.title) + "\n" +
                               "set xlabel " + game::gnuplotString(plot.param) + "\n" +
                               "set ylabel 'win rate (95% Wilson interval)'\nset grid\nset key below\n" + setup + data +
                               "plot $steps using 1:2:3:4 with yerrorbars pt 7 ps 0.9 lc rgb '#3060c0' title 'runs at a value', "
                               "$steps using 1:2:(sprintf('%d', $5)) with labels offset 0,1.2 font ',8' notitle, "
                               "NaN with filledcurves fc rgb '#a0d8a0' title " +
                               game::gnuplotString("target band") + "\n";
    std::string error;
    if (!game::runGnuplot(script, path, &error)) {
        std::fprintf(stderr, "deixis tune: %s\n", error.c_str());
        return false;
    }
    return true;
}

}  // namespace deixis::app
