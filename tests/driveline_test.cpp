// Rigid gear stages and massless nodes against their hand reductions: a geared chain against
// its reflected equivalent (inertias and stiffnesses divided by the squared ratio) in modes and
// in forced responses, also with a backlash behind the gear (event-driven on both); two gear
// stages against the closed form of the reduced 2-DOF system; a branched train; a spring, a
// massless node and a spring against the series spring; free networks: rigid-body modes at
// exactly 0 Hz and the others as the two-mass formula; forced responses of a damper-held
// network against the integrator and of a balanced free one against its grounded equivalent;
// unbalanced mean torques refused clearly.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <sstream>

#include "test_models.hpp"
#include "torsion/campbell.hpp"
#include "torsion/evaluator.hpp"
#include "torsion/event_driven.hpp"
#include "torsion/modes.hpp"
#include "torsion/response_solver.hpp"
#include "torsion/steady_state.hpp"
#include "torsion/time_history.hpp"
#include "torsion/transient.hpp"

namespace torsion {
namespace {

using testing::ModelFromText;

std::string Model(const std::string& nodes, const std::string& couplings,
                  const std::string& gears) {
  return "format: 1\nname: geared\nnodes: {" + nodes + "}\ncouplings: {" + couplings + "}\n" +
         (gears.empty() ? "" : "gears: {" + gears + "}\n") +
         "torques: {e: {on: a, mean: 200, harmonics: [{order: 3, amplitude: 400}]}}\n"
         "speeds: {from: 600, to: 2000, points: 15}\n"
         "protocol: {kind: transient, duration: 2.0}\n"
         "objectives: {F: {std_of: va.torque, over: speeds}}\n";
}

double Relative(double a, double b) { return std::abs(a - b) / std::max(std::abs(b), 1e-300); }

std::vector<double> Frequencies(const Network& net) {
  std::vector<double> f;
  for (const auto& m : ComputeModes(net)) f.push_back(m.frequency_hz);
  return f;
}

// Stats of the named signals of a model at its nominal values, at every speed of its grid.
// With `events`, the event-driven solver, counting its events into *events.
std::vector<SignalStats> Responses(const torsion::Model& model,
                                   const std::vector<std::string>& names, long* events = nullptr) {
  std::vector<int> signals;
  for (const auto& n : names) signals.push_back(model.FindSignal(n));
  const Network net = model.Assemble(model.NominalParameters().data(), signals);
  const std::vector<double> speeds = model.speeds().Speeds();
  std::vector<SignalStats> stats(names.size() * speeds.size());
  if (events) {
    EventDrivenSolver solver(0.0, model.protocol().duration_s);
    EXPECT_TRUE(solver.Prepare(net));
    *events = 0;
    for (std::size_t s = 0; s < speeds.size(); ++s) {
      solver.Compute(speeds[s], &stats[s * names.size()]);
      *events += solver.events();
    }
  } else {
    ExactTransientSolver solver(0.0, model.protocol().duration_s);
    EXPECT_TRUE(solver.Prepare(net));
    solver.ComputeGrid(speeds, stats.data());
  }
  return stats;
}

// a —k— b =gear i= c —k_cd— d, a held to the shaft v; the reflected chain refers c and d to b's
// side: J_c/i², J_d/i², k_cd/i², c_cd/i²; its d' angle is i·θ_d and its cd torque T_cd/i.
constexpr double kRatio = 3.0;
const std::string kNodes =
    "v: {shaft: engine}, a: {inertia: 2.0}, b: {inertia: 0.5}, c: {inertia: 0.1}, d: {inertia: 3}";
const std::string kReflectedNodes =
    "v: {shaft: engine}, a: {inertia: 2.0}, b: {inertia: 0.5111111111111111}, "
    "d: {inertia: 0.3333333333333333}";

TEST(Gears, ReflectedChainHasTheSameModesAndResponses) {
  const auto geared = ModelFromText(Model(kNodes,
                                          "va: {between: [v, a], stiffness: 1e4, damping: 5}, "
                                          "ab: {between: [a, b], stiffness: 5000, damping: 3}, "
                                          "cd: {between: [c, d], stiffness: 900, damping: 0.9}",
                                          "i: {between: [b, c], ratio: 3}"));
  const auto reflected = ModelFromText(Model(kReflectedNodes,
                                             "va: {between: [v, a], stiffness: 1e4, damping: 5}, "
                                             "ab: {between: [a, b], stiffness: 5000, damping: 3}, "
                                             "cd: {between: [b, d], stiffness: 100, damping: 0.1}",
                                             ""));
  const auto f1 = Frequencies(geared->Assemble(geared->NominalParameters().data(), {}));
  const auto f2 = Frequencies(reflected->Assemble(reflected->NominalParameters().data(), {}));
  ASSERT_EQ(f1.size(), 3u);
  ASSERT_EQ(f2.size(), 3u);
  double worst = 0.0;
  for (int k = 0; k < 3; ++k) worst = std::max(worst, Relative(f1[k], f2[k]));
  std::cout << "[ reflected chain ] natural frequencies " << f1[0] << ", " << f1[1] << ", " << f1[2]
            << " Hz; worst rel. difference " << worst << "\n";
  EXPECT_LT(worst, 1e-10);

  // Forced: the engine side alike, the far side scaled by the ratio.
  const auto a = Responses(*geared, {"va.torque", "ab.torque", "cd.torque", "d.angle"});
  const auto b = Responses(*reflected, {"va.torque", "ab.torque", "cd.torque", "d.angle"});
  const double scale[] = {1.0, 1.0, kRatio, 1.0 / kRatio};
  double worst_std = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const double s = scale[i % 4];
    worst_std =
        std::max({worst_std, Relative(a[i].std, s * b[i].std), Relative(a[i].mean, s * b[i].mean)});
  }
  std::cout << "[ reflected chain ] mean and std of four signals at 15 speeds: worst rel. "
            << worst_std << "\n";
  EXPECT_LT(worst_std, 1e-10);
}

// A stage that reverses (`reverses: true`, θ_b = −i·θ_c): the same modes, the same std of every
// signal; behind it the mean torque and angle change sign (the reflected chain with −i).
TEST(Gears, AReversingStageIsTheReflectionWithANegativeRatio) {
  const std::string couplings =
      "va: {between: [v, a], stiffness: 1e4, damping: 5}, "
      "ab: {between: [a, b], stiffness: 5000, damping: 3}, "
      "cd: {between: [c, d], stiffness: 900, damping: 0.9}";
  const auto forward = ModelFromText(Model(kNodes, couplings, "i: {between: [b, c], ratio: 3}"));
  const auto reversed =
      ModelFromText(Model(kNodes, couplings, "i: {between: [b, c], ratio: 3, reverses: true}"));
  const auto f1 = Frequencies(forward->Assemble(forward->NominalParameters().data(), {}));
  const auto f2 = Frequencies(reversed->Assemble(reversed->NominalParameters().data(), {}));
  ASSERT_EQ(f1.size(), f2.size());
  for (std::size_t k = 0; k < f1.size(); ++k) EXPECT_LT(Relative(f2[k], f1[k]), 1e-12);
  const std::vector<std::string> names = {"va.torque", "ab.torque", "cd.torque", "d.angle"};
  const auto a = Responses(*forward, names);
  const auto b = Responses(*reversed, names);
  const double sign[] = {1, 1, -1, -1};
  double worst = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_GT(std::abs(a[i].mean), 1e-6) << names[i % 4];  // a mean whose sign can be seen
    worst = std::max(
        {worst, Relative(b[i].std, a[i].std), Relative(b[i].mean, sign[i % 4] * a[i].mean)});
  }
  std::cout << "[ reversing stage ] mean and std of four signals at 15 speeds: worst rel. " << worst
            << "\n";
  EXPECT_LT(worst, 1e-10);
}

