// Modes of networks with coupling laws at their operating point: the static state under the
// mean torque, each law on the slope it sits on there — against the linear network with those
// slopes typed in, and the operating twists against their closed forms.
#include <gtest/gtest.h>

#include <string>

#include "test_models.hpp"
#include "torsion/modes.hpp"

namespace torsion {
namespace {

// DMF_arc's wheels with the arc spring and the input-shaft coupling as plain springs: the
// linear network a user would type in with the slope each law sits on.
std::string TypedInDmf(double k_ps) {
  return "format: 1\nname: typed\n"
         "nodes: {p: {inertia: 1.8}, s: {inertia: 0.9}, v: {shaft: engine}}\n"
         "couplings: {ps: {between: [p, s], stiffness: " +
         std::to_string(k_ps) +
         ", damping: 30},"
         " g: {between: [s, v], stiffness: 1e5, damping: 0.1}}\n"
         "torques: {e: {on: p, mean: 300, harmonics: [{order: 3, amplitude: 500}]}}\n"
         "speeds: {from: 600, to: 2000, points: 2}\nprotocol: {kind: steady}\n"
         "objectives: {F: {std_of: g.torque, over: speeds}}\n";
}

void ExpectSameModes(const std::vector<Mode>& a, const std::vector<Mode>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_NEAR(a[k].frequency_hz, b[k].frequency_hz, 1e-12 * b[k].frequency_hz) << k;
    EXPECT_NEAR(a[k].damped_frequency_hz, b[k].damped_frequency_hz, 1e-12 * b[k].frequency_hz);
    EXPECT_NEAR(a[k].damping_ratio, b[k].damping_ratio, 1e-12) << k;
    for (Eigen::Index i = 0; i < a[k].shape.size(); ++i)
      EXPECT_NEAR(a[k].shape(i), b[k].shape(i), 1e-12) << k << " " << i;
  }
}

TEST(OperatingPoint, DmfArcModesAreThoseOfTheSlopesItsLawsSitOn) {
  const auto model = testing::ShippedModel("DMF_arc");
  // low: 300 N·m keeps the arc spring in its first stage; high: 3000 N·m puts it in its second
  // (k_2 38000 from 0.12 rad). The input shaft's gap is closed by the load in both.
  for (const auto& [scenario, slope] :
       std::vector<std::pair<std::string, double>>{{"low", 12732.0}, {"high", 38000.0}}) {
    SCOPED_TRACE(scenario);
    const auto params = model->ScenarioParameters(scenario);
    const Network net = model->Assemble(params.data(), {});
    const LawSlopes slopes = net.Slopes(Linearization::kOperatingPoint);
    ASSERT_EQ(slopes.stiffness.size(), 2u);
    EXPECT_EQ(slopes.stiffness[0], slope);
    EXPECT_EQ(slopes.stiffness[1], 1e5);
    EXPECT_FALSE(slopes.in_gap[0] || slopes.in_gap[1]);
    const auto typed = testing::ModelFromText(TypedInDmf(slope));
    const auto typed_params = typed->NominalParameters();
    ExpectSameModes(ComputeModes(net.Linearized(Linearization::kOperatingPoint)),
                    ComputeModes(typed->Assemble(typed_params.data(), {})));
    // The first stage as before, whatever the load.
    const auto first = testing::ModelFromText(TypedInDmf(12732.0));
    const auto first_params = first->NominalParameters();
    ExpectSameModes(ComputeModes(net.Linearized(Linearization::kFirstStage)),
                    ComputeModes(first->Assemble(first_params.data(), {})));
  }
}

TEST(OperatingPoint, TwistsAreTheStaticBalanceOfEachLaw) {
  // Grounded: each law carries the mean torque, 3000 N·m. The arc spring: 12732·0.12 on its
  // first stage, the rest on k_2; the shaft coupling: half its gap, then T/k_v.
  const auto model = testing::ShippedModel("DMF_arc");
  const auto params = model->ScenarioParameters("high");
  const LawSlopes s = model->Assemble(params.data(), {}).Slopes(Linearization::kOperatingPoint);
  EXPECT_NEAR(s.twist[0], 0.12 + (3000 - 12732 * 0.12) / 38000, 1e-13);
  EXPECT_NEAR(s.twist[1], 0.0015 + 3000 / 1e5, 1e-15);
}

TEST(OperatingPoint, AFreeNetworkBalancesItsElasticPart) {
  // Two wheels in the air, 3000 N·m in on one and out of the other: the staged spring between
  // them carries 3000 N·m whatever the rigid motion; a gap with nothing through it stays open.
  const auto model = testing::ModelFromText(
      "format: 1\nname: free\n"
      "nodes: {p: {inertia: 1.8}, s: {inertia: 0.9}, r: {inertia: 0.5}}\n"
      "couplings: {ps: {between: [p, s], spring: {breaks: [0.12], stiffness: [12732, 38000]}},"
      " sr: {between: [s, r], stiffness: 5000, backlash: 0.01}}\n"
      "torques: {e: {on: p, mean: 3000}, load: {on: s, mean: -3000}}\n"
      "speeds: {from: 600, to: 2000, points: 2}\nprotocol: {kind: transient, duration: 1}\n"
      "objectives: {F: {std_of: ps.torque, over: speeds}}\n");
  const auto params = model->NominalParameters();
  const Network net = model->Assemble(params.data(), {});
  ASSERT_EQ(net.rigid_modes, 1);
  const LawSlopes s = net.Slopes(Linearization::kOperatingPoint);
  EXPECT_NEAR(s.twist[0], 0.12 + (3000 - 12732 * 0.12) / 38000, 1e-13);
  EXPECT_EQ(s.stiffness[0], 38000.0);
  EXPECT_TRUE(s.in_gap[1]);
  EXPECT_EQ(s.stiffness[1], 5000.0);  // its first contact: the coupling not taken as cut
  const auto modes = ComputeModes(net.Linearized(s), net.rigid_modes);
  EXPECT_TRUE(modes[0].rigid_body);
  EXPECT_FALSE(modes[1].rigid_body);
}

}  // namespace
}  // namespace torsion
