#!/usr/bin/env bash
# The best fronts we can find by brute force: SEEDS long runs (population 200, 400 generations,
# with refinement) per concept and scenario, into results/brute/<seed>/. Compare one default
# run with their union: scripts/front_union.py 400 1.0 results/brute/*/MODEL/SCENARIO/pareto.csv
set -euo pipefail
cd "$(dirname "$0")/.."
seeds=${SEEDS:-5}
for seed in $(seq 1 "$seeds"); do
  build/apps/torsion-opt models/psptsTMF.yaml models/psptTMF.yaml models/pstsTMF.yaml \
    models/ptsTMF.yaml models/DMF.yaml --seed $((100 + seed)) --population 200 --generations 400 \
    --quiet --out "results/brute/$seed"
done