// A backlash behind the gear: gap b on c–d is the gap i·b on the reflected b–d'.
TEST(Gears, BacklashBehindAGearIsTheReflectedBacklash) {
  const auto geared =
      ModelFromText(Model(kNodes,
                          "va: {between: [v, a], stiffness: 1e4, damping: 5}, "
                          "ab: {between: [a, b], stiffness: 5000, damping: 3}, "
                          "cd: {between: [c, d], stiffness: 900, damping: 0.9, backlash: 0.02}",
                          "i: {between: [b, c], ratio: 3}"));
  const auto reflected =
      ModelFromText(Model(kReflectedNodes,
                          "va: {between: [v, a], stiffness: 1e4, damping: 5}, "
                          "ab: {between: [a, b], stiffness: 5000, damping: 3}, "
                          "cd: {between: [b, d], stiffness: 100, damping: 0.1, backlash: 0.06}",
                          ""));
  long events_a = 0, events_b = 0;
  const auto a = Responses(*geared, {"va.torque", "cd.torque"}, &events_a);
  const auto b = Responses(*reflected, {"va.torque", "cd.torque"}, &events_b);
  EXPECT_GT(events_a, 15) << "the gap must open and close";
  double worst = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const double s = i % 2 ? kRatio : 1.0;
    worst = std::max({worst, Relative(a[i].std, s * b[i].std)});
  }
  std::cout << "[ backlash behind a gear ] " << events_a << " and " << events_b
            << " events; std of va and cd torque at 15 speeds: worst rel. " << worst << "\n";
  EXPECT_LT(worst, 1e-9);
}

