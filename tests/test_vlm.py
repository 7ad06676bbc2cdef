"""Vortex-lattice solver for ring wings against theory, the paper and its own invariants.

Each test names the source of its reference value and its tolerance.  Meshes
are coarse (fast); the one convergence check is tests/test_vlm_convergence.py.
"""

import math
import subprocess
import sys

import numpy as np
import pytest

import ringwing as rw
from ringwing.aero import AeroTable, get_model, ribner_pivko_slope, solve_ring, weissinger_slope
from ringwing.aero.solver import RingGeometry, RingSolution, friction_drag, skin_friction, solve_potential
from ringwing.aero.solver.biot_savart import (
    axial_semi_infinite_velocity,
    segment_velocity,
    semi_infinite_velocity,
)
from ringwing.aero.solver.geometry import build_lattice
from ringwing.aero.solver.lattice import horseshoe_velocities, influence_matrix

D, L = 0.097, 0.0545
LAM = L / D
XZYLO = dict(te_waves=5, te_amplitude=0.013)
COARSE = (48, 6)


# -- Biot-Savart ----------------------------------------------------------------------------------
def test_long_segment_is_the_infinite_line_vortex():
    # Katz & Plotkin eq. 2.68: an infinite line vortex induces gamma/(2 pi h), normal to the line.
    v = segment_velocity(np.array([0.3, 0.0, 0.5]), np.array([-1e5, 0, 0]), np.array([1e5, 0, 0]))
    np.testing.assert_allclose(v, [0.0, -1 / (2 * math.pi * 0.5), 0.0], rtol=1e-9, atol=1e-15)


def test_semi_infinite_is_the_limit_of_a_long_segment_and_zero_on_its_line():
    x = np.array([[0.2, 0.1, -0.3], [-0.4, 0.2, 0.1]])
    start, e = np.array([0.05, 0.0, 0.02]), np.array([1.0, 0.0, 0.0])
    np.testing.assert_allclose(
        semi_infinite_velocity(x, start, e), segment_velocity(x, start, start + 1e6 * e), rtol=1e-6
    )
    assert np.all(segment_velocity(np.array([0.5, 0, 0]), np.zeros(3), np.array([1.0, 0, 0])) == 0.0)
    # the axial form used for the lattice's legs is the same filament
    np.testing.assert_allclose(
        axial_semi_infinite_velocity(x, start), semi_infinite_velocity(x, start, e), rtol=1e-12
    )


# -- theory -----------------------------------------------------------------------------------------
# The potential flow depends on lam = l/d only: the rings below are sized to lie inside the one
# range of each quantity (ringwing.parameters.RANGES, chord 5 mm to 0.3 m): d = 0.05 m for lam 0.2
# to 3, d = 1 m for the short rings (lam 0.005 is a 5 mm chord).
@pytest.mark.parametrize("lam", [0.2, 0.3, 0.5, LAM, 0.75, 1.0, 1.5, 2.0, 3.0])
def test_lift_slope_within_2_percent_of_weissinger(lam):
    # eq:liftWeissinger, lam = l/d from 0.2 to 3 (the range): within 2 % (measured <= 1.1 %).
    s = solve_ring(0.05, 0.05 * lam, panels=COARSE)
    assert s.cl_alpha_per_rad == pytest.approx(weissinger_slope(lam), rel=0.02)


@pytest.mark.parametrize("lam", [0.005, 0.01, 0.03])
def test_short_ring_limit_is_ribner_pivko(lam):
    # eq:liftRibnerPIVKO pi^2/(1 + pi lam/2) is Weissinger's lam -> 0 limit (the paper, after eq:dragPIVKO);
    # both tend to pi^2 on d*l.  Within 0.2 % for lam <= 0.03 (Weissinger's extra term is 1.2 lam^2).
    s = solve_ring(1.0, 1.0 * lam, panels=(64, 2))
    assert s.cl_alpha_per_rad == pytest.approx(ribner_pivko_slope(lam), rel=0.002)
    assert s.cop_over_chord == pytest.approx(0.25, abs=0.002)  # the 2-D flat plate's quarter chord


