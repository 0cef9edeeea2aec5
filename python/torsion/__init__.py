"""libtorsion from Python: load a model file, evaluate designs (NumPy arrays, in parallel),
modes, sweeps, time histories, Pareto studies and sensitivity indices — the same solvers and
the same numbers as torsion-sim, torsion-opt and torsion-gsa.

    import torsion
    model = torsion.load("models/psptsTMF.yaml")
    ev = model.evaluator(scenario="low")
    F = ev.evaluate(X)          # X: (n, len(ev.design_names)) → (n, len(ev.objective_names))
"""
from ._torsion import Evaluator, Model, ModelError, Status, UsageError, load

__all__ = ["Evaluator", "Model", "ModelError", "Status", "UsageError", "load"]
