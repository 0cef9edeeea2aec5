#include "torsion/campbell.hpp"

#include <algorithm>

namespace torsion {

ModeEnergy ModalEnergy(const Model& model, const double* params, const Eigen::VectorXd& shape,
                       double speed_rpm, const LawSlopes* slopes) {
  // φ_i·(Mφ)_i per node: the kinetic energy's share even with a shaft's coupled inertia.
  const Eigen::VectorXd momentum = model.NodeInertiaMatrix(params) * shape;
  ModeEnergy e;
  for (Eigen::Index i = 0; i < shape.size(); ++i) e.kinetic.push_back(shape(i) * momentum(i));
  e.strain = model.CouplingStrain(params, shape, slopes);
  for (const double strain : model.PendulumStrain(params, shape, speed_rpm))
    e.strain.push_back(strain);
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

Campbell ComputeCampbell(const Network& net, const std::vector<double>& speeds_rpm,
                         const std::vector<double>& orders, Linearization lin) {
  Campbell c;
  c.speeds_rpm = speeds_rpm;
  c.orders = orders;
  c.speed_dependent = net.SpeedDependent();
  if (speeds_rpm.empty()) return c;
  // Modes per speed; one set for all when they do not change.
  std::vector<std::vector<Mode>> at;
  for (std::size_t s = 0; s < (c.speed_dependent ? speeds_rpm.size() : 1); ++s)
    at.push_back(ComputeModes(net.AtSpeed(speeds_rpm[s]).Linearized(lin), net.rigid_modes));
  auto modes_at = [&](std::size_t s) -> const std::vector<Mode>& {
    return at[c.speed_dependent ? s : 0];
  };
  c.modes = at[0];
  for (std::size_t k = 0; k < c.modes.size(); ++k) {
    c.frequencies_hz.emplace_back();
    for (std::size_t s = 0; s < speeds_rpm.size(); ++s)
      c.frequencies_hz[k].push_back(modes_at(s)[k].frequency_hz);
  }
  for (double order : orders)
    for (std::size_t k = 0; k < c.modes.size(); ++k) {
      if (c.modes[k].rigid_body) continue;
      const auto& f = c.frequencies_hz[k];
      auto gap = [&](std::size_t s) { return f[s] - order * speeds_rpm[s] / 60.0; };
      for (std::size_t s = 0; s + 1 < speeds_rpm.size(); ++s) {
        const double g0 = gap(s), g1 = gap(s + 1);
        // A crossing in (n_s, n_s+1], or at the first speed itself.
        if (!((g0 > 0 && g1 <= 0) || (g0 < 0 && g1 >= 0) || (s == 0 && g0 == 0))) continue;
        const double u = g0 == g1 ? 0.0 : g0 / (g0 - g1);
        const double n = speeds_rpm[s] + u * (speeds_rpm[s + 1] - speeds_rpm[s]);
        const std::size_t nearest = u < 0.5 ? s : s + 1;
        c.crossings.push_back({order, static_cast<int>(k), n, order * n / 60.0,
                               modes_at(nearest)[k].shape, speeds_rpm[nearest]});
      }
    }
  std::sort(c.crossings.begin(), c.crossings.end(),
            [](const auto& a, const auto& b) { return a.speed_rpm < b.speed_rpm; });
  return c;
}

}  // namespace torsion
