#!/usr/bin/env python3
"""Synthetic order measurements of a model: its steady-state order responses (torsion-sim
--sweep --orders) at a "true" design, with Gaussian noise of a known relative sigma added to
each amplitude, written as torsion-fit reads them (speed_rpm,signal,order,amplitude,sigma).

    scripts/synthetic_order_data.py models/psptsTMF.yaml --set k_ps=8000 --set c_ps=40 \\
        --orders 3 --signals g.torque,ps.torque --noise 0.02 --seed 1 --out measured.csv

The same model, design, noise and seed give the same file.
"""
import argparse
import csv
import os
import random
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("model")
    parser.add_argument("--scenario", help="the model's scenario (default: its first)")
    parser.add_argument("--set", action="append", default=[], metavar="NAME=VALUE",
                        help="the true design's values (repeatable)")
    parser.add_argument("--orders", required=True, help="orders to measure: 1.5,3 or FROM:TO:STEP")
    parser.add_argument("--signals", default="", help="comma-separated (default: every torque)")
    parser.add_argument("--noise", type=float, default=0.02,
                        help="sigma of each amplitude, as a share of it (default 0.02)")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--sim", default=os.path.join(HERE, "..", "build", "apps", "torsion-sim"))
    parser.add_argument("--out", required=True, help="the CSV file to write")
    args = parser.parse_args()
    if not args.noise >= 0:
        sys.exit("--noise: expected a share >= 0")
    with tempfile.TemporaryDirectory() as folder:
        command = [args.sim, args.model, "--sweep", "--orders", args.orders, "--out", folder]
        if args.scenario:
            command += ["--scenario", args.scenario]
        for value in args.set:
            command += ["--set", value]
        done = subprocess.run(command, capture_output=True, text=True)
        if done.returncode != 0:
            sys.exit(done.stderr.strip())
        with open(os.path.join(folder, "orders.csv")) as f:
            rows = list(csv.DictReader(f))
    signals = args.signals.split(",") if args.signals else None
    known = sorted({row["signal"] for row in rows})
    for name in signals or []:
        if name not in known:
            sys.exit(f"--signals: unknown signal '{name}' (the model's: {', '.join(known)})")
    noise = random.Random(args.seed)
    with open(args.out, "w") as out:
        out.write("speed_rpm,signal,order,amplitude,sigma\n")
        for row in rows:
            if signals is None and not row["signal"].endswith(".torque"):
                continue
            if signals is not None and row["signal"] not in signals:
                continue
            amplitude = float(row["amplitude"])
            sigma = args.noise * amplitude
            measured = amplitude + noise.gauss(0.0, sigma) if sigma > 0 else amplitude
            out.write(f"{row['speed_rpm']},{row['signal']},{row['order']},{measured!r},"
                      f"{sigma if sigma > 0 else 1.0!r}\n")


if __name__ == "__main__":
    main()