// v —k1— a =i1= b —k2— c =i2= d: two degrees of freedom, q1 = θ_a and q2 = θ_c (c's frame),
// M = diag(J_a + J_b/i1², J_c + J_d/i2²), K = [[k1 + k2/i1², −k2/i1], [−k2/i1, k2]];
// ω² from det(K − ω²M) = 0 in closed form.
TEST(Gears, TwoStagesMatchTheirClosedForm) {
  const double ja = 1.5, jb = 0.2, jc = 0.4, jd = 2.5, k1 = 8000, k2 = 3000, i1 = 2.5, i2 = 4.0;
  const auto model = ModelFromText(
      "format: 1\nname: two_stage\n"
      "nodes: {v: {shaft: engine}, a: {inertia: 1.5}, b: {inertia: 0.2}, c: {inertia: 0.4}, "
      "d: {inertia: 2.5}}\n"
      "couplings: {va: {between: [v, a], stiffness: 8000, damping: 0}, "
      "bc: {between: [b, c], stiffness: 3000, damping: 0}}\n"
      "gears: {first: {between: [a, b], ratio: 2.5}, second: {between: [c, d], ratio: 4}}\n"
      "torques: {e: {on: a, mean: 100}}\n"
      "speeds: {from: 600, to: 2000, points: 3}\nprotocol: {kind: transient, duration: 1}\n"
      "objectives: {F: {std_of: va.torque, over: speeds}}\n");
  const double m1 = ja + jb / (i1 * i1), m2 = jc + jd / (i2 * i2);
  const double k11 = k1 + k2 / (i1 * i1), k12 = -k2 / i1, k22 = k2;
  // m1 m2 ω⁴ − (k11 m2 + k22 m1) ω² + (k11 k22 − k12²) = 0
  const double p = k11 * m2 + k22 * m1, q = k11 * k22 - k12 * k12;
  const double root = std::sqrt(p * p - 4 * m1 * m2 * q);
  const double w_low = std::sqrt((p - root) / (2 * m1 * m2)),
               w_high = std::sqrt((p + root) / (2 * m1 * m2));
  const auto f = Frequencies(model->Assemble(model->NominalParameters().data(), {}));
  ASSERT_EQ(f.size(), 2u);
  const double two_pi = 2 * 3.14159265358979323846;
  const double worst = std::max(Relative(f[0], w_low / two_pi), Relative(f[1], w_high / two_pi));
  std::cout << "[ two gear stages ] " << f[0] << " and " << f[1]
            << " Hz against the closed form: worst rel. " << worst << "\n";
  EXPECT_LT(worst, 1e-12);
  // The static twist of va carries the mean torque; bc carries it times i1 (torque balance).
  const Network net =
      model->Assemble(model->NominalParameters().data(),
                      {model->FindSignal("va.torque"), model->FindSignal("bc.torque")});
  const Eigen::VectorXd statics = net.StaticOutputs();
  EXPECT_NEAR(statics(0), -100.0, 1e-9);
  EXPECT_NEAR(statics(1), 0.0, 1e-9);  // nothing holds d: bc carries no static torque
}

// A branched train: a drives b (ratio 2) and c (ratio 5), each with its own elastic shaft to a
// wheel; reflected to a: J_a + J_b/4 + J_c/25, the wheels J/i², the shafts k/i².
TEST(Gears, BranchedTrainMatchesItsReflection) {
  const auto branched = ModelFromText(
      Model("v: {shaft: engine}, a: {inertia: 1.2}, b: {inertia: 0.4}, c: {inertia: 0.5}, "
            "wb: {inertia: 2}, wc: {inertia: 5}",
            "va: {between: [v, a], stiffness: 2e4, damping: 4}, "
            "sb: {between: [b, wb], stiffness: 4000, damping: 2}, "
            "sc: {between: [c, wc], stiffness: 7500, damping: 5}",
            "gb: {between: [a, b], ratio: 2}, gc: {between: [a, c], ratio: 5}"));
  const auto reflected = ModelFromText(
      Model("v: {shaft: engine}, a: {inertia: 1.32}, wb: {inertia: 0.5}, wc: {inertia: 0.2}",
            "va: {between: [v, a], stiffness: 2e4, damping: 4}, "
            "sb: {between: [a, wb], stiffness: 1000, damping: 0.5}, "
            "sc: {between: [a, wc], stiffness: 300, damping: 0.2}",
            ""));
  const auto f1 = Frequencies(branched->Assemble(branched->NominalParameters().data(), {}));
  const auto f2 = Frequencies(reflected->Assemble(reflected->NominalParameters().data(), {}));
  ASSERT_EQ(f1.size(), f2.size());
  double worst = 0.0;
  for (std::size_t k = 0; k < f1.size(); ++k) worst = std::max(worst, Relative(f1[k], f2[k]));
  const auto a = Responses(*branched, {"va.torque", "sb.torque", "sc.torque"});
  const auto b = Responses(*reflected, {"va.torque", "sb.torque", "sc.torque"});
  const double scale[] = {1.0, 2.0, 5.0};
  for (std::size_t i = 0; i < a.size(); ++i)
    worst = std::max(worst, Relative(a[i].std, scale[i % 3] * b[i].std));
  std::cout << "[ branched train ] frequencies and std of three torques: worst rel. " << worst
            << "\n";
  EXPECT_LT(worst, 1e-10);
}

