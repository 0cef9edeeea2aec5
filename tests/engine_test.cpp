// The engine element: which orders a firing order adds and which it cancels, the tangential
// harmonics as a faithful shorthand of typed-out harmonics (openTorsion's ICE crankshaft), the
// reciprocating mass's inertia and ω²-torque, and the strict loading of the `engines:` keys.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "test_models.hpp"
#include "torsion/crank_train.hpp"
#include "torsion/order_response.hpp"

namespace torsion {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A smooth trace over 0 … 720° every 5° [bar]: 1 bar and a combustion peak of 150 bar at 8°.
std::string PressureTable() {
  std::ostringstream rows;
  for (int deg = 0; deg <= 720; deg += 5) {
    const double from_peak = std::remainder((deg - 8) * kPi / 180, 4 * kPi);
    rows << (deg ? ", " : "") << "[" << deg << ", "
         << 1 + 150 * std::exp(-std::pow(from_peak / 0.45, 2)) << "]";
  }
  return "{table: [" + rows.str() + "]}";
}

// One inertia c on a shaft spring, an engine of `cylinders` on it (a rigid crank).
std::string RigidCrank(const std::string& firing_order, const std::string& extra = "") {
  return "format: 1\nname: rigid\nnodes: {c: {inertia: 1.2}, v: {shaft: engine}}\n"
         "couplings: {g: {between: [c, v], stiffness: 5e4, damping: 20}}\n"
         "engines: {e: {throws: [c], firing_order: " +
         firing_order + ", bore: 0.13, stroke: 0.16, conrod: 0.255, " + extra +
         "pressure: " + PressureTable() + "}}\nspeeds: {from: 600, to: 2000, points: 8}\n";
}

// Per order, |Σ over cylinders| / |one cylinder's|: the firing order's vector sum.
std::vector<std::pair<double, double>> SumOverOne(const std::string& firing_order) {
  const auto model = testing::ModelFromText(RigidCrank(firing_order));
  const Network net = model->Assemble(model->NominalParameters().data(), {});
  const Model::EngineExcitation x = model->EngineExcitations(model->NominalParameters().data())[0];
  std::vector<std::pair<double, double>> out;
  for (std::size_t q = 0; q < x.one.orders.size(); ++q) {
    const Network::Harmonic& h = net.harmonics[q];
    EXPECT_EQ(h.order, x.one.orders[q]);
    out.push_back({h.order, std::abs(h.torque(0)) / std::abs(x.one.gas[q])});
  }
  return out;
}

TEST(Engine, SixInlineCylindersAddTheMajorOrdersAndCancelTheOthers) {
  double worst_major = 0.0, worst_minor = 0.0;
  for (const auto& [order, ratio] : SumOverOne("[1, 5, 3, 6, 2, 4]")) {
    const bool major = std::abs(order / 3 - std::round(order / 3)) < 1e-12;
    if (major) worst_major = std::max(worst_major, std::abs(ratio - 6.0));
    if (!major) worst_minor = std::max(worst_minor, ratio);
  }
  std::cout << "[ engine ] 6 cylinders, 4-stroke, firing 1-5-3-6-2-4, rigid crank: orders 3, 6, "
               "9, 12 at 6× one cylinder to "
            << worst_major << ", the other 20 orders at most " << worst_minor << "× one\n";
  EXPECT_LT(worst_major, 1e-12);
  EXPECT_LT(worst_minor, 1e-12);
}

TEST(Engine, FourInlineCylindersAddTheEvenOrders) {
  double worst_major = 0.0, worst_minor = 0.0;
  for (const auto& [order, ratio] : SumOverOne("[1, 3, 4, 2]")) {
    const bool major = std::abs(order / 2 - std::round(order / 2)) < 1e-12;
    if (major) worst_major = std::max(worst_major, std::abs(ratio - 4.0));
    if (!major) worst_minor = std::max(worst_minor, ratio);
  }
  std::cout << "[ engine ] 4 cylinders, firing 1-3-4-2: orders 2, 4, … at 4× one to " << worst_major
            << ", the others at most " << worst_minor << "× one\n";
  EXPECT_LT(worst_major, 1e-12);
  EXPECT_LT(worst_minor, 1e-12);
}

// openTorsion's ICE example (after Mendes et al., doi:10.1243/14644193JMBD126, its Fig. 4):
// nine inertias, the six cylinders on the third to the eighth, firing order 1-5-3-6-2-4; its
// crank train (bore 0.105, stroke 0.137, conrod 0.207 m). The excitation per cylinder as
// tangential-pressure harmonics [bar] against the same harmonics typed out node by node.
const double kJ[] = {0.0170, 0.0090, 0.0467, 0.0327, 0.0467, 0.0467, 0.0327, 0.0487, 2.0750};
const double kK[] = {1.106e6, 1.631e6, 1.253e6, 1.253e6, 1.678e6, 1.253e6, 1.253e6, 1.976e6};
const double kOrders[] = {0.5, 1, 1.5, 2, 2.5, 3, 4.5, 6};
const double kSin[] = {1.2, 2.1, 2.3, 1.9, 1.6, 1.4, 0.8, 0.45};
const double kCos[] = {0.9, -0.4, 0.6, -1.1, 0.3, 0.7, -0.2, 0.1};

std::string Crankshaft(const std::string& excitation) {
  std::ostringstream m;
  m << "format: 1\nname: ice\nnodes: {";
  for (int i = 0; i < 9; ++i) m << "n" << i << ": {inertia: " << kJ[i] << "}, ";
  m << "g: {shaft: engine}}\ncouplings: {";
  for (int i = 0; i < 8; ++i)
    m << "k" << i << ": {between: [n" << i << ", n" << i + 1 << "], stiffness: " << kK[i]
      << ", damping: 30}, ";
  m << "load: {between: [n8, g], stiffness: 2e5, damping: 100}}\n"
    << excitation << "speeds: {from: 500, to: 3000, points: 26}\n";
  return m.str();
}

TEST(Engine, TangentialHarmonicsAreTheHarmonicsTypedOut) {
  std::ostringstream orders, coefficients;
  for (int q = 0; q < 8; ++q) {
    orders << (q ? ", " : "") << kOrders[q];
    coefficients << (q ? ", " : "") << "[" << kSin[q] << ", " << kCos[q] << "]";
  }
  const auto engine = testing::ModelFromText(Crankshaft(
      "engines: {e: {throws: [n2, n3, n4, n5, n6, n7], firing_order: [1, 5, 3, 6, 2, 4], "
      "bore: 0.105, stroke: 0.137, conrod: 0.207, tangential: {orders: [" +
      orders.str() + "], coefficients: [" + coefficients.str() + "]}}}\n"));
  // Typed out: cylinder c fires ψ_c = 120°·(its place in the firing order) after cylinder 1;
  // A·r·(s·sin q(φ − ψ) + c·cos q(φ − ψ)) = A·r·√(s² + c²)·sin(qφ − qψ + atan2(c, s)).
  const double area_radius = kPi / 4 * 0.105 * 0.105 * 0.137 / 2 * 1e5;
  const int place[] = {0, 4, 2, 5, 1, 3};  // cylinder 1 … 6 in the sequence 1-5-3-6-2-4
  std::ostringstream torques;
  torques << "torques: {";
  for (int c = 0; c < 6; ++c) {
    torques << (c ? ", " : "") << "t" << c << ": {on: n" << c + 2 << ", harmonics: [";
    for (int q = 0; q < 8; ++q) {
      const double psi = place[c] * 2 * kPi / 3;
      torques << (q ? ", " : "") << "{order: " << kOrders[q]
              << ", amplitude: " << std::setprecision(17)
              << area_radius * std::hypot(kSin[q], kCos[q]) << ", phase: "
              << std::remainder(std::atan2(kCos[q], kSin[q]) - kOrders[q] * psi, 2 * kPi) << "}";
    }
    torques << "]}";
  }
  torques << "}\n";
  const auto typed = testing::ModelFromText(Crankshaft(torques.str()));
  auto response = [](const Model& m) {
    std::vector<int> signals;
    for (int i = 0; i < 8; ++i)
      signals.push_back(m.FindSignal("k" + std::to_string(i) + ".torque"));
    return ComputeOrderResponse(m.Assemble(m.NominalParameters().data(), signals),
                                m.speeds().Speeds(), {kOrders, kOrders + 8});
  };
  const OrderResponse a = response(*engine), b = response(*typed);
  const Network na = engine->Assemble(engine->NominalParameters().data(), {});
  const Network nb = typed->Assemble(typed->NominalParameters().data(), {});
  double forcing = 0.0;
  for (int q = 0; q < 8; ++q)
    forcing =
        std::max(forcing, (na.harmonics[q].torque - nb.harmonics[q].torque).cwiseAbs().maxCoeff() /
                              nb.harmonics[q].torque.cwiseAbs().maxCoeff());
  // Relative to each order's largest shaft torque: a minor order nearly cancels in some shafts,
  // whose torques are then differences of the cylinders' (round-off relative to the torques).
  double worst = 0.0;
  for (std::size_t q = 0; q < 8; ++q) {
    double largest = 0.0;
    for (const auto& output : b.amplitude)
      largest = std::max(largest, *std::max_element(output[q].begin(), output[q].end()));
    for (std::size_t o = 0; o < a.amplitude.size(); ++o)
      for (std::size_t i = 0; i < a.speeds_rpm.size(); ++i) {
        const auto za = std::polar(a.amplitude[o][q][i], a.phase[o][q][i]);
        const auto zb = std::polar(b.amplitude[o][q][i], b.phase[o][q][i]);
        worst = std::max(worst, std::abs(za - zb) / largest);
      }
  }
  std::cout << "[ engine ] openTorsion's ICE crankshaft, 8 shaft torques × 8 orders × 26 speeds: "
               "tangential harmonics vs typed-out harmonics, worst relative to the order's largest "
            << worst << " (the torques on the nodes: " << forcing << ")\n";
  EXPECT_LT(forcing, 1e-14);
  EXPECT_LT(worst, 1e-12);
}

TEST(Engine, TheReciprocatingMassAddsInertiaAndATorqueInOmegaSquared) {
  const auto model =
      testing::ModelFromText(RigidCrank("[1, 5, 3, 6, 2, 4]", "reciprocating_mass: 2.4, "));
  const auto plain = testing::ModelFromText(RigidCrank("[1, 5, 3, 6, 2, 4]"));
  EXPECT_TRUE(model->speed_dependent());
  EXPECT_FALSE(plain->speed_dependent());
  const Network net = model->Assemble(model->NominalParameters().data(), {});
  const Network gas = plain->Assemble(plain->NominalParameters().data(), {});
  EXPECT_NEAR(net.M(0, 0) - gas.M(0, 0), 6 * 2.4 * 0.08 * 0.08 / 2, 1e-15);
  const double rpm = 1500, omega = AngularSpeed(rpm);
  const Network at = net.AtSpeed(rpm);
  const Model::EngineExcitation x = model->EngineExcitations(model->NominalParameters().data())[0];
  // Order 6 (a major one): 6 × (gas + ω²·inertia) of one cylinder; order 2 cancels.
  const std::size_t six = 11, two = 3;
  ASSERT_EQ(at.harmonics[six].order, 6.0);
  EXPECT_LT(std::abs(at.harmonics[six].torque(0) -
                     6.0 * (x.one.gas[six] + omega * omega * x.one.inertia[six])),
            1e-10 * std::abs(at.harmonics[six].torque(0)));
  EXPECT_LT(std::abs(at.harmonics[two].torque(0)), 1e-9);
  EXPECT_EQ(at.harmonics[six].torque_speed.size(), 0);
}

// With the geometry literal the harmonics are taken once at compile time and scaled per design;
// with a parameter they are taken per design: the same network either way.
TEST(Engine, LiteralAndParameterGeometryGiveTheSameNetwork) {
  const auto literal = testing::ModelFromText(
      RigidCrank("[1, 5, 3, 6, 2, 4]", "reciprocating_mass: 2.4, load: 0.7, "));
  std::string text = RigidCrank("[1, 5, 3, 6, 2, 4]", "reciprocating_mass: m, load: L, ");
  text.replace(text.find("bore: 0.13"), 10, "bore: B");
  text.replace(text.find("nodes:"), 0, "parameters: {B: 0.13, m: 2.4, L: 0.7}\n");
  const auto parameter = testing::ModelFromText(text);
  const Network a = literal->Assemble(literal->NominalParameters().data(), {}).AtSpeed(1800);
  const Network b = parameter->Assemble(parameter->NominalParameters().data(), {}).AtSpeed(1800);
  double worst = std::abs(a.mean_torque(0) - b.mean_torque(0)) / std::abs(a.mean_torque(0));
  for (std::size_t q = 0; q < a.harmonics.size(); ++q)
    worst = std::max(worst, std::abs(a.harmonics[q].torque(0) - b.harmonics[q].torque(0)) /
                                std::abs(a.harmonics[11].torque(0)));
  EXPECT_LT(worst, 1e-14);
  EXPECT_EQ(a.M(0, 0), b.M(0, 0));
}

TEST(Engine, BadEngineKeysStopAtTheirLineAndColumn) {
  const std::string head =
      "format: 1\nname: bad\nnodes: {c: {inertia: 1.2}, d: {inertia: 1}, v: {shaft: engine}}\n"
      "couplings: {g: {between: [c, v], stiffness: 5e4}, h: {between: [d, c], stiffness: 5e4}}\n"
      "engines:\n  e:\n";
  const std::string table = "    pressure: {table: [[0, 1], [360, 40], [720, 1]]}\n";
  const std::string geometry = "    bore: 0.13\n    stroke: 0.16\n    conrod: 0.255\n";
  const std::pair<std::string, std::string> cases[] = {
      {"    throws: [c]\n    firing_order: [1, 2, 2]\n" + geometry + table,
       "test.yaml:8:19: engines.e.firing_order: the firing order must name each of the "
       "cylinders 1 … 3 once"},
      {"    throws: [c, d]\n    firing_order: [1, 3, 2]\n" + geometry + table,
       "test.yaml:7:13: engines.e.throws: 2 throws for 3 cylinders in the firing order"},
      {"    throws: [c]\n    firing_order: [1]\n" + geometry +
           "    pressure: {table: [[0, 1], [360, 40], [700, 1]]}\n",
       "test.yaml:12:44: engines.e.pressure.table: the table must span one 4stroke cycle, 0 … "
       "720°: it ends at 700°"},
      {"    throws: [c]\n    firing_order: [1]\n    bore: 0.13\n    stroke: -0.16\n"
       "    conrod: 0.255\n" +
           table,
       "test.yaml:10:13: engines.e.stroke: the stroke of engine 'e' must be positive"},
      {"    throws: [c]\n    firing_order: [1]\n    bore: 0.13\n    stroke: 0.16\n"
       "    conrod: 0.08\n" +
           table,
       "test.yaml:11:13: engines.e.conrod: the conrod (0.08 m) must be longer than the crank "
       "radius"},
      {"    throws: [v]\n    firing_order: [1]\n" + geometry + table,
       "test.yaml:7:14: engines.e.throws[0]: a throw on shaft 'v' has no effect"},
      {"    throws: [c]\n    firing_order: [1]\n" + geometry,
       "test.yaml:7:5: engines.e: missing key 'pressure'"},
      {"    throws: [c]\n    firing_order: [1]\n" + geometry +
           "    tangential: {orders: [0.5, 1.25], coefficients: [[1, 0], [1, 0]]}\n",
       "test.yaml:12:32: engines.e.tangential.orders[1]: a 4stroke cycle has the orders 0.5, 1, "
       "1.5, …, found 1.25"},
      {"    throws: [c]\n    firing_order: [1]\n    firng_order: [1]\n" + geometry + table,
       "test.yaml:9:5: engines.e.firng_order: unknown key (did you mean 'firing_order'?)"},
  };
  for (const auto& [body, message] : cases) {
    const std::string error = testing::ModelErrorOf(head + body);
    EXPECT_NE(error.find(message), std::string::npos) << error << "\nexpected: " << message;
  }
}

}  // namespace
}  // namespace torsion
