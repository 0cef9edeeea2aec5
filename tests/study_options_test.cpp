// The option structs hold every default and limit: the defaults are valid, and a violation names
// the field (which is the model file's key) and the constraint.
#include "torsion/study_options.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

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
  EXPECT_THAT(error, HasSubstr("SolverOptions::integrator_tolerance = 1"));

  Protocol steady;
  steady.kind = Protocol::Kind::kSteady;
  steady.duration_s = -1;  // not read by a steady protocol
  EXPECT_FALSE(steady.Check());

  EXPECT_EQ((SpeedGrid{600, 2000, 1}.Check()->field), "points");
  EXPECT_EQ((SpeedGrid{600, 600, 5}.Check()->field), "to");
  EXPECT_EQ((SpeedGrid{0, 600, 5}.Check()->field), "from");
}

}  // namespace
}  // namespace torsion
