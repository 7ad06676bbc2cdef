"""Issue 17, item 2: numbers at the edges, wherever statistics are formed.

Sigmas tiny, subnormal, zero, negative and NaN, and values up to 1e308, in ``combine``, ``compare``,
the error model and the fit's channels; JSON output is strict JSON (no ``NaN``/``Infinity``);
percentiles from too few draws are marked, saying how many they need; the quantities documented
as ">= 0" (results.py) stay >= 0 in the corridor and in Monte Carlo's intervals.
"""

from __future__ import annotations

import json
import math

import numpy as np
import pandas as pd
import pytest

import ringwing as rw
from ringwing import analysis
from ringwing._io import json_text
from ringwing.analysis.uncertainty import FLOORS, draws_for_percentile, landing_ellipse, statistics
from ringwing.cli import main
from ringwing.experiment import load_launches, synthetic
from ringwing.experiment.combine import combine
from ringwing.experiment.compare import compare, landing_error, metrics
from ringwing.experiment.error_model import position_uncertainty
from ringwing.experiment.observation import ErrorRates
from ringwing.experiment.throws import Channel

TINY = (1e-200, 5e-324, 2.2250738585072014e-308, 1e-300)


@pytest.mark.parametrize("sigma", TINY)
def test_combine_tiny_and_subnormal_sigmas(sigma):
    """1/sigma^2 underflows to 0 below 1e-154 (a ZeroDivisionError on main): relative weights do not."""
    result = combine([(1.0, sigma, 0.0), (2.0, sigma, 0.0)])
    assert result.value == 1.5 and result.weights == (0.5, 0.5)
    assert 0 < result.uncertainty <= sigma  # sigma / sqrt(2), rounded in the subnormal range


@pytest.mark.parametrize("value", [1e308, -1e308, 1.7976931348623157e308])
def test_combine_values_up_to_the_largest_float(value):
    result = combine([(value, 1.0, 0.0), (value, 1.0, 0.0)])
    assert result.value == value and result.uncertainty == pytest.approx(math.sqrt(0.5))
    assert combine([(1e308, 1.0, 0.0), (-1e308, 1.0, 0.0)]).value == 0.0


def test_combine_weights_across_600_orders_of_magnitude():
    result = combine([(1.0, 1e300, 0.0), (2.0, 1e-300, 0.0)])
    assert result.value == 2.0 and result.weights == (0.0, 1.0) and result.uncertainty == 1e-300


@pytest.mark.parametrize(
    ("triple", "match"),
    [
        ((1.0, math.nan, 0.0), "stat nan is not a finite number"),
        ((1.0, 0.1, math.inf), "sys inf is not a finite number"),
        ((math.nan, 0.1, 0.1), "value nan is not a finite number"),
        ((1.0, -0.1, 0.0), "must be >= 0"),
        ((1.0, -5e-324, 0.0), "must be >= 0"),
        ((1.0, 0.0, 0.0), "zero uncertainty"),
        ((1.0, 1.7e308, 1.7e308), "stat \\+ sys overflows a float"),
    ],
)
def test_combine_refuses_what_has_no_weight(triple, match):
    with pytest.raises(ValueError, match=match):
        combine([triple, (2.0, 0.1, 0.1)])


@pytest.mark.parametrize(
    "argv",
    [
        ["combine", "--json", "1e308,1,0", "1e308,1,0"],
        ["combine", "--json", "1,1e-200,0", "2,1e-200,0"],
        ["combine", "--json", "1,5e-324,0", "2,5e-324,0"],
        ["combine", "--json", "--", "-1.7e308,1,0", "1.7e308,1,0"],
        ["combine", "--json", "--quadrature", "1,1e300,1e300", "2,1e300,1e300"],
    ],
)
def test_combine_json_is_strict_json(argv, capsys):
    assert main(argv) == 0
    text = capsys.readouterr().out
    json.loads(text, parse_constant=lambda name: pytest.fail(f"{name} is not JSON"))
    assert "Infinity" not in text and "NaN" not in text


