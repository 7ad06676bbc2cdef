"""Orders of convergence of the integrators and their agreement on launch 1.

References: forward Euler is first order, Adams-Bashforth 2/3 second/third,
classical Runge-Kutta fourth (Hairer, Norsett & Wanner, Solving ODEs I,
sec. II.1 and III.1).  The paper (section 'Trajectory Calculation') reports
that Euler and Adams-Bashforth 2 and 3 agree insignificantly apart.
"""

import math

import numpy as np
import pytest

import ringwing as rw
from ringwing.core import layout as lay

from .conftest import smooth_kernel

T_CHECK = 2.0  # s, a time every step size below lands on exactly
EXPECTED_ORDER = {"euler": 1, "ab2": 2, "ab3": 3, "rk4": 4}


def state_at(flight, t):
    index = int(np.argmin(np.abs(flight.t - t)))
    assert abs(flight.t[index] - t) < 1e-9
    return flight.states[index]


@pytest.fixture(scope="module")
def reference_state():
    launch = rw.Launch(speed=15.94, angle_deg=11.77, spin_hz=18.5, height=1.4)
    flight = rw.simulate("xzylo-painted", launch, aero=smooth_kernel(), method="rk4", dt=1e-4)
    return state_at(flight, T_CHECK)


@pytest.mark.parametrize("method", list(EXPECTED_ORDER))
def test_order_of_convergence(method, reference_state):
    """Position error at t = 2 s for dt halving from 0.02 s: log2 ratio = the order (+- 0.3)."""
    launch = rw.Launch(speed=15.94, angle_deg=11.77, spin_hz=18.5, height=1.4)
    steps = [0.02, 0.01, 0.005] if method != "euler" else [0.004, 0.002, 0.001]
    errors = []
    for dt in steps:
        flight = rw.simulate("xzylo-painted", launch, aero=smooth_kernel(), method=method, dt=dt)
        errors.append(np.linalg.norm(state_at(flight, T_CHECK)[:3] - reference_state[:3]))
    orders = np.log2(np.array(errors[:-1]) / np.array(errors[1:]))
    assert np.all(np.abs(orders - EXPECTED_ORDER[method]) < 0.3), (
        f"{method}: errors {errors} m, orders {orders}"
    )


def test_rk45_error_follows_the_tolerance(reference_state):
    """The adaptive method's error at 2 s shrinks with rtol (here from 1e-5 to 1e-9: by at least 100 x)."""
    launch = rw.Launch(speed=15.94, angle_deg=11.77, spin_hz=18.5, height=1.4)
    errors = []
    for rtol in (1e-5, 1e-9):
        flight = rw.simulate("xzylo-painted", launch, aero=smooth_kernel(), rtol=rtol)
        from ringwing.core.interpolation import resample

        state = resample(flight.t, flight.states, flight.derivatives, np.array([T_CHECK]))[0]
        errors.append(np.linalg.norm(state[:3] - reference_state[:3]))
    assert errors[1] < errors[0] / 100, errors
    assert errors[1] < 1e-6  # m


@pytest.fixture(scope="module")
def launch1_reference():
    """Launch 1 with the default table, rk45 at rtol 1e-11: the landing point to well below 1 mm."""
    launch = rw.Launch(speed=15.94, angle_deg=11.77, spin_hz=18.5, height=1.4)
    return rw.simulate("xzylo-painted", launch, aero="k-omega-sst", rtol=1e-11, max_step=0.01).summary()


@pytest.mark.parametrize(
    ("method", "dt", "tolerance_m"),
    [
        ("euler", 1e-3, 0.10),
        ("euler", 1e-4, 0.01),
        ("ab2", 1e-3, 0.005),
        ("ab3", 1e-3, 0.001),
        ("rk4", 1e-3, 0.001),
        ("rk45", None, 0.01),
    ],
)
def test_all_methods_agree_on_launch1_landing(method, dt, tolerance_m, launch1_reference):
    """Every method lands launch 1 at the reference point; the fixed-step ones closer as dt shrinks."""
    launch = rw.Launch(speed=15.94, angle_deg=11.77, spin_hz=18.5, height=1.4)
    summary = rw.simulate("xzylo-painted", launch, aero="k-omega-sst", method=method, dt=dt).summary()
    miss = math.hypot(
        summary["landing_x_m"] - launch1_reference["landing_x_m"],
        summary["landing_y_m"] - launch1_reference["landing_y_m"],
    )
    assert miss < tolerance_m, f"{method} dt={dt}: landing {miss:.4g} m from the reference"


def test_euler_and_adams_bashforth_agree(launch1_reference):
    """Section 'Trajectory Calculation': Euler and AB2/AB3 show 'insignificant discrepancy'.

    At dt = 1 ms the three distances agree within 0.2 % (8 cm of 40 m)."""
    launch = rw.Launch(speed=15.94, angle_deg=11.77, spin_hz=18.5, height=1.4)
    distances = [
        rw.simulate("xzylo-painted", launch, method=m, dt=1e-3).summary()["distance_m"]
        for m in ("euler", "ab2", "ab3")
    ]
    assert max(distances) - min(distances) < 0.002 * launch1_reference["distance_m"], distances


def test_euler_step_is_the_papers_update_order():
    """One Euler step by hand from section 'Basic Mechanics': P += dt v_n, v += dt a_n,
    L direction from L_n + dt M_n, |L| from |L_n| - dt T_w (eq:RotDecreaseEquation)."""
    from ringwing.core.dynamics import rhs

    launch = rw.Launch(speed=15.94, angle_deg=11.77, spin_hz=18.5, height=1.4, aoa_deg=3.0)
    dt = 0.01
    flight = rw.simulate("xzylo-painted", launch, aero=smooth_kernel(), method="euler", dt=dt)
    y0 = flight.states[0]
    f0 = np.empty(lay.N_STATE)
    diag = np.empty(lay.N_DIAG)
    rhs(y0, flight.params, flight.kernel, f0, diag)
    expected = np.empty(lay.N_STATE)
    expected[:6] = y0[:6] + dt * f0[:6]
    l0 = y0[6:]
    moved = l0 + dt * diag[lay.D_TORQUE_X : lay.D_TORQUE_Z + 1]
    expected[6:] = moved / np.linalg.norm(moved) * (np.linalg.norm(l0) - dt * diag[lay.D_SPIN_TORQUE])
    np.testing.assert_allclose(flight.states[1], expected, rtol=1e-14, atol=1e-16)
    assert diag[lay.D_TORQUE] > 0 and diag[lay.D_SPIN_TORQUE] > 0  # both terms exercised
