"""Calibration against the paper's launch tables with an honest split (issue 8).

Fitted on tab:AoAComparisonStats (L1-L4; L3 is launch 5), validated on launches 1-4 of
tab:LaunchComparisonStats.  The split is tested by its consequence: changing the validation
launches' measurements changes no fitted number; changing a training launch does.
"""

from __future__ import annotations

import json
import subprocess
import sys
import time
from importlib import resources

import numpy as np
import pytest

import ringwing as rw
from ringwing.aero.registry import available_models, calibrated_model, calibration_record, get_model
from ringwing.experiment import calibration as cal

NAME = "k-omega-sst@2-calibrated"
KEYS = {
    "train",
    "validation",
    "fitted",
    "validation_mape_distance_pct_before",
    "validation_mape_distance_pct_after",
    "validation_mape_time_pct_before",
    "validation_mape_time_pct_after",
}
ROW_KEYS = {
    "launch",
    "distance_err_pct_before",
    "distance_err_pct_after",
    "time_err_pct_before",
    "time_err_pct_after",
}


@pytest.fixture(scope="module")
def result():
    return cal.calibrate()


def _launches_file(tmp_path, change: dict):
    """The shipped launches file with the distance of the named launches multiplied."""
    lines = (resources.files("ringwing") / "data" / "launches.csv").read_text(encoding="utf-8").splitlines()
    out = []
    for line in lines:
        cells = line.split(",")
        if not line.startswith("#") and cells[0] in change:
            cells[11] = f"{float(cells[11]) * change[cells[0]]:.3f}"  # distance_m
        out.append(",".join(cells))
    path = tmp_path / "launches.csv"
    path.write_text("\n".join(out) + "\n", encoding="utf-8")
    return path


def test_the_split_is_honest(result, tmp_path):
    assert set(cal.TRAIN).isdisjoint(cal.VALIDATION)
    assert "launch5" not in cal.VALIDATION and "L3" in cal.TRAIN  # launch 5 is L3: trained on, not validated
    assert result["train"] == ["L1", "L2", "L3", "L4"]
    assert [row["launch"] for row in result["validation"]] == ["launch1", "launch2", "launch3", "launch4"]
    assert result["fit"]["dof"] == 8 - 2  # distance and time aloft of four launches, two parameters
    # the validation measurements do not enter the fit ...
    moved = cal.calibrate(_launches_file(tmp_path, {"launch1": 1.1, "launch2": 0.9, "launch4": 1.2}))
    assert moved["fitted"] == result["fitted"]
    assert (
        moved["validation"][0]["distance_err_pct_after"] != result["validation"][0]["distance_err_pct_after"]
    )
    # ... a training measurement does
    (tmp_path / "launches.csv").unlink()
    trained = cal.calibrate(_launches_file(tmp_path, {"L1": 0.95}))
    assert trained["fitted"]["cd"][0] != pytest.approx(result["fitted"]["cd"][0], rel=1e-6)


def test_the_json_keys_and_the_reported_numbers(result):
    assert set(result) >= KEYS
    assert all(set(row) == ROW_KEYS for row in result["validation"])
    assert set(result["fitted"]) == {"cl", "cd"} and all(len(v) == 2 for v in result["fitted"].values())
    before = [abs(r["distance_err_pct_before"]) for r in result["validation"]]
    assert result["validation_mape_distance_pct_before"] == pytest.approx(np.mean(before))
    # what the table version k-omega-sst@2 gives before (README: launch 1 +5.4 %, 0.3 %)
    assert result["validation"][0]["distance_err_pct_before"] == pytest.approx(5.4, abs=0.05)
    assert result["validation"][0]["time_err_pct_before"] == pytest.approx(0.3, abs=0.05)
    assert result["fit"]["converged"]
    # measured (docs/experiment.md): the distance MAPE falls from 6.5 to 5.0 %, time aloft stays at
    # 3.2-3.3 %; the target of 4 % each is met for time aloft only
    assert result["validation_mape_distance_pct_after"] < result["validation_mape_distance_pct_before"]
    assert result["validation_mape_distance_pct_after"] == pytest.approx(5.0, abs=0.1)
    assert result["validation_mape_time_pct_after"] == pytest.approx(3.3, abs=0.1)


