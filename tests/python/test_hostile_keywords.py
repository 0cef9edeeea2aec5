# Keywords and arrays a Python user gets wrong: each refused before any work, with the keyword
# named (torsion.UsageError, a ValueError), as torsion-sim names its flag; a model's own mistake
# as torsion.ModelError at its file.
import math

import numpy as np
import pytest

import torsion
from conftest import model_path


@pytest.fixture(scope="module")
def dmf():
    return torsion.load(model_path("DMF"))


@pytest.fixture(scope="module")
def truck():
    return torsion.load(model_path("truck_driveline"))


CASES = [
    ("keyword_typo", lambda m: m.modes(scenaro="low"), TypeError,
     "modes\\(\\): unknown keyword 'scenaro' \\(did you mean 'scenario'\\?\\)"),
    ("keyword_typo_evaluator", lambda m: m.evaluator(tolerence=1e-9), TypeError,
     "unknown keyword 'tolerence' \\(did you mean 'tolerance'\\?\\)"),
    ("design_negative_inertia",
     lambda m: m.order_response(design=[-1.0, 0.11, 3938.0, 3.0]), torsion.UsageError,
     "design: J_p = -1 is impossible: it is the inertia of node 'p', which must be positive"),
    ("set_nan", lambda m: m.evaluator(set={"J_s": math.nan}), torsion.UsageError,
     "J_s: J_s = nan is not a finite number"),
    ("set_unknown", lambda m: m.evaluator(set={"J_x": 1.0}), torsion.UsageError,
     "has no parameter 'J_x' \\(did you mean 'J_p'\\?\\)"),
    ("set_impossible", lambda m: m.evaluator(set={"J_s": -1.0}), torsion.UsageError,
     "J_s = -1 is impossible"),
    ("scenario_unknown", lambda m: m.evaluator(scenario="lowe"), torsion.ModelError,
     "no scenario 'lowe' \\(did you mean 'low'\\?\\)"),
    ("designs_shape", lambda m: m.evaluator().evaluate(np.zeros((2, 3))), torsion.UsageError,
     "X: expected an array of shape \\(n, 4\\)"),
    ("runup_nan", lambda m: m.runup(from_rpm=math.nan, to_rpm=2000, seconds=3), ValueError,
     "the speeds must lie in \\(0, 1e5\\] rpm"),
    ("runup_negative", lambda m: m.runup(from_rpm=800, to_rpm=2000, seconds=-1), ValueError,
     "the duration must lie in \\(0, 1e4\\] s"),
    ("runup_too_long", lambda m: m.runup(from_rpm=800, to_rpm=20000, seconds=10000), ValueError,
     "a shorter ramp \\(at most 1802 s here\\)"),
    ("pareto_odd", lambda m: m.pareto(population=11), torsion.UsageError,
     "population: must satisfy population even"),
    ("pareto_unknown_keyword", lambda m: m.pareto(refine_method="SLSQP"), torsion.UsageError,
     "refine_method: no such option"),
    ("sensitivity_method", lambda m: m.sensitivity(method="sobol2"), torsion.UsageError,
     "method: unknown method 'sobol2' \\(did you mean 'sobol'\\?\\)"),
    ("sensitivity_method_case", lambda m: m.sensitivity(method="MDRM"), torsion.UsageError,
     "did you mean 'mdrm'"),
    ("sensitivity_cov", lambda m: m.sensitivity(cov=0.0), torsion.UsageError,
     "cov: must satisfy 0 < cov < 1"),
    ("signal_unknown", lambda m: m.time_history(1000.0, end=0.1, signals=["nope.torque"]),
     torsion.UsageError, "signals: no signal 'nope.torque'"),
    ("time_end_nan", lambda m: m.time_history(1000.0, end=math.nan), ValueError,
     "end: expected a number in"),
    ("modes_rpm_idle", lambda m: m.modes(rpm=1000.0), torsion.UsageError, "rpm: has no effect"),
]


@pytest.mark.parametrize("name,call,error,message", CASES, ids=[c[0] for c in CASES])
def test_a_hostile_keyword_is_refused_by_name(dmf, name, call, error, message):
    with pytest.raises(error, match=message):
        call(dmf)


def test_a_missing_file_is_a_model_error():
    with pytest.raises(torsion.ModelError, match="no such file"):
        torsion.load("/nonexistent/model.yaml")


def test_a_free_network_has_one_rule_for_means_and_the_exact_solver(truck):
    # From rest, a net mean torque accelerates the free driveline: a time history, not refused.
    history = truck.time_history(1000.0, end=0.2, set={"T_road": 0.0})
    assert all(np.isfinite(history[k]).all() for k in history)
    with pytest.raises(torsion.UsageError, match="solver: the exact solver is the modal closed"):
        truck.evaluator(solver="exact", protocol="transient", duration=2.0)
