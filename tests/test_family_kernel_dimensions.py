"""The table family's kernel dimensions (issue 19, item 3): the Reynolds number and the spin corrections.

* ``reynolds_share``: the share |s| of the zero-lift drag CD0 that follows Blasius' laminar flat
  plate, ``CD0 |s| sqrt(Re_table / Re)`` (Schlichting, *Boundary-Layer Theory*, eq. 2.9;
  ringwing.aero.solver.viscous), for the paper's open issue i (CFD at 17.15 m/s, flights at 6-16 m/s).
* ``spin_scale``: the spin corrections of sec:CFD_Rotation (5 deg only) times a factor at every AoA.

At their nominal values (0 and 1) every member is the member it was before, bit for bit.
"""

import math
import warnings

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import ringwing as rw
from ringwing.aero import reconstruction as rec
from ringwing.aero.family import TableFamily
from ringwing.aero.solver import viscous
from ringwing.aero.solver.geometry import RingGeometry
from ringwing.core import aerokernel as ak
from ringwing.validity import FlightValidityWarning

from .conftest import LAUNCH1

FAMILY = TableFamily("k-omega-sst")
NOMINAL = {name: p.nominal for name, p in rec.SHAPE_PARAMETERS.items()}
NU_TABLE = rec.NU_REF  # the paper's air (1.516e-5 m^2/s), in which the table's Reynolds number is given
V_TABLE = rec.V_REF  # 17.35 m/s, the table's reference speed


def _member(**changes):
    return {name: np.array([v]) for name, v in {**NOMINAL, **changes}.items()}


def test_nominal_kernel_dimensions_change_nothing():
    # The nominal member's drag pieces are the plain not-a-knot spline of its curves (nothing taken
    # away), its viscous coefficient exactly 0 and its spin corrections the table's, bit for bit.
    from scipy.interpolate import CubicSpline

    _, _, cd, _, spin, scalars = FAMILY.member_coefficients(_member())
    grid = np.deg2rad(rec.GRID_DEG)
    _, cd_curve, _ = rec.curves("k-omega-sst", grid)
    m = grid.size - 1
    np.testing.assert_array_equal(cd[0, :, :m], CubicSpline(grid, cd_curve[0], bc_type="not-a-knot").c)
    assert scalars[0, ak.CD_VISCOUS] == 0.0
    np.testing.assert_array_equal(spin[0], rec.spin_poly())
    table = FAMILY.table()
    assert table.laminar_drag == 0.0 and table.cd_viscous_coef == 0.0


def test_the_laminar_share_follows_blasius():
    # |s| = 1: CD(0 deg) = CD0 sqrt(Re_table / Re), to 1e-12, and the table's own number at its
    # Reynolds number (17.35 m/s in the paper's air).
    table = FAMILY.table({"reynolds_share": 1.0})
    cd0 = float(table.cd(0.0))
    assert cd0 == pytest.approx(rec.CD0_K, rel=1e-9)
    assert float(table.cd(0.0, speed=V_TABLE, nu=NU_TABLE)) == pytest.approx(cd0, rel=1e-12)
    for speed in (6.0, 10.0, 18.0):
        expected = cd0 * math.sqrt(V_TABLE / speed)
        assert float(table.cd(0.0, speed=speed, nu=NU_TABLE)) == pytest.approx(expected, rel=1e-12)
    # at 6 m/s the zero-lift drag is 1.70 times the table's (sqrt(17.35 / 6))
    assert float(table.cd(0.0, speed=6.0, nu=NU_TABLE)) / cd0 == pytest.approx(1.7005, abs=1e-4)


def test_the_share_range_is_the_laminar_friction_of_the_ring():
    # Blasius on both wall sides of the X-Zylo (solver.viscous, 'laminar'; its 'transitional' law is
    # the same below Re 5e5) at the table's Reynolds number: 0.0334, i.e. 84 % of k-omega-SST's CD0
    # and 112 % of Transition SST's; |s| <= 1 (all of CD0) is the range's end.
    geometry = RingGeometry(diameter=rec.DIAMETER, chord=rec.CHORD)
    laminar = viscous.friction_drag(geometry, V_TABLE, NU_TABLE, "laminar")
    transitional = viscous.friction_drag(geometry, V_TABLE, NU_TABLE, "transitional")
    assert laminar == transitional
    assert laminar == pytest.approx(0.0334, abs=5e-4)
    assert laminar / rec.CD0_K == pytest.approx(0.84, abs=0.01)
    assert laminar / rec.CD0_T == pytest.approx(1.12, abs=0.01)
    p = rec.SHAPE_PARAMETERS["reynolds_share"]
    assert (p.low, p.nominal, p.high) == (-1.0, 0.0, 1.0)


@settings(max_examples=20, deadline=None)
@given(share=st.floats(-1.0, 1.0), speed=st.floats(3.0, 30.0))
def test_both_signs_are_the_same_member_and_the_kernel_is_the_tables(share, speed):
    # The sign carries no physics (the range is symmetric for the corridor): +s and -s give the same
    # kernel; the stacked kernel's drag is the member table's cd at any speed (to 1e-12).
    plus = FAMILY.member_coefficients(_member(reynolds_share=abs(share)))
    minus = FAMILY.member_coefficients(_member(reynolds_share=-abs(share)))
    for a, b in zip(plus, minus, strict=True):
        np.testing.assert_array_equal(a, b)
    breaks, _, cd, _, _, scalars = plus
    table = FAMILY.table({"reynolds_share": share})
    a = 3.0 * math.pi / 180
    piece = int(np.searchsorted(breaks, a, side="right") - 1)
    dx = a - breaks[piece]
    kernel_cd = np.polyval(cd[0, :, piece], dx) + scalars[0, ak.CD_VISCOUS] * math.sqrt(NU_TABLE / speed)
    assert kernel_cd == pytest.approx(float(table.cd(a, speed=speed, nu=NU_TABLE)), rel=1e-12)


