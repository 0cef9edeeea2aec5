"""The Python module against the command-line programs: the same numbers bit for bit, the same
error texts, results independent of the thread count, and the batch throughput printed beside
the C++ batch's."""
import json
import re
import time

import numpy as np
import pytest

import torsion
from conftest import BUILD, app, model_path, run


def sim_json(model, *args):
    status, out, err = run(app("torsion-sim"), model_path(model), "--json", *args)
    assert status == 0, err
    return json.loads(out)


def random_designs(evaluator, n, seed=1):
    lower, upper = np.array(evaluator.bounds).T
    return np.random.default_rng(seed).uniform(lower, upper, size=(n, len(lower)))


@pytest.mark.parametrize(
    "model, scenario, sets, speeds",
    [("psptsTMF", "low", {}, None),
     ("DMF", "high", {"J_p": 1.25, "k_ps": 5000.0}, None),
     ("psptsTMF", "high", {"T_m": 2500.0}, (800.0, 1800.0, 21)),
     ("DMF_arc", "low", {}, (600.0, 2000.0, 8))])
def test_evaluate_is_torsion_sim_bit_for_bit(model, scenario, sets, speeds):
    args = ["--scenario", scenario]
    for name, value in sets.items():
        args += ["--set", "%s=%r" % (name, value)]
    if speeds:
        args += ["--speeds", "%r:%r:%d" % speeds]
    expected = sim_json(model, *args)
    ev = torsion.load(model_path(model)).evaluator(scenario=scenario, set=sets, speeds=speeds)
    f, status = ev.evaluate(ev.nominal, return_status=True)
    assert torsion.Status(int(status[0])) == torsion.Status.OK
    assert ev.objective_names == list(expected["objectives"])
    for name, value in zip(ev.objective_names, f):
        assert value == expected["objectives"][name], name  # exactly


def test_set_at_load_is_the_same_as_set_at_the_evaluator():
    a = torsion.load(model_path("DMF"), set={"T_m": 900.0}).evaluator()
    b = torsion.load(model_path("DMF")).evaluator(set={"T_m": 900.0})
    assert np.array_equal(a.evaluate(a.nominal), b.evaluate(b.nominal))


def test_errors_raise_model_or_usage_errors_with_torsion_sims_text(tmp_path):
    bad = tmp_path / "bad.yaml"
    text = open(model_path("DMF")).read().replace("stiffness: k_ps", "stifness: k_ps", 1)
    bad.write_text(text)
    with pytest.raises(torsion.ModelError) as caught:
        torsion.load(str(bad))
    message = str(caught.value)
    assert re.match(r".*bad\.yaml:\d+:\d+: couplings\.ps\.stifness: ", message), message
    status, _, err = run(app("torsion-sim"), str(bad))
    assert status == 2
    assert err.strip() == "error: " + message
    assert isinstance(caught.value, ValueError)
    model = torsion.load(model_path("DMF"))
    # A keyword that cannot be used is a UsageError, a ValueError as ModelError is.
    with pytest.raises(torsion.UsageError, match="did you mean 'J_p'"):
        model.evaluator(set={"J_px": 1.0})
    with pytest.raises(torsion.ModelError, match="no scenario 'medium'"):
        model.evaluator(scenario="medium")
    with pytest.raises(torsion.UsageError, match="speeds"):
        model.evaluator(speeds=(2000.0, 600.0, 10))
    with pytest.raises(torsion.UsageError, match=r"shape \(n, 4\)") as caught:
        model.evaluator().evaluate(np.zeros((3, 3)))
    assert isinstance(caught.value, ValueError)


def test_an_impossible_design_is_infeasible_and_an_idle_keyword_refused():
    """What --set refuses, evaluate() does not solve; rpm= on a model without pendulums, which
    would not act, is refused as torsion-sim's --speed is."""
    model = torsion.load(model_path("DMF"))
    ev = model.evaluator()
    designs = np.array([ev.nominal, ev.nominal])
    designs[1][ev.design_names.index("J_s")] = -1.0
    F, status = ev.evaluate(designs, return_status=True)
    assert list(status) == [int(torsion.Status.OK), int(torsion.Status.INFEASIBLE)]
    assert np.isfinite(F[0]).all() and np.isnan(F[1]).all()
    status, _, err = run(app("torsion-sim"), model_path("DMF"), "--set", "J_s=-1")
    assert status == 2 and "J_s = -1 is impossible" in err
    with pytest.raises(torsion.UsageError, match="rpm: has no effect"):
        model.modes(rpm=1000.0)


