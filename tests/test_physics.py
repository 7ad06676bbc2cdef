"""Invariants of the equations of motion (section 'Basic Mechanics')."""

import math
import warnings

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import ringwing as rw
from ringwing import analysis
from ringwing.core import layout as lay
from ringwing.core.aerokernel import make_kernel
from ringwing.core.dynamics import rhs
from ringwing.validity import FlightValidityWarning, ValidityWarning

from .conftest import LAUNCH1, smooth_kernel

#: The invariants hold outside the model's validity ranges too (docs/validity.md), and the
#: launches below go beyond them on purpose (speeds of 1-40 m/s, spins of 5-80 Hz).
outside_validity_ranges = pytest.mark.filterwarnings("ignore::ringwing.validity.ValidityWarning")

launches = st.builds(
    rw.Launch,
    speed=st.floats(5.0, 30.0),
    angle_deg=st.floats(-20.0, 45.0),
    spin_hz=st.floats(5.0, 80.0),
    height=st.floats(0.5, 3.0),
    aoa_deg=st.floats(-10.0, 15.0),
    spin_direction=st.sampled_from(["cw", "ccw"]),
)


@outside_validity_ranges
@settings(max_examples=30, deadline=None)
@given(
    speed=st.floats(1.0, 40.0),
    angle=st.floats(-80.0, 80.0),
    model=st.sampled_from(["k-omega-sst", "weissinger"]),
)
def test_no_lift_without_angle_of_attack(speed, angle, model):
    """With the axis along the velocity (eq:RingAxisInitial) the lift is zero: exactly."""
    launch = rw.Launch(speed=speed, angle_deg=angle, spin_hz=20.0, height=1.0)
    flight = rw.simulate("xzylo-painted", launch, aero=model)
    assert flight.diagnostics[0, lay.D_AOA] < 1e-13  # rad: round-off of the axis and velocity
    assert flight.diagnostics[0, lay.D_LIFT] < 1e-12  # N (round-off; the weight is 0.24 N)
    assert flight.diagnostics[0, lay.D_TORQUE] < 1e-16  # N m: the drag's round-off arm


@outside_validity_ranges
@settings(max_examples=20, deadline=None)
@given(launch=launches, model=st.sampled_from(["k-omega-sst", "transition-sst", "tarr"]))
def test_drag_only_slows(launch, model):
    """Lift is normal to v, so d(|v|^2/2)/dt + g v_z = (F_drag . v)/m <= 0 at every state."""
    flight = rw.simulate("xzylo-painted", launch, aero=model)
    d = flight.diagnostics
    v = flight.states[:, lay.VX : lay.VZ + 1]
    a = d[:, lay.D_AX : lay.D_AZ + 1]
    power_per_mass = np.einsum("ij,ij->i", a, v) + 9.81 * v[:, 2]
    assert np.all(power_per_mass <= 1e-9)
    assert np.all(d[:, lay.D_DRAG] > 0)


@outside_validity_ranges
@settings(max_examples=15, deadline=None)
@given(launch=launches)
def test_zero_arm_gives_no_precession(launch):
    """COP on the COM: eq:TorqueChange vanishes and the axis keeps its direction (spin still decays)."""
    ring = rw.Ring.preset("xzylo-painted")
    kernel = smooth_kernel(cop_com_offset_per_rad=0.0, cop_at_zero=ring.com_from_leading_edge)
    flight = rw.simulate(ring, launch, aero=kernel)
    axis = flight.diagnostics[:, lay.D_AXIS_X : lay.D_AXIS_Z + 1]
    assert np.max(np.abs(axis - axis[0])) < 1e-12
    spin = flight.diagnostics[:, lay.D_OMEGA]
    assert spin[-1] < spin[0]


def test_precession_rate_is_torque_over_angular_momentum():
    """Gyroscope: with M normal to L, |d(axis)/dt| = |M| / |L| (e.g. Goldstein, Classical Mechanics, 5.7)."""
    launch = rw.Launch(**LAUNCH1, aoa_deg=5.0)
    flight = rw.simulate("xzylo-painted", launch, aero="k-omega-sst")
    y = flight.states[0]
    f = np.empty(lay.N_STATE)
    diag = np.empty(lay.N_DIAG)
    rhs(y, flight.params, flight.kernel, f, diag)
    l_vec = y[lay.LX :]
    l_hat = l_vec / np.linalg.norm(l_vec)
    axis_rate = (f[lay.LX :] - np.dot(f[lay.LX :], l_hat) * l_hat) / np.linalg.norm(l_vec)
    assert np.linalg.norm(axis_rate) == pytest.approx(diag[lay.D_TORQUE] / np.linalg.norm(l_vec), rel=1e-12)
    # the aerodynamic torque is normal to the axis: it turns L without changing |L|
    assert abs(np.dot(diag[lay.D_TORQUE_X : lay.D_TORQUE_Z + 1], l_hat)) < 1e-15


