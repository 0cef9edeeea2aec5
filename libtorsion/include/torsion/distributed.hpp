/// @file
/// Spreading a loop of independent items over processes (MPI ranks, apps/common/mpi_session).
/// Every process runs the same algorithm on the same data (the searches and samplers are
/// deterministic), so every process reaches the same loops in the same order; a Distributor
/// hands the items of each loop out and gives every process all the results. Which process
/// computed an item never changes it, so results do not depend on the process count. A program
/// hands its Distributor to the plugins in their options (`ranks`, beside `threads`, as pagmo2
/// hands an algorithm its batch evaluator); without one (null) this process computes everything.
#pragma once

#include <functional>
#include <vector>

namespace torsion {

/// The processes a batch of evaluations is spread over (MPI, or this one alone).
class Distributor {
 public:
  virtual ~Distributor() = default;
  /// How many processes.
  virtual int ranks() const = 0;
  /// This process's index, 0 … ranks() − 1.
  virtual int rank() const = 0;
  /// Items [0, count), each with `width` doubles of results: compute(begin, end, out) fills
  /// out[(i − begin)·width …] for the items of one chunk. On return `results` (count × width)
  /// holds every item's results, bit for bit as computed, on every process.
  virtual void For(int count, int width,
                   const std::function<void(int begin, int end, double* out)>& compute,
                   double* results) = 0;
  /// True on every process if `flag` is true on any (a stop request, collectively).
  virtual bool Any(bool flag) = 0;

  /// What the loops so far cost, per process (collective: every process calls it).
  struct Stats {
    std::vector<long> items;     ///< items computed, per rank
    std::vector<double> busy_s;  ///< time computing them, per rank
    double communication_s = 0;  ///< rank 0's time in MPI (handing out, gathering)
    double loops_s = 0;          ///< rank 0's time inside For()
  };
  /// The loops' costs so far, per process (collective).
  virtual Stats Gather() = 0;
};

}  // namespace torsion
