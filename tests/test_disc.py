"""Flying discs (issue 18, item 2): the body, Hummel's model, shotshaper's files and launches.

Sources of the numbers:
* Hummel's linear model with FrisPy 2.0.2's coefficients (``frispy.model.Model``; Hummel 2003);
* shotshaper's ``DiscGolfDisc.initialize_shot`` and ``transforms.T_12`` (its velocity, attitude
  and normal), computed here independently with scipy's rotations (``T_12`` is the z-y-x Euler
  rotation ``Rz(psi) Ry(theta) Rx(phi)``), for the three throws of shotshaper's
  ``examples/disc_experimental_trajectory_comparison.py`` (throws 1, 6 and 15);
* closed forms: a disc without aerodynamics falls as the parabola and touches down when its
  lowest rim point reaches the ground; the damping torques solve their implicit equation.
"""

from __future__ import annotations

import math
import warnings
from pathlib import Path

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

import ringwing as rw
from ringwing.aero.disc import HUMMEL, DiscAero
from ringwing.analysis import simulate_many
from ringwing.core import layout as lay
from ringwing.core.dynamics import rhs
from ringwing.errors import InputError
from ringwing.scenario import Scenario

DATA = Path(__file__).parent / "data" / "discs"
#: shotshaper's three example throws: pitch, roll, nose (deg), speed (m/s), spin (rad/s), yaw (deg).
THROWS = {
    1: (15.5, 21.8, 0.0, 24.7, 138.0, -31.6),
    6: (12.3, 14.7, 0.8, 24.2, 128.5, -9.6),
    15: (5.2, -0.7, 0.0, 24.5, 147.7, 8.0),
}


def shotshaper_initial(pitch, roll, nose, speed, yaw):
    """shotshaper's initial velocity and disc normal, from its formulas with scipy's rotations."""
    p, y, phi, theta = np.radians([pitch, yaw, roll, nose])
    velocity = speed * np.array([np.cos(p) * np.cos(y), -np.cos(p) * np.sin(y), np.sin(p)])
    t12 = Rotation.from_euler("ZYX", [0.0, theta, phi]).as_matrix()
    attitude = np.array([phi, theta, 0.0]) + t12 @ np.array([0.0, p, 0.0])
    t12 = Rotation.from_euler("ZYX", attitude[::-1]).as_matrix()  # (psi, theta, phi)
    return velocity, t12[2]  # the body z axis in Earth axes: T_12's last row


def state_of(disc, launch, env=None):
    scenario = Scenario.resolve(disc, launch, env=env)
    return scenario, scenario.y0


@pytest.mark.parametrize("throw", sorted(THROWS))
def test_from_shotshaper_starts_as_shotshaper_does(throw):
    pitch, roll, nose, speed, omega, _ = THROWS[throw]
    launch = rw.Launch.from_shotshaper(
        speed=speed, omega=omega, pitch=pitch, roll_angle=roll, nose_angle=nose, position=(0, 0, 1.5)
    )
    velocity, normal = shotshaper_initial(pitch, roll, nose, speed, 0.0)
    scenario, y0 = state_of(rw.Disc.ultrastar(), launch)
    assert np.allclose(y0[lay.VX : lay.VZ + 1], velocity, atol=1e-12, rtol=0)
    # the core's axis is the disc's normal; shotshaper's positive omega (a right-handed backhand)
    # spins clockwise seen from above: L points down
    axis = scenario.params[lay.SPIN_SIGN] * y0[lay.LX :] / np.linalg.norm(y0[lay.LX :])
    assert np.allclose(axis, normal, atol=1e-12, rtol=0)
    assert y0[lay.LZ] < 0 and launch.spin_direction == "cw"
    assert np.linalg.norm(y0[lay.LX :]) == pytest.approx(scenario.body.spin_inertia * omega, rel=1e-14)
    assert y0[lay.Z] == 1.5 and launch.spin_hz == pytest.approx(omega / (2 * math.pi), rel=1e-15)


def test_from_shotshaper_with_yaw_heads_where_shotshaper_throws():
    pitch, roll, nose, speed, omega, yaw = THROWS[1]
    launch = rw.Launch.from_shotshaper(
        speed=speed, omega=omega, pitch=pitch, roll_angle=roll, nose_angle=nose, yaw=yaw, position=(0, 0, 1.5)
    )
    velocity, _ = shotshaper_initial(pitch, roll, nose, speed, yaw)
    assert np.allclose(launch.velocity(), velocity, atol=1e-12)
    assert launch.heading_deg == pytest.approx(-yaw, abs=1e-12)  # shotshaper's yaw is to the right


