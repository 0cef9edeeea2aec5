#include "torsion/runup.hpp"

#include <cmath>
#include <stdexcept>

#include "solvers/nonlinear/nonlinear_ramp.hpp"
#include "solvers/profile_breaks.hpp"
#include "torsion/error.hpp"

namespace torsion {
namespace {

constexpr double kTwoPi = 2.0 * 3.14159265358979323846;
using State = std::vector<double>;

// θ̈ = M⁻¹(f_mean(ω) + Σ_h Re(f_h(ω)·e^{i·q_h·φ_e}) − M·σ·α − (K + ω²K_speed)θ − Cθ̇), with
// every M⁻¹ product formed once.
struct RampSystem {
  const RunUpSpec* spec;
  int n;
  Eigen::MatrixXd minv_k, minv_k_speed, minv_c;
  Eigen::VectorXd minv_mean, minv_frame;
  std::vector<double> orders;
  std::vector<Eigen::VectorXcd> minv_harmonic;
  // M⁻¹ times the harmonics' torque per ω² (an engine's oscillating masses), empty for none.
  std::vector<Eigen::VectorXcd> minv_harmonic_speed;
  struct Tabled {
    int harmonic;
    Eigen::VectorXd minv_direction;
    const SpeedTable *amplitude, *phase;
  };
  std::vector<Tabled> tabled;
  std::vector<std::pair<Eigen::VectorXd, const TimeProfile*>> profiles;  // M⁻¹·direction each

