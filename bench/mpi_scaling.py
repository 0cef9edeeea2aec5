"""MPI scaling of torsion-opt on this machine, one run: a nonlinear study (DMF_arc, event-driven,
~0.3 s per design) with 1 and 2 ranks of one thread each (and 1 rank of 2 threads beside it),
and what the ranks cost per generation for a microsecond-cost linear model (psptsTMF): rank 0's
time in MPI calls, from which the evaluation cost above which 2 ranks pay off. Read the search times from
summary.json. Run on an otherwise idle machine:

    python3 bench/mpi_scaling.py build
"""
import json
import os
import pathlib
import subprocess
import sys
import tempfile

build = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else "build").resolve()
source = pathlib.Path(__file__).resolve().parents[1]
opt = str(build / "apps" / "torsion-opt")
env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
work = pathlib.Path(tempfile.mkdtemp(prefix="torsion_mpi_scaling_"))


def search_seconds(model, ranks, threads, args, label):
    out = work / label
    cmd = (["mpirun", "--oversubscribe", "-n", str(ranks)] if ranks > 1 else [])
    cmd += [opt, str(source / "models" / (model + ".yaml")), "--scenario", "low", "--quiet",
            "--no-refine", "--threads", str(threads), "--out", str(out)] + args
    subprocess.run(cmd, check=True, env=env, capture_output=True)
    summary = json.load(open(out / "low" / "summary.json"))
    return summary["timings_s"]["search"], summary.get("processes")


nonlinear = ["--population", "16", "--generations", "3"]
one, _ = search_seconds("DMF_arc", 1, 1, nonlinear, "arc_1x1")
two, report = search_seconds("DMF_arc", 2, 1, nonlinear, "arc_2x1")
threads, _ = search_seconds("DMF_arc", 1, 2, nonlinear, "arc_1x2")
designs = 16 * 4
print("DMF_arc, %d designs: 1 rank × 1 thread %.2f s, 2 ranks × 1 thread %.2f s (%.2f×), "
      "1 rank × 2 threads %.2f s (%.2f×); idle fraction with 2 ranks %.3f, items per rank %s"
      % (designs, one, two, one / two, threads, one / threads, report["idle_fraction"],
         report["items_per_rank"]))

linear = ["--population", "100", "--generations", "50"]
generations = 51
one, _ = search_seconds("psptsTMF", 1, 1, linear, "tmf_1x1")
two, report = search_seconds("psptsTMF", 2, 1, linear, "tmf_2x1")
threads, _ = search_seconds("psptsTMF", 1, 2, linear, "tmf_1x2")
per_design = one / (100 * generations)
communication = report["communication_s"] / generations  # rank 0's time in MPI
print("psptsTMF, 100 × 50: 1 rank × 1 thread %.3f s (%.1f µs per design), 2 ranks × 1 thread "
      "%.3f s (%.2f×), 1 rank × 2 threads %.3f s (%.2f×); MPI's own cost %.0f µs per generation "
      "of 100, so ranks pay off (against one process) above about %.1f µs per design"
      % (one, 1e6 * per_design, two, one / two, threads, one / threads, 1e6 * communication,
         1e6 * 2 * communication / 100))