def test_a_release_off_the_origin_flies_from_there():
    """shotshaper's position=(x, y, z): the same flight moved by (x, y), measured from the release.

    (Until the release point was a Launch's, this test asserted the refusal of x or y not 0.)
    """
    at_origin = rw.Launch.from_shotshaper(speed=20, omega=100, pitch=10, roll_angle=10, position=(0, 0, 1.5))
    moved = rw.Launch.from_shotshaper(speed=20, omega=100, pitch=10, roll_angle=10, position=(1.0, -2.0, 1.5))
    assert (moved.release_x, moved.release_y) == (1.0, -2.0)
    disc = rw.Disc.ultrastar()
    a, b = rw.simulate(disc, at_origin), rw.simulate(disc, moved)
    # the release 1 m on and 2 m to the right; in still air the same flight (translation
    # invariance), to the adaptive steps' tolerance (the offset changes their error scale)
    assert np.array_equal(b.states[0] - a.states[0], [1.0, -2.0, 0, 0, 0, 0, 0, 0, 0])
    sa, sb = a.summary(), b.summary()
    assert sb["landing_x_m"] - 1.0 == pytest.approx(sa["landing_x_m"], abs=1e-5)
    assert sb["landing_y_m"] + 2.0 == pytest.approx(sa["landing_y_m"], abs=1e-5)
    for key in ("distance_m", "drift_m", "time_aloft_s", "max_drift_left_m", "max_drift_right_m"):
        assert sb[key] == pytest.approx(sa[key], abs=1e-5)
    with pytest.raises(InputError, match=r"position"):
        rw.Launch.from_shotshaper(speed=20, omega=100, pitch=10, position=(float("nan"), 0.0, 1.5))
    with pytest.raises(InputError, match=r"^position: "):
        rw.Launch.from_shotshaper(speed=20, omega=100, pitch=10, position=(1.0, 1.5))


@pytest.mark.parametrize("alpha_deg", [-60.0, -10.0, 0.0, 4.0, 12.5, 45.0, 90.0])
def test_hummel_model_is_its_formulas(alpha_deg):
    model = DiscAero.hummel(0.27)
    a = math.radians(alpha_deg)
    got = model.coefficients(alpha_deg)
    assert got["cl"] == pytest.approx(HUMMEL["PL0"] + HUMMEL["PLa"] * a, rel=1e-12, abs=1e-15)
    a0 = math.radians(HUMMEL["alpha_0_deg"])
    assert got["cd"] == pytest.approx(HUMMEL["PD0"] + HUMMEL["PDa"] * (a - a0) ** 2, rel=1e-12)
    assert got["cm"] == pytest.approx(HUMMEL["PTy0"] + HUMMEL["PTya"] * a, rel=1e-12, abs=1e-15)


def test_the_core_sees_the_disc_model_at_the_disc_angle():
    """rhs at a launch state: CL, CD of Hummel at the launch's AoA, lift q S CL, moment q S d CM."""
    disc = rw.Disc.ultrastar()
    launch = rw.Launch(speed=15.0, angle_deg=3.0, spin_hz=8.0, height=1.0, aoa_deg=6.0)
    scenario, y0 = state_of(disc, launch)
    dydt, diag = np.empty(lay.N_STATE), np.empty(lay.N_DIAG)
    assert rhs(y0, scenario.params, scenario.kernel, dydt, diag) == lay.OK
    # the diagnostic is the disc's own angle of attack; its model is looked up at theta = 96 deg
    assert math.degrees(diag[lay.D_AOA]) == pytest.approx(6.0, abs=1e-9)
    expected = disc.aero.coefficients(6.0)
    assert diag[lay.D_CL] == pytest.approx(expected["cl"], rel=1e-12)
    assert diag[lay.D_CD] == pytest.approx(expected["cd"], rel=1e-12)  # no viscous term for a disc
    q = 0.5 * scenario.params[lay.RHO] * 15.0**2
    assert diag[lay.D_LIFT] == pytest.approx(q * disc.area * expected["cl"], rel=1e-12)
    # the spin damping is the whole spin torque (Hummel's: the wall shear is off)
    omega = 2 * math.pi * 8.0
    assert diag[lay.D_SPIN_TORQUE] == pytest.approx(q * disc.area * disc.aero.spin_damping * omega, rel=1e-12)


