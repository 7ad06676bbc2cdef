"""What a vortex-lattice solve costs, before it starts: memory and time from the panel counts.

:func:`estimate_solve` counts the work of :func:`~ringwing.aero.solver.solve_ring`'s symmetric
solve (:mod:`.lattice`) for a mesh and a number of trailing-edge waves, and turns it into bytes
and seconds with costs measured by ``benchmarks/vlm.py`` (which prints the estimate beside the
measured solve for a dozen meshes); :func:`check_work` refuses, before anything is allocated, a
mesh that cannot resolve the waves or whose solve exceeds :data:`MAX_SOLVE_SECONDS` or the memory.

The work of one solve with ``S`` identical sectors (``S = gcd(k, n_circ)`` for ``k`` waves, ``S =
n_circ`` for a straight ring) of ``w = n_circ / S`` columns:

* **Biot-Savart evaluations**: the control points and the bound midpoints of the first
  ``ceil(w / 2)`` columns of sector 0 (all ``w`` for ``w = 1``), ``P = ceil(w / 2) n_chord``
  points each, against the ``(n_circ + 1) n_chord`` node points: ``2 P (n_circ + 1) n_chord``
  pairs;
* **linear solves**: with ``S >= 2`` one real and one complex system of ``R = w n_chord``
  unknowns (the Fourier modes 0 and 1; a complex LU costs about four real ones), with ``S = 1``
  (the mirror alone) two real systems of ``R = ceil(n_circ / 2) n_chord``: counted in ``R^3``;
* **memory**: the larger of the rows of the system with its mode blocks, ``8 (R N + 5 R^2)``
  bytes (``N = n_circ n_chord``), and the unit velocities at the bound midpoints, ``8 (3 P N +
  4 S N)``, above a fixed :data:`WORK_BYTES` (the work arrays of the point chunks, the lattice).
"""

from __future__ import annotations

import math

from ..._system import format_bytes, format_duration
from ...errors import InputError
from .geometry import PANELS_PER_WAVE

#: Measured by ``benchmarks/vlm.py --cost`` (one BLAS thread, this project's shared 2-core
#: machine, 2026-12-21; non-negative least squares of the relative error over 17 meshes from 40x4
#: to 400x16, straight and with 3, 4 and 5 waves): seconds per Biot-Savart pair (a point against a
#: node point: a bound segment and an axial filament), per ``R^3`` of the linear solves, per
#: multiply-add of the velocity product, per panel (the lattice, the forces, the Trefftz drag) and
#: per solve.  Estimate over measured: 0.47 to 2.2 in time (1.0 to 1.2 from 0.05 s up), 1.0 to 1.4
#: in memory from 4 MB up (the fixed 3 MB overstates the smallest meshes).
SECONDS_PER_PAIR = 5.5e-8
SECONDS_PER_CUBE = 6.8e-11
SECONDS_PER_PRODUCT = 2.3e-10
SECONDS_PER_PANEL = 2.4e-6
SECONDS_PER_SOLVE = 2.8e-3
#: Fixed memory of a solve, bytes (the point chunks' work arrays: 16,000 elements in about 20
#: arrays, and the lattice).
WORK_BYTES = 3_000_000
#: Longest solving a command starts, s: one ``aero solve``, or the solves of a study's geometries
#: on this machine (a larger one is refused, with the fix in the message).
MAX_SOLVE_SECONDS = 300.0
#: Solving estimated to take longer than this is announced in one line before it starts, s.
NOTICE_SECONDS = 10.0


class LongRunNotice(UserWarning):
    """Solving that will take a while (more than :data:`NOTICE_SECONDS`): its estimate, before it starts."""


def sectors_of(n_circ: int, te_waves: int) -> int:
    """Identical sectors of an ``n_circ``-panel lattice of a ring with ``te_waves`` waves."""
    return n_circ if te_waves == 0 else math.gcd(int(te_waves), n_circ)


