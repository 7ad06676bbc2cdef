"""``solve_ring``: geometry in, :class:`RingSolution` out, cached by geometry and mesh."""

from __future__ import annotations

import functools
import math
import time
import warnings

from ..._system import format_duration
from ...errors import InputError
from ...parameters import RANGES
from ..base import NU_AIR
from . import cost
from .cost import MAX_SOLVE_SECONDS, LongRunNotice, check_work, estimate_solve
from .forces import force_and_moment, trefftz_drag
from .geometry import PANELS_PER_WAVE, RingGeometry, build_lattice
from .lattice import bound_velocities, solve_dense, solve_mirror, solve_sectors
from .solution import PotentialSolution, RingSolution
from .viscous import CORRELATIONS, friction_drag

#: Default mesh ``(n_circ, n_chord)`` of rings up to ``lam = l/d = 0.75`` (the X-Zylo: 0.56): lift
#: slope, induced drag and COP within 0.5 % of twice the panels both ways (docs/solver.md,
#: tests/test_vlm_convergence.py).
DEFAULT_PANELS = (80, 8)
_DEFAULT_MESH = f"{DEFAULT_PANELS[0]},{DEFAULT_PANELS[1]}"
#: Above this aspect ratio the chordwise panels grow with ``lam`` (the COP converges with them).
_LAM_PER_8_CHORDWISE = 0.75
#: Digits kept of the lengths (m) and the camber in the cache key (0.1 micrometre).
_KEY_DIGITS = 7
#: Solved geometries kept.
CACHE_SIZE = 128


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
    from ..._system import available_memory

    need = check_work(
        (n_circ, n_chord), geometry.te_waves, default_mesh=_DEFAULT_MESH, available=available_memory()
    )
    if need["seconds"] > cost.NOTICE_SECONDS:
        warnings.warn(
            LongRunNotice(
                f"solving {n_circ}x{n_chord} panels takes about {format_duration(need['seconds'])} "
                "(benchmarks/vlm.py; fewer panels are faster)"
            ),
            stacklevel=2,
        )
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


# the cost model lives in .cost; its estimate and cap stay importable from here
__all__ = ["DEFAULT_PANELS", "MAX_SOLVE_SECONDS", "clear_cache", "default_panels", "estimate_solve",
           "solve_potential", "solve_ring"]  # fmt: skip
