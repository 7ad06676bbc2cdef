"""One validity range per quantity (issue 17, item 4): ``aero solve``, a Ring and the studies refuse alike.

``ringwing.parameters.RANGES`` holds the range of the ring's diameter, mean chord, trailing-edge
waves and wave height, camber and airspeed; every consumer must accept the bounds themselves and
refuse the next float beyond them (``numpy.nextafter``).  Tolerances: none, the bounds are the
registry's own numbers.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

import ringwing as rw
from ringwing.aero.geometry_family import GEOMETRY_PARAMETERS, solver_model
from ringwing.aero.solver import RingGeometry, default_panels, solve_ring
from ringwing.aero.solver.geometry import GEOMETRY_RANGES, PANELS_PER_WAVE
from ringwing.analysis.parameters import aero_parameters
from ringwing.cli import main
from ringwing.parameters import MACH_LIMIT, RANGES, SPEED_OF_SOUND

XZYLO = rw.Ring.preset("xzylo-painted")
L1 = rw.Launch(speed=15.94, angle_deg=11.77, spin_hz=18.5, height=1.4)
GEOMETRY = ("diameter", "chord", "te_amplitude", "camber")
#: A Ring field and its value for each quantity (the ring's amplitude is half the crest-to-trough height).
RING_FIELDS = {"diameter": "outer_diameter", "chord": "chord_mean", "te_waves": "trailing_edge_waves"}


def outside(name: str):
    """The floats just below and just above the range of ``name``."""
    r = RANGES[name]
    return float(np.nextafter(r.low, -math.inf)), float(np.nextafter(r.high, math.inf))


def geometry(**changes) -> RingGeometry:
    args = {"diameter": 0.097, "chord": 0.0545, "te_waves": 5, "te_amplitude": 0.004, "camber": 0.0}
    return RingGeometry(**{**args, **changes})


def ring(name: str, value) -> rw.Ring:
    """The painted X-Zylo with ``name`` set to ``value`` (the other fields kept consistent)."""
    if name == "chord":  # a straight-chord ring of that mean chord
        return XZYLO.with_changes(chord_mean=value, chord_min=value, chord_max=value,
                                  com_from_leading_edge=value / 2, trailing_edge_amplitude=0.0)  # fmt: skip
    if name == "te_amplitude":
        return XZYLO.with_changes(trailing_edge_amplitude=value / 2)
    return XZYLO.with_changes(**{RING_FIELDS[name]: value})


def test_every_consumer_reads_the_one_range():
    for name in ("diameter", "chord", "te_waves", "te_amplitude", "camber"):
        assert GEOMETRY_RANGES[name] is RANGES[name]
    family = aero_parameters(solver_model(XZYLO))
    for name in GEOMETRY:
        low, high, unit, _ = GEOMETRY_PARAMETERS[name]
        assert (low, high, unit) == (RANGES[name].low, RANGES[name].high, RANGES[name].unit)
        assert (family[name].low, family[name].high) == (RANGES[name].low, RANGES[name].high)
        assert family[name].closed_low and family[name].closed_high
    assert RANGES["speed"].high == MACH_LIMIT * SPEED_OF_SOUND
    # the explorer's ring fields, in mm
    from ringwing.app.fields import RING_FIELDS

    fields = {f.name: f for f in RING_FIELDS}
    for field, name, factor in (
        ("diameter", "diameter", 1e3),
        ("chord_mean", "chord", 1e3),
        ("waves", "te_waves", 1),
    ):
        f = fields[field]
        assert (f.low, f.high) == pytest.approx(
            (RANGES[name].low * factor, RANGES[name].high * factor), rel=1e-12
        )
        assert f.closed_low and f.closed_high


@pytest.mark.parametrize("name", ["diameter", "chord", "te_amplitude", "camber"])
def test_the_solver_refuses_exactly_at_the_bounds(name):
    r = RANGES[name]
    for value in (r.low, r.high):
        if name == "te_amplitude" and value == r.high:
            geometry(te_amplitude=value, chord=0.06)  # h < 2 l as well
        else:
            geometry(**{name: value})
    for value in outside(name):
        with pytest.raises(ValueError, match=rf"^{name}: .* is outside \[{r.low:g}, {r.high:g}\]"):
            geometry(**{name: value})


def test_the_solver_refuses_the_waves_exactly_at_the_bounds():
    assert geometry(te_waves=64).te_waves == 64 and geometry(te_waves=1).te_waves == 1
    for waves in (-1, 65):
        with pytest.raises(ValueError, match=r"^te_waves: .* is outside \[0, 64\]"):
            geometry(te_waves=waves)


@pytest.mark.parametrize("name", ["diameter", "chord", "te_amplitude", "te_waves"])
def test_a_ring_refuses_exactly_at_the_bounds(name):
    r = RANGES[name]
    for value in (r.low, r.high):
        made = ring(name, int(value) if name == "te_waves" else value)
        assert made.outer_diameter > 0
    beyond = outside(name)
    if name == "te_waves":
        beyond = (-1, 65)
    if name == "te_amplitude":  # the ring holds half the height: the smallest negative half is -5e-324
        beyond = (-2 * 5e-324, beyond[1])
    for value in beyond:
        with pytest.raises(ValueError, match=rf"{RING_FIELDS.get(name, 'trailing_edge_amplitude')}: "):
            ring(name, value)


@pytest.mark.parametrize("name", GEOMETRY)
def test_the_studies_refuse_exactly_at_the_bounds(name):
    family = aero_parameters(solver_model(XZYLO))
    r = RANGES[name]
    family[name].check(np.array([r.low, r.high]))
    for value in outside(name):
        with pytest.raises(ValueError, match=rf"^{name}: "):
            family[name].check(np.array([value]))
    # the study itself, before any solve
    with pytest.raises(ValueError, match=rf"{name}: "):
        rw.analysis.simulate_many(XZYLO, L1, "solver", values={name: [outside(name)[1]]})


def test_the_airspeed_is_refused_exactly_at_mach_0_3_by_solver_and_flight():
    high = RANGES["speed"].high
    assert solve_ring(0.097, 0.0545, speed=high, panels=(16, 2)).speed == high
    beyond = outside("speed")[1]
    with pytest.raises(ValueError, match=r"^speed: .* is outside \(0, 102.97\] m/s"):
        solve_ring(0.097, 0.0545, speed=beyond, panels=(16, 2))
    # a flight: the launch speed passes at the bound (the spinning surface, faster still, is what
    # refuses it there) and is refused beyond (1e-9 beyond: the velocity's components round the
    # launch speed by an ulp or two)
    with pytest.raises(ValueError, match=r"^spin_hz: .* moves the ring's surface"):
        rw.simulate(launch=L1.with_changes(speed=high))
    with pytest.raises(ValueError, match=r"^speed: .* is Mach 0.3"):
        rw.simulate(launch=L1.with_changes(speed=high * (1 + 1e-9)))


SOLVE = ["aero", "solve", "--diameter", "0.097", "--chord", "0.05"]
SWEEP = ["sweep", "--aero", "solver", "--param"]


@pytest.mark.parametrize(
    ("argv", "words"),
    [
        (["aero", "solve", "--diameter", "1e-9", "--chord", "0.05"], "--diameter: 1e-09 m is outside [0.02,"),
        (["aero", "solve", "--diameter", "1.0000001", "--chord", "0.05"], "--diameter: 1.0000001 m is"),
        (["aero", "solve", "--diameter", "0.097", "--chord", "0.31"], "--chord: 0.31 m is outside [0.005,"),
        ([*SOLVE, "--camber", "0.11"], "--camber: 0.11 is outside [-0.1, 0.1]"),
        ([*SOLVE, "--te-waves", "2", "--te-amplitude", "0.11"], "--te-amplitude: 0.11 m is outside [0, 0.1]"),
        ([*SWEEP, "diameter", "--from", "0.9", "--to", "1.1", "--step", "0.1"],
         "diameter: 1.1 m is outside the allowed range [0.02, 1] m"),
        ([*SWEEP, "chord", "--from", "0.001", "--to", "0.01", "--step", "0.001"],
         "chord: 0.001 m is outside the allowed range [0.005, 0.3] m"),
    ],
)  # fmt: skip
def test_the_commands_refuse_in_one_line(argv, words, capsys):
    assert main(argv) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and words in err[0], err


def test_waves_against_panels_are_the_same_rule_for_aero_solve_and_the_studies(capsys):
    # a study's ring has no --panels: its default mesh gives every wave its panels
    assert default_panels(0.56, 30) == (PANELS_PER_WAVE * 30, 8)
    assert default_panels(0.56, 5) == (80, 8)  # up to 20 waves the converged default is unchanged
    many = XZYLO.with_changes(trailing_edge_waves=30, trailing_edge_amplitude=0.005)
    table = solver_model(many)
    assert table.metadata["panels"] == "120 8"
    # aero solve holds a given mesh to the same rule
    assert main(["aero", "solve", "--diameter", "0.097", "--chord", "0.0545", "--te-waves", "30",
                 "--te-amplitude", "0.01", "--panels", "119,8"]) == 2  # fmt: skip
    assert "give at least 120 (4 per wave)" in capsys.readouterr().err


values = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True),
    st.sampled_from([v for name in ("diameter", "chord") for v in (RANGES[name].low, RANGES[name].high,
                                                                    *outside(name))]),
)  # fmt: skip


@given(st.sampled_from(["diameter", "chord"]), values)
def test_solver_ring_and_study_accept_the_same_values(name, value):
    inside = RANGES[name].contains(value)

    def accepted(make) -> bool:
        try:
            make()
        except ValueError:
            return False
        return True

    family = aero_parameters(solver_model(XZYLO))
    straight = {"te_waves": 0, "te_amplitude": 0.0}
    assert accepted(lambda: geometry(**straight, **{name: value})) == inside
    assert accepted(lambda: ring(name, value)) == inside
    assert accepted(lambda: family[name].check(np.array([value]))) == inside