def test_a_modal_only_model_gives_modes_and_refuses_what_needs_more(tmp_path):
    path = tmp_path / "chain.yaml"
    path.write_text("format: 1\nname: chain\n"
                    "nodes: {a: {inertia: 0.3}, b: {inertia: 0.05}, v: {shaft: engine}}\n"
                    "couplings: {ab: {between: [a, b], stiffness: 4000},"
                    " bv: {between: [b, v], stiffness: 9000}}\n")
    model = torsion.load(str(path))
    modes = model.modes()
    assert len(modes) == 2
    assert all(abs(m["damping_ratio"]) < 1e-6 for m in modes)  # undamped (to the eigensolver)
    with pytest.raises(torsion.ModelError, match="evaluator\\(\\) needs torques"):
        model.evaluator()
    with pytest.raises(torsion.ModelError, match="time_history\\(\\) needs torques"):
        model.time_history(1000.0, end=1.0)


def test_keyword_numbers_are_finite_and_in_the_flags_limits():
    model = torsion.load(model_path("DMF"))
    for bad in (float("nan"), float("inf"), -1.0):
        with pytest.raises(ValueError, match="rpm: expected a number in"):
            model.time_history(bad, end=0.1)
        with pytest.raises(ValueError, match="rpm: expected a number in"):
            model.modes(rpm=bad)
        with pytest.raises(ValueError, match="end: expected a number in"):
            model.time_history(1000.0, end=bad)
        with pytest.raises(ValueError, match="step: expected a number in"):
            model.time_history(1000.0, end=0.1, step=bad)
    with pytest.raises(ValueError, match="step: more than 2e7 samples"):
        model.time_history(1000.0, end=1e4, step=1e-6)


def test_threads_do_not_change_results():
    ev = torsion.load(model_path("psptsTMF")).evaluator(scenario="low")
    x = random_designs(ev, 300)
    one = ev.evaluate(x, threads=1)
    two = ev.evaluate(x, threads=2)
    assert one.shape == (300, 5)
    assert np.array_equal(one, two)


def test_sweep_is_torsion_sim_sweep(tmp_path):
    status, _, err = run(app("torsion-sim"), model_path("DMF"), "--sweep", "--out", str(tmp_path))
    assert status == 0, err
    rows = [line.split(",") for line in open(tmp_path / "sweep_low.csv").read().split()]
    header, values = rows[0], np.array(rows[1:], dtype=float)
    sweep = torsion.load(model_path("DMF")).evaluator().sweep()
    assert np.array_equal(sweep["speeds_rpm"], values[:, 0])
    for column, name in enumerate(header):
        for stat in ("mean", "std"):
            if name.endswith("_" + stat):
                signal = name[: -len(stat) - 1]
                assert np.array_equal(sweep[stat][signal], values[:, column]), name


def test_steady_orbits_are_torsion_sim_steady_sweep(tmp_path):
    # The periodic orbits of a model with coupling laws: statistics and per-speed statuses.
    flags = ["--protocol", "steady", "--speeds", "600:2000:15"]
    status, _, err = run(app("torsion-sim"), model_path("DMF_arc"), "--sweep", *flags,
                         "--out", str(tmp_path))
    assert status == 0, err
    lines = open(tmp_path / "sweep_low.csv").read().split()
    header, rows = lines[0].split(","), [line.split(",") for line in lines[1:]]
    sweep = torsion.load(model_path("DMF_arc")).evaluator(
        protocol="steady", speeds=(600, 2000, 15)).sweep()
    column = header.index("g.torque_std")
    assert np.array_equal(sweep["std"]["g.torque"], [float(r[column]) for r in rows])
    assert sweep["orbit"] == [r[header.index("orbit")] for r in rows]
    for name in ("newton_iterations", "jump", "settle_periods", "window_periods",
                 "window_tolerance"):
        assert list(sweep[name]) == [float(r[header.index(name)]) for r in rows], name
    stable = [mu for mu, kind in zip(sweep["floquet_max"], sweep["orbit"]) if kind != "aperiodic"]
    assert stable and max(stable) <= 1 + 1e-6
    # A linear model's sweep has no orbits.
    assert "orbit" not in torsion.load(model_path("DMF")).evaluator(protocol="steady").sweep()


