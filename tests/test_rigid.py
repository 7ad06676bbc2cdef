"""The full rigid body, ``dynamics="rigid"`` (issue 18, item 3; :mod:`ringwing.core.rigid`).

Closed forms and bounds checked here:

* a torque-free axisymmetric body's axis precesses about the fixed angular momentum at
  ``|L| / I_t`` on a cone of constant angle, its spin about the axis constant (Landau &
  Lifshitz, *Mechanics*, sec. 33; Goldstein, Poole & Safko, *Classical Mechanics*, sec. 5.6);
* the wobble at release puts ``L`` off the axis by ``atan(I_t rate / (I omega))``;
* in flight the angle between ``L`` and the axis is the steady precession's ``I_t |M| / |L|^2``
  (the transverse angular momentum ``I_t`` times the precession rate ``|M| / |L|``), so the rigid
  body approaches the gyroscopic model as ``1/omega^2``: the measured landing differences (launch
  1: 3.8 cm at 18.5 Hz, 1.1 cm at 37 Hz, 2.9 mm at 74 Hz) are the stated bound;
* the spin about the axis only decays; the batch equals single flights bit for bit.
"""

from __future__ import annotations

import math
import warnings

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import ringwing as rw
from ringwing.analysis import simulate_many
from ringwing.cli import main
from ringwing.core import layout as lay
from ringwing.errors import InputError

RING = rw.Ring.preset("xzylo-painted")
LAUNCH1 = rw.Launch(speed=15.94, angle_deg=11.77, spin_hz=18.5, height=1.4)


def fly(launch=LAUNCH1, body=RING, **options):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return rw.simulate(body, launch, dynamics="rigid", **options)


def test_torque_free_axis_precesses_at_the_textbook_rate():
    """Without aerodynamics L is constant and the axis turns about it at |L| / I_t (to 1e-6 rad)."""
    launch = LAUNCH1.with_changes(aoa_rate_deg_s=2000.0)
    flight = fly(launch, aero="none", rtol=1e-11, max_step=2e-3)
    momentum = flight.states[:, lay.LX : lay.LZ + 1]
    assert np.array_equal(momentum, np.broadcast_to(momentum[0], momentum.shape))  # no torque at all
    l_vec = momentum[0]
    l_hat = l_vec / np.linalg.norm(l_vec)
    axis = flight.diagnostics[:, lay.D_AXIS_X : lay.D_AXIS_Z + 1]
    # the cone: a constant angle between the axis and L, the wobble's (about 10 deg here)
    cone = np.arccos(axis @ l_hat)
    assert math.radians(5.0) < cone[0] < math.radians(20.0)
    assert np.ptp(cone) < 1e-7
    # the precession: the axis' part normal to L turns at |L| / I_t
    e1 = axis[0] - (axis[0] @ l_hat) * l_hat
    e1 /= np.linalg.norm(e1)
    e2 = np.cross(l_hat, e1)
    phase = np.unwrap(np.arctan2(axis @ e2, axis @ e1))
    rate = np.linalg.norm(l_vec) / RING.transverse_inertia
    assert flight.t[-1] * rate > 4 * math.pi  # more than two turns of the cone
    assert np.max(np.abs(phase - rate * flight.t)) < 1e-6
    # the spin about the axis stays
    spin = flight.diagnostics[:, lay.D_OMEGA]
    assert np.max(np.abs(spin / spin[0] - 1.0)) < 1e-9


def test_the_wobble_puts_the_angular_momentum_off_the_axis():
    rate_deg_s = 300.0
    flight = fly(LAUNCH1.with_changes(aoa_rate_deg_s=rate_deg_s))
    expected = math.atan2(
        RING.transverse_inertia * math.radians(rate_deg_s), RING.spin_inertia * LAUNCH1.spin
    )
    assert flight.nutation_deg[0] == pytest.approx(math.degrees(expected), abs=1e-9)
    # the launch's axis is the gyroscopic model's
    gyro = rw.simulate(RING, LAUNCH1)
    assert np.allclose(
        flight.diagnostics[0, lay.D_AXIS_X : lay.D_AXIS_Z + 1], gyro.diagnostics[0, 14:17], atol=1e-15
    )


