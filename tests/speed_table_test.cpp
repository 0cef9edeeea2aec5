// Torques that follow the engine speed (`{table: [[rpm, value], …]}`): linear interpolation,
// the limit of a flat table, and at every speed the response of the constants the table gives
// there.
#include "torsion/speed_table.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <iomanip>
#include <sstream>

#include "test_models.hpp"
#include "torsion/evaluator.hpp"

namespace torsion {
namespace {

using testing::ModelFromText;

TEST(SpeedTable, InterpolatesLinearlyAndHoldsItsEnds) {
  const SpeedTable table{{1000, 1500, 2500}, {10, 40, 20}};
  EXPECT_EQ(table.At(500), 10);
  EXPECT_EQ(table.At(1000), 10);
  EXPECT_DOUBLE_EQ(table.At(1250), 25);
  EXPECT_DOUBLE_EQ(table.At(2000), 30);
  EXPECT_EQ(table.At(2500), 20);
  EXPECT_EQ(table.At(9000), 20);
  EXPECT_EQ(table.Problem(), "");
  EXPECT_NE(SpeedTable({{1000}, {1}}).Problem(), "");
  EXPECT_NE(SpeedTable({{1000, 1000}, {1, 2}}).Problem(), "");
  EXPECT_NE(SpeedTable({{0, 1000}, {1, 2}}).Problem(), "");
}

// Two wheels p–s on a shaft, driven on p by `mean` and a 3rd order `amplitude`/`phase`, and on
// s by a constant 3rd order (so the phase on p matters).
std::string TwoWheels(const std::string& mean, const std::string& amplitude,
                      const std::string& phase, const std::string& speeds,
                      const std::string& protocol) {
  return "format: 1\nname: tabled\n"
         "nodes: {p: {inertia: 0.8}, s: {inertia: 0.4}, v: {shaft: engine}}\n"
         "couplings: {ps: {between: [p, s], stiffness: 8000, damping: 8},\n"
         "            g: {between: [s, v], stiffness: 3e4, damping: 3}}\n"
         "torques: {e: {on: p, mean: " +
         mean + ", harmonics: [{order: 3, amplitude: " + amplitude + ", phase: " + phase +
         "}]},\n"
         "          f: {on: s, harmonics: [{order: 3, amplitude: 40}]}}\n"
         "speeds: " +
         speeds + "\nprotocol: " + protocol +
         "\nobjectives: {F: {std_of: g.torque, over: speeds}}\n";
}

std::vector<std::vector<SignalStats>> Sweep(const std::shared_ptr<const Model>& model,
                                            const std::vector<std::string>& signals) {
  const Evaluator evaluator(model, model->NominalParameters(), model->protocol(), model->speeds());
  std::vector<int> indices;
  for (const auto& s : signals) indices.push_back(model->FindSignal(s));
  return evaluator.Sweep(model->design_space().nominal.data(), indices);
}

double Relative(double a, double b) { return std::abs(a - b) / std::max(std::abs(b), 1e-300); }

std::string Number(double v) {
  std::ostringstream out;
  out << std::setprecision(17) << v;
  return out.str();
}

const std::vector<std::string> kProtocols = {"{kind: steady}", "{kind: transient, duration: 1.5}"};
const std::vector<std::string> kSignals = {"g.torque", "ps.torque", "p.angle", "s.speed"};

TEST(TabledTorques, AFlatTableIsItsConstant) {
  const std::string speeds = "{from: 600, to: 2400, points: 19}";
  for (const auto& protocol : kProtocols) {
    const auto tabled = ModelFromText(
        TwoWheels("{table: [[500, 300], [3000, 300]]}", "{table: [[500, 200], [3000, 200]]}",
                  "{table: [[500, 0.4], [3000, 0.4]]}", speeds, protocol));
    const auto constant = ModelFromText(TwoWheels("300", "200", "0.4", speeds, protocol));
    ASSERT_TRUE(tabled->speed_dependent());
    ASSERT_FALSE(constant->speed_dependent());
    const auto a = Sweep(tabled, kSignals), b = Sweep(constant, kSignals);
    double worst = 0;
    for (std::size_t s = 0; s < kSignals.size(); ++s)
      for (std::size_t i = 0; i < a[s].size(); ++i)
        worst = std::max(
            {worst, Relative(a[s][i].std, b[s][i].std), Relative(a[s][i].mean, b[s][i].mean)});
    std::cout << "[ tables ] " << protocol << ": flat tables against constants, worst rel. "
              << worst << "\n";
    EXPECT_LT(worst, 1e-12);
  }
}

// Behind a gear and a massless node the tabled torque is mapped like any torque.
TEST(TabledTorques, BehindAGearAFlatTableIsItsConstant) {
  auto yaml = [](const std::string& amplitude) {
    return "format: 1\nname: geared\n"
           "nodes: {a: {inertia: 0.4}, b: {inertia: 0.1}, m: {inertia: 0}, c: {inertia: 0.3},\n"
           "        v: {shaft: engine}}\n"
           "couplings: {va: {between: [v, a], stiffness: 3e4, damping: 3},\n"
           "            bm: {between: [b, m], stiffness: 9e3, damping: 0},\n"
           "            mc: {between: [m, c], stiffness: 8e3, damping: 0}}\n"
           "gears: {i: {between: [a, b], ratio: 2.5}}\n"
           "torques: {e: {on: c, mean: 0, harmonics: [{order: 3, amplitude: " +
           amplitude +
           "}]}}\n"
           "speeds: {from: 600, to: 3000, points: 9}\nprotocol: {kind: steady}\n"
           "objectives: {F: {std_of: va.torque, over: speeds}}\n";
  };
  const auto a = Sweep(ModelFromText(yaml("{table: [[100, 50], [9000, 50]]}")), {"va.torque"});
  const auto b = Sweep(ModelFromText(yaml("50")), {"va.torque"});
  for (std::size_t i = 0; i < a[0].size(); ++i) {
    ASSERT_GT(b[0][i].std, 0);
    EXPECT_LT(Relative(a[0][i].std, b[0][i].std), 1e-12);
  }
}

// Each speed of the grid, between rows and beyond the last, against a model with the constants
// the table gives there (interpolated by hand).
TEST(TabledTorques, EverySpeedSeesItsInterpolatedValues) {
  const SpeedTable mean{{800, 1600}, {200, 600}}, amplitude{{700, 1200, 1900}, {100, 400, 150}},
      phase{{700, 2000}, {0.0, 1.3}};
  auto rows = [](const SpeedTable& t) {
    std::string text = "{table: [";
    for (std::size_t i = 0; i < t.rpm.size(); ++i)
      text += (i ? ", [" : "[") + Number(t.rpm[i]) + ", " + Number(t.value[i]) + "]";
    return text + "]}";
  };
  for (const auto& protocol : kProtocols) {
    const auto tabled = ModelFromText(TwoWheels(rows(mean), rows(amplitude), rows(phase),
                                                "{from: 600, to: 2400, points: 13}", protocol));
    const auto grid = Sweep(tabled, kSignals);
    double worst = 0;
    for (std::size_t i = 0; i < tabled->speeds().Speeds().size(); ++i) {
      const double rpm = tabled->speeds().Speeds()[i];
      const auto at = ModelFromText(TwoWheels(
          Number(mean.At(rpm)), Number(amplitude.At(rpm)), Number(phase.At(rpm)),
          "{from: " + Number(rpm) + ", to: " + Number(rpm + 1) + ", points: 2}", protocol));
      const auto one = Sweep(at, kSignals);
      for (std::size_t s = 0; s < kSignals.size(); ++s)
        worst = std::max({worst, Relative(grid[s][i].std, one[s][0].std),
                          Relative(grid[s][i].mean, one[s][0].mean)});
      // In steady state all the mean torque reaches the shaft.
      if (protocol == kProtocols[0])
        EXPECT_NEAR(grid[0][i].mean, mean.At(rpm), 1e-9 * mean.At(rpm)) << rpm << " rpm";
    }
    std::cout << "[ tables ] " << protocol << ": 13 speeds against their constants, worst rel. "
              << worst << "\n";
    EXPECT_LT(worst, 1e-12);
    // The grid runs beyond the tables: a warning says they hold their end values.
    ASSERT_FALSE(tabled->warnings().empty());
    EXPECT_NE(tabled->warnings()[0].find("holds the end values"), std::string::npos);
  }
}

}  // namespace
}  // namespace torsion
