#include "torsion/quadrature.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace torsion {
namespace {

double Expect(const QuadratureRule& rule, double (*g)(double)) {
  double sum = 0;
  for (std::size_t l = 0; l < rule.nodes.size(); ++l) sum += rule.weights[l] * g(rule.nodes[l]);
  return sum;
}

TEST(Quadrature, GaussHermiteMomentsOfTheStandardNormal) {
  const QuadratureRule rule = GaussHermite(5);  // exact to degree 9
  EXPECT_NEAR(Expect(rule, [](double) { return 1.0; }), 1.0, 1e-14);
  EXPECT_NEAR(Expect(rule, [](double x) { return x * x; }), 1.0, 1e-13);
  EXPECT_NEAR(Expect(rule, [](double x) { return std::pow(x, 4); }), 3.0, 1e-12);
  EXPECT_NEAR(Expect(rule, [](double x) { return std::pow(x, 8); }), 105.0, 1e-10);
  EXPECT_NEAR(Expect(rule, [](double x) { return std::pow(x, 7); }), 0.0, 1e-10);
}

TEST(Quadrature, GaussLegendreUniformMomentsAndComposite) {
  const QuadratureRule rule = GaussLegendre(3, 2.0, 4.0);  // E[x^5] for U(2, 4) = (4^6 − 2^6)/12
  EXPECT_NEAR(Expect(rule, [](double x) { return std::pow(x, 5); }), (4096.0 - 64.0) / 12.0, 1e-9);
  const QuadratureRule split = GaussLegendre(1, 0.0, 1.0, 2);  // midpoints 0.25, 0.75
  EXPECT_DOUBLE_EQ(split.nodes[0], 0.25);
  EXPECT_DOUBLE_EQ(split.nodes[1], 0.75);
  EXPECT_DOUBLE_EQ(split.weights[0], 0.5);
}

}  // namespace
}  // namespace torsion
