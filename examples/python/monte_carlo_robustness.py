"""How robust is the paper's low-scenario psptsTMF optimum to manufacturing scatter? Every
design parameter is drawn normal about the published design with a 5% coefficient of
variation; F̃1 of all draws (eq. 16: the transmission torque's std integrated over the speeds,
per N·m of mean torque) is evaluated in one parallel batch, and its spread printed.

    PYTHONPATH=build/python python3 examples/python/monte_carlo_robustness.py [SAMPLES]
"""
import pathlib
import sys

import numpy as np
import yaml

import torsion

MODELS = pathlib.Path(__file__).resolve().parents[2] / "models"


def main(samples):
    model = torsion.load(str(MODELS / "psptsTMF.yaml"))
    ev = model.evaluator(scenario="low")
    # The published optimum of Table 1 (low scenario), in the order of ev.design_names.
    with open(MODELS / "published" / "designs.yaml") as f:
        published = next(d["design"] for d in yaml.safe_load(f)
                         if d["model"] == "psptsTMF" and d["scenario"] == "low")
    centre = np.array([published[name] for name in ev.design_names])
    rng = np.random.default_rng(2024)
    draws = centre * (1 + 0.05 * rng.standard_normal((samples, len(centre))))
    f, status = ev.evaluate(draws, return_status=True)
    ok = status == int(torsion.Status.OK)
    f1 = f[ok, ev.objective_names.index("F1")]
    nominal = ev.evaluate(centre)[ev.objective_names.index("F1")]
    print("F̃1 of the published psptsTMF (low): %.2f" % nominal)
    print("%d draws (%d evaluated): mean %.2f, std %.2f, 5%%–95%% [%.2f, %.2f], worst %.2f"
          % (samples, ok.sum(), f1.mean(), f1.std(), *np.percentile(f1, [5, 95]), f1.max()))
    return f1


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 10000)