def test_spin_decay_rate_by_hand():
    """d omega/dt at release from eq:RotDecreaseEquation (as a torque) with laminar flat-plate shear.

    Painted X-Zylo, launch 1: omega = 2 pi 18.5 = 116.24 rad/s, r_a = 48.5 mm, r_i = 47.5 mm,
    omega r_a = 5.6376 m/s, U = sqrt(5.6376^2 + 15.94^2) = 16.9076 m/s,
    tau_w = 0.664 rho U^2 / sqrt(U l / nu) with l = 54.5 mm: Re = 60 791, tau_w = 0.9269 Pa;
    A = 2 pi (r_a + r_i) l = 0.032874 m^2; T = tau_w A r_a (omega r_a / U) = 4.928e-4 N m;
    I = m (r_a^2 + r_i^2)/2 = 23.97 g * 4.6085e-3 m^2 / 2 = 5.5233e-5 kg m^2; d omega/dt = -8.92 rad/s^2.
    """
    rho, nu = 1.204, 1.825e-5 / 1.204
    omega, r_a, r_i, chord, v, m = 2 * math.pi * 18.5, 0.0485, 0.0475, 0.0545, 15.94, 0.02397
    surface = math.hypot(omega * r_a, v)
    tau = 0.664 * rho * surface**2 / math.sqrt(surface * chord / nu)
    torque = tau * 2 * math.pi * (r_a + r_i) * chord * r_a * omega * r_a / surface
    inertia = 0.5 * m * (r_a**2 + r_i**2)
    expected = -torque / inertia
    assert expected == pytest.approx(-8.92, abs=0.01)
    flight = rw.simulate("xzylo-painted", rw.Launch(**LAUNCH1), aero="k-omega-sst")
    y, f = flight.states[0], flight.derivatives[0]
    l_hat = y[lay.LX :] / np.linalg.norm(y[lay.LX :])
    omega_dot = np.dot(f[lay.LX :], l_hat) / flight.body.spin_inertia
    assert omega_dot == pytest.approx(expected, rel=1e-9)


def test_default_spin_swerves_right_first():
    """Discussion of fig:allResultPlots b: launch 1 first swerves right (y < 0), then, after the
    torque flip, left; the default spin direction is defined by this."""
    flight = rw.simulate("xzylo-painted", rw.Launch(**LAUNCH1), aero="k-omega-sst")
    summary = flight.summary()
    assert summary["torque_flips"], "launch 1 has a torque flip"
    flip_t = summary["torque_flips"][0]["t_s"]
    data = flight.data
    before = data[data["t_s"] <= flip_t]
    assert before["vy_m_s"].iloc[-1] < 0 and before["y_m"].min() < 0
    assert data["vy_m_s"].iloc[-1] > 0  # swerving left at the end
    mirrored = rw.simulate("xzylo-painted", rw.Launch(**LAUNCH1, spin_direction="ccw"), aero="k-omega-sst")
    np.testing.assert_allclose(mirrored.states[:, lay.Y], -flight.states[:, lay.Y], atol=1e-9)


def test_aoa_beyond_the_model_ends_the_flight():
    """A kernel valid only to 20 deg stops the flight with 'aoa_out_of_model' instead of extrapolating."""
    kernel = smooth_kernel()
    short = make_kernel(
        kernel.breaks,
        kernel.cl_coef,
        kernel.cd_coef,
        kernel.cop_coef,
        reference_area=float(kernel.scalars[0]),
        aoa_max=math.radians(20.0),
    )
    flight = rw.simulate("xzylo-painted", rw.Launch(**LAUNCH1, aoa_deg=15.0), aero=short)
    assert flight.termination == "aoa_out_of_model"
    assert flight.t[-1] > 0.5 and np.all(np.isfinite(flight.data.to_numpy()))
    assert flight.data["aoa_deg"].max() == pytest.approx(20.0, abs=0.01)  # it ran up to the model's edge
    with pytest.raises(ValueError, match=r"aoa_deg: .*25.0 deg is outside the aerodynamic model"):
        rw.simulate("xzylo-painted", rw.Launch(**LAUNCH1, aoa_deg=25.0), aero=short)


def test_flight_phases_of_launch1():
    """Section 'First Drop and Equilibrium Phase' and fig:allResultPlots e/o: the first drop is
    absorbed after about 0.3 s; the second drop sets in once the AoA passes about 10 deg (flow
    separation).  Accepted: first drop end in [0.2, 0.4] s; AoA at the second drop's start (the phase
    rule: load factor 0.1 below its peak, which lags the run-away onset of tests/test_paper_checks.py)
    in (10, 18) deg."""
    flight = rw.simulate("xzylo-painted", rw.Launch(**LAUNCH1))
    phases = flight.summary()["phases"]
    assert phases["first_phase"] == "drop"
    assert 0.2 <= phases["first_drop_end_s"] <= 0.4
    start = phases["second_drop_start_s"]
    assert start is not None and phases["first_drop_end_s"] < start < flight.t[-1]
    aoa_at_start = np.interp(start, flight.data["t_s"], flight.data["aoa_deg"])
    assert 10.0 < aoa_at_start < 18.0


