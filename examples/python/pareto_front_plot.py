"""The weight–vibration Pareto front of the psptsTMF and the DMF (low scenario), found by the
model files' own study (NSGA-II then the refinement), drawn with matplotlib.

    PYTHONPATH=build/python python3 examples/python/pareto_front_plot.py [OUT.png] [GENERATIONS]
"""
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt

import torsion

MODELS = pathlib.Path(__file__).resolve().parents[2] / "models"


def main(out, generations):
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    fronts = {}
    for name in ("psptsTMF", "DMF"):
        result = torsion.load(str(MODELS / (name + ".yaml"))).pareto(
            scenario="low", generations=generations)
        f = result["objectives"]
        i, j = result["objective_names"].index("F1"), result["objective_names"].index("F2")
        ax.plot(f[:, j], f[:, i], "o", ms=3, label="%s (%d points)" % (name, len(f)))
        fronts[name] = f
    ax.set_xlabel("F2 = J / J_max")
    ax.set_ylabel("F1 = ∫ std(transmission torque) dn / T_m")
    ax.set_title("Pareto fronts, low scenario (%d generations)" % generations)
    ax.grid(True, alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    print("wrote", out)
    return fronts


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "pareto_fronts.png",
         int(sys.argv[2]) if len(sys.argv) > 2 else 100)
