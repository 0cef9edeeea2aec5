// The option structs hold every default and limit: the defaults are valid, and a violation names
// the field (which is the model file's key) and the constraint.
#include "torsion/study_options.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <type_traits>

#include "torsion/protocol.hpp"
#include "torsion/response_solver.hpp"
#include "torsion/speed_grid.hpp"

namespace torsion {
namespace {

using ::testing::HasSubstr;

TEST(StudyOptions, DefaultOptionsAreValid) {
  EXPECT_FALSE(ParetoOptions().Check());
  EXPECT_FALSE(RefineOptions().Check());
  EXPECT_FALSE(SensitivityOptions().Check());
  EXPECT_FALSE(SolverOptions().Check());
  EXPECT_FALSE(Protocol().Check());
  EXPECT_FALSE(SpeedGrid().Check());
}

TEST(StudyOptions, AViolationNamesTheFieldAndTheConstraint) {
  ParetoOptions pareto;
  pareto.population = 5;
  ASSERT_TRUE(pareto.Check());
  EXPECT_EQ(pareto.Check()->field, "population");
  std::string error;
  EXPECT_FALSE(pareto.IsValid(&error));
  EXPECT_EQ(error,
            "ParetoOptions::population = 5. Violated constraint: population even and 4 <= "
            "population <= 100000");

  pareto.population = 100000;
  pareto.generations = 100000;
  EXPECT_THAT(pareto.Check()->constraint, HasSubstr("1e9 evaluations"));

  SensitivityOptions sensitivity;
  sensitivity.cov = 1.0;
  EXPECT_EQ(sensitivity.Check()->field, "cov");

  SolverOptions solver;
  solver.integrator_tolerance = 1.0;
  solver.method = TransientMethod::kExact;
  EXPECT_FALSE(solver.Check());  // the exact solver does not read it
  solver.method = TransientMethod::kIntegrator;
  EXPECT_FALSE(solver.IsValid(&error));
  EXPECT_THAT(error, HasSubstr("SolverOptions::tolerance = 1"));

  Protocol steady;
  steady.kind = Protocol::Kind::kSteady;
  steady.duration_s = -1;  // not read by a steady protocol
  EXPECT_FALSE(steady.Check());

  EXPECT_EQ((SpeedGrid{600, 2000, 1}.Check()->field), "points");
  EXPECT_EQ((SpeedGrid{600, 600, 5}.Check()->field), "to");
  EXPECT_EQ((SpeedGrid{0, 600, 5}.Check()->field), "from");
}

TEST(StudyOptions, ADomainSaysItsConstraintAndHoldsNoNaN) {
  EXPECT_EQ(Domain::Closed(4, 100000).Even().Constraint("population"),
            "population even and 4 <= population <= 100000");
  EXPECT_EQ(Domain::Closed(0, 1).OpenBelow().OpenAbove().Constraint("cov"), "0 < cov < 1");
  EXPECT_EQ(Domain::Above(0).Constraint("eta"), "eta > 0");
  EXPECT_EQ(Domain::AtMost(1).Constraint("p"), "p <= 1");
  EXPECT_EQ(Domain::Closed(0, 1.5e-3).Constraint("x"), "0 <= x <= 0.0015");
  EXPECT_TRUE(Domain::Closed(4, 100000).Even().Contains(100000));
  EXPECT_FALSE(Domain::Closed(4, 100000).Even().Contains(7));
  EXPECT_FALSE(Domain::Closed(0, 1).OpenBelow().Contains(0));
  EXPECT_TRUE(Domain::Closed(0, 1).OpenBelow().Contains(1));
  for (const Domain& d : {Domain::Any(), Domain::AtLeast(0), Domain::AtMost(0)})
    EXPECT_FALSE(d.Contains(std::nan(""))) << d.Constraint("x");
}

TEST(StudyOptions, EveryDeclaredDomainIsChecked) {
  // A NaN in any numeric field is refused, naming that field.
  int numeric = 0;
  ParetoOptions defaults;
  ParetoOptions::Fields(defaults, [&](auto& value, const OptionInfo& info) {
    using V = std::decay_t<decltype(value)>;
    if constexpr (std::is_floating_point_v<V>) {
      ParetoOptions bad;
      ParetoOptions::Fields(bad, [&](auto& field, const OptionInfo& other) {
        if constexpr (std::is_floating_point_v<std::decay_t<decltype(field)>>)
          if (std::string(other.key) == info.key) field = std::nan("");
      });
      ASSERT_TRUE(bad.Check()) << info.key;
      EXPECT_EQ(bad.Check()->field, info.key);
      ++numeric;
    }
  });
  EXPECT_EQ(numeric, 5);
}

}  // namespace
}  // namespace torsion