// v —k1— m (massless) —k2— p equals v —k1·k2/(k1 + k2)— p; the massless node sits where the
// two springs carry the same torque.
TEST(MasslessNodes, SpringMasslessSpringIsTheSeriesSpring) {
  const double k1 = 6000, k2 = 2000, series = k1 * k2 / (k1 + k2);
  auto yaml = [](const std::string& nodes, const std::string& couplings) {
    return "format: 1\nname: series\nnodes: {" + nodes + "}\ncouplings: {" + couplings +
           "}\ntorques: {e: {on: p, mean: 120, harmonics: [{order: 3, amplitude: 300}]}}\n"
           "speeds: {from: 600, to: 2000, points: 15}\n"
           "protocol: {kind: transient, duration: 2.0}\n"
           "objectives: {F: {std_of: k2.torque, over: speeds}}\n";
  };
  const auto condensed =
      ModelFromText(yaml("v: {shaft: engine}, m: {inertia: 0}, p: {inertia: 0.8}",
                         "k1: {between: [v, m], stiffness: 6000, damping: 0}, "
                         "k2: {between: [m, p], stiffness: 2000, damping: 0}, "
                         "c: {between: [v, p], stiffness: 0, damping: 2}"));
  const auto single = ModelFromText(yaml("v: {shaft: engine}, p: {inertia: 0.8}",
                                         "k2: {between: [v, p], stiffness: 1500, damping: 0}, "
                                         "c: {between: [v, p], stiffness: 0, damping: 2}"));
  ASSERT_EQ(series, 1500.0);
  const auto a = Responses(*condensed, {"k1.torque", "k2.torque", "p.angle", "m.angle"});
  const auto b = Responses(*single, {"k2.torque", "k2.torque", "p.angle", "p.angle"});
  const double scale[] = {1.0, 1.0, 1.0, k2 / (k1 + k2)};
  double worst = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i)
    worst = std::max({worst, Relative(a[i].std, scale[i % 4] * b[i].std),
                      Relative(a[i].mean, scale[i % 4] * b[i].mean)});
  std::cout << "[ massless node ] spring–massless–spring against the series spring, mean and "
               "std at 15 speeds: worst rel. "
            << worst << "\n";
  EXPECT_LT(worst, 1e-13);
}

// Free networks: J1 —k— J2 turns as a whole (0 Hz) and at ω² = k(J1 + J2)/(J1·J2); with a gear
// J0 =i= J1 in front, J1's side carries J0·i² more.
std::string FreeYaml(const std::string& nodes, const std::string& couplings,
                     const std::string& gears) {
  return "format: 1\nname: free\nnodes: {" + nodes + "}\ncouplings: {" + couplings + "}\n" +
         (gears.empty() ? "" : "gears: {" + gears + "}\n") +
         "torques: {e: {on: a, mean: 0, harmonics: [{order: 2, amplitude: 10}]}}\n"
         "speeds: {from: 600, to: 2000, points: 3}\nprotocol: {kind: transient, duration: 1}\n"
         "objectives: {F: {std_of: ab.torque, over: speeds}}\n";
}

TEST(FreeNetworks, RigidBodyModeIsExactlyZero) {
  const double two_pi = 2 * 3.14159265358979323846;
  struct Case {
    std::string yaml;
    double j1, j2, k;
  };
  const std::vector<Case> cases = {
      {FreeYaml("a: {inertia: 1.5}, b: {inertia: 0.5}",
                "ab: {between: [a, b], stiffness: 3000, damping: 1}", ""),
       1.5, 0.5, 3000},
      {FreeYaml("z: {inertia: 0.2}, a: {inertia: 1.5}, b: {inertia: 0.5}",
                "ab: {between: [a, b], stiffness: 3000, damping: 1}",
                "i: {between: [z, a], ratio: 0.5}"),
       1.5 + 0.2 * 0.25, 0.5, 3000},
      // Held only by a damper to the shaft (a propeller in water): still 0 Hz.
      {FreeYaml("v: {shaft: engine}, a: {inertia: 1.5}, b: {inertia: 0.5}",
                "ab: {between: [a, b], stiffness: 3000, damping: 1}, "
                "water: {between: [b, v], stiffness: 0, damping: 20}",
                ""),
       1.5, 0.5, 3000},
  };
  for (const auto& c : cases) {
    const auto model = ModelFromText(c.yaml);
    const auto params = model->NominalParameters();
    const auto free = model->FindFreeParts(params.data());
    EXPECT_EQ(free.count, 1);
    const auto modes = ComputeModes(model->Assemble(params.data(), {}), free.count);
    ASSERT_EQ(modes.size(), 2u);
    EXPECT_TRUE(modes[0].rigid_body);
    EXPECT_EQ(modes[0].frequency_hz, 0.0);
    const double expected = std::sqrt(c.k * (c.j1 + c.j2) / (c.j1 * c.j2)) / two_pi;
    EXPECT_LT(Relative(modes[1].frequency_hz, expected), 1e-12);
    // The rigid-body shape: every node turns alike in its own frame, scaled by the gears.
    const Eigen::VectorXd& shape = modes[0].shape;
    EXPECT_NEAR(shape(shape.size() - 1), shape(shape.size() - 2), 1e-9);
    // With no mean torque to balance, forced responses are solved.
    const Evaluator evaluator(model, params, model->protocol(), model->speeds());
    std::vector<double> f(1);
    EXPECT_EQ(evaluator.Evaluate(evaluator.design_space().nominal.data(), f.data()),
              EvalStatus::kOk);
    EXPECT_TRUE(std::isfinite(f[0]) && f[0] > 0) << f[0];
  }
}

// The propeller case: engine —shaft— propeller, the propeller held to the shaft node only by
// its water damping, the mean engine torque taken by the propeller's load torque. Its forced
// response (the exact solver: Van Loan's exponentials, as the modal form cannot take the zero
// eigenvalue) against the event-locating integrator at 1e-10, every signal, every speed.
const char* kPropeller = R"(format: 1
name: propeller
nodes: {engine: {inertia: 2.0}, propeller: {inertia: 6.0}, w: {shaft: engine}}
couplings:
  shaft: {between: [engine, propeller], stiffness: 2.0e5, damping: 4}
  water: {between: [propeller, w], stiffness: 0, damping: 60}
