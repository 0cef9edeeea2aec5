#include "torsion/problem.hpp"

#include <algorithm>
#include <cmath>

#include "torsion/distributed.hpp"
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

bool Problem::EvaluateTermsJacobian(const double* x, int m, double* terms, double* jacobian,
                                    Workspace* workspace) const {
  if (!EvaluateTerms(x, m, terms, workspace)) return false;
  return CentralDifferenceJacobian(
      dimension(), term_count(m), x,
      [&](const double* at, double* f) { return EvaluateTerms(at, m, f, workspace); }, jacobian);
}

std::optional<AffineForm> Problem::Affine(int) const { return std::nullopt; }

bool CentralDifferenceJacobian(int dimension, int count, const double* x,
                               const std::function<bool(const double* x, double* f)>& f,
                               double* jacobian) {
  std::vector<double> at(x, x + dimension), plus(count), minus(count);
  for (int j = 0; j < dimension; ++j) {
    const double h = x[j] == 0.0 ? 1e-6 : 1e-6 * std::abs(x[j]);
    at[j] = x[j] + h;
    const double up = at[j];
    if (!f(at.data(), plus.data())) return false;
    at[j] = x[j] - h;
    const double down = at[j];
    if (!f(at.data(), minus.data())) return false;
    at[j] = x[j];
    for (int i = 0; i < count; ++i)
      jacobian[static_cast<std::size_t>(i) * dimension + j] = (plus[i] - minus[i]) / (up - down);
  }
  return true;
}

std::vector<char> EvaluateBatch(const Problem& problem, const std::vector<double>& designs,
                                std::vector<double>& objectives, int threads,
                                Distributor* distributor) {
  const int d = problem.dimension(), m = problem.objective_count();
  const int count = static_cast<int>(designs.size() / d);
  objectives.assign(static_cast<std::size_t>(count) * m, 0.0);
  std::vector<char> ok(count, 1);
  // Designs [begin, end) on `threads` threads: objectives and ok into f and flags.
  const auto evaluate = [&](int begin, int end, double* f, char* flags) {
    ParallelRanges(end - begin, threads, [&](int from, int to) {
      auto workspace = problem.MakeWorkspace();
      for (int i = from; i < to; ++i)
        flags[i] = problem.Evaluate(&designs[static_cast<std::size_t>(begin + i) * d],
                                    &f[static_cast<std::size_t>(i) * m], workspace.get());
    });
  };
  if (!distributor || distributor->ranks() == 1) {
    evaluate(0, count, objectives.data(), ok.data());
    return ok;
  }
  // Across processes: m objectives and the ok flag per design.
  std::vector<double> results(static_cast<std::size_t>(count) * (m + 1));
  distributor->For(
      count, m + 1,
      [&](int begin, int end, double* out) {
        std::vector<double> f(static_cast<std::size_t>(end - begin) * m);
        std::vector<char> flags(end - begin);
        evaluate(begin, end, f.data(), flags.data());
        for (int i = 0; i < end - begin; ++i) {
          std::copy(&f[static_cast<std::size_t>(i) * m], &f[static_cast<std::size_t>(i + 1) * m],
                    out + static_cast<std::size_t>(i) * (m + 1));
          out[static_cast<std::size_t>(i) * (m + 1) + m] = flags[i];
        }
      },
      results.data());
  for (int i = 0; i < count; ++i) {
    const double* row = &results[static_cast<std::size_t>(i) * (m + 1)];
    std::copy(row, row + m, &objectives[static_cast<std::size_t>(i) * m]);
    ok[i] = row[m] != 0.0;
  }
  return ok;
}

}  // namespace torsion
