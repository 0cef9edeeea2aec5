"""torsion-opt and torsion-gsa under `mpirun -n 3` against one process: the same pareto.csv
byte for byte, the same summary.json apart from timings and the ranks' report, the same
sensitivity indices; resume across rank counts (stop with 3 ranks, resume with 2); a killed
worker ends the run with the checkpoint intact and the rank named, and --resume finishes it.

    mpi_test.py BUILD_DIR SOURCE_DIR
"""
import json
import os
import pathlib
import signal
import subprocess
import sys
import tempfile
import time

BUILD, SOURCE = (pathlib.Path(p).resolve() for p in sys.argv[1:3])
OPT, GSA = str(BUILD / "apps" / "torsion-opt"), str(BUILD / "apps" / "torsion-gsa")
# CI runs as root; the machine has 2 cores.
ENV = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
           OMPI_MCA_rmaps_base_oversubscribe="1")
MPIRUN = ["mpirun", "--oversubscribe", "-n"]
work = pathlib.Path(tempfile.mkdtemp(prefix="torsion_mpi_"))


def run(args, ranks=1, check=True):
    cmd = (MPIRUN + [str(ranks)] if ranks > 1 else []) + args
    done = subprocess.run(cmd, capture_output=True, text=True, env=ENV)
    if check and done.returncode != 0:
        sys.exit("failed (%d): %s\n%s" % (done.returncode, " ".join(cmd), done.stderr))
    return done


def summary_without_timings(path):
    s = json.load(open(path))
    s.pop("processes", None)
    s["timings_s"] = None
    s["evaluations"].pop("per_second")
    return s


def same_study(a, b, scenario):
    pa, pb = (d / scenario / "pareto.csv" for d in (a, b))
    assert pa.read_bytes() == pb.read_bytes(), "pareto.csv differs: %s %s" % (pa, pb)
    sa, sb = (summary_without_timings(d / scenario / "summary.json") for d in (a, b))
    assert sa == sb, "summary.json differs beyond timings"


# A nonlinear model on 6 speeds (DMF_arc: stages, friction, backlash; event-driven).
arc = work / "DMF_arc6.yaml"
arc.write_text((SOURCE / "models" / "DMF_arc.yaml").read_text()
               .replace("points: 141", "points: 6")
               .replace("baseline: DMF.yaml", "baseline: %s" % (SOURCE / "models" / "DMF.yaml")))
dmf = str(SOURCE / "models" / "DMF.yaml")

# 1. Linear, with the refinement: one process against three ranks.
small = ["--scenario", "low", "--population", "20", "--generations", "5", "--quiet"]
run([OPT, dmf, "--out", str(work / "dmf1")] + small)
three = run([OPT, dmf, "--out", str(work / "dmf3")] + small, ranks=3)
same_study(work / "dmf1", work / "dmf3", "low")
report = json.load(open(work / "dmf3" / "low" / "summary.json"))["processes"]
assert report["ranks"] == 3 and len(report["items_per_rank"]) == 3, report
assert all(n > 0 for n in report["items_per_rank"]), report
print("linear DMF, 3 ranks: pareto.csv and summary identical; items per rank %s, idle %.2f"
      % (report["items_per_rank"], report["idle_fraction"]))

# 2. Nonlinear, search only.
tiny = ["--scenario", "low", "--population", "8", "--generations", "3", "--no-refine", "--quiet"]
run([OPT, str(arc), "--out", str(work / "arc1")] + tiny)
run([OPT, str(arc), "--out", str(work / "arc3")] + tiny, ranks=3)
same_study(work / "arc1", work / "arc3", "low")
print("nonlinear DMF_arc, 3 ranks: identical")

# 3. Sensitivity: M-DRM and Sobol.
for method in ("mdrm", "sobol"):
    args = [GSA, dmf, "--method", method, "--samples", "256", "--json"]
    one, many = run(args).stdout, run(args, ranks=3).stdout
    assert one == many, method
    print("torsion-gsa %s, 3 ranks: identical JSON" % method)

# The reference for 4 and 5: one process, uninterrupted.
long = ["--scenario", "low", "--population", "8", "--generations", "40", "--no-refine",
        "--quiet", "--checkpoint-every", "0"]
run([OPT, str(arc), "--out", str(work / "whole")] + long)
whole = (work / "whole" / "low" / "pareto.csv").read_bytes()


def start(out, ranks):
    return subprocess.Popen(MPIRUN + [str(ranks), OPT, str(arc), "--out", str(out)] + long,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=ENV)


def wait_for_generation(out, generation, process):
    checkpoint = out / "low" / "checkpoint.json"
    deadline = time.time() + 300
    while time.time() < deadline and process.poll() is None:
        try:
            if json.load(open(checkpoint))["state"]["generation"] >= generation:
                return
        except (OSError, ValueError, KeyError):
            pass
        time.sleep(0.05)
    sys.exit("no checkpoint of generation %d in %s" % (generation, out))


# 4. Stopped (SIGINT to mpirun) with 3 ranks, resumed with 2.
process = start(work / "stopped", 3)
wait_for_generation(work / "stopped", 5, process)
process.send_signal(signal.SIGINT)
_, err = process.communicate(timeout=120)
assert process.returncode != 0, "the stopped run did not say so"
checkpoint = json.load(open(work / "stopped" / "low" / "checkpoint.json"))
stopped_at = checkpoint["state"]["generation"]
assert stopped_at < 40, "the run finished before the stop"
# As without MPI: the partial front is written (mpirun's own exit status is 1, not 130).
assert json.load(open(work / "stopped" / "low" / "summary.json"))["partial"] is True
assert "interrupted: the partial front" in err, err
run([OPT, str(arc), "--out", str(work / "stopped"), "--resume"] + long, ranks=2)
assert (work / "stopped" / "low" / "pareto.csv").read_bytes() == whole
print("stopped at generation %d with 3 ranks (exit %d), resumed with 2: the same front"
      % (stopped_at, process.returncode))

# 5. A worker killed: the run ends, naming the rank; the checkpoint is whole; --resume ends it.
process = start(work / "killed", 3)
wait_for_generation(work / "killed", 5, process)
children = subprocess.run(["ps", "-o", "pid=", "--ppid", str(process.pid)],
                          capture_output=True, text=True).stdout.split()
ranks = [int(pid) for pid in children
         if "torsion-opt" in open("/proc/%s/cmdline" % pid).read()]
assert len(ranks) == 3, children
os.kill(ranks[-1], signal.SIGKILL)
_, err = process.communicate(timeout=120)
assert process.returncode != 0
assert "rank" in err, err
json.load(open(work / "killed" / "low" / "checkpoint.json"))  # whole JSON
run([OPT, str(arc), "--out", str(work / "killed"), "--resume"] + long)
assert (work / "killed" / "low" / "pareto.csv").read_bytes() == whole
named = [line for line in err.splitlines() if "rank" in line][0].strip()
print("a worker killed: mpirun ends (exit %d): \"%s\"; resumed with 1 process: the same front"
      % (process.returncode, named))