def test_combine_text_of_a_tiny_uncertainty_is_short(capsys):
    assert main(["combine", "1,1e-200,0", "2,1e-200,0"]) == 0
    first = capsys.readouterr().out.splitlines()[0]
    assert first.startswith("combined  1.5 +- 7.1e-201") and len(first) < 120


def test_json_text_writes_null_for_what_json_cannot_hold():
    text = json_text({"a": math.nan, "b": [math.inf, -math.inf, np.float64("nan"), 1.0], "c": np.float32(2)})
    assert json.loads(text) == {"a": None, "b": [None, None, None, 1.0], "c": 2.0}


# -- compare -------------------------------------------------------------------------------------


@pytest.fixture(scope="module")
def flight():
    return rw.simulate(synthetic.RING, rw.Launch(**synthetic.LAUNCH1), aero=synthetic.AERO)


def _observed(flight, **columns):
    t = np.linspace(0.1, 0.9 * flight.t[-1], 20)
    data = {"t_s": t, "x_m": flight.at(t)["x_m"].to_numpy()}
    data.update(columns)
    return pd.DataFrame(data)


def test_compare_refuses_a_track_outside_the_flight(flight):
    """Issue 17: every metric was '(no sample inside the simulated flight)', exit 0."""
    table = pd.DataFrame({"t_s": [100.0, 101.0, 102.0], "x_m": [1.0, 2.0, 3.0]})
    with pytest.raises(
        ValueError,
        match=r"^observed: no observed sample lies inside the simulated flight "
        r"\(0 to 4\.\d+ s\): the observed times run from 100 to 102 s",
    ):
        compare(flight, table)


def test_compare_refuses_what_is_not_a_corridor(flight):
    """Issue 17: compare(..., corridor='wide') was an AttributeError."""
    with pytest.raises(ValueError, match=r"^corridor: 'wide' is not a corridor"):
        compare(flight, _observed(flight), corridor="wide")


@pytest.mark.parametrize("sigma", [math.nan, -0.01, -5e-324, math.inf])
def test_compare_refuses_a_sigma_that_is_none(flight, sigma):
    """Issue 17: a NaN sigma gave '100 % within 1 sigma'."""
    observed = _observed(flight)
    observed["sigma_x_m"] = 0.01
    observed.loc[3, "sigma_x_m"] = sigma
    with pytest.raises(
        ValueError, match=r"^sigma_x_m: .* at t = [\d.]+ s is not allowed; a one-sigma uncertainty"
    ):
        metrics(flight, observed)


@pytest.mark.parametrize("sigma", TINY)
def test_compare_with_tiny_sigmas(flight, sigma):
    observed = _observed(flight)
    observed["x_m"] += 0.01
    m = metrics(flight, observed.assign(sigma_x_m=sigma))["x_m"]
    assert m["fraction_within_sigma"] == 0.0
    assert m["chi2_per_point"] > 1e100  # (0.01 / sigma)^2, or an infinity the JSON writes as null
    assert json.loads(json_text(m))["rmse"] == pytest.approx(0.01, rel=1e-6)


def test_compare_with_a_zero_sigma_gives_no_chi2(flight):
    m = metrics(flight, _observed(flight).assign(sigma_x_m=0.0))["x_m"]
    assert m["chi2_per_point"] is None and m["fraction_within_sigma"] is None and m["rmse"] < 1e-9


@pytest.mark.parametrize("value", [1e150, 1e200, 1e308, -1e308])
def test_compare_with_huge_values(flight, value):
    """Issue 17: huge values were an OverflowError."""
    observed = _observed(flight)
    observed["x_m"] = value
    observed["sigma_x_m"] = 1.0
    result = compare(flight, observed)
    m = result.metrics["x_m"]
    assert m["rmse"] == pytest.approx(abs(value), rel=1e-9)
    text = json_text(result.to_dict())
    assert "Infinity" not in text and "NaN" not in text
    assert landing_error(flight, landing={"landing_x_m": value})["landing_error_m"] == pytest.approx(
        abs(value)
    )


# -- the error model and the fit's channels -------------------------------------------------------

