"""Ring-wing vortex lattice: time per solve at the converged mesh, side by side with AeroSandbox.

Run (AeroSandbox lives in its own virtual environment, never in the project's)::

    python3 -m venv /work/venv-asb
    /work/venv-asb/bin/pip install -e . aerosandbox==4.2.10
    /work/venv-asb/bin/python benchmarks/vlm.py            # both solvers
    python benchmarks/vlm.py                               # ringwing alone (no AeroSandbox installed)

AeroSandbox's ``VortexLatticeMethod`` gets the ring as one wing whose
sections go around the circle and whose last section equals the first
(chord along x, no twist, a symmetric NACA 0012 section, i.e. a flat mean
line), ``spanwise_resolution=1`` (one panel between sections) and uniform
chordwise spacing, the same mesh as ringwing's: ``n_circ`` panels around,
``n_chord`` along, trailing legs along the x axis.  Same reference area
``d l``, chord ``l``, moments about the leading edge on the axis.  AeroSandbox
solves one angle per run; its lift slope is CL(1 deg)/(1 deg), its induced
drag the near-field Kutta-Joukowski drag, its COP ``-M_y/F_z`` in geometry
axes.  ringwing solves a geometry once for every angle, using the ring's
symmetries (Fourier modes over the sectors, the mirror); the row ``dense``
is the same lattice with every influence row evaluated and one dense LU,
and states how far the symmetric solve's figures are from it.

``python benchmarks/vlm.py --cost`` prints only the second part: the time and memory
:func:`ringwing.aero.solver.cost.estimate_solve` gives each of :data:`COST_MESHES` beside the
measured solve (best wall time, tracemalloc peak), the ratios, and the least-squares costs per
Biot-Savart pair, per ``R^3`` of the linear solves and per solve that the measurements give (the
module's constants were set from them).

BLAS is limited to one thread (set below, before numpy loads) so that the
timings of both codes do not depend on how busy the shared machine is;
times are the best of ``REPEATS`` runs.
"""

from __future__ import annotations

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("MKL_NUM_THREADS", "1")

import math
import time

import numpy as np

from ringwing.aero import solve_ring
from ringwing.aero.base import NU_AIR
from ringwing.aero.solver import RingGeometry, RingSolution, default_panels, solve_potential

REPEATS = 3
ALPHA_DEG = 1.0
GEOMETRIES = {
    "X-Zylo, 5 waves": dict(diameter=0.097, chord=0.0545, te_waves=5, te_amplitude=0.013),
    "straight, lam 0.56": dict(diameter=0.097, chord=0.0545),
    "straight, lam 0.2": dict(diameter=0.1, chord=0.02),
    "straight, lam 1.5": dict(diameter=0.1, chord=0.15),
}


def best_time(function, repeats=REPEATS):
    """Best wall time of ``repeats`` calls and the last result."""
    best, result = math.inf, None
    for _ in range(repeats):
        start = time.perf_counter()
        result = function()
        best = min(best, time.perf_counter() - start)
    return best, result


def _figures(s) -> dict:
    a = math.radians(ALPHA_DEG)
    return {
        "cl_alpha": s.cl_alpha_per_rad,
        "cdi_over_cl2": float(s.cd_near_field(a) / s.cl(a) ** 2),
        "cdi_over_cl2_trefftz": s.cdi_over_cl2,
        "cop": s.cop_over_chord,
    }


def ringwing_figures(geometry: dict, panels) -> dict:
    seconds, s = best_time(lambda: solve_ring(**geometry, panels=panels, cache=False))
    return {**_figures(s), "seconds": seconds, "method": s.potential.method, "sectors": s.potential.sectors}


def ringwing_dense_figures(geometry: dict, panels) -> dict:
    """The same lattice with every influence row evaluated and one dense LU (no symmetry used)."""
    args = {k: geometry.get(k, v) for k, v in (("te_waves", 0), ("te_amplitude", 0.0))}
    shape = RingGeometry(geometry["diameter"], geometry["chord"], **args)
    seconds, p = best_time(lambda: solve_potential(shape, panels, symmetric=False))
    return {**_figures(RingSolution(p, 17.35, NU_AIR, "laminar", 0.0)), "seconds": seconds}