@pytest.mark.parametrize("spin_hz", [18.5, 37.0, 74.0])
def test_angle_between_momentum_and_axis_is_the_steady_precessions(spin_hz):
    """max angle(L, axis) = max I_t |M| / |L|^2 along the flight, to 2 %."""
    flight = fly(LAUNCH1.with_changes(spin_hz=spin_hz))
    torque = flight.diagnostics[:, lay.D_TORQUE]
    momentum = np.linalg.norm(flight.states[:, lay.LX : lay.LZ + 1], axis=1)
    steady = np.degrees(RING.transverse_inertia * torque / momentum**2)
    assert flight.nutation_deg.max() == pytest.approx(steady.max(), rel=0.02)


def test_fast_spin_limit_is_the_gyroscopic_model():
    """The landings part as 1/omega^2: launch 1 within 0.1 m, and within 5 mm at 4x its spin."""
    gaps = []
    for spin_hz in (18.5, 37.0, 74.0):
        launch = LAUNCH1.with_changes(spin_hz=spin_hz)
        rigid = fly(launch).summary()
        with warnings.catch_warnings():  # 74 Hz: the spin corrections end at 63 Hz (both models alike)
            warnings.simplefilter("ignore")
            gyro = rw.simulate(RING, launch).summary()
        gaps.append(math.hypot(rigid["distance_m"] - gyro["distance_m"], rigid["drift_m"] - gyro["drift_m"]))
    assert gaps[0] < 0.1
    assert gaps[2] < 0.005
    assert gaps[0] / gaps[1] > 2.5 and gaps[1] / gaps[2] > 2.5  # 4 for 1/omega^2; at least 2.5


def test_a_slow_disc_flies_rigid_where_the_gyroscopic_model_ends():
    """A 3 Hz Ultrastar: not gyroscopic for the paper's model, a flight to the ground for the rigid body."""
    disc = rw.Disc.ultrastar()
    launch = rw.Launch(speed=14.0, angle_deg=10.0, spin_hz=3.0, height=1.5, aoa_deg=5.0)
    assert rw.simulate(disc, launch).termination == "not_gyroscopic"
    flight = fly(launch, body=disc)
    assert flight.termination in ("landed", "landed_upside_down")
    assert flight.diagnostics[-1, lay.D_TIP_Z] == pytest.approx(0.0, abs=1e-9)


def test_spin_about_the_axis_only_decays_and_the_quaternion_stays_unit():
    flight = fly(LAUNCH1.with_changes(aoa_rate_deg_s=500.0))
    axial = np.abs(np.einsum("ij,ij->i", flight.states[:, lay.LX : lay.LZ + 1], flight.diagnostics[:, 14:17]))
    assert np.all(np.diff(axial) <= 1e-12 * axial[0])
    # unit to 1e-5 at the steps (the restoring term), and at the Hermite-interpolated touchdown
    norm = np.linalg.norm(flight.states[:, lay.QW :], axis=1)
    assert np.max(np.abs(norm[:-1] - 1.0)) < 1e-5
    assert abs(norm[-1] - 1.0) < 1e-4


def test_fixed_steps_converge_to_the_adaptive_flight():
    """rk4 and ab3 at 1 ms land within 1 mm of rk45 at rtol 1e-11 (launch 1)."""
    reference = fly(rtol=1e-11, max_step=5e-3).summary()
    for method in ("rk4", "ab3"):
        got = fly(method=method, dt=1e-3).summary()
        assert got["distance_m"] == pytest.approx(reference["distance_m"], abs=1e-3)
        assert got["drift_m"] == pytest.approx(reference["drift_m"], abs=1e-3)


def test_batch_equals_single_flights_bit_for_bit():
    spins, rates = [18.5, 30.0], [0.0, 250.0]
    batch = simulate_many(RING, LAUNCH1, values={"spin": spins, "aoa_rate": rates}, dynamics="rigid")
    for i, (spin, rate) in enumerate(zip(spins, rates, strict=True)):
        single = fly(LAUNCH1.with_changes(spin_hz=spin, aoa_rate_deg_s=rate)).summary()
        assert batch.column("distance_m")[i] == single["distance_m"]
        assert batch.column("drift_m")[i] == single["drift_m"]


def test_a_rigid_scenario_carries_its_dynamics_into_studies():
    scenario = rw.Scenario.resolve(RING, LAUNCH1, dynamics="rigid")
    flight = rw.simulate(scenario)
    assert flight.dynamics == "rigid" and flight.states.shape[1] == lay.N_STATE_RIGID
    batch = simulate_many(scenario, values={"spin": [18.5]})
    assert batch.column("distance_m")[0] == flight.summary()["distance_m"]
    gyro = simulate_many(RING, LAUNCH1, values={"spin": [18.5]})
    assert batch.column("distance_m")[0] != gyro.column("distance_m")[0]
    with pytest.raises(InputError, match="dynamics"):
        simulate_many(scenario, values={"spin": [18.5]}, dynamics="rigid")


