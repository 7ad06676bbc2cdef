"""Issue 19, item 4: validity checked along the flight, not only at launch (ringwing.validity).

The paper neglects the Reynolds-number dependence because 'the velocity magnitude of the ring lies
between 6 m/s and 18 m/s for the whole flight duration in most standard cases' (section
'Aerodynamic Forces'); a flight that slows below 6 m/s leaves that range, and the warning says when.
Tolerances are in the quantities' units (m/s, s, deg).
"""

import math
import re
import warnings

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import ringwing as rw
from ringwing import validity as v
from ringwing.core import layout as lay


def _fly(**launch):
    """A flight of the painted ring and its ValidityWarnings (as text, in order)."""
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", v.ValidityWarning)
        flight = rw.simulate("xzylo-painted", rw.Launch(**launch))
    return flight, [str(w.message) for w in caught if issubclass(w.category, v.ValidityWarning)]


def test_a_6_m_s_launch_that_slows_to_4_3_m_s_warns_with_its_time_span():
    # Issue 19's example: launched at 6 m/s (inside the paper's range), 30 deg up, the ring slows to
    # 4.32 m/s; the launch check is silent, the along-flight check says from when to when.
    flight, messages = _fly(speed=6.0, angle_deg=30.0, spin_hz=20.0)
    assert len(messages) == 1
    match = re.match(
        r"speed: the airspeed falls to (\S+) m/s \(Reynolds number \S+, below 2.155e\+04, where the "
        r"coefficients of 'k-omega-sst@2' hold: the paper's 6 to 18 m/s\) from (\S+) s to (\S+) s "
        r"\(touchdown\) \(docs/validity.md\)$",
        messages[0],
    )
    assert match, messages[0]
    low = float(match.group(1))
    speed = flight.diagnostics[:, lay.D_SPEED]
    assert low == pytest.approx(speed.min(), abs=0.005) and low == pytest.approx(4.3, abs=0.05)
    assert float(match.group(3)) == pytest.approx(flight.t[-1], abs=0.005)  # to the touchdown
    (record,) = flight.left_data
    assert record["quantity"] == "reynolds_number" and record["field"] == "speed"
    (start, end), *_ = record["spans"]
    assert 0.0 < start < 0.05 and end == flight.t[-1]
    nu = rw.Environment().dynamic_viscosity / rw.Environment().density
    assert record["extreme"] == pytest.approx(speed.min() * 0.0545 / nu, rel=1e-3)


def test_a_launch_at_18_m_s_that_stays_in_range_is_silent():
    # The paper's own upper limit, 10 deg up: the flight only slows (to about 9 m/s), inside 6-18 m/s.
    flight, messages = _fly(speed=18.0, angle_deg=10.0, spin_hz=40.0)
    assert messages == [] and flight.left_data == []
    assert flight.diagnostics[:, lay.D_SPEED].min() > 6.0


def test_a_launch_outside_the_range_warns_once():
    # One fact, one warning: a 5 m/s launch that stays below 6 m/s is the launch check's only.
    _, messages = _fly(speed=5.0, angle_deg=5.0, spin_hz=20.0)
    assert len(messages) == 1 and "5 m/s gives a Reynolds number" in messages[0]


def test_a_steep_slow_launch_leaves_the_tables_angles():
    # 6 m/s at 45 deg: near the apex the ring passes 90 deg AoA, where the table's data end and the
    # front-back mirror begins (an approximation for the X-Zylo).
    flight, messages = _fly(speed=6.0, angle_deg=45.0, spin_hz=20.0)
    aoa_messages = [m for m in messages if m.startswith("aoa_deg:")]
    assert len(aoa_messages) == 1
    top = math.degrees(flight.diagnostics[:, lay.D_AOA].max())
    assert f"reaches {top:.3g} deg, beyond 90 deg" in aoa_messages[0] and top > 90.0
    (record,) = [r for r in flight.left_data if r["quantity"] == "aoa_deg"]
    assert record["extreme"] == pytest.approx(top, abs=1e-9)


def test_a_spin_that_decays_too_far_warns_late_in_the_flight():
    # Launch 1 at 4.5 Hz: the launch check finds a precession of 0.15 of the spin rate; the spin then
    # decays to 3.5 Hz and, after 2 s, the along-flight ratio (the same formula at each step, with
    # the speed of that step) passes 0.1 again: a second, later fact.
    flight, messages = _fly(speed=15.94, angle_deg=11.77, spin_hz=4.5, height=1.4)
    rates = v.launch_rates(flight.states[:1], flight.params[None, :], flight.kernel)
    launch_ratio = rates["precession"][0] / rates["omega"][0]
    assert launch_ratio == pytest.approx(0.15, abs=0.01)  # the launch warning's 0.15
    spin_records = [r for r in flight.left_data if r["quantity"] == "precession_ratio"]
    assert len(spin_records) == 1 and spin_records[0]["extreme"] > v.GYROSCOPIC_RATIO
    assert spin_records[0]["spans"][0][0] > 2.0  # late: the spin has decayed to 3.5 Hz
    assert any(m.startswith("spin_hz: the spin decays to 3.5") for m in messages)


def test_the_measured_launches_stay_inside():
    # The paper's 8 launches slow to 6.00-6.73 m/s (tab:LaunchComparisonStats flown): no warning.
    from ringwing.experiment import load_launches

    for measured in load_launches():
        with warnings.catch_warnings():
            warnings.simplefilter("error", v.ValidityWarning)
            flight = rw.simulate(measured.ring, measured.launch())
        assert flight.left_data == []


@given(st.lists(st.booleans(), min_size=1, max_size=60))
def test_spans_cover_exactly_the_samples_outside(flags):
    t = np.arange(len(flags)) * 0.1
    bad = np.array(flags, dtype=bool)
    spans = v._spans(t, bad)
    inside = np.zeros_like(bad)
    for start, end in spans:
        assert start <= end
        inside |= (t >= start - 1e-12) & (t <= end + 1e-12)
    np.testing.assert_array_equal(inside, bad)
    runs = int(np.count_nonzero(np.diff(np.concatenate(([False], bad)).astype(int)) == 1))
    assert len(spans) == runs


@settings(max_examples=30, deadline=None)
@given(
    speed=st.floats(4.0, 20.0),
    angle=st.floats(-5.0, 50.0),
    spin=st.floats(3.0, 70.0),
)
def test_the_compiled_precheck_never_hides_a_warning(speed, angle, spin):
    # Whenever core.launch_check.quiet_flight says 'clear', the numpy checks find nothing either.
    from ringwing.core import launch_check as lc

    with warnings.catch_warnings():
        warnings.simplefilter("ignore", v.ValidityWarning)
        flight = rw.simulate("xzylo-painted", rw.Launch(speed=speed, angle_deg=angle, spin_hz=spin))
        k, limits = flight.kernel, v._flight_limits(flight.aero, flight.kernel)
        quiet = lc.quiet_flight(
            flight.diagnostics, flight.params, k.breaks, k.cl_coef, k.spin_poly, k.scalars, limits
        )
        found = v._along_flight(flight.t, flight.diagnostics, flight.params, k, flight.aero, True, 2)
    if quiet:
        assert found == []
    assert found == flight.left_data