def aerosandbox_ring(geometry: dict, n_circ: int):
    """The ring as one AeroSandbox wing whose last section equals its first."""
    import aerosandbox as asb

    d, chord = geometry["diameter"], geometry["chord"]
    k, h = geometry.get("te_waves", 0), geometry.get("te_amplitude", 0.0)
    theta = np.linspace(0.0, 2 * math.pi, n_circ + 1)
    theta[-1] = theta[0]  # the closing section is the first one
    xsecs = [
        asb.WingXSec(
            xyz_le=[0.0, 0.5 * d * math.cos(t), 0.5 * d * math.sin(t)],
            chord=chord + 0.5 * h * math.cos(k * t),
            twist=0.0,
            airfoil=asb.Airfoil("naca0012"),
        )
        for t in theta
    ]
    wing = asb.Wing(name="ring", xsecs=xsecs, symmetric=False)
    return asb.Airplane(
        name="ring", xyz_ref=[0.0, 0.0, 0.0], wings=[wing], s_ref=d * chord, c_ref=chord, b_ref=d
    )


def aerosandbox_figures(geometry: dict, panels) -> dict:
    import aerosandbox as asb

    n_circ, n_chord = panels
    airplane = aerosandbox_ring(geometry, n_circ)

    def run():
        vlm = asb.VortexLatticeMethod(
            airplane=airplane,
            op_point=asb.OperatingPoint(velocity=17.35, alpha=ALPHA_DEG),
            spanwise_resolution=1,
            chordwise_resolution=n_chord,
            chordwise_spacing_function=np.linspace,
        )
        return vlm.run()

    seconds, out = best_time(run)
    a = math.radians(ALPHA_DEG)
    f, m = np.asarray(out["F_g"], dtype=float), np.asarray(out["M_g"], dtype=float)
    return {
        "cl_alpha": float(out["CL"]) / a,
        "cdi_over_cl2": float(out["CD"]) / float(out["CL"]) ** 2,
        "cop": float(-m[1] / f[2] / geometry["chord"]),
        "seconds": seconds,
    }


#: (n_circ, n_chord, trailing-edge waves) of the cost check: straight rings (one sector a
#: column), 5 waves (5 sectors), 4 waves, and 3 waves on a mesh it does not divide (the mirror
#: alone, the slowest solve per panel).
COST_MESHES = (
    (40, 4, 5), (80, 8, 5), (80, 16, 5), (160, 8, 5), (200, 8, 5), (240, 12, 5), (320, 8, 5),
    (400, 16, 5), (80, 8, 0), (160, 16, 0), (80, 24, 0), (320, 32, 0), (80, 8, 4), (120, 8, 3),
    (80, 8, 3), (160, 8, 3), (200, 12, 3),
)  # fmt: skip


def measured_solve(panels, waves: int) -> tuple[float, int]:
    """Best wall time (s) and tracemalloc peak (bytes) of one solve of the X-Zylo's size."""
    import tracemalloc

    geometry = RingGeometry(D_COST, L_COST, waves, 0.013 if waves else 0.0)
    seconds, _ = best_time(lambda: solve_potential(geometry, panels))
    tracemalloc.start()
    solve_potential(geometry, panels)
    peak = tracemalloc.get_traced_memory()[1]
    tracemalloc.stop()
    return seconds, peak


D_COST, L_COST = 0.097, 0.0545
#: The work counts of ringwing.aero.solver.cost.solve_work, and the fixed cost of a solve.
COST_TERMS = ("pairs", "cubes", "products", "panels", "solves")


