#include "nsga2/nsga2.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <sstream>
#include <stdexcept>

#include "torsion/pareto.hpp"

namespace torsion {
namespace {

// Uniform in [0, 1) from the top 53 bits: the same stream on every standard library.
class Random {
 public:
  explicit Random(std::uint64_t seed) : engine_(seed) {}
  double Uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  int Below(int n) { return static_cast<int>(Uniform() * n); }
  std::string State() const {
    std::ostringstream out;
    out << engine_;
    return out.str();
  }
  void Restore(const std::string& state) {
    std::istringstream in(state);
    in >> engine_;
    if (!in) throw std::invalid_argument("ParetoState::random_state is not a generator state");
  }

 private:
  std::mt19937_64 engine_;
};

struct Population {
  int size = 0, d = 0, m = 0;
  std::vector<double> x, f;  // row-major
  std::vector<int> rank;
  std::vector<double> crowding;
  double* X(int i) { return &x[static_cast<std::size_t>(i) * d]; }
  double* F(int i) { return &f[static_cast<std::size_t>(i) * m]; }
};

// Ranks and crowding distances of all rows of p (fronts returned, the first first).
std::vector<std::vector<int>> SortFronts(Population& p) {
  const auto fronts = NonDominatedSort(p.f, p.m, p.rank);
  p.crowding.assign(p.size, 0.0);
  for (const auto& front : fronts) CrowdingDistance(p.f, p.m, front, p.crowding);
  return fronts;
}

// The `count` members of a front to keep. Instead of one crowding sort, the most crowded member
// is removed one at a time and the distances recomputed (Kukkonen & Deb, "Improved pruning of
// non-dominated solutions based on crowding distance", CEC 2006): a more even front for the
// same population. Leaves p.crowding of the kept members as computed among them.
std::vector<int> LeastCrowded(Population& p, std::vector<int> front, int count) {
  CrowdingDistance(p.f, p.m, front, p.crowding);
  while (static_cast<int>(front.size()) > count) {
    std::size_t worst = 0;
    for (std::size_t j = 1; j < front.size(); ++j)
      if (p.crowding[front[j]] < p.crowding[front[worst]] ||
          (p.crowding[front[j]] == p.crowding[front[worst]] && front[j] > front[worst]))
        worst = j;
    front.erase(front.begin() + static_cast<std::ptrdiff_t>(worst));
    CrowdingDistance(p.f, p.m, front, p.crowding);
  }
  std::stable_sort(front.begin(), front.end(),
                   [&](int a, int b) { return p.crowding[a] > p.crowding[b]; });
  return front;
}

// Binary tournament: lower rank wins, then larger crowding distance, then a coin.
int Tournament(const Population& p, int a, int b, Random& rng) {
  if (p.rank[a] != p.rank[b]) return p.rank[a] < p.rank[b] ? a : b;
  if (p.crowding[a] != p.crowding[b]) return p.crowding[a] > p.crowding[b] ? a : b;
  return rng.Uniform() < 0.5 ? a : b;
}

// Fisher–Yates with our own stream (std::shuffle's use of the engine is unspecified).
std::vector<int> Permutation(int n, Random& rng) {
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  for (int i = n - 1; i > 0; --i) std::swap(order[i], order[rng.Below(i + 1)]);
  return order;
}

// Simulated binary crossover, bounded (Deb & Agrawal 1995; Deb's NSGA-II code).
void Sbx(const double* p1, const double* p2, double* c1, double* c2, const std::vector<double>& lo,
         const std::vector<double>& hi, const ParetoOptions& o, Random& rng) {
  const int d = static_cast<int>(lo.size());
  std::copy(p1, p1 + d, c1);
  std::copy(p2, p2 + d, c2);
  if (rng.Uniform() > o.crossover_probability) return;
  const double eta = o.crossover_eta;
  for (int i = 0; i < d; ++i) {
    if (rng.Uniform() > 0.5 || std::abs(p1[i] - p2[i]) <= 1e-14 || !(hi[i] > lo[i])) continue;
    const double y1 = std::min(p1[i], p2[i]), y2 = std::max(p1[i], p2[i]);
    const double u = rng.Uniform();
    auto spread = [&](double beta) {
      const double alpha = 2.0 - std::pow(beta, -(eta + 1.0));
      return u <= 1.0 / alpha ? std::pow(u * alpha, 1.0 / (eta + 1.0))
                              : std::pow(1.0 / (2.0 - u * alpha), 1.0 / (eta + 1.0));
    };
    const double beta_lo = spread(1.0 + 2.0 * (y1 - lo[i]) / (y2 - y1));
    const double beta_hi = spread(1.0 + 2.0 * (hi[i] - y2) / (y2 - y1));
    double a = 0.5 * ((y1 + y2) - beta_lo * (y2 - y1));
    double b = 0.5 * ((y1 + y2) + beta_hi * (y2 - y1));
    a = std::clamp(a, lo[i], hi[i]);
    b = std::clamp(b, lo[i], hi[i]);
    if (rng.Uniform() <= 0.5) std::swap(a, b);
    c1[i] = a;
    c2[i] = b;
  }
}

// Polynomial mutation, bounded (Deb & Goyal 1996; Deb's NSGA-II code).
void Mutate(double* x, const std::vector<double>& lo, const std::vector<double>& hi,
            double probability, double eta, Random& rng) {
  for (std::size_t i = 0; i < lo.size(); ++i) {
    if (rng.Uniform() > probability || !(hi[i] > lo[i])) continue;
    const double range = hi[i] - lo[i];
    const double d1 = (x[i] - lo[i]) / range, d2 = (hi[i] - x[i]) / range;
    const double u = rng.Uniform(), power = 1.0 / (eta + 1.0);
    double dq;
    if (u <= 0.5) {
      const double v = 2.0 * u + (1.0 - 2.0 * u) * std::pow(1.0 - d1, eta + 1.0);
      dq = std::pow(v, power) - 1.0;
    } else {
      const double v = 2.0 * (1.0 - u) + 2.0 * (u - 0.5) * std::pow(1.0 - d2, eta + 1.0);
      dq = 1.0 - std::pow(v, power);
    }
    x[i] = std::clamp(x[i] + dq * range, lo[i], hi[i]);
  }
}

// True if row `i` has the same design as an earlier row.
bool IsCopy(Population& p, int i) {
  for (int j = 0; j < i; ++j)
    if (std::equal(p.X(i), p.X(i) + p.d, p.X(j))) return true;
  return false;
}

// Evaluates rows [begin, end) of p; failed designs get +inf objectives.
long EvaluateRows(const Problem& problem, Population& p, int begin, int end,
                  const ParetoOptions& options, long* failed) {
  const std::vector<double> x(p.x.begin() + static_cast<std::ptrdiff_t>(begin) * p.d,
                              p.x.begin() + static_cast<std::ptrdiff_t>(end) * p.d);
  std::vector<double> f;
  const auto ok = EvaluateBatch(problem, x, f, options.threads, options.ranks);
  for (std::size_t i = 0; i < ok.size(); ++i) {
    double* row = p.F(begin + static_cast<int>(i));
    bool finite = ok[i];
    for (int k = 0; k < p.m; ++k) finite = finite && std::isfinite(f[i * p.m + k]);
    for (int k = 0; k < p.m; ++k)
      row[k] = finite ? f[i * p.m + k] : std::numeric_limits<double>::infinity();
    if (!finite) ++*failed;
  }
  return static_cast<long>(ok.size());
}

// One run of the algorithm, pass by pass. Every random number is drawn on the calling thread,
// in the same order whatever the thread count; only the evaluations run in parallel.
class Run {
 public:
  Run(const Problem& problem, const ParetoOptions& options, const ParetoHooks& hooks)
      : problem_(problem),
        options_(options),
        hooks_(hooks),
        n_(options.population),
        d_(problem.dimension()),
        m_(problem.objective_count()),
        lo_(problem.lower()),
        hi_(problem.upper()),
        mutation_(options.mutation_probability < 0 ? 1.0 / d_ : options.mutation_probability),
        first_front_limit_(
            std::max(1, static_cast<int>(std::floor(options.pareto_fraction * n_ + 1e-9)))),
        rng_(options.seed),
        start_(std::chrono::steady_clock::now()) {
    // Combined parent + offspring storage: rows [0, n) parents, [n, 2n) offspring.
    pool_.size = 2 * n_, pool_.d = d_, pool_.m = m_;
    pool_.x.resize(static_cast<std::size_t>(2 * n_) * d_);
    pool_.f.resize(static_cast<std::size_t>(2 * n_) * m_);
    pool_.crowding.assign(2 * n_, 0.0);
  }

