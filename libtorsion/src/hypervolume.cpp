#include "torsion/hypervolume.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace torsion {

double Hypervolume2D(const std::vector<double>& points, double reference_x, double reference_y) {
  const int n = static_cast<int>(points.size() / 2);
  std::vector<int> order;
  for (int i = 0; i < n; ++i)
    if (points[2 * i] < reference_x && points[2 * i + 1] < reference_y) order.push_back(i);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    return points[2 * a] < points[2 * b] ||
           (points[2 * a] == points[2 * b] && points[2 * a + 1] < points[2 * b + 1]);
  });
  double volume = 0.0, ceiling = reference_y;
  for (int i : order) {
    const double y = points[2 * i + 1];
    if (y >= ceiling) continue;  // dominated by a point already swept
    volume += (reference_x - points[2 * i]) * (ceiling - y);
    ceiling = y;
  }
  return volume;
}

std::vector<int> NonDominated(const std::vector<double>& points, int m) {
  const int n = static_cast<int>(points.size() / m);
  std::vector<int> result;
  auto finite = [&](int i) {
    for (int k = 0; k < m; ++k)
      if (!std::isfinite(points[i * m + k])) return false;
    return true;
  };
  for (int i = 0; i < n; ++i) {
    if (!finite(i)) continue;
    bool dominated = false;
    for (int j = 0; j < n && !dominated; ++j) {
      if (j == i || !finite(j)) continue;
      bool all_le = true, some_lt = false, equal = true;
      for (int k = 0; k < m; ++k) {
        const double a = points[j * m + k], b = points[i * m + k];
        all_le = all_le && a <= b;
        some_lt = some_lt || a < b;
        equal = equal && a == b;
      }
      dominated = (all_le && some_lt) || (equal && j < i);
    }
    if (!dominated) result.push_back(i);
  }
  return result;
}

}  // namespace torsion