def cost_table() -> None:
    """Estimate against measurement for every mesh of :data:`COST_MESHES`, and the fitted costs."""
    from ringwing.aero.solver import cost

    print(f"solve cost: estimate (ringwing.aero.solver.cost) vs measured; BLAS threads: 1; best of {REPEATS}")
    print(f"{'mesh':>9s} {'waves':>5s} {'sectors':>7s} {'est s':>8s} {'meas s':>8s} {'ratio':>6s} "
          f"{'est MB':>7s} {'meas MB':>7s} {'ratio':>6s}")  # fmt: skip
    rows, times, ratios_t, ratios_b = [], [], [], []
    for n_circ, n_chord, waves in COST_MESHES:
        seconds, peak = measured_solve((n_circ, n_chord), waves)
        work = cost.solve_work((n_circ, n_chord), waves)
        est = cost.estimate_solve((n_circ, n_chord), waves)
        rows.append((*(float(work[k]) for k in COST_TERMS[:-1]), 1.0))
        times.append(seconds)
        ratios_t.append(est["seconds"] / seconds)
        ratios_b.append(est["bytes"] / peak)
        print(
            f"{n_circ:>5d}x{n_chord:<3d} {waves:>5d} {work['sectors']:>7d} {est['seconds']:8.4f} "
            f"{seconds:8.4f} {ratios_t[-1]:6.2f} {est['bytes'] / 1e6:7.1f} {peak / 1e6:7.1f} "
            f"{ratios_b[-1]:6.2f}"
        )
    # least squares on the relative error (each measurement weighs the same)
    from scipy.optimize import nnls

    fit, _ = nnls(np.array(rows) / np.array(times)[:, None], np.ones(len(times)))
    print(f"estimate / measured: time {min(ratios_t):.2f} to {max(ratios_t):.2f}, "
          f"memory {min(ratios_b):.2f} to {max(ratios_b):.2f}")  # fmt: skip
    module = [getattr(cost, f"SECONDS_PER_{term.upper().rstrip('S')}") for term in COST_TERMS]
    fitted = zip(COST_TERMS, fit, module, strict=True)
    print("fitted (non-negative least squares of the relative error), s per "
          + ", ".join(f"{term[:-1]}: {f:.3g} (module {m:.3g})" for term, f, m in fitted))  # fmt: skip


def convergence(geometry: dict, panels) -> float:
    """Largest relative change of the three figures from ``panels`` to twice the panels both ways."""
    coarse = ringwing_figures(geometry, panels)
    fine = ringwing_figures(geometry, (2 * panels[0], 2 * panels[1]))
    return max(abs(coarse[k] / fine[k] - 1) for k in ("cl_alpha", "cdi_over_cl2_trefftz", "cop"))


def main() -> None:
    try:
        import aerosandbox  # noqa: F401

        have_asb = True
    except ImportError:
        have_asb = False
    print(f"default meshes (n_circ x n_chord); BLAS threads: 1; best of {REPEATS}")
    columns = ("solver", "CL_a /rad", "CDi/CL^2", "COP/l", "s/solve")
    header = f"{'geometry':22s} {'mesh':>7s} {'converged':>9s} " + " ".join(
        f"{c:>{w}s}" for c, w in zip(columns, (10, 10, 9, 7, 8), strict=True)
    )
    print(header)
    for label, geometry in GEOMETRIES.items():
        panels = default_panels(geometry["chord"] / geometry["diameter"])
        mesh = f"{panels[0]}x{panels[1]}"
        change = convergence(geometry, panels)
        ours = ringwing_figures(geometry, panels)
        dense = ringwing_dense_figures(geometry, panels)
        gap = max(
            abs(ours[k] / dense[k] - 1) for k in ("cl_alpha", "cdi_over_cl2", "cdi_over_cl2_trefftz", "cop")
        )
        print(
            f"{label:22s} {mesh:>7s} {100 * change:8.2f}% {'ringwing':>10s} {ours['cl_alpha']:10.4f} "
            f"{ours['cdi_over_cl2']:9.5f} {ours['cop']:7.4f} {ours['seconds']:8.4f}   "
            f"{ours['method']}, {ours['sectors']} sectors"
        )
        print(
            f"{'':22s} {'':7s} {'':9s} {'dense':>10s} {dense['cl_alpha']:10.4f} "
            f"{dense['cdi_over_cl2']:9.5f} {dense['cop']:7.4f} {dense['seconds']:8.4f}   "
            f"figures within {gap:.1e} of the symmetric solve, "
            f"{dense['seconds'] / ours['seconds']:.1f}x slower"
        )
        if have_asb:
            theirs = aerosandbox_figures(geometry, panels)
            print(
                f"{'':22s} {'':7s} {'':9s} {'asb 4.2.10':>10s} {theirs['cl_alpha']:10.4f} "
                f"{theirs['cdi_over_cl2']:9.5f} {theirs['cop']:7.4f} {theirs['seconds']:8.4f}"
            )
            print(
                f"{'':22s} {'':7s} {'':9s} {'ratio':>10s} {ours['cl_alpha'] / theirs['cl_alpha']:10.4f} "
                f"{ours['cdi_over_cl2'] / theirs['cdi_over_cl2']:9.4f} {ours['cop'] / theirs['cop']:7.4f} "
                f"{theirs['seconds'] / ours['seconds']:7.1f}x faster"
            )
    if not have_asb:
        print("AeroSandbox is not installed in this environment; see the module docstring.")


if __name__ == "__main__":
    import sys

    if "--cost" not in sys.argv[1:]:
        main()
    cost_table()
