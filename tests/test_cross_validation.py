"""Leave-one-launch-out cross-validation (issue 19, 'Targets'): pinned keys, no leak, the figures.

The cheap path cross-validates four of the eight flights with two candidate scale sets (about
5 s); every property asserted there (the keys, a held-out launch never in its training set, its
numbers entering nothing but its own errors, the counts behind the coverages) holds for any set
of launches.  One full run (8 folds, about 20 s on a quiet machine) pins the figures that
docs/experiment.md reports, through the command line.
"""

from __future__ import annotations

import dataclasses
import json

import numpy as np
import pytest
from scipy.stats import norm

from ringwing.cli import main
from ringwing.experiment import crossval
from ringwing.experiment.launches import load_launches
from tests._launch_files import write_launches

FOLD_KEYS = {
    "held_out",
    "distance_err_pct",
    "time_aloft_err_pct",
    "distance_in_68",
    "distance_in_95",
    "time_aloft_in_68",
    "time_aloft_in_95",
}
TOP_KEYS = {"folds", "mape_distance_pct", "mape_time_aloft_pct", "coverage_68", "coverage_95"}
ROWS = {m.id: m for m in load_launches()}
SUBSET = [ROWS[name] for name in ("launch1", "launch3", "L2", "L4")]
CHEAP = ((), ("cd",))


@pytest.fixture(scope="module")
def cheap():
    return crossval.cross_validate(launches=SUBSET, candidates=CHEAP)


def test_the_pinned_keys(cheap):
    assert set(cheap) >= TOP_KEYS and set(cheap["uncalibrated"]) >= TOP_KEYS
    assert cheap["unseen"]["launches"] == ["launch3"] and cheap["unseen"]["of"] == 2  # no choice saw it
    assert cheap["table_family"] == [
        "sep_onset_deg",
        "sep_width_deg",
        "drag_exponent",
        "cn90",
        "cop_exponent",
    ]
    assert [f["held_out"] for f in cheap["folds"]] == ["launch1", "launch3", "L2", "L4"]
    assert all(set(f) == FOLD_KEYS for f in cheap["folds"] + cheap["uncalibrated"]["folds"])
    json.dumps(cheap, allow_nan=False)  # plain JSON, no NaN


def test_each_fold_trains_on_the_others_only(cheap):
    for detail in cheap["details"]:
        assert detail["held_out"] not in detail["train"] and len(detail["train"]) == 3
        assert set(detail["aicc"]) == {"none", "cd"} and detail["fitted"] in ([], ["cd"])


def test_the_figures_are_the_folds_counted(cheap):
    folds, details = cheap["folds"], cheap["details"]
    assert cheap["mape_distance_pct"] == pytest.approx(np.mean([abs(f["distance_err_pct"]) for f in folds]))
    inside = [f[f"{q}_in_68"] for f in folds for q in ("distance", "time_aloft")]
    assert cheap["coverage_68"] == sum(inside) / 8 and cheap["coverage_68_binomial"]["inside"] == sum(inside)
    for fold, detail in zip(folds, details, strict=True):
        for q in ("distance", "time_aloft"):  # inside the 68 % interval exactly when |z| <= 1
            assert fold[f"{q}_in_68"] == (abs(detail["z"][q]) <= 1.0)
            assert fold[f"{q}_in_95"] == (abs(detail["z"][q]) <= norm.ppf(0.975))
            terms = sum(s**2 for s in (t[q] for t in detail["sigma_terms"].values()))
            assert detail["sigma"][q] == pytest.approx(np.sqrt(terms), rel=1e-12)


def test_the_uncalibrated_fold_is_the_table_as_is(cheap):
    # README / ringwing launches: k-omega-sst@2 flies launch 1 +5.4 % in distance, +0.3 % in time
    launch1 = cheap["uncalibrated"]["folds"][0]
    assert launch1["distance_err_pct"] == pytest.approx(5.4, abs=0.05)
    assert launch1["time_aloft_err_pct"] == pytest.approx(0.3, abs=0.05)
    assert cheap["uncalibrated"]["details"][0]["scales"] == {}


def test_a_held_out_launchs_numbers_move_only_its_own_errors(cheap):
    moved = [dataclasses.replace(m, distance_m=m.distance_m * 1.2) if m.id == "L2" else m for m in SUBSET]
    again = crossval.cross_validate(launches=moved, candidates=CHEAP)
    i = 2  # the L2 fold: the same choices and distribution, another error
    for key in ("fitted", "scales", "tau_pct", "aicc", "mean", "sigma"):
        assert again["details"][i][key] == cheap["details"][i][key], key
    assert again["folds"][i]["distance_err_pct"] != cheap["folds"][i]["distance_err_pct"]
    assert again["details"][0]["aicc"] != cheap["details"][0]["aicc"]  # L2 trains the launch1 fold


def test_any_base_model_a_table_without_a_family_has_no_table_term():
    result = crossval.cross_validate(launches=SUBSET, candidates=CHEAP, base_model="k-omega-sst@1")
    assert result["base_model"] == "k-omega-sst@1" and result["table_family"] == []
    assert all(d["sigma_terms"]["table"] == {"distance": 0.0, "time_aloft": 0.0} for d in result["details"])
    # version 1 flies launch 1 short (README: -10.2 % to +1.3 % in distance)
    assert result["uncalibrated"]["folds"][0]["distance_err_pct"] < 0