def solve_work(panels, te_waves: int = 0) -> dict:
    """The work of one symmetric solve (the module docstring): pairs, ``R^3`` and bytes."""
    n_circ, n_chord = int(panels[0]), int(panels[1])
    n = n_circ * n_chord
    sectors = sectors_of(n_circ, te_waves)
    width = n_circ // sectors
    half = (width + 1) // 2 if width > 1 else 1
    points = half * n_chord
    unknowns = width * n_chord if sectors >= 2 else (n_circ + 1) // 2 * n_chord
    cubes = (5 if sectors >= 2 else 2) * unknowns**3
    pairs = 2 * points * (n_circ + 1) * n_chord
    # the velocities at the bound midpoints of every rolled set of circulations: one product of
    # (3 P, N) by (N, 2 S) sets (4 S with the mirror images)
    products = 3 * points * n * (4 if width > 1 else 2) * sectors
    solve_bytes = 8 * (unknowns * n + 5 * unknowns**2)
    velocity_bytes = 8 * (3 * points * n + 4 * sectors * n)
    return {
        "panels": n,
        "sectors": sectors,
        "pairs": pairs,
        "cubes": cubes,
        "products": products,
        "bytes": WORK_BYTES + max(solve_bytes, velocity_bytes),
    }


def estimate_solve(panels, te_waves: int = 0) -> dict:
    """Memory (bytes) and time (s) of one solve of ``panels = (n_circ, n_chord)`` with ``te_waves`` waves.

    Returns
    -------
    dict
        ``bytes``, ``seconds``, ``panels`` (their number) and ``sectors``; accuracy as measured by
        ``benchmarks/vlm.py`` (docs/solver.md).
    """
    work = solve_work(panels, te_waves)
    seconds = (
        SECONDS_PER_PAIR * work["pairs"]
        + SECONDS_PER_CUBE * work["cubes"]
        + SECONDS_PER_PRODUCT * work["products"]
        + SECONDS_PER_PANEL * work["panels"]
        + SECONDS_PER_SOLVE
    )
    return {"bytes": work["bytes"], "seconds": seconds, "panels": work["panels"], "sectors": work["sectors"]}


def check_work(panels, te_waves: int, *, default_mesh: str, available=None) -> dict:
    """Refuse a mesh that cannot resolve the waves, or whose solve would not fit, before solving.

    Parameters
    ----------
    panels : (int, int)
        ``(n_circ, n_chord)``.
    te_waves : int
        Trailing-edge waves (:data:`PANELS_PER_WAVE` panels around the ring each).
    default_mesh : str
        The converged default, for the message (``"80,8"``).
    available : int, optional
        Bytes available (None: unknown, memory not checked).

    Returns
    -------
    dict
        :func:`estimate_solve` of the mesh.

    Raises
    ------
    InputError
        On ``panels``: too few around the ring for the waves, or more memory than ``available``
        or more than :data:`MAX_SOLVE_SECONDS`, with the estimate and the fix.
    """
    n_circ, n_chord = panels
    if te_waves and n_circ < PANELS_PER_WAVE * te_waves:
        raise InputError(
            "panels",
            f"{n_circ} panels around the ring cannot resolve {te_waves} trailing-edge waves; "
            f"give at least {PANELS_PER_WAVE * te_waves} ({PANELS_PER_WAVE} per wave)",
            value=panels,
        )
    need = estimate_solve(panels, te_waves)
    fits = available is None or need["bytes"] <= available
    if not fits or need["seconds"] > MAX_SOLVE_SECONDS:
        have = "" if fits else f", but {format_bytes(available)} are available"
        raise InputError(
            "panels",
            f"{n_circ}x{n_chord} panels need about {format_bytes(need['bytes'])} and "
            f"{format_duration(need['seconds'])}{have} (at most {format_duration(MAX_SOLVE_SECONDS)}); "
            f"give fewer panels (the default {default_mesh} is converged to 0.5 %)",
            value=panels,
        )
    return need


__all__ = [
    "MAX_SOLVE_SECONDS",
    "NOTICE_SECONDS",
    "LongRunNotice",
    "check_work",
    "estimate_solve",
    "solve_work",
]
