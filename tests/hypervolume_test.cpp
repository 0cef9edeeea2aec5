#include "core/hypervolume.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace torsion {
namespace {

TEST(Hypervolume2D, StaircaseByHand) {
  // Points (1,3), (2,2), (3,1) w.r.t. (4,4): strips 3·1 + 2·1 + 1·1 = 6.
  EXPECT_DOUBLE_EQ(Hypervolume2D({1, 3, 2, 2, 3, 1}, 4, 4), 6.0);
  // Dominated and outside points add nothing.
  EXPECT_DOUBLE_EQ(Hypervolume2D({1, 3, 2, 2, 3, 1, 3, 3, 5, 0}, 4, 4), 6.0);
  EXPECT_DOUBLE_EQ(Hypervolume2D({}, 1, 1), 0.0);
}

TEST(Hypervolume2D, DenseZdt1FrontApproachesTheKnownValue) {
  // True ZDT1 front f2 = 1 − √f1: hypervolume w.r.t. (1.1, 1.1) is 1.21 − 1/3 ≈ 0.8767.
  std::vector<double> points;
  for (int i = 0; i <= 100000; ++i) {
    const double f1 = i / 100000.0;
    points.push_back(f1);
    points.push_back(1 - std::sqrt(f1));
  }
  EXPECT_NEAR(Hypervolume2D(points, 1.1, 1.1), 1.21 - 1.0 / 3.0, 1e-4);
}

}  // namespace
}  // namespace torsion
