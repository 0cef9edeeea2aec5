// NSGA-II on ZDT1–3 against the hypervolumes a reference NSGA-II with Deb's settings reaches,
// and the determinism contract.
#include "nsga2/nsga2.hpp"

#include <gtest/gtest.h>

#include <numeric>

#include "zdt_problems.hpp"

namespace torsion {
namespace {

struct ZdtCase {
  int which;
  double reference_100, reference_250;  // mean hypervolume of the reference NSGA-II
};

void PrintTo(const ZdtCase& c, std::ostream* os) { *os << "ZDT" << c.which; }

class ZdtHypervolume : public ::testing::TestWithParam<ZdtCase> {};

TEST_P(ZdtHypervolume, AtLeastTheReferenceAt100And250Generations) {
  const ZdtCase c = GetParam();
  const testing::Zdt problem(c.which);
  ParetoOptions options;
  options.population = 100;
  options.generations = 250;
  options.reference = {1.1, 1.1};
  double sum_100 = 0, sum_250 = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    options.seed = seed;
    const ParetoResult result = Nsga2().Optimize(problem, options);
    ASSERT_EQ(result.hypervolume.size(), 251u);
    sum_100 += result.hypervolume[100];
    sum_250 += result.hypervolume[250];
    EXPECT_EQ(result.evaluations, 100 * 251);
  }
  std::cout << "ZDT" << c.which << " mean hypervolume: " << sum_100 / 10 << " at 100, "
            << sum_250 / 10 << " at 250 generations\n";
  EXPECT_GE(sum_100 / 10, c.reference_100);
  EXPECT_GE(sum_250 / 10, c.reference_250);
}

INSTANTIATE_TEST_SUITE_P(Deb, ZdtHypervolume,
                         ::testing::Values(ZdtCase{1, 0.850, 0.869}, ZdtCase{2, 0.417, 0.536},
                                           ZdtCase{3, 1.301, 1.328}));

TEST(Nsga2, SameSeedSameFrontForAnyThreadCount) {
  const testing::Zdt problem(1);
  ParetoOptions options;
  options.generations = 30;
  options.seed = 42;
  options.threads = 1;
  const auto one = Nsga2().Optimize(problem, options);
  options.threads = 2;
  const auto two = Nsga2().Optimize(problem, options);
  ASSERT_EQ(one.front.size(), two.front.size());
  for (std::size_t i = 0; i < one.front.size(); ++i) {
    EXPECT_EQ(one.front[i].x, two.front[i].x);
    EXPECT_EQ(one.front[i].f, two.front[i].f);
  }
  options.seed = 43;
  const auto other = Nsga2().Optimize(problem, options);
  EXPECT_NE(other.front[0].x, one.front[0].x);
}

TEST(Nsga2, FrontIsNonDominatedAndInsideTheBounds) {
  const testing::Zdt problem(2, 10);
  ParetoOptions options;
  options.generations = 50;
  const auto result = Nsga2().Optimize(problem, options);
  for (const auto& p : result.front) {
    for (double x : p.x) EXPECT_TRUE(x >= 0 && x <= 1);
    for (const auto& q : result.front)
      EXPECT_FALSE(q.f[0] <= p.f[0] && q.f[1] <= p.f[1] && (q.f[0] < p.f[0] || q.f[1] < p.f[1]));
  }
}

TEST(Nsga2, ParetoFractionLimitsTheFirstFront) {
  const testing::Zdt problem(1, 10);
  ParetoOptions options;
  options.generations = 60;
  options.pareto_fraction = 0.35;
  const auto limited = Nsga2().Optimize(problem, options);
  options.pareto_fraction = 1.0;
  const auto full = Nsga2().Optimize(problem, options);
  // The survivors hold at most 35 first-front members each generation, so the final front (the
  // non-dominated survivors) is much smaller than with the whole population allowed on it.
  EXPECT_LE(10 * limited.front.size(), 7 * full.front.size());
  EXPECT_GE(full.front.size(), 90u);
}

TEST(ParetoOptions, DefaultsAreValidAndBadValuesNamed) {
  std::string error;
  EXPECT_TRUE(ParetoOptions().IsValid(&error));
  ParetoOptions bad;
  bad.population = 3;
  EXPECT_FALSE(bad.IsValid(&error));
  EXPECT_NE(error.find("population"), std::string::npos);
}

}  // namespace
}  // namespace torsion

namespace torsion {
namespace {

// ZDT1 whose evaluation fails where x1 > 0.8: such designs are data, not crashes.
class FailingZdt final : public Problem {
 public:
  int dimension() const override { return 10; }
  int objective_count() const override { return 2; }
  std::vector<double> lower() const override { return std::vector<double>(10, 0.0); }
  std::vector<double> upper() const override { return std::vector<double>(10, 1.0); }
  bool Evaluate(const double* x, double* f, Workspace* ws) const override {
    if (x[0] > 0.8) {
      f[0] = f[1] = std::nan("");
      return false;
    }
    return inner_.Evaluate(x, f, ws);
  }

 private:
  testing::Zdt inner_{1, 10};
};

TEST(Nsga2, FailedEvaluationsAreInfeasibleAndCounted) {
  ParetoOptions options;
  options.population = 40;
  options.generations = 30;
  const auto result = Nsga2().Optimize(FailingZdt(), options);
  EXPECT_GT(result.failed_evaluations, 0);
  EXPECT_LT(result.failed_evaluations, result.evaluations);
  ASSERT_FALSE(result.front.empty());
  for (const auto& p : result.front) {
    EXPECT_LE(p.x[0], 0.8);
    EXPECT_TRUE(std::isfinite(p.f[0]) && std::isfinite(p.f[1]));
  }
}

}  // namespace
}  // namespace torsion
