"""Validators: every bad input raises ValueError naming the field and the allowed range."""

import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

import ringwing as rw

bad_numbers = st.sampled_from([math.nan, math.inf, -math.inf])
GOOD_LAUNCH = dict(speed=15.94, angle_deg=11.77, spin_hz=18.5, height=1.4)


@given(field=st.sampled_from([*GOOD_LAUNCH, "aoa_deg", "heading_deg"]), value=bad_numbers)
def test_launch_rejects_non_finite(field, value):
    with pytest.raises(ValueError, match=field):
        rw.Launch(**{**GOOD_LAUNCH, field: value})


@given(value=st.floats(max_value=0.0, allow_nan=False, allow_infinity=False))
def test_launch_rejects_non_positive_speed_and_spin(value):
    with pytest.raises(ValueError, match=r"speed.*> 0"):
        rw.Launch(**{**GOOD_LAUNCH, "speed": value})
    with pytest.raises(ValueError, match=r"spin_hz.*> 0"):
        rw.Launch(**{**GOOD_LAUNCH, "spin_hz": value})


@given(angle=st.floats(allow_nan=False, allow_infinity=False).filter(lambda a: not -90 < a < 90))
def test_launch_angle_range(angle):
    with pytest.raises(ValueError, match=r"angle_deg.*\(-90 deg, 90 deg\)"):
        rw.Launch(**{**GOOD_LAUNCH, "angle_deg": angle})


@given(angle=st.floats(-89.99, 89.99))
def test_launch_angle_accepts_open_interval(angle):
    assert rw.Launch(**{**GOOD_LAUNCH, "angle_deg": angle}).angle == pytest.approx(math.radians(angle))


@given(height=st.floats(max_value=0.0, allow_nan=False, allow_infinity=False))
def test_release_below_ground(height):
    with pytest.raises(ValueError, match=r"height.*ground"):
        rw.Launch(**{**GOOD_LAUNCH, "height": height})


def test_spin_direction_choice():
    with pytest.raises(ValueError, match=r"spin_direction.*'cw', 'ccw'"):
        rw.Launch(**GOOD_LAUNCH, spin_direction="left")


RING_FIELDS = (
    "outer_diameter",
    "thickness",
    "chord_mean",
    "chord_min",
    "chord_max",
    "mass",
    "com_from_leading_edge",
)


@given(
    field=st.sampled_from(RING_FIELDS),
    value=st.one_of(bad_numbers, st.floats(max_value=0.0, allow_nan=False)),
)
def test_ring_rejects_bad_numbers(field, value):
    with pytest.raises(ValueError, match=field):
        rw.Ring.preset("xzylo").with_changes(**{field: value})


@given(
    com=st.one_of(
        st.floats(max_value=0.0, allow_nan=False, allow_infinity=False),
        st.floats(min_value=0.061, allow_nan=False, allow_infinity=False),
    )
)
def test_com_outside_the_chord(com):
    with pytest.raises(ValueError, match=r"com_from_leading_edge.*outside the chord"):
        rw.Ring.preset("xzylo").with_changes(com_from_leading_edge=com)


def test_ring_presets_and_derived_geometry():
    """Values of the 'Relevant Data' box and section 'Preparatory Measurements' (mm, g)."""
    plain, painted = rw.Ring.preset("xzylo"), rw.Ring.preset("xzylo-painted")
    assert plain.mass == pytest.approx(22.73e-3) and painted.mass == pytest.approx(23.97e-3)
    assert plain.com_from_leading_edge == pytest.approx(12.2e-3)
    assert painted.com_from_leading_edge == pytest.approx(13.0e-3)
    assert plain.inner_radius == pytest.approx(47.5e-3) and plain.outer_radius == pytest.approx(48.5e-3)
    assert plain.reference_area == pytest.approx(0.097 * 0.0545)
    assert plain.wetted_area == pytest.approx(2 * math.pi * 0.096 * 0.0545)
    assert plain.spin_inertia == pytest.approx(0.5 * 22.73e-3 * (0.0475**2 + 0.0485**2))
    assert plain.trailing_edge_waves == 5 and plain.trailing_edge_amplitude == pytest.approx(6.5e-3)
    with pytest.raises(ValueError, match=r"ring: 'frisbee'.*'xzylo'"):
        rw.Ring.preset("frisbee")


@given(field=st.sampled_from(["density", "dynamic_viscosity", "gravity"]), value=bad_numbers)
def test_environment_rejects_non_finite(field, value):
    with pytest.raises(ValueError, match=field):
        rw.Environment(**{field: value})