torques:
  combustion: {on: engine, mean: 1500, harmonics: [{order: 3, amplitude: 600}, {order: 6, amplitude: 200}]}
  load: {on: propeller, mean: -1500}
speeds: {from: 400, to: 1600, points: 29}
protocol: {kind: transient, duration: 2.0}
objectives: {F: {std_of: shaft.torque, over: speeds}}
)";

TEST(FreeNetworks, DamperHeldForcedResponseIsTheIntegrators) {
  // Linear (Van Loan), and with a gap in the shaft that rattles as the torque comes on (the
  // event-driven solver, its reference state from the rigid-mode static solution, against the
  // nonlinear integrator).
  std::string rattling = kPropeller;
  rattling.replace(rattling.find("damping: 4}"), 11, "damping: 4, backlash: 0.004}");
  rattling.replace(rattling.find("points: 29"), 10, "points: 8");
  for (const std::string& yaml : {std::string(kPropeller), rattling}) {
    const auto model = ModelFromText(yaml);
    const bool linear = model->physics() == NetworkPhysics::kLinear;
    EXPECT_EQ(model->FindFreeParts(model->NominalParameters().data()).count, 1);
    const std::vector<std::string> names = {"shaft.torque", "water.torque", "engine.speed",
                                            "propeller.angle"};
    std::vector<int> signals;
    for (const auto& n : names) signals.push_back(model->FindSignal(n));
    const Network net = model->Assemble(model->NominalParameters().data(), signals);
    EXPECT_EQ(net.rigid_modes, 1);
    EXPECT_TRUE(net.MeanTorqueBalanced());
    SolverOptions options;
    const auto exact =
        MakeResponseSolver(model->protocol(), options, model->physics(), model->speed_dependent());
    ASSERT_TRUE(exact->Prepare(net));
    if (linear) {
      EXPECT_TRUE(dynamic_cast<ExactTransientSolver&>(*exact).used_fallback());
    }
    options.method = TransientMethod::kIntegrator;
    // (With the gap, the integrator at 1e-10 is 1e-6 off the event-driven solution, at 1e-12
    // 2e-8: it converges to it.)
    options.integrator_tolerance = linear ? 1e-10 : 1e-12;
    const auto integrator =
        MakeResponseSolver(model->protocol(), options, model->physics(), model->speed_dependent());
    ASSERT_TRUE(integrator->Prepare(net));
    double worst = 0.0;
    for (double rpm : model->speeds().Speeds()) {
      SignalStats a[4], b[4];
      exact->Compute(rpm, a);
      integrator->Compute(rpm, b);
      for (int o = 0; o < 4; ++o) {
        const double scale = std::abs(b[o].mean) + b[o].std;
        for (double rel :
             {std::abs(a[o].std - b[o].std) / b[o].std, std::abs(a[o].mean - b[o].mean) / scale}) {
          worst = std::max(worst, rel);
          EXPECT_LT(rel, 1e-7) << names[o] << " at " << rpm << (linear ? "" : " (rattling)");
        }
      }
    }
    std::cout << "[ propeller" << (linear ? "" : ", rattling shaft")
              << " ] damper-held: exact against the integrator, 4 signals at "
              << model->speeds().points << " speeds, worst rel. difference " << worst << "\n";
  }
}

// A free two-mass network, engine torque on a and the load's on b, balanced: its coupling
// torque is that of one grounded mass μ = J_a·J_b/(J_a + J_b) on the same spring and damper,
// driven by μ·(f_a/J_a − f_b/J_b) — the free network by Van Loan, the grounded one modally.
TEST(FreeNetworks, BalancedFreeTwoMassIsItsGroundedEquivalent) {
  const double ja = 1.5, jb = 4.0, mu = ja * jb / (ja + jb), t = 800, amp = 300;
  const auto text = [](const std::string& nodes, const std::string& coupling,
                       const std::string& torques) {
    return "format: 1\nname: two_mass\nnodes: {" + nodes + "}\ncouplings: {" + coupling +
           "}\ntorques: {" + torques +
           "}\nspeeds: {from: 600, to: 2000, points: 29}\n"
           "protocol: {kind: transient, duration: 1.5}\n"
           "objectives: {F: {std_of: ab.torque, over: speeds}}\n";
  };
  const auto number = [](double x) {
    std::ostringstream out;
    out.precision(17);
    out << x;
    return out.str();
  };
  const auto free = ModelFromText(
      text("a: {inertia: " + number(ja) + "}, b: {inertia: " + number(jb) + "}",
           "ab: {between: [a, b], stiffness: 12000, damping: 6}",
           "e: {on: a, mean: " + number(t) + ", harmonics: [{order: 3, amplitude: " + number(amp) +
               "}]}, load: {on: b, mean: " + number(-t) + "}"));
  const auto grounded = ModelFromText(
      text("v: {shaft: engine}, a: {inertia: " + number(mu) + "}",
           "ab: {between: [a, v], stiffness: 12000, damping: 6}",
           "e: {on: a, mean: " + number(mu * (t / ja + t / jb)) +
               ", harmonics: [{order: 3, amplitude: " + number(mu * amp / ja) + "}]}"));
  // The transient window and the periodic steady state.
  const auto steady = [](const torsion::Model& model) {
    const Network net =
        model.Assemble(model.NominalParameters().data(), {model.FindSignal("ab.torque")});
    SteadyStateSolver solver;
    EXPECT_TRUE(solver.Prepare(net));
    std::vector<SignalStats> stats(model.speeds().points);
    solver.ComputeGrid(model.speeds().Speeds(), stats.data());
    return stats;
  };
  for (const bool transient : {true, false}) {
    const std::vector<SignalStats> x = transient ? Responses(*free, {"ab.torque"}) : steady(*free);
    const std::vector<SignalStats> y =
        transient ? Responses(*grounded, {"ab.torque"}) : steady(*grounded);
    double worst = 0.0;
    for (std::size_t s = 0; s < x.size(); ++s) {
      worst = std::max({worst, Relative(x[s].std, y[s].std), Relative(x[s].mean, y[s].mean)});
      EXPECT_LT(Relative(x[s].std, y[s].std), 1e-10) << s;
      EXPECT_LT(Relative(x[s].mean, y[s].mean), 1e-10) << s;
    }
    std::cout << "[ free two-mass ] " << (transient ? "transient" : "steady state")
              << " against its grounded equivalent, 29 speeds: worst rel. " << worst << "\n";
  }
}

