// Coupling laws: the piecewise-affine characteristic of stages, coast side and gap; the
// spring energy; the smooth friction laws' derivatives.
#include "torsion/coupling_law.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>
#include <vector>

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

// Values for every key a registered law declares; a new law's keys must be added here.
std::vector<double> TestValues(const FrictionLaw& law) {
  const std::map<std::string, double> values = {
      {"torque", 20.0}, {"static", 30.0}, {"speed", 0.01},   {"sigma0", 1e5},
      {"sigma1", 300},  {"sigma2", 0.4},  {"coulomb", 20.0}, {"stribeck_speed", 0.1}};
  std::vector<double> out;
  for (const auto& v : law.values) {
    const auto it = values.find(v.key);
    EXPECT_NE(it, values.end()) << law.name << "." << v.key << ": no test value";
    out.push_back(it == values.end() ? 1.0 : it->second);
  }
  return out;
}

TEST(FrictionLaws, EveryRegisteredLawIsOneTheHybridSystemCanRun) {
  ASSERT_GE(FrictionLaws().size(), 3u);
  for (const FrictionLaw* law : FrictionLaws()) {
    SCOPED_TRACE(law->name);
    EXPECT_EQ(FindFrictionLaw(law->name), law);
    const int n = static_cast<int>(law->values.size());
    ASSERT_TRUE(law->sliding >= 0 && law->sliding < n);
    EXPECT_TRUE(law->holding >= -1 && law->holding < n && law->holding != law->sliding);
    for (const auto& v : law->values)  // an absent value takes one resolved before it
      EXPECT_TRUE(v.absent_as < 0 || v.absent_as == law->sliding);
    // Either stick–slip (piecewise linear) or smooth with its rates; at most one state.
    EXPECT_NE(law->sticks, law->rates != nullptr);
    EXPECT_TRUE(law->states == 0 || (law->states == 1 && law->rates));
  }
  EXPECT_EQ(FindFrictionLaw("Coulomb"), nullptr);
  EXPECT_EQ(FrictionLawNames(), "'coulomb', 'tanh' or 'lugre'");
}

TEST(FrictionLaws, SmoothLawsPartialsMatchDifferences) {
  for (const FrictionLaw* law : FrictionLaws()) {
    if (!law->rates) continue;
    SCOPED_TRACE(law->name);
    Friction f{law, TestValues(*law)};
    for (const auto& [v, z] : {std::pair{0.05, 1e-4}, {-0.2, -3e-4}, {0.003, 2e-4}}) {
      const FrictionRates r = f.Rates(v, z);
      const double h = 1e-7, hz = 1e-9;
      auto dv = [&](auto get) {
        return (get(f.Rates(v + h, z)) - get(f.Rates(v - h, z))) / (2 * h);
      };
      auto dz = [&](auto get) {
        return (get(f.Rates(v, z + hz)) - get(f.Rates(v, z - hz))) / (2 * hz);
      };
      const auto torque = [](const FrictionRates& x) { return x.torque; };
      const auto z_rate = [](const FrictionRates& x) { return x.z_rate; };
      EXPECT_NEAR(r.dtorque_dv, dv(torque), 1e-5 * std::abs(r.dtorque_dv) + 1e-4);
      if (law->states == 0) continue;
      EXPECT_NEAR(r.dtorque_dz, dz(torque), 1e-5 * std::abs(r.dtorque_dz));
      EXPECT_NEAR(r.dz_rate_dv, dv(z_rate), 1e-6 * std::abs(r.dz_rate_dv) + 1e-6);
      EXPECT_NEAR(r.dz_rate_dz, dz(z_rate), 1e-5 * std::abs(r.dz_rate_dz));
    }
  }
}

// Known answers: tanh saturates at T_c; LuGre sliding steadily (ż = 0, z = g(v)/σ0 for v > 0)
// gives the Stribeck curve g(v) + σ2·v, T_s at rest and T_c far from it.
TEST(FrictionLaws, SlidingTorquesAreTheLawsClosedForms) {
  const Friction tanh{FindFrictionLaw("tanh"), {20.0, 0.01}};
  EXPECT_DOUBLE_EQ(tanh.Rates(1.0, 0.0).torque, 20.0);  // tanh(100) = 1 in double
  EXPECT_DOUBLE_EQ(tanh.Rates(-1.0, 0.0).torque, -20.0);
  const Friction lugre{FindFrictionLaw("lugre"), {1e5, 300, 0.4, 20.0, 30.0, 0.1}};
  for (double v : {1e-6, 0.05, 0.1, 1.0}) {
    const double g = 20.0 + 10.0 * std::exp(-(v / 0.1) * (v / 0.1));
    const FrictionRates r = lugre.Rates(v, g / 1e5);
    EXPECT_NEAR(r.z_rate, 0.0, 1e-14);
    EXPECT_NEAR(r.torque, g + 0.4 * v, 1e-10) << "v = " << v;
  }
  EXPECT_DOUBLE_EQ(lugre.holding(), 30.0);
  EXPECT_DOUBLE_EQ(lugre.sliding(), 20.0);
  const Friction coulomb{FindFrictionLaw("coulomb"), {20.0, 25.0}};
  EXPECT_TRUE(coulomb.sticks());
  EXPECT_FALSE(coulomb.smooth());
  EXPECT_DOUBLE_EQ(coulomb.holding(), 25.0);
}

}  // namespace
}  // namespace torsion