def test_spin_scale_multiplies_the_corrections():
    base = rec.spin_poly()
    for scale in (0.0, 0.5, 2.0):
        spin = FAMILY.member_coefficients(_member(spin_scale=scale))[4][0]
        np.testing.assert_array_equal(spin[:, 0], base[:, 0])
        np.testing.assert_allclose(spin[:, 2], scale * base[:, 2], rtol=1e-15)
    p = rec.SHAPE_PARAMETERS["spin_scale"]
    assert (p.low, p.nominal, p.high) == (0.0, 1.0, 2.0)


def test_launch_1_flies_shorter_with_laminar_drag_and_less_spin_drag():
    # More drag where the ring is slow (s = 1: CD0 x 1.70 at 6 m/s) shortens launch 1 by more than
    # 1 m; no spin correction (spin_scale 0: 6 % less drag at 50 Hz) lengthens it.
    launch = rw.Launch(**LAUNCH1)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", FlightValidityWarning)
        nominal = rw.simulate("xzylo-painted", launch, aero=FAMILY.table()).summary()["distance_m"]
        laminar = rw.simulate("xzylo-painted", launch, aero=FAMILY.table({"reynolds_share": 1.0}))
        no_spin = rw.simulate("xzylo-painted", launch, aero=FAMILY.table({"spin_scale": 0.0}))
    assert nominal - laminar.summary()["distance_m"] > 1.0
    assert no_spin.summary()["distance_m"] > nominal


def test_a_member_with_a_laminar_part_is_not_written(tmp_path):
    table = FAMILY.table({"reynolds_share": 0.5})
    with pytest.raises(ValueError, match="laminar"):
        table.save(tmp_path / "member.csv")
    assert not (tmp_path / "member.csv").exists()


def test_the_corridor_open_issues_term_varies_the_kernel_dimensions():
    # --uncertainty open_issues=1 expands into the two kernel dimensions; table=1 into the others, as
    # before them (tests/test_regression.py's Monte Carlo of the table term stays bit for bit).
    from ringwing import analysis

    launch = rw.Launch(**LAUNCH1)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", FlightValidityWarning)
        result = analysis.corridor("xzylo-painted", launch, uncertainties={"open_issues": 1.0})
        table = analysis.corridor("xzylo-painted", launch, uncertainties={"table": 1.0})
    names = set(result.contributions["parameter"])
    assert names == {"reynolds_share", "spin_scale"}
    assert not names & set(table.contributions["parameter"])
    assert len(table.contributions) == 5
    row = result.contributions.set_index("parameter").loc["reynolds_share"]
    assert row["distance_m_plus"] == pytest.approx(row["distance_m_minus"], abs=1e-9)  # same member
    assert row["distance_m_plus"] < -1.0  # the laminar end: more than 1 m shorter


@given(
    bad=st.one_of(st.floats(max_value=-1e-12), st.floats(min_value=0.05, max_value=1e3), st.just(math.nan))
)
def test_a_laminar_part_outside_zero_to_the_smallest_drag_is_refused(bad):
    # The laminar part of the drag lies between 0 and the smallest drag coefficient (CD0 = 0.0398
    # here): more would make the drag at the table's Reynolds number negative in the kernel.
    from ringwing.aero import AeroTable

    grid = np.deg2rad(rec.GRID_DEG)
    cl, cd, cop = rec.curves("k-omega-sst", grid)
    with pytest.raises(ValueError, match=r"^laminar_drag: .* is not allowed; 0 to the smallest drag"):
        AeroTable(grid, cl[0], cd[0], cop[0], **{**rec.table_options("k-omega-sst"), "laminar_drag": bad})


def test_the_open_issues_term_needs_a_family_with_them():
    from ringwing import analysis

    with pytest.raises(
        ValueError, match="uncertainty of open_issues: the aero model 'weissinger' has no family"
    ):
        analysis.corridor(
            "xzylo-painted", rw.Launch(**LAUNCH1), aero="weissinger", uncertainties={"open_issues": 1.0}
        )


def test_a_calibrated_family_scales_the_laminar_part_with_its_drag():
    # k-omega-sst@2-calibrated multiplies the members' drag by its cd scale: the laminar part too.
    from ringwing.aero import get_model

    calibrated = get_model("k-omega-sst@2-calibrated")
    scale = calibrated.family.scales["cd"]
    values = _member(reynolds_share=1.0)
    plain = FAMILY.stacked_kernels(values)
    scaled = calibrated.family.stacked_kernels(values)
    assert scaled.scalars[0, ak.CD_VISCOUS] == pytest.approx(
        scale * plain.scalars[0, ak.CD_VISCOUS], rel=1e-15
    )
    np.testing.assert_allclose(scaled.cd_coef, scale * plain.cd_coef, rtol=1e-15)
