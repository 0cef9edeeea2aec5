#!/usr/bin/env python3
"""Search + Ceres refinement against a longer search alone, at equal wall time (issue 10).

For each of the paper's ten studies (five models x two scenarios) it runs
  (a) torsion-opt MODEL --scenario S                      (NSGA-II 100 x 100, then refinement)
  (b) torsion-opt MODEL --scenario S --no-refine --generations G
with G = 100 x (search + refinement time of a) / (search time of a), so that (b) searches as long
as (a) searched and refined. Both on one thread, the model's seed. Prints a Markdown table of the
hypervolumes (w.r.t. the model's reference point) and the lowest F1 of each front.

Usage: scripts/refine_vs_search.py [BUILD_DIR [MODELS_DIR]]   (default: build, models)
"""
import json
import pathlib
import subprocess
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parent.parent
MODELS = ["psptsTMF", "psptTMF", "pstsTMF", "ptsTMF", "DMF"]
SCENARIOS = ["low", "high"]


def run(opt, models, model, scenario, out, extra):
    subprocess.run([str(opt), str(models / f"{model}.yaml"), "--scenario", scenario,
                    "--out", str(out), "--threads", "1", "--quiet", "--force", *extra],
                   check=True, stderr=subprocess.DEVNULL)
    return json.loads((out / scenario / "summary.json").read_text())


def main():
    build = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else ROOT / "build")
    opt = build / "apps" / "torsion-opt"
    models = pathlib.Path(sys.argv[2] if len(sys.argv) > 2 else ROOT / "models")
    rows, wins = [], 0
    with tempfile.TemporaryDirectory() as tmp:
        for model in MODELS:
            for scenario in SCENARIOS:
                a = run(opt, models, model, scenario, pathlib.Path(tmp) / "a", [])
                t = a["timings_s"]
                generations = round(100 * (t["search"] + t["refine"]) / t["search"])
                b = run(opt, models, model, scenario, pathlib.Path(tmp) / "b",
                        ["--no-refine", "--generations", str(generations)])
                hv_a, hv_b = a["hypervolume"]["refined"], b["hypervolume"]["search"]
                f1_a = a["best"]["F1"]["objectives"]["F1"]
                f1_b = b["best"]["F1"]["objectives"]["F1"]
                win = hv_a > hv_b and f1_a < f1_b
                wins += win
                rows.append(f"| {model} {scenario} | {t['search']:.2f} + {t['refine']:.2f} | "
                            f"{hv_a:.3f} | {f1_a:.3f} | {generations} | "
                            f"{b['timings_s']['search']:.2f} | {hv_b:.3f} | {f1_b:.3f} | "
                            f"{'yes' if win else 'no'} |")
    print("| study | (a) search + refine [s] | (a) hypervolume | (a) min F1 | (b) generations "
          "| (b) search [s] | (b) hypervolume | (b) min F1 | (a) better in both |")
    print("|---|---|---|---|---|---|---|---|---|")
    print("\n".join(rows))
    print(f"\n(a) reaches a higher hypervolume and a lower min F1 in {wins} of {len(rows)} studies")


if __name__ == "__main__":
    main()