def test_damping_torques_solve_their_implicit_equation():
    """M = A + q S (k_r p x_d + k_q q y_d) with the rates of M itself, p = -s M.y/|L|, q = s M.x/|L|."""
    disc = rw.Disc.ultrastar()
    undamped = disc.with_changes(
        aero=DiscAero.hummel(disc.diameter, {"PTxwx": 0.0, "PTywy": 0.0, "PTxwz": 0.0})
    )
    launch = rw.Launch(speed=15.0, angle_deg=3.0, spin_hz=8.0, height=1.0, aoa_deg=6.0, roll_deg=-12.0)
    (sa, y0), (sb, _) = state_of(undamped, launch), state_of(disc, launch)
    da, db, diag = np.empty(9), np.empty(9), np.empty(lay.N_DIAG)
    rhs(y0, sa.params, sa.kernel, da, diag)
    rhs(y0, sb.params, sb.kernel, db, diag)
    p = sb.params
    n = diag[lay.D_AXIS_X : lay.D_AXIS_Z + 1]
    v = y0[lay.VX : lay.VZ + 1]
    x_d = v / np.linalg.norm(v) - n * np.dot(n, v) / np.linalg.norm(v)
    x_d /= np.linalg.norm(x_d)
    y_d = np.cross(n, x_d)
    lmag = np.linalg.norm(y0[lay.LX :])
    s = p[lay.SPIN_SIGN]
    # the torques without the spin decay (which is along L and the same in both)
    spin_part = -diag[lay.D_SPIN_TORQUE] * y0[lay.LX :] / lmag
    a_torque, m = da[lay.LX :] - spin_part, db[lay.LX :] - spin_part
    qs = 0.5 * p[lay.RHO] * np.dot(v, v) * disc.area
    roll_rate, pitch_rate = -s * np.dot(m, y_d) / lmag, s * np.dot(m, x_d) / lmag
    omega_z = s * lmag / p[lay.SPIN_INERTIA]
    expected = a_torque + qs * (
        (p[lay.ROLL_DAMPING] * roll_rate + p[lay.SPIN_ROLL] * omega_z) * x_d
        + p[lay.PITCH_DAMPING] * pitch_rate * y_d
    )
    assert np.allclose(m, expected, rtol=1e-12, atol=1e-15)
    assert np.dot(m - a_torque, n) == pytest.approx(0.0, abs=1e-15)  # the damping is in the disc's plane


@pytest.mark.parametrize("roll_deg", [0.0, 30.0, -45.0])
def test_without_aerodynamics_a_disc_touches_down_at_its_rim(roll_deg):
    """The parabola from 1 m; the lowest rim point R sin|roll| below the centre lands at
    t = sqrt(2 (h - R sin|roll|) / g)."""
    disc = rw.Disc.ultrastar()
    launch = rw.Launch(speed=6.0, angle_deg=0.0, spin_hz=8.0, height=1.0, roll_deg=roll_deg)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        flight = rw.simulate(disc, launch, aero="none")
    drop = 1.0 - disc.radius * math.sin(math.radians(abs(roll_deg)))
    assert flight.termination == "landed"
    assert flight.t[-1] == pytest.approx(math.sqrt(2 * drop / 9.81), abs=1e-9)
    assert flight.states[-1, lay.X] == pytest.approx(6.0 * flight.t[-1], abs=1e-9)


@pytest.mark.parametrize(("direction", "side"), [("cw", 1.0), ("ccw", -1.0)])
def test_a_nose_up_moment_rolls_a_clockwise_disc_to_the_left(direction, side):
    """Gyroscopic precession: a right-handed backhand (clockwise from above) fades left when the
    pitching moment is nose up (CM > 0): its normal tilts towards +y (the left edge goes down)."""
    alpha = np.array([-90.0, 90.0])
    model = DiscAero.from_samples(alpha, [0.0, 0.0], [0.1, 0.1], [0.05, 0.05], 0.27)
    disc = rw.Disc.ultrastar().with_changes(aero=model)
    scenario, y0 = state_of(disc, rw.Launch(speed=15.0, angle_deg=0.0, spin_hz=8.0, spin_direction=direction))
    dydt, diag = np.empty(9), np.empty(lay.N_DIAG)
    rhs(y0, scenario.params, scenario.kernel, dydt, diag)
    lmag = np.linalg.norm(y0[lay.LX :])
    turning = (
        dydt[lay.LX :] - np.dot(dydt[lay.LX :], y0[lay.LX :]) * y0[lay.LX :] / lmag**2
    )  # not the spin decay
    axis_rate = scenario.params[lay.SPIN_SIGN] * turning / lmag
    assert np.sign(axis_rate[1]) == side and abs(axis_rate[0]) < 1e-12 and abs(axis_rate[2]) < 1e-12


