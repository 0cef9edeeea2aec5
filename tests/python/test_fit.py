# Model.fit against torsion-fit: one record (fit.json), the same numbers, on any thread count;
# the shipped script's synthetic data recovered within the intervals.
import json
import sys

import pytest
import torsion
from conftest import SOURCE, app, model_path, run

TRUTH = {"k_ps": 8000.0, "c_ps": 40.0, "k_pt": 5000.0, "c_pt": 20.0, "k_ts": 3000.0}


def synthetic(tmp_path, noise="0.02"):
    data = tmp_path / "measured.csv"
    sets = [a for name, value in TRUTH.items() for a in ("--set", f"{name}={value}")]
    status, _, err = run(sys.executable, str(SOURCE / "scripts" / "synthetic_order_data.py"),
                         model_path("psptsTMF"), *sets, "--orders", "3",
                         "--signals", "g.torque,ps.torque", "--noise", noise, "--seed", "3",
                         "--sim", app("torsion-sim"), "--out", str(data))
    assert status == 0, err
    return data


def test_fit_is_torsion_fits_record_and_independent_of_threads(tmp_path):
    data = synthetic(tmp_path)
    status, _, err = run(app("torsion-fit"), model_path("psptsTMF"), "--data", str(data),
                         "--fit", ",".join(TRUTH), "--starts", "4", "--out", str(tmp_path / "f"))
    assert status == 0, err
    record = json.load(open(tmp_path / "f" / "fit.json"))
    model = torsion.load(model_path("psptsTMF"))
    one = model.fit(str(data), parameters=list(TRUTH), starts=4, threads=1)
    two = model.fit([str(data)], parameters=list(TRUTH), starts=4, threads=2)
    assert one == two
    for key in ("estimates", "standard_errors", "intervals", "correlation", "cost", "starts"):
        assert one[key] == record[key], key
    # The truth lies in the 95% intervals (2% noise, seed 3).
    for name, value in TRUTH.items():
        low, high = one["intervals"][name]
        assert low <= value <= high, name
    assert one["sigma_given"] is True and one["unidentified"] is None


def test_fit_keywords_are_checked_before_the_fit(tmp_path):
    data = str(synthetic(tmp_path))
    model = torsion.load(model_path("psptsTMF"))
    with pytest.raises(torsion.UsageError, match="parameters: 'k_v' is a fixed parameter"):
        model.fit(data, parameters=["k_v"])
    with pytest.raises(torsion.UsageError, match="startz: no such option"):
        model.fit(data, parameters=["k_ps"], startz=3)
    with pytest.raises(torsion.UsageError, match="loss: expected none, huber"):
        model.fit(data, parameters=["k_ps"], loss="huber")
    with pytest.raises(torsion.UsageError, match="^data: give the measured order responses"):
        model.fit(parameters=["k_ps"])
    with pytest.raises(torsion.UsageError, match="^parameters: name the parameters to fit"):
        model.fit(data)
    with pytest.raises(torsion.ModelError, match="nothere.csv: cannot read the data file"):
        model.fit(str(tmp_path / "nothere.csv"), parameters=["k_ps"])
