#!/usr/bin/env python3
"""Objectives of two builds on the same designs: did a change move any result?

    PYTHONPATH=OLD/python python3 scripts/compare_objectives.py save old.npz
    PYTHONPATH=build/python python3 scripts/compare_objectives.py check old.npz

For every linear shipped model with design parameters, every scenario and both protocols:
the nominal design and 30 random ones (seed 7) within the bounds. `save` writes the
objectives; `check` prints the largest relative difference per case and overall, and flags a
case whose failed (non-finite) evaluations differ.
"""
import glob
import os
import sys

import numpy as np
import torsion

MODELS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "models")


def objectives():
    results = {}
    for path in sorted(glob.glob(os.path.join(MODELS, "*.yaml"))):
        model = torsion.load(path)
        for scenario in ["low", "high", "first", "sixth", "twelfth"]:
            for protocol in ["transient", "steady"]:
                try:
                    ev = model.evaluator(scenario=scenario, protocol=protocol)
                except (torsion.ModelError, torsion.UsageError):
                    continue  # no such scenario, or a solver mismatch (coupling laws)
                if not ev.design_names or "_arc" in path:
                    continue
                lo, hi = np.array(ev.bounds).T
                rng = np.random.default_rng(7)
                designs = np.vstack([ev.nominal, lo + (hi - lo) * rng.random((30, len(lo)))])
                results[f"{os.path.basename(path)}|{scenario}|{protocol}"] = ev.evaluate(designs)
    return results


def main():
    if len(sys.argv) != 3 or sys.argv[1] not in ("save", "check"):
        sys.exit(__doc__)
    now = objectives()
    if sys.argv[1] == "save":
        np.savez(sys.argv[2], **now)
        return
    before = np.load(sys.argv[2])
    worst = 0.0
    for case, new in now.items():
        if case not in before.files:  # a model or scenario the old build did not have
            print(f"{case:40s} new")
            continue
        old = before[case]
        finite = np.isfinite(old) & np.isfinite(new)
        scale = np.maximum(np.abs(old[finite]), 1e-300)
        rel = float(np.max(np.abs(new[finite] - old[finite]) / scale)) if finite.any() else 0.0
        same = np.array_equal(np.isfinite(old), np.isfinite(new))
        worst = max(worst, rel)
        print(f"{case:40s} {rel:.2e}{'' if same else '  FAILED EVALUATIONS DIFFER'}")
    print(f"largest relative difference {worst:.2e}")


if __name__ == "__main__":
    main()
