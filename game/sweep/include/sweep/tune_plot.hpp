// The tuning search's picture: win rate against the parameter value (gnuplot through runGnuplot).
#pragma once

#include <string>
#include <vector>

#include "sweep/tune_search.hpp"

namespace deixis::app {

/// What the picture shows besides the steps.
struct TunePlot {
    std::string title;     // the level and the parameter
    std::string param;     // the x axis label
    double target = 0.5, tolerance = 0.05;
    bool chosen = false;   // a value was found (else the best value is marked as such)
    double chosenValue = 0;
};

/// Writes `path` (PNG): each value's pooled win rate with its 95% interval bar, the target band, and
/// the chosen value marked. false with the reason printed (gnuplot missing or failing).
bool writeTunePlot(const std::string& path, const TunePlot& plot, const std::vector<TuneStep>& steps);

}  // namespace deixis::app
