"""The predictive distribution of a launch (issue 19, item 2): its terms, its discrepancy, its API.

The variance terms are checked against flights flown directly (the same finite differences the
calibration's effective sigmas use, the family's end members, the scales' Jacobian); the
discrepancy against the closed form of the Paule-Mandel equation for equal variances; the held-out
prediction against its training set (the held-out measurement enters nothing but the comparison).
"""

from __future__ import annotations

import dataclasses
import json
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import ringwing as rw
from ringwing.aero.registry import get_model
from ringwing.experiment import calibration as cal
from ringwing.experiment import predictive as pv
from ringwing.experiment.launches import load_launches
from ringwing.experiment.predict_launch import check_sigmas, default_sigmas, predict
from tests._launch_files import write_launches

LAUNCHES = {m.id: m for m in load_launches()}


@pytest.fixture(scope="module")
def setup():
    return pv._setup(pv.BASE_MODEL, "xzylo-painted")


def test_the_launch_term_is_the_calibrations_propagation(setup):
    """sigma_eff^2 of calibration.effective_sigmas = measurement^2 + the launch term (relative 1e-8:
    the two batches hold other flights besides, which moves the result by about 1e-10)."""
    launches = [LAUNCHES["launch1"], LAUNCHES["L2"]]
    terms = pv.variance_terms(setup, launches, {"cd": 1.05})
    sigma = cal.effective_sigmas(setup.simulate, launches, {"cd": 1.05})
    np.testing.assert_allclose(terms.measurement + terms.launch, sigma**2, rtol=1e-8)


def test_the_table_term_is_the_uniform_variance_of_the_end_members(setup):
    """Each shape parameter uniform over [low, high]: (f(high) - f(low))^2 / 12, summed over parameters."""
    launch = LAUNCHES["launch3"]
    terms = pv.variance_terms(setup, [launch], {})
    family = get_model(pv.BASE_MODEL).family
    total = np.zeros(2)
    for name, p in setup.family.items():
        ends = []
        for value in (p.low, p.high):
            member = family.table({name: value})  # the member as a table of its own
            s = rw.simulate("xzylo-painted", launch.launch(), aero=member).summary()
            ends.append(np.array([s["distance_m"], s["time_aloft_s"]]))
        total += (ends[1] - ends[0]) ** 2 / 12.0
    np.testing.assert_allclose(terms.table[0], total, rtol=1e-6)
    assert terms.table[0][0] > 0.04  # the family moves launch 3 by decimetres (sigma about 0.5 m)


def test_the_calibration_term_is_the_covariance_through_the_jacobian(setup):
    """J C J^T with J from a 1e-4 step: linear to 1e-3 against a 1 % step flown directly."""
    launch = LAUNCHES["L4"]
    terms = pv.variance_terms(setup, [launch], {"cl": 1.0, "cd": 1.0})
    base = rw.simulate("xzylo-painted", launch.launch(), aero=pv.BASE_MODEL).summary()
    moved = rw.simulate("xzylo-painted", launch.launch(), aero=pv.BASE_MODEL, scales={"cd": 1.01}).summary()
    slope = (moved["distance_m"] - base["distance_m"]) / 0.01
    assert terms.jacobian[0, 0, 1] == pytest.approx(slope, rel=1e-2)
    assert terms.jacobian[0, 0, 1] < 0  # more drag, shorter
    cov = np.array([[0.01**2, 0.0], [0.0, 0.02**2]])
    expected = terms.jacobian[0, 0, 0] ** 2 * 0.01**2 + terms.jacobian[0, 0, 1] ** 2 * 0.02**2
    assert terms.known(cov)[0, 0] - terms.known()[0, 0] == pytest.approx(expected, rel=1e-12)