  // The random initial population, evaluated (generation 0). Returns the next generation.
  int Start() {
    for (int i = 0; i < n_; ++i)
      for (int j = 0; j < d_; ++j) pool_.X(i)[j] = lo_[j] + rng_.Uniform() * (hi_[j] - lo_[j]);
    result_.evaluations +=
        EvaluateRows(problem_, pool_, 0, n_, options_, &result_.failed_evaluations);
    Report(0, RankParents());
    return 1;
  }

  // The state of a checkpoint, as if the run had never stopped. Returns the next generation.
  int Resume(const ParetoState& state) {
    if (state.x.size() != static_cast<std::size_t>(n_) * d_ ||
        state.f.size() != static_cast<std::size_t>(n_) * m_ || state.generation < 0 ||
        state.generation > options_.generations)
      throw std::invalid_argument(
          "the checkpoint does not fit these options (population, dimension, generations)");
    std::copy(state.x.begin(), state.x.end(), pool_.x.begin());
    std::copy(state.f.begin(), state.f.end(), pool_.f.begin());
    rng_.Restore(state.random_state);
    result_.evaluations = state.evaluations;
    result_.failed_evaluations = state.failed_evaluations;
    result_.hypervolume = state.hypervolume;
    result_.generations_done = state.generation;
    RankParents();
    return state.generation + 1;
  }