RATES = ErrorRates(0.01, 0.02, 0.005)


@pytest.mark.parametrize("combine_rule", ["linear", "quadrature"])
def test_error_model_at_large_coordinates(combine_rule):
    total = position_uncertainty([1e300, -1e300, 5.0], 0.0, RATES, combine=combine_rule)["total"]
    assert np.all(np.isfinite(total)) and total[0] > 1e297


@pytest.mark.parametrize(
    ("options", "match"),
    [
        ({"coordinate": [1.0, math.nan]}, "^coordinate: nan is not allowed"),
        (
            {"coordinate": [1.7e308], "camera_coordinate": -1.7e308},
            "^coordinate: 1.7e\\+308 m makes an uncertainty",
        ),
        ({"tracking_m": math.nan}, "^tracking_m: nan is not allowed"),
        ({"tracking_m": -0.01}, "^tracking_m: -0.01 is not allowed; a finite number >= 0"),
        ({"depth_fraction": math.inf}, "^depth_fraction: inf is not allowed"),
        ({"distance_m": -1.0}, "^distance_m: -1.0 is not allowed"),
        ({"scale_reference_m": math.nan}, "^scale_reference_m: nan is not allowed"),
        ({"depth_offset_m": math.nan, "distance_m": 5.0}, "^depth_offset_m: nan is not allowed"),
    ],
)
def test_error_model_refuses_numbers_that_are_none(options, match):
    options = {"coordinate": [1.0], "camera_coordinate": 0.0, **options}
    coordinate, camera = options.pop("coordinate"), options.pop("camera_coordinate")
    with pytest.raises(ValueError, match=match):
        position_uncertainty(coordinate, camera, RATES, **options)


@pytest.mark.parametrize("rate", [math.nan, -0.01, math.inf])
def test_error_rates_are_finite_and_not_negative(rate):
    with pytest.raises(
        ValueError, match=r"ErrorRates.scale: .* is not allowed; it must be a finite number >= 0"
    ):
        ErrorRates(0.01, rate, 0.0)


@pytest.mark.parametrize(
    ("sigma", "value", "match"),
    [
        (1e-200, 1.0, r"sigma_m\[0\] is 1e-200 m; it must be >= 1e-09 m"),
        (5e-324, 1.0, r"sigma_m\[0\] is 5e-324 m"),
        (0.0, 1.0, "sigma_m must be > 0 m"),
        (-0.01, 1.0, "sigma_m must be > 0 m"),
        (math.nan, 1.0, r"sigma_m\[0\] is nan"),
        (0.01, 1e308, r"value_m\[0\] is 1e\+308 m; a ring's position lies within 1e\+06 m"),
        (0.01, math.inf, r"value_m\[0\] is inf"),
    ],
)
def test_fit_channels_refuse_what_would_overflow_the_residuals(sigma, value, match):
    with pytest.raises(ValueError, match=match):
        Channel("x", [0.0, 0.1], [value, 1.0], [sigma, 0.01])


# -- too few draws; >= 0 quantities ---------------------------------------------------------------


def test_draws_for_a_percentile_follow_wilks():
    """(1 - p)^n < 5 %: 59 draws for the 5 % tail (Wilks 1941), 18 for 15.87 %, 5 for the median."""
    assert [draws_for_percentile(p) for p in (0.05, 0.1587, 0.5, 0.8413, 0.95)] == [59, 18, 5, 18, 59]
    for p in (0.05, 0.1587, 0.5, 0.01):
        n = draws_for_percentile(p)
        assert (1 - p) ** n < 0.05 <= (1 - p) ** (n - 1)


@pytest.mark.parametrize(
    ("n", "shown"),
    [
        (2, set()),
        (5, {"median"}),
        (18, {"median", "p16", "p84"}),
        (59, {"median", "p16", "p84", "p05", "p95"}),
    ],
)
def test_percentiles_from_too_few_draws_are_none(n, shown):
    s = statistics(np.linspace(1.0, 2.0, n))
    assert {k for k in ("p05", "p16", "median", "p84", "p95") if s[k] is not None} == shown and s["n"] == n


