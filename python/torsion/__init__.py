"""libtorsion from Python: load a model file, evaluate designs (NumPy arrays, in parallel),
modes, sweeps, time histories, Pareto studies and sensitivity indices — the same solvers and
the same numbers as torsion-sim, torsion-opt and torsion-gsa.

    import torsion
    model = torsion.load("models/psptsTMF.yaml")
    ev = model.evaluator(scenario="low")
    F = ev.evaluate(X)          # X: (n, len(ev.design_names)) → (n, len(ev.objective_names))
"""
import difflib
import functools
import re

from ._torsion import Evaluator, Model, ModelError, Status, UsageError, load


def _keywords(method):
    """The keyword names of a compiled method, from its signature line(s) in the docstring."""
    names = set()
    for line in (method.__doc__ or "").splitlines():
        if line.startswith(method.__name__ + "("):
            if "**" in line:  # takes any keyword: it names the unknown ones itself
                return []
            names.update(re.findall(r"(\w+): ", line.split("(", 1)[1]))
    names.discard("self")
    return sorted(names)


def _naming_unknown_keywords(method):
    """A misspelt keyword is named, with its near neighbour, instead of pybind11's bare
    "incompatible function arguments" TypeError."""
    known = _keywords(method)

    @functools.wraps(method)
    def call(*args, **kwargs):
        unknown = [k for k in kwargs if k not in known]
        if unknown:
            close = difflib.get_close_matches(unknown[0], known, n=1)
            hint = f" (did you mean '{close[0]}'?)" if close else ""
            raise TypeError(f"{method.__name__}(): unknown keyword '{unknown[0]}'{hint}; it "
                            f"takes: {', '.join(known)}")
        return method(*args, **kwargs)

    return call


for _cls in (Model, Evaluator):
    for _name, _method in list(vars(_cls).items()):
        if not _name.startswith("_") and callable(_method) and _keywords(_method):
            setattr(_cls, _name, _naming_unknown_keywords(_method))
load = _naming_unknown_keywords(load)

__all__ = ["Evaluator", "Model", "ModelError", "Status", "UsageError", "load"]