def test_a_disc_flies_its_own_model_unless_told_otherwise():
    disc = rw.Disc.ultrastar()
    launch = rw.Launch(speed=14.0, angle_deg=5.0, spin_hz=10.0, height=1.0, aoa_deg=5.0)
    own = Scenario.resolve(disc, launch)
    assert own.aero is disc.aero
    assert Scenario.resolve(disc, launch, aero="none").aero is None


def test_disc_batch_flies_as_single_flights():
    disc = rw.Disc.ultrastar()
    launch = rw.Launch(speed=14.0, angle_deg=5.0, spin_hz=10.0, height=1.0, aoa_deg=5.0)
    values = {"roll": [0.0, -20.0, 15.0], "speed": [14.0, 16.0, 12.0]}
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        table = simulate_many(disc, launch, values=values).table()
        for k in range(3):
            single = rw.simulate(
                disc, launch.with_changes(roll_deg=values["roll"][k], speed=values["speed"][k])
            )
            assert table["distance_m"][k] == single.summary()["distance_m"]
            assert table["drift_m"][k] == single.summary()["drift_m"]


def test_shotshaper_file_is_read_as_shotshaper_reads_it():
    disc = rw.Disc.from_shotshaper(DATA / "shotshaper_format.yaml", mass=0.175)
    assert disc.diameter == 0.211
    assert disc.spin_inertia == pytest.approx(0.175 * 7.465e-03, rel=1e-15)  # J_z times the mass
    assert disc.transverse_inertia == pytest.approx(0.175 * 3.755e-03, rel=1e-15)
    got = disc.aero.coefficients([-90.0, -10.0, 0.0, 5.0, 90.0, 20.0])
    assert np.allclose(got["cl"][:5], [0.0, -0.342, 0.0, 0.1736, 0.0], atol=1e-12)
    assert np.allclose(got["cd"][:5], [2.08, 0.1403, 0.08, 0.0952, 2.08], atol=1e-12)
    assert np.allclose(got["cm"][:5], [0.0, -0.0342, 0.0, 0.01736, 0.0], atol=1e-12)
    # between samples: linear, as shotshaper's interp1d(kind="linear")
    assert got["cl"][5] == pytest.approx(0.342 + (0.866 - 0.342) * 0.5, abs=1e-12)


@pytest.mark.parametrize(
    ("text", "fragment"),
    [
        ("diameter: 0.2\n", "the key(s) J_xy, J_z, alpha, Cl, Cd, Cm are missing"),
        ("[1, 2", "not a YAML disc file"),
        ("just text", "not a shotshaper disc file"),
    ],
)
def test_bad_shotshaper_files_are_refused_with_the_file_named(tmp_path, text, fragment):
    path = tmp_path / "bad.yaml"
    path.write_text(text)
    with pytest.raises(InputError, match=r"^path: ") as info:
        rw.Disc.from_shotshaper(path)
    assert fragment in str(info.value) and ("bad.yaml" in str(info.value))


def test_disc_tables_must_cover_the_angles_or_be_clamped():
    with pytest.raises(InputError, match=r"^alpha_deg: the table covers -30 to 30 deg"):
        DiscAero.from_samples([-30, 0, 30], [0, 0.3, 0.6], [0.1, 0.1, 0.2], [0, 0, 0.01], 0.2)
    clamped = DiscAero.from_samples(
        [-30, 0, 30], [0, 0.3, 0.6], [0.1, 0.1, 0.2], [0, 0, 0.01], 0.2, extrapolate="clamp"
    )
    assert clamped.coefficients(60.0)["cl"] == pytest.approx(0.6)
    with pytest.raises(InputError, match=r"^alpha_deg: angles 0 and 0 deg"):
        DiscAero.from_samples([-90, 0, 0, 90], [0, 0, 0, 0], [1, 1, 1, 1], [0, 0, 0, 0], 0.2)
    with pytest.raises(InputError, match=r"^cd: value 2 is nan"):
        DiscAero.from_samples([-90, 0, 90], [0, 0, 0], [1, float("nan"), 1], [0, 0, 0], 0.2)


