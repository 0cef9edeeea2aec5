// Hypervolume indicator of a set of points (all objectives minimized) with respect to a
// reference point: the measure of the region they dominate inside the reference box.
#pragma once

#include <vector>

namespace torsion {

// Exact 2-D hypervolume by one sweep over the points sorted by the first objective.
// points: row-major n × 2. Points not strictly better than `reference` in both count nothing.
double Hypervolume2D(const std::vector<double>& points, double reference_x, double reference_y);

}  // namespace torsion
