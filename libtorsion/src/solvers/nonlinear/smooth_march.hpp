// SmoothMarch (internal): the period map of a network with smooth laws (tanh, LuGre friction;
// stages, gaps and Coulomb friction beside them), integrated by CVODES from any state, with the
// monodromy from its forward sensitivities and the saltation at every event
// (cvodes_integration.hpp). The same interface as PiecewiseMarch, so the periodic-orbit
// shooting (periodic_orbit.cpp) takes either.
#pragma once

#include <Eigen/Dense>
#include <memory>

#include "solvers/nonlinear/cvodes_integration.hpp"
#include "solvers/nonlinear/hybrid_system.hpp"
#include "torsion/network.hpp"

namespace torsion::internal {

class SmoothMarch {
 public:
  SmoothMarch(const Network& net, double speed_rpm, double tolerance)
      : system_(net), net_(net), speed_rpm_(speed_rpm), tolerance_(tolerance) {
    system_.SetSpeed(speed_rpm);
    integration_ =
        std::make_unique<CvodesIntegration>(system_, tolerance, system_.MaxStep(speed_rpm));
  }

  // Not copied or moved: the integration holds a reference to system_.
  SmoothMarch(const SmoothMarch&) = delete;
  SmoothMarch& operator=(const SmoothMarch&) = delete;

  // A window [0, duration] (the shooting's windows all start at 0).
  void Rewind(double /*start*/, double duration) { duration_ = duration; }
  void TrackMonodromy(bool track) { track_ = track; }
  // As PiecewiseMarch's: fourier() then holds the windows' Fourier integrals at the orders of
  // these harmonics (more quadratures of the integration).
  void SetFourier(const std::vector<int>& harmonics) {
    std::vector<double> omegas;
    for (int h : harmonics) omegas.push_back(net_.harmonics[h].order * AngularSpeed(speed_rpm_));
    fourier_ = Eigen::MatrixXd::Zero(system_.outputs(), 2 * omegas.size());
    integration_ = std::make_unique<CvodesIntegration>(system_, tolerance_,
                                                       system_.MaxStep(speed_rpm_), omegas);
  }
  // From x0 at t = 0 (rest if null) to the window's end. States are deviations from the
  // reference state, as PiecewiseMarch's: [θ − θ_r; θ̇; z], z the LuGre bristles.
  bool Solve(const Eigen::VectorXd* x0) {
    const int m = system_.size(), no = system_.outputs();
    const int states = static_cast<int>(system_.reference_state().size());
    Eigen::VectorXd y = Eigen::VectorXd::Zero(m);
    if (x0) {
      y = *x0;
      y.head(states) += system_.reference_state();
    }
    if (!integration_->Start(y.data(), track_) || !integration_->AdvanceTo(duration_)) return false;
    end_ = Eigen::Map<const Eigen::VectorXd>(integration_->state(), m);
    end_.head(states) -= system_.reference_state();
    const Eigen::Map<const Eigen::VectorXd> q(integration_->quadratures(), 2 * no);
    sum_ = q.head(no);
    sum_of_squares_ = q.tail(no);
    const Eigen::Index f = fourier_.cols();
    fourier_ = Eigen::Map<const Eigen::MatrixXd>(integration_->quadratures() + 2 * no + 3, f, no)
                   .transpose();
    if (track_) monodromy_ = integration_->sensitivities();
    return end_.allFinite();
  }
  const Eigen::VectorXd& end_state() const { return end_; }
  const Eigen::MatrixXd& monodromy() const { return monodromy_; }
  const Eigen::VectorXd& sum() const { return sum_; }
  const Eigen::VectorXd& sum_of_squares() const { return sum_of_squares_; }
  const Eigen::MatrixXd& fourier() const { return fourier_; }
  const HybridSystem& system() const { return system_; }

 private:
  HybridSystem system_;  // before integration_, which holds a reference to it
  const Network& net_;
  double speed_rpm_, tolerance_;
  std::unique_ptr<CvodesIntegration> integration_;
  double duration_ = 0.0;
  bool track_ = false;
  Eigen::VectorXd end_, sum_, sum_of_squares_;
  Eigen::MatrixXd monodromy_, fourier_;
};

}  // namespace torsion::internal
