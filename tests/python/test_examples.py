"""The examples under examples/python run and print what they promise (small sizes)."""
import os
import subprocess
import sys

from conftest import BUILD, SOURCE


def example(name, *args):
    env = dict(os.environ, PYTHONPATH=str(BUILD / "python"))
    done = subprocess.run([sys.executable, str(SOURCE / "examples" / "python" / name), *args],
                          capture_output=True, text=True, env=env)
    assert done.returncode == 0, done.stderr
    return done.stdout


def test_monte_carlo_robustness():
    out = example("monte_carlo_robustness.py", "500")
    assert "F̃1 of the published psptsTMF (low): 109.68" in out
    assert "500 draws (500 evaluated)" in out


def test_scipy_minimize_f1():
    out = example("scipy_minimize_f1.py", "5")
    assert "differential_evolution: F̃1" in out and "L-BFGS-B polish" in out


def test_pareto_front_plot(tmp_path):
    png = tmp_path / "fronts.png"
    out = example("pareto_front_plot.py", str(png), "3")
    assert png.stat().st_size > 10000, out
