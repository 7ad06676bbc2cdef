"""The ring's mean surface and its vortex lattice.

Frame: the ring axis is ``x`` (leading edge at ``x = 0``, flow towards +x),
a point of the mean surface at angle ``theta`` around the axis and chord
fraction ``s`` is ``(s c(theta), R cos theta, R sin theta)`` with ``R = d/2``.
The angle of attack turns the free stream in the x-z plane,
``V = (cos a, 0, sin a)``, so lift points along +z at small angles.

* **Thickness is ignored**: the wall is its mean surface, a cylinder of the
  outer diameter ``d`` (the paper's reference length of eq:liftRibnerPIVKO);
  the X-Zylo's 1 mm wall is 1 % of its diameter.
* **Chord** ``c(theta) = l + h/2 cos(k theta)``: ``k`` trailing-edge waves of
  height ``h`` (crest to trough) about the mean chord ``l``.  The X-Zylo has
  5 waves between 48 and 61 mm (fig:GeometryXZylo: "5 full sine waves with
  amplitude 13 mm", i.e. crest to trough, since 61 - 48 = 13), ``l`` =
  54.5 mm.  The leading edge is straight (a circle).
* **Camber** (optional): a NACA four-digit mean line of maximum camber
  ``f`` (fraction of the local chord) at ``p``, displaced *outwards*
  (positive) or inwards (negative) from the cylinder.  It enters the flow
  tangency condition as the mean-line slope (thin-aerofoil theory: the
  lattice stays on the cylinder, the normal tilts by ``dz/dx``).

The lattice: ``n_circ`` panels around (uniform in ``theta``) times
``n_chord`` along the local chord (uniform in ``s``); panel corners lie on
the surface and its straight edges are chords of the circle.  Each panel
carries a horseshoe vortex: a bound segment on its quarter-chord line and
two legs along the panel's side lines to the trailing edge, then straight
downstream along the ring axis to infinity.  The control point is at the
panel's three-quarter chord, on the panel (the 1/4-3/4 rule, exact for the
flat plate in two dimensions: Katz and Plotkin, section 12.1).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ...errors import InputError
from ...parameters import RANGES


def naca_camber_slope(s, camber: float, position: float):
    """Slope ``dz/dx`` of the NACA four-digit mean line at chord fractions ``s``.

    ``z = f/p**2 (2 p s - s**2)`` ahead of ``p`` and ``f/(1-p)**2 ((1 - 2p) +
    2 p s - s**2)`` behind it (Abbott and von Doenhoff, *Theory of Wing
    Sections*, section 6.4), so ``dz/dx = 2 f/p**2 (p - s)`` and
    ``2 f/(1-p)**2 (p - s)``.
    """
    s = np.asarray(s, dtype=np.float64)
    front = 2.0 * camber / position**2 * (position - s)
    back = 2.0 * camber / (1.0 - position) ** 2 * (position - s)
    return np.where(s < position, front, back)


#: The diameters, mean chords, waves and wave heights the solver takes: the one range of each
#: quantity (:data:`ringwing.parameters.RANGES`, shared with :class:`~ringwing.Ring` and the
#: geometry studies; docs/validity.md).
GEOMETRY_RANGES = {name: RANGES[name] for name in ("diameter", "chord", "te_waves", "te_amplitude", "camber")}
#: Most trailing-edge waves (a wave needs :data:`PANELS_PER_WAVE` panels around the ring).
MAX_TE_WAVES = int(RANGES["te_waves"].high)
#: Panels around the ring each trailing-edge wave needs to be resolved.
PANELS_PER_WAVE = 4


@dataclass(frozen=True)
class RingGeometry:
    """A thin ring wing: diameter, chord around the circumference and camber.

    Parameters
    ----------
    diameter : float
        Diameter ``d`` of the (thin) wall, m.
    chord : float
        Mean chord ``l``, m.
    te_waves : int
        Number ``k`` of sinusoidal trailing-edge waves (0: straight).
    te_amplitude : float
        Crest-to-trough height ``h`` of the trailing-edge waves, m
        (``< 2 l``).
    camber : float
        Maximum camber as a fraction of the chord; positive bulges outwards.
    camber_position : float
        Chord fraction of the maximum camber (0 < p < 1).
    """

    diameter: float
    chord: float
    te_waves: int = 0
    te_amplitude: float = 0.0
    camber: float = 0.0
    camber_position: float = 0.5

    def __post_init__(self):
        for name in ("diameter", "chord"):
            value = getattr(self, name)
            if not isinstance(value, int | float):
                raise InputError(name, f"{value!r} is not allowed; a number in m is required", value=value)
            GEOMETRY_RANGES[name].check(value)
        if isinstance(self.te_waves, bool) or not isinstance(self.te_waves, int):
            raise InputError(
                "te_waves",
                f"{self.te_waves!r} is not allowed; a whole number is required",
                value=self.te_waves,
            )
        GEOMETRY_RANGES["te_waves"].check(self.te_waves)
        GEOMETRY_RANGES["te_amplitude"].check(self.te_amplitude)
        if not self.te_amplitude < 2 * self.chord:
            raise InputError(
                "te_amplitude",
                f"{self.te_amplitude!r} m is not allowed; 0 <= h < 2 * chord "
                f"({2 * self.chord!r} m) is required (crest-to-trough height)",
                value=self.te_amplitude,
            )
        if self.te_amplitude > 0 and self.te_waves == 0:
            raise InputError("te_amplitude", "a wave height needs te_waves >= 1", value=self.te_amplitude)
        GEOMETRY_RANGES["camber"].check(self.camber)
        if not (0 < self.camber_position < 1):
            raise InputError(
                "camber_position",
                f"{self.camber_position!r} is not allowed; 0 < p < 1",
                value=self.camber_position,
            )

    @property
    def radius(self) -> float:
        """Radius ``R = d/2`` of the mean surface, m."""
        return 0.5 * self.diameter

    @property
    def aspect_ratio(self) -> float:
        """The paper's aspect ratio ``lam = l/d``."""
        return self.chord / self.diameter

    @property
    def reference_area(self) -> float:
        """Reference area ``S = d l`` (eq:liftRibnerPIVKO), m^2."""
        return self.diameter * self.chord

    def chord_at(self, theta):
        """Local chord ``c(theta) = l + h/2 cos(k theta)``, m."""
        return self.chord + 0.5 * self.te_amplitude * np.cos(self.te_waves * np.asarray(theta))

    def symmetry(self, n_circ: int) -> int:
        """Number of identical sectors of an ``n_circ``-panel lattice (the solver uses the symmetry)."""
        if self.te_waves == 0 or self.te_amplitude == 0:
            return n_circ
        return math.gcd(self.te_waves, n_circ)

    @property
    def mirror_symmetric(self) -> bool:
        """Symmetric under ``theta -> -theta`` (the solver uses it).

        True for every ring of the family: the chord law is even in
        ``theta`` and the camber axisymmetric.
        """
        return True


