// Pareto tools against small fronts worked out by hand.
#include "torsion/pareto.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace torsion {
namespace {

TEST(Pareto, DominanceNeedsOneStrictImprovement) {
  const double a[] = {1, 2}, b[] = {1, 3}, c[] = {0, 4};
  EXPECT_TRUE(Dominates(a, b, 2));
  EXPECT_FALSE(Dominates(b, a, 2));
  EXPECT_FALSE(Dominates(a, a, 2));
  EXPECT_FALSE(Dominates(a, c, 2));
  EXPECT_FALSE(Dominates(c, a, 2));
}

TEST(Pareto, NonDominatedSortRanksFrontByFront) {
  // Rows: (1,4) (2,2) (4,1) on the first front; (3,3) dominated by (2,2); (4,4) by all three.
  const std::vector<double> f = {1, 4, 3, 3, 2, 2, 4, 4, 4, 1};
  std::vector<int> rank;
  const auto fronts = NonDominatedSort(f, 2, rank);
  ASSERT_EQ(fronts.size(), 3u);
  EXPECT_EQ(fronts[0], (std::vector<int>{0, 2, 4}));
  EXPECT_EQ(fronts[1], (std::vector<int>{1}));
  EXPECT_EQ(fronts[2], (std::vector<int>{3}));
  EXPECT_EQ(rank, (std::vector<int>{0, 1, 0, 2, 0}));
}

TEST(Pareto, CrowdingDistanceOfAStaircase) {
  // (0,3) (1,2) (3,1) (4,0): ends infinite; (1,2): (3−0)/4 + (3−1)/3; (3,1): (4−1)/4 + (2−0)/3.
  const std::vector<double> f = {0, 3, 1, 2, 3, 1, 4, 0};
  std::vector<double> crowding(4, -1.0);
  CrowdingDistance(f, 2, {0, 1, 2, 3}, crowding);
  EXPECT_TRUE(std::isinf(crowding[0]));
  EXPECT_TRUE(std::isinf(crowding[3]));
  EXPECT_DOUBLE_EQ(crowding[1], 3.0 / 4 + 2.0 / 3);
  EXPECT_DOUBLE_EQ(crowding[2], 3.0 / 4 + 2.0 / 3);
}

TEST(Pareto, NonDominatedKeepsFirstOfDuplicatesAndSkipsNonFinite) {
  const std::vector<double> p = {1, 2, 2, 1, 1, 2, 2, 2, INFINITY, 0};
  EXPECT_EQ(NonDominated(p, 2), (std::vector<int>{0, 1}));
}

TEST(Pareto, FinishedFrontIsNonDominatedDistinctAndSorted) {
  const std::vector<ParetoPoint> points = {
      {{1}, {2, 1}, false}, {{2}, {1, 2}, true}, {{3}, {2, 2}, false}, {{4}, {1, 2}, false}};
  const auto front = FinishedFront(points);
  ASSERT_EQ(front.size(), 2u);
  EXPECT_EQ(front[0].x, std::vector<double>{2});  // (1,2), its first occurrence
  EXPECT_TRUE(front[0].refined);
  EXPECT_EQ(front[1].x, std::vector<double>{1});
}

TEST(Pareto, FrontHypervolumeUsesTheFirstTwoObjectives) {
  const std::vector<ParetoPoint> front = {
      {{}, {1, 3, 9}, false}, {{}, {2, 2, 9}, false}, {{}, {3, 1, 9}, false}};
  EXPECT_DOUBLE_EQ(FrontHypervolume(front, {4, 4}), 6.0);
  EXPECT_EQ(FrontHypervolume(front, {}), 0.0);
}

}  // namespace
}  // namespace torsion