def test_reliability_counts_central_intervals():
    z = np.array([0.5, -1.5, 3.0, 0.05])
    rows = crossval.reliability(z, levels=(0.5, 0.682689492137086, 0.99))
    assert [r["inside"] for r in rows] == [2, 2, 3]  # |z| <= 0.674, 1.0, 2.576
    assert rows[1]["of"] == 4 and rows[1]["fraction"] == 0.5
    low, high = rows[1]["ci95"]  # Clopper-Pearson for 2 of 4: 0.068 to 0.932
    assert low == pytest.approx(0.0676, abs=1e-4) and high == pytest.approx(0.9324, abs=1e-4)


def test_the_reliability_figure_draws_the_result_without_flying(cheap, monkeypatch):
    import matplotlib

    matplotlib.use("Agg")
    from ringwing.analysis import batch
    from ringwing.plotting.reliability import plot_reliability

    def no_flights(*args, **kwargs):
        raise AssertionError("the figure flew a flight")

    monkeypatch.setattr(batch, "simulate_many", no_flights)
    fig = plot_reliability(cheap)
    left, right = fig.axes
    observed = left.containers[0].lines[0].get_ydata()  # the first series' points: its fractions
    np.testing.assert_allclose(observed, [r["fraction"] for r in cheap["reliability"]])
    assert [t.get_text() for t in right.get_yticklabels()] == ["launch1", "launch3", "L2", "L4"]


def test_one_flight_in_two_rows_is_refused(tmp_path):
    duplicate = dataclasses.replace(ROWS["launch5"], id="L3", aliases=())
    with pytest.raises(ValueError, match="launches: the name 'L3' is given to rows 'launch5' and 'L3'"):
        crossval.cross_validate(launches=[*SUBSET, ROWS["launch5"], duplicate])
    path = write_launches(tmp_path / "dup.csv", [*ROWS.values(), duplicate])  # the reader refuses it too
    with pytest.raises(ValueError, match="launch 'L3' is already named on line 7"):
        crossval.cross_validate(path)


def test_the_full_cross_validation_on_the_command_line(capsys):
    """The figures of docs/experiment.md ('Cross-validation and predictive intervals')."""
    assert main(["calibrate", "--cross-validate", "--json"]) == 0
    result = json.loads(capsys.readouterr().out)
    assert len(result["folds"]) == 8 and {f["held_out"] for f in result["folds"]} == set(ROWS)
    # measured 2026-12-22: calibrated in each fold 6.09 % / 3.99 %, table as is 5.39 % / 3.44 %;
    # the goal of 4 % each is missed in distance by both
    assert result["mape_distance_pct"] == pytest.approx(6.09, abs=0.02)
    assert result["mape_time_aloft_pct"] == pytest.approx(3.99, abs=0.02)
    assert result["uncalibrated"]["mape_distance_pct"] == pytest.approx(5.39, abs=0.02)
    assert result["uncalibrated"]["mape_time_aloft_pct"] == pytest.approx(3.44, abs=0.02)
    # coverage of the 16 held-out quantities: 7 inside 68 % (nominal 10.9), 15 inside 95 % (15.2)
    assert result["coverage_68"] == 7 / 16 and result["coverage_95"] == 15 / 16
    assert result["coverage_68_binomial"]["consistent"] and result["coverage_95_binomial"]["consistent"]
    assert result["uncalibrated"]["coverage_68"] == 8 / 16
    # on launches 2-4 only, which no choice saw (docs/aero.md): 7.56 % / 4.71 %, 3 and 5 of 6
    unseen = result["unseen"]
    assert unseen["launches"] == ["launch2", "launch3", "launch4"] and unseen["of"] == 6
    assert unseen["mape_distance_pct"] == pytest.approx(7.56, abs=0.02)
    assert unseen["mape_time_aloft_pct"] == pytest.approx(4.71, abs=0.02)
    assert (unseen["inside_68"], unseen["inside_95"]) == (3, 5)


@pytest.mark.parametrize(
    ("argv", "message"),
    [
        (["predict"], "launch: --speed, --angle, --spin missing"),
        (["predict", "launch9"], "launch: 'launch9' is not a measured launch"),
        (["predict", "L1", "--spin", "40"], "--spin: not allowed with a measured launch (L1)"),
        (
            ["predict", "--speed", "16", "--angle", "10", "--spin", "30", "--angle-sigma", "-1"],
            "--angle-sigma: -1",
        ),
        (["predict", "--speed", "x"], "--speed: 'x' is not a number (m/s)"),
        (["predict", "L1", "--train", ","], "--train: ',' names no launch"),
        (
            ["predict", "L1", "--base-model", "nope"],
            "--base-model: 'nope' is not allowed; one of k-omega-sst",
        ),
        (
            ["calibrate", "--base-model", "k-omega-sst@1"],
            "--base-model: 'k-omega-sst@1' is not allowed without",
        ),
    ],
)
def test_bad_input_is_one_line_and_exit_2(argv, message, capsys):
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and err.startswith(f"ringwing: error: {message}"), err
