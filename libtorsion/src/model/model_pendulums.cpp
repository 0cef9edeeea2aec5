// Centrifugal pendulum absorbers (PendulumSpec): the compile pass that gives each its degree of
// freedom, and its inertia, damping and speed-proportional stiffness in a node network.
#include <algorithm>

#include "model/model_compiler.hpp"

namespace torsion {

void internal::ModelCompiler::CompilePendulums() {
  for (const auto& p : spec_.pendulums) {
    const std::string path = "pendulums." + p.name;
    const std::string of = " of pendulum '" + p.name + "'";
    if (node_dof_.count(p.name) ||
        std::any_of(spec_.couplings.begin(), spec_.couplings.end(),
                    [&](const CouplingSpec& c) { return c.name == p.name; }))
      throw ModelError(p.mark, path,
                       "a pendulum needs a name of its own ('" + p.name +
                           "' is a node or a coupling): its signals are " + p.name + ".angle and " +
                           p.name + ".speed");
    Pendulum pendulum;
    pendulum.node = NodeDof(p.node, p.node_mark, path + ".on");
    if (pendulum.node < 0)
      throw ModelError(p.node_mark, path + ".on",
                       "a pendulum on shaft '" + p.node +
                           "' is never excited: the shaft turns at the engine's mean speed; put "
                           "it on an inertia node");
    // Linearized, the swing of a pendulum on a massless carrier moves its mass along the
    // carrier's own direction: the two motions are one, and the mass matrix is singular.
    if (massless_[pendulum.node])
      throw ModelError(p.node_mark, path + ".on",
                       "a pendulum hangs on a node with inertia of its own; '" + p.node +
                           "' is massless (give it an inertia)");
    pendulum.mass = ResolveValue(p.mass, true, false, "mass" + of);
    pendulum.radius = ResolveValue(p.radius, true, false, "radius" + of);
    pendulum.length = ResolveValue(p.length, true, false, "length" + of);
    pendulum.damping = ResolveValue(p.damping, false, true, "damping" + of);
    pendulum.dof = static_cast<int>(dof_names_.size());
    dof_names_.push_back(p.name);
    inertia_.push_back(ValueRef{});  // stamped with the carrier (StampPendulums)
    massless_.push_back(false);
    node_dof_[p.name] = pendulum.dof;
    pendulums_.push_back(pendulum);
  }
}

// With q = (θ, φ), θ the carrier's angle in its rotating frame and φ the swing, the kinetic
// energy ½m|d/dt(R·e^{iψ} + r·e^{i(ψ+φ)})|² (ψ = Ωt + θ) and its linearization at φ = 0 give
//   M += m·[(R+r)², r(R+r); r(R+r), r²],  K_φφ += m·R·r·Ω²,  Ω = σ·ω (σ: the node's speed factor).
std::vector<double> Model::PendulumStiffnessPerSpeed(const double* params) const {
  std::vector<double> factor, stiffness;
  SourceMark mark;
  std::string key_path;
  SpeedConflict(params, &mark, &key_path, &factor);
  for (const Pendulum& p : pendulums_)
    stiffness.push_back(p.mass.Get(params) * p.radius.Get(params) * p.length.Get(params) *
                        factor[p.node] * factor[p.node]);
  return stiffness;
}

void Model::StampPendulums(const double* params, Network& net) const {
  if (pendulums_.empty()) return;
  const std::vector<double> stiffness = PendulumStiffnessPerSpeed(params);
  net.K_speed = Eigen::MatrixXd::Zero(net.dofs(), net.dofs());
  for (std::size_t i = 0; i < pendulums_.size(); ++i) {
    const Pendulum& p = pendulums_[i];
    const double m = p.mass.Get(params), big_r = p.radius.Get(params), r = p.length.Get(params);
    const int a = p.node, b = p.dof;
    net.M(a, a) += m * (big_r + r) * (big_r + r);
    net.M(a, b) += m * r * (big_r + r);
    net.M(b, a) += m * r * (big_r + r);
    net.M(b, b) += m * r * r;
    net.C(b, b) += p.damping.Get(params);
    net.K_speed(b, b) += stiffness[i];
  }
}

std::vector<double> Model::PendulumStrain(const double* params, const Eigen::VectorXd& shape,
                                          double speed_rpm) const {
  const std::vector<double> stiffness = PendulumStiffnessPerSpeed(params);
  const double omega = AngularSpeed(speed_rpm);
  std::vector<double> strain;
  for (std::size_t i = 0; i < pendulums_.size(); ++i) {
    const double swing = shape(pendulums_[i].dof);
    strain.push_back(stiffness[i] * omega * omega * swing * swing);
  }
  return strain;
}

}  // namespace torsion