@pytest.mark.parametrize(
    ("changes", "field"),
    [
        ({"transverse_inertia": 0.003}, "transverse_inertia"),  # above the spin inertia 0.002352
        ({"spin_inertia": 0.01}, "spin_inertia"),  # above m R^2 = 0.00326
        ({"diameter": 2.0}, "diameter"),
        ({"mass": -0.1}, "mass"),
        ({"aero": "hummel"}, "aero"),
    ],
)
def test_bad_discs_are_refused_by_name(changes, field):
    with pytest.raises(InputError, match=rf"^{field}: "):
        rw.Disc.ultrastar().with_changes(**changes)


@pytest.mark.parametrize("roll", [-91.0, 95.0, float("nan")])
def test_roll_out_of_range_is_refused(roll):
    with pytest.raises(ValueError, match=r"^roll_deg: "):
        rw.Launch(speed=15.0, angle_deg=5.0, spin_hz=8.0, roll_deg=roll)


def test_a_disc_that_lands_on_its_top_says_so():
    """Released with its normal pitched past the vertical (60 deg up, 80 deg more), without
    aerodynamics its axis stays: it touches down upside down, at the parabola's time for its rim."""
    launch = rw.Launch(speed=8.0, angle_deg=60.0, spin_hz=10.0, height=1.5, aoa_deg=80.0)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        flight = rw.simulate(rw.Disc.ultrastar(), launch, aero="none")
    assert flight.termination == "landed_upside_down" and not flight.landed
    normal = launch.axis(disc=True)
    assert normal[2] < 0
    drop = 1.5 + disc_rim_drop(normal)
    vz = 8.0 * math.sin(math.radians(60.0))
    t = (vz + math.sqrt(vz**2 + 2 * 9.81 * drop)) / 9.81
    assert flight.t[-1] == pytest.approx(t, abs=1e-9)


def disc_rim_drop(normal) -> float:
    """How far the lowest rim point of the Ultrastar lies below its centre, m (negative: below)."""
    return -rw.Disc.ultrastar().radius * math.sqrt(1.0 - normal[2] ** 2)


@pytest.mark.parametrize("spin_hz", [0.5, 2.5])
def test_a_disc_without_enough_spin_ends_as_not_gyroscopic(spin_hz):
    """The axis would turn faster than a tenth of the spin (Ultrastar at 14 m/s: below about
    2.9 Hz): the gyroscopic model does not hold, and the flight says so instead of flying on."""
    launch = rw.Launch(speed=14.0, angle_deg=5.0, spin_hz=spin_hz, height=1.0, aoa_deg=5.0)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        flight = rw.simulate(rw.Disc.ultrastar(), launch)
    assert flight.termination == "not_gyroscopic"
    assert rw.simulate(rw.Disc.ultrastar(), launch.with_changes(spin_hz=10.0)).termination == "landed"


def test_a_disc_study_takes_the_launch_uncertainties_not_the_x_zylos():
    """The paper's COM, wall, shear and CFD uncertainties are the X-Zylo's: a disc's default
    corridor varies its launch, its mass and g (and a disc's COM, its centre, cannot move)."""
    from ringwing.analysis import corridor

    launch = rw.Launch(speed=14.0, angle_deg=5.0, spin_hz=10.0, height=1.0, aoa_deg=5.0)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        band = corridor(rw.Disc.ultrastar(), launch)
    assert sorted(band.uncertainties) == ["angle", "gravity", "height", "mass", "speed", "spin"]


def test_a_shotshaper_file_short_of_90_deg_needs_clamp(tmp_path):
    text = (DATA / "shotshaper_format.yaml").read_text()
    short = tmp_path / "short.yaml"
    # the same file without its +-90 deg rows
    short.write_text(
        "diameter: 0.211\nJ_xy: 3.755e-03\nJ_z: 7.465e-03\nalpha: [-60, 0, 60]\nCd: [1.58, 0.08, 1.58]\n"
        "Cl: [-0.866, 0.0, 0.866]\nCm: [-0.0866, 0.0, 0.0866]\n"
    )
    assert "alpha" in text  # the layout the short file follows
    with pytest.raises(InputError, match=r"^alpha_deg: the table covers -60 to 60 deg.*extrapolate='clamp'"):
        rw.Disc.from_shotshaper(short)
    clamped = rw.Disc.from_shotshaper(short, extrapolate="clamp")
    assert clamped.aero.coefficients(80.0)["cl"] == pytest.approx(0.866)
