/// @file
/// Pareto tools shared by the search (NSGA-II), the refinement, the hypervolume and torsion-opt:
/// dominance, non-dominated sorting, crowding distance and the finished front. All objectives
/// are minimized; objective vectors are rows of a row-major matrix with m columns.
#pragma once

#include <limits>
#include <vector>

namespace torsion {

/// A point of a Pareto front: a design and its objectives.
struct ParetoPoint {
  std::vector<double> x;  ///< design
  std::vector<double> f;  ///< objectives
  bool refined = false;   ///< found or improved by the local refinement
  /// Refined points: the first-order optimality residual of the local solve that found them
  /// (projected gradient × range / objective, CeresRefiner); NaN otherwise.
  double optimality = std::numeric_limits<double>::quiet_NaN();
};

/// a is no worse than b in every objective and better in one.
bool Dominates(const double* a, const double* b, int m);

/// Fast non-dominated sort (Deb et al. 2002): fronts of row indices, the first front first;
/// rank[i] is the front of row i.
std::vector<std::vector<int>> NonDominatedSort(const std::vector<double>& f, int m,
                                               std::vector<int>& rank);

/// Crowding distance of the rows of one front, written to crowding[row]; the boundary rows of
/// every objective (and every row of a front of one or two) get +inf.
void CrowdingDistance(const std::vector<double>& f, int m, const std::vector<int>& front,
                      std::vector<double>& crowding);

/// Indices of the non-dominated rows; rows with a non-finite value are never non-dominated.
/// Duplicates keep their first occurrence.
std::vector<int> NonDominated(const std::vector<double>& f, int m);

/// The front as reported: the non-dominated, distinct points, sorted by their objectives.
std::vector<ParetoPoint> FinishedFront(const std::vector<ParetoPoint>& points);

/// Exact 2-D hypervolume of the first two objectives of a front w.r.t. `reference`; 0 unless
/// the reference has two values.
double FrontHypervolume(const std::vector<ParetoPoint>& front,
                        const std::vector<double>& reference);

}  // namespace torsion
