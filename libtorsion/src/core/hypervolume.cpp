#include "core/hypervolume.hpp"

#include <algorithm>
#include <cmath>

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

}  // namespace torsion
