"""Version 2 of the X-Zylo tables meets every statement of the paper's CFD section (public API, splines).

Each test cites its place in the paper and states its tolerance.  The
family tests check the same statements on the extreme members and on random
members of the reconstruction family (its admissible shape parameters).
"""

import math

import numpy as np
import pytest
from scipy.optimize import brentq

from ringwing.aero import AeroTable, cd_weissinger, get_model, weissinger_slope
from ringwing.aero import reconstruction as rec
from ringwing.aero.family import TableFamily
from ringwing.aero.registry import DATA_DIR

D, L = 0.097, 0.0545
LAM = L / D
DEG = math.pi / 180
A_W = weissinger_slope(LAM)
K = get_model("k-omega-sst")
T = get_model("transition-sst")
BOTH = pytest.mark.parametrize("model", [K, T], ids=["k-omega-sst", "transition-sst"])
FAMILY_K = TableFamily("k-omega-sst")
RNG = np.random.default_rng(20261214)


def _random_members(n):
    return [
        {name: float(RNG.uniform(p.low, p.high)) for name, p in rec.SHAPE_PARAMETERS.items()}
        for _ in range(n)
    ]


MEMBERS = FAMILY_K.extreme_members() + _random_members(6)
MEMBER_IDS = [",".join(f"{v:.3g}" for v in m.values()) for m in MEMBERS]
EACH_MEMBER = pytest.mark.parametrize("shape", MEMBERS, ids=MEMBER_IDS)


def slope(model, a, h=1e-5):
    return (float(model.cl(a + h)) - float(model.cl(a - h))) / (2 * h)


def test_versioned_names_and_default():
    # The default table is version 2; version 1 stays loadable under its versioned name.
    assert K.name == "k-omega-sst@2" and T.name == "transition-sst@2"
    assert get_model("k-omega-sst@2") is K
    assert get_model("k-omega-sst@1").name == "k-omega-sst@1"
    assert K.metadata["table_version"] == "2" and "version 2" in K.provenance
    assert get_model("k-omega-sst@1").family is None and K.family.name == "k-omega-sst@2"


def test_mesh_study_m2_values_at_5_deg():
    # tab:MeshStudy, k-omega-SST mesh M2 at 5 deg: exact at the node (10 significant digits in the file).
    a = 5 * DEG
    assert float(K.cl(a)) == pytest.approx(0.3702, abs=1e-10)
    assert float(K.cd(a)) == pytest.approx(0.08474, abs=1e-10)
    assert float(K.cop(a)) / L == pytest.approx(0.2224, abs=1e-10)


@BOTH
def test_lift_slope_is_weissinger_from_2_deg_to_the_separation_onset(model):
    # sec:CFD_results: the lift slope differs less than 1 % from eq:liftWeissinger (4.454 /rad), both
    # models.  v2 reading: the local slope from 2 deg to the onset (10 deg) and a straight-line fit there.
    a = np.linspace(2.0, 9.8, 40) * DEG
    local = np.array([slope(model, x) for x in a])
    assert np.max(np.abs(local / A_W - 1)) < 0.01
    fit = np.polyfit(a, model.cl(a), 1)[0]
    assert fit == pytest.approx(A_W, rel=0.01)


def test_cl_at_5_deg_below_weissingers_line_by_the_low_aoa_deficit():
    # CL(5 deg) = 0.3702 lies 4.8 % below Weissinger's line 4.454 a: the lift lost below 2 deg, where the
    # slope rises from a0 = 3.39 /rad; the curve is Weissinger's line shifted by 0.24 deg (to 0.005 deg).
    assert 1 - float(K.cl(5 * DEG)) / (A_W * 5 * DEG) == pytest.approx(0.0476, abs=5e-4)
    shift = (A_W * 7 * DEG - float(K.cl(7 * DEG))) / A_W / DEG
    assert shift == pytest.approx(0.238, abs=0.005)
    assert slope(K, 0.05 * DEG) == pytest.approx(rec.A0_K, rel=0.01) and rec.A0_K < 0.8 * A_W


@BOTH
def test_two_lift_slopes_before_and_after_large_separation(model):
    # sec:CFD_results: "a traditional biplane wing with its lift curve showing two different slopes before
    # and after large flow separation".  Second slope (18-20 deg): positive and below 1/4 of the first.
    second = [slope(model, x * DEG) for x in (18, 19, 20)]
    assert all(0.05 * A_W < s < 0.25 * A_W for s in second)
    assert slope(model, 13 * DEG) < 0.8 * A_W  # separation well under way by 13 deg


