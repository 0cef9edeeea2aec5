#include "calibration/time_residuals.hpp"

#include <algorithm>
#include <cmath>

#include "torsion/calibration.hpp"
#include "torsion/time_history.hpp"

namespace torsion {

TimeResiduals::TimeResiduals(const Model& model, std::vector<double> base, std::vector<int> fitted,
                             TimeData data, double speed_rpm, std::vector<double> lower,
                             std::vector<double> upper)
    : FitResiduals(static_cast<int>(fitted.size()),
                   std::vector<int>(data.time_s.size(), static_cast<int>(data.signals.size()))),
      model_(model),
      base_(std::move(base)),
      fitted_(std::move(fitted)),
      data_(std::move(data)),
      speed_rpm_(speed_rpm),
      lower_(std::move(lower)),
      upper_(std::move(upper)) {}

std::vector<std::vector<double>> TimeResiduals::Simulated(const double* x) const {
  const std::vector<double> params = x ? WithFitted(base_, fitted_, x) : base_;
  const Network net = model_.Assemble(params.data(), data_.signals);
  const double end = (data_.first + static_cast<double>(data_.time_s.size()) - 1) * data_.step_s;
  const TimeHistory history = SimulateAnyNetwork(net, speed_rpm_, end, data_.step_s, 1e-10);
  std::vector<std::vector<double>> out(data_.signals.size());
  for (std::size_t s = 0; s < out.size(); ++s)
    for (std::size_t i = 0; i < data_.time_s.size(); ++i)
      out[s].push_back(history.outputs[s].at(data_.first + i));
  return out;
}

void TimeResiduals::Residuals(const double* x, double* residuals) const {
  const auto simulated = Simulated(x);
  const std::size_t signals = data_.signals.size();
  for (std::size_t i = 0; i < data_.time_s.size(); ++i)
    for (std::size_t s = 0; s < signals; ++s)
      residuals[i * signals + s] = simulated[s][i] - data_.values[s][i];
}

double TimeResiduals::DifferenceStep(int j, double) const { return 1e-4 * (upper_[j] - lower_[j]); }

}  // namespace torsion