def test_the_shipped_model_is_this_calibration_with_its_provenance(result):
    record = calibration_record(NAME)
    assert record["base_model"] == "k-omega-sst@2" and record["name"] == NAME
    assert record["fitted_on"]["launches"] == list(cal.TRAIN)
    assert record["base_table_digest"] == get_model("k-omega-sst@2").data_digest()
    assert record["fitted_on"]["training_rows_sha256"] == cal.training_digest()
    assert not set(cal.VALIDATION_KEYS) & set(record["calibration"])  # tests/test_no_hidden_choice.py
    # rerunning gives the shipped numbers: to 1e-7 of the scale (about 1e-6 of its one-sigma
    # uncertainty); another machine's scipy and BLAS move the least-squares optimum by about 1e-9
    for name, (value, sigma) in result["fitted"].items():
        assert record["scales"][name] == pytest.approx(value, rel=1e-7)
        assert record["sigma"][name] == pytest.approx(sigma, rel=1e-6)
    assert len(record["date"]) == 10 and record["ringwing_version"]


def test_the_calibrated_model_flies_with_its_scales_applied():
    """simulate(aero=NAME) flies the base table with the fitted cl and cd scales, to 1e-9 m."""
    assert NAME in available_models()
    launch = rw.Launch(speed=15.94, angle_deg=11.77, spin_hz=18.5, height=1.4)
    scales = calibration_record(NAME)["scales"]
    calibrated = rw.simulate("xzylo-painted", launch, aero=NAME).summary()
    scaled = rw.simulate("xzylo-painted", launch, aero="k-omega-sst@2", scales=scales).summary()
    assert calibrated["aero"] == NAME
    assert calibrated["distance_m"] == pytest.approx(scaled["distance_m"], abs=1e-9)
    assert calibrated["time_aloft_s"] == pytest.approx(scaled["time_aloft_s"], abs=1e-9)
    plain = rw.simulate("xzylo-painted", launch, aero="k-omega-sst@2").summary()
    assert calibrated["distance_m"] < plain["distance_m"] - 0.5  # more drag: launch 1 lands 1 m shorter
    model = calibrated_model(NAME)
    assert "fitted on L1, L2, L3, L4" in model.provenance
    # the family of tables is scaled alike: its nominal member is the calibrated table
    members = model.family.stacked_kernels({})
    base = get_model("k-omega-sst@2").family.stacked_kernels({})
    np.testing.assert_allclose(members.cd_coef, base.cd_coef * scales["cd"], rtol=0, atol=0)
    np.testing.assert_allclose(members.cl_coef, base.cl_coef * scales["cl"], rtol=0, atol=0)


def test_ringwing_calibrate_prints_the_table_in_under_30_s():
    started = time.perf_counter()
    out = subprocess.run(
        [sys.executable, "-m", "ringwing", "calibrate"], capture_output=True, text=True, check=True
    )
    elapsed = time.perf_counter() - started
    assert elapsed < 30, f"ringwing calibrate took {elapsed:.1f} s (target 30 s)"
    text = out.stdout
    assert "fitted on L1, L2, L3, L4" in text and "validation on launches 1-4" in text
    assert text.count("launch") >= 4 and "MAPE" in text and NAME in text
    data = json.loads(
        subprocess.run(
            [sys.executable, "-m", "ringwing", "calibrate", "--json"],
            capture_output=True,
            text=True,
            check=True,
        ).stdout
    )
    assert set(data) >= KEYS


def test_the_validation_on_the_launches_no_choice_saw(result):
    """Launch 1's measured time is a threshold of the tables' tests (docs/aero.md, 'What saw which
    measurement'): the honest validation is on launches 2-4; issue 19 measured 5.76 % and 4.19 %."""
    assert result["unseen_validation"] == ["launch2", "launch3", "launch4"]
    after = [r for r in result["validation"] if r["launch"] != "launch1"]
    assert result["unseen_validation_mape_distance_pct_after"] == pytest.approx(
        np.mean([abs(r["distance_err_pct_after"]) for r in after])
    )
    assert result["unseen_validation_mape_distance_pct_after"] == pytest.approx(5.76, abs=0.01)
    assert result["unseen_validation_mape_time_pct_after"] == pytest.approx(4.19, abs=0.01)
    assert result["unseen_validation_mape_distance_pct_before"] == pytest.approx(6.83, abs=0.01)