// Mean torques that do not balance on a free part are refused, with the net torque and where to
// put the load; modes still work.
TEST(FreeNetworks, UnbalancedMeanTorqueIsRefusedClearly) {
  std::string yaml = kPropeller;
  yaml.replace(yaml.find("mean: -1500"), 11, "mean: -1000");
  const auto model = ModelFromText(yaml);
  try {
    const Evaluator evaluator(model, model->NominalParameters(), model->protocol(),
                              model->speeds());
    ADD_FAILURE() << "an unbalanced free network must refuse forced analyses";
  } catch (const ModelError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("no spring path to a shaft (they are held only by dampers)"),
              std::string::npos)
        << what;
    EXPECT_NE(what.find("net 500 N·m, referred to engine"), std::string::npos) << what;
    EXPECT_NE(what.find("load torque"), std::string::npos) << what;
  }
  EXPECT_EQ(ComputeModes(model->Assemble(model->NominalParameters().data(), {}), 1).size(), 2u);
}

// A time history needs no balance: from rest, a net mean torque T on J_a of a free two-mass
// network accelerates it as a whole, and its twist is that of μ = J_a·J_b/(J_a + J_b) on the
// spring and damper under the step T·J_b/(J_a + J_b) — in closed form; the same torque as a
// step profile at t = 0 gives the same history (one rule for both).
TEST(FreeNetworks, ATimeHistoryTakesANetMeanTorqueAsAStepFromRest) {
  const double ja = 0.3, jb = 1.2, k = 2000, c = 0.5, t = 150;
  const auto text = [&](const std::string& torque) {
    return "format: 1\nname: free\nnodes: {a: {inertia: 0.3}, b: {inertia: 1.2}}\n"
           "couplings: {ab: {between: [a, b], stiffness: 2000, damping: 0.5}}\n"
           "torques: {e: {on: a, " +
           torque + "}}\nspeeds: {from: 600, to: 2000, points: 3}\n";
  };
  const auto history = [](const torsion::Model& model) {
    const Network net =
        model.Assemble(model.NominalParameters().data(), {model.FindSignal("ab.torque")});
    return SimulateAnyNetwork(net, 1000, 0.5, 1e-3, 1e-10, false);
  };
  const TimeHistory mean = history(*ModelFromText(text("mean: 150")));
  const TimeHistory step = history(*ModelFromText(text("profile: {step: {at: 0, value: 150}}")));
  const double mu = ja * jb / (ja + jb), force = t * jb / (ja + jb);
  const double omega = std::sqrt(k / mu), zeta = c / (2 * std::sqrt(k * mu));
  const double omega_d = omega * std::sqrt(1 - zeta * zeta);
  double worst = 0.0, worst_step = 0.0;
  for (std::size_t i = 0; i < mean.time_s.size(); ++i) {
    const double s = mean.time_s[i], decay = std::exp(-zeta * omega * s);
    const double x =
        force / k *
        (1 - decay * (std::cos(omega_d * s) + zeta * omega / omega_d * std::sin(omega_d * s)));
    const double v = force / k * decay * omega * omega / omega_d * std::sin(omega_d * s);
    worst = std::max(worst, std::abs(mean.outputs[0][i] - (k * x + c * v)) / force);
    worst_step = std::max(worst_step, std::abs(mean.outputs[0][i] - step.outputs[0][i]) / force);
  }
  std::cout << "[ free, net mean torque ] twist torque against its closed form over 0.5 s: worst "
            << worst << " of T·J_b/J; against a step profile: " << worst_step << "\n";
  EXPECT_LT(worst, 1e-6);
  EXPECT_LT(worst_step, 1e-9);
}

