// The event-driven exact solver against the linear exact solver (laws that are linear in fact)
// and against the event-locating integrator at a tight tolerance (stages, a rattling gap,
// Coulomb stick–slip), at every speed of a 29-speed grid.
#include "torsion/event_driven.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "solvers/nonlinear/nonlinear_integrator.hpp"
#include "test_models.hpp"
#include "torsion/transient.hpp"

namespace torsion {
namespace {

using testing::ModelFromText;
using testing::PublishedDesigns;
using testing::ShippedModel;

// Every coupling of a shipped model as a law that is linear in fact: three equal stages and a
// backlash of 0; with `friction`, the first coupling also gets Coulomb friction of 0 N·m.
ModelSpec LinearInFact(const ModelSpec& linear, bool friction) {
  ModelSpec spec = linear;
  for (auto& c : spec.couplings) {
    c.staged = true;
    c.spring.breaks = {ValueSpec::Number(0.01), ValueSpec::Number(0.05)};
    c.spring.stiffness = {c.stiffness, c.stiffness, c.stiffness};
    c.has_backlash = true;
  }
  if (friction) {
    spec.couplings[0].friction.law = FindFrictionLaw("coulomb");
    spec.couplings[0].friction.values = {ValueSpec::Number(0.0),
                                         ValueSpec()};  // torque, static (absent)
    spec.couplings[0].friction.given = {true, false};
  }
  return spec;
}

double WorstRelative(const std::vector<double>& a, const std::vector<double>& b) {
  double worst = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i)
    worst = std::max(worst, std::abs(a[i] - b[i]) / std::max(std::abs(b[i]), 1e-300));
  return worst;
}

TEST(EventDriven, LawsThatAreLinearGiveThePublishedDesignsExactly) {
  for (bool friction : {false, true}) {
    double worst = 0.0;
    for (const auto& d : PublishedDesigns()) {
      const auto linear = ShippedModel(d.model);
      const auto laws = Model::Compile(LinearInFact(linear->spec(), friction));
      ASSERT_EQ(laws->physics(), NetworkPhysics::kPiecewiseLinear);
      // Zero friction stops at every reversal of the slip rate: a coarser grid keeps it short.
      const SpeedGrid grid = friction ? SpeedGrid{600, 2000, 8} : linear->speeds();
      const Evaluator exact(linear, linear->ScenarioParameters(d.scenario), linear->protocol(),
                            grid);
      const Evaluator events(laws, laws->ScenarioParameters(d.scenario), laws->protocol(), grid);
      std::vector<double> a(exact.objective_count()), b(a.size());
      ASSERT_EQ(exact.Evaluate(d.design.data(), a.data()), EvalStatus::kOk);
      ASSERT_EQ(events.Evaluate(d.design.data(), b.data()), EvalStatus::kOk);
      worst = std::max(worst, WorstRelative(b, a));
    }
    std::cout << "[ linear limit ] ten published designs, F1..F5"
              << (friction ? " with zero Coulomb friction" : "") << ": worst rel. " << worst
              << "\n";
    EXPECT_LT(worst, 1e-10);
  }
}

// The paper's DMF with a law on each coupling, over a 1.5 s transient.
std::string Dmf(const std::string& ps, const std::string& g, double mean) {
  return testing::DmfWithLawsYaml(ps, g, mean, 0.1, "{kind: transient, duration: 1.5}");
}

struct Case {
  const char* name;
  std::string yaml;
};

class AgainstIntegrator : public ::testing::TestWithParam<Case> {};

TEST_P(AgainstIntegrator, EveryStdAtEverySpeed) {
  const auto model = ModelFromText(GetParam().yaml);
  const std::vector<int> signals = {model->FindSignal("ps.torque"), model->FindSignal("g.torque"),
                                    model->FindSignal("s.speed")};
  const Network net = model->Assemble(model->NominalParameters().data(), signals);
  EventDrivenSolver events(0.0, model->protocol().duration_s);
  NonlinearIntegratorSolver integrator(0.0, model->protocol().duration_s, 1e-12);
  ASSERT_TRUE(events.Prepare(net));
  ASSERT_TRUE(integrator.Prepare(net));
  double worst = 0.0;
  long total_events = 0;
  for (double rpm : model->speeds().Speeds()) {
    SignalStats a[3], b[3];
    events.Compute(rpm, a);
    integrator.Compute(rpm, b);
    total_events += events.events();
    for (int o = 0; o < 3; ++o) {
      const double rel = std::abs(a[o].std - b[o].std) / b[o].std;
      worst = std::max(worst, rel);
      EXPECT_LT(rel, 1e-8) << net.outputs[o].name << " at " << rpm << " rpm: " << a[o].std << " vs "
                           << b[o].std;
    }
  }
  std::cout << "[ " << GetParam().name << " ] " << total_events
            << " events over 29 speeds; worst rel. difference of std " << worst << "\n";
  EXPECT_GT(total_events, 29) << "the case must switch regimes";
}

INSTANTIATE_TEST_SUITE_P(
    Cases, AgainstIntegrator,
    ::testing::Values(
        Case{"two_stage_spring",
             Dmf("spring: {breaks: [0.02], stiffness: [12732, 40000]}", "stiffness: 1e5", 300)},
        // A third of the paper's mean torque: the gap in the ground link rattles in the start
        // transient. (At 30 N·m it rattles on; the impacts then make the motion so sensitive
        // that the integrator at 1e-10 and at 1e-12 differ by 1e-3.)
        Case{"rattling_backlash", Dmf("stiffness: 12732", "stiffness: 1e5, backlash: 0.01", 100)},
        Case{"coulomb_stick_slip",
             Dmf("stiffness: 12732, friction: {law: coulomb, torque: 20, static: 25}",
                 "stiffness: 1e5", 300)}),
    [](const auto& info) { return std::string(info.param.name); });

// The closed-form finish (regime_bound.hpp) and the repeated forcing periods against walking
// every step to the window's end: the same statistics to rounding, and the shortcuts taken where
// the motion settles. Where the motion is sensitive to rounding — a step shorter by 1e-6
// changes the walked statistics by more than 1e-9 (DMF_arc low at 1100 rpm: by 2%, its gap
// rattles on chaotically) — no method defines the statistics better, so those speeds are
// counted, not compared.
TEST(EventDriven, ClosedFormFinishIsTheWalkedWindow) {
  struct Finish {
    const char* name;
    std::shared_ptr<const Model> model;
    const char* scenario;
    bool may_be_sensitive;
  };
  const std::vector<Finish> cases = {
      {"two_stage_spring",
       ModelFromText(
           Dmf("spring: {breaks: [0.02], stiffness: [12732, 40000]}", "stiffness: 1e5", 300)),
       "", false},
      {"rattling_backlash",
       ModelFromText(Dmf("stiffness: 12732", "stiffness: 1e5, backlash: 0.01", 100)), "", false},
      // Friction that holds at the higher speeds: the stuck regime is finished.
      {"coulomb_sticks",
       ModelFromText(Dmf("stiffness: 12732, friction: {law: coulomb, torque: 80, static: 100}",
                         "stiffness: 1e5", 300)),
       "", false},
      // The shipped model over its 9.3 s window: friction sliding every period.
      {"DMF_arc_low", ShippedModel("DMF_arc"), "low", true},
      {"DMF_arc_high", ShippedModel("DMF_arc"), "high", true}};
  for (const auto& c : cases) {
    const Model& model = *c.model;
    const std::vector<int> signals = {model.FindSignal("ps.torque"), model.FindSignal("g.torque")};
    const Network net = model.Assemble(model.ScenarioParameters(c.scenario).data(), signals);
    const double duration = model.protocol().duration_s;
    EventDrivenSolver finish(0.0, duration), walk(0.0, duration, false),
        shorter(0.0, duration, false, 1.0 - 1e-6);
    ASSERT_TRUE(finish.Prepare(net));
    ASSERT_TRUE(walk.Prepare(net));
    ASSERT_TRUE(shorter.Prepare(net));
    double worst = 0.0, latest = 0.0;
    int settled = 0, repeated = 0, sensitive = 0;
    const std::vector<double> speeds = SpeedGrid{600, 2000, 29}.Speeds();
    for (double rpm : speeds) {
      SignalStats a[2], b[2], d[2];
      finish.Compute(rpm, a);
      walk.Compute(rpm, b);
      shorter.Compute(rpm, d);
      EXPECT_EQ(walk.settled_at(), duration);
      EXPECT_EQ(walk.periods_repeated(), 0);
      if (std::abs(b[0].std - d[0].std) > 1e-9 * b[0].std ||
          std::abs(b[1].std - d[1].std) > 1e-9 * b[1].std) {
        ++sensitive;
        continue;
      }
      if (finish.settled_at() < duration) {
        ++settled;
        latest = std::max(latest, finish.settled_at());
      }
      if (finish.periods_repeated() > 0) ++repeated;
      for (int o = 0; o < 2; ++o)
        for (double rel : {std::abs(a[o].std - b[o].std) / b[o].std,
                           std::abs(a[o].mean - b[o].mean) / std::abs(b[o].mean)}) {
          worst = std::max(worst, rel);
          EXPECT_LT(rel, 1e-11) << c.name << " " << net.outputs[o].name << " at " << rpm;
        }
    }
    std::cout << "[ " << c.name << " ] of " << speeds.size() << " speeds: " << sensitive
              << " sensitive; stopped walking at " << settled << " (latest from " << latest
              << " s), by repeating periods at " << repeated
              << "; worst rel. difference to walking " << worst << "\n";
    EXPECT_GT(settled, 0) << c.name;
    if (!c.may_be_sensitive) {
      EXPECT_EQ(sensitive, 0) << c.name;
    }
  }
}

// Determinism: a batch of random designs of DMF_arc (on 15 speeds) gives the same bits on one
// thread and on two.
TEST(EventDriven, BatchIsTheSameOnAnyThreadCount) {
  ModelSpec spec = ShippedModel("DMF_arc")->spec();
  spec.speeds.points = 15;
  const auto model = Model::Compile(spec);
  const Evaluator evaluator(model, model->ScenarioParameters("low"), model->protocol(),
                            model->speeds());
  const auto& space = evaluator.design_space();
  std::vector<double> designs;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < space.size(); ++j)
      designs.push_back(space.lower[j] +
                        (space.upper[j] - space.lower[j]) * ((i * 7 + j * 3) % 10) / 9.0);
  std::vector<double> one, two;
  const auto s1 = evaluator.EvaluateBatch(designs, one, 1);
  const auto s2 = evaluator.EvaluateBatch(designs, two, 2);
  EXPECT_EQ(s1, s2);
  ASSERT_EQ(one.size(), two.size());
  for (std::size_t i = 0; i < one.size(); ++i) EXPECT_EQ(one[i], two[i]) << i;
}

}  // namespace
}  // namespace torsion
