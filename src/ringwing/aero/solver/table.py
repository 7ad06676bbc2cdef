"""The solver's flyable table: potential flow below the separation, models above and around it."""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np

from .. import separation
from ..reconstruction import GRID_DEG

if TYPE_CHECKING:  # the solution's own .table() imports this module: no import back at run time
    from .solution import RingSolution

#: Separated branch of the solver's tables: onset, width (deg) and CN90, the version-2 X-Zylo
#: values (docs/aero.md; assumptions for any other ring).
SEPARATION_DEFAULTS = {"onset_deg": 10.0, "width_deg": 6.0, "cn90": 1.2, "cop90": 0.5}

#: Version of the solver's table design (in every table's header).
TABLE_VERSION = 1


def attached_curves(solution: RingSolution):
    """Attached lift and drag of the solution as :class:`ringwing.aero.separation.Curve` objects."""
    lift = separation.Curve(solution.cl, solution.cl_slope)
    drag = separation.Curve(solution.cd, solution.cd_induced_slope)
    return lift, drag


def _provenance(solution: RingSolution, options: dict, kept: float | None) -> str:
    g = solution.geometry
    n_circ, n_chord = solution.panels
    lines = [
        "ringwing.aero.solve_ring: vortex lattice of a thin, NON-SPINNING ring (not CFD, not measured).",
        f"- geometry: d = {g.diameter:g} m, mean chord l = {g.chord:g} m (lam = l/d = {g.aspect_ratio:.5g}),"
        f" {g.te_waves} trailing-edge waves of height {g.te_amplitude:g} m, camber {g.camber:g} at"
        f" {g.camber_position:g}; thickness ignored.",
        f"- POTENTIAL FLOW (vortex lattice, {n_circ} x {n_chord} panels, wake along the axis): CL,"
        " induced drag (Trefftz plane) and COP in attached flow;"
        f" CL_alpha {solution.cl_alpha_per_rad:.4f} /rad, CDi/CL^2 {solution.cdi_over_cl2:.5f},"
        f" COP {100 * solution.cop_over_chord:.2f} % of l at small AoA.",
        f"- MODEL, skin friction: flat plate '{solution.friction}' at Re = {solution.reynolds_number:.4g}"
        f" (V = {solution.speed:g} m/s, nu = {solution.nu:.4g} m^2/s) on both sides of the wall:"
        f" CD0 = {solution.cd0:.5f} on d*l, the same at every AoA and speed.",
    ]
    if kept is not None:
        lines += [
            f"- MODEL, separation (ringwing.aero.separation): from {options['onset_deg']:g} deg over"
            f" {options['width_deg']:g} deg the slopes blend into CN = CN90 sin a + R cos a with"
            f" CN90 = {options['cn90']:g}, R = {kept:.4f} from CL(90 deg) = 0, plus axial friction CD0 cos a;"
            " the defaults are the X-Zylo v2 table's assumptions, not a result of the lattice.",
            f"- MODEL, COP above the onset: blends to a separated COP running linearly to"
            f" {options['cop90']:g} of the chord at 90 deg.",
        ]
    else:
        lines.append("- no separation model: potential flow at every angle (unphysical above about 10 deg).")
    lines.append("- spin: none (no spin correction; the paper's CFD was non-spinning too).")
    return "\n".join(lines)


def build_table(
    solution: RingSolution,
    *,
    separation_model: bool = True,
    name: str | None = None,
    grid_deg=None,
    **options,
):
    """The solution as an :class:`~ringwing.aero.table.AeroTable` covering 0 to 90 deg.

    Parameters
    ----------
    solution : RingSolution
    separation_model : bool
        Continue the potential-flow curves with the separated branch of
        :mod:`ringwing.aero.separation` (default).  Without it the table is
        potential flow up to 90 deg.
    name : str, optional
        Table name; default ``"vlm[d=...,l=...,...]"``.
    grid_deg : array_like, optional
        Angles (deg) from 0 to 90; default the version-2 tables' 69 nodes.
    **options
        ``onset_deg``, ``width_deg``, ``cn90``, ``cop90``
        (:data:`~ringwing.aero.solver.solution.SEPARATION_DEFAULTS`).

    Returns
    -------
    AeroTable
    """
    from ..table import AeroTable

    unknown = sorted(set(options) - set(SEPARATION_DEFAULTS))
    if unknown:
        raise ValueError(f"options: unknown {', '.join(unknown)}; allowed: {', '.join(SEPARATION_DEFAULTS)}")
    options = {**SEPARATION_DEFAULTS, **options}
    grid = np.deg2rad(np.asarray(GRID_DEG if grid_deg is None else grid_deg, dtype=np.float64))
    if abs(grid[0]) > 1e-12 or abs(grid[-1] - math.pi / 2) > 1e-12:
        raise ValueError("grid_deg: the table must run from 0 to 90 deg")
    lift, drag = attached_curves(solution)
    kept = None
    if separation_model:
        onset, width = math.radians(options["onset_deg"]), math.radians(options["width_deg"])
        cl, cd, r = separation.lift_drag(
            grid, onset, width, cl_attached=lift, cd_attached=drag, cn90=options["cn90"], cd0=solution.cd0
        )
        cl, cd, kept = cl[0], cd[0], float(r[0, 0])
        cop = separation.blend_cop(grid, onset, width, solution.cop_fraction, options["cop90"])
    else:
        cl, cd, cop = lift.value(grid), drag.value(grid), solution.cop_fraction(grid)
    g = solution.geometry
    n_circ, n_chord = solution.panels
    if name is None:
        name = (
            f"vlm[d={g.diameter:g},l={g.chord:g},waves={g.te_waves},h={g.te_amplitude:g},"
            f"camber={g.camber:g},{solution.friction}]"
        )
    metadata = {
        "generator": "ringwing.aero.solve_ring",
        "solver_table_version": str(TABLE_VERSION),
        "diameter_m": f"{g.diameter:.10g}",
        "te_waves": str(g.te_waves),
        "te_amplitude_m": f"{g.te_amplitude:.10g}",
        "camber": f"{g.camber:.10g}",
        "camber_position": f"{g.camber_position:.10g}",
        "panels": f"{n_circ} {n_chord}",
        "kinematic_viscosity_m2_s": f"{solution.nu:.10g}",
        "skin_friction": solution.friction,
        "separation_model": "yes" if separation_model else "no",
        **({f"separation_{k}": f"{v:.10g}" for k, v in options.items()} if separation_model else {}),
    }
    return AeroTable(
        grid,
        cl,
        cd,
        np.clip(cop, 0.0, 1.0),
        name=name,
        reference_area=solution.reference_area,
        reference_length=solution.reference_length,
        reynolds_number=solution.reynolds_number,
        reference_velocity=solution.speed,
        turbulence_model="none (inviscid vortex lattice + flat-plate skin friction)",
        provenance=_provenance(solution, options, kept),
        metadata=metadata,
    )