@BOTH
def test_separation_small_below_10_deg(model):
    # fig:pathlines: "for AoA smaller than 10 deg this effect is small"; fig:allResultPlots o: the run-away
    # "after an AoA of approximately 10 deg".  The lift stays on the attached line (within 0.5 %) to 10 deg.
    a = np.linspace(2.0, 10.0, 17) * DEG
    line = model.cl(2 * DEG) + A_W * (a - 2 * DEG)
    assert np.max(np.abs(model.cl(a) / line - 1)) < 0.005


def test_zero_aoa_drag_shares_of_tarr_viscous():
    # sec:CFD_results: Tarr's viscous drag (eq:dragTarr, 0.01670 at 17.35 m/s) is 42 % (k-omega-SST) and
    # 56 % (Transition SST) of the CFD drag; sec:CFD_validation: Transition SST 25 % lower at small AoA.
    cd_tarr = 0.016700
    assert cd_tarr / float(K.cd(0.0)) == pytest.approx(0.42, abs=5e-4)
    assert cd_tarr / float(T.cd(0.0)) == pytest.approx(0.56, abs=5e-4)
    assert float(T.cd(0.0)) / float(K.cd(0.0)) == pytest.approx(0.75, abs=1e-6)


def test_drag_rise_matches_pivko_weissinger_below_5_deg_and_departs_above():
    # sec:CFD_results: eq:dragPIVKO with Weissinger's CL "matches the induced drag [...] for an AoA smaller
    # than 5 deg, but diverges [...] for angles greater than 5 deg" (direction not stated).  v2: within
    # 6.0 % of it up to 5 deg (CD(5)-CD0 = 0.04498 vs 0.04244); above the separation onset it falls below.
    cd0 = float(K.cd(0.0))
    a = np.linspace(0.5, 5.0, 46) * DEG
    ratio = (K.cd(a) - cd0) / cd_weissinger(a, LAM)
    assert np.max(np.abs(ratio - 1)) < 0.061
    assert float(cd_weissinger(5 * DEG, LAM)) == pytest.approx(0.04244, abs=1e-5)
    assert (float(K.cd(16 * DEG)) - cd0) / float(cd_weissinger(16 * DEG, LAM)) < 0.9


def test_drag_rises_approximately_quadratically():
    # Section 'Human Induced Launch': "the drag is approximately rising quadratically for higher AoA".
    # Nominal: the quadratic through CD(0) and CD(5 deg) to 1e-6 (the spline) up to the onset (10 deg), within
    # 13 % to 15 deg.
    cd0, cd5 = float(K.cd(0.0)), float(K.cd(5 * DEG))
    a = np.linspace(0.0, 10.0, 41) * DEG
    quadratic = cd0 + (cd5 - cd0) * (a / (5 * DEG)) ** 2
    np.testing.assert_allclose(K.cd(a), quadratic, rtol=1e-6)
    a15 = 15 * DEG
    assert float(K.cd(a15)) == pytest.approx(cd0 + (cd5 - cd0) * 9, rel=0.13)


def test_transition_vs_k_omega_differences():
    # sec:CFD_results: lift differs by more than 3 % only below 2 deg, drag by under 10 % above 4 deg, COP
    # by under 4 % above 1 deg.  (CL -> 0 at 90 deg makes the lift ratio meaningless there.)
    a = np.linspace(2.0, 89.0, 3000) * DEG
    assert np.max(np.abs(T.cl(a) / K.cl(a) - 1)) <= 0.03 + 1e-9
    assert float(T.cl(1 * DEG) / K.cl(1 * DEG)) - 1 > 0.03
    a = np.linspace(4.0, 90.0, 3000) * DEG
    assert np.max(np.abs(T.cd(a) / K.cd(a) - 1)) < 0.10
    a = np.linspace(1.0, 90.0, 3000) * DEG
    assert np.max(np.abs(T.cop(a) / K.cop(a) - 1)) < 0.04
    # Hirata et al. (sec:CFD_results): 41 % below k-omega-SST, 27 % below Transition SST at 2 deg.
    assert float(T.cd(2 * DEG)) / float(K.cd(2 * DEG)) == pytest.approx(0.59 / 0.73, rel=1e-6)
    # "differ in the prediction of the flow separation, however not significantly": 0.4 deg later
    assert slope(T, 12.4 * DEG) == pytest.approx(slope(K, 12.0 * DEG), rel=0.02)


def _crossing(model, com):
    return brentq(lambda x: float(model.cop(x)) - com, 1 * DEG, 30 * DEG) / DEG


