// The record of a calibration, as fit.json holds it and the Python module's Model.fit returns
// it (one builder, so the two say the same): the estimates, their standard errors, 95%
// intervals and correlations, what the data cannot separate, each start's end point.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "torsion/analysis.hpp"
#include "torsion/calibration.hpp"

namespace torsion::fit {

struct FitRun {
  const Analysis* setup = nullptr;
  std::vector<int> fitted;  // design parameter indices
  std::vector<std::string> data_files;
  std::vector<OrderPoint> points;  // order data, or
  std::optional<double> time_rpm;  // a time history at this speed (--time):
  TimeData time_data;
  FitOptions options;
  FitResult result;
};

nlohmann::ordered_json FitJson(const FitRun& run);

}  // namespace torsion::fit