// A ground spring 1e-12 of the others: solvable, with a warning about conditioning.
TEST(FreeNetworks, NearlyFreeIsAWarning) {
  const auto model =
      ModelFromText(FreeYaml("v: {shaft: engine}, a: {inertia: 1.5}, b: {inertia: 0.5}",
                             "ab: {between: [a, b], stiffness: 3000, damping: 1}, "
                             "g: {between: [b, v], stiffness: 1e-10, damping: 0}",
                             ""));
  ASSERT_EQ(model->warnings().size(), 1u);
  EXPECT_NE(model->warnings()[0].find("nearly free"), std::string::npos) << model->warnings()[0];
  EXPECT_EQ(model->FindFreeParts(model->NominalParameters().data()).count, 0);
}

// The energy of each truck-driveline mode, summed per node and coupling in their own frames
// (through both gears and the condensed massless nodes), is the mode's: Σkx² / ΣJφ² = ω².
TEST(Campbell, ModalEnergiesGiveTheEigenvalues) {
  const auto model = testing::ShippedModel("truck_driveline");
  const auto params = model->ScenarioParameters("first");
  const auto modes =
      ComputeModes(model->Assemble(params.data(), {}), model->FindFreeParts(params.data()).count);
  const double two_pi = 2 * 3.14159265358979323846;
  double worst = 0.0;
  for (const auto& m : modes) {
    const ModeEnergy e = ModalEnergy(*model, params.data(), m.shape);
    const double omega = two_pi * m.frequency_hz;
    if (m.rigid_body) {
      EXPECT_LT(e.stiffness_sum, 1e-20 * e.inertia_sum);
      continue;
    }
    worst = std::max(worst, Relative(e.stiffness_sum / e.inertia_sum, omega * omega));
  }
  std::cout << "[ modal energy ] truck driveline, first gear: Rayleigh quotient against ω², "
               "worst rel. "
            << worst << "\n";
  EXPECT_LT(worst, 1e-10);
}

// openTorsion's asserted frequencies (its tests/tests.py, rounded as it rounds them), written in
// our format: every case here is free, so a rigid-body mode at 0 Hz comes first.
std::vector<double> ElasticFrequencies(const std::string& yaml) {
  const auto model = ModelFromText(yaml);
  const auto params = model->NominalParameters();
  const int rigid = model->FindFreeParts(params.data()).count;
  const auto modes = ComputeModes(model->Assemble(params.data(), {}), rigid);
  std::vector<double> f;
  for (int k = 0; k < static_cast<int>(modes.size()); ++k) {
    if (k < rigid) {
      EXPECT_EQ(modes[k].frequency_hz, 0.0);
      continue;
    }
    f.push_back(modes[k].frequency_hz);
  }
  return f;
}

std::string Free(const std::string& nodes, const std::string& couplings,
                 const std::string& gears = "") {
  return "format: 1\nname: ot\nnodes: {" + nodes + "}\ncouplings: {" + couplings + "}\n" +
         (gears.empty() ? "" : "gears: {" + gears + "}\n") +
         "torques: {e: {on: n0, mean: 0}}\nspeeds: {from: 600, to: 2000, points: 3}\n"
         "protocol: {kind: transient, duration: 1}\n"
         "objectives: {F: {std_of: s0.torque, over: speeds}}\n";
}

void ExpectRounded(const std::vector<double>& f, const std::vector<double>& expected,
                   double digits) {
  ASSERT_GE(f.size(), expected.size());
  const double scale = std::pow(10.0, digits);
  for (std::size_t k = 0; k < expected.size(); ++k)
    EXPECT_EQ(std::round(f[k] * scale) / scale, expected[k]) << "mode " << k + 1 << ": " << f[k];
}

TEST(OpenTorsion, ChainFriswellExample971) {
  ExpectRounded(ElasticFrequencies(
                    Free("n0: {inertia: 3.5e-3}, n1: {inertia: 3.5e-3}, n2: {inertia: 3.5e-3}, "
                         "n3: {inertia: 0.15}, n4: {inertia: 0.05}",
                         "s0: {between: [n0, n1], stiffness: 12e3, damping: 0}, "
                         "s1: {between: [n1, n2], stiffness: 12e3, damping: 0}, "
                         "s2: {between: [n2, n3], stiffness: 14e3, damping: 0}, "
                         "s3: {between: [n3, n4], stiffness: 10e3, damping: 0}")),
                {81.21, 141.21, 378.95, 536.36}, 2);
}

// A gear pair of equal radii (ratio 1) between two branches.
TEST(OpenTorsion, GearedFriswellPageX) {
  ExpectRounded(
      ElasticFrequencies(Free("n0: {inertia: 400e-6}, n1: {inertia: 25e-6}, n2: {inertia: 25e-6}, "
                              "n3: {inertia: 700e-6}, n4: {inertia: 700e-6}",
                              "s0: {between: [n0, n1], stiffness: 10000, damping: 0}, "
                              "s1: {between: [n2, n3], stiffness: 5000, damping: 0}, "
                              "s2: {between: [n1, n4], stiffness: 5000, damping: 0}",
                              "g: {between: [n1, n2], ratio: 1}")),
      {425.4, 634.1, 3247.2}, 1);
}