def test_short_ring_slope_tends_to_pi_squared():
    slopes = [
        solve_ring(1.0, 1.0 * lam, panels=(64, 2)).cl_alpha_per_rad for lam in (0.04, 0.02, 0.01, 0.005)
    ]
    gaps = np.pi**2 - np.array(slopes)
    assert np.all(gaps > 0) and np.all(np.diff(gaps) < 0) and gaps[-1] / np.pi**2 < 0.01


@pytest.mark.parametrize("lam", [0.2, LAM, 1.0, 3.0])
def test_induced_drag_of_the_ideal_ring(lam):
    # Lifting-line theory of an ideal ring (docs/aero.md): CD_i = lam/(2 pi) CL^2 on d*l, span efficiency 2
    # (Prandtl/Munk: a closed ring of span d halves the planar elliptic wing's induced drag).  Within 1 %;
    # the near-field (Kutta-Joukowski) drag agrees with the Trefftz-plane drag to 0.5 %.
    s = solve_ring(0.05, 0.05 * lam, panels=COARSE)
    assert s.cdi_over_cl2 == pytest.approx(lam / (2 * math.pi), rel=0.01)
    assert s.span_efficiency == pytest.approx(2.0, rel=0.01)
    a = math.radians(3.0)
    assert float(s.cd_near_field(a)) == pytest.approx(float(s.cd_induced(a)), rel=0.005)


# -- the paper --------------------------------------------------------------------------------------
def test_xzylo_lift_slope_next_to_the_k_omega_sst_table():
    # sec:CFD_results: the CFD lift slope equals eq:liftWeissinger to < 1 %; the v2 table holds 4.454 /rad
    # from 2 deg.  The lattice with the X-Zylo's 5 trailing-edge waves: within 2 % (measured 0.1 %).
    s = solve_ring(D, L, **XZYLO, panels=(40, 6))
    model = get_model("k-omega-sst")
    a = np.radians([2.0, 6.0])
    table_slope = float(np.diff(model.cl(a))[0] / np.diff(a)[0])
    assert table_slope == pytest.approx(4.454, rel=1e-3)
    assert s.cl_alpha_per_rad == pytest.approx(table_slope, rel=0.02)
    # tab:MeshStudy: COP 22.24 % at 5 deg; thin-ring potential flow gives 21.4 %, within 1.5 points
    assert s.cop_over_chord == pytest.approx(0.2224, abs=0.015)


def test_laminar_skin_friction_next_to_transition_sst_zero_aoa_drag():
    # sec:CFD_results: Transition SST's zero-AoA drag is 0.01670/0.56 = 0.02982 (v2 table); Blasius on both
    # sides of the wall at Re = 6.24e4 gives 2 pi 1.328/sqrt(Re) = 0.0334, 12 % above it (within 15 %).
    s = solve_ring(D, L, **XZYLO, panels=(40, 6))
    cd0_t = float(get_model("transition-sst").cd(0.0))
    assert s.cd0 == pytest.approx(2 * math.pi * 1.328 / math.sqrt(17.35 * L / 1.516e-5), rel=2e-3)
    assert s.cd0 == pytest.approx(cd0_t, rel=0.15) and s.cd0 > cd0_t


# -- invariants of the implementation ---------------------------------------------------------------
def test_horseshoe_kernel_is_the_sum_of_its_filaments():
    # The one-pass kernel (lattice.py) = bound segment + axial filaments of biot_savart.py, to 1e-12.
    lattice = build_lattice(RingGeometry(D, L, 5, 0.013, 0.02), 20, 3)
    points = np.concatenate((lattice.control[:, :3].reshape(-1, 3), lattice.bound_mid[:, :2].reshape(-1, 3)))
    tail = axial_semi_infinite_velocity(
        points[:, None, None], lattice.leg_points[None, :-1]
    )  # (P, nc, nt, 3)
    bound = segment_velocity(points[:, None, None], lattice.bound_start[None], lattice.bound_end[None])
    expected = np.moveaxis(bound + np.roll(tail, -1, axis=2) - tail, 1, 2).reshape(len(points), -1, 3)
    got = np.moveaxis(horseshoe_velocities(lattice, points), 1, 2)
    np.testing.assert_allclose(got, expected, rtol=1e-12, atol=1e-12 * np.abs(expected).max())


