"""The ring's missing terms (issue 18, item 4; the paper's sec:OpenIssues item v), 0 by default.

* a Magnus side force ``rho S C_M r_a (omega x u) / 2`` at the COM, ``omega = L / I``;
* a centre of pressure off the axis, by ``cop_offset`` along the lift direction and
  ``cop_offset_side`` along ``axis x lift direction``: the torque gains ``r_off x F``.

Checked against their formulas in the model's own right-hand side (to 1e-12 relative: the same
arithmetic in another order), for their directions, and that zero is the code path of before
(tests/test_regression.py holds those flights bit for bit).
"""

from __future__ import annotations

import warnings

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import ringwing as rw
from ringwing.analysis import simulate_many
from ringwing.cli import main
from ringwing.core import aerokernel as ak
from ringwing.core import layout as lay
from ringwing.core.dynamics import rhs
from ringwing.errors import InputError
from ringwing.scenario import Scenario

LAUNCH = rw.Launch(speed=15.94, angle_deg=11.77, spin_hz=18.5, height=1.4, aoa_deg=4.0)
RING = rw.Ring.preset("xzylo-painted")


def evaluate(ring, state=None):
    """Derivative and diagnostics of the launch state (or ``state``) of ``ring``."""
    scenario = Scenario.resolve(ring, LAUNCH)
    y = scenario.y0 if state is None else state
    dydt, diag = np.empty(lay.N_STATE), np.empty(lay.N_DIAG)
    assert rhs(y, scenario.params, scenario.kernel, dydt, diag) == lay.OK
    return y, scenario, dydt, diag


def test_magnus_force_is_its_formula():
    coef = 0.7
    y, scenario, plain, _ = evaluate(RING)
    _, _, with_magnus, _ = evaluate(RING.with_changes(magnus_coef=coef))
    p = scenario.params
    omega = y[lay.LX : lay.LZ + 1] / p[lay.SPIN_INERTIA]
    u = y[lay.VX : lay.VZ + 1]  # still air
    area = scenario.kernel.scalars[ak.REFERENCE_AREA]
    force = 0.5 * p[lay.RHO] * area * coef * p[lay.SPIN_RADIUS] * np.cross(omega, u)
    got = (with_magnus[lay.VX : lay.VZ + 1] - plain[lay.VX : lay.VZ + 1]) * p[lay.MASS]
    assert np.allclose(got, force, rtol=1e-12, atol=1e-15)
    # it acts at the COM: the torque is unchanged
    assert np.array_equal(with_magnus[lay.LX :], plain[lay.LX :])
    # its size: a cylinder's Magnus lift q S C_M (spin ratio) sin(alpha)
    speed = np.linalg.norm(u)
    aoa = np.arccos(np.dot(omega, u) / (np.linalg.norm(omega) * speed))
    spin_ratio = np.linalg.norm(omega) * p[lay.SPIN_RADIUS] / speed
    q = 0.5 * p[lay.RHO] * speed**2
    assert np.linalg.norm(got) == pytest.approx(q * area * coef * spin_ratio * np.sin(aoa), rel=1e-12)


def test_magnus_force_is_normal_to_the_spin_and_the_airspeed():
    y, _, plain, _ = evaluate(RING)
    _, _, with_magnus, _ = evaluate(RING.with_changes(magnus_coef=-2.0))
    force = with_magnus[lay.VX : lay.VZ + 1] - plain[lay.VX : lay.VZ + 1]
    assert abs(np.dot(force, y[lay.LX : lay.LZ + 1])) < 1e-12 * np.linalg.norm(force) * np.linalg.norm(y[6:])
    assert abs(np.dot(force, y[lay.VX : lay.VZ + 1])) < 1e-12 * np.linalg.norm(force) * np.linalg.norm(y[3:6])


