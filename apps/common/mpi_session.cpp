#include "mpi_session.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <numeric>

#include "app_support.hpp"

#ifdef TORSION_WITH_MPI
#include <mpi.h>
#endif

namespace torsion::app {

#ifdef TORSION_WITH_MPI

// Chunks on demand from a counter on rank 0 (MPI_Fetch_and_op in one passive-target epoch);
// results combined by a bitwise OR of the doubles' bits, each item's bits coming from exactly
// one rank (the others contribute zeros), so every rank gets them exactly.
class MpiDistributor final : public Distributor {
 public:
  MpiDistributor(int rank, int ranks) : rank_(rank), ranks_(ranks) {
    MPI_Win_allocate(rank == 0 ? sizeof(long) : 0, sizeof(long), MPI_INFO_NULL, MPI_COMM_WORLD,
                     &counter_base_, &window_);
    if (rank == 0) *counter_base_ = 0;
    MPI_Barrier(MPI_COMM_WORLD);
    MPI_Win_lock_all(0, window_);
  }
  ~MpiDistributor() override {
    MPI_Win_unlock_all(window_);
    MPI_Win_free(&window_);
  }
  int ranks() const override { return ranks_; }
  int rank() const override { return rank_; }

  void For(int count, int width,
           const std::function<void(int begin, int end, double* out)>& compute,
           double* results) override {
    const double start = MPI_Wtime();
    // About eight chunks per rank: small enough to balance uneven costs, large enough that
    // fetching one costs nothing beside it.
    const int chunk = std::max(1, count / (8 * ranks_));
    const long chunks = (count + chunk - 1) / chunk;
    std::vector<std::uint64_t> mine(static_cast<std::size_t>(count) * width, 0);
    std::vector<double> out;
    double communication = 0;
    for (;;) {
      const double asked = MPI_Wtime();
      const long one = 1;
      long next = 0;
      MPI_Fetch_and_op(&one, &next, MPI_LONG, 0, 0, MPI_SUM, window_);
      MPI_Win_flush(0, window_);
      communication += MPI_Wtime() - asked;
      const long index = next - base_;
      if (index >= chunks) break;
      const int begin = static_cast<int>(index * chunk);
      const int end = std::min(count, begin + chunk);
      out.assign(static_cast<std::size_t>(end - begin) * width, 0.0);
      const double busy = MPI_Wtime();
      compute(begin, end, out.data());
      busy_s_ += MPI_Wtime() - busy;
      items_ += end - begin;
      std::memcpy(&mine[static_cast<std::size_t>(begin) * width], out.data(),
                  out.size() * sizeof(double));
    }
    // Every rank takes exactly one number past the last chunk: the next loop starts there.
    base_ += chunks + ranks_;
    const double gather = MPI_Wtime();
    static_assert(sizeof(double) == sizeof(std::uint64_t));
    std::vector<std::uint64_t> all(mine.size());
    MPI_Allreduce(mine.data(), all.data(), static_cast<int>(all.size()), MPI_UINT64_T, MPI_BOR,
                  MPI_COMM_WORLD);
    std::memcpy(results, all.data(), all.size() * sizeof(double));
    communication_s_ += communication + MPI_Wtime() - gather;
    loops_s_ += MPI_Wtime() - start;
  }

  bool Any(bool flag) override {
    int local = flag ? 1 : 0, any = 0;
    MPI_Allreduce(&local, &any, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
    return any != 0;
  }

  Stats Gather() override {
    Stats stats;
    stats.items.resize(ranks_);
    stats.busy_s.resize(ranks_);
    MPI_Allgather(&items_, 1, MPI_LONG, stats.items.data(), 1, MPI_LONG, MPI_COMM_WORLD);
    MPI_Allgather(&busy_s_, 1, MPI_DOUBLE, stats.busy_s.data(), 1, MPI_DOUBLE, MPI_COMM_WORLD);
    double shared[2] = {communication_s_, loops_s_};
    MPI_Bcast(shared, 2, MPI_DOUBLE, 0, MPI_COMM_WORLD);
    stats.communication_s = shared[0];
    stats.loops_s = shared[1];
    return stats;
  }

 private:
  int rank_, ranks_;
  MPI_Win window_;
  long* counter_base_ = nullptr;
  long base_ = 0;
  long items_ = 0;
  double busy_s_ = 0, communication_s_ = 0, loops_s_ = 0;
};

struct MpiSession::Impl {
  bool initialized = false;
  std::unique_ptr<MpiDistributor> distributor;
};

namespace {
// Started by mpirun/mpiexec (Open MPI, or a PMI-based launcher such as Slurm's srun)? A program
// started alone is one process: MPI_Init would only spawn Open MPI's singleton daemon, which
// costs about 0.4 s of start-up.
bool LaunchedByMpi() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"})
    if (std::getenv(name)) return true;
  return false;
}
}  // namespace

MpiSession::MpiSession(int* argc, char*** argv) : impl_(std::make_unique<Impl>()) {
  if (!LaunchedByMpi()) return;
  impl_->initialized = true;
  int provided = 0;
  MPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &ranks_);
  if (ranks_ == 1) return;
  impl_->distributor = std::make_unique<MpiDistributor>(rank_, ranks_);
  if (rank_ != 0) {
    // Rank 0 speaks for all: the others compute, print nothing and write nothing.
    SetWritesResults(false);
    if (!std::freopen("/dev/null", "w", stdout) || !std::freopen("/dev/null", "w", stderr))
      MPI_Abort(MPI_COMM_WORLD, 1);
  }
}

Distributor* MpiSession::distributor() const { return impl_->distributor.get(); }

MpiSession::~MpiSession() {
  impl_->distributor.reset();
  if (impl_->initialized) MPI_Finalize();
}

#else  // without MPI: one process

struct MpiSession::Impl {};
MpiSession::MpiSession(int*, char***) {}
MpiSession::~MpiSession() = default;
Distributor* MpiSession::distributor() const { return nullptr; }

#endif

Distributor::Stats DistributionSnapshot(Distributor* d) {
  return d ? d->Gather() : Distributor::Stats{};
}

nlohmann::ordered_json ProcessReport(Distributor* d, const Distributor::Stats& since) {
  if (!d) return nullptr;
  const Distributor::Stats now = d->Gather();
  nlohmann::ordered_json items = nlohmann::ordered_json::array(),
                         busy = nlohmann::ordered_json::array();
  double busy_sum = 0;
  for (int r = 0; r < d->ranks(); ++r) {
    const long before = since.items.empty() ? 0 : since.items[r];
    const double busy_before = since.busy_s.empty() ? 0 : since.busy_s[r];
    items.push_back(now.items[r] - before);
    busy.push_back(now.busy_s[r] - busy_before);
    busy_sum += now.busy_s[r] - busy_before;
  }
  const double loops = now.loops_s - since.loops_s;
  return {{"ranks", d->ranks()},
          {"items_per_rank", items},
          {"busy_s_per_rank", busy},
          {"communication_s", now.communication_s - since.communication_s},
          {"idle_fraction", loops > 0 ? 1.0 - busy_sum / (d->ranks() * loops) : 0.0}};
}

}  // namespace torsion::app
