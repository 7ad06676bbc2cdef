"""The parameter registry (ringwing.parameters) is the one place every layer reads a parameter from.

Each test checks that a consumer's table *is* the registry's (not a copy that could drift), or
that the registry's ranges are the ones a flight is refused or warned at.  Tolerances: none; the
values are the registry's own numbers.
"""

from __future__ import annotations

import math
import warnings

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

import ringwing as rw
from ringwing.core import layout as lay
from ringwing.parameters import (
    LAUNCH_FIELDS,
    PAPER_UNCERTAINTY,
    PARAMETERS,
    SCALE_NAMES,
    nominal_values,
    parameter,
)

LAUNCH1 = rw.Launch(speed=15.94, angle_deg=11.77, spin_hz=18.5, height=1.4)


def test_every_parameter_has_exactly_one_home():
    for p in PARAMETERS.values():
        homes = [h for h in (p.launch_field, p.body_field, p.env_field, p.ring_field) if h]
        homes += ["slot"] if p.slot is not None else []
        assert len(homes) == 1, f"{p.name}: {homes}"


def test_scale_slots_are_the_core_layout():
    assert SCALE_NAMES == ("cl", "cd", "cop", "shear")
    slots = [PARAMETERS[n].slot for n in SCALE_NAMES]
    assert slots == [lay.CL_SCALE, lay.CD_SCALE, lay.COP_SCALE, lay.SHEAR_SCALE]


def test_the_analysis_names_are_the_registry():
    from ringwing.analysis import parameters as analysis

    assert analysis.PARAMETERS is PARAMETERS
    assert analysis.PAPER_UNCERTAINTY is PAPER_UNCERTAINTY
    assert analysis.parameter is parameter


def test_fit_and_optimum_defaults_come_from_the_registry():
    from ringwing.analysis.optimum import DEFAULT_BOUNDS as SEARCH
    from ringwing.experiment.fit import DEFAULT_BOUNDS, TYPICAL

    for name, p in PARAMETERS.items():
        assert DEFAULT_BOUNDS.get(name) == p.fit_bounds
        assert TYPICAL.get(name) == p.fit_step
        assert SEARCH.get(name) == p.search
    # a fit of a scale factor stops where the flight would be refused
    for name in SCALE_NAMES:
        assert DEFAULT_BOUNDS[name] == PARAMETERS[name].refuse


def test_cli_flags_and_explorer_fields_come_from_the_registry():
    from ringwing.app.fields import LAUNCH_ATTRIBUTES
    from ringwing.app.fields import LAUNCH_FIELDS as FORM
    from ringwing.cli._messages import FIELD_FLAGS
    from ringwing.experiment.trajectory_fit import LAUNCH_FIELDS as FIT_FIELDS

    assert FIT_FIELDS is LAUNCH_FIELDS
    for name, attribute in LAUNCH_FIELDS.items():
        p = PARAMETERS[name]
        assert FIELD_FLAGS[attribute] == p.flag
        assert LAUNCH_ATTRIBUTES[p.field] == (attribute, name)
    for field in FORM:
        p = PARAMETERS[LAUNCH_ATTRIBUTES[field.name][1]]
        assert (field.low, field.closed_low, field.closed_high, field.unit) == (
            p.low,
            p.closed_low,
            p.closed_high,
            p.unit,
        )
        assert field.high == (None if math.isinf(p.high) else p.high)


def test_nominal_values_read_the_objects():
    ring = rw.Ring.preset("xzylo-painted")
    env = rw.Environment()
    values = nominal_values(ring, LAUNCH1, env)
    body = ring.body()
    assert values["speed"] == LAUNCH1.speed and values["angle"] == LAUNCH1.angle_deg
    assert values["mass"] == body.mass and values["com"] == body.com_from_nose
    assert values["thickness"] == ring.thickness and values["gravity"] == env.gravity
    assert all(values[n] == 1.0 for n in SCALE_NAMES)
    # a generic body has no wall thickness
    assert "thickness" not in nominal_values(body, LAUNCH1, env)


@pytest.mark.parametrize("name", SCALE_NAMES)
def test_validity_refuses_and_warns_at_the_registry_ranges(name):
    (low, high), (warn_low, warn_high) = PARAMETERS[name].refuse, PARAMETERS[name].warn
    for scale in (low, high):  # the closed range's ends fly (with a warning outside warn)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            rw.simulate(launch=LAUNCH1, scales={name: scale})
    for scale in (np.nextafter(low, 0.0), np.nextafter(high, math.inf)):
        with pytest.raises(ValueError, match=rf"scales\['{name}'\]: .* \[{low:g}, {high:g}\]"):
            rw.simulate(launch=LAUNCH1, scales={name: float(scale)})
    with pytest.warns(rw.validity.ValidityWarning, match=rf"scales\['{name}'\]"):
        rw.simulate(launch=LAUNCH1, scales={name: float(np.nextafter(warn_high, math.inf))})
    assert warn_low > low


@given(st.sampled_from(sorted(PARAMETERS)), st.floats(allow_nan=True, allow_infinity=True))
def test_check_accepts_exactly_the_domain(name, value):
    p = PARAMETERS[name]
    inside = (
        math.isfinite(value)
        and (value >= p.low if p.closed_low else value > p.low)
        and (value <= p.high if p.closed_high else value < p.high)
    )
    if inside:
        assert p.check(value) == value
    else:
        with pytest.raises(ValueError, match=rf"^{name}: .* is outside the allowed range"):
            p.check(value)


def test_every_scale_factor_has_the_same_validity_ranges():
    # the compiled validity pre-check (core.launch_check) takes one pair of ranges for all four
    assert len({(PARAMETERS[n].refuse, PARAMETERS[n].warn) for n in SCALE_NAMES}) == 1