def test_cop_passes_the_coms():
    # fig:allResultPlots b: the COP passes the painted ring's COM (13.0 mm) at about 6.5 deg;
    # 'Sideways Drift': it passes the plain ring's COM (12.2 mm) earlier.
    assert _crossing(K, 0.0130) == pytest.approx(6.5, abs=0.01)
    assert 4.9 < _crossing(K, 0.0122) < 5.4
    assert _crossing(T, 0.0130) == pytest.approx(6.5, abs=0.25)  # Transition: within a quarter degree
    assert _crossing(T, 0.0122) < _crossing(T, 0.0130)
    a = np.linspace(0, math.pi / 2, 3000)
    assert np.all(np.diff(K.cop(a)) >= -1e-12)  # monotone: moves towards the trailing edge with AoA
    assert "moves upstream" in K.provenance  # the text/number conflict is recorded


@BOTH
def test_spin_correction_at_5_deg(model):
    # 'Influence of the Model's Rotation': drag rises with spin, lift and COP barely (unchanged from v1).
    a, w50 = 5 * DEG, 2 * math.pi * 50
    assert float(model.cd(a, spin=w50) / model.cd(a)) == pytest.approx(1.06, abs=1e-9)
    assert float(model.cl(a, spin=w50) / model.cl(a)) == pytest.approx(1.01, abs=1e-9)
    assert float(model.cop(a, spin=w50) / model.cop(a)) == pytest.approx(1.005, abs=1e-9)
    assert float(model.cd(a, spin=-w50)) == pytest.approx(float(model.cd(a, spin=w50)))


@BOTH
def test_data_to_90_deg(model):
    # Symmetry at 90 deg: CL -> 0 (|CL| < 1e-9); CD large (> 1); COP -> half chord (within 1 %).
    a = math.pi / 2
    assert abs(float(model.cl(a))) < 1e-9
    assert float(model.cd(a)) > 1.0
    assert float(model.cop(a)) / L == pytest.approx(0.5, rel=0.01)
    a_all = np.linspace(0, a, 2001)
    assert np.all(model.cd(a_all) > 0) and np.all(model.cl(a_all[1:-1]) > 0)


def test_rebuilding_reproduces_shipped_files(tmp_path):
    paths = rec.write_tables(tmp_path)
    tables = [p for p in paths if p.suffix == ".csv"]
    assert sorted(p.name for p in tables) == sorted(rec.FILES.values())
    for p in tables:
        assert p.read_text(encoding="utf-8") == (DATA_DIR / p.name).read_text(encoding="utf-8")
    for p in paths:
        if p.suffix == ".npz":
            shipped, rebuilt = np.load(DATA_DIR / "splines" / p.name), np.load(p)
            for key in ("cl", "cd", "cop_fraction"):
                np.testing.assert_array_equal(rebuilt[key], shipped[key])


@pytest.mark.parametrize("name", list(rec.FILES))
def test_shipped_spline_coefficients_are_the_cubic_spline(name):
    """The precomputed coefficients (read instead of importing scipy) are scipy's not-a-knot spline."""
    from scipy.interpolate import CubicSpline

    table = AeroTable.load(DATA_DIR / rec.FILES[name])
    stored = table.spline_coefficients()
    for values, coef in zip(
        (table.cl_values, table.cd_values, table.cop_fraction_values), stored, strict=True
    ):
        np.testing.assert_array_equal(coef, CubicSpline(table.aoa, values, bc_type="not-a-knot").c)


def test_spline_follows_the_design_curves():
    # The nodes are dense enough that the spline follows the design to 1e-4 in CL and CD (0.03 % of CL(10)).
    a = np.linspace(0, 90, 721) * DEG
    cl, cd, cop = rec.curves("k-omega-sst", a)
    np.testing.assert_allclose(K.cl(a), cl[0], atol=1e-4)
    np.testing.assert_allclose(K.cd(a), cd[0], atol=1e-4)
    np.testing.assert_allclose(K.cop(a) / L, cop[0], atol=1e-5)


