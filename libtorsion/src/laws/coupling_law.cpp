#include "torsion/coupling_law.hpp"

#include <algorithm>
#include <limits>

namespace torsion {
namespace {

struct Piece {
  double slope, offset, damping;
  bool operator==(const Piece& o) const {
    return slope == o.slope && offset == o.offset && damping == o.damping;
  }
};

// The regions of one side, from the contact point outwards: stage i spans d ∈ (x_{i−1}, x_i]
// of the deflection d = |x| − b/2 ≥ 0; `sign` is +1 for drive, −1 for coast.
void AddSide(const SpringStages& stages, double c, double half_gap, double sign,
             std::vector<Piece>& regions, std::vector<double>& edges) {
  double d0 = 0.0, torque0 = 0.0;  // the stage's start, and |S| there
  for (std::size_t i = 0; i < stages.stiffness.size(); ++i) {
    const double k = stages.stiffness[i];
    const double x0 = sign * (half_gap + d0);  // where the stage starts, in x
    regions.push_back({k, sign * torque0 - k * x0, c});
    if (i < stages.breaks.size()) {
      torque0 += k * (stages.breaks[i] - d0);
      d0 = stages.breaks[i];
      edges.push_back(sign * (half_gap + d0));
    }
  }
}

}  // namespace

ElasticLaw ElasticLaw::Make(const SpringStages& drive, const SpringStages& coast, double c,
                            double gap) {
  const double h = 0.5 * gap;
  // Left to right: coast stages outermost first, the gap, drive stages.
  std::vector<Piece> coast_regions, drive_regions;
  std::vector<double> coast_edges, drive_edges;
  AddSide(coast, c, h, -1.0, coast_regions, coast_edges);
  AddSide(drive, c, h, +1.0, drive_regions, drive_edges);
  std::vector<Piece> regions(coast_regions.rbegin(), coast_regions.rend());
  std::vector<double> edges(coast_edges.rbegin(), coast_edges.rend());
  edges.push_back(-h);
  if (h > 0) {
    regions.push_back({0.0, 0.0, 0.0});
    edges.push_back(h);
  }
  regions.insert(regions.end(), drive_regions.begin(), drive_regions.end());
  edges.insert(edges.end(), drive_edges.begin(), drive_edges.end());

  ElasticLaw law;
  for (std::size_t r = 0; r < regions.size(); ++r) {
    if (r > 0 && regions[r] == regions[r - 1]) continue;  // no kink: no edge
    if (r > 0) law.edges.push_back(edges[r - 1]);
    law.slope.push_back(regions[r].slope);
    law.offset.push_back(regions[r].offset);
    law.damping.push_back(regions[r].damping);
  }
  return law;
}

int ElasticLaw::Region(double x) const {
  return static_cast<int>(std::lower_bound(edges.begin(), edges.end(), x) - edges.begin());
}

double ElasticLaw::Energy(double x) const {
  // ∫ over [min(0, x), max(0, x)], region by region.
  const double lo = std::min(0.0, x), hi = std::max(0.0, x);
  const double inf = std::numeric_limits<double>::infinity();
  double energy = 0.0;
  for (int r = 0; r < regions(); ++r) {
    const double a = std::max(lo, r == 0 ? -inf : edges[r - 1]);
    const double b = std::min(hi, r == static_cast<int>(edges.size()) ? inf : edges[r]);
    if (b > a) energy += 0.5 * slope[r] * (b * b - a * a) + offset[r] * (b - a);
  }
  return x >= 0 ? energy : -energy;
}

}  // namespace torsion
