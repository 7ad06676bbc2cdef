"""A separated-flow branch for ring-wing tables: attached curves blended into a normal-force law.

Neither a thin-wing theory nor a vortex lattice knows about stall, yet a
table for flight must reach 90 deg.  This module continues attached lift and
drag curves past a separation onset, the way the version-2 X-Zylo tables do
(:mod:`ringwing.aero.reconstruction`), with every ingredient a parameter:

* Below ``onset`` the curves are the attached ones.
* From ``onset`` to ``onset + width`` the *slopes* ``dCL/da`` and ``dCD/da``
  blend with a smoothstep weight ``w`` from the attached slopes into those of
  the separated branch; the curves are the integrals of the blended slopes,
  so they stay continuous with continuous slopes (what a cubic-spline table
  needs).  The integrals are Gauss-Legendre on each interval, vectorised.
* Above ``onset + width`` the curves rise with the slopes of the separated
  branch (they are the branch plus the constants gathered in the blend): its
  pressure force is normal to the ring axis (a thin wall carries no axial pressure force),
  ``CN = CN90 sin a + R cos a``, plus the axial skin friction ``CD0 cos a``, so
  ``CL = cos a (CN - CD0 sin a)`` and ``CD = sin a CN + CD0 cos**2 a``.
  ``R``, the lift the separated flow keeps, is solved so that CL(90 deg) = 0
  (front-back symmetry of a ring in crossflow).  The separated lift slope is
  the "biplane-like" second slope of the paper's CFD (sec:CFD_results).

Two forms of the kept lift ``R`` (:data:`BRANCHES`):

* ``"cos"`` (the version-2 tables): ``CN = CN90 sin a + R cos a``.  ``R cos a``
  is odd about 90 deg, so the table mirrored past 90 deg
  (:func:`ringwing.core.aerokernel.mirror_beyond_90`, which assumes a ring
  symmetric front to back) has a drag slope jumping from ``-R`` to ``+R``
  there and a lift curvature jumping from ``2 R`` to ``-2 R``.
* ``"cos2"`` (version 3): ``CN = CN90 sin a + R cos**2 a``.  The mirror
  ``CL(pi - a) = -CL(a)``, ``CD(pi - a) = CD(a)`` is smooth at 90 deg only if
  the normal force is even about 90 deg (``CN(pi - a) = CN(a)``, the same
  front-back symmetry the mirror assumes) and the axial force odd (``CD0 cos
  a`` is).  ``sin a`` and ``cos**2 a`` are even; ``cos**2`` is the lowest power
  of ``cos a`` that is, so the branch keeps one more parameter's worth of
  shape and nothing else.  Then ``CL = (CN90 - CD0) sin a cos a + R cos**3 a``
  and ``CD = CN90 sin**2 a + R sin a cos**2 a + CD0 cos**2 a`` are sums of
  ``sin(n a)`` (odd n) and ``cos(2 n a)`` terms: every odd derivative of CD
  and every even one of CL vanishes at 90 deg, so the mirrored curves are
  infinitely differentiable there (docs/aero.md, 'Version 3').

This is a model, not a solution of the flow: ``onset``, ``width`` and
``CN90`` are inputs (the version-2 tables take 10 deg, 6 deg and 1.2 from the
paper's statements and Hoerner's flat plates, see docs/aero.md).

Shapes: angles ``aoa`` of shape (J,), members along axis 0 (parameters of
shape (K, 1) or scalars), results (K, J).  Attached curves are callables that
take angle arrays of any shape (members broadcast along axis 0), or
:class:`Curve` objects (value and slope), or samples on ``aoa``.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

#: Gauss-Legendre points of the blend integrals (exact to < 1e-12 for the shipped tables).
GAUSS_POINTS = 24
#: Step (rad) of the central difference used when a callable comes without its slope.
SLOPE_STEP = 1e-6
#: Forms of the kept lift R in the separated normal force (see the module docstring).
BRANCHES = ("cos", "cos2")


def smoothstep(t):
    """``3 t**2 - 2 t**3`` on ``[0, 1]``, 0 below and 1 above (the blend weight)."""
    t = np.clip(t, 0.0, 1.0)
    return t * t * (3.0 - 2.0 * t)


def smoothstep_integral(t):
    """Integral of :func:`smoothstep` from 0 to ``t`` (linear continuation above 1)."""
    tc = np.clip(t, 0.0, 1.0)
    return tc**3 - tc**4 / 2.0 + np.maximum(t - 1.0, 0.0)


@dataclass(frozen=True)
class Curve:
    """An attached-flow coefficient curve and its slope, both callables of the angle (rad).

    Attributes
    ----------
    value : callable
        ``value(a)`` for angle arrays of any shape.
    slope : callable
        ``d value / d a`` at the same angles.
    """

    value: Callable
    slope: Callable

    @classmethod
    def from_function(cls, function: Callable, slope: Callable | None = None, step: float = SLOPE_STEP):
        """A curve from a callable; without ``slope``, a central difference of step ``step`` (rad)."""
        if slope is None:

            def slope(a):
                return (function(np.asarray(a) + step) - function(np.asarray(a) - step)) / (2.0 * step)

        return cls(function, slope)

    @classmethod
    def from_samples(cls, aoa, values):
        """A not-a-knot cubic spline through samples ``values`` at angles ``aoa`` (rad, increasing)."""
        from scipy.interpolate import CubicSpline

        spline = CubicSpline(np.asarray(aoa, dtype=np.float64), np.asarray(values, dtype=np.float64))
        derivative = spline.derivative()
        return cls(spline, derivative)


def as_curve(curve, aoa=None) -> Curve:
    """``curve`` as a :class:`Curve`: a Curve, a ``(value, slope)`` pair, a callable or samples on ``aoa``."""
    if isinstance(curve, Curve):
        return curve
    if isinstance(curve, tuple) and len(curve) == 2 and all(callable(f) for f in curve):
        return Curve(*curve)
    if callable(curve):
        return Curve.from_function(curve)
    if aoa is None:
        raise ValueError("curve: samples need the angles they belong to (aoa)")
    values = np.asarray(curve, dtype=np.float64)
    if values.shape != np.shape(aoa):
        raise ValueError(f"curve: {values.shape} samples for {np.shape(aoa)} angles")
    return Curve.from_samples(aoa, values)


@functools.lru_cache(maxsize=8)
def _gauss_legendre(points: int) -> tuple[np.ndarray, np.ndarray]:
    """Gauss-Legendre nodes and weights on [-1, 1], computed once per number of points."""
    nodes, weights = np.polynomial.legendre.leggauss(points)
    nodes.flags.writeable = weights.flags.writeable = False
    return nodes, weights


@dataclass(frozen=True)
class BlendNodes:
    """The blend integrals ``int_onset^min(a, onset+width) [w att + (1 - w) sep] da``, set up once.

    ``w = 1 - smoothstep((x - onset) / width)`` falls from 1 at the onset to 0
    at complete separation; the integrals are Gauss-Legendre on each interval,
    for angles ``a`` (J,) and members ``onset``, ``width`` (K, 1).

    The three blend integrals of :func:`lift_drag` share their angles and
    members, hence their nodes ``x`` and weights ``w``: computing them (and the
    slopes' sines and cosines) once is what a family of thousands of members
    costs least with, and gives the same numbers bit for bit.

    Attributes
    ----------
    x : ndarray, shape (K, J', G)
        Nodes (rad) of the angles inside some member's blend, and a last
        column for the whole blend (the angle at +inf clipped to each member's end).
    weight : ndarray, shape (K, J', G)
        The smoothstep weight ``w`` of the attached slope at the nodes.
    """

    x: np.ndarray
    weight: np.ndarray
    half: np.ndarray
    inside: np.ndarray
    beyond: np.ndarray
    gauss_weights: np.ndarray

    @classmethod
    def build(cls, a, onset, width, gauss_points: int = GAUSS_POINTS) -> BlendNodes:
        """Nodes of angles ``a`` (J,) for members ``onset``, ``width`` (K, 1) (rad)."""
        x_unit, gauss_weights = _gauss_legendre(gauss_points)
        # only nodes inside some member's blend need quadrature: below every onset the integral is 0,
        # above every end it is the whole interval (the extra node at +inf, clipped to each member's end)
        full = onset + width
        inside = (a > onset.min()) & (a < full.max())
        nodes = np.append(a[inside], np.inf)
        upper = np.clip(nodes[None, :], onset, full)
        half = 0.5 * (upper - onset)
        x = (0.5 * (upper + onset))[..., None] + half[..., None] * x_unit
        weight = 1.0 - smoothstep((x - onset[..., None]) / width[..., None])
        return cls(x, weight, half, inside, a >= full.max(), gauss_weights)

    def integrate(self, attached, separated) -> np.ndarray:
        """The blend integral (K, J) of slopes sampled at :attr:`x`: ``attached`` and ``separated``."""
        f = self.weight * attached + (1.0 - self.weight) * separated
        values = self.half * np.einsum("kjg,g->kj", f, self.gauss_weights)
        out = np.zeros((self.x.shape[0], self.inside.size))
        out[:, self.inside] = values[:, :-1]
        out[:, self.beyond] = values[:, -1:]
        return out


def _column(name: str, value) -> np.ndarray:
    """A parameter as a finite (K, 1) float array."""
    array = np.asarray(value, dtype=np.float64)
    array = array.reshape(-1, 1) if array.ndim <= 1 else array
    if array.ndim != 2 or array.shape[1] != 1 or not np.all(np.isfinite(array)):
        raise ValueError(f"{name}: {value!r} is not allowed; finite numbers (one per member) are required")
    return array


def lift_drag(
    aoa,
    onset,
    width,
    *,
    cl_attached,
    cd_attached,
    cn90,
    cd0,
    gauss_points: int = GAUSS_POINTS,
    branch: str = "cos",
):
    """Lift and drag of attached curves continued by the separated normal-force branch.

    Parameters
    ----------
    aoa : array_like, shape (J,)
        Increasing angles of attack (rad) within 0 to pi/2.  CL(90 deg) = 0
        fixes ``R``; if ``aoa`` does not end at pi/2, pi/2 is added for that
        and dropped from the result.
    onset, width : float or array_like, shape (K,) or (K, 1)
        Separation onset and the span to complete separation (rad), > 0.
    cl_attached, cd_attached : Curve, (value, slope), callable or array
        Attached-flow lift and drag on the table's reference area (see
        :func:`as_curve`; a callable gets a central-difference slope, an
        array of J samples a cubic spline).  Callables receive angle arrays
        of shape (K, J) and (K, J, G) and must broadcast members along axis 0.
    cn90 : float or array_like
        Normal-force coefficient at 90 deg (on the same reference area).
    cd0 : float or array_like
        Axial skin-friction drag coefficient of the separated branch (the
        zero-lift drag).
    gauss_points : int
        Gauss-Legendre points of the blend integrals.
    branch : {"cos", "cos2"}
        Form of the kept lift: ``R cos a`` (version 2, kinked when mirrored
        past 90 deg) or ``R cos**2 a`` (version 3, smooth); see the module docstring.

    Returns
    -------
    cl, cd : ndarray, shape (K, J)
    kept : ndarray, shape (K, 1)
        ``R`` of each member.
    """
    a = np.asarray(aoa, dtype=np.float64)
    if a.ndim != 1 or a.size < 2 or np.any(np.diff(a) <= 0) or a[0] < 0 or a[-1] > math.pi / 2 + 1e-12:
        raise ValueError("aoa: a 1-D increasing grid within 0 to pi/2 (rad) is required")
    onset, width, cn90 = _column("onset", onset), _column("width", width), _column("cn90", cn90)
    if np.any(onset <= 0) or np.any(width <= 0) or np.any(onset + width >= math.pi / 2):
        raise ValueError("onset, width: onset > 0, width > 0 and onset + width < 90 deg are required")
    if branch not in BRANCHES:
        raise ValueError(f"branch: {branch!r} is not allowed; one of {', '.join(BRANCHES)}")
    cl_curve, cd_curve = as_curve(cl_attached, a), as_curve(cd_attached, a)
    extended = abs(a[-1] - math.pi / 2) > 1e-12
    if extended:
        a = np.append(a, math.pi / 2)
    cl, cd, kept = _lift_drag(a, onset, width, cl_curve, cd_curve, cn90, cd0, gauss_points, branch)
    if extended:
        cl, cd = cl[:, :-1], cd[:, :-1]
    return cl, cd, kept


class _KeptLift(NamedTuple):
    """The R terms of a separated branch (per unit R): CN's ``g(a)``, CL's ``cos a g`` and the slopes."""

    normal: Callable  # g(a), the kept part of the normal force
    lift: Callable  # cos a g(a)
    lift_slope: Callable  # d(cos a g)/da
    drag_slope: Callable  # d(sin a g)/da


#: The kept lift of each branch (module docstring).  ``"cos"`` is written with the operations of
#: the version-2 tables (their files are rebuilt bit for bit).
_KEPT = {
    "cos": _KeptLift(np.cos, lambda x: np.cos(x) ** 2, lambda x: -np.sin(2 * x), lambda x: np.cos(2 * x)),
    "cos2": _KeptLift(
        lambda x: np.cos(x) ** 2,
        lambda x: np.cos(x) ** 3,
        lambda x: -3.0 * np.cos(x) ** 2 * np.sin(x),
        lambda x: np.cos(x) ** 3 - 2.0 * np.sin(x) ** 2 * np.cos(x),
    ),
}


def _lift_drag(a, onset, width, cl_curve: Curve, cd_curve: Curve, cn90, cd0, gauss_points, branch="cos"):
    """:func:`lift_drag` on checked inputs: ``a`` ends at pi/2, members (K, 1).

    With ``N = CN90 - CD0`` and the kept normal force ``R g(a)`` (``g = cos`` or ``cos**2``, :data:`_KEPT`),
    the separated branch is ``CL = N sin a cos a + R cos a g``, ``CD = CN90 sin**2 a + R sin a g +
    CD0 cos**2 a``; the slopes are integrated through the blend.
    """
    kept_lift = _KEPT[branch]
    # a member-wise cd0 enters the (K, J, G) integrands with one more axis
    cd0_g = cd0[..., None] if np.ndim(cd0) else cd0
    full = onset + width
    after = a[None, :] > full
    a_row = a[None, :]
    below = np.minimum(a_row, onset)
    # the three blend integrals share their nodes, and the separated slopes the sines and cosines
    nodes = BlendNodes.build(a, onset, width, gauss_points)
    sin_2x, cos_2x = np.sin(2 * nodes.x), np.cos(2 * nodes.x)
    normal = cn90[..., None] - cd0_g  # CN90 - CD0 along the nodes
    # CL = A + R B: the lift is linear in R, and CL(90 deg) = 0 fixes R
    lift_a = cl_curve.value(below) + nodes.integrate(cl_curve.slope(nodes.x), normal * cos_2x)
    lift_b = nodes.integrate(np.zeros_like(nodes.x), kept_lift.lift_slope(nodes.x))

    def sep_r0(x):  # the separated lift without R
        return np.cos(x) * (cn90 - cd0) * np.sin(x)

    lift_a = lift_a + np.where(after, sep_r0(a_row) - sep_r0(full), 0.0)
    lift_b = lift_b + np.where(after, kept_lift.lift(a_row) - kept_lift.lift(full), 0.0)
    kept = -lift_a[:, -1:] / lift_b[:, -1:]  # R; the grid ends at 90 deg
    cl = lift_a + kept * lift_b

    def cd_separated(x):
        return np.sin(x) * (cn90 * np.sin(x) + kept * kept_lift.normal(x)) + cd0 * np.cos(x) ** 2

    cd_separated_slope = normal * sin_2x + kept[..., None] * kept_lift.drag_slope(nodes.x)
    cd = cd_curve.value(below) + nodes.integrate(cd_curve.slope(nodes.x), cd_separated_slope)
    cd = cd + np.where(after, cd_separated(a_row) - cd_separated(full), 0.0)
    return cl, cd, kept


def blend_cop(aoa, onset, width, cop_attached, cop90: float = 0.5):
    """Centre of pressure (chord fraction) moving from the attached value to ``cop90`` at 90 deg.

    A model for tables whose attached COP comes from potential flow: below
    ``onset`` the attached COP; above it the weight ``w`` of
    :class:`BlendNodes` mixes the attached COP with a separated COP that
    runs linearly in the angle from the attached value at the onset to
    ``cop90`` at 90 deg (the half chord of a ring in crossflow, by symmetry).
    Both are assumptions, not flow solutions.

    Parameters
    ----------
    aoa : array_like, shape (J,)
        Angles (rad).
    onset, width : float
        Separation onset and width (rad).
    cop_attached : callable
        Attached COP fraction at angle arrays.
    cop90 : float
        COP fraction at 90 deg.

    Returns
    -------
    ndarray, shape (J,)
    """
    a = np.asarray(aoa, dtype=np.float64)
    at_onset = float(cop_attached(np.asarray(onset)))
    separated = at_onset + (cop90 - at_onset) * np.clip((a - onset) / (math.pi / 2 - onset), 0.0, 1.0)
    w = 1.0 - smoothstep((a - onset) / width)
    return w * cop_attached(np.minimum(a, onset + width)) + (1.0 - w) * separated