@pytest.mark.parametrize(("waves", "n_circ"), [(5, 40), (5, 45), (0, 24), (3, 40)])
def test_symmetric_assembly_equals_the_full_matrix(waves, n_circ):
    # One sector's rows (half of them, the other half mirrored) rolled to the others (docs/solver.md)
    # = every row evaluated, to 1e-12.
    g = RingGeometry(D, L, waves, 0.013 if waves else 0.0)
    lattice = build_lattice(g, n_circ, 3)
    np.testing.assert_allclose(
        influence_matrix(lattice, g.symmetry(n_circ)),
        influence_matrix(lattice, 1, mirror=False),
        rtol=1e-12,
        atol=1e-12,
    )


@pytest.mark.parametrize(
    ("geometry", "panels", "method"),
    [
        (dict(te_waves=5, te_amplitude=0.013), (80, 8), "sectors"),  # the X-Zylo: 5 sectors of 16 columns
        (dict(te_waves=5, te_amplitude=0.013), (45, 4), "sectors"),  # odd sector width (9 columns)
        (dict(te_waves=6, te_amplitude=0.01, camber=0.02), (40, 4), "sectors"),  # 2 sectors
        (dict(), (48, 6), "sectors"),  # straight: 48 sectors of one column
        (dict(camber=-0.03), (33, 3), "sectors"),
        (dict(te_waves=3, te_amplitude=0.01), (80, 6), "mirror"),  # gcd(3, 80) = 1: the mirror alone
        (dict(te_waves=5, te_amplitude=0.013), (41, 4), "mirror"),  # odd n_circ: a self-mirrored column
    ],
)
def test_symmetric_solve_equals_the_dense_one(geometry, panels, method):
    # The Fourier-over-sectors and mirror solves (lattice.py) against every row evaluated and one dense LU:
    # circulations to 1e-10 of the largest, forces, moments, Trefftz drag and the small-angle figures to
    # 1e-10 relative (measured: at most 2.3e-14; 7e-13 for CDi/CL^2 of the cambered rings, a difference of
    # two nearly equal drags).
    g = RingGeometry(D, L, **geometry)
    fast, dense = solve_potential(g, panels), solve_potential(g, panels, symmetric=False)
    assert (fast.method, dense.method) == (method, "dense")
    scale = np.abs(dense.circulations).max()
    np.testing.assert_allclose(fast.circulations, dense.circulations, rtol=0, atol=1e-10 * scale)
    for name in ("force", "moment", "induced"):
        a, b = getattr(fast, name), getattr(dense, name)
        expected = np.array([b.xx, b.xz, b.zz])
        got = np.array([a.xx, a.xz, a.zz])
        np.testing.assert_allclose(got, expected, rtol=0, atol=1e-10 * np.abs(expected).max(), err_msg=name)
    for name in ("cl_alpha_per_rad", "cdi_over_cl2", "cop_over_chord"):
        f, d = (RingSolution(p, 17.35, 1.516e-5, "laminar", 0.0) for p in (fast, dense))
        assert getattr(f, name) == pytest.approx(getattr(d, name), rel=1e-10), name


def test_camber_adds_no_lift_at_zero_aoa():
    # An axisymmetric mean line carries a ring vortex only: no net lift at 0 deg (to round-off).
    s = solve_ring(D, L, camber=0.03, panels=(32, 6))
    assert abs(float(s.cl(0.0))) < 1e-12 and abs(float(s.cd_induced(0.0))) < 1e-12


def test_coefficients_are_closed_forms_in_the_angle():
    # CL from the quadratic forms equals a direct evaluation; the exact slope equals a central difference.
    s = solve_ring(D, L, **XZYLO, panels=(40, 4))
    a, h = np.radians([1.0, 7.0, 14.0]), 1e-6
    np.testing.assert_allclose(s.cl_slope(a), (s.cl(a + h) - s.cl(a - h)) / (2 * h), rtol=1e-6)
    np.testing.assert_allclose(
        s.cd_induced_slope(a), (s.cd_induced(a + h) - s.cd_induced(a - h)) / (2 * h), rtol=1e-5
    )