# -- the family -------------------------------------------------------------------------------------
@EACH_MEMBER
def test_every_member_meets_the_constraints(shape):
    # The family is the set of tables meeting all the statements above; sampled: extremes + random.
    table = FAMILY_K.table(shape)
    a5 = 5 * DEG
    assert float(table.cl(a5)) == pytest.approx(0.3702, abs=1e-9)  # tab:MeshStudy
    assert float(table.cd(a5)) == pytest.approx(0.08474, abs=1e-9)
    assert float(table.cop(a5)) / L == pytest.approx(0.2224, abs=1e-9)
    assert _crossing(table, 0.0130) == pytest.approx(6.5, abs=0.01)  # fig:allResultPlots b
    assert _crossing(table, 0.0122) < 6.5
    a = np.linspace(2.0, 8.8, 30) * DEG  # Weissinger's slope to 1 % up to the earliest onset (9 deg)
    assert np.max(np.abs([slope(table, x) / A_W - 1 for x in a])) < 0.01
    assert 0.016700 / float(table.cd(0.0)) == pytest.approx(0.42, abs=5e-4)  # Tarr's 42 %
    cd0 = float(table.cd(0.0))
    quadratic = cd0 + (float(table.cd(a5)) - cd0) * 4
    assert float(table.cd(10 * DEG)) == pytest.approx(quadratic, rel=0.065)  # 'approximately quadratic'
    assert abs(float(table.cl(math.pi / 2))) < 1e-9 and float(table.cd(math.pi / 2)) > 0.9
    second = slope(table, 20 * DEG)
    assert 0.0 < second < 0.25 * A_W  # two slopes


def test_shape_ranges_are_symmetric_about_the_nominal_table():
    # A corridor varies each shape parameter by +- half its range: both ends are family members.
    for p in rec.SHAPE_PARAMETERS.values():
        assert p.low < p.nominal < p.high
        assert p.nominal - p.low == pytest.approx(p.high - p.nominal, rel=1e-12)


def test_family_kernels_are_the_member_tables_kernels():
    # One spline over (nodes, members) and the closed-form mirror give the kernel AeroTable makes of each
    # member's data, to round-off (1e-12 relative).
    members = MEMBERS[:5]
    values = {name: np.array([m[name] for m in members]) for name in rec.SHAPE_PARAMETERS}
    breaks, cl, cd, cop, spin, scalars = FAMILY_K.member_coefficients(values)
    for i, shape in enumerate(members):
        kernel = FAMILY_K.table(shape).kernel()
        np.testing.assert_array_equal(breaks, kernel.breaks)
        for stacked, single in ((cl, kernel.cl_coef), (cd, kernel.cd_coef), (cop, kernel.cop_coef)):
            np.testing.assert_allclose(stacked[i], single, rtol=1e-12, atol=1e-14)
        np.testing.assert_allclose(scalars[i], kernel.scalars, rtol=1e-15)
        np.testing.assert_array_equal(spin[i], kernel.spin_poly)


def test_nominal_member_is_the_shipped_table():
    # The shipped CSV holds the nominal member to 10 significant digits.
    table = FAMILY_K.table()
    a = np.linspace(0, 90, 181) * DEG
    np.testing.assert_allclose(table.cl(a), K.cl(a), rtol=1e-9, atol=1e-12)
    np.testing.assert_allclose(table.cd(a), K.cd(a), rtol=1e-9)
    np.testing.assert_allclose(table.cop(a), K.cop(a), rtol=1e-9)


def test_family_rejects_values_outside_the_admissible_ranges():
    with pytest.raises(
        ValueError, match=r"sep_onset_deg: 12\.0 deg is outside the admissible range \[9, 11\]"
    ):
        FAMILY_K.member_coefficients({"sep_onset_deg": [10.0, 12.0]})
    with pytest.raises(ValueError, match="unknown parameter"):
        FAMILY_K.member_coefficients({"onset": 10.0})
    with pytest.raises(ValueError, match="outside"):
        FAMILY_K.member_coefficients({"cn90": float("nan")})


def test_family_follows_the_geometry():
    # A ring of other size rescales the family as it rescales the table (AeroModel.for_geometry).
    scaled = K.for_geometry(2 * K.reference_area, 1.5 * K.reference_length)
    assert scaled.family.reference_area == 2 * K.reference_area
    assert scaled.family.reference_length == 1.5 * K.reference_length
    member = scaled.family.table()
    np.testing.assert_allclose(
        scaled.family.member_coefficients({})[3][0], member.kernel().cop_coef, rtol=1e-12, atol=1e-15
    )
    a = np.linspace(0, 90, 91) * DEG
    np.testing.assert_allclose(member.cop(a), scaled.cop(a), rtol=1e-9)


def test_rebuilding_writes_where_asked_and_byte_for_byte(tmp_path, capsys):
    """Issue 17, README: the tables are rebuilt into --out (not an installed package), the same bytes."""
    from ringwing.aero import reconstruction

    with pytest.raises(SystemExit) as refused:
        reconstruction.main([])  # --out is required
    assert refused.value.code == 2
    assert reconstruction.main(["--out", str(tmp_path / "tables")]) == 0
    for name in reconstruction.FILES.values():
        written = tmp_path / "tables" / name
        assert written.read_bytes() == (reconstruction.DATA_DIR / name).read_bytes(), name