@pytest.mark.parametrize("aoa_deg", [-6.0, 0.0, 5.0, 15.0])
def test_first_phase_lasts_about_a_quarter_second(aoa_deg):
    """Section 'Human Induced Launch' (fig:HumanInducedLaunch, 5 deg launch angle, 16 m/s): the first
    phase lasts approximately 0.25 s whatever the initial AoA; accepted 0.15-0.5 s.  A large initial AoA
    makes it a rise."""
    launch = rw.Launch(speed=16.0, angle_deg=5.0, spin_hz=50.0, height=1.4, aoa_deg=aoa_deg)
    phases = rw.simulate("xzylo-painted", launch).summary()["phases"]
    assert 0.15 <= phases["first_drop_end_s"] <= 0.5
    assert phases["first_phase"] == ("rise" if aoa_deg >= 5.0 else "drop")


@pytest.mark.parametrize(
    ("changes", "warns"),
    [({"angle_deg": 89.9}, False), ({"angle_deg": 45.0}, False), ({"speed": 1e-6}, True)],
)
def test_a_flight_without_an_equilibrium_reports_no_phases(changes, warns):
    """Issue 7: at --angle 89.9 the phases reported 'equilibrium AoA 179.07 deg' (the ring comes down
    tail first), at --speed 1e-6 102.27 deg (a drop).  The equilibrium needs the load factor to
    settle within 0.5 of 1 with the AoA below 15 deg (core.summary.EQUILIBRIUM_LOAD_BAND,
    EQUILIBRIUM_MAX_AOA); these flights never get there, so every phase entry is None, in the
    summary and in a batch."""
    launch = rw.Launch(**{**LAUNCH1, **changes})
    with warnings.catch_warnings():
        # 1e-6 m/s is far below the tables' Reynolds numbers (docs/validity.md): it warns
        warnings.simplefilter("ignore" if warns else "error", ValidityWarning)
        # the steep launches are inside the ranges at launch, but slow below the paper's 6 m/s in
        # flight (to 3.9 and 0.05 m/s), which is said along the flight (issue 19): not this test's subject
        warnings.simplefilter("ignore", FlightValidityWarning)
        phases = rw.simulate("xzylo-painted", launch).summary()["phases"]
        batch = analysis.simulate_many("xzylo-painted", launch, values={"angle": [launch.angle_deg]})
    assert set(phases.values()) == {None}, phases
    table = batch.table()
    assert table["first_phase"][0] is None
    times = table[["first_drop_end_s", "second_drop_start_s", "equilibrium_aoa_deg"]].to_numpy()
    assert np.isnan(times).all()


@pytest.mark.parametrize("heading_deg", [0.0, 90.0, 180.0, -45.0])
def test_drift_is_measured_from_the_launch_line(heading_deg):
    """Rotating the launch heading rotates the whole flight about z: distance, time and the
    drift (lateral offset from the launch line) are unchanged (to 1 mm)."""
    reference = rw.simulate("xzylo-painted", rw.Launch(**LAUNCH1)).summary()
    turned = rw.simulate("xzylo-painted", rw.Launch(**LAUNCH1, heading_deg=heading_deg)).summary()
    for key in ("distance_m", "drift_m", "max_drift_left_m", "max_drift_right_m", "time_aloft_s"):
        assert turned[key] == pytest.approx(reference[key], abs=1e-3), key


def test_drift_sides_are_named_and_unsigned():
    """Issue 7: max_drift_m was the signed offset of largest magnitude, so a Monte Carlo's p05 was
    -1.66 m beside a mean drift of +1.10 m.  Now drift_m is signed (positive left, documented) and
    the largest offsets to each side are distances named by their side; max_abs_drift_m is the
    larger.  Launch 1 swerves right, then left (fig:allResultPlots b); the sides agree with a fine
    resampling of the trajectory to 1e-6 m."""
    flight = rw.simulate("xzylo-painted", rw.Launch(**LAUNCH1))
    summary = flight.summary()
    assert "max_drift_m" not in summary
    y = flight.resample(1e-4)["y_m"].to_numpy()  # heading 0: the lateral offset is y
    assert summary["max_drift_left_m"] == pytest.approx(max(y.max(), 0.0), abs=1e-6)
    assert summary["max_drift_right_m"] == pytest.approx(max(-y.min(), 0.0), abs=1e-6)
    assert summary["max_drift_right_m"] > 0.0 and summary["max_drift_left_m"] > 0.0
    assert summary["max_abs_drift_m"] == max(summary["max_drift_left_m"], summary["max_drift_right_m"])
    assert summary["drift_m"] == pytest.approx(summary["landing_y_m"])
    samples = analysis.monte_carlo("xzylo-painted", rw.Launch(**LAUNCH1), n=200, seed=1).samples
    for side in ("max_drift_left_m", "max_drift_right_m", "max_abs_drift_m"):
        assert (samples[side] >= 0).all(), side


