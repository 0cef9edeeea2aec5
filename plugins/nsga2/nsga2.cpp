#include "nsga2/nsga2.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <sstream>
#include <stdexcept>

#include "torsion/hypervolume.hpp"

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

bool Dominates(const double* a, const double* b, int m) {
  bool better = false;
  for (int k = 0; k < m; ++k) {
    if (a[k] > b[k]) return false;
    if (a[k] < b[k]) better = true;
  }
  return better;
}

// Fast non-dominated sort: fronts of indices, first front first.
std::vector<std::vector<int>> SortFronts(Population& p) {
  const int n = p.size;
  std::vector<std::vector<int>> dominated(n);
  std::vector<int> count(n, 0);
  std::vector<std::vector<int>> fronts(1);
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      if (Dominates(p.F(i), p.F(j), p.m)) dominated[i].push_back(j), ++count[j];
      else if (Dominates(p.F(j), p.F(i), p.m)) dominated[j].push_back(i), ++count[i];
    }
  }
  for (int i = 0; i < n; ++i)
    if (count[i] == 0) fronts[0].push_back(i);
  p.rank.assign(n, 0);
  for (std::size_t r = 0; r < fronts.size() && !fronts[r].empty(); ++r) {
    std::vector<int> next;
    for (int i : fronts[r]) {
      p.rank[i] = static_cast<int>(r);
      for (int j : dominated[i])
        if (--count[j] == 0) next.push_back(j);
    }
    if (!next.empty()) fronts.push_back(std::move(next));
  }
  return fronts;
}

// Crowding distance within one front (objective space); boundary points get +inf.
void Crowding(Population& p, const std::vector<int>& front) {
  for (int i : front) p.crowding[i] = 0.0;
  if (front.size() <= 2) {
    for (int i : front) p.crowding[i] = std::numeric_limits<double>::infinity();
    return;
  }
  std::vector<int> order = front;
  for (int k = 0; k < p.m; ++k) {
    std::sort(order.begin(), order.end(), [&](int a, int b) {
      return p.F(a)[k] < p.F(b)[k] || (p.F(a)[k] == p.F(b)[k] && a < b);
    });
    const double lo = p.F(order.front())[k], hi = p.F(order.back())[k];
    p.crowding[order.front()] = p.crowding[order.back()] = std::numeric_limits<double>::infinity();
    if (!(hi > lo) || !std::isfinite(hi - lo)) continue;
    for (std::size_t j = 1; j + 1 < order.size(); ++j)
      p.crowding[order[j]] += (p.F(order[j + 1])[k] - p.F(order[j - 1])[k]) / (hi - lo);
  }
}