def test_modes_are_torsion_sim_modes():
    expected = sim_json("psptsTMF", "--modes")["modes"]
    modes = torsion.load(model_path("psptsTMF")).modes()
    assert len(modes) == len(expected)
    for a, b in zip(modes, expected):
        assert a["frequency_hz"] == b["frequency_hz"]
        assert a["damping_ratio"] == b["damping_ratio"]
        assert a["shape"] == b["shape"]


def test_time_history_is_torsion_sim_time(tmp_path):
    status, _, err = run(app("torsion-sim"), model_path("DMF"), "--time", "1000", "--end", "0.2",
                         "--out", str(tmp_path))
    assert status == 0, err
    rows = [line.split(",") for line in open(tmp_path / "time_1000rpm_low.csv").read().split()]
    header, values = rows[0], np.array(rows[1:], dtype=float)
    history = torsion.load(model_path("DMF")).time_history(1000.0, end=0.2)
    assert np.array_equal(history["time_s"], values[:, 0])
    for column, name in enumerate(header[1:], start=1):
        assert np.array_equal(history[name], values[:, column]), name


def test_modes_at_a_speed_are_torsion_sim_modes_at_it():
    expected = sim_json("DMF_CPVA", "--modes", "--speed", "1500")
    assert expected["speed_rpm"] == 1500
    modes = torsion.load(model_path("DMF_CPVA")).modes(rpm=1500.0)
    assert [m["frequency_hz"] for m in modes] == [m["frequency_hz"] for m in expected["modes"]]
    low = torsion.load(model_path("DMF_CPVA")).modes()  # the grid's lowest speed, 600 rpm
    assert low[2]["frequency_hz"] < modes[2]["frequency_hz"]


def test_runup_is_torsion_sim_runup(tmp_path):
    status, _, err = run(app("torsion-sim"), model_path("DMF_CPVA"), "--runup", "600:2000:3",
                         "--out", str(tmp_path))
    assert status == 0, err
    lines = open(tmp_path / "runup_orders_600-2000rpm_3s_low.csv").read().split()
    header = lines[0].split(",")
    values = np.array([[float(v) if v else np.nan for v in line.split(",")] for line in lines[1:]])
    result = torsion.load(model_path("DMF_CPVA")).runup(600.0, 2000.0, 3.0)
    cuts = result["order_cuts"]
    assert np.array_equal(cuts["speed_rpm"], values[:, 0])
    for name in ("ps.torque", "g.torque"):
        assert np.array_equal(cuts[name][3.0], values[:, header.index(name + "_order_3")]), name
    assert result["speed_rpm"][0] == 600.0 and abs(result["speed_rpm"][-1] - 2000.0) < 1.0
    # With coupling laws too (CVODES with event location, from the settled start).
    laws = torsion.load(model_path("DMF_arc")).runup(600.0, 2000.0, 3.0)
    assert np.all(np.isfinite(laws["order_cuts"]["g.torque"][3.0]))


def test_order_response_is_torsion_sim_orders(tmp_path):
    status, _, err = run(app("torsion-sim"), model_path("truck_driveline"), "--scenario", "first",
                         "--sweep", "--orders", "3,6", "--out", str(tmp_path))
    assert status == 0, err
    rows = [line.split(",") for line in open(tmp_path / "orders.csv").read().split()[1:]]
    result = torsion.load(model_path("truck_driveline")).order_response(
        scenario="first", signals=["dmf.torque", "tyre.torque"])
    assert result["orders"] == [3.0, 6.0]
    checked = 0
    for speed, signal, order, amplitude, phase in rows:
        if signal not in ("dmf.torque", "tyre.torque"):
            continue
        i = list(result["speed_rpm"]).index(float(speed))
        q = result["orders"].index(float(order))
        assert result[signal]["amplitude"][q][i] == float(amplitude)
        assert result[signal]["phase"][q][i] == float(phase)
        checked += 1
    assert checked == 2 * 2 * len(result["speed_rpm"])
    with pytest.raises(torsion.UsageError, match="orders: no torque of the model excites order 4.5"):
        torsion.load(model_path("DMF")).order_response(orders=[4.5])
    # With coupling laws: the periodic orbits' coefficients, and each speed's orbit.
    status, _, err = run(app("torsion-sim"), model_path("DMF_arc"), "--scenario", "high",
                         "--sweep", "--orders", "3", "--out", str(tmp_path / "arc"))
    assert status == 0, err
    lines = open(tmp_path / "arc" / "orders.csv").read().split()
    assert lines[0] == "speed_rpm,signal,order,amplitude,phase,orbit"
    result = torsion.load(model_path("DMF_arc")).order_response(scenario="high")
    assert result["orbit"] == ["periodic"] * len(result["speed_rpm"])
    checked = 0
    for speed, signal, _, amplitude, phase, orbit in (line.split(",") for line in lines[1:]):
        if signal not in result:
            continue
        checked += 1
        i = list(result["speed_rpm"]).index(float(speed))
        assert result[signal]["amplitude"][0][i] == float(amplitude)
        assert result[signal]["phase"][0][i] == float(phase)
        assert orbit == result["orbit"][i]
    assert checked == 2 * len(result["speed_rpm"])  # ps.torque and g.torque


