// M-DRM on functions with known total indices.
#include "mdrm/mdrm.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "analytic_functions.hpp"

namespace torsion {
namespace {

const std::vector<double> kA = {0, 1, 4.5, 9, 99, 99, 99, 99};

SensitivityOptions Uniform(int points, int intervals) {
  SensitivityOptions o;
  o.distribution = SensitivityOptions::Distribution::kUniform;
  o.points = points;
  o.intervals = intervals;
  o.cut_point.assign(kA.size(), 0.3);  // g_1 vanishes at the midpoint 0.5
  return o;
}

TEST(Mdrm, SobolGPublishedIndices) {
  const testing::SobolG g(kA);
  const std::vector<double> published = {0.7871, 0.2422, 0.0343, 0.0105};
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(g.Total(i), published[i], 5e-5);
  const auto r = Mdrm().Analyze(g, Uniform(2, 2));  // exact: g is linear on each half
  for (int i = 0; i < 8; ++i) EXPECT_NEAR(r.total[0][i], g.Total(i), 1e-12) << i;
  EXPECT_EQ(r.evaluations, 8 * 4 + 1);
}

TEST(Mdrm, SobolGConvergesAsThePointsGrow) {
  const testing::SobolG g(kA);
  double previous = INFINITY;
  for (int points : {3, 5, 9, 17, 33}) {
    const auto r = Mdrm().Analyze(g, Uniform(points, 1));
    double error = 0;
    for (int i = 0; i < 8; ++i) error = std::max(error, std::abs(r.total[0][i] - g.Total(i)));
    EXPECT_LT(error, previous) << points;
    previous = error;
    EXPECT_EQ(r.evaluations, 8 * points + 1);
  }
  EXPECT_LT(previous, 2e-3);
}

TEST(Mdrm, NormalInputsOnAProductFunction) {
  const testing::ExpSum f({0.5, 2.0, -1.0}, {1.0, 0.5, 2.0});
  SensitivityOptions o;
  o.points = 9;
  const auto r = Mdrm().Analyze(f, o);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(r.total[0][i], f.Total(i, 0.1), 1e-9) << i;
}

TEST(Mdrm, DegenerateCutPointIsReportedNotComputed) {
  const testing::SobolG g(kA);
  SensitivityOptions o = Uniform(5, 1);
  o.cut_point.clear();  // the midpoints: g_1(0.5) = 0, so F(c) = 0
  const auto r = Mdrm().Analyze(g, o);
  ASSERT_FALSE(r.warnings.empty());
  EXPECT_NE(r.warnings[0].find("degenerate"), std::string::npos) << r.warnings[0];
  EXPECT_TRUE(std::isnan(r.total[0][0]));
}

}  // namespace
}  // namespace torsion

namespace torsion {
namespace {

class FailingG final : public Problem {
 public:
  int dimension() const override { return 2; }
  int objective_count() const override { return 1; }
  std::vector<double> lower() const override { return {0, 0}; }
  std::vector<double> upper() const override { return {1, 1}; }
  bool Evaluate(const double* x, double* f, Workspace*) const override {
    f[0] = 1 + x[0] + x[1];
    return x[1] < 0.9;
  }
};

TEST(Mdrm, FailedEvaluationsAreReported) {
  SensitivityOptions o;
  o.distribution = SensitivityOptions::Distribution::kUniform;
  const auto r = Mdrm().Analyze(FailingG(), o);
  EXPECT_GT(r.failed_evaluations, 0);
  ASSERT_FALSE(r.warnings.empty());
  EXPECT_TRUE(std::isnan(r.total[0][0]));
}

}  // namespace
}  // namespace torsion