def test_the_discrepancy_of_equal_variances_is_the_closed_form():
    """v equal, f = 1: sum r^2 / (v + tau^2) = dof gives tau^2 = sum r^2 / dof - v."""
    r = np.array([0.3, -0.5, 0.8, -0.1, 0.6])
    v = np.full(5, 0.04)
    tau = pv.discrepancy(r, v, np.ones(5), dof=4.0)
    assert tau**2 == pytest.approx(np.sum(r**2) / 4.0 - 0.04, rel=1e-10)
    assert pv.discrepancy(r * 0.01, v, np.ones(5), dof=4.0) == 0.0  # residuals within their sigmas
    with pytest.raises(ValueError, match="dof"):
        pv.discrepancy(r, v, np.ones(5), dof=0.0)


@settings(max_examples=60, deadline=None)
@given(
    st.lists(st.floats(-5.0, 5.0), min_size=2, max_size=8),
    st.floats(1e-4, 1.0),
    st.floats(0.5, 50.0),
    st.floats(0.5, 7.0),
)
def test_the_discrepancy_solves_its_equation(residuals, variance, prediction, dof):
    r = np.array(residuals)
    v = np.full(r.size, variance)
    f = np.full(r.size, prediction)
    tau = pv.discrepancy(r, v, f, dof)
    assert tau >= 0.0 and math.isfinite(tau)

    def excess(t):
        return np.sum(r**2 / (v + (t * f) ** 2)) - dof

    if tau == 0.0:
        assert excess(0.0) <= 0.0
    else:  # the root, to a millionth of tau: the excess changes sign across it
        assert excess(tau * (1 - 1e-6)) >= -1e-12 and excess(tau * (1 + 1e-6)) <= 1e-12


def test_intervals_are_gaussian_quantiles():
    variances = {t: np.array([1.0, 0.01]) for t in pv.TERMS[:4]} | {"discrepancy": np.zeros(2)}
    p = pv.Prediction("x", np.array([40.0, 4.0]), variances, np.array([38.0, 4.1]), {}, ())
    np.testing.assert_allclose(p.sigma, [2.0, 0.2])
    np.testing.assert_allclose(p.interval("68"), [[38.0, 3.8], [42.0, 4.2]], rtol=1e-6)  # +-1.000 sigma
    np.testing.assert_allclose(p.interval("95")[1] - p.mean, 1.959964 * p.sigma, rtol=1e-6)
    np.testing.assert_allclose(p.z(), [-1.0, 0.5])
    with pytest.raises(ValueError, match="level: '90' is not allowed; one of 68, 95"):
        p.interval("90")


@pytest.fixture(scope="module")
def held_out_launch2():
    return predict("launch2")


def test_a_measured_launch_is_predicted_as_held_out(held_out_launch2, tmp_path):
    p = held_out_launch2
    assert "launch2" not in p.train and len(p.train) == 7 and "launch5" in p.train  # launch 5 = L3, one row
    assert set(p.variances) == set(pv.TERMS) and all(np.all(v >= 0) for v in p.variances.values())
    assert p.variances["measurement"][0] == pytest.approx(0.3**2)  # tab:LaunchComparisonStats: 39.7 +- 0.3 m
    low, high = p.interval("95")
    assert low[0] < p.mean[0] < high[0] and low[1] < p.mean[1] < high[1]
    # its own measured numbers enter nothing but the comparison: moved by 10 %, the same distribution
    moved = _launches_file(tmp_path, {"launch2": (1.1, 0.9)})
    again = predict("launch2", launches_path=moved)
    np.testing.assert_array_equal(again.mean, p.mean)
    np.testing.assert_array_equal(again.sigma, p.sigma)
    assert again.measured[0] == pytest.approx(1.1 * 39.7, abs=1e-3)
    # a training launch's numbers do change it (the check can fail)
    trained = predict("launch2", launches_path=_launches_file(tmp_path, {"L1": (0.9, 1.0)}))
    assert not np.array_equal(trained.sigma, p.sigma)