def test_pareto_is_torsion_opts_front_and_independent_of_threads(tmp_path):
    status, _, err = run(app("torsion-opt"), model_path("DMF"), "--scenario", "low",
                         "--population", "12", "--generations", "3", "--no-refine", "--quiet",
                         "--out", str(tmp_path))
    assert status == 0, err
    rows = [line.split(",") for line in open(tmp_path / "low" / "pareto.csv").read().split()]
    header, values = rows[0], np.array(rows[1:], dtype=float)
    model = torsion.load(model_path("DMF"))
    one = model.pareto(scenario="low", population=12, generations=3, refine=False, threads=1)
    two = model.pareto(scenario="low", population=12, generations=3, refine=False, threads=2)
    assert np.array_equal(one["designs"], two["designs"])
    assert np.array_equal(one["objectives"], two["objectives"])
    designs = values[:, [header.index(name) for name in one["design_names"]]]
    assert np.array_equal(one["designs"], designs)
    objectives = values[:, [header.index(name) for name in one["objective_names"]]]
    assert np.array_equal(one["objectives"], objectives)


def test_study_keywords_are_the_declared_options():
    model = torsion.load(model_path("DMF"))
    with pytest.raises(ValueError, match=r"populaton: no such option \(did you mean 'population'\?\)"):
        model.pareto(populaton=12)
    with pytest.raises(ValueError, match="population: must satisfy population even"):
        model.pareto(population=13)
    with pytest.raises(ValueError, match="cov: must satisfy 0 < cov < 1, found 1.5"):
        model.sensitivity(method="mdrm", cov=1.5)
    with pytest.raises(ValueError, match="distribution: expected 'normal' or 'uniform'"):
        model.sensitivity(distribution="gauss")
    assert "crossover_eta: SBX distribution index" in torsion.Model.pareto.__doc__


def test_sensitivity_is_torsion_gsa():
    status, out, err = run(app("torsion-gsa"), model_path("DMF"), "--method", "mdrm", "--json")
    assert status == 0, err
    expected = json.loads(out)
    result = torsion.load(model_path("DMF")).sensitivity(method="mdrm")
    assert result["evaluations"] == expected["evaluations"]
    for k, objective in enumerate(result["objectives"]):
        assert list(expected["indices"][objective]) == result["parameters"]
        for j, parameter in enumerate(result["parameters"]):
            assert result["total"][k, j] == expected["indices"][objective][parameter]
            assert result["first"][k, j] == expected["first_order"][objective][parameter]


def test_batch_throughput_beside_the_cpp_batch():
    """A printout, not a timed assertion: 10 000 designs from Python against torsion_bench's
    C++ batch (1000 designs, one thread) in the same run."""
    ev = torsion.load(model_path("psptsTMF")).evaluator(scenario="low")
    x = random_designs(ev, 10000)
    start = time.perf_counter()
    f = ev.evaluate(x, threads=1)
    python_rate = len(x) / (time.perf_counter() - start)
    assert np.isfinite(f).all()
    bench = BUILD / "bench" / "torsion_bench"
    if not bench.exists():
        print("\n[ python batch ] %.0f designs/s on 1 thread (no torsion_bench)" % python_rate)
        return
    status, out, _ = run(str(bench), "--benchmark_filter=BM_Batch_psptsTMF/1/",
                         "--benchmark_format=json")
    cpp_rate = json.loads(out)["benchmarks"][0]["items_per_second"]
    print("\n[ python batch ] %.0f designs/s from Python, %.0f from C++ (1 thread): %.3f"
          % (python_rate, cpp_rate, python_rate / cpp_rate))
