"""The Scenario: resolved once, flown as the keyword signature flies, no file looked up per flight.

Also the compiled validity pre-check (ringwing.core.launch_check): whenever it says a launch is
clear of every limit, the full numpy checks of ringwing.validity neither refuse nor warn (a
hypothesis property over launches far outside the model, fixed and adaptive methods, scales).
"""

from __future__ import annotations

import warnings

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import ringwing as rw
from ringwing import validity
from ringwing.scenario import Scenario

LAUNCH1 = rw.Launch(speed=15.94, angle_deg=11.77, spin_hz=18.5, height=1.4)


def test_a_scenario_flies_as_the_keywords_do():
    scenario = Scenario.resolve("xzylo-painted", LAUNCH1, "transition-sst", method="rk4", dt=2e-3)
    a = rw.simulate(scenario)
    b = rw.simulate("xzylo-painted", LAUNCH1, "transition-sst", method="rk4", dt=2e-3)
    assert np.array_equal(a.states, b.states) and np.array_equal(a.t, b.t)
    assert a.settings == b.settings and a.aero is b.aero


def test_a_scenario_refuses_keywords_it_already_carries():
    scenario = Scenario.resolve(launch=LAUNCH1)
    with pytest.raises(ValueError, match=r"^method: a Scenario carries its own method"):
        rw.simulate(scenario, method="euler")
    with pytest.raises(ValueError, match=r"^launch: a Scenario carries its own launch.*with_launch"):
        rw.simulate(scenario, LAUNCH1)


def test_with_launch_keeps_everything_else_resolved():
    scenario = Scenario.resolve(launch=LAUNCH1)
    other = scenario.with_launch(LAUNCH1.with_changes(speed=14.0))
    assert other.aero is scenario.aero and other.body is scenario.body
    flight = rw.simulate(other)
    assert flight.launch.speed == 14.0
    assert np.array_equal(flight.states, rw.simulate(launch=LAUNCH1.with_changes(speed=14.0)).states)
    with pytest.raises(ValueError, match=r"^launch: "):
        scenario.with_launch("fast")


def test_a_model_name_is_resolved_once(monkeypatch):
    from ringwing.aero import registry

    rw.simulate(launch=LAUNCH1, aero="k-omega-sst")

    def no_lookups(*args, **kwargs):
        raise AssertionError("a table was looked up again")

    monkeypatch.setattr(registry, "load_table", no_lookups)
    monkeypatch.setattr(registry, "get_model", no_lookups)
    for _ in range(3):
        assert rw.simulate(launch=LAUNCH1, aero="k-omega-sst").landed


def test_the_warnings_of_a_resolution_come_with_every_flight():
    # a wider ring (another aspect ratio, the same chord and Reynolds number): the table is only a
    # guess for it (GeometryWarning)
    long_ring = rw.Ring.preset("xzylo").with_changes(outer_diameter=0.15)
    for _ in range(2):
        with pytest.warns(rw.flight.GeometryWarning, match="aspect ratio"):
            rw.simulate(long_ring, LAUNCH1, aero="k-omega-sst")


def test_validity_warnings_come_with_every_flight_of_a_scenario():
    slow = Scenario.resolve(launch=LAUNCH1.with_changes(speed=4.0))
    for _ in range(2):
        with pytest.warns(validity.ValidityWarning, match="Reynolds number"):
            rw.simulate(slow)
    fast = Scenario.resolve(launch=LAUNCH1.with_changes(speed=120.0))
    for _ in range(2):
        with pytest.raises(ValueError, match=r"^speed: .* Mach"):
            rw.simulate(fast)


@settings(max_examples=150, deadline=None)
@given(
    speed=st.floats(0.5, 130.0),
    spin_hz=st.floats(0.5, 1500.0),
    aoa_deg=st.floats(-60.0, 60.0),
    scale=st.floats(0.05, 12.0),
    method=st.sampled_from(["rk45", "euler", "rk4", "ab3"]),
    dt=st.floats(1e-4, 0.3),
    aero=st.sampled_from(["k-omega-sst", "weissinger", "none"]),
)
def test_a_quiet_precheck_means_no_check_fires(speed, spin_hz, aoa_deg, scale, method, dt, aero):
    launch = rw.Launch(speed=speed, angle_deg=10.0, spin_hz=spin_hz, aoa_deg=aoa_deg)
    kwargs = {"dt": dt} if method != "rk45" else {}
    try:
        scenario = Scenario.resolve("xzylo", launch, aero, method=method, scales={"cop": scale}, **kwargs)
    except ValueError:
        return  # refused before any check (a dt longer than t_max, ...)
    args = (scenario.y0, scenario.params, scenario.kernel, scenario.aero, scenario.settings)
    quiet = validity._quiet(*args, scenario.body.length)
    if quiet:
        with warnings.catch_warnings():
            warnings.simplefilter("error")  # a warning would fail the test
            with np.errstate(over="ignore", invalid="ignore", divide="ignore"):
                validity._check(*args, scenario.body.length, None, None, 2)


def test_the_precheck_is_quiet_for_launch_1():
    scenario = Scenario.resolve(launch=LAUNCH1)
    args = (scenario.y0, scenario.params, scenario.kernel, scenario.aero, scenario.settings)
    assert validity._quiet(*args, scenario.body.length)


# --- studies take a Scenario -------------------------------------------------------------------


def test_every_study_takes_a_scenario_and_flies_as_the_keywords_do():
    from ringwing.analysis import corridor, monte_carlo, simulate_many, sweep

    scenario = Scenario.resolve("xzylo-painted", LAUNCH1, "transition-sst", method="rk4", dt=2e-3)
    keywords = ("xzylo-painted", LAUNCH1, "transition-sst", None, "rk4")
    a = simulate_many(scenario, values={"angle": [8.0, 12.0]})
    b = simulate_many(*keywords, values={"angle": [8.0, 12.0]}, dt=2e-3)
    assert np.array_equal(a.summaries, b.summaries)
    c1, c2 = corridor(scenario), corridor(*keywords, dt=2e-3)
    assert c1.summary == c2.summary
    m1, m2 = monte_carlo(scenario, n=20, seed=3), monte_carlo(*keywords, n=20, seed=3, dt=2e-3)
    assert m1.samples.equals(m2.samples)
    s1 = sweep(scenario, param="angle", values=[6.0, 9.0], band="none")
    s2 = sweep(*keywords, param="angle", values=[6.0, 9.0], band="none", dt=2e-3)
    assert s1.table.equals(s2.table)


def test_a_study_refuses_what_its_scenario_already_carries():
    from ringwing.analysis import corridor, simulate_many

    scenario = Scenario.resolve(launch=LAUNCH1)
    with pytest.raises(ValueError, match=r"^aero: a Scenario carries its own aero"):
        corridor(scenario, aero="weissinger")
    with pytest.raises(ValueError, match=r"^rtol: a Scenario carries its own rtol"):
        simulate_many(scenario, values={"angle": [10.0]}, rtol=1e-8)
    scaled = Scenario.resolve(launch=LAUNCH1, scales={"cl": 1.05})
    with pytest.raises(ValueError, match=r"^scales: .* vary them as values"):
        corridor(scaled)
