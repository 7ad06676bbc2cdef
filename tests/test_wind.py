"""The wind (issue 18, item 1): profiles, gusts, the airspeed everywhere, closed forms.

Closed forms:
* still air is the code path of the paper's flights (tests/test_regression.py holds them bit for
  bit); no aerodynamics in a uniform wind changes nothing, bit for bit;
* Galilean invariance: in a uniform wind W, a launch with ground velocity v0 flies, in the air's
  frame, as the still-air launch with v0 - W and the same axis and spin: positions differ by
  W t.  With a fixed step both integrations take the same steps, so they agree to round-off
  (bound 1e-9 m);
* the logarithmic and power profiles equal their formulas (Stull 1988, eq. 9.7.5c, sec. 9.7.5);
* the gust field's variance and its correlation exp(-s / L) along a line (Kraichnan 1970), over
  many seeds, within 4 standard errors of the Monte Carlo estimate.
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
from ringwing.core import layout as lay
from ringwing.core.wind import wind_velocity
from ringwing.errors import InputError

LAUNCH = rw.Launch(speed=15.94, angle_deg=11.77, spin_hz=18.5, height=1.4)


def fly(launch=LAUNCH, wind=None, **kw):
    env = rw.Environment() if wind is None else rw.Environment(wind=wind)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return rw.simulate("xzylo-painted", launch, env=env, **kw)


def test_still_air_is_the_default_bit_for_bit():
    plain, still = fly(), fly(wind=rw.Wind())
    assert np.array_equal(plain.states, still.states) and np.array_equal(plain.t, still.t)


def test_no_aerodynamics_in_a_uniform_wind_changes_nothing():
    plain = fly(aero="none")
    windy = fly(aero="none", wind=rw.Wind.uniform(7.0, direction_deg=123.0, vertical=1.5))
    assert np.array_equal(plain.states, windy.states) and np.array_equal(plain.t, windy.t)


@pytest.mark.parametrize("aero", ["k-omega-sst", "transition-sst"])
@pytest.mark.parametrize(("speed", "direction_deg"), [(3.0, 180.0), (4.0, 0.0)])
def test_uniform_wind_is_a_galilean_shift(aero, speed, direction_deg):
    """The same flight in the air's frame: ground positions = still-air positions + W t (1e-9 m).

    The issue asks this of a drag-only body; every force and torque of the model depends on the
    velocity against the air alone, so the whole model (lift, drag, COP torque, spin decay) must
    pass it, which is the stronger check.
    """
    wind = rw.Wind.uniform(speed, direction_deg)
    w = wind.velocity
    u0 = LAUNCH.velocity() - w  # the launch's velocity against the air
    angle_deg = math.degrees(math.atan2(u0[2], math.hypot(u0[0], u0[1])))
    still_launch = rw.Launch(
        speed=float(np.linalg.norm(u0)),
        angle_deg=angle_deg,
        heading_deg=math.degrees(math.atan2(u0[1], u0[0])),
        # the same axis: its elevation above the new velocity, in the vertical plane of that velocity
        aoa_deg=math.degrees(math.asin(LAUNCH.axis()[2])) - angle_deg,
        spin_hz=LAUNCH.spin_hz,
        height=LAUNCH.height,
    )
    # along the launch line the axis stays in the new velocity's vertical plane (a crosswind
    # turns the velocity out of it: the core test below flies those from states)
    assert np.allclose(still_launch.axis(), LAUNCH.axis(), atol=1e-12, rtol=0)
    a = fly(still_launch, method="rk4", dt=1e-3, aero=aero)
    b = fly(LAUNCH, wind=wind, method="rk4", dt=1e-3, aero=aero)
    assert_galilean(a.t, a.states, b.t, b.states, w)


def assert_galilean(ta, ya, tb, yb, w):
    n = min(len(ta), len(tb)) - 1  # the stored steps before the landing step
    assert n > 100 and np.array_equal(ta[:n], tb[:n])
    assert np.max(np.abs(yb[:n, :3] - (ya[:n, :3] + np.outer(ta[:n], w)))) < 1e-9
    assert np.max(np.abs(yb[:n, 3:6] - (ya[:n, 3:6] + w))) < 1e-9
    assert np.max(np.abs(yb[:n, 6:] - ya[:n, 6:])) < 1e-12 * np.abs(ya[0, 6:]).max()
    # the landing: the same instant, the position shifted by W t
    assert tb[-1] == pytest.approx(ta[-1], abs=1e-9)
    assert np.max(np.abs(yb[-1, :3] - (ya[-1, :3] + ta[-1] * w))) < 1e-9


@pytest.mark.parametrize(("speed", "direction_deg"), [(2.5, -90.0), (3.0, 30.0), (5.0, 135.0)])
def test_any_uniform_wind_is_a_galilean_shift_in_the_core(speed, direction_deg):
    """The core flown from states: the wind state (v0, L0) against the still state (v0 - W, L0)."""
    from ringwing.core.integrators import integrate
    from ringwing.scenario import Scenario

    # horizontal: a vertical wind moves the ground (where the flight ends) in the air's frame
    wind = rw.Wind.uniform(speed, direction_deg)
    w = wind.velocity
    windy = Scenario.resolve("xzylo-painted", LAUNCH, env=rw.Environment(wind=wind), method="rk4", dt=1e-3)
    still = Scenario.resolve("xzylo-painted", LAUNCH, method="rk4", dt=1e-3)
    y0_still = still.y0.copy()
    y0_still[lay.VX : lay.VZ + 1] -= w
    s = still.settings
    settings_ = (s["dt"], 1e-6, 0.05, s["t_max"], s["max_steps"])
    a = integrate(lay.RK4, y0_still, still.params, still.kernel, *settings_)
    b = integrate(lay.RK4, windy.y0, windy.params, windy.kernel, *settings_)
    assert a[3] == b[3] == lay.LANDED
    assert_galilean(a[0], a[1], b[0], b[1], w)


def test_log_and_power_profiles_equal_their_formulas():
    log = rw.Wind.log_profile(speed=3.0, reference_height=10.0, roughness_length=0.03, direction_deg=90.0)
    power = rw.Wind.power_law(speed=5.0, reference_height=10.0, exponent=0.2, direction_deg=0.0)
    z = np.array([0.001, 0.03, 0.05, 0.5, 1.4, 10.0, 30.0])
    expected_log = np.where(z > 0.03, 3.0 * np.log(z / 0.03) / np.log(10.0 / 0.03), 0.0)
    assert np.allclose(log.at(z)[:, 1], expected_log, rtol=1e-14, atol=1e-15)
    assert np.allclose(log.at(z)[:, 0], 0.0, atol=1e-15)  # blowing towards +y
    assert np.allclose(power.at(z)[:, 0], 5.0 * (z / 10.0) ** 0.2, rtol=1e-14)
    assert rw.Wind.uniform(2.0, 45.0).at(z)[:, 0] == pytest.approx(np.full(z.size, 2.0 / math.sqrt(2)))


@given(
    speed=st.floats(0.0, 60.0),
    height=st.floats(0.5, 100.0),
    roughness=st.floats(1e-4, 0.4),
    exponent=st.floats(0.0, 1.0),
)
@settings(max_examples=60, deadline=None)
def test_every_profile_gives_its_speed_at_the_reference_height(speed, height, roughness, exponent):
    for wind in (
        rw.Wind.log_profile(speed, height, roughness),
        rw.Wind.power_law(speed, height, exponent),
        rw.Wind.uniform(speed),
    ):
        assert np.hypot(*wind.at(height)[:2]) == pytest.approx(speed, rel=1e-12, abs=1e-12)
        # the profiles grow with height and never blow backwards
        lower = np.hypot(*wind.at(height / 2)[:2])
        assert 0.0 <= lower <= speed * (1 + 1e-12)


def test_a_headwind_lengthens_a_lifting_flight_and_a_crosswind_carries_it():
    still, head, tail = fly(), fly(wind=rw.Wind.uniform(3.0, 180.0)), fly(wind=rw.Wind.uniform(3.0, 0.0))
    right = fly(wind=rw.Wind.uniform(3.0, -90.0))
    for f in (head, tail, right):
        assert f.termination == "landed"
    # more airspeed, more lift: longer aloft into the wind, shorter with it
    assert head.summary()["time_aloft_s"] > still.summary()["time_aloft_s"] > tail.summary()["time_aloft_s"]
    # a wind towards -y for 4.3 s at 3 m/s carries the ring several metres to the right
    drift = right.summary()["drift_m"] - still.summary()["drift_m"]
    assert -3.0 * still.summary()["time_aloft_s"] < drift < -0.5 * 3.0 * still.summary()["time_aloft_s"]


def test_the_log_profile_is_gentler_than_its_reference_speed_near_the_ground():
    uniform = fly(wind=rw.Wind.uniform(3.0, 180.0))
    log = fly(wind=rw.Wind.log_profile(3.0, 10.0, 0.03, 180.0))  # about 2 m/s at the ring's heights
    still = fly()
    t_still, t_log, t_uniform = (f.summary()["time_aloft_s"] for f in (still, log, uniform))
    assert t_still < t_log < t_uniform


def test_gusts_are_seeded_reproducible_and_the_same_in_a_batch():
    wind = rw.Wind.uniform(3.0, 180.0).with_gusts(0.6, 20.0, seed=7)
    one, again = fly(wind=wind), fly(wind=wind)
    assert np.array_equal(one.states, again.states)
    other = fly(wind=rw.Wind.uniform(3.0, 180.0).with_gusts(0.6, 20.0, seed=8))
    assert one.summary()["distance_m"] != other.summary()["distance_m"]
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        batch = simulate_many(
            "xzylo-painted", LAUNCH, env=rw.Environment(wind=wind), values={"gust_seed": [7.0, 8.0, 7.0]}
        ).table()
    first, second = one.summary()["distance_m"], other.summary()["distance_m"]
    assert batch["distance_m"].tolist() == [first, second, first]


def test_batch_wind_parameters_fly_as_single_flights():
    values = {"wind_speed": [0.0, 3.0, 2.0], "wind_direction": [0.0, 180.0, -90.0]}
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        table = simulate_many("xzylo-painted", LAUNCH, values=values).table()
    for k in range(3):
        single = fly(wind=rw.Wind.uniform(values["wind_speed"][k], values["wind_direction"][k]))
        assert table["distance_m"][k] == single.summary()["distance_m"]
        assert table["drift_m"][k] == single.summary()["drift_m"]


def _gust_samples(sigma, length, seeds, points):
    """u_x of the field of each seed at each point."""
    gusts = rw.Gusts(sigma, length, vertical_intensity=sigma)
    row = np.zeros(lay.N_PARAMS)
    out = np.empty((len(seeds), len(points)))
    for i, seed in enumerate(seeds):
        p = np.concatenate([row, gusts.modes_array(seed=seed)])
        for j, point in enumerate(points):
            out[i, j] = wind_velocity.py_func(*point, p)[0]
    return out


def test_gust_variance_and_exponential_correlation():
    sigma, length = 0.8, 15.0
    separations = np.array([0.0, 5.0, 15.0, 40.0])
    direction = np.array([0.6, 0.0, 0.8])  # any direction: the field is isotropic
    origin = np.array([3.0, -2.0, 1.0])
    points = [origin + s * direction for s in separations]
    samples = _gust_samples(sigma, length, range(4000), points)
    products = samples[:, :1] * samples
    mean = products.mean(axis=0)
    error = products.std(axis=0) / math.sqrt(samples.shape[0])
    expected = sigma**2 * np.exp(-separations / length)
    # the modes shorter than 0.5 m are drawn again: a 2 % change of the spectrum at L = 15 m
    assert np.all(np.abs(mean - expected) < 4 * error + 0.02 * sigma**2), (mean, expected, error)
    assert abs(samples[:, 0].mean()) < 4 * sigma / math.sqrt(samples.shape[0])


@pytest.mark.parametrize(
    ("make", "field"),
    [
        (lambda: rw.Wind(speed=-1.0), "speed"),
        (lambda: rw.Wind(speed=float("nan")), "speed"),
        (lambda: rw.Wind(speed=200.0), "speed"),
        (lambda: rw.Wind(direction_deg=400.0), "direction_deg"),
        (lambda: rw.Wind(profile="cubic"), "profile"),
        (lambda: rw.Wind.log_profile(3.0, roughness_length=0.0), "roughness_length"),
        (lambda: rw.Wind.log_profile(3.0, reference_height=0.02, roughness_length=0.03), "reference_height"),
        (lambda: rw.Wind.power_law(3.0, exponent=1.5), "exponent"),
        (lambda: rw.Wind(vertical=float("inf")), "vertical"),
        (lambda: rw.Wind.uniform(3.0).with_gusts(-0.1, 10.0), "intensity"),
        (lambda: rw.Wind.uniform(3.0).with_gusts(0.5, 0.0), "length_scale"),
        (lambda: rw.Wind.uniform(3.0).with_gusts(0.5, 10.0, seed=-1), "seed"),
        (lambda: rw.Wind.uniform(3.0).with_gusts(0.5, 10.0, seed=1.5), "seed"),
        (lambda: rw.Environment(wind=3.0), "wind"),
    ],
)
def test_bad_wind_is_refused_by_name(make, field):
    with pytest.raises(ValueError, match=rf"^{field}: ") as info:
        make()
    assert isinstance(info.value, InputError) and info.value.field == field


@given(st.floats(allow_nan=True, allow_infinity=True))
@settings(max_examples=80, deadline=None)
def test_wind_speed_is_accepted_exactly_inside_its_range(speed):
    if math.isfinite(speed) and 0.0 <= speed <= rw.wind.MAX_WIND:
        assert rw.Wind(speed=speed).speed == speed
    else:
        with pytest.raises(ValueError, match=r"^speed: "):
            rw.Wind(speed=speed)


def test_varying_gusts_without_a_gust_field_is_an_error():
    with pytest.raises(ValueError, match=r"^gust_intensity: gusts need a gust field"):
        simulate_many("xzylo-painted", LAUNCH, values={"gust_intensity": [0.1, 0.2]})


def test_the_airspeed_is_what_the_validity_checks_see():
    """A launch at 95 m/s over the ground into a 20 m/s headwind meets the air at 115 m/s: above
    Mach 0.3 (103 m/s), refused; with the wind behind it, 75 m/s against the air, flown."""
    fast = rw.Launch(speed=95.0, angle_deg=5.0, spin_hz=60.0, height=1.4)
    with pytest.raises(ValueError, match=r"^speed: .* Mach"):
        fly(fast, wind=rw.Wind.uniform(20.0, 180.0))
    assert fly(fast, wind=rw.Wind.uniform(20.0, 0.0)).termination in ("landed", "aoa_out_of_model")


def test_a_monte_carlo_gives_each_flight_the_next_gust_seed():
    from ringwing.analysis import monte_carlo

    wind = rw.Wind.uniform(3.0, 180.0).with_gusts(0.6, 20.0, seed=40)
    env = rw.Environment(wind=wind)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        mc = monte_carlo("xzylo-painted", LAUNCH, env=env, n=6, seed=2, uncertainties={"speed": 0.2})
    table = mc.samples
    assert table["gust_seed"].tolist() == [40.0, 41.0, 42.0, 43.0, 44.0, 45.0]
    k = 3
    single = fly(
        LAUNCH.with_changes(speed=float(table["speed_m_s"][k])),
        wind=rw.Wind.uniform(3.0, 180.0).with_gusts(0.6, 20.0, seed=43),
    )
    assert table["distance_m"][k] == single.summary()["distance_m"]