def test_bad_dynamics_inputs_are_refused_by_name():
    with pytest.raises(ValueError, match="dynamics"):
        rw.simulate(RING, LAUNCH1, dynamics="wobbly")
    body = RING.body()
    generic = rw.Body(**{**body.__dict__, "transverse_inertia": None})
    with pytest.raises(InputError, match="transverse_inertia"):
        rw.simulate(generic, LAUNCH1, dynamics="rigid")
    with pytest.raises(InputError, match=r"aoa_rate_deg_s.*rigid"):
        rw.simulate(RING, LAUNCH1.with_changes(aoa_rate_deg_s=100.0))
    with pytest.raises(InputError, match="aoa_rate"):
        simulate_many(RING, LAUNCH1, values={"aoa_rate": [0.0, 100.0]})
    with pytest.raises(InputError, match="method"):
        fly(method="euler", dt=1e-4)
    with pytest.raises(InputError, match="dt"):
        fly(method="rk4", dt=0.02)
    with pytest.raises(InputError, match="transverse_inertia"):
        rw.Body(**{**body.__dict__, "transverse_inertia": -1.0})


@settings(max_examples=60, deadline=None)
@given(spin_hz=st.floats(0.1, 200.0), fraction=st.floats(-2.0, 2.0))
def test_the_wobble_is_at_most_the_spin(spin_hz, fraction):
    rate = fraction * 360.0 * spin_hz
    if abs(fraction) <= 1.0:
        assert (
            rw.Launch(speed=10.0, angle_deg=5.0, spin_hz=spin_hz, aoa_rate_deg_s=rate).aoa_rate_deg_s == rate
        )
    else:
        with pytest.raises(InputError, match="aoa_rate_deg_s"):
            rw.Launch(speed=10.0, angle_deg=5.0, spin_hz=spin_hz, aoa_rate_deg_s=rate)


@pytest.mark.parametrize(
    "argv, words",
    [
        (["simulate", "--aoa-rate", "300"], "needs dynamics='rigid'"),
        (["simulate", "--dynamics", "rigid", "--method", "euler", "--dt", "1e-4"], "nutation grow"),
        (["simulate", "--dynamics", "rigid", "--aoa-rate", "1e5"], "faster than the spin"),
    ],
)
def test_cli_refuses_in_one_line(argv, words, capsys):
    assert main(argv) == 2
    err = capsys.readouterr().err.strip()
    assert words in err and "\n" not in err and "Traceback" not in err


def test_cli_flies_the_rigid_body(capsys):
    assert main(["simulate", "--dynamics", "rigid", "--aoa-rate", "200", "--json"]) == 0
    out = capsys.readouterr().out
    expected = fly(LAUNCH1.with_changes(aoa_rate_deg_s=200.0)).summary()["distance_m"]
    import json

    assert json.loads(out)["distance_m"] == pytest.approx(expected, abs=1e-9)


def test_the_rigid_body_is_not_warned_of_a_slow_spin():
    """The gyroscopic model's "slow spin" warning (docs/validity.md) is not the rigid body's."""
    slow = LAUNCH1.with_changes(spin_hz=4.0)
    with warnings.catch_warnings(record=True) as gyro:
        warnings.simplefilter("always")
        rw.simulate(RING, slow)
    assert any("slow for the gyroscopic model" in str(w.message) for w in gyro)
    with warnings.catch_warnings(record=True) as rigid:
        warnings.simplefilter("always")
        rw.simulate(RING, slow, dynamics="rigid")
        simulate_many(RING, slow, values={"spin": [4.0, 5.0]}, dynamics="rigid")
    assert not any("gyroscopic model" in str(w.message) for w in rigid)


def test_without_aerodynamics_the_rigid_disc_flies_the_parabola():
    """No air, no wobble: the rigid body's axis stays, and it lands where the gyroscopic one does (1e-9 m)."""
    disc = rw.Disc.ultrastar()
    launch = rw.Launch(speed=14.0, angle_deg=10.0, spin_hz=10.0, height=1.5, aoa_deg=5.0)
    gyro = rw.simulate(disc, launch, aero="none").summary()
    rigid = fly(launch, body=disc, aero="none").summary()
    assert rigid["landing_x_m"] == pytest.approx(gyro["landing_x_m"], abs=1e-9)
    assert rigid["time_aloft_s"] == pytest.approx(gyro["time_aloft_s"], abs=1e-9)
