#include "solvers/nonlinear/hybrid_system.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

namespace torsion::internal {
namespace {

constexpr double kTwoPi = 2.0 * 3.14159265358979323846;

bool Sticks(const CouplingLaw& law) { return law.friction.sticks(); }

}  // namespace

HybridSystem::HybridSystem(const Network& net) : net_(net), n_(net.dofs()) {
  m_inv_ = net.M.inverse();
  const int laws = static_cast<int>(net.laws.size());
  state_of_.assign(laws, -1);
  for (int l = 0; l < laws; ++l)
    if (net.laws[l].friction.law && net.laws[l].friction.law->states > 0)
      state_of_[l] = 2 * n_ + state_count_++;
  region_.assign(laws, 0);
  slip_.assign(laws, 0);
  SetStuck({});
  // The reference state: static under the mean torque at the first slopes.
  const Eigen::VectorXd theta =
      StaticSolve(net.ReferenceStiffness(), net.M, net.mean_torque, net.rigid_modes);
  std::vector<double> y(size(), 0.0);
  for (int i = 0; i < n_; ++i) y[i] = theta(i);
  reference_state_ = Eigen::VectorXd::Zero(2 * n_);
  reference_state_.head(n_) = theta;
  reference_.resize(outputs());
  for (int o = 0; o < outputs(); ++o) {
    const auto& out = net.outputs[o];
    reference_(o) = out.angle.dot(theta);
    if (out.law >= 0)
      reference_(o) = net.laws[out.law].elastic.Torque(Twist(out.law, y.data()), 0.0);
  }
}

double HybridSystem::MaxStep(double speed_rpm) const {
  // The stiffest network: every law at its steepest stage.
  Eigen::MatrixXd k = net_.K;
  for (const auto& law : net_.laws) {
    const double s = *std::max_element(law.elastic.slope.begin(), law.elastic.slope.end());
    StampTwist(k, law.twist, s);
  }
  // K φ = ω² M φ (M need not be diagonal: a shaft's consistent inertia).
  const double omega_max = std::sqrt(std::max(
      Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd>(k, net_.M, Eigen::EigenvaluesOnly)
          .eigenvalues()
          .maxCoeff(),
      0.0));
  double period = omega_max > 0 ? kTwoPi / omega_max : 1.0;
  for (const auto& h : net_.harmonics)
    period = std::min(period, kTwoPi / (h.order * AngularSpeed(speed_rpm)));
  return period / 8.0;
}

void HybridSystem::SetSpeed(double speed_rpm) {
  big_omega_.clear();
  for (const auto& h : net_.harmonics) big_omega_.push_back(h.order * AngularSpeed(speed_rpm));
}

void HybridSystem::SetRamp(const SpeedRamp& ramp, const Eigen::VectorXd& frame_load) {
  ramp_ = ramp;
  frame_load_ = frame_load;
}

double HybridSystem::Twist(int law, const double* theta) const {
  return net_.laws[law].twist.dot(Eigen::Map<const Eigen::VectorXd>(theta, n_));
}

void HybridSystem::AddTorque(int law, double torque, Eigen::VectorXd& f) const {
  f -= torque * net_.laws[law].twist.transpose();
}

double HybridSystem::ElasticTorque(int law, const double* y) const {
  return net_.laws[law].elastic.Torque(region_[law], Twist(law, y), Twist(law, y + n_));
}

double HybridSystem::SlidingFriction(int law, const double* y) const {
  const Friction& f = net_.laws[law].friction;
  if (f.sticks()) return slip_[law] * f.sliding();
  if (!f.smooth()) return 0.0;
  return f.Rates(Twist(law, y + n_), state_of_[law] >= 0 ? y[state_of_[law]] : 0.0).torque;
}

Eigen::VectorXd HybridSystem::ExternalTorque(double t) const {
  Eigen::VectorXd f = net_.mean_torque;
  if (ramp_) {
    // As Network::AtSpeed at the ramp's speed, with the phases of its engine angle.
    const double rpm = ramp_->Rpm(t), omega = ramp_->Omega(t), angle = ramp_->Angle(t);
    f -= ramp_->alpha * frame_load_;
    for (const auto& h : net_.harmonics) {
      const double c = std::cos(h.order * angle), s = std::sin(h.order * angle);
      f += h.torque.real() * c - h.torque.imag() * s;
      if (h.torque_speed.size() > 0)
        f += omega * omega * (h.torque_speed.real() * c - h.torque_speed.imag() * s);
    }
    for (const auto& table : net_.speed_torques) {
      const double a = table.amplitude.At(rpm);
      f += table.harmonic < 0
               ? a * table.direction
               : a * std::sin(net_.harmonics[table.harmonic].order * angle + table.phase.At(rpm)) *
                     table.direction;
    }
  } else {
    for (std::size_t h = 0; h < net_.harmonics.size(); ++h) {
      const double c = std::cos(big_omega_[h] * t), s = std::sin(big_omega_[h] * t);
      f += net_.harmonics[h].torque.real() * c - net_.harmonics[h].torque.imag() * s;
    }
  }
  if (profiles_)
    for (const auto& p : net_.time_torques) f += p.profile.At(t) * p.direction;
  return f;
}

void HybridSystem::ComputeForces(double t, const double* y, Forces& forces) const {
  Eigen::Map<const Eigen::VectorXd> theta(y, n_), rate(y + n_, n_);
  forces.f = ExternalTorque(t) - net_.K * theta - net_.C * rate;
  for (int l = 0; l < static_cast<int>(net_.laws.size()); ++l)
    AddTorque(l, ElasticTorque(l, y) + SlidingFriction(l, y), forces.f);
  forces.acc.noalias() = Maps().acc * forces.f;
  forces.lambda.noalias() = Maps().lambda * forces.f;
}

void HybridSystem::SetStuck(const std::vector<int>& stuck) {
  stuck_ = stuck;
  auto [it, inserted] = stuck_index_.try_emplace(stuck, static_cast<int>(stuck_maps_.size()));
  maps_ = it->second;
  if (!inserted) return;  // met before: the maps depend on the set alone
  StuckMaps& maps = stuck_maps_.emplace_back();
  const int s = static_cast<int>(stuck.size());
  if (s == 0) {
    maps.acc = m_inv_;
    maps.lambda.resize(0, n_);
    maps.velocity_projection = Eigen::MatrixXd::Identity(n_, n_);
    return;
  }
  Eigen::MatrixXd g = Eigen::MatrixXd::Zero(s, n_);
  for (int j = 0; j < s; ++j) g.row(j) = net_.laws[stuck[j]].twist;
  // λ = (G M⁻¹ Gᵀ)⁻¹ G M⁻¹ f keeps G θ̈ = 0; θ̈ = M⁻¹ (f − Gᵀ λ).
  const Eigen::MatrixXd gm = g * m_inv_;
  const Eigen::MatrixXd schur = gm * g.transpose();
  maps.lambda = schur.ldlt().solve(gm);
  maps.acc = m_inv_ - m_inv_ * g.transpose() * maps.lambda;
  // The velocity nearest in kinetic energy with G θ̇ = 0.
  maps.velocity_projection =
      Eigen::MatrixXd::Identity(n_, n_) - m_inv_ * g.transpose() * schur.ldlt().solve(g);
}

void HybridSystem::ProjectVelocities(double* y) const {
  Eigen::Map<Eigen::VectorXd> rate(y + n_, n_);
  const Eigen::VectorXd projected = Maps().velocity_projection * rate;
  rate = projected;
}

// Active set: stick every candidate, then free the one whose holding torque exceeds its static
// limit most, until every stuck coupling holds. A freed coupling slides the way its holding
// torque pushes. Every coupling whose slip rate is at zero here (the candidates, and those
// `released` from stick) leaves with a slip rate of exactly zero: rounding in where the event
// was found must not start a slide the wrong way.
void HybridSystem::ResolveStuck(double t, double* y, std::vector<int> candidates,
                                const std::vector<int>& released) {
  std::vector<int> at_zero = candidates;
  at_zero.insert(at_zero.end(), released.begin(), released.end());
  SetStuck(at_zero);
  ProjectVelocities(y);
  for (int l : candidates) slip_[l] = 0;  // a candidate's friction is its holding torque
  for (;;) {
    SetStuck(candidates);
    ComputeForces(t, y, scratch_);
    int worst = -1;
    double worst_excess = 0.0;
    for (std::size_t j = 0; j < candidates.size(); ++j) {
      const double limit = net_.laws[candidates[j]].friction.holding();
      const double excess = std::abs(scratch_.lambda(j)) - limit;
      if (excess > 1e-12 * std::max(limit, 1.0) && excess > worst_excess) {
        worst = static_cast<int>(j);
        worst_excess = excess;
      }
    }
    if (worst < 0) break;
    slip_[candidates[worst]] = scratch_.lambda(worst) >= 0 ? 1 : -1;
    candidates.erase(candidates.begin() + worst);
  }
}

void HybridSystem::StartRegime(double t, double* y) {
  // A Coulomb coupling whose twist rate is at zero (to rounding of the state's speeds) may
  // stick; one that is sliding (a start on a periodic orbit) slides on the way it moves.
  const double speeds = Eigen::Map<const Eigen::VectorXd>(y + n_, n_).cwiseAbs().maxCoeff();
  std::vector<int> coulomb;
  for (int l = 0; l < static_cast<int>(net_.laws.size()); ++l) {
    region_[l] = net_.laws[l].elastic.Region(Twist(l, y));
    if (!Sticks(net_.laws[l])) continue;
    const double rate = Twist(l, y + n_);
    if (std::abs(rate) <= 1e-10 * speeds) {
      coulomb.push_back(l);
    } else {
      slip_[l] = rate > 0 ? 1 : -1;
    }
  }
  ResolveStuck(t, y, coulomb, {});
  // On an edge the twist leaves towards where it accelerates (its rate is zero at the start).
  ComputeForces(t, y, scratch_);
  for (int l = 0; l < static_cast<int>(net_.laws.size()); ++l) {
    const ElasticLaw& e = net_.laws[l].elastic;
    const int r = region_[l];
    const double v = Twist(l, y + n_), a = Twist(l, scratch_.acc.data());
    if (r < static_cast<int>(e.edges.size()) && Twist(l, y) == e.edges[r] &&
        (v > 0 || (v == 0 && a > 0)))
      region_[l] = r + 1;
  }
}

void HybridSystem::Rhs(double t, const double* y, double* dy) const {
  ComputeForces(t, y, scratch_);
  std::copy(y + n_, y + 2 * n_, dy);
  std::copy(scratch_.acc.data(), scratch_.acc.data() + n_, dy + n_);
  for (int l = 0; l < static_cast<int>(net_.laws.size()); ++l)
    if (state_of_[l] >= 0)
      dy[state_of_[l]] = net_.laws[l].friction.Rates(Twist(l, y + n_), y[state_of_[l]]).z_rate;
}

void HybridSystem::Jacobian(double, const double* y, Eigen::Ref<Eigen::MatrixXd> jac) const {
  // ∂f/∂θ, ∂f/∂θ̇ and ∂f/∂z, then θ̈ = acc·f.
  Eigen::MatrixXd df_dtheta = -net_.K, df_drate = -net_.C;
  Eigen::MatrixXd df_dz = Eigen::MatrixXd::Zero(n_, state_count_);
  jac.setZero();
  for (int l = 0; l < static_cast<int>(net_.laws.size()); ++l) {
    const CouplingLaw& law = net_.laws[l];
    double dt_dx = law.elastic.slope[region_[l]], dt_dv = law.elastic.damping[region_[l]];
    const double v = Twist(l, y + n_);
    if (law.friction.smooth()) {
      const int zi = state_of_[l];
      const FrictionRates r = law.friction.Rates(v, zi >= 0 ? y[zi] : 0.0);
      dt_dv += r.dtorque_dv;
      if (zi >= 0) {
        df_dz.col(zi - 2 * n_) -= r.dtorque_dz * law.twist.transpose();
        // ż = ż(v, z)
        jac.block(zi, n_, 1, n_) = r.dz_rate_dv * law.twist;
        jac(zi, zi) = r.dz_rate_dz;
      }
    }
    StampTwist(df_dtheta, law.twist, -dt_dx);
    StampTwist(df_drate, law.twist, -dt_dv);
  }
  jac.block(0, n_, n_, n_).setIdentity();
  jac.block(n_, 0, n_, n_) = Maps().acc * df_dtheta;
  jac.block(n_, n_, n_, n_) = Maps().acc * df_drate;
  if (state_count_ > 0) jac.block(n_, 2 * n_, n_, state_count_) = Maps().acc * df_dz;
}

void HybridSystem::Roots(double t, const double* y, double* g) const {
  const int laws = static_cast<int>(net_.laws.size());
  bool need_lambda = !stuck_.empty();
  if (need_lambda) ComputeForces(t, y, scratch_);
  for (int l = 0; l < laws; ++l) {
    double* r = g + kRootsPerLaw * l;
    const ElasticLaw& e = net_.laws[l].elastic;
    const double x = Twist(l, y), v = Twist(l, y + n_);
    r[0] = region_[l] > 0 ? x - e.edges[region_[l] - 1] : 1.0;
    r[1] = region_[l] < static_cast<int>(e.edges.size()) ? x - e.edges[region_[l]] : 1.0;
    r[2] = r[3] = 1.0;
    const Friction& f = net_.laws[l].friction;
    if ((f.law && f.law->kink_at_rest) || (f.sticks() && slip_[l] != 0)) r[2] = v;
    if (f.sticks() && slip_[l] == 0) {
      const int j = static_cast<int>(std::find(stuck_.begin(), stuck_.end(), l) - stuck_.begin());
      r[2] = f.holding() - scratch_.lambda(j);
      r[3] = f.holding() + scratch_.lambda(j);
    }
  }
}

void HybridSystem::Switch(double t, double* y, const int* found) {
  std::vector<int> candidates, released;
  for (int l = 0; l < static_cast<int>(net_.laws.size()); ++l) {
    const int* r = found + kRootsPerLaw * l;
    if (r[0]) --region_[l];
    if (r[1]) ++region_[l];
    if (!Sticks(net_.laws[l])) continue;
    if (slip_[l] == 0 && (r[2] || r[3])) {
      slip_[l] = r[2] ? 1 : -1;  // λ reached +T_s: the twist starts to grow
      released.push_back(l);
    } else if (slip_[l] == 0 || r[2]) {
      candidates.push_back(l);  // stuck, or its slip rate reached zero: may stick
    }
  }
  ResolveStuck(t, y, candidates, released);
}

void HybridSystem::RootDirections(int* direction) const {
  for (int l = 0; l < static_cast<int>(net_.laws.size()); ++l) {
    int* d = direction + kRootsPerLaw * l;
    d[0] = -1;  // down through the lower edge
    d[1] = +1;  // up through the upper edge
    d[2] = d[3] = 0;
    if (Sticks(net_.laws[l]))  // slip rate back to zero; holding torque up to ±T_s
      d[2] = d[3] = slip_[l] > 0 ? -1 : slip_[l] < 0 ? +1 : -1;
  }
}

void HybridSystem::Outputs(double t, const double* y, double* out) const {
  Eigen::Map<const Eigen::VectorXd> theta(y, n_), rate(y + n_, n_);
  const bool need_lambda = !stuck_.empty();
  if (need_lambda) ComputeForces(t, y, scratch_);
  for (int o = 0; o < outputs(); ++o) {
    const auto& output = net_.outputs[o];
    if (output.law < 0) {
      out[o] = output.angle.dot(theta) + output.speed.dot(rate);
      continue;
    }
    const int l = output.law;
    double torque = ElasticTorque(l, y) + SlidingFriction(l, y);
    if (slip_[l] == 0 && Sticks(net_.laws[l])) {
      const int j = static_cast<int>(std::find(stuck_.begin(), stuck_.end(), l) - stuck_.begin());
      torque += scratch_.lambda(j);
    }
    out[o] = torque;
  }
}

HybridSystem::AffineRegime HybridSystem::Affine() const {
  const int size = augmented_size(), one = 2 * n_;
  const int laws = static_cast<int>(net_.laws.size());
  auto g_row = [&](int l) -> const Eigen::RowVectorXd& { return net_.laws[l].twist; };
  // f = forces·ζ: every torque on the nodes but the stuck couplings' friction.
  Eigen::MatrixXd forces = Eigen::MatrixXd::Zero(n_, size);
  forces.leftCols(n_) = -net_.K;
  forces.middleCols(n_, n_) = -net_.C;
  forces.col(one) = net_.mean_torque;
  for (std::size_t h = 0; h < net_.harmonics.size(); ++h) {
    forces.col(one + 1 + 2 * h) = net_.harmonics[h].torque.real();
    forces.col(one + 2 + 2 * h) = -net_.harmonics[h].torque.imag();
  }
  // The torque of law l as a row over ζ, friction of a stuck coupling left out.
  auto law_row = [&](int l) {
    const ElasticLaw& e = net_.laws[l].elastic;
    const Eigen::RowVectorXd g = g_row(l);
    Eigen::RowVectorXd row = Eigen::RowVectorXd::Zero(size);
    row.head(n_) = e.slope[region_[l]] * g;
    row.segment(n_, n_) = e.damping[region_[l]] * g;
    row(one) = e.offset[region_[l]] +
               (Sticks(net_.laws[l]) ? slip_[l] * net_.laws[l].friction.sliding() : 0.0);
    return row;
  };
  for (int l = 0; l < laws; ++l) forces -= g_row(l).transpose() * law_row(l);
  const Eigen::MatrixXd lambda = Maps().lambda * forces;

  AffineRegime r;
  r.a = Eigen::MatrixXd::Zero(size, size);
  r.a.block(0, n_, n_, n_).setIdentity();
  r.a.middleRows(n_, n_) = Maps().acc * forces;
  for (std::size_t h = 0; h < net_.harmonics.size(); ++h) {
    const int c = one + 1 + 2 * static_cast<int>(h), s = c + 1;
    r.a(c, s) = -big_omega_[h];  // d/dt cos Ωt = −Ω sin Ωt
    r.a(s, c) = big_omega_[h];
  }
  r.roots = Eigen::MatrixXd::Zero(roots(), size);
  for (int l = 0; l < laws; ++l) {
    const ElasticLaw& e = net_.laws[l].elastic;
    auto row = [&](int k) { return r.roots.row(kRootsPerLaw * l + k); };
    for (int k = 0; k < kRootsPerLaw; ++k) row(k)(one) = 1.0;  // inactive: constant 1
    if (region_[l] > 0) {
      row(0).head(n_) = g_row(l);
      row(0)(one) = -e.edges[region_[l] - 1];
    }
    if (region_[l] < static_cast<int>(e.edges.size())) {
      row(1).head(n_) = g_row(l);
      row(1)(one) = -e.edges[region_[l]];
    }
    if (!Sticks(net_.laws[l])) continue;
    if (slip_[l] != 0) {
      row(2).setZero();
      row(2).segment(n_, n_) = g_row(l);
    } else {
      const int j = static_cast<int>(std::find(stuck_.begin(), stuck_.end(), l) - stuck_.begin());
      const double limit = net_.laws[l].friction.holding();
      row(2) = -lambda.row(j);
      row(2)(one) += limit;
      row(3) = lambda.row(j);
      row(3)(one) += limit;
    }
  }
  r.outputs = Eigen::MatrixXd::Zero(outputs(), size);
  for (int o = 0; o < outputs(); ++o) {
    const auto& out = net_.outputs[o];
    if (out.law < 0) {
      r.outputs.row(o).head(n_) = out.angle;
      r.outputs.row(o).segment(n_, n_) = out.speed;
    } else {
      r.outputs.row(o) = law_row(out.law);
      if (slip_[out.law] == 0 && Sticks(net_.laws[out.law])) {
        const int j =
            static_cast<int>(std::find(stuck_.begin(), stuck_.end(), out.law) - stuck_.begin());
        r.outputs.row(o) += lambda.row(j);
      }
    }
    r.outputs(o, one) -= reference_(o);
  }
  r.constraints = Eigen::MatrixXd::Zero(2 * static_cast<int>(stuck_.size()), 2 * n_);
  for (std::size_t j = 0; j < stuck_.size(); ++j) {
    r.constraints.block(2 * j, 0, 1, n_) = g_row(stuck_[j]);
    r.constraints.block(2 * j + 1, n_, 1, n_) = g_row(stuck_[j]);
  }
  return r;
}

std::vector<int> HybridSystem::RegimeKey() const {
  std::vector<int> key = region_;
  key.insert(key.end(), slip_.begin(), slip_.end());
  return key;
}

void HybridSystem::PowerRates(double t, const double* y, double* input, double* absorbed,
                              double* friction) const {
  Eigen::Map<const Eigen::VectorXd> rate(y + n_, n_);
  *input = ExternalTorque(t).dot(rate);
  *absorbed = rate.dot(net_.C * rate);
  *friction = 0.0;
  for (int l = 0; l < static_cast<int>(net_.laws.size()); ++l) {
    const double v = Twist(l, y + n_);
    const ElasticLaw& e = net_.laws[l].elastic;
    *absorbed += e.damping[region_[l]] * v * v;
    *friction += SlidingFriction(l, y) * v;  // a stuck coupling does no work: v = 0
  }
  *absorbed += *friction;
}

double HybridSystem::StoredEnergy(const double* y) const {
  Eigen::Map<const Eigen::VectorXd> theta(y, n_), rate(y + n_, n_);
  double energy = 0.5 * rate.dot(net_.M * rate) + 0.5 * theta.dot(net_.K * theta);
  for (int l = 0; l < static_cast<int>(net_.laws.size()); ++l)
    energy += net_.laws[l].elastic.Energy(Twist(l, y));
  return energy;
}

}  // namespace torsion::internal