  void Generation(int generation) {
    Breed();
    result_.evaluations +=
        EvaluateRows(problem_, pool_, n_, 2 * n_, options_, &result_.failed_evaluations);
    Survive();
    Report(generation, RankParents());
  }

  ParetoResult Finish(bool interrupted) {
    if (interrupted && hooks_.checkpoint) hooks_.checkpoint(State(result_.generations_done));
    std::vector<ParetoPoint> points;
    for (int i = 0; i < n_; ++i)
      points.push_back(ParetoPoint{std::vector<double>(parents_.X(i), parents_.X(i) + d_),
                                   std::vector<double>(parents_.F(i), parents_.F(i) + m_), false});
    result_.front = FinishedFront(points);
    result_.interrupted = interrupted;
    result_.seconds = Elapsed();
    return result_;
  }

 private:
  double Elapsed() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

  // Copies the first n rows of the pool into parents_ and ranks them; returns the first front.
  std::vector<int> RankParents() {
    parents_.size = n_, parents_.d = d_, parents_.m = m_;
    parents_.x.assign(pool_.x.begin(), pool_.x.begin() + static_cast<std::ptrdiff_t>(n_) * d_);
    parents_.f.assign(pool_.f.begin(), pool_.f.begin() + static_cast<std::ptrdiff_t>(n_) * m_);
    return SortFronts(parents_).front();
  }

  // Offspring in rows [n, 2n): tournaments over two shuffles of the parents (each parent
  // competes twice, as in Deb's code), SBX, mutation.
  void Breed() {
    std::vector<int> contestants = Permutation(n_, rng_);
    const std::vector<int> second = Permutation(n_, rng_);
    contestants.insert(contestants.end(), second.begin(), second.end());
    const int pairs = 2 * n_;
    for (int i = n_, c = 0; i < 2 * n_; i += 2, c = (c + 4) % pairs) {
      const int a = Tournament(parents_, contestants[c], contestants[(c + 1) % pairs], rng_);
      const int b =
          Tournament(parents_, contestants[(c + 2) % pairs], contestants[(c + 3) % pairs], rng_);
      Sbx(parents_.X(a), parents_.X(b), pool_.X(i), pool_.X(i + 1), lo_, hi_, options_, rng_);
      for (int child : {i, i + 1}) {
        Mutate(pool_.X(child), lo_, hi_, mutation_, options_.mutation_eta, rng_);
        // A copy of a parent or of an earlier child is a wasted evaluation and a loss of
        // diversity: mutate it again (a few times at most).
        for (int tries = 0; tries < 5 && IsCopy(pool_, child); ++tries)
          Mutate(pool_.X(child), lo_, hi_, std::max(mutation_, 1.0 / d_), options_.mutation_eta,
                 rng_);
      }
    }
  }

