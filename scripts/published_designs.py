#!/usr/bin/env python3
"""The ten optimized designs of the reference paper (Tables 1-2) and their published F~1.

Evaluates each with `torsion-sim --json` and prints published vs. ours: the table of docs/guide/reproducing-the-paper.md.
Usage: published_designs.py PATH/TO/torsion-sim [extra args]
"""
import json
import pathlib
import subprocess
import sys

import yaml

MODELS = pathlib.Path(__file__).resolve().parents[1] / "models"


def published_designs():
    """[(model, scenario, {design parameter: value}, published F~1)] from the data file."""
    with open(MODELS / "published" / "designs.yaml") as f:
        return [(d["model"], d["scenario"], d["design"], d["f1"]) for d in yaml.safe_load(f)]


def evaluate(sim, model_dir, model, scenario, design, extra):
    cmd = [sim, f"{model_dir}/{model}.yaml", "--scenario", scenario, "--json"] + extra
    for name, value in design.items():
        cmd += ["--set", f"{name}={value}"]
    out = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
    return json.loads(out)["objectives"]


def main():
    sim = sys.argv[1]
    extra = sys.argv[2:]
    model_dir = str(MODELS)
    print("| concept | scenario | published F̃1 | ours F̃1 | ours / published |")
    print("|---|---|---|---|---|")
    worst = 0.0
    for model, scenario, design, published in published_designs():
        f1 = evaluate(sim, model_dir, model, scenario, design, extra)["F1"]
        ratio = f1 / published
        worst = max(worst, abs(ratio - 1))
        print(f"| {model} | {scenario} | {published} | {f1:.1f} | {ratio:.3f} |")
    print(f"\nlargest deviation: {100 * worst:.1f}%")


if __name__ == "__main__":
    main()
