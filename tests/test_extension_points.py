"""The extension points the next physics needs (issue 16, item 6), empty today and changing nothing.

* The per-flight vector carries the wind (core.layout.WIND_X/Y/Z), read in core.dynamics.rhs
  where the air velocity is formed.  Zero wind flies every shipped case bit for bit as before
  (tests/test_regression.py); a uniform wind is a Galilean shift of the flight with the launch
  given against the air: x(t) = x_still(t) + w t, closed form, to 1e-9 m.
"""

from __future__ import annotations

import numpy as np
import pytest

import ringwing as rw
from ringwing.core import layout as lay
from ringwing.core.integrators import integrate
from ringwing.scenario import Scenario

LAUNCH1 = rw.Launch(speed=15.94, angle_deg=11.77, spin_hz=18.5, height=1.4)


def _fly(scenario: Scenario, wind, dt=2e-3):
    params = scenario.params.copy()
    params[[lay.WIND_X, lay.WIND_Y, lay.WIND_Z]] = wind
    y0 = scenario.y0.copy()
    y0[lay.VX : lay.VZ + 1] += wind  # the same launch against the air, seen from the ground
    t, states, _, status = integrate(
        lay.METHODS["rk4"], y0, params, scenario.kernel, dt, 1e-6, 0.05, 120.0, 10**6
    )
    return t, states, status


@pytest.mark.parametrize("wind", [(3.0, 0.0, 0.0), (-4.0, 2.5, 0.0), (0.0, -6.0, 0.0)])
def test_a_uniform_wind_is_a_galilean_shift(wind):
    scenario = Scenario.resolve(launch=LAUNCH1, method="rk4", dt=2e-3)
    t0, still, status0 = _fly(scenario, (0.0, 0.0, 0.0))
    t1, windy, status1 = _fly(scenario, wind)
    assert status0 == status1 == lay.LANDED
    assert t1.shape == t0.shape and np.max(np.abs(t1 - t0)) < 1e-9  # landing time, s
    shifted = still[:, :3] + np.outer(t0, wind)
    assert np.max(np.abs(windy[:, :3] - shifted)) < 1e-9  # positions, m
    assert np.max(np.abs(windy[:, 3:6] - (still[:, 3:6] + wind))) < 1e-9  # velocities, m/s
    # the wind is really read: the same launch against the ground lands elsewhere
    moved = np.array(still[-1, :2]) - np.array(windy[-1, :2])
    assert np.hypot(*moved) > 1.0


def test_still_air_is_the_default_of_every_flight():
    flight = rw.simulate(launch=LAUNCH1)
    assert np.all(flight.params[[lay.WIND_X, lay.WIND_Y, lay.WIND_Z]] == 0.0)