  // Survival of the best n of parents ∪ offspring, front by front, into rows [0, n); at most
  // first_front_limit_ from the first front (controlled elitism) unless the others run out.
  void Survive() {
    const auto fronts = SortFronts(pool_);
    const std::vector<int> first = LeastCrowded(pool_, fronts[0], std::min(first_front_limit_, n_));
    std::vector<int> chosen = first;
    for (std::size_t r = 1; r < fronts.size() && static_cast<int>(chosen.size()) < n_; ++r) {
      const auto take = LeastCrowded(pool_, fronts[r], n_ - static_cast<int>(chosen.size()));
      chosen.insert(chosen.end(), take.begin(), take.end());
    }
    if (static_cast<int>(chosen.size()) < n_) {  // not enough below the first front: refill from it
      CrowdingDistance(pool_.f, m_, fronts[0], pool_.crowding);
      std::vector<int> by_crowding = fronts[0];
      std::stable_sort(by_crowding.begin(), by_crowding.end(),
                       [&](int a, int b) { return pool_.crowding[a] > pool_.crowding[b]; });
      std::vector<int> rest;
      for (int i : by_crowding)
        if (std::find(first.begin(), first.end(), i) == first.end()) rest.push_back(i);
      rest.resize(std::min<std::size_t>(rest.size(), n_ - chosen.size()));
      chosen.insert(chosen.end(), rest.begin(), rest.end());
    }
    std::vector<double> x(static_cast<std::size_t>(n_) * d_), f(static_cast<std::size_t>(n_) * m_);
    for (int i = 0; i < n_; ++i) {
      std::copy(pool_.X(chosen[i]), pool_.X(chosen[i]) + d_, &x[static_cast<std::size_t>(i) * d_]);
      std::copy(pool_.F(chosen[i]), pool_.F(chosen[i]) + m_, &f[static_cast<std::size_t>(i) * m_]);
    }
    std::copy(x.begin(), x.end(), pool_.x.begin());
    std::copy(f.begin(), f.end(), pool_.f.begin());
  }

  // Progress and checkpoint after a generation.
  void Report(int generation, const std::vector<int>& first) {
    GenerationReport r;
    r.generation = generation;
    r.evaluations = result_.evaluations;
    if (m_ == 2) {
      std::vector<ParetoPoint> front;
      for (int i : first)
        front.push_back(ParetoPoint{{}, {parents_.F(i)[0], parents_.F(i)[1]}, false});
      r.hypervolume = FrontHypervolume(front, options_.reference);
    }
    r.best_first = std::numeric_limits<double>::infinity();
    for (int i = 0; i < n_; ++i) r.best_first = std::min(r.best_first, parents_.F(i)[0]);
    r.seconds = Elapsed();
    result_.hypervolume.push_back(r.hypervolume);
    result_.generations_done = generation;
    if (hooks_.progress) hooks_.progress(r);
    if (hooks_.checkpoint) hooks_.checkpoint(State(generation));
  }

  // Everything needed to continue after `generation`, the last one completed.
  ParetoState State(int generation) const {
    ParetoState state;
    state.generation = generation;
    state.x = parents_.x;
    state.f = parents_.f;
    state.random_state = rng_.State();
    state.hypervolume = result_.hypervolume;
    state.evaluations = result_.evaluations;
    state.failed_evaluations = result_.failed_evaluations;
    return state;
  }

  const Problem& problem_;
  const ParetoOptions& options_;
  const ParetoHooks& hooks_;
  const int n_, d_, m_;
  const std::vector<double> lo_, hi_;
  const double mutation_;        // per-variable mutation probability
  const int first_front_limit_;  // pareto_fraction × population
  Random rng_;
  const std::chrono::steady_clock::time_point start_;
  Population pool_;     // parents and offspring
  Population parents_;  // the first n rows of the pool, ranked, for selection
  ParetoResult result_;
};

}  // namespace

ParetoResult Nsga2::Optimize(const Problem& problem, const ParetoOptions& options,
                             const ParetoHooks& hooks) const {
  std::string error;
  if (!options.IsValid(&error)) throw std::invalid_argument(error);
  Run run(problem, options, hooks);
  const int first = hooks.resume ? run.Resume(*hooks.resume) : run.Start();
  for (int generation = first; generation <= options.generations; ++generation) {
    if (hooks.stop && hooks.stop()) return run.Finish(true);
    run.Generation(generation);
  }
  return run.Finish(false);
}

void RegisterNsga2(PluginRegistry& registry) {
  registry.AddParetoSearch("nsga2", [] { return std::make_unique<Nsga2>(); });
}

}  // namespace torsion
