"""Version 3 of the X-Zylo tables: version 2 with a separated branch that is smooth at 90 deg.

Issue 19, item 3: version 2's ``R cos a`` term makes the table mirrored past 90 deg
(front-back symmetry, :func:`ringwing.core.aerokernel.mirror_beyond_90`) jump in drag
slope from -R to +R (R = 0.778).  A mirror needs a zero drag slope and zero lift
curvature at 90 deg; version 3's ``R cos**2 a`` gives both (ringwing.aero.separation).
Tolerances are stated in the coefficients' own units (1, 1/rad, 1/rad^2).
"""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.interpolate import PPoly

from ringwing.aero import get_model, separation
from ringwing.aero import reconstruction as v2
from ringwing.aero import reconstruction_v3 as v3
from ringwing.aero.family import TableFamily
from ringwing.aero.registry import DATA_DIR
from ringwing.core.aerokernel import mirror_beyond_90

DEG = math.pi / 180
NAMES = ("k-omega-sst", "transition-sst")
SHAPE_NAMES = ("sep_onset_deg", "sep_width_deg", "drag_exponent", "cn90", "cop_exponent")


def _mirrored(name):
    table = get_model(name)
    kernel = table.kernel()  # a table's kernel is already mirrored to 180 deg
    if kernel.breaks[-1] < 3.0:
        kernel = mirror_beyond_90(kernel, table.reference_length)
    assert kernel.breaks[-1] == pytest.approx(math.pi)
    return PPoly(kernel.cl_coef, kernel.breaks), PPoly(kernel.cd_coef, kernel.breaks)


@pytest.mark.parametrize("model", NAMES)
def test_version_2_kinks_at_90_deg_and_version_3_does_not(model):
    # v2: the mirrored drag slope jumps from -R to +R (R = 0.778 for k-omega-SST, issue 19); v3: the
    # not-a-knot spline on 5-deg nodes leaves less than 0.002 /rad of slope and 0.02 /rad^2 of lift
    # curvature at 90 deg (a 1000-fold smaller step than v2's).
    h = 1e-9
    cl2, cd2 = _mirrored(f"{model}@2")
    cl3, cd3 = _mirrored(f"{model}@3")
    assert cd2(math.pi / 2 - h, 1) < -0.75 and cd2(math.pi / 2 + h, 1) > 0.75
    assert cl2(math.pi / 2 - h, 2) > 1.5 and cl2(math.pi / 2 + h, 2) < -1.5
    assert abs(cd3(math.pi / 2 - h, 1)) < 2e-3 and abs(cd3(math.pi / 2 + h, 1)) < 2e-3
    assert abs(cl3(math.pi / 2 - h, 2)) < 2e-2


@pytest.mark.parametrize("model", NAMES)
def test_design_curves_are_smooth_at_90_deg(model):
    # The design curve itself (no spline): CD(90 - h) = CD(90) + O(h^2) and CL(90 - h) = O(h) with
    # CL''(90) = 0, to 1e-9 at h = 0.01 rad: a zero slope of CD and zero curvature of CL.
    h = 0.01
    a = np.concatenate((np.linspace(0.0, math.pi / 2 - 2 * h, 200), [math.pi / 2 - h, math.pi / 2]))
    cl, cd, _ = v3.curves(model, a)
    _, cd_b, _ = v2.curves(model, a)
    slope_v3 = (cd[0, -1] - cd[0, -2]) / h
    assert abs(slope_v3) < 0.01  # O(h) of a parabola's secant: CD''(90) h / 2 < 0.01 /rad
    assert (cd_b[0, -1] - cd_b[0, -2]) / h < -0.7  # v2's secant slope there
    assert abs(cl[0, -1]) < 1e-12  # CL(90 deg) = 0, symmetry


@pytest.mark.parametrize("model", NAMES)
def test_version_3_is_version_2_below_the_separation_onset(model):
    # Only the separated branch changes: below the onset (10 deg; 10.4 deg for Transition SST) the
    # two versions' nodes are equal bit for bit.
    grid = np.deg2rad(v3.GRID_DEG)
    below = grid < 10 * DEG
    for new, old in zip(v3.curves(model, grid), v2.curves(model, grid), strict=True):
        np.testing.assert_array_equal(new[0, below], old[0, below])