@pytest.mark.parametrize(("lift", "side"), [(1e-3, 0.0), (0.0, 1e-3), (-2e-3, 5e-4)])
def test_cop_offset_adds_its_arm_times_the_force(lift, side):
    y, scenario, plain, diag = evaluate(RING)
    _, _, moved, _ = evaluate(RING.with_changes(cop_offset=lift, cop_offset_side=side))
    p = scenario.params
    axis = diag[lay.D_AXIS_X : lay.D_AXIS_Z + 1]
    u = y[lay.VX : lay.VZ + 1]
    e = axis - u * np.dot(axis, u) / np.dot(u, u)  # eq:liftDirection's Gram-Schmidt vector
    e_hat = e / np.linalg.norm(e)
    arm = lift * e_hat + side * np.cross(axis, e_hat)
    force = (plain[lay.VX : lay.VZ + 1] + np.array([0.0, 0.0, p[lay.GRAVITY]])) * p[lay.MASS]
    got = moved[lay.LX :] - plain[lay.LX :]
    assert np.allclose(got, np.cross(arm, force), rtol=1e-10, atol=1e-18)
    # the forces themselves do not change
    assert np.array_equal(moved[: lay.LX], plain[: lay.LX])


def test_zero_terms_fly_the_flight_of_before():
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        plain = rw.simulate(RING, LAUNCH)
        zero = rw.simulate(RING.with_changes(magnus_coef=0.0, cop_offset=0.0, cop_offset_side=0.0), LAUNCH)
    assert np.array_equal(plain.states, zero.states)


def test_terms_in_a_batch_fly_as_single_flights():
    values = {
        "magnus": [0.0, 0.4, -0.3],
        "cop_offset": [0.0, 5e-4, 0.0],
        "cop_offset_side": [0.0, 0.0, -8e-4],
    }
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        table = simulate_many(RING, LAUNCH, values=values).table()
        for k in range(3):
            ring = RING.with_changes(
                magnus_coef=values["magnus"][k], cop_offset=values["cop_offset"][k],
                cop_offset_side=values["cop_offset_side"][k],
            )  # fmt: skip
            single = rw.simulate(ring, LAUNCH).summary()
            assert table["distance_m"][k] == single["distance_m"] and table["drift_m"][k] == single["drift_m"]


def test_the_magnus_force_pushes_the_drift_one_way_with_its_sign():
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        drifts = [
            rw.simulate(RING.with_changes(magnus_coef=c), LAUNCH).summary()["drift_m"] for c in (-1, 0, 1)
        ]
    assert drifts[0] < drifts[1] < drifts[2] or drifts[0] > drifts[1] > drifts[2]


@given(st.floats(allow_nan=True, allow_infinity=True))
@settings(max_examples=60, deadline=None)
def test_magnus_coefficient_is_checked(value):
    if np.isfinite(value) and abs(value) <= 10.0:
        assert RING.with_changes(magnus_coef=value).magnus_coef == value
    else:
        with pytest.raises(InputError, match=r"^magnus_coef: "):
            RING.with_changes(magnus_coef=value)


@pytest.mark.parametrize("name", ["cop_offset", "cop_offset_side"])
def test_a_cop_off_the_body_is_refused(name):
    with pytest.raises(InputError, match=rf"^{name}: 0.05 m puts the centre of pressure off the body"):
        RING.with_changes(**{name: 0.05})  # the radius is 48.5 mm
    with pytest.raises(InputError, match=rf"^{name}: "):
        simulate_many(RING, LAUNCH, values={name: [0.0, 0.06]})


def test_cli_flags_reach_the_ring(capsys):
    import json

    assert main(["simulate", "--json", "--magnus", "0.5", "--cop-offset-side", "0.001"]) == 0
    cli = json.loads(capsys.readouterr().out)
    api = rw.simulate(
        RING.with_changes(magnus_coef=0.5, cop_offset_side=0.001),
        rw.Launch(speed=15.94, angle_deg=11.77, spin_hz=18.5, height=1.4),
    ).summary()
    assert cli["distance_m"] == api["distance_m"]
    assert main(["simulate", "--cop-offset", "0.2"]) == 2
    assert capsys.readouterr().err.strip().startswith("ringwing: error: --cop-offset: 0.2 m puts")
