"""Along-flight validity for studies (issue 19, item 4: "validity must be checked along the flight").

A batch keeps no steps, so the compiled loop (:func:`ringwing.core.launch_check.departures`)
times each flight's first departure from the model's data as it flies; the batch then warns one
line per quantity.  The times must be the single flight's (:attr:`ringwing.Flight.left_data`,
whose checks word the messages), to the stored step.
"""

from __future__ import annotations

import warnings

import numpy as np
import pytest

import ringwing as rw
from ringwing.analysis import simulate_many
from ringwing.validity import FlightValidityWarning

LAUNCH = rw.Launch(speed=6.0, angle_deg=30.0, spin_hz=20.0)
SPEEDS = [6.0, 8.0, 15.0, 18.0]
SINGLE_QUANTITY = {"reynolds_number": ("reynolds_number_below", "reynolds_number_above"), "aoa_deg": ("aoa",),
                   "precession_ratio": ("precession_ratio",)}  # fmt: skip


def single_departures(launch, **options):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        flight = rw.simulate("xzylo-painted", launch, **options)
    return {entry["quantity"]: entry["spans"][0][0] for entry in flight.left_data}


def test_a_batch_times_each_departure_as_the_single_flight_does():
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", FlightValidityWarning)
        batch = simulate_many("xzylo-painted", LAUNCH, values={"speed": SPEEDS})
    for i, speed in enumerate(SPEEDS):
        single = single_departures(LAUNCH.with_changes(speed=speed))
        batch_times = {q: t[i] for q, t in batch.left_data.items() if np.isfinite(t[i])}
        expected = {}
        for quantity, start in single.items():
            names = SINGLE_QUANTITY[quantity]
            got = [name for name in names if name in batch_times]
            assert got, (speed, quantity, batch_times)
            expected[got[0]] = start
        assert set(batch_times) == set(expected), (speed, batch_times, single)
        for name, start in expected.items():
            assert batch_times[name] == pytest.approx(start, abs=1e-12)  # the same stored step


def test_the_batch_warns_one_line_per_quantity_with_its_first_flight():
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        simulate_many("xzylo-painted", LAUNCH, values={"speed": [6.0, 15.0, 6.5]})
    lines = [str(w.message) for w in caught if issubclass(w.category, FlightValidityWarning)]
    reynolds = [line for line in lines if "Reynolds number is below" in line]
    assert len(reynolds) == 1 and "\n" not in reynolds[0]
    assert reynolds[0].startswith("speed: 3 of 3 flights:") and "flight 0 (speed=6.0)" in reynolds[0]


def test_quiet_flights_the_parabola_and_refused_flights_are_not_followed():
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        quiet = simulate_many("xzylo-painted", rw.Launch(speed=15.94, angle_deg=11.77, spin_hz=18.5),
                              values={"spin": [18.5, 20.0]})  # fmt: skip
        parabola = simulate_many("xzylo-painted", LAUNCH, aero="none", values={"speed": [6.0]})
    assert quiet.left_data == {} and parabola.left_data == {}
    assert not [w for w in caught if issubclass(w.category, FlightValidityWarning)]
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", FlightValidityWarning)
        mixed = simulate_many("xzylo-painted", LAUNCH, values={"speed": [6.0, -1.0]}, invalid="nan")
    assert np.isfinite(mixed.left_data["reynolds_number_below"][0])
    assert np.isnan(mixed.left_data["reynolds_number_below"][1])


def test_the_rigid_body_is_not_followed_for_its_spin():
    """The precession limit of the along-flight checks is the gyroscopic model's alone."""
    from ringwing.core import launch_check as lc
    from ringwing.scenario import Scenario
    from ringwing.validity import flight_limits

    scenario = Scenario.resolve("xzylo-painted", LAUNCH)
    gyro = flight_limits(scenario.aero, scenario.kernel)
    rigid = flight_limits(scenario.aero, scenario.kernel, gyroscopic=False)
    assert gyro[lc.FLIGHT_GYROSCOPIC_RATIO] == 0.1 and rigid[lc.FLIGHT_GYROSCOPIC_RATIO] == np.inf
    others = [i for i in range(lc.N_FLIGHT_LIMITS) if i != lc.FLIGHT_GYROSCOPIC_RATIO]
    assert np.array_equal(gyro[others], rigid[others])
    assert flight_limits(None, scenario.kernel).size == 0