// The `count` members of a front to keep. Instead of one crowding sort, the most crowded member
// is removed one at a time and the distances recomputed (Kukkonen & Deb, "Improved pruning of
// non-dominated solutions based on crowding distance", CEC 2006): a more even front for the
// same population. Leaves p.crowding of the kept members as computed among them.
std::vector<int> LeastCrowded(Population& p, std::vector<int> front, int count) {
  Crowding(p, front);
  while (static_cast<int>(front.size()) > count) {
    std::size_t worst = 0;
    for (std::size_t j = 1; j < front.size(); ++j)
      if (p.crowding[front[j]] < p.crowding[front[worst]] ||
          (p.crowding[front[j]] == p.crowding[front[worst]] && front[j] > front[worst]))
        worst = j;
    front.erase(front.begin() + static_cast<std::ptrdiff_t>(worst));
    Crowding(p, front);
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
long EvaluateRows(const Problem& problem, Population& p, int begin, int end, int threads,
                  long* failed) {
  const std::vector<double> x(p.x.begin() + static_cast<std::ptrdiff_t>(begin) * p.d,
                              p.x.begin() + static_cast<std::ptrdiff_t>(end) * p.d);
  std::vector<double> f;
  const auto ok = EvaluateBatch(problem, x, f, threads);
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

double FrontHypervolume(Population& p, const std::vector<int>& front, const ParetoOptions& o) {
  if (o.reference.size() != 2 || p.m != 2) return 0.0;
  std::vector<double> points;
  for (int i : front) points.insert(points.end(), p.F(i), p.F(i) + 2);
  return Hypervolume2D(points, o.reference[0], o.reference[1]);
}

}  // namespace

ParetoResult Nsga2::Optimize(const Problem& problem, const ParetoOptions& options,
                             const ParetoHooks& hooks) const {
  std::string error;
  if (!options.IsValid(&error)) throw std::invalid_argument(error);
  const auto start = std::chrono::steady_clock::now();
  auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  const int n = options.population, d = problem.dimension(), m = problem.objective_count();
  const std::vector<double> lo = problem.lower(), hi = problem.upper();
  const double mutation = options.mutation_probability < 0 ? 1.0 / d : options.mutation_probability;
  Random rng(options.seed);
  ParetoResult result;

  // Combined parent + offspring storage: rows [0, n) parents, [n, 2n) offspring.
  Population pool;
  pool.size = 2 * n, pool.d = d, pool.m = m;
  pool.x.resize(static_cast<std::size_t>(2 * n) * d);
  pool.f.resize(static_cast<std::size_t>(2 * n) * m);
  pool.crowding.assign(2 * n, 0.0);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < d; ++j) pool.X(i)[j] = lo[j] + rng.Uniform() * (hi[j] - lo[j]);

  Population parents;  // view of the first n rows for selection
  auto rank_parents = [&]() {
    parents.size = n, parents.d = d, parents.m = m;
    parents.x.assign(pool.x.begin(), pool.x.begin() + static_cast<std::ptrdiff_t>(n) * d);
    parents.f.assign(pool.f.begin(), pool.f.begin() + static_cast<std::ptrdiff_t>(n) * m);
    parents.crowding.assign(n, 0.0);
    const auto fronts = SortFronts(parents);
    for (const auto& front : fronts) Crowding(parents, front);
    return fronts.front();
  };
  auto report = [&](int generation, const std::vector<int>& first) {
    GenerationReport r;
    r.generation = generation;
    r.evaluations = result.evaluations;
    r.hypervolume = FrontHypervolume(parents, first, options);
    r.best_first = std::numeric_limits<double>::infinity();
    for (int i = 0; i < n; ++i) r.best_first = std::min(r.best_first, parents.F(i)[0]);
    r.seconds = elapsed();
    result.hypervolume.push_back(r.hypervolume);
    result.generations_done = generation;
    if (hooks.progress) hooks.progress(r);
    if (hooks.checkpoint) {
      ParetoState state;
      state.generation = generation;
      state.x = parents.x;
      state.f = parents.f;
      state.random_state = rng.State();
      state.hypervolume = result.hypervolume;
      state.evaluations = result.evaluations;
      state.failed_evaluations = result.failed_evaluations;
      hooks.checkpoint(state);
    }
  };

  int first_generation = 1;
  if (const ParetoState* state = hooks.resume) {
    if (state->x.size() != static_cast<std::size_t>(n) * d || state->f.size() != static_cast<std::size_t>(n) * m ||
        state->generation < 0 || state->generation > options.generations)
      throw std::invalid_argument("the checkpoint does not fit these options (population, dimension, generations)");
    std::copy(state->x.begin(), state->x.end(), pool.x.begin());
    std::copy(state->f.begin(), state->f.end(), pool.f.begin());
    rng.Restore(state->random_state);
    result.evaluations = state->evaluations;
    result.failed_evaluations = state->failed_evaluations;
    result.hypervolume = state->hypervolume;
    result.generations_done = state->generation;
    rank_parents();
    first_generation = state->generation + 1;
  } else {
    result.evaluations += EvaluateRows(problem, pool, 0, n, options.threads, &result.failed_evaluations);
    report(0, rank_parents());
  }

  const int first_front_limit =
      std::max(1, static_cast<int>(std::floor(options.pareto_fraction * n + 1e-9)));
  for (int generation = first_generation; generation <= options.generations; ++generation) {
    if (hooks.stop && hooks.stop()) {
      result.interrupted = true;
      break;
    }
    // Offspring: tournaments over two shuffles of the parents (each parent competes twice, as
    // in Deb's code), SBX, mutation — all random numbers drawn here, on this thread.
    std::vector<int> contestants = Permutation(n, rng);
    const std::vector<int> second = Permutation(n, rng);
    contestants.insert(contestants.end(), second.begin(), second.end());
    for (int i = n, c = 0; i < 2 * n; i += 2, c = (c + 4) % (2 * n)) {
      const int a = Tournament(parents, contestants[c], contestants[(c + 1) % (2 * n)], rng);
      const int b = Tournament(parents, contestants[(c + 2) % (2 * n)], contestants[(c + 3) % (2 * n)], rng);
      Sbx(parents.X(a), parents.X(b), pool.X(i), pool.X(i + 1), lo, hi, options, rng);
      for (int child : {i, i + 1}) {
        Mutate(pool.X(child), lo, hi, mutation, options.mutation_eta, rng);
        // A copy of a parent or of an earlier child is a wasted evaluation and a loss of
        // diversity: mutate it again (a few times at most).
        for (int tries = 0; tries < 5 && IsCopy(pool, child); ++tries)
          Mutate(pool.X(child), lo, hi, std::max(mutation, 1.0 / d), options.mutation_eta, rng);
      }
    }
    result.evaluations += EvaluateRows(problem, pool, n, 2 * n, options.threads, &result.failed_evaluations);

    // Survival of the best n of parents ∪ offspring, front by front.
    pool.crowding.assign(2 * n, 0.0);
    const auto fronts = SortFronts(pool);
    for (const auto& front : fronts) Crowding(pool, front);
    std::vector<int> chosen;
    std::vector<int> first = LeastCrowded(pool, fronts[0], std::min<int>(first_front_limit, n));
    chosen = first;
    for (std::size_t r = 1; r < fronts.size() && static_cast<int>(chosen.size()) < n; ++r) {
      const auto take = LeastCrowded(pool, fronts[r], n - static_cast<int>(chosen.size()));
      chosen.insert(chosen.end(), take.begin(), take.end());
    }
    if (static_cast<int>(chosen.size()) < n) {  // not enough below the first front: refill from it
      std::vector<int> rest;
      Crowding(pool, fronts[0]);
      std::vector<int> by_crowding = fronts[0];
      std::stable_sort(by_crowding.begin(), by_crowding.end(),
                       [&](int a, int b) { return pool.crowding[a] > pool.crowding[b]; });
      for (int i : by_crowding)
        if (std::find(first.begin(), first.end(), i) == first.end()) rest.push_back(i);
      rest.resize(std::min<std::size_t>(rest.size(), n - chosen.size()));
      chosen.insert(chosen.end(), rest.begin(), rest.end());
    }
    std::vector<double> x(static_cast<std::size_t>(n) * d), f(static_cast<std::size_t>(n) * m);
    for (int i = 0; i < n; ++i) {
      std::copy(pool.X(chosen[i]), pool.X(chosen[i]) + d, &x[static_cast<std::size_t>(i) * d]);
      std::copy(pool.F(chosen[i]), pool.F(chosen[i]) + m, &f[static_cast<std::size_t>(i) * m]);
    }
    std::copy(x.begin(), x.end(), pool.x.begin());
    std::copy(f.begin(), f.end(), pool.f.begin());
    report(generation, rank_parents());
  }

  // The final front: non-dominated, distinct, sorted by the first objective.
  for (int i : NonDominated(parents.f, m))
    result.front.push_back(ParetoPoint{std::vector<double>(parents.X(i), parents.X(i) + d),
                                       std::vector<double>(parents.F(i), parents.F(i) + m), false});
  std::sort(result.front.begin(), result.front.end(),
            [](const ParetoPoint& a, const ParetoPoint& b) { return a.f < b.f; });
  result.seconds = elapsed();
  return result;
}

void RegisterNsga2(PluginRegistry& registry) {
  registry.AddParetoSearch("nsga2", [] { return std::make_unique<Nsga2>(); });
}

}  // namespace torsion