  void operator()(const State& s, State& ds, double t) const {
    Eigen::Map<const Eigen::VectorXd> theta(s.data(), n), rate(s.data() + n, n);
    Eigen::Map<Eigen::VectorXd> dtheta(ds.data(), n), drate(ds.data() + n, n);
    const double rpm = spec->SpeedAt(t), omega = AngularSpeed(rpm);
    const double angle = spec->EngineAngleAt(t);
    dtheta = rate;
    drate.noalias() = -minv_k * theta - minv_c * rate;
    if (minv_k_speed.size() > 0) drate.noalias() -= omega * omega * (minv_k_speed * theta);
    drate += minv_mean - spec->Acceleration() * minv_frame;
    for (std::size_t h = 0; h < orders.size(); ++h) {
      const double c = std::cos(orders[h] * angle), sn = std::sin(orders[h] * angle);
      drate += minv_harmonic[h].real() * c - minv_harmonic[h].imag() * sn;
      if (minv_harmonic_speed[h].size() > 0)
        drate += omega * omega *
                 (minv_harmonic_speed[h].real() * c - minv_harmonic_speed[h].imag() * sn);
    }
    for (const Tabled& e : tabled) {
      const double a = e.amplitude->At(rpm);
      if (e.harmonic < 0) {
        drate += a * e.minv_direction;
        continue;
      }
      // a·sin(q·φ_e + φ)
      drate += a * std::sin(orders[e.harmonic] * angle + e.phase->At(rpm)) * e.minv_direction;
    }
    for (const auto& [minv_direction, profile] : profiles) drate += profile->At(t) * minv_direction;
  }
};

// A free part (no shaft prescribes its speed) follows the ramp only if a torque accelerates it:
// the engine's, which grows by what the ramp needs. Per rigid mode φ_r, that torque τ_r acts at
// the coordinate of the harmonic torques where φ_r is largest, so that φ_rᵀ(M·σ − Σ τ_r e_r) = 0:
// the frame load with it (per unit α), and τ_r per unit α in `history`.
Eigen::VectorXd FrameLoadOnTheEngine(const Network& net, const Eigen::VectorXd& frame_inertia,
                                     RunUpHistory& history) {
  if (net.rigid_modes == 0) return frame_inertia;
  const Eigen::MatrixXd modes = net.RigidModes();
  const int n = net.dofs(), r = net.rigid_modes;
  Eigen::MatrixXd at_engine = Eigen::MatrixXd::Zero(n, r);
  for (int k = 0; k < r; ++k) {
    int best = -1;
    for (int j = 0; j < n; ++j) {
      bool driven = false;
      for (const auto& h : net.harmonics) driven = driven || std::abs(h.torque(j)) > 0;
      for (const auto& t : net.speed_torques)
        driven = driven || (t.harmonic >= 0 && t.direction(j) != 0);
      if (driven && (best < 0 || std::abs(modes(j, k)) > std::abs(modes(best, k)))) best = j;
    }
    if (best < 0 || std::abs(modes(best, k)) < 1e-12 * modes.col(k).cwiseAbs().maxCoeff())
      throw std::invalid_argument(
          "a free part of the network (no shaft) has no engine torque to accelerate it along "
          "the ramp");
    at_engine(best, k) = 1.0;
  }
  const Eigen::VectorXd tau =
      (modes.transpose() * at_engine).partialPivLu().solve(modes.transpose() * frame_inertia);
  history.engine_torque_per_acceleration.assign(tau.data(), tau.data() + r);
  return frame_inertia - at_engine * tau;
}

// Samples uniform in engine angle: order tracking needs whole revolutions.
std::vector<double> SampleTimes(const RunUpSpec& spec) {
  const double total = spec.EngineAngleAt(spec.duration_s);
  const long samples =
      static_cast<long>(std::floor(total / kTwoPi * spec.samples_per_revolution)) + 1;
  std::vector<double> times(samples);
  for (long k = 0; k < samples; ++k)
    times[k] =
        std::min(spec.TimeAtEngineAngle(kTwoPi * k / spec.samples_per_revolution), spec.duration_s);
  return times;
}

void FillRamp(const RunUpSpec& spec, const std::vector<double>& times, RunUpHistory& history) {
  for (const double t : times) {
    history.time_s.push_back(t);
    history.speed_rpm.push_back(spec.SpeedAt(t));
    history.engine_angle_rad.push_back(spec.EngineAngleAt(t));
  }
}

// With coupling laws: CVODES with event location, from the motion settled at the start speed.
// `frame`: the frame's load per unit α, the engine's share for free parts in; `history` has its
// engine_torque_per_acceleration.
RunUpHistory RunUpWithLaws(const Network& net, const Eigen::VectorXd& frame, const RunUpSpec& spec,
                           double tolerance, const std::function<void(double)>& progress,
                           RunUpHistory history) {
  if (net.K_speed.size() > 0)
    throw std::invalid_argument(
        "a run-up of centrifugal pendulums together with coupling laws is not computed yet "
        "(either alone is)");
  const std::vector<double> times = SampleTimes(spec);
  const internal::SpeedRamp ramp{AngularSpeed(spec.from_rpm), spec.Acceleration()};
  const internal::RampMarch march = internal::MarchRampWithLaws(
      net, frame, ramp, spec.duration_s, times, tolerance, history.outputs, progress);
  if (!march.ok) throw std::runtime_error("run-up: " + march.failure);
  FillRamp(spec, times, history);
  history.settle_periods = march.settle_periods;
  history.settle_change = march.settle_change;
  return history;
}

}  // namespace

std::string RunUpSpec::Problem() const {
  if (!(from_rpm > 0 && to_rpm > 0 && from_rpm <= 1e5 && to_rpm <= 1e5))
    return "the speeds must lie in (0, 1e5] rpm";
  if (from_rpm == to_rpm) return "FROM and TO must differ (a constant speed is --time)";
  if (!(duration_s > 0 && duration_s <= 1e4)) return "the duration must lie in (0, 1e4] s";
  if (samples_per_revolution < 8 || samples_per_revolution > 4096)
    return "8 to 4096 samples per revolution";
  const double revolutions = EngineAngleAt(duration_s) / kTwoPi;
  if (revolutions * samples_per_revolution > kMaxSamples)
    return "the ramp turns the engine " + ShortestText(std::round(revolutions)) + " revolutions, " +
           ShortestText(std::round(revolutions * samples_per_revolution)) + " samples at " +
           std::to_string(samples_per_revolution) +
           " per revolution, more than the 2e7 a run-up keeps: a shorter ramp (at most " +
           ShortestText(
               std::floor(duration_s * kMaxSamples / (revolutions * samples_per_revolution))) +
           " s here)";
  return "";
}

double RunUpSpec::Acceleration() const {
  return (AngularSpeed(to_rpm) - AngularSpeed(from_rpm)) / duration_s;
}

double RunUpSpec::SpeedAt(double time_s) const {
  return from_rpm + (to_rpm - from_rpm) * time_s / duration_s;
}

double RunUpSpec::EngineAngleAt(double time_s) const {
  return AngularSpeed(from_rpm) * time_s + 0.5 * Acceleration() * time_s * time_s;
}

double RunUpSpec::TimeAtEngineAngle(double angle) const {
  // ½αt² + ω₀t − φ = 0, the root that starts at 0; written so it does not cancel for α → 0.
  const double w0 = AngularSpeed(from_rpm), a = Acceleration();
  return 2 * angle / (w0 + std::sqrt(w0 * w0 + 2 * a * angle));
}

RunUpHistory SimulateRunUp(const Network& net, const Eigen::VectorXd& frame_inertia,
                           const RunUpSpec& spec, double tolerance,
                           const std::function<void(double)>& progress) {
  if (const std::string problem = spec.Problem(); !problem.empty())
    throw std::invalid_argument("run-up: " + problem);
  const Network start = net.AtSpeed(spec.from_rpm);
  RunUpHistory history;
  const Eigen::VectorXd frame = FrameLoadOnTheEngine(start, frame_inertia, history);
  if (!start.MeanTorqueBalanced())
    throw std::invalid_argument(
        "the mean torques on a free part of the network do not balance at the start speed");
  if (!net.IsLinear())
    return RunUpWithLaws(net, frame, spec, tolerance, progress, std::move(history));
  const int n = net.dofs();
  const Eigen::LLT<Eigen::MatrixXd> m(net.M);
  RampSystem system;
  system.spec = &spec;
  system.n = n;
  system.minv_k = m.solve(net.K);
  system.minv_c = m.solve(net.C);
  if (net.K_speed.size() > 0) system.minv_k_speed = m.solve(net.K_speed);
  system.minv_mean = m.solve(net.mean_torque);
  system.minv_frame = m.solve(frame);
  for (const auto& h : net.harmonics) {
    system.orders.push_back(h.order);
    Eigen::VectorXcd minv(n);
    minv.real() = m.solve(h.torque.real());
    minv.imag() = m.solve(h.torque.imag());
    system.minv_harmonic.push_back(minv);
    Eigen::VectorXcd minv_speed;
    if (h.torque_speed.size() > 0) {
      minv_speed.resize(n);
      minv_speed.real() = m.solve(h.torque_speed.real());
      minv_speed.imag() = m.solve(h.torque_speed.imag());
    }
    system.minv_harmonic_speed.push_back(minv_speed);
  }
  for (const auto& t : net.speed_torques)
    system.tabled.push_back({t.harmonic, m.solve(t.direction), &t.amplitude, &t.phase});
  for (const auto& t : net.time_torques)
    system.profiles.emplace_back(m.solve(t.direction), &t.profile);

  // The start: the static state under the mean torque and the ramp's load, plus the periodic
  // steady state of every harmonic, at from_rpm.
  Eigen::VectorXd load = start.mean_torque - spec.Acceleration() * frame;
  for (const auto& t : start.time_torques) load += t.profile.At(0.0) * t.direction;
  Eigen::VectorXd x0 = Eigen::VectorXd::Zero(2 * n);
  x0.head(n) = StaticSolve(start.K, start.M, load, start.rigid_modes);
  const Eigen::MatrixXd a = start.StateMatrix();
  for (const auto& h : start.harmonics) {
    const double w = h.order * AngularSpeed(spec.from_rpm);
    const Eigen::MatrixXcd shifted =
        std::complex<double>(0, w) * Eigen::MatrixXcd::Identity(2 * n, 2 * n) -
        a.cast<std::complex<double>>();
    x0 += shifted.partialPivLu().solve(start.StateInput(h.torque)).real();
  }

  const std::vector<double> times = SampleTimes(spec);
  const Eigen::MatrixXd rows = net.OutputRows();
  history.outputs.assign(rows.rows(), {});
  State x(x0.data(), x0.data() + 2 * n);
  internal::IntegrateTimesAcrossBreaks(system, x, times,
                                       internal::ProfileBreaks(net, spec.duration_s), tolerance,
                                       [&](const State& s, double t) {
                                         if (progress) progress(t / spec.duration_s);
                                         Eigen::Map<const Eigen::VectorXd> state(s.data(), 2 * n);
                                         for (Eigen::Index o = 0; o < rows.rows(); ++o)
                                           history.outputs[o].push_back(rows.row(o).dot(state));
                                       });
  FillRamp(spec, times, history);
  return history;
}

}  // namespace torsion
