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


# --- the moment curve --------------------------------------------------------------------------
#
# The kernel carries a pitching moment about the centre of mass (core.aerokernel, cm_coef: CM
# times the reference length, m), none for every shipped ring (NO_MOMENT); a moment curve of
# zeros flies the ring as it is, and a constant one adds q S cm about the pitch axis, closed form.


def _with_moment(kernel, cm_m):
    from ringwing.core.aerokernel import kernel_options, make_kernel

    pieces = kernel.breaks.size - 1
    cm = np.zeros((4, pieces))
    cm[3] = cm_m
    options = {**kernel_options(kernel), "cm_coef": cm}
    return make_kernel(kernel.breaks, kernel.cl_coef, kernel.cd_coef, kernel.cop_coef, **options)


def test_no_shipped_kernel_has_a_moment_curve():
    from ringwing.core.aerokernel import has_moment

    for name in ("k-omega-sst", "transition-sst", "k-omega-sst@1", "weissinger", "tarr"):
        assert not has_moment(Scenario.resolve(launch=LAUNCH1, aero=name).kernel), name


def test_a_zero_moment_curve_flies_the_ring_as_it_is():
    scenario = Scenario.resolve(launch=LAUNCH1)
    zero = rw.simulate(launch=LAUNCH1, aero=_with_moment(scenario.kernel, 0.0))
    ring = rw.simulate(scenario)
    assert np.array_equal(zero.t, ring.t) and np.array_equal(zero.states, ring.states)


def test_a_constant_moment_adds_q_s_cm_about_the_pitch_axis():
    from ringwing.core.dynamics import rhs

    scenario = Scenario.resolve(launch=LAUNCH1.with_changes(aoa_deg=5.0))
    cm_m = 2e-4  # CM * l = 0.0037 * 54.5 mm
    y, p = scenario.y0, scenario.params
    out = {}
    for name, kernel in (("none", scenario.kernel), ("moment", _with_moment(scenario.kernel, cm_m))):
        dydt, diag = np.empty(lay.N_STATE), np.empty(lay.N_DIAG)
        assert rhs(y, p, kernel, dydt, diag) == lay.OK
        out[name] = (dydt.copy(), diag.copy())
    v = y[lay.VX : lay.VZ + 1]
    axis = out["none"][1][[lay.D_AXIS_X, lay.D_AXIS_Y, lay.D_AXIS_Z]]
    v_hat = v / np.linalg.norm(v)
    e = axis - v_hat * (axis @ v_hat)
    pitch_axis = np.cross(v_hat, e / np.linalg.norm(e))
    q_s = 0.5 * p[lay.RHO] * (v @ v) * scenario.kernel.scalars[0]
    expected = q_s * cm_m * pitch_axis  # N m
    torque = out["moment"][0][lay.LX :] - out["none"][0][lay.LX :]
    assert np.allclose(torque, expected, rtol=1e-12, atol=1e-15)
    assert np.array_equal(out["moment"][0][:6], out["none"][0][:6])  # forces unchanged


def test_a_moment_curve_flies_the_same_in_the_batch_engine():
    from ringwing.analysis import simulate_many

    kernel = _with_moment(Scenario.resolve(launch=LAUNCH1).kernel, 1e-4)
    single = rw.simulate(launch=LAUNCH1, aero=kernel)
    batch = simulate_many("xzylo-painted", LAUNCH1, kernel, values={"angle": [LAUNCH1.angle_deg]})
    assert float(batch.column("distance_m")[0]) == pytest.approx(single.summary()["distance_m"], abs=1e-9)
    assert abs(single.summary()["distance_m"] - rw.simulate(launch=LAUNCH1).summary()["distance_m"]) > 1e-3
