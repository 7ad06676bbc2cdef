"""Discs through fitting, ``compare`` and the figures (issue 18, item 2: "Discs run through the same
batch engine, studies, explorer, figures, fitting and compare").

The observation is the disc's own simulated track with 2 cm errors (a closed loop: what a fit of
a disc must recover), so the checks are statistical: the fitted launch within 3 sigma of the truth.
"""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

import ringwing as rw
from ringwing.experiment.compare import compare
from ringwing.experiment.throws import Throw, channels_from_table
from ringwing.experiment.trajectory_fit import fit_throws

DISC = rw.Disc.ultrastar()
THROW = rw.Launch(speed=14.0, angle_deg=5.0, spin_hz=10.0, height=1.0, aoa_deg=5.0)


def observed(seed=5, sigma=0.02):
    flight = rw.simulate(DISC, THROW)
    t = np.arange(0.0, flight.t[-1], 1 / 60)
    table = flight.at(t)[["t_s", "x_m", "y_m", "z_m"]]
    rng = np.random.default_rng(seed)
    return flight, table.assign(**{c: table[c] + rng.normal(0, sigma, len(t)) for c in ("x_m", "y_m", "z_m")})


def test_a_disc_throw_is_fitted_with_the_discs_own_model():
    _, noisy = observed()
    throw = Throw(tuple(channels_from_table(pd.DataFrame(noisy), sigma=0.02)), THROW.with_changes(speed=13.0))
    result = fit_throws(throw, {"speed": 13.0, "angle": 4.0}, ring=DISC)
    assert result.converged
    assert abs(result.values["speed"] - 14.0) <= 3 * result.errors["speed"]
    assert abs(result.values["angle"] - 5.0) <= 3 * result.errors["angle"]
    assert result.model["aero"].name == "hummel-2003"


def test_compare_scores_a_disc_flight_against_its_observation():
    flight, noisy = observed()
    metrics = compare(flight, noisy).to_dict()["metrics"]
    for column in ("x_m", "y_m", "z_m"):  # the 2 cm noise itself (122 samples), within 25 %
        assert metrics[column]["n"] == len(noisy)
        assert metrics[column]["rmse"] == pytest.approx(0.02, rel=0.25)


def test_the_figures_draw_a_disc_and_its_corridor(tmp_path):
    flight = rw.simulate(DISC, THROW)
    band = rw.analysis.corridor(DISC, THROW)
    for name, result in (("flight", flight), ("corridor", band)):
        path = tmp_path / f"{name}.png"
        rw.plotting.plot_all_results(result, path)
        assert path.stat().st_size > 10_000
    path = tmp_path / "trajectories.png"
    rw.plotting.plot_trajectories([flight, rw.simulate(DISC, THROW.with_changes(roll_deg=-15.0))], path)
    assert path.stat().st_size > 10_000
