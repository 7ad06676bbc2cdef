"""Property tests (hypothesis): physical invariants of every model and the input validators."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.interpolate import PPoly

from ringwing.aero import AeroTable, RibnerPivko, Tarr, Weissinger, get_model

geometry = st.tuples(st.floats(0.02, 1.0), st.floats(0.005, 1.0))  # diameter, chord (m)
angles = st.floats(0.0, math.pi / 2)
THEORIES = [RibnerPivko, Weissinger, Tarr]
TABLES = [get_model("k-omega-sst"), get_model("transition-sst")]


@given(geometry, st.sampled_from(THEORIES))
def test_no_lift_without_aoa_theories(geo, cls):
    # A ring is axisymmetric: no lift at zero AoA (eq:liftRibnerPIVKO, eq:liftWeissinger, eq:liftTarr).
    assert float(cls(*geo).cl(0.0)) == 0.0


@pytest.mark.parametrize("table", TABLES, ids=lambda t: t.name)
@given(spin=st.floats(-400.0, 400.0))
def test_no_lift_without_aoa_tables(table, spin):
    assert abs(float(table.cl(0.0, spin=spin))) < 1e-12


@given(geometry, st.sampled_from(THEORIES), angles, st.floats(0.0, 0.2))
def test_drag_positive_theories(geo, cls, a, cd0):
    # Drag never negative; positive whenever there is lift or zero-lift drag.
    cd = float(cls(*geo, cd0=cd0).cd(a))
    assert cd >= 0.0 and (cd > 0.0 or (a * a == 0.0 and cd0 == 0.0))  # a^2 may underflow
    assert float(Tarr(*geo).cd(a, speed=10.0)) > 0.0  # Tarr's viscous term at any speed


@pytest.mark.parametrize("table", TABLES, ids=lambda t: t.name)
@given(a=angles, spin=st.floats(0.0, 400.0))
def test_drag_positive_tables(table, a, spin):
    assert float(table.cd(a, spin=spin)) > 0.0


@pytest.mark.parametrize("table", TABLES, ids=lambda t: t.name)
@settings(max_examples=50)
@given(a=st.lists(angles, min_size=1, max_size=20))
def test_kernel_matches_model(table, a):
    k = table.kernel()
    np.testing.assert_allclose(PPoly(k.cl_coef, k.breaks)(a), table.cl(a), rtol=1e-12, atol=1e-14)


bad_numbers = st.sampled_from([float("nan"), float("inf"), -float("inf"), -1.0, 0.0, -1e-9])


@given(bad_numbers)
def test_validators_reject_bad_reference_area(bad):
    a = np.deg2rad([0.0, 45.0, 90.0])
    with pytest.raises(ValueError, match=r"reference_area: .* finite number > 0"):
        AeroTable(a, a, a + 0.1, a * 0 + 0.25, name="x", reference_area=bad, reference_length=0.05)


@given(bad_numbers, st.sampled_from(["diameter", "chord"]))
def test_validators_reject_bad_geometry(bad, field):
    kwargs = {"diameter": 0.1, "chord": 0.05, field: bad}
    with pytest.raises(ValueError, match=rf"{field}: .* finite number > 0"):
        Weissinger(**kwargs)


@given(st.sampled_from([float("nan"), float("inf")]), st.sampled_from(["cl", "cd", "cop_fraction", "aoa"]))
def test_validators_reject_nonfinite_columns(bad, column):
    cols = {
        "aoa": np.deg2rad([0.0, 45.0, 90.0]),
        "cl": [0.0, 1, 0],
        "cd": [0.1, 1, 1],
        "cop_fraction": [0.2] * 3,
    }
    cols[column] = np.array(cols[column], dtype=float)
    cols[column][1] = bad
    with pytest.raises(ValueError, match=rf"{column}\[1\]: .*finite"):
        AeroTable(**cols, name="x", reference_area=1.0, reference_length=1.0)


@given(st.sampled_from([float("nan"), float("inf"), -0.1, math.pi]))
def test_models_reject_bad_angles(bad):
    with pytest.raises(ValueError, match="aoa"):
        get_model().cl(bad)