// A branched gear train (radii 0.5 and 0.8: ratio 1.6) with massless shafts from geometry.
TEST(OpenTorsion, BranchedGearsAndShaftsFriswell963) {
  const std::string shaft1 =
      "shaft: {length: 2.5, outer_diameter: 0.2, shear_modulus: 68e9, density: 0}";
  const std::string shaft2 =
      "shaft: {length: 3.5, outer_diameter: 0.25, shear_modulus: 68e9, density: 0}";
  ExpectRounded(ElasticFrequencies(Free(
                    "n0: {inertia: 3200}, n1: {inertia: 200}, n2: {inertia: 200}, "
                    "n3: {inertia: 800}, n4: {inertia: 800}, n5: {inertia: 450}, "
                    "n6: {inertia: 450}",
                    "s0: {between: [n0, n1], damping: 0, " + shaft1 + "}, " +
                        "s1: {between: [n3, n5], damping: 0, " + shaft2 + "}, " +
                        "s2: {between: [n4, n6], damping: 0, " + shaft2 + "}",
                    "g12: {between: [n1, n2], ratio: 1}, g13: {between: [n1, n3], ratio: 1.6}, "
                    "g24: {between: [n2, n4], ratio: 1.6}")),
                {10.304, 20.479, 24.423}, 3);
}

// A long hollow shaft with distributed inertia in 5, 8 and 50 elements (consistent inertia).
TEST(OpenTorsion, ShaftDiscretizationFriswell0909) {
  const std::vector<std::pair<int, std::vector<double>>> cases = {
      {5, {1.9417, 4.0719, 6.5437, 9.1547}},
      {8, {1.9225, 3.9187, 6.0625, 8.4185}},
      {50, {1.9106, 3.8232, 5.7394, 7.6613}}};
  for (const auto& [elements, expected] : cases)
    ExpectRounded(ElasticFrequencies(Free(
                      "n0: {inertia: 200}, n1: {inertia: 10}",
                      "s0: {between: [n0, n1], damping: 0, shaft: {length: 800, outer_diameter: "
                      "0.78, inner_diameter: 0.65, shear_modulus: 75e9, density: 8000, "
                      "elements: " +
                          std::to_string(elements) + "}}")),
                  expected, 4);
}

// A free–free uniform shaft against the continuous one, f_k = k·c/(2L), c = √(G/ρ): the
// consistent elements converge from above at second order.
TEST(Shafts, ConvergeToTheContinuousShaft) {
  const double length = 2.0, g = 8e10, rho = 7850, c = std::sqrt(g / rho);
  double previous = 0.0;
  for (int elements : {10, 40, 160}) {
    const auto f = ElasticFrequencies(
        "format: 1\nname: bar\nnodes: {a: {inertia: 0}, b: {inertia: 0}}\n"
        "couplings: {s: {between: [a, b], damping: 0, shaft: {length: 2, outer_diameter: 0.06, "
        "shear_modulus: 8e10, density: 7850, elements: " +
        std::to_string(elements) +
        "}}}\ntorques: {e: {on: a, mean: 0}}\nspeeds: {from: 600, to: 2000, points: 3}\n"
        "protocol: {kind: transient, duration: 1}\n"
        "objectives: {F: {std_of: s.torque, over: speeds}}\n");
    double worst = 0.0;
    for (int k = 1; k <= 3; ++k) {
      const double exact = k * c / (2 * length);
      EXPECT_GT(f[k - 1], exact);  // consistent inertia: an upper bound
      worst = std::max(worst, Relative(f[k - 1], exact));
    }
    std::cout << "[ continuous shaft ] " << elements
              << " elements: worst rel. error of the first three modes " << worst << "\n";
    if (previous > 0) {
      EXPECT_NEAR(previous / worst, 16.0, 1.0);  // second order in 1/n
    }
    previous = worst;
  }
}

// damping: {modal: ζ}: the modes come out with exactly those ratios.
TEST(ModalDamping, ModesHaveExactlyTheGivenRatios) {
  for (const std::string ratios : {"0.03", "[0.01, 0.02, 0.05]"}) {
    const auto model = ModelFromText(
        "format: 1\nname: modal\nnodes: {v: {shaft: engine}, a: {inertia: 1.2}, "
        "b: {inertia: 0.4}, c: {inertia: 2.0}}\n"
        "couplings: {s0: {between: [v, a], stiffness: 2e4, damping: 0}, "
        "s1: {between: [a, b], stiffness: 5e3, damping: 0}, "
        "s2: {between: [b, c], stiffness: 8e3, damping: 0}}\n"
        "damping: {modal: " +
        ratios +
        "}\ntorques: {e: {on: a, mean: 0}}\nspeeds: {from: 600, to: 2000, points: 3}\n"
        "protocol: {kind: transient, duration: 1}\n"
        "objectives: {F: {std_of: s0.torque, over: speeds}}\n");
    const auto modes = ComputeModes(model->Assemble(model->NominalParameters().data(), {}));
    ASSERT_EQ(modes.size(), 3u);
    const std::vector<double> expected = ratios == "0.03" ? std::vector<double>{0.03, 0.03, 0.03}
                                                          : std::vector<double>{0.01, 0.02, 0.05};
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(modes[k].damping_ratio, expected[k], 1e-12) << k;
  }
}

}  // namespace
}  // namespace torsion
