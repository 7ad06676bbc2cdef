"""Version 3 of the reconstructed X-Zylo tables (``k-omega-sst@3``, ``transition-sst@3``).

Version 2 (:mod:`ringwing.aero.reconstruction`, still the default) with one
change: the separated branch's kept lift is ``R cos**2 a`` instead of ``R cos a``
(:mod:`ringwing.aero.separation`, ``branch="cos2"``).

Why.  Past 90 deg the flight core mirrors a table by front-back symmetry,
``CL(pi - a) = -CL(a)``, ``CD(pi - a) = CD(a)``
(:func:`ringwing.core.aerokernel.mirror_beyond_90`).  For the mirrored curves
to be smooth at 90 deg the normal force must be even about 90 deg and the
axial force odd, the same symmetry the mirror assumes.  Version 2's ``R cos a``
is odd: with ``R = 0.778`` (k-omega-SST) its drag slope jumps from -0.78 to
+0.78 /rad at 90 deg (a V-shaped minimum of 1.278 between maxima of 1.396 at
73 and 107 deg) and its lift curvature from ``2 R`` to ``-2 R``.  ``cos**2 a``
is the lowest power of ``cos a`` that is even about 90 deg; with it every odd
derivative of CD and every even derivative of CL vanish at 90 deg, so the
mirrored curves are infinitely differentiable (derivation in
:mod:`ringwing.aero.separation` and docs/aero.md, 'Version 3').  Nothing else
changes: below the separation onset (10 deg) the curves are version 2's to
the last digit, and the family's shape parameters are the same.

Run::

    python -m ringwing.aero.reconstruction_v3 --out src/ringwing/aero/data

to rewrite ``xzylo_k_omega_sst_v3.csv``, ``xzylo_transition_sst_v3.csv`` and
their spline coefficients.
"""

from __future__ import annotations

from pathlib import Path

from . import reconstruction as v2

#: Version of the tables this module builds.
VERSION = 3
#: The separated branch of version 3 (:data:`ringwing.aero.separation.BRANCHES`).
BRANCH = "cos2"
MODELS = v2.MODELS
GRID_DEG = v2.GRID_DEG
DATA_DIR = Path(__file__).with_name("data")
FILES = {
    f"k-omega-sst@{VERSION}": "xzylo_k_omega_sst_v3.csv",
    f"transition-sst@{VERSION}": "xzylo_transition_sst_v3.csv",
}
_V2_BRANCH_LINE = (
    "- separation from the onset over the width: slopes blend into a normal-force branch "
    "CN = CN90 sin a + R cos a\n  (+ axial friction CD0 cos a); R from CL(90 deg) = 0; second (biplane-like) "
    "lift slope."
)
_V3_BRANCH_LINE = (
    "- separation from the onset over the width: slopes blend into a normal-force branch "
    "CN = CN90 sin a + R cos^2 a\n  (+ axial friction CD0 cos a); R from CL(90 deg) = 0; second "
    "(biplane-like) lift slope.\n- version 3: R cos^2 a (even about 90 deg) replaces version 2's "
    "R cos a (odd), so that the table mirrored\n  past 90 deg is smooth there (v2: drag slope "
    "-0.78 -> +0.78 /rad at 90 deg); identical below the onset."
)


def curves(model: str, aoa, shape: dict | None = None):
    """CL, CD and COP fraction of version-3 members (see :func:`ringwing.aero.reconstruction.curves`)."""
    return v2.curves(model, aoa, shape, branch=BRANCH)


def _provenance(model: str) -> str:
    text = v2._provenance(model)
    if _V2_BRANCH_LINE not in text:  # pragma: no cover - a guard on the text both versions share
        raise RuntimeError("the version-2 provenance no longer has its separation line")
    text = text.replace(_V2_BRANCH_LINE, _V3_BRANCH_LINE)
    text = text.replace(f"version {v2.VERSION}, not CFD output", f"version {VERSION}, not CFD output")
    return text.replace("Built by ringwing.aero.reconstruction ", "Built by ringwing.aero.reconstruction_v3 ")


def table_options(model: str) -> dict:
    """Keyword arguments of :class:`~ringwing.aero.table.AeroTable` for ``model``'s version-3 table."""
    options = v2.table_options(model)
    metadata = {
        **options["metadata"],
        "generator": "python -m ringwing.aero.reconstruction_v3",
        "table_version": str(VERSION),
        "separated_branch": "CN = CN90 sin a + R cos^2 a",
    }
    return {**options, "name": f"{model}@{VERSION}", "provenance": _provenance(model), "metadata": metadata}


def build_tables(shape: dict | None = None) -> dict:
    """The two version-3 tables (nominal member by default), keyed by versioned name."""
    return v2.tables_of(curves, table_options, shape)


def write_tables(directory=DATA_DIR) -> list[Path]:
    """Write the version-3 tables as CSV files into ``directory``; return the paths."""
    from .table import write_table_files

    return write_table_files(build_tables(), FILES, directory)


def main(argv=None) -> int:
    """``python -m ringwing.aero.reconstruction_v3 --out DIR``: rebuild the tables into DIR."""
    from .table import rebuild_main

    return rebuild_main(write_tables, "the version-3 X-Zylo tables", argv)


if __name__ == "__main__":  # pragma: no cover
    raise SystemExit(main())
