// Variance-based sensitivity by Monte Carlo: Saltelli's sampling scheme on a Sobol
// quasi-random sequence (Boost.Random), with
//   total index  S_Ti = E[(f(A) − f(A_B^i))²] / (2V)        (Jansen 1999)
//   first order  S_i  = E[f(B)(f(A_B^i) − f(A))] / V          (Saltelli et al. 2010)
// where A, B are two N × k sample matrices and A_B^i is A with column i from B; N(k + 2)
// evaluations. 95% confidence intervals by bootstrap over the N rows. The same input
// distributions as M-DRM (normal around the nominal with a coefficient of variation, or uniform
// within the bounds), so the two methods check each other.
#pragma once

#include "torsion/plugin.hpp"

namespace torsion {

class SobolIndices final : public SensitivityMethod {
 public:
  SensitivityResult Analyze(const Problem& problem,
                            const SensitivityOptions& options) const override;
};

void RegisterSobol(PluginRegistry& registry);

}  // namespace torsion
