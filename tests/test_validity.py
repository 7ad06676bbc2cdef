"""Issue 7, 'Nonsense refused, silence broken': validity ranges, refusals, warnings, "unphysical".

Every range is ringwing.validity's (docs/validity.md); each test names the item of the issue it
keeps fixed.
"""

import math
import re
import time
import warnings

import numpy as np
import pytest

import ringwing as rw
from ringwing import analysis
from ringwing import validity as v
from ringwing.core import layout as lay
from ringwing.core.integrators import integrate

from .conftest import LAUNCH1


@pytest.fixture(scope="module")
def launch():
    return rw.Launch(**LAUNCH1)


def _messages(fly) -> list[str]:
    """The ValidityWarnings of ``fly()`` in order, as text (warnings stay errors for any other kind)."""
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", v.ValidityWarning)
        fly()
    return [str(w.message) for w in caught if issubclass(w.category, v.ValidityWarning)]


@pytest.fixture(scope="module")
def reference(launch):
    """Launch 1, rk45 at rtol 1e-10: the landing point to well below a millimetre."""
    return rw.simulate("xzylo-painted", launch, rtol=1e-10).summary()


def _miss(summary, reference):
    return math.hypot(
        summary["landing_x_m"] - reference["landing_x_m"], summary["landing_y_m"] - reference["landing_y_m"]
    )


def _core_flight(launch, method, dt):
    """Fly launch 1 with the compiled core directly, bypassing the API's refusals."""
    model = rw.flight.resolve_aero("k-omega-sst", rw.Ring.preset("xzylo-painted"))
    body = rw.Ring.preset("xzylo-painted").body()
    params = rw.flight.flight_parameters(body, launch, rw.Environment(), aero_on=True)
    y0 = launch.initial_state(body.com_from_nose, body.spin_inertia)
    return integrate(lay.METHODS[method], y0, params, model.kernel(), dt, 1e-6, 0.05, 120.0, 10**6)


# --- fixed steps: the stability bound ---------------------------------------------------------
def test_rk4_with_a_ten_second_step_is_refused(launch):
    """Issue 7: `simulate --method rk4 --dt 10` exited 0 with '1 steps, landed', 0.000 s aloft and a
    landing spin of 5.5e12 Hz.  Now the step is refused, naming dt, the bound and the rates."""
    with pytest.raises(ValueError, match=r"dt: 10.0 s is beyond the stability bound of 'rk4' .* 0.18\d s"):
        rw.simulate("xzylo-painted", launch, method="rk4", dt=10)
    with pytest.raises(ValueError, match=r"dt: 10.0 s is beyond the stability bound of 'rk4'"):
        analysis.simulate_many("xzylo-painted", launch, method="rk4", dt=10, values={"angle": [5.0, 11.77]})


@pytest.mark.parametrize("method", ["euler", "ab2", "ab3", "rk4"])
def test_the_stability_bound_separates_usable_from_useless_steps(method, launch, reference):
    """Issue 7 (stability bound): at the bound each method lands launch 1 within 1.5 m of the
    reference (Euler's first-order error is the largest); at three times the bound, which only the
    core accepts, every method misses by more than 2 m."""
    body = rw.Ring.preset("xzylo-painted").body()
    params = rw.flight.flight_parameters(body, launch, rw.Environment(), aero_on=True)
    y0 = launch.initial_state(body.com_from_nose, body.spin_inertia)
    kernel = rw.flight.resolve_aero("k-omega-sst", None).kernel()
    limit = float(v.fixed_step_limits(method, y0[None], params[None], kernel)[0])
    assert 0.02 < limit < 0.2  # s; launch 1's fastest rate is the lift relaxation, about 7.6 /s
    at_bound = rw.simulate("xzylo-painted", launch, method=method, dt=limit).summary()
    assert at_bound["termination"] == "landed"
    assert _miss(at_bound, reference) < 1.5
    _, y, _, status = _core_flight(launch, method, 3 * limit)
    landing = y[-1]
    miss = math.hypot(landing[0] - reference["landing_x_m"], landing[1] - reference["landing_y_m"])
    assert status != lay.LANDED or miss > 2.0, (lay.TERMINATION[status], miss)


def test_the_bound_follows_the_precession_of_a_slow_spin(launch):
    """The precession rate is the torque over |L| = I omega: ten times slower a spin, ten times
    faster a precession (to the spin corrections' 1 %), and shorter fixed steps."""
    body = rw.Ring.preset("xzylo-painted").body()
    kernel = rw.flight.resolve_aero("k-omega-sst", None).kernel()
    precession, limits = [], []
    for spin in (18.5, 1.85):
        slow = launch.with_changes(spin_hz=spin)
        params = rw.flight.flight_parameters(body, slow, rw.Environment(), aero_on=True)
        y0 = slow.initial_state(body.com_from_nose, body.spin_inertia)
        precession.append(float(v.launch_rates(y0[None], params[None], kernel)["precession"][0]))
        limits.append(float(v.fixed_step_limits("rk4", y0[None], params[None], kernel)[0]))
    assert precession[1] == pytest.approx(10 * precession[0], rel=0.01)
    assert limits[1] < 0.7 * limits[0]  # the lift relaxation (7.5 /s) still counts: hypot(7.5, 10.5)