@pytest.mark.parametrize("angle_deg", [30.0, 45.0, 70.0])
def test_steep_launches_land(angle_deg):
    """Steep launches pass 90 deg AoA near the apex; the tables continue by front-back symmetry
    (core.aerokernel.mirror_beyond_90) and the flight lands (the paper's fig:LaunchAngle_ParameterAnalysis
    covers 0-90 deg launch angles)."""
    flight = rw.simulate(
        "xzylo-painted", rw.Launch(speed=16.0, angle_deg=angle_deg, spin_hz=50.0, height=1.4)
    )
    assert flight.landed
    assert flight.data["aoa_deg"].max() > 90.0
    assert np.all(np.isfinite(flight.data.to_numpy()))


def test_flight_that_does_not_land_has_no_touchdown_values():
    flight = rw.simulate("xzylo-painted", rw.Launch(**LAUNCH1), t_max=1.0)
    summary = flight.summary()
    assert summary["termination"] == "max_time"
    for key in ("distance_m", "time_aloft_s", "drift_m", "landing_x_m", "landing_y_m"):
        assert summary[key] is None
    assert summary["end_t_s"] == pytest.approx(1.0) and summary["end_z_m"] > 1.0
    assert '"distance_m": null' in flight.to_json()
    budget = rw.simulate("xzylo-painted", rw.Launch(**LAUNCH1), method="euler", dt=1e-4, max_steps=100)
    assert budget.termination == "max_steps" and len(budget.t) == 101


@outside_validity_ranges  # that air also puts the Reynolds number out of range
def test_unstartable_launch_is_a_clear_error():
    """Forces that overflow at release (air 1e306 kg/m^3 dense) are an error naming the launch;
    a speed of 1e308 m/s is refused before, as far beyond the incompressible model (test_validity)."""
    with pytest.raises(ValueError, match="non-finite forces at release"):
        rw.simulate("xzylo-painted", rw.Launch(**LAUNCH1), env=rw.Environment(density=1e306))
    with pytest.raises(ValueError, match=r"speed: 1e\+308 m/s is Mach"):
        rw.simulate("xzylo-painted", rw.Launch(speed=1e308, angle_deg=10.0, spin_hz=18.5))


def test_table_on_a_larger_ring_is_rescaled_and_warned():
    """A ring of twice the X-Zylo's size (same aspect ratio) flies the table rescaled to its d*l and
    chord, silently; another aspect ratio warns (GeometryWarning)."""
    from ringwing.flight import GeometryWarning

    xzylo = rw.Ring.preset("xzylo-painted")
    big = xzylo.with_changes(
        outer_diameter=2 * xzylo.outer_diameter,
        chord_mean=2 * xzylo.chord_mean,
        chord_min=2 * xzylo.chord_min,
        chord_max=2 * xzylo.chord_max,
        com_from_leading_edge=2 * xzylo.com_from_leading_edge,
    )
    # twice the chord: twice the table's Reynolds number, beyond the paper's 6-18 m/s (docs/validity.md)
    with pytest.warns(ValidityWarning, match="Reynolds number of 1.15e"):
        flight = rw.simulate(big, rw.Launch(**LAUNCH1))
    assert flight.kernel.scalars[0] == pytest.approx(big.reference_area)
    aoa, omega = flight.diagnostics[1, lay.D_AOA], flight.diagnostics[1, lay.D_OMEGA]
    small = rw.simulate(xzylo, rw.Launch(**LAUNCH1)).aero
    assert flight.diagnostics[1, lay.D_COP] == pytest.approx(2 * small.cop(aoa, spin=omega), rel=1e-9)
    long = xzylo.with_changes(chord_mean=0.06, chord_max=0.065)
    with pytest.warns(GeometryWarning, match="aspect ratio"):
        rw.simulate(long, rw.Launch(**LAUNCH1))


def test_spin_corrections_are_not_extrapolated():
    """The reconstructed spin corrections hold their 63 Hz value above 63 Hz (docs/aero.md)."""
    model = rw.aero.get_model("k-omega-sst")
    at_limit = model.cd(0.1, spin=2 * math.pi * 63.0)
    assert model.cd(0.1, spin=2 * math.pi * 1000.0) == pytest.approx(at_limit)
    assert model.cd(0.1, spin=2 * math.pi * 30.0) < at_limit