@dataclass(frozen=True)
class Lattice:
    """The horseshoe-vortex lattice of a :class:`RingGeometry` (arrays in metres).

    Panels are indexed ``(i, j)``: ``i`` chordwise (0 at the leading edge),
    ``j`` around the ring; flattened index ``j * n_chord + i``.

    Attributes
    ----------
    n_chord, n_circ : int
    theta : ndarray, shape (n_circ + 1,)
        Node angles (the last repeats the first plus 2 pi).
    bound_start, bound_end : ndarray, shape (n_chord, n_circ, 3)
        Bound segments (quarter-chord line of each panel), increasing theta.
    leg_points : ndarray, shape (n_chord + 1, n_circ, 3)
        On each node line: the quarter-chord points of the panels and the
        trailing edge (last row); the legs run between them.
    control : ndarray, shape (n_chord, n_circ, 3)
        Control points (three-quarter chord, on the panel).
    normal : ndarray, shape (n_chord, n_circ, 3)
        Unit normals at the control points (outwards, tilted by the camber slope).
    wake_direction : ndarray, shape (3,)
        Direction of the trailing vortices (the ring axis).
    """

    n_chord: int
    n_circ: int
    theta: np.ndarray
    bound_start: np.ndarray
    bound_end: np.ndarray
    leg_points: np.ndarray
    control: np.ndarray
    normal: np.ndarray
    wake_direction: np.ndarray

    @property
    def bound_mid(self) -> np.ndarray:
        """Midpoints of the bound segments, shape (n_chord, n_circ, 3)."""
        return 0.5 * (self.bound_start + self.bound_end)

    @property
    def bound_vector(self) -> np.ndarray:
        """Bound segments as vectors (start to end), shape (n_chord, n_circ, 3)."""
        return self.bound_end - self.bound_start


