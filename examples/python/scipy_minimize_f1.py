"""F̃1 of the psptsTMF (low scenario) minimized with SciPy at a fixed inertia budget: the three
wheels' inertias add up to the published optimum's 1.93 kg·m² (F2 fixed), the springs and
dampers are free within their bounds. A global search (differential_evolution, its population
evaluated as one parallel batch through `vectorized=True`) then a local polish (minimize,
L-BFGS-B on the same objective).

    PYTHONPATH=build/python python3 examples/python/scipy_minimize_f1.py [GENERATIONS]
"""
import pathlib
import sys

import numpy as np
from scipy.optimize import differential_evolution, minimize

import torsion

MODELS = pathlib.Path(__file__).resolve().parents[2] / "models"
BUDGET = 1.48 + 0.11 + 0.34  # J_p + J_s + J_t of the published optimum [kg·m²]


def main(generations):
    ev = torsion.load(str(MODELS / "psptsTMF.yaml")).evaluator(scenario="low")
    names = ev.design_names
    f1 = ev.objective_names.index("F1")
    j_p, j_s, j_t = (names.index(n) for n in ("J_p", "J_s", "J_t"))
    bounds = list(ev.bounds)
    # J_s and J_t are searched; J_p takes what the budget leaves.
    free = [i for i in range(len(names)) if i != j_p]

    def designs(z):  # z: (free, k) as differential_evolution passes it, or (free,)
        z = np.atleast_2d(np.asarray(z).T)
        x = np.empty((z.shape[0], len(names)))
        x[:, free] = z
        x[:, j_p] = BUDGET - x[:, j_s] - x[:, j_t]
        return x

    def objective(z):
        x = designs(z)
        lo, hi = bounds[j_p]
        values = ev.evaluate(x)[:, f1]
        # A J_p outside its bounds is not a design: a penalty that grows with the violation.
        outside = np.maximum(lo - x[:, j_p], 0) + np.maximum(x[:, j_p] - hi, 0)
        values = np.where(outside > 0, 1e3 * (1 + outside), values)
        return values if np.ndim(z) > 1 else values[0]

    search = differential_evolution(objective, [bounds[i] for i in free], maxiter=generations,
                                    popsize=15, seed=1, tol=1e-8, polish=False, vectorized=True,
                                    updating="deferred")
    polish = minimize(objective, search.x, method="L-BFGS-B", bounds=[bounds[i] for i in free])
    best = designs(polish.x if polish.fun < search.fun else search.x)[0]
    print("differential_evolution: F̃1 %.3f after %d generations of %d designs"
          % (search.fun, search.nit, 15 * len(free)))
    print("L-BFGS-B polish:        F̃1 %.3f (%d evaluations)" % (min(polish.fun, search.fun),
                                                                  polish.nfev))
    print("design:", ", ".join("%s %.4g" % (n, v) for n, v in zip(names, best)))
    return min(polish.fun, search.fun)


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 60)
