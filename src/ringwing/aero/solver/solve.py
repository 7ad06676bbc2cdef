"""``solve_ring``: geometry in, :class:`RingSolution` out, cached by geometry and mesh."""

from __future__ import annotations

import functools
import math
import time

from ...errors import InputError
from ...parameters import RANGES
from ..base import NU_AIR
from .forces import force_and_moment, trefftz_drag
from .geometry import PANELS_PER_WAVE, RingGeometry, build_lattice
from .lattice import bound_velocities, solve_dense, solve_mirror, solve_sectors
from .solution import PotentialSolution, RingSolution
from .viscous import CORRELATIONS, friction_drag

#: Default mesh ``(n_circ, n_chord)`` of rings up to ``lam = l/d = 0.75`` (the X-Zylo: 0.56): lift
#: slope, induced drag and COP within 0.5 % of twice the panels both ways (docs/solver.md,
#: tests/test_vlm_convergence.py).
DEFAULT_PANELS = (80, 8)
#: Above this aspect ratio the chordwise panels grow with ``lam`` (the COP converges with them).
_LAM_PER_8_CHORDWISE = 0.75
#: Digits kept of the lengths (m) and the camber in the cache key (0.1 micrometre).
_KEY_DIGITS = 7
#: Solved geometries kept.
CACHE_SIZE = 128
#: What a solve of ``N = n_circ * n_chord`` panels costs, for :func:`estimate_solve`: at most
#: ``8 N^2`` bytes (a dense influence matrix; measured with tracemalloc: 3.2 N^2 at 5120 panels,
#: the X-Zylo's 5 waves) and ``1e-7 N^2`` s (measured on this project's 2-core machine: 1.0 s at
#: 5120 panels, 0.3 s at 640 with the waves; taken 2.5 times as long).
BYTES_PER_PANEL_PAIR = 8.0
SECONDS_PER_PANEL_PAIR = 1e-7
#: Longest solve :func:`solve_ring` starts, s (a larger mesh is refused, with the fix in the message).
MAX_SOLVE_SECONDS = 300.0


def estimate_solve(panels) -> dict:
    """Memory (bytes) and time (s) a solve of ``panels = (n_circ, n_chord)`` takes, an upper bound."""
    n = int(panels[0]) * int(panels[1])
    return {"bytes": BYTES_PER_PANEL_PAIR * n * n, "seconds": SECONDS_PER_PANEL_PAIR * n * n, "panels": n}


def _check_work(panels, te_waves: int) -> None:
    """Refuse a mesh that cannot resolve the waves, or whose solve would not fit, before solving."""
    from ..._system import available_memory

    n_circ, n_chord = panels
    if te_waves and n_circ < PANELS_PER_WAVE * te_waves:
        raise InputError(
            "panels",
            f"{n_circ} panels around the ring cannot resolve {te_waves} trailing-edge waves; "
            f"give at least {PANELS_PER_WAVE * te_waves} ({PANELS_PER_WAVE} per wave)",
            value=panels,
        )
    need = estimate_solve(panels)
    available = available_memory()
    fits = available is None or need["bytes"] <= available
    if not fits or need["seconds"] > MAX_SOLVE_SECONDS:
        have = "" if fits else f", but {available / 2**30:.1f} GiB are available"
        raise InputError(
            "panels",
            f"{n_circ}x{n_chord} panels need about {need['bytes'] / 2**30:.1f} GiB and "
            f"{need['seconds']:.0f} s{have} (at most {MAX_SOLVE_SECONDS:.0f} s); give fewer panels "
            f"(the default {DEFAULT_PANELS[0]},{DEFAULT_PANELS[1]} is converged to 0.5 %)",
            value=panels,
        )


def default_panels(lam: float, te_waves: int = 0) -> tuple[int, int]:
    """The mesh used when none is given: :data:`DEFAULT_PANELS`, more panels where the ring needs them.

    More chordwise panels for long rings (``lam > 0.75``) and, above 20 trailing-edge waves, the
    :data:`PANELS_PER_WAVE` panels around the ring each wave needs (the rule a given mesh is held
    to, :func:`check_work`): a study's rings, which no one gives a mesh, are always resolved.
    """
    n_chord = max(DEFAULT_PANELS[1], math.ceil(DEFAULT_PANELS[1] * lam / _LAM_PER_8_CHORDWISE - 1e-9))
    return max(DEFAULT_PANELS[0], PANELS_PER_WAVE * int(te_waves)), n_chord


def solve_potential(
    geometry: RingGeometry, panels=DEFAULT_PANELS, *, symmetric: bool = True
) -> PotentialSolution:
    """Solve the vortex lattice of ``geometry`` (no cache; see :func:`solve_ring`).

    With ``symmetric`` (default) the solve uses the ring's symmetries
    (:mod:`.lattice`): ``S = geometry.symmetry(n_circ)`` identical sectors,
    ``S >= 2``, by the Fourier modes 0 and 1 over the sectors, else by the
    mirror alone; ``symmetric=False`` evaluates every influence row and
    solves the dense system (the reference, equal to round-off).
    """
    n_circ, n_chord = _check_panels(panels)
    start = time.perf_counter()
    lattice = build_lattice(geometry, n_circ, n_chord)
    if not (symmetric and geometry.mirror_symmetric):
        sectors, method = 1, "dense"
        circulations = solve_dense(lattice)
        induced = bound_velocities(lattice, 1, circulations, mirror=False)
    else:
        sectors = geometry.symmetry(n_circ)
        if sectors >= 2:
            method, circulations = "sectors", solve_sectors(lattice, sectors)
        else:
            method, circulations = "mirror", solve_mirror(lattice)
        induced = bound_velocities(lattice, sectors, circulations)
    force, moment = force_and_moment(lattice, circulations, induced)
    drag = trefftz_drag(lattice, circulations)
    seconds = time.perf_counter() - start
    return PotentialSolution(
        geometry, (n_circ, n_chord), sectors, circulations, force, moment, drag, seconds, method
    )