def _surface(geometry: RingGeometry, s, theta, radius=None):
    """Points ``(s c(theta), r cos theta, r sin theta)``; ``s`` and ``theta`` broadcast."""
    r = geometry.radius if radius is None else radius
    s, theta = np.broadcast_arrays(np.asarray(s, dtype=np.float64), np.asarray(theta, dtype=np.float64))
    return np.stack((s * geometry.chord_at(theta), r * np.cos(theta), r * np.sin(theta)), axis=-1)


def build_lattice(geometry: RingGeometry, n_circ: int, n_chord: int) -> Lattice:
    """The lattice of ``geometry`` with ``n_circ`` panels around and ``n_chord`` along the chord."""
    if not (isinstance(n_circ, int) and n_circ >= 8):
        raise ValueError(f"n_circ: {n_circ!r} is not allowed; an integer >= 8 is required")
    if not (isinstance(n_chord, int) and n_chord >= 1):
        raise ValueError(f"n_chord: {n_chord!r} is not allowed; an integer >= 1 is required")
    theta = np.linspace(0.0, 2.0 * math.pi, n_circ + 1)
    s = np.linspace(0.0, 1.0, n_chord + 1)
    quarter = s[:-1] + 0.25 * np.diff(s)
    three_quarter = s[:-1] + 0.75 * np.diff(s)
    nodes = theta[None, :-1]
    bound_start = _surface(geometry, quarter[:, None], nodes)
    bound_end = _surface(geometry, quarter[:, None], theta[None, 1:])
    leg_points = _surface(geometry, np.append(quarter, 1.0)[:, None], nodes)
    # control points on the flat panel: the middle of its straight edge in theta
    # (the chord of the circle, radius R cos(dtheta/2)), at 3/4 of the local chord there
    half = 0.5 * (theta[1] - theta[0])
    corners = [_surface(geometry, three_quarter[:, None], t) for t in (theta[None, :-1], theta[None, 1:])]
    control = 0.5 * (corners[0] + corners[1])
    mid_theta = nodes + half
    slope = naca_camber_slope(three_quarter, geometry.camber, geometry.camber_position)[:, None]
    # mean line r = R + z(x): tangency V.e_r = z'(x) V.e_x, so n ~ e_r - z' e_x
    normal = np.stack((np.zeros_like(mid_theta), np.cos(mid_theta), np.sin(mid_theta)), axis=-1)
    normal = np.repeat(normal, n_chord, axis=0)
    normal[..., 0] = -slope
    normal = normal / np.linalg.norm(normal, axis=-1, keepdims=True)
    return Lattice(
        n_chord=n_chord,
        n_circ=n_circ,
        theta=theta,
        bound_start=bound_start,
        bound_end=bound_end,
        leg_points=leg_points,
        control=control,
        normal=normal,
        wake_direction=np.array([1.0, 0.0, 0.0]),
    )