# -- skin friction ----------------------------------------------------------------------------------
def test_skin_friction_correlations():
    # Blasius 1.328/sqrt(Re); Prandtl 0.074/Re^0.2; Prandtl-Schlichting 0.455/(log Re)^2.58 - 1700/Re above
    # Re = 5e5 (laminar below).  Schlichting, Boundary-Layer Theory.
    assert float(skin_friction(1e4)) == pytest.approx(0.01328)
    assert float(skin_friction(1e6, "turbulent")) == pytest.approx(0.074 / 1e6**0.2)
    assert float(skin_friction(1e7, "turbulent-schlichting")) == pytest.approx(0.455 / 7**2.58)
    assert float(skin_friction(1e5, "transitional")) == float(skin_friction(1e5))
    assert float(skin_friction(1e7, "transitional")) == pytest.approx(0.455 / 7**2.58 - 1700 / 1e7)
    with pytest.raises(ValueError, match="correlation"):
        skin_friction(1e5, "magic")


def test_friction_drag_on_the_wetted_area_of_both_sides():
    # a straight ring: CD0 = Cf * 2 pi d l / (d l) = 2 pi Cf
    g = RingGeometry(0.1, 0.05)
    assert friction_drag(g, 20.0, 1.5e-5) == pytest.approx(
        2 * math.pi * 1.328 / math.sqrt(20 * 0.05 / 1.5e-5)
    )


# -- API, cache, table, flight ----------------------------------------------------------------------
def test_solution_reports_its_figures_and_caches_by_geometry():
    s = solve_ring(D, L, **XZYLO, panels=(40, 4))
    summary = s.summary()
    for key in ("cl_alpha_per_rad", "cdi_over_cl2", "cop_over_chord", "panels", "seconds"):
        assert key in summary
    assert s.panels == (40, 4) and s.seconds > 0
    assert s.reference_area == pytest.approx(D * L) and s.reference_length == L
    again = solve_ring(D + 1e-12, L, **XZYLO, panels=(40, 4), speed=10.0)
    assert again.potential is s.potential and again.cd0 > s.cd0  # same lattice, slower air: more friction
    assert solve_ring(D, L, **XZYLO, panels=(40, 4), cache=False).potential is not s.potential


@pytest.mark.parametrize(
    ("kwargs", "field"),
    [
        ({"diameter": -1.0}, "diameter"),
        ({"te_waves": 5, "te_amplitude": 0.2}, "te_amplitude"),
        ({"panels": (4, 2)}, "panels"),
        ({"friction": "wet"}, "friction"),
        ({"camber": 0.5}, "camber"),
    ],
)
def test_invalid_inputs_name_the_field(kwargs, field):
    args = {"diameter": D, "chord": L, **kwargs}
    with pytest.raises(ValueError, match=field):
        solve_ring(args.pop("diameter"), args.pop("chord"), **args)


def test_table_covers_0_to_90_deg_and_states_its_parts(tmp_path):
    s = solve_ring(D, L, **XZYLO, panels=(40, 4))
    table = s.table()
    assert isinstance(table, AeroTable) and table.covers_flight_range
    assert abs(float(table.cl(math.pi / 2))) < 1e-9 and np.all(table.cd_values > 0)
    # below the separation onset the table is the potential flow plus friction
    a = np.radians([2.0, 6.0, 9.5])
    np.testing.assert_allclose(table.cl(a), s.cl(a), rtol=1e-4)
    np.testing.assert_allclose(table.cd(a), s.cd0 + s.cd_induced(a), rtol=1e-4)
    assert "POTENTIAL FLOW" in table.provenance and "MODEL, skin friction" in table.provenance
    assert "MODEL, separation" in table.provenance and "NON-SPINNING" in table.provenance
    loaded = AeroTable.load(table.save(tmp_path / "vlm.csv"))
    np.testing.assert_allclose(loaded.cl_values, table.cl_values, rtol=1e-9)
    assert loaded.metadata["panels"] == "40 4"
    attached = s.table(separation_model=False)
    assert "no separation model" in attached.provenance


def test_solver_table_flies_and_lands():
    table = solve_ring(D, L, **XZYLO, panels=(40, 4)).table()
    launch = rw.Launch(speed=15.94, angle_deg=11.77, spin_hz=18.5, height=1.4)
    flight = rw.simulate(rw.Ring.preset("xzylo-painted"), launch, aero=table)
    summary = flight.summary()
    assert summary["termination"] == "landed" and 10.0 < summary["distance_m"] < 150.0


def test_importing_ringwing_does_not_import_scipy():
    code = "import sys, ringwing, ringwing.aero; assert 'scipy' not in sys.modules; ringwing.aero.solve_ring"
    subprocess.run([sys.executable, "-c", code], check=True)
