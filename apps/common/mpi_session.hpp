// MPI for the study programs: `mpirun -n N torsion-opt|torsion-gsa MODEL ...` runs the same
// program on N ranks. Every rank runs the (deterministic) search or sampler; each batch — a
// generation's children, the refinement's points, the sensitivity samples — is handed out in
// chunks on demand (an atomic counter on rank 0, so a rank that finishes early takes the next
// chunk) and every rank gets all results. Rank 0 alone prints and writes. Without MPI in the
// build, or with one rank, the session does nothing.
#pragma once

#include <memory>
#include <nlohmann/json.hpp>

#include "torsion/distributed.hpp"

namespace torsion::app {

class MpiSession {
 public:
  MpiSession(int* argc, char*** argv);
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;

  int rank() const { return rank_; }
  int ranks() const { return ranks_; }
  // What the program hands the plugins (their options' `ranks`); null with one process.
  Distributor* distributor() const;

  struct Impl;

 private:
  int rank_ = 0, ranks_ = 1;
  std::unique_ptr<Impl> impl_;
};

// The distributor's counts so far (collective); empty without one.
Distributor::Stats DistributionSnapshot(Distributor* ranks);
// What the ranks did since `since`, for summary.json: {"ranks", "items_per_rank" (designs of
// batches, points of refinements), "busy_s_per_rank", "communication_s", "idle_fraction"};
// null without a distributor. Collective.
nlohmann::ordered_json ProcessReport(Distributor* ranks, const Distributor::Stats& since);

}  // namespace torsion::app
