#include "torsion/campbell.hpp"

#include <algorithm>

namespace torsion {

ModeEnergy ModalEnergy(const Model& model, const double* params, const Eigen::VectorXd& shape) {
  // φ_i·(Mφ)_i per node: the kinetic energy's share even with a shaft's coupled inertia.
  const Eigen::VectorXd momentum = model.NodeInertiaMatrix(params) * shape;
  ModeEnergy e;
  for (Eigen::Index i = 0; i < shape.size(); ++i) e.kinetic.push_back(shape(i) * momentum(i));
  e.strain = model.CouplingStrain(params, shape);
  auto normalize = [](std::vector<double>& v) {
    double sum = 0.0;
    for (double x : v) sum += x;
    if (sum > 0)
      for (double& x : v) x /= sum;
    return sum;
  };
  e.inertia_sum = normalize(e.kinetic);
  e.stiffness_sum = normalize(e.strain);
  return e;
}

Campbell ComputeCampbell(const std::vector<Mode>& modes, const std::vector<double>& speeds_rpm,
                         const std::vector<double>& orders) {
  Campbell c;
  c.speeds_rpm = speeds_rpm;
  c.orders = orders;
  for (const auto& m : modes) c.frequencies_hz.emplace_back(speeds_rpm.size(), m.frequency_hz);
  for (double order : orders)
    for (std::size_t k = 0; k < modes.size(); ++k) {
      if (modes[k].rigid_body) continue;
      const auto& f = c.frequencies_hz[k];
      auto gap = [&](std::size_t s) { return f[s] - order * speeds_rpm[s] / 60.0; };
      for (std::size_t s = 0; s + 1 < speeds_rpm.size(); ++s) {
        const double g0 = gap(s), g1 = gap(s + 1);
        // A crossing in (n_s, n_s+1], or at the first speed itself.
        if (!((g0 > 0 && g1 <= 0) || (g0 < 0 && g1 >= 0) || (s == 0 && g0 == 0))) continue;
        const double u = g0 == g1 ? 0.0 : g0 / (g0 - g1);
        const double n = speeds_rpm[s] + u * (speeds_rpm[s + 1] - speeds_rpm[s]);
        c.crossings.push_back({order, static_cast<int>(k), n, order * n / 60.0});
      }
    }
  std::sort(c.crossings.begin(), c.crossings.end(),
            [](const auto& a, const auto& b) { return a.speed_rpm < b.speed_rpm; });
  return c;
}

}  // namespace torsion
