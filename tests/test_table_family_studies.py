"""The family of reconstructed tables as an uncertainty source of the studies (issue 'tables v2', item 3).

Launch 1 of the paper (section 'Detailed Results for a single Launch').
"""

import json

import numpy as np
import pytest

import ringwing as rw
from ringwing.aero import reconstruction as rec
from ringwing.analysis import corridor, monte_carlo, sobol_indices
from ringwing.analysis.uncertainty import TABLE_TERM
from ringwing.cli import main

L1 = rw.Launch(speed=15.94, angle_deg=11.77, spin_hz=18.5, height=1.4)
# the table term's shape parameters: the curves' (issue 19's kernel dimensions have their own term,
# open_issues, tests/test_family_kernel_dimensions.py)
TABLE_SHAPES = {n: p for n, p in rec.SHAPE_PARAMETERS.items() if n not in rec.KERNEL_PARAMETERS}
SHAPES = list(TABLE_SHAPES)


def test_corridor_table_term_flies_the_extreme_members():
    # 1 + 2p flights for the p shape parameters (plus speed): one +-half-range pair per shape parameter.
    band = corridor("xzylo-painted", L1, uncertainties={"speed": 0.21, TABLE_TERM: 1.0})
    assert band.batch.n == 1 + 2 * (1 + len(SHAPES))
    rows = band.contributions.set_index("parameter")
    for name, p in TABLE_SHAPES.items():
        assert rows.loc[name, "delta"] == pytest.approx(0.5 * (p.high - p.low))
        assert rows.loc[name, "unit"] == p.unit
    # the drag exponent moves the landing by more than 0.5 m either way (docs/studies.md: -0.80/+0.83 m)
    assert (
        rows.loc["drag_exponent", "distance_m_plus"]
        < -0.5
        < 0.5
        < rows.loc["drag_exponent", "distance_m_minus"]
    )
    plain = corridor("xzylo-painted", L1, uncertainties={"speed": 0.21})
    width = {k: v[2] - v[1] for k, v in band.summary.items()}
    plain_width = {k: v[2] - v[1] for k, v in plain.summary.items()}
    assert width["time_aloft_s"] > 1.2 * plain_width["time_aloft_s"]  # the family widens the band


def test_table_term_fraction_and_own_names():
    band = corridor("xzylo-painted", L1, uncertainties={TABLE_TERM: 0.5, "cn90": 0.05})
    rows = band.contributions.set_index("parameter")
    assert rows.loc["sep_onset_deg", "delta"] == pytest.approx(0.5)  # half of the 1 deg half range
    assert rows.loc["cn90", "delta"] == pytest.approx(0.05)  # named on its own: its own delta


def test_monte_carlo_draws_members_uniformly_over_the_admissible_range():
    # Every member is an equally admissible reconstruction: uniform over [low, high] whatever the
    # distribution of the other parameters; the standard deviation of a uniform is half range / sqrt(3).
    mc = monte_carlo("xzylo-painted", L1, n=600, seed=3, uncertainties={"speed": 0.21, TABLE_TERM: 1.0})
    for name, p in TABLE_SHAPES.items():
        drawn = mc.samples[name].to_numpy()
        assert p.low <= drawn.min() and drawn.max() <= p.high
        assert drawn.std() == pytest.approx(0.5 * (p.high - p.low) / np.sqrt(3), rel=0.1)
    assert mc.batch.study["members"]["n"] == 600  # every flight its own member


def test_sobol_samples_the_family():
    result = sobol_indices("xzylo-painted", L1, uncertainties={"speed": 0.21, TABLE_TERM: 1.0}, n_base=16)
    assert set(SHAPES) <= set(result.indices["parameter"])


@pytest.mark.parametrize("aero", ["k-omega-sst@1", "weissinger"])
def test_table_term_needs_a_family(aero):
    with pytest.raises(ValueError, match=rf"uncertainty of table: the aero model '{aero}' has no family"):
        corridor("xzylo-painted", L1, aero=aero, uncertainties={TABLE_TERM: 1.0})


@pytest.mark.parametrize("value", [-0.1, 1.5, float("nan"), True])
def test_table_term_value_is_a_fraction(value):
    with pytest.raises(ValueError, match="fraction of each shape parameter's half range"):
        corridor("xzylo-painted", L1, uncertainties={TABLE_TERM: value})


def test_shape_parameter_beyond_its_range_is_refused():
    with pytest.raises(ValueError, match="uncertainty of sep_onset_deg: 10 \\+- 1 x 2"):
        corridor("xzylo-painted", L1, uncertainties={"sep_onset_deg": 2.0})


def test_command_line_table_term(capsys):
    argv = ["corridor", "--uncertainty", "table=1", "--only", "speed", "--only", "table", "--json"]
    assert main(argv) == 0
    payload = json.loads(capsys.readouterr().out)
    assert set(payload["uncertainties"]) == {"speed", *SHAPES}
    assert payload["time_aloft_hi_s"] - payload["time_aloft_lo_s"] > 0.25  # 0.29 s (speed alone: 0.17 s)
