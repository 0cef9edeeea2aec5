#!/usr/bin/env python3
"""Two torsion_bench binaries side by side, on a shared and noisy machine.

    bench/compare_binaries.py OLD_BENCH NEW_BENCH [--filter REGEX] [--rounds 5]

Runs the two binaries alternately, `rounds` times each (so a slow minute hits both), and
prints a Markdown table of the fastest time per benchmark of each (the least disturbed run)
and their ratio. Benchmarks that only one binary has show a dash for the other.
"""
import argparse
import json
import subprocess


def run(binary, pattern):
    out = subprocess.run(
        [binary, f"--benchmark_filter={pattern}", "--benchmark_format=json"],
        check=True, capture_output=True, text=True).stdout
    times = {}
    for b in json.loads(out)["benchmarks"]:
        factor = {"ns": 1e-3, "us": 1.0, "ms": 1e3, "s": 1e6}[b["time_unit"]]
        times[b["name"]] = b["real_time"] * factor  # µs
    return times


def shown(us):
    if us is None:
        return "–"
    return f"{us / 1000:.3g} ms" if us >= 1000 else f"{us:.3g} µs"


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("old")
    parser.add_argument("new")
    parser.add_argument("--filter", default="psptsTMF|DMF|Chain")
    parser.add_argument("--rounds", type=int, default=5)
    args = parser.parse_args()
    best = {"old": {}, "new": {}}
    order = []
    for _ in range(args.rounds):
        for which, binary in (("old", args.old), ("new", args.new)):
            for name, us in run(binary, args.filter).items():
                if name not in order:
                    order.append(name)
                best[which][name] = min(us, best[which].get(name, us))
    print("| benchmark | old | new | old / new |")
    print("|---|---|---|---|")
    for name in order:
        old, new = best["old"].get(name), best["new"].get(name)
        ratio = f"{old / new:.2f}×" if old and new else "–"
        print(f"| {name} | {shown(old)} | {shown(new)} | {ratio} |")


if __name__ == "__main__":
    main()