# --- unphysical flights ----------------------------------------------------------------------
def test_a_step_that_gains_energy_ends_the_flight_as_unphysical(launch):
    """Issue 7: a flight whose result is unphysical gets its own termination, never 'landed'.  The
    core flown directly with rk4 and a 10 s step gains energy and spin in its first step."""
    t, _, _, status = _core_flight(launch, "rk4", 10.0)
    assert lay.TERMINATION[status] == "unphysical"
    assert t.size == 1  # nothing after the launch state is kept


def test_euler_without_aerodynamics_and_a_long_step_is_unphysical(launch):
    """Without aerodynamics there is no stability bound (gravity only), but Euler's step of 1 s
    adds g^2 dt^2 / 2 of energy per unit mass (34 % of launch 1's): 'unphysical', not 'landed'."""
    flight = rw.simulate("xzylo-painted", launch, aero="none", method="euler", dt=1.0)
    summary = flight.summary()
    assert summary["termination"] == "unphysical"
    assert summary["distance_m"] is None and summary["time_aloft_s"] is None
    table = analysis.simulate_many(
        "xzylo-painted", launch, aero="none", method="euler", dt=1.0, values={"angle": [11.77]}
    ).table()
    assert list(table["termination"]) == ["unphysical"] and np.isnan(table["distance_m"][0])


@pytest.mark.parametrize(("method", "dt"), [("rk45", None), ("rk4", 1e-3), ("euler", 1e-3), ("ab3", 0.01)])
def test_the_papers_launches_are_physical_and_silent(method, dt):
    """The conservation checks never call a flight of the paper unphysical, and its launches are
    inside every validity range: no ValidityWarning (warnings are errors in this suite)."""
    from ringwing.experiment import load_launches

    for measured in load_launches():
        flight = rw.simulate(measured.ring, measured.launch(), method=method, dt=dt)
        assert flight.termination == "landed", (measured.id, flight.termination)


# --- options that would be ignored -----------------------------------------------------------
@pytest.mark.parametrize(
    ("options", "message"),
    [
        ({"method": "rk45", "dt": 0.01}, r"dt: 0.01 s applies only to the fixed-step methods"),
        ({"method": "rk4", "rtol": 1e-8}, r"rtol: 1e-08 applies only to method 'rk45'; .* 'rk4' takes dt"),
        ({"method": "euler", "max_step": 0.01}, r"max_step: 0.01 applies only to method 'rk45'"),
    ],
)
def test_an_option_the_method_ignores_is_an_error(options, message, launch):
    """Issue 7: dt with rk45 and rtol with the fixed-step methods were ignored silently, in
    simulate and simulate_many (one check: _inputs.integration_settings)."""
    with pytest.raises(ValueError, match=message):
        rw.simulate("xzylo-painted", launch, **options)
    with pytest.raises(ValueError, match=message):
        analysis.simulate_many("xzylo-painted", launch, values={"angle": [10.0]}, **options)


# --- validity ranges -------------------------------------------------------------------------
def test_validity_warning_is_a_user_warning():
    """The CLI prints a ValidityWarning as one line; Python shows it as a UserWarning."""
    assert issubclass(v.ValidityWarning, UserWarning)


def test_a_spin_beyond_the_spin_corrections_warns_and_a_supersonic_rim_is_refused(launch):
    """Issue 7: `--spin 10000` landed silently.  Above 63 Hz (the spin corrections' end) a flight
    warns; at 10000 Hz the rim moves at 3 km/s (Mach 8.9): refused, incompressible model."""
    # the faster spin adds 9.5 % of drag (the held correction, 1 + 0.06 (63/50)^2): the flight also
    # slows below the paper's 6 m/s before it lands (issue 19: checked along the flight)
    messages = _messages(lambda: rw.simulate("xzylo-painted", launch.with_changes(spin_hz=100)))
    assert re.match(r"spin_hz: 100 Hz is above 63 Hz, where the spin corrections", messages[0])
    assert re.match(r"speed: the airspeed falls to 5.9\d m/s .* from 3.\d\d s to 3.\d\d s ", messages[1])
    assert len(messages) == 2
    with pytest.raises(ValueError, match=r"spin_hz: 10000 Hz moves the ring's surface .* \(Mach 8.88\)"):
        rw.simulate("xzylo-painted", launch.with_changes(spin_hz=10000))


