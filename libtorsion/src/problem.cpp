#include "torsion/problem.hpp"

#include <algorithm>

#include "torsion/parallel.hpp"

namespace torsion {

std::vector<double> Problem::nominal() const {
  const auto lo = lower(), hi = upper();
  std::vector<double> mid(lo.size());
  for (std::size_t i = 0; i < lo.size(); ++i) mid[i] = 0.5 * (lo[i] + hi[i]);
  return mid;
}

std::vector<std::string> Problem::variable_names() const {
  std::vector<std::string> names;
  for (int i = 0; i < dimension(); ++i) names.push_back("x" + std::to_string(i + 1));
  return names;
}

std::vector<std::string> Problem::objective_names() const {
  std::vector<std::string> names;
  for (int i = 0; i < objective_count(); ++i) names.push_back("f" + std::to_string(i + 1));
  return names;
}

int Problem::term_count(int) const { return 1; }

bool Problem::EvaluateTerms(const double* x, int m, double* terms, Workspace* workspace) const {
  std::vector<double> f(objective_count());
  const bool ok = Evaluate(x, f.data(), workspace);
  terms[0] = f[m];
  return ok;
}

std::optional<std::vector<double>> Problem::LinearCoefficients(int) const { return std::nullopt; }

std::vector<char> EvaluateBatch(const Problem& problem, const std::vector<double>& designs,
                                std::vector<double>& objectives, int threads) {
  const int d = problem.dimension(), m = problem.objective_count();
  const int count = static_cast<int>(designs.size() / d);
  objectives.assign(static_cast<std::size_t>(count) * m, 0.0);
  std::vector<char> ok(count, 1);
  ParallelRanges(count, threads, [&](int begin, int end) {
    auto workspace = problem.MakeWorkspace();
    for (int i = begin; i < end; ++i)
      ok[i] = problem.Evaluate(&designs[static_cast<std::size_t>(i) * d],
                               &objectives[static_cast<std::size_t>(i) * m], workspace.get());
  });
  return ok;
}

}  // namespace torsion