def test_environment_defaults_and_ideal_gas():
    """Paper, section 'Theoretical Approximations': 20 C gives rho = 1.204, mu = 1.825e-5, nu = 1.516e-5.

    Ideal gas + Sutherland at 20 C, 101325 Pa: rho = 1.2041 kg/m^3 (0.01 %), mu = 1.813e-5
    (0.6 % below the paper's value, which comes from another table)."""
    env = rw.Environment()
    assert env.kinematic_viscosity == pytest.approx(1.516e-5, rel=1e-3)
    air = rw.Environment.from_temperature_pressure(20.0, 101325.0)
    assert air.density == pytest.approx(1.204, rel=1e-3)
    assert air.dynamic_viscosity == pytest.approx(1.825e-5, rel=0.01)
    with pytest.raises(ValueError, match="temperature_c"):
        rw.Environment.from_temperature_pressure(-300.0)


def test_simulate_rejects_bad_options(launch1):
    with pytest.raises(ValueError, match=r"method: 'verlet'"):
        rw.simulate("xzylo", launch1, method="verlet")
    with pytest.raises(ValueError, match=r"dt: -0.1"):
        rw.simulate("xzylo", launch1, method="euler", dt=-0.1)
    with pytest.raises(ValueError, match=r"scales\['cl'\]"):
        rw.simulate("xzylo", launch1, scales={"cl": math.nan})
    with pytest.raises(ValueError, match="scales: unknown"):
        rw.simulate("xzylo", launch1, scales={"lift": 1.0})


@pytest.mark.parametrize(
    ("settings", "message"),
    [
        ({"method": "verlet"}, r"method: 'verlet' is not allowed; choose one of 'euler', 'ab2'"),
        ({"rtol": 2.0}, r"rtol: 2.0 is outside the allowed range \(1e-14, 1\)"),
        ({"dt": -0.1}, r"dt: -0.1"),
        ({"max_step": math.inf}, r"max_step: inf"),
        ({"t_max": 0.0}, r"t_max: 0.0"),
        ({"max_steps": 2.5}, r"max_steps: 2.5 is not allowed; it must be a whole number >= 1"),
        ({"method": "euler", "dt": 2.0, "t_max": 1.0}, r"dt: 2.0 s is longer than t_max 1.0 s"),
    ],
)
def test_single_flights_and_batches_refuse_the_same_settings(launch1, settings, message):
    """One check of the integration settings serves simulate() and simulate_many()."""
    from ringwing.analysis import simulate_many

    with pytest.raises(ValueError, match=message):
        rw.simulate("xzylo", launch1, **settings)
    with pytest.raises(ValueError, match=message):
        simulate_many("xzylo", launch1, values={"angle": [10.0]}, **settings)


def test_one_parameter_vector_for_single_flights_and_batches(launch1, painted):
    """simulate()'s parameter vector is the nominal row of the batch's, bit for bit."""
    from ringwing.analysis.parameters import batch_inputs
    from ringwing.flight import flight_parameters

    env = rw.Environment(density=1.1)
    single = flight_parameters(painted.body(), launch1, env, aero_on=True, scales={"cop": 0.9})
    _, rows, _, _ = batch_inputs(painted, launch1, env, {"cop": [0.9, 0.9]})
    assert rows.shape == (2, single.size)
    np.testing.assert_array_equal(rows[0], single)


@pytest.mark.parametrize("value", [True, "15", None, [15.0]])
def test_non_numbers_are_rejected(value):
    with pytest.raises(ValueError, match=r"speed: .* is not a number"):
        rw.Launch(**{**GOOD_LAUNCH, "speed": value})


def test_numpy_scalars_are_stored_as_floats():
    import numpy as np

    launch = rw.Launch(speed=np.float32(15.5), angle_deg=np.int64(12), spin_hz=18.5)
    assert type(launch.speed) is float and type(launch.angle_deg) is float


def test_values_in_messages_are_plain_numbers():
    """Issue 7, 'Messages': values printed as np.float64(-5.0); show() writes what a person typed."""
    from ringwing._validation import show

    assert show(np.float64(-5.0)) == "-5.0" and show(np.int64(3)) == "3" and show(np.float32(0.5)) == "0.5"
    assert show(np.array(2.5)) == "2.5" and show(True) == "True" and show("cl") == "'cl'"
    assert show(np.arange(3.0)) == "[0.0, 1.0, 2.0]"
    assert show(list(range(10))) == "[0, 1, 2, 3, 4, 5, ... (10 values)]"
    with pytest.raises(ValueError, match=r"^speed: -5.0 m/s is not allowed"):
        rw.Launch(**{**GOOD_LAUNCH, "speed": np.float64(-5.0)})