@pytest.mark.parametrize("model", NAMES)
def test_no_dip_at_90_deg(model):
    # v2 had a V-shaped minimum of 1.278 at 90 deg between maxima of 1.396 at 73 and 107 deg; v3's
    # drag rises to its largest value at 90 deg (front-back symmetric crossflow).
    a = np.linspace(30, 90, 601) * DEG
    cd = get_model(f"{model}@3").cd(a)
    assert np.argmax(cd) == a.size - 1
    assert np.all(np.diff(cd) > -1e-6)


def test_the_paper_statements_still_hold():
    # Two lift slopes (sec:CFD_results), CD(90) above 0.9, CL(90) = 0, M2 values at 5 deg (tab:MeshStudy).
    table = get_model("k-omega-sst@3")
    a_w = v2.A_WEISSINGER
    second = (float(table.cl(20 * DEG + 1e-5)) - float(table.cl(20 * DEG - 1e-5))) / 2e-5
    assert 0.0 < second < 0.25 * a_w
    assert float(table.cl(5 * DEG)) == pytest.approx(0.3702, abs=1e-9)
    assert float(table.cd(5 * DEG)) == pytest.approx(0.08474, abs=1e-9)
    assert abs(float(table.cl(math.pi / 2))) < 1e-9 and float(table.cd(math.pi / 2)) > 0.9


def test_rebuilding_reproduces_shipped_files(tmp_path):
    paths = v3.write_tables(tmp_path)
    tables = [p for p in paths if p.suffix == ".csv"]
    assert sorted(p.name for p in tables) == sorted(v3.FILES.values())
    for p in tables:
        assert p.read_text(encoding="utf-8") == (DATA_DIR / p.name).read_text(encoding="utf-8")


def test_names_versions_and_default_unchanged():
    assert get_model().name == "k-omega-sst@2"  # the lead decides when v3 becomes the default
    table = get_model("k-omega-sst@3")
    assert table.name == "k-omega-sst@3" and table.metadata["table_version"] == "3"
    assert "R cos^2 a" in table.provenance and "reconstruction_v3" in table.provenance
    assert table.family.version == 3 and table.family.name == "k-omega-sst@3"
    assert get_model("k-omega-sst@2").family.version == 2


def test_family_nominal_member_is_the_shipped_table():
    family = TableFamily("transition-sst", version=3)
    a = np.linspace(0, 90, 181) * DEG
    shipped = get_model("transition-sst@3")
    np.testing.assert_allclose(family.table().cd(a), shipped.cd(a), rtol=1e-9)
    np.testing.assert_allclose(family.table().cl(a), shipped.cl(a), rtol=1e-9, atol=1e-12)


def test_unknown_branch_and_version_are_refused():
    with pytest.raises(ValueError, match="branch: 'sin' is not allowed"):
        separation.lift_drag(
            [0.1, math.pi / 2], 0.2, 0.1, cl_attached=lambda a: a, cd_attached=lambda a: a * 0, cn90=1.2,
            cd0=0.03, branch="sin",
        )  # fmt: skip
    with pytest.raises(ValueError, match="version: 4"):
        TableFamily("k-omega-sst", version=4)


@settings(max_examples=25, deadline=None)
@given(
    onset=st.floats(9.0, 11.0),
    width=st.floats(4.0, 8.0),
    n=st.floats(1.9, 2.1),
    cn90=st.floats(1.0, 1.4),
)
def test_every_member_is_smooth_at_90_deg(onset, width, n, cn90):
    # Any admissible member: CL(90) = 0, and the design CD's secant slope over the last 0.01 rad is
    # below 0.01 /rad (v2's is about R, 0.6 to 1.0 /rad over the family).
    h = 0.01
    a = np.array([0.0, math.pi / 2 - h, math.pi / 2])
    shape = {"sep_onset_deg": onset, "sep_width_deg": width, "drag_exponent": n, "cn90": cn90}
    cl, cd, _ = v3.curves("k-omega-sst", a, shape)
    assert abs(cl[0, -1]) < 1e-12
    assert abs((cd[0, -1] - cd[0, -2]) / h) < 0.01
    assert np.all(cd > 0)
