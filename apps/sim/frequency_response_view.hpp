// torsion-sim --sweep --continuation: the frequency response of a model with piecewise-linear
// laws by continuation of its periodic orbit in the speed (frequency_response.hpp), through
// the folds of a resonance that bends over: frequency_response.csv and a plot with the stable
// branches solid, the unstable dashed, the folds and the jumps of an up- and a down-sweep.
#pragma once

#include <string>

#include "app_support.hpp"

namespace torsion::app {

// 0 when the branch reached the range's other end, 1 when it stopped before (what was traced
// is written either way).
// `orders`: "" or --orders' list, whose parts each point gives too; `descending`: traced from
// the range's top down; `json`: the points and the located bifurcations on stdout too.
int FrequencyResponseView(const Analysis& setup, const std::string& orders, bool descending,
                          bool json, const std::string& dir);

}  // namespace torsion::app
