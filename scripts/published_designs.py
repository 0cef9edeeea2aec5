#!/usr/bin/env python3
"""The ten optimized designs of the reference paper (Tables 1-2) and their published F~1.

Evaluates each with `torsion-sim --json` and prints published vs. ours. Used by the README
table and by the end-to-end test. Usage: published_designs.py PATH/TO/torsion-sim [extra args]
"""
import json
import subprocess
import sys

# (model, scenario, design, published F~1)
DESIGNS = [
    ("psptsTMF", "low", dict(J_p=1.48, J_s=0.11, J_t=0.34, k_ps=2683, c_ps=18, k_pt=6216, c_pt=12, k_ts=2764, c_ts=12), 110),
    ("psptTMF", "low", dict(J_p=1.67, J_s=0.10, J_t=0.08, k_ps=3132, c_ps=21, k_pt=7399, c_pt=74), 117),
    ("pstsTMF", "low", dict(J_p=1.98, J_s=0.10, J_t=0.35, k_ps=3165, c_ps=27, k_ts=7502, c_ts=29), 114),
    ("ptsTMF", "low", dict(J_p=1.50, J_s=0.11, J_t=0.14, k_pt=3033, c_pt=91, k_ts=4995, c_ts=9), 95),
    ("DMF", "low", dict(J_p=2.34, J_s=0.10, k_ps=3938, c_ps=30), 118),
    ("psptsTMF", "high", dict(J_p=1.44, J_s=0.11, J_t=0.40, k_ps=2843, c_ps=25, k_pt=6332, c_pt=17, k_ts=3786, c_ts=18), 94),
    ("psptTMF", "high", dict(J_p=1.43, J_s=0.11, J_t=0.07, k_ps=3201, c_ps=25, k_pt=7190, c_pt=71), 98),
    ("pstsTMF", "high", dict(J_p=1.98, J_s=0.10, J_t=0.35, k_ps=3334, c_ps=37, k_ts=7349, c_ts=29), 96),
    ("ptsTMF", "high", dict(J_p=1.30, J_s=0.11, J_t=0.08, k_pt=4309, c_pt=124, k_ts=5142, c_ts=14), 86),
    ("DMF", "high", dict(J_p=1.88, J_s=0.11, k_ps=3069, c_ps=33), 99),
]


def evaluate(sim, model_dir, model, scenario, design, extra):
    cmd = [sim, f"{model_dir}/{model}.yaml", "--scenario", scenario, "--json"] + extra
    for name, value in design.items():
        cmd += ["--set", f"{name}={value}"]
    out = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
    return json.loads(out)["objectives"]


def main():
    sim = sys.argv[1]
    extra = sys.argv[2:]
    model_dir = "models"
    print("| concept | scenario | published F̃1 | ours F̃1 | ours / published |")
    print("|---|---|---|---|---|")
    worst = 0.0
    for model, scenario, design, published in DESIGNS:
        f1 = evaluate(sim, model_dir, model, scenario, design, extra)["F1"]
        ratio = f1 / published
        worst = max(worst, abs(ratio - 1))
        print(f"| {model} | {scenario} | {published} | {f1:.1f} | {ratio:.3f} |")
    print(f"\nlargest deviation: {100 * worst:.1f}%")


if __name__ == "__main__":
    main()
