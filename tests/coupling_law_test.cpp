// Coupling laws: the piecewise-affine characteristic of stages, coast side and gap; the
// spring energy; the smooth friction laws' derivatives.
#include "torsion/coupling_law.hpp"

#include <gtest/gtest.h>

namespace torsion {
namespace {

TEST(ElasticLaw, StagesAreContinuousWithTheirSlopes) {
  const SpringStages drive{{0.05, 0.12}, {1000, 3000, 9000}};
  const ElasticLaw law = ElasticLaw::Make(drive, drive, 0.0, 0.0);
  ASSERT_EQ(law.regions(), 5);  // two breaks each side, symmetric: no edge at 0
  EXPECT_DOUBLE_EQ(law.Torque(0.03, 0.0), 30.0);
  EXPECT_DOUBLE_EQ(law.Torque(0.05, 0.0), 50.0);
  EXPECT_DOUBLE_EQ(law.Torque(0.10, 0.0), 50.0 + 3000 * 0.05);
  EXPECT_DOUBLE_EQ(law.Torque(0.20, 0.0), 50.0 + 3000 * 0.07 + 9000 * 0.08);
  for (double x : {0.01, 0.07, 0.3}) EXPECT_DOUBLE_EQ(law.Torque(-x, 0.0), -law.Torque(x, 0.0));
}

TEST(ElasticLaw, GapTransmitsNothingAndTheDamperActsInContactOnly) {
  const SpringStages linear{{}, {2000}};
  const ElasticLaw law = ElasticLaw::Make(linear, linear, 5.0, 0.02);
  ASSERT_EQ(law.regions(), 3);
  EXPECT_DOUBLE_EQ(law.Torque(0.005, 3.0), 0.0);
  EXPECT_DOUBLE_EQ(law.Torque(-0.0099, 3.0), 0.0);
  EXPECT_DOUBLE_EQ(law.Torque(0.03, 3.0), 2000 * 0.02 + 5.0 * 3.0);
  EXPECT_DOUBLE_EQ(law.Torque(-0.03, 3.0), -2000 * 0.02 + 5.0 * 3.0);
}

TEST(ElasticLaw, CoastSideHasItsOwnStages) {
  const ElasticLaw law =
      ElasticLaw::Make(SpringStages{{0.1}, {1000, 4000}}, SpringStages{{0.05}, {500, 2000}}, 0, 0);
  ASSERT_EQ(law.regions(), 4);  // a kink at 0 as well
  EXPECT_DOUBLE_EQ(law.Torque(0.2, 0.0), 100.0 + 400.0);
  EXPECT_DOUBLE_EQ(law.Torque(-0.1, 0.0), -25.0 - 100.0);
}

TEST(ElasticLaw, EqualStagesAndNoGapAreOneLinearRegion) {
  const SpringStages equal{{0.05, 0.1}, {1000, 1000, 1000}};
  const ElasticLaw law = ElasticLaw::Make(equal, equal, 7.0, 0.0);
  EXPECT_EQ(law.regions(), 1);
  EXPECT_TRUE(law.edges.empty());
  EXPECT_DOUBLE_EQ(law.Torque(0.3, 2.0), 300.0 + 14.0);
}

TEST(ElasticLaw, EnergyIsTheIntegralOfTheSpringTorque) {
  const ElasticLaw law = ElasticLaw::Make(SpringStages{{0.05}, {1000, 5000}},
                                          SpringStages{{0.03}, {800, 2000}}, 3.0, 0.01);
  for (double x : {-0.2, -0.04, -0.003, 0.0, 0.004, 0.03, 0.2}) {
    const int steps = 20000;  // midpoint rule; exact for each affine piece up to the kinks
    double integral = 0.0;
    for (int i = 0; i < steps; ++i) integral += law.Torque((i + 0.5) * x / steps, 0.0) * x / steps;
    EXPECT_NEAR(law.Energy(x), integral, 1e-6 * (1.0 + std::abs(integral))) << "x = " << x;
  }
}

TEST(Friction, LuGrePartialsMatchDifferences) {
  Friction f;
  f.law = FrictionLaw::kLuGre;
  f.sigma0 = 1e5;
  f.sigma1 = 300;
  f.sigma2 = 0.4;
  f.coulomb = 20;
  f.static_torque = 30;
  f.stribeck_speed = 0.1;
  for (const auto& [v, z] : {std::pair{0.05, 1e-4}, {-0.2, -3e-4}, {0.3, 2e-4}}) {
    const auto r = f.LuGre(v, z);
    const double h = 1e-7;
    EXPECT_NEAR(r.dz_rate_dv, (f.LuGre(v + h, z).z_rate - f.LuGre(v - h, z).z_rate) / (2 * h),
                1e-6 * std::abs(r.dz_rate_dv) + 1e-6);
    EXPECT_NEAR(r.dz_rate_dz, (f.LuGre(v, z + 1e-9).z_rate - f.LuGre(v, z - 1e-9).z_rate) / 2e-9,
                1e-5 * std::abs(r.dz_rate_dz));
    EXPECT_NEAR(r.torque, f.sigma0 * z + f.sigma1 * r.z_rate + f.sigma2 * v, 1e-12);
  }
  f.speed = 0.01;
  EXPECT_NEAR(f.TanhSlope(0.003), (f.TanhTorque(0.003 + 1e-8) - f.TanhTorque(0.003 - 1e-8)) / 2e-8,
              1e-5);
}

}  // namespace
}  // namespace torsion
