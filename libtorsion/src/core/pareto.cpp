#include "torsion/pareto.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/hypervolume.hpp"

namespace torsion {

bool Dominates(const double* a, const double* b, int m) {
  bool better = false;
  for (int k = 0; k < m; ++k) {
    if (a[k] > b[k]) return false;
    if (a[k] < b[k]) better = true;
  }
  return better;
}

std::vector<std::vector<int>> NonDominatedSort(const std::vector<double>& f, int m,
                                               std::vector<int>& rank) {
  const int n = static_cast<int>(f.size() / m);
  auto row = [&](int i) { return &f[static_cast<std::size_t>(i) * m]; };
  std::vector<std::vector<int>> dominated(n);
  std::vector<int> count(n, 0);
  std::vector<std::vector<int>> fronts(1);
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      if (Dominates(row(i), row(j), m))
        dominated[i].push_back(j), ++count[j];
      else if (Dominates(row(j), row(i), m))
        dominated[j].push_back(i), ++count[i];
    }
  }
  for (int i = 0; i < n; ++i)
    if (count[i] == 0) fronts[0].push_back(i);
  rank.assign(n, 0);
  for (std::size_t r = 0; r < fronts.size() && !fronts[r].empty(); ++r) {
    std::vector<int> next;
    for (int i : fronts[r]) {
      rank[i] = static_cast<int>(r);
      for (int j : dominated[i])
        if (--count[j] == 0) next.push_back(j);
    }
    if (!next.empty()) fronts.push_back(std::move(next));
  }
  return fronts;
}

void CrowdingDistance(const std::vector<double>& f, int m, const std::vector<int>& front,
                      std::vector<double>& crowding) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  auto value = [&](int i, int k) { return f[static_cast<std::size_t>(i) * m + k]; };
  for (int i : front) crowding[i] = 0.0;
  if (front.size() <= 2) {
    for (int i : front) crowding[i] = kInf;
    return;
  }
  std::vector<int> order = front;
  for (int k = 0; k < m; ++k) {
    std::sort(order.begin(), order.end(), [&](int a, int b) {
      return value(a, k) < value(b, k) || (value(a, k) == value(b, k) && a < b);
    });
    const double lo = value(order.front(), k), hi = value(order.back(), k);
    crowding[order.front()] = crowding[order.back()] = kInf;
    if (!(hi > lo) || !std::isfinite(hi - lo)) continue;
    for (std::size_t j = 1; j + 1 < order.size(); ++j)
      crowding[order[j]] += (value(order[j + 1], k) - value(order[j - 1], k)) / (hi - lo);
  }
}

std::vector<int> NonDominated(const std::vector<double>& f, int m) {
  const int n = static_cast<int>(f.size() / m);
  std::vector<int> result;
  auto finite = [&](int i) {
    for (int k = 0; k < m; ++k)
      if (!std::isfinite(f[i * m + k])) return false;
    return true;
  };
  for (int i = 0; i < n; ++i) {
    if (!finite(i)) continue;
    bool dominated = false;
    for (int j = 0; j < n && !dominated; ++j) {
      if (j == i || !finite(j)) continue;
      bool all_le = true, some_lt = false, equal = true;
      for (int k = 0; k < m; ++k) {
        const double a = f[j * m + k], b = f[i * m + k];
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

std::vector<ParetoPoint> FinishedFront(const std::vector<ParetoPoint>& points) {
  if (points.empty()) return {};
  const int m = static_cast<int>(points.front().f.size());
  std::vector<double> f;
  for (const auto& p : points) f.insert(f.end(), p.f.begin(), p.f.end());
  std::vector<ParetoPoint> front;
  for (int i : NonDominated(f, m)) front.push_back(points[i]);
  std::sort(front.begin(), front.end(),
            [](const ParetoPoint& a, const ParetoPoint& b) { return a.f < b.f; });
  return front;
}

double FrontHypervolume(const std::vector<ParetoPoint>& front,
                        const std::vector<double>& reference) {
  if (reference.size() != 2) return 0.0;
  std::vector<double> f;
  for (const auto& p : front) f.insert(f.end(), p.f.begin(), p.f.begin() + 2);
  return Hypervolume2D(f, reference[0], reference[1]);
}

}  // namespace torsion
