// The static state of a network with coupling laws under its mean torque, and the linear
// network about it (or about every law's first contact): what the modes of such a network are.
#include <stdexcept>

#include "torsion/network.hpp"

namespace torsion {
namespace {

// The torque each law's spring carries at the angles q (friction carries none at rest).
double SpringTorque(const CouplingLaw& law, const Eigen::VectorXd& q) {
  return law.elastic.Torque(law.twist.dot(q), 0.0);
}

// f − K q − Σ twistᵀ·S(x): what is left unbalanced at q.
Eigen::VectorXd Residual(const Network& net, const Eigen::VectorXd& f, const Eigen::VectorXd& q) {
  Eigen::VectorXd r = f - net.K * q;
  for (const auto& law : net.laws) r -= SpringTorque(law, q) * law.twist.transpose();
  return r;
}

// V(q) = ½ qᵀKq + Σ E(x) − fᵀq: convex (every slope ≥ 0), least at the static state.
double Potential(const Network& net, const Eigen::VectorXd& f, const Eigen::VectorXd& q) {
  double v = 0.5 * q.dot(net.K * q) - f.dot(q);
  for (const auto& law : net.laws) v += law.elastic.Energy(law.twist.dot(q));
  return v;
}

// The slope law `law` sits on at q; in a gap (slope 0) its first contact slope, so that a step
// does not see the coupling as cut.
double StepSlope(const CouplingLaw& law, const Eigen::VectorXd& q) {
  const double k = law.elastic.slope[law.elastic.Region(law.twist.dot(q))];
  return k != 0.0 ? k : law.elastic.FirstContact().first;
}

}  // namespace

Eigen::VectorXd Network::OperatingAngles() const {
  if (K_speed.size() > 0)
    throw std::logic_error("Network::OperatingAngles: take the network at one speed first");
  // A free network's share of the mean torque along its rigid modes accelerates it, and is not
  // balanced by any twist: the static state balances the rest.
  Eigen::VectorXd f = mean_torque;
  if (rigid_modes > 0) {
    const Eigen::MatrixXd rigid = RigidModes();
    f -= M * rigid * (rigid.transpose() * f);
  }
  // Newton's method on a piecewise-linear balance, each step solved exactly on the regions it
  // starts in and cut back until the potential falls: from the first-contact static state it
  // ends in a few steps, exactly (to rounding) once the regions no longer change.
  Eigen::VectorXd q = StaticSolve(ReferenceStiffness(), M, f, rigid_modes);
  for (int step = 0; step < 200; ++step) {
    const Eigen::VectorXd r = Residual(*this, f, q);
    double scale = f.norm() + (K * q).norm();
    for (const auto& law : laws) scale += std::abs(SpringTorque(law, q));
    if (r.norm() <= 1e-13 * scale) return q;
    Eigen::MatrixXd tangent = K;
    for (const auto& law : laws) StampTwist(tangent, law.twist, StepSlope(law, q));
    const Eigen::VectorXd dq = StaticSolve(tangent, M, r, rigid_modes);
    const double v0 = Potential(*this, f, q);
    double t = 1.0;
    while (t > 1e-12 && Potential(*this, f, q + t * dq) > v0 + 1e-14 * std::abs(v0)) t *= 0.5;
    q += t * dq;
  }
  throw std::runtime_error(
      "the static state under the mean torque was not found in 200 Newton steps");
}

LawSlopes Network::Slopes(Linearization at) const {
  LawSlopes s;
  const Eigen::VectorXd q =
      at == Linearization::kOperatingPoint && !laws.empty() ? OperatingAngles() : Eigen::VectorXd();
  for (const auto& law : laws) {
    auto [k, c] = law.elastic.FirstContact();
    bool in_gap = false;
    if (at == Linearization::kOperatingPoint) {
      const double x = law.twist.dot(q);
      const int region = law.elastic.Region(x);
      s.twist.push_back(x);
      in_gap = law.elastic.slope[region] == 0.0 && k != 0.0;
      if (!in_gap) k = law.elastic.slope[region], c = law.elastic.damping[region];
    }
    s.stiffness.push_back(k);
    s.damping.push_back(c);
    s.in_gap.push_back(in_gap);
  }
  return s;
}

Network Network::Linearized(const LawSlopes& slopes) const {
  Network linear = *this;
  for (auto& output : linear.outputs) {
    if (output.law < 0) continue;
    const CouplingLaw& law = laws[output.law];
    output.angle += slopes.stiffness[output.law] * law.twist;
    output.speed += slopes.damping[output.law] * law.twist;
    output.law = -1;
  }
  for (std::size_t l = 0; l < laws.size(); ++l) {
    StampTwist(linear.K, laws[l].twist, slopes.stiffness[l]);
    StampTwist(linear.C, laws[l].twist, slopes.damping[l]);
  }
  linear.laws.clear();
  return linear;
}

}  // namespace torsion
