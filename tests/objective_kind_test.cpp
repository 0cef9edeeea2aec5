// The objective kinds (objective_kind.hpp), each through the registry: its terms sum to its
// value (known answers), and its Jacobian is the terms' derivative.
#include "torsion/objective_kind.hpp"

#include <gtest/gtest.h>

#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace torsion {
namespace {

const ObjectiveKind& Kind(const std::string& key) {
  for (const ObjectiveKind* kind : ObjectiveKinds())
    if (key == kind->key()) return *kind;
  throw std::runtime_error("no objective kind '" + key + "'");
}

TEST(ObjectiveKinds, KeysAreDistinctAndListed) {
  std::set<std::string> keys;
  for (const ObjectiveKind* kind : ObjectiveKinds()) EXPECT_TRUE(keys.insert(kind->key()).second);
  EXPECT_EQ(keys, (std::set<std::string>{"std_of", "sum_of"}));
  EXPECT_EQ(ObjectiveKindList(), "'std_of' (a signal) or 'sum_of' (parameters)");
}

// ∫ std dn by the trapezoid rule over 1000, 1100, 1200 rpm (weights 50, 100, 50) of stds 1, 2, 3,
// read every second entry of a grid of two signals: 50 + 200 + 150 = 400.
TEST(ObjectiveKinds, StdOverSpeedsIsItsTrapezoidSum) {
  const ObjectiveKind& kind = Kind("std_of");
  const std::vector<double> weights = {50, 100, 50};
  const std::vector<SignalStats> grid = {{9, 1}, {9, 99}, {9, 2}, {9, 99}, {9, 3}, {9, 99}};
  const std::vector<double> params = {0.5, 0.25};
  ObjectiveInputs in;
  in.params = params.data();
  in.design_size = 2;
  in.weights = &weights;
  in.grid = grid.data();
  in.stride = 2;
  EXPECT_FALSE(kind.linear());
  ASSERT_EQ(kind.TermCount(in), 3);
  EXPECT_DOUBLE_EQ(kind.Value(in), 400.0);
  std::vector<double> terms(3);
  kind.Terms(in, 4.0, terms.data());
  EXPECT_EQ(terms, (std::vector<double>{12.5, 50.0, 37.5}));
  // ∂std_i/∂x_j given by the solver; the terms' Jacobian is weight/divisor times it.
  const std::vector<double> std_derivatives = {1, 2, 3, 4, 5, 6};
  std::vector<double> jacobian(6, 0.0);
  kind.TermsJacobian(in, 4.0, std_derivatives.data(), terms.data(), jacobian.data());
  EXPECT_EQ(terms, (std::vector<double>{12.5, 50.0, 37.5}));
  EXPECT_EQ(jacobian, (std::vector<double>{12.5, 25.0, 75.0, 100.0, 62.5, 75.0}));
}

// J_p + J_s + J_t over J_max, J_t a fixed parameter (not a design column): 13.5 over 4.5 = 3.
TEST(ObjectiveKinds, SumOfParametersIsItsSumAndLinear) {
  const ObjectiveKind& kind = Kind("sum_of");
  const std::vector<double> params = {1.5, 4.0, 8.0};  // J_p, J_s (design), J_t (fixed)
  const std::vector<int> parameters = {0, 1, 2};
  ObjectiveInputs in;
  in.params = params.data();
  in.design_size = 2;
  in.parameters = &parameters;
  EXPECT_TRUE(kind.linear());
  ASSERT_EQ(kind.TermCount(in), 3);
  EXPECT_DOUBLE_EQ(kind.Value(in), 13.5);
  std::vector<double> terms(3), jacobian(6, 0.0);
  kind.TermsJacobian(in, 4.5, nullptr, terms.data(), jacobian.data());
  double sum = 0.0;
  for (double t : terms) sum += t;
  EXPECT_DOUBLE_EQ(sum, 3.0);
  // Each term's derivative: 1/4.5 along its own design parameter, nothing for the fixed one.
  EXPECT_EQ(jacobian, (std::vector<double>{1 / 4.5, 0, 0, 1 / 4.5, 0, 0}));
  std::vector<double> plain(3);
  kind.Terms(in, 4.5, plain.data());
  EXPECT_EQ(plain, terms);
}

}  // namespace
}  // namespace torsion
