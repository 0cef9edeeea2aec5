// Saltelli/Jansen estimates against the Ishigami function's analytic indices.
#include "sobol/sobol.hpp"

#include <gtest/gtest.h>

#include "analytic_functions.hpp"

namespace torsion {
namespace {

TEST(Sobol, IshigamiTotalIndicesLieInTheBootstrapInterval) {
  const testing::Ishigami f;
  SensitivityOptions o;
  o.distribution = SensitivityOptions::Distribution::kUniform;
  o.samples = 8192;
  o.bootstrap = 300;
  const auto r = SobolIndices().Analyze(f, o);
  const std::vector<double> total = {0.5576, 0.4424, 0.2437}, first = {0.3139, 0.4424, 0.0};
  for (int i = 0; i < 3; ++i) {
    std::cout << "x" << i + 1 << ": total " << r.total[0][i] << " [" << r.total_low[0][i] << ", "
              << r.total_high[0][i] << "], first " << r.first[0][i] << "\n";
    EXPECT_LE(r.total_low[0][i], total[i]);
    EXPECT_GE(r.total_high[0][i], total[i]);
    EXPECT_NEAR(r.total[0][i], total[i], 0.02);
    EXPECT_NEAR(r.first[0][i], first[i], 0.03);
  }
  EXPECT_EQ(r.evaluations, 8192 * 5);
}

TEST(Sobol, AgreesWithTheAnalyticProductFunction) {
  const testing::ExpSum f({0.5, 2.0, -1.0}, {1.0, 0.5, 2.0});
  SensitivityOptions o;
  o.samples = 16384;
  o.bootstrap = 0;
  const auto r = SobolIndices().Analyze(f, o);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(r.total[0][i], f.Total(i, 0.1), 0.01) << i;
}

TEST(Sobol, SameSeedSameIntervals) {
  const testing::Ishigami f;
  SensitivityOptions o;
  o.distribution = SensitivityOptions::Distribution::kUniform;
  o.samples = 512;
  o.threads = 1;
  const auto a = SobolIndices().Analyze(f, o);
  o.threads = 2;
  const auto b = SobolIndices().Analyze(f, o);
  EXPECT_EQ(a.total, b.total);
  EXPECT_EQ(a.total_low, b.total_low);
}

}  // namespace
}  // namespace torsion

namespace torsion {
namespace {

// Ishigami that fails on part of the domain.
class FailingIshigami final : public Problem {
 public:
  int dimension() const override { return 3; }
  int objective_count() const override { return 1; }
  std::vector<double> lower() const override { return inner_.lower(); }
  std::vector<double> upper() const override { return inner_.upper(); }
  bool Evaluate(const double* x, double* f, Workspace* ws) const override {
    if (x[0] > 3.0) return false;
    return inner_.Evaluate(x, f, ws);
  }

 private:
  testing::Ishigami inner_;
};

TEST(Sobol, FailedEvaluationsAreCountedAndTheirRowsLeftOut) {
  SensitivityOptions o;
  o.distribution = SensitivityOptions::Distribution::kUniform;
  o.samples = 1024;
  const auto r = SobolIndices().Analyze(FailingIshigami(), o);
  EXPECT_GT(r.failed_evaluations, 0);
  ASSERT_FALSE(r.warnings.empty());
  EXPECT_TRUE(std::isfinite(r.total[0][0]));
}

}  // namespace
}  // namespace torsion