def _check_panels(panels) -> tuple[int, int]:
    try:
        n_circ, n_chord = (int(p) for p in panels)
    except (TypeError, ValueError):
        raise InputError(
            "panels", f"{panels!r} is not allowed; (n_circ, n_chord) integers are required", value=panels
        ) from None
    if n_circ != panels[0] or n_chord != panels[1] or n_circ < 8 or n_chord < 1:
        raise InputError(
            "panels",
            f"{panels!r} is not allowed; integers n_circ >= 8, n_chord >= 1 are required",
            value=panels,
        )
    return n_circ, n_chord


@functools.lru_cache(maxsize=CACHE_SIZE)
def _cached_potential(key: tuple) -> PotentialSolution:
    diameter, chord, te_waves, te_amplitude, camber, camber_position, n_circ, n_chord = key
    geometry = RingGeometry(diameter, chord, te_waves, te_amplitude, camber, camber_position)
    return solve_potential(geometry, (n_circ, n_chord))


def solve_ring(
    diameter: float,
    chord: float,
    *,
    te_waves: int = 0,
    te_amplitude: float = 0.0,
    camber: float = 0.0,
    camber_position: float = 0.5,
    speed: float = 17.35,
    nu: float = NU_AIR,
    friction: str = "laminar",
    panels=None,
    cache: bool = True,
) -> RingSolution:
    """Aerodynamics of a thin, non-spinning ring wing from its geometry (vortex-lattice method).

    Parameters
    ----------
    diameter : float
        Ring diameter ``d`` (m); the wall is its mean surface (thickness ignored).
    chord : float
        Mean chord ``l`` (m).
    te_waves : int, optional
        Number of sinusoidal trailing-edge waves (the X-Zylo: 5).
    te_amplitude : float, optional
        Crest-to-trough height of the waves (m; the X-Zylo: 0.013, chord 48 to 61 mm).
    camber, camber_position : float, optional
        NACA four-digit mean line: maximum camber (fraction of the chord,
        positive outwards) and its chord position.
    speed : float, optional
        Airspeed (m/s) of the skin friction's Reynolds number (default the
        paper's CFD inflow, 17.35 m/s); the potential flow does not depend on it.
    nu : float, optional
        Kinematic viscosity (m^2/s).
    friction : str, optional
        Skin-friction correlation: ``"laminar"`` (Blasius, default),
        ``"turbulent"``, ``"turbulent-schlichting"`` or ``"transitional"``.
    panels : (int, int), optional
        ``(n_circ, n_chord)``; default :func:`default_panels` (80 x 8 up to
        ``lam = 0.75``, converged to 0.5 %).
    cache : bool, optional
        Reuse a solved lattice of the same (rounded) geometry and mesh.

    Returns
    -------
    RingSolution
        ``cl_alpha_per_rad``, ``cdi_over_cl2``, ``cop_over_chord``,
        ``panels``, ``seconds``; coefficients at any angle; ``table()``.

    Examples
    --------
    >>> from ringwing.aero import solve_ring
    >>> xzylo = solve_ring(0.097, 0.0545, te_waves=5, te_amplitude=0.013)
    >>> table = xzylo.table()      # flies with ringwing.simulate(..., aero=table)
    """
    if friction not in CORRELATIONS:
        raise InputError("friction", f"{friction!r} is not allowed; one of {', '.join(CORRELATIONS)}")
    RANGES["speed"].check(speed)  # the incompressible model's airspeeds, as for simulate
    geometry = RingGeometry(
        float(diameter),
        float(chord),
        int(te_waves),
        float(te_amplitude),
        float(camber),
        float(camber_position),
    )
    if panels is None:
        panels = default_panels(geometry.aspect_ratio, geometry.te_waves)
    n_circ, n_chord = _check_panels(panels)
    _check_work((n_circ, n_chord), geometry.te_waves)
    if cache:
        key = (
            *(round(v, _KEY_DIGITS) for v in (geometry.diameter, geometry.chord)),
            geometry.te_waves,
            round(geometry.te_amplitude, _KEY_DIGITS),
            round(geometry.camber, _KEY_DIGITS),
            round(geometry.camber_position, _KEY_DIGITS),
            n_circ,
            n_chord,
        )
        potential = _cached_potential(key)
    else:
        potential = solve_potential(geometry, (n_circ, n_chord))
    cd0 = friction_drag(potential.geometry, float(speed), float(nu), friction)
    return RingSolution(potential, float(speed), float(nu), friction, cd0)


def clear_cache() -> None:
    """Forget the solved geometries."""
    _cached_potential.cache_clear()
