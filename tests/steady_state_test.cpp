// Periodic steady state against closed forms and the energy balance.
#include "torsion/steady_state.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "test_models.hpp"

namespace torsion {
namespace {

TEST(SteadyState, OneDofAmplitude) {
  const double j = 0.5, k = 2.0e4, c = 10.0, mean = 100, a = 50, rpm = 1200;
  const auto model = testing::ModelFromText(testing::OneDofYaml(j, k, c, mean, a));
  const auto params = model->NominalParameters();
  const Network net = model->Assemble(params.data(), {model->FindSignal("g.torque")});
  SteadyStateSolver solver;
  ASSERT_TRUE(solver.Prepare(net));
  SignalStats stats;
  solver.Compute(rpm, &stats);
  const double w = 3 * AngularSpeed(rpm);
  // T_g = (k + icΩ)X, X = a/(k − JΩ² + icΩ) in magnitude.
  const double amplitude = std::abs(std::complex<double>(k, c * w)) * a /
                           std::abs(std::complex<double>(k - j * w * w, c * w));
  EXPECT_NEAR(stats.std, amplitude / std::sqrt(2.0), 1e-10 * amplitude);
  EXPECT_NEAR(stats.mean, mean, 1e-9);  // all the mean torque goes to the shaft
}

TEST(SteadyState, EnginePowerEqualsPowerDissipatedInTheDampers) {
  const auto model = testing::ShippedModel("psptsTMF");
  const auto params = model->ScenarioParameters("high");
  const std::vector<int> speeds = {model->FindSignal("p.speed"), model->FindSignal("s.speed"),
                                   model->FindSignal("t.speed")};
  const Network net = model->Assemble(params.data(), speeds);
  SteadyStateSolver solver;
  ASSERT_TRUE(solver.Prepare(net));
  std::vector<SignalStats> stats(3);
  for (double rpm : {600.0, 1140.0, 1500.0, 2000.0}) {
    solver.Compute(rpm, stats.data());
    const std::complex<double> vp = solver.amplitude(0, 0), vs = solver.amplitude(1, 0),
                               vt = solver.amplitude(2, 0);
    const std::complex<double> force = net.harmonics[0].torque(0);
    const double power_in = 0.5 * (std::conj(force) * vp).real();
    auto damper = [&](const char* name, std::complex<double> dv) {
      return 0.5 * params[model->FindParameter(name)] * std::norm(dv);
    };
    const double power_out = damper("c_ps", vp - vs) + damper("c_pt", vp - vt) +
                             damper("c_ts", vt - vs) + damper("c_v", vs);
    EXPECT_GT(power_in, 0);
    EXPECT_NEAR(power_in / power_out, 1.0, 1e-10) << rpm << " rpm";
  }
}

}  // namespace
}  // namespace torsion