def test_an_ellipse_from_too_few_draws_has_no_axes():
    rng = np.random.default_rng(1)
    few = landing_ellipse(rng.normal(size=58), rng.normal(size=58))
    assert few["semi_major_m"] is None and few["angle_deg"] is None and few["draws_needed"] == 59
    enough = landing_ellipse(rng.normal(size=59), rng.normal(size=59))
    assert enough["semi_major_m"] > enough["semi_minor_m"] > 0


def test_montecarlo_of_two_draws_marks_its_percentiles(capsys):
    """Issue 17: montecarlo -n 2 printed p05/p95 and a 95 % ellipse from 2 draws."""
    assert main(["montecarlo", "-n", "2", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["distance_p05_m"] is None and data["distance_p95_m"] is None
    assert data["landing_ellipse"]["semi_major_m"] is None and data["landing_ellipse"]["draws_needed"] == 59
    for output in ("distance_m", "time_aloft_s", "max_drift_left_m", "max_drift_right_m"):
        stem, unit = output.rsplit("_", 1)
        assert data[f"{stem}_mean_ci_{unit}"][0] >= 0.0


def test_the_corridor_keeps_distances_at_or_above_zero():
    """Issue 17: the corridor's lower max_drift_left_m was negative.  For the paper's launch L1 the
    deviations below the nominal 0.45 m add in quadrature to 0.47 m: the linearised bound was
    -0.019 m; no flight drifts a negative distance, so the bound stops at 0."""
    launch = {m.id: m for m in load_launches()}["L1"].launch()
    band = analysis.corridor("xzylo-painted", launch)
    nominal, lower, upper = band.summary["max_drift_left_m"]
    assert lower == 0.0 < nominal < upper
    for output, floor in FLOORS.items():
        if output in band.summary:
            assert band.summary[output][1] >= floor
        if output in band.lower.columns:
            assert band.lower[output].min() >= floor


L1 = rw.Launch(speed=15.94, angle_deg=11.77, spin_hz=18.5, height=1.4)


def test_bands_over_time_need_the_draws_of_their_percentiles():
    """Issue 17: Monte Carlo's 5-95 % bands over time were formed from any number of draws (from
    2 they are the two flights themselves).  Wilks' count for the 5 % tail is 59 draws."""
    with pytest.raises(ValueError, match=r"n: 58 draws are too few for bands.*at least 59") as info:
        analysis.monte_carlo("xzylo-painted", L1, n=58, uncertainties={"speed": 0.21}, bands=True)
    assert info.value.field == "n" and info.value.value == 58
    speed = {"speed": 0.21}
    enough = analysis.monte_carlo("xzylo-painted", L1, n=59, seed=1, uncertainties=speed, bands=True)
    low, median, high = (enough.bands[f"z_m_p{p:02d}"] for p in (5, 50, 95))
    assert np.all(low <= median) and np.all(median <= high) and np.any(low < high)


def test_a_sweeps_monte_carlo_band_needs_the_draws_of_its_percentiles(capsys):
    """Issue 17: a sweep's 16-84 % Monte Carlo band was formed from 2 draws per point; Wilks'
    count for the 16 % tail is 18 (draws_for_percentile(0.1587))."""
    assert draws_for_percentile(0.1587) == 18
    common = dict(param="angle", values=[8.0, 12.0], band="montecarlo", uncertainties={"speed": 0.21})
    with pytest.raises(ValueError, match=r"n: 17 is not allowed; need a whole number >= 18 draws"):
        analysis.sweep("xzylo-painted", L1, n=17, **common)
    table = analysis.sweep("xzylo-painted", L1, n=18, seed=2, **common).table
    assert np.all(table["distance_lo_m"] < table["distance_hi_m"])
    args = ["sweep", "--param", "angle", "--from", "8", "--to", "12", "--step", "4", "--band", "montecarlo"]
    assert main([*args, "-n", "17", "--no-progress"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("ringwing: error: -n: 17 is not allowed") and ">= 18" in err[0]
