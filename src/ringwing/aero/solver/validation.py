"""Measured annular-wing data (``data/validation/annular_wings.csv``) beside the solver.

The file lists values as read from their sources, with the source's aspect
ratio and reference area and their conversion to the paper's ``lam = l/d``
and ``S = d l`` (its header says where every number comes from).  Here the
lift slope of each wing is the least-squares line through its points
(they lie in the linear range, -4.5 to +9 deg), and the solver is run on
the same ``lam`` (at the X-Zylo's diameter: the potential flow depends on ``lam`` only; a
thin ring: the measured wings have Clark-Y sections of about 12 % thickness, so a few per
cent of difference is expected).
"""

from __future__ import annotations

import csv
from pathlib import Path

import numpy as np

from .solve import solve_ring

DATA_FILE = Path(__file__).resolve().parents[1] / "data" / "validation" / "annular_wings.csv"
#: Diameter of the rings solved beside the measured wings, m (the X-Zylo's).
COMPARE_DIAMETER = 0.097


def load_annular_wings(path=DATA_FILE) -> list[dict]:
    """Rows of the validation file as dicts (numbers converted to float)."""
    with open(path, encoding="utf-8") as handle:
        rows = list(csv.DictReader(line for line in handle if not line.startswith("#")))
    for row in rows:
        for key in ("lambda_l_over_d", "to_dl_factor", "aoa_deg", "value", "value_on_dl"):
            row[key] = float(row[key])
    return rows


def measured_lift_slopes(rows=None) -> list[dict]:
    """Lift slope (1/rad, on ``d l``) of each measured wing: a straight line through its CL points."""
    rows = load_annular_wings() if rows is None else rows
    groups: dict[tuple, list[dict]] = {}
    for row in rows:
        if row["quantity"] == "cl":
            groups.setdefault((row["source"], row["lambda_l_over_d"]), []).append(row)
    out = []
    for (source, lam), points in groups.items():
        a = np.radians([p["aoa_deg"] for p in points])
        cl = np.array([p["value_on_dl"] for p in points])
        out.append(
            {
                "source": source,
                "location": points[0]["location"],
                "section": points[0]["section"],
                "aspect_ratio_printed": points[0]["aspect_ratio_printed"],
                "lambda_l_over_d": lam,
                "points": len(points),
                "cl_alpha_per_rad": float(np.polyfit(a, cl, 1)[0]),
            }
        )
    return sorted(out, key=lambda r: (r["source"], r["lambda_l_over_d"]))


def compare(panels=(64, 8)) -> list[dict]:
    """Each measured lift slope beside the solver's lift slope and COP for the same ``lam``."""
    out = []
    for row in measured_lift_slopes():
        # the potential flow depends on lam only: the X-Zylo's diameter at the wing's lam keeps the
        # ring inside the ranges of ringwing.parameters.RANGES (the tunnel models' chords reach 0.7 m)
        solution = solve_ring(COMPARE_DIAMETER, COMPARE_DIAMETER * row["lambda_l_over_d"], panels=panels)
        out.append(
            {
                **row,
                "solver_cl_alpha_per_rad": solution.cl_alpha_per_rad,
                "solver_over_measured": solution.cl_alpha_per_rad / row["cl_alpha_per_rad"],
                "solver_cop_over_chord": solution.cop_over_chord,
                "measured_cop_over_chord": float("nan"),  # the moment reference of TN 4117 is unknown here
            }
        )
    return out
