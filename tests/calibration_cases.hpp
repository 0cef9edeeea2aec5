// The calibration cases of the tests and the benchmark: psptsTMF with the engine orders 1.5, 3
// and 4.5 excited, a true design of its five couplings, and its order responses as measured.
#pragma once

#include <fstream>
#include <string>
#include <vector>

#include "test_models.hpp"
#include "torsion/order_data.hpp"
#include "torsion/order_response.hpp"

namespace torsion::testing {

// psptsTMF with the engine orders 1.5, 3 and 4.5 excited.
inline std::shared_ptr<const Model> ThreeOrderTmf() {
  std::ifstream in(std::string(TORSION_MODELS_DIR) + "/psptsTMF.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), {});
  const std::string one = "harmonics: [{order: 3, amplitude: a_e}]";
  text.replace(text.find(one), one.size(),
               "harmonics: [{order: 1.5, amplitude: 150, phase: 0.3}, {order: 3, amplitude: a_e},"
               " {order: 4.5, amplitude: 120, phase: -0.8}]");
  return ModelFromText(text);
}

inline const std::vector<std::string> kFitted = {"k_ps", "c_ps", "k_pt", "c_pt", "k_ts"};
inline const std::vector<double> kTruth = {8000, 40, 5000, 20, 3000};

inline std::vector<int> Indices(const Model& model, const std::vector<std::string>& names) {
  std::vector<int> out;
  for (const auto& n : names) out.push_back(model.FindParameter(n));
  return out;
}

// The order responses of `signal` at the model's speeds (or `speeds`) for `truth` (over the
// nominal values, or `base`), as measured points.
inline std::vector<OrderPoint> Synthetic(const Model& model, const std::vector<std::string>& names,
                                         const std::vector<double>& truth,
                                         const std::string& signal, bool phase,
                                         std::vector<double> base = {},
                                         std::vector<double> speeds = {}) {
  std::vector<double> params = base.empty() ? model.NominalParameters() : std::move(base);
  if (speeds.empty()) speeds = model.speeds().Speeds();
  for (std::size_t j = 0; j < names.size(); ++j) params[model.FindParameter(names[j])] = truth[j];
  const int s = model.FindSignal(signal);
  const Network net = model.Assemble(params.data(), {s});
  const std::vector<double> orders = ExcitedOrders(net);
  const OrderResponse r = ComputeOrderResponse(net, speeds, orders);
  std::vector<OrderPoint> points;
  for (std::size_t q = 0; q < orders.size(); ++q)
    for (std::size_t i = 0; i < speeds.size(); ++i) {
      OrderPoint p;
      p.speed_rpm = speeds[i], p.signal = s, p.order = orders[q];
      p.amplitude = r.amplitude[0][q][i];
      p.has_phase = phase, p.phase = r.phase[0][q][i];
      points.push_back(p);
    }
  return points;
}

}  // namespace torsion::testing
