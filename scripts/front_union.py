#!/usr/bin/env python3
"""Hypervolume of each pareto.csv and of their union (the best front known).

Usage: front_union.py REF_F1 REF_F2 pareto.csv... — the columns F1 and F2 are read.
"""
import csv
import sys


def front(rows):
    pts = sorted(set(rows))
    out, best = [], float("inf")
    for f1, f2 in pts:
        if f2 < best:
            out.append((f1, f2))
            best = f2
    return out


def hypervolume(points, r1, r2):
    hv, ceiling = 0.0, r2
    for f1, f2 in front([p for p in points if p[0] < r1 and p[1] < r2]):
        hv += (r1 - f1) * (ceiling - f2)
        ceiling = f2
    return hv


def read(path):
    with open(path) as f:
        return [(float(r["F1"]), float(r["F2"])) for r in csv.DictReader(f)]


def main():
    r1, r2 = float(sys.argv[1]), float(sys.argv[2])
    union = []
    for path in sys.argv[3:]:
        pts = read(path)
        union += pts
        print(f"{hypervolume(pts, r1, r2):.4f}  {path}")
    print(f"{hypervolume(union, r1, r2):.4f}  union of {len(sys.argv) - 3} fronts")


if __name__ == "__main__":
    main()