def test_speeds_beyond_the_tables_warn_and_compressible_speeds_are_refused(launch):
    """Issue 7: `--speed 340` landed at 535 m (incompressible model, tables at Mach 0.05) and
    `--speed 1e6` ran 757,680 steps.  Above the paper's 6-18 m/s a flight warns (the Reynolds
    number); above Mach 0.3 it is refused, before any step (well under a second)."""
    with pytest.warns(v.ValidityWarning, match=r"speed: 30 m/s gives a Reynolds number of 1.08e\+05"):
        rw.simulate("xzylo-painted", launch.with_changes(speed=30))
    with pytest.raises(ValueError, match=r"speed: 340 m/s is Mach 0.991; the model is incompressible"):
        rw.simulate("xzylo-painted", launch.with_changes(speed=340))
    start = time.perf_counter()
    with pytest.raises(ValueError, match=r"speed: 1e\+06 m/s is Mach"):
        rw.simulate("xzylo-painted", launch.with_changes(speed=1e6))
    assert time.perf_counter() - start < 1.0


def test_scale_factors_have_a_documented_range(launch):
    """Issue 7: scales={'cl': 1e6} ran to max_steps.  A scale is an uncertainty of the model:
    refused outside [0.1, 10], warned outside [1/3, 3]; a COP scaled off the body warns."""
    with pytest.raises(ValueError, match=r"scales\['cl'\]: 1000000.0 is not allowed; .* \[0.1, 10\]"):
        rw.simulate("xzylo-painted", launch, scales={"cl": 1e6})
    # four times the drag also slows the flight far below 6 m/s (3.4 m/s), which is said too (issue 19)
    messages = _messages(lambda: rw.simulate("xzylo-painted", launch, scales={"cd": 4.0}))
    assert re.match(r"scales\['cd'\]: 4.0 is outside \[0.333, 3\]", messages[0])
    assert re.match(r"speed: the airspeed falls to 3.\d\d m/s .*\(touchdown\)", messages[1])
    with pytest.warns(v.ValidityWarning, match=r"scales\['cop'\]: 2.5 puts the centre of pressure .* off"):
        rw.simulate("xzylo-painted", launch, scales={"cop": 2.5})


def test_a_slow_spin_warns_that_the_gyroscopic_model_is_stretched(launch):
    """The axis is kept on L (no nutation): at 1 Hz launch 1 precesses faster than it spins."""
    with pytest.warns(v.ValidityWarning, match=r"spin_hz: 1 Hz is slow for the gyroscopic model"):
        rw.simulate("xzylo-painted", launch.with_changes(spin_hz=1.0))


def test_an_analytic_theory_warns_at_a_large_angle_of_attack(launch):
    """The analytic theories are small-angle results: a launch at 15 deg AoA warns, 5 deg does not."""
    with pytest.warns(v.ValidityWarning, match=r"aoa_deg: 15 deg is above 10 deg, where the small-angle"):
        rw.simulate("xzylo-painted", launch.with_changes(aoa_deg=15), aero="weissinger")
    rw.simulate("xzylo-painted", launch.with_changes(aoa_deg=5), aero="weissinger")


def test_a_study_counts_its_flights_outside_the_ranges_and_names_the_refused_one(launch):
    """simulate_many checks every flight: one warning with the count, a refusal names the flight
    and its values."""
    with pytest.warns(v.ValidityWarning, match=r"^1 of 3 flights, e.g. flight 2: spin_hz: 100 Hz"):
        analysis.simulate_many("xzylo-painted", launch, values={"spin": [18.5, 40.0, 100.0]})
    with pytest.raises(ValueError, match=r"^flight 1 of 2 \(speed=340.0\): speed: 340 m/s is Mach"):
        analysis.simulate_many("xzylo-painted", launch, values={"speed": [15.0, 340.0]})


def test_ranges_are_silent_for_a_monte_carlo_of_launch_1(launch):
    """The paper's uncertainties keep every draw of launch 1 inside the ranges (no warning)."""
    with warnings.catch_warnings():
        warnings.simplefilter("error", v.ValidityWarning)
        result = analysis.monte_carlo("xzylo-painted", launch, n=400, seed=3)
    assert result is not None


@pytest.mark.parametrize("speed", [6.0, 18.0])
def test_the_papers_own_speed_range_does_not_warn(speed):
    """Issue 19, 'Validity messages': a launch at the paper's 6 or 18 m/s ('between 6 m/s and 18 m/s')
    must not warn about its Reynolds number (the table's air is the paper's, rounded).

    Changed for issue 19's along-flight check: the 6 m/s launch at 10 deg slows to 5.65 m/s before it
    lands, below the paper's range, and that (not the launch) is now said; the 18 m/s one stays silent.
    """
    import ringwing as rw

    messages = _messages(lambda: rw.simulate(launch=rw.Launch(speed=speed, angle_deg=10.0, spin_hz=20.0)))
    assert not any("gives a Reynolds number" in m for m in messages)  # the launch check is silent
    if speed > 10:
        assert messages == []
    else:
        assert len(messages) == 1 and re.match(r"speed: the airspeed falls to 5.6\d m/s", messages[0])
    with pytest.warns(rw.validity.ValidityWarning, match="Reynolds number"):
        rw.simulate(
            launch=rw.Launch(speed=speed * (1.003 if speed > 10 else 0.997), angle_deg=10.0, spin_hz=20.0)
        )