def test_launch_values_are_predicted_without_a_measurement_term():
    p = predict(rw.Launch(speed=15.94, angle_deg=11.77, spin_hz=18.5), sigmas={"speed": 0.21})
    assert p.measured is None and np.all(p.variances["measurement"] == 0) and len(p.train) == 8
    assert np.all(np.isnan(p.z()))
    wider = predict(rw.Launch(speed=15.94, angle_deg=11.77, spin_hz=18.5), sigmas={"speed": 0.6})
    assert wider.variances["launch"][0] > p.variances["launch"][0]
    np.testing.assert_array_equal(wider.mean, p.mean)


@pytest.mark.parametrize(
    ("call", "message"),
    [
        (lambda: predict("launch9"), "launch: 'launch9' is not a measured launch; known: launch1"),
        (lambda: predict(3.0), "launch: float is not allowed"),
        (lambda: predict("launch2", train=["launch2", "L1"]), "train: 'launch2' is the launch predicted"),
        (lambda: predict("launch2", train=["L9"]), "train: 'L9' not measured launches"),
        (lambda: predict("L1", sigmas={"speed": 0.1}), "sigmas: a measured launch carries its own"),
        (lambda: predict("L1", train=["L2", "L4"]), "train: 2 launches given; at least 3 are needed"),
        (lambda: predict("L1", candidates=[("cop",)]), "candidates: cop not allowed; the scales are cl, cd"),
        (
            lambda: predict(rw.Launch(speed=16, angle_deg=10, spin_hz=20, aoa_deg=3)),
            "launch.aoa_deg: 3 is not allowed",
        ),
    ],
)
def test_bad_input_names_the_field_the_value_and_what_is_allowed(call, message):
    with pytest.raises(ValueError) as info:
        call()
    assert str(info.value).startswith(message) and "\n" not in str(info.value)


SIGMA_NAMES = st.sampled_from(["speed", "angle", "spin", "height", "mass"])


@given(st.dictionaries(SIGMA_NAMES, st.floats(allow_nan=True)))
def test_check_sigmas_accepts_exactly_finite_non_negative_known_sigmas(sigmas):
    ok = all(k != "mass" and math.isfinite(v) and v >= 0 for k, v in sigmas.items())
    if ok:
        out = check_sigmas(sigmas)
        assert out == {**default_sigmas(), **sigmas}
    else:
        with pytest.raises(ValueError, match=r"^sigmas"):
            check_sigmas(sigmas)


def _launches_file(tmp_path, change: dict, name="launches.csv"):
    """The shipped launches file with the distance and time aloft of the named launches multiplied."""
    rows = []
    for m in load_launches():
        if m.id in change:
            d, t = change[m.id]
            m = dataclasses.replace(m, distance_m=m.distance_m * d, time_aloft_s=m.time_aloft_s * t)
        rows.append(m)
    return write_launches(tmp_path / name, rows)


def test_ringwing_predict_json_is_the_api(held_out_launch2, capsys):
    from ringwing.cli import main

    assert main(["predict", "launch2", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert set(out) == {"launch", "base_model", "train", "scales", "distance_m", "time_aloft_s"}
    p = held_out_launch2
    for i, q in enumerate(("distance_m", "time_aloft_s")):
        assert set(out[q]) == {"mean", "sigma", "sigma_terms", "interval_68", "interval_95", "measured"}
        assert out[q]["interval_95"] == pytest.approx(list(p.interval("95")[:, i]), rel=1e-12)
        assert out[q]["sigma_terms"]["discrepancy"] == pytest.approx(p.variances["discrepancy"][i] ** 0.5)
    assert out["distance_m"]["measured"] == 39.7 and out["train"] == list(p.train)


def test_the_predicted_launchs_own_validity_is_warned_of():
    from ringwing.validity import ValidityWarning

    with pytest.warns(ValidityWarning, match="80 Hz is above 63 Hz"):
        p = predict(rw.Launch(speed=16.0, angle_deg=10.0, spin_hz=80.0))
    assert np.all(np.isfinite(p.sigma))
