"""Cubic Hermite interpolation between stored steps and root location on it.

Every integrator stores the state and its derivative at each step, so the
state between two steps is known to third order by cubic Hermite
interpolation.  That is what locates the landing (the tip reaching the
ground) and the torque flips (the COP passing the COM) exactly, instead of
at the step after, and what resamples a flight on any time grid.
"""

from __future__ import annotations

import math

import numpy as np

from . import layout as lay
from ._cache import njit
from .dynamics import rhs, tip_height

#: Relative tolerance of the root location, as a fraction of the step.
ROOT_XTOL = 1e-13
ROOT_MAX_ITER = 200

#: What a root is sought for: ``ROOT_TIP_HEIGHT`` (the landing), a diagnostic
#: index of :mod:`ringwing.core.layout` (``>= 0``), or ``root_of_state(i)``.
ROOT_TIP_HEIGHT = -1


def root_of_state(index: int) -> int:
    """Root kind for the state component ``index`` (e.g. ``layout.VZ``)."""
    return -2 - index


@njit(cache=True)
def hermite(y0, f0, y1, f1, h, theta, out):
    """Cubic Hermite interpolant at fraction ``theta`` of a step of length ``h``."""
    t2 = theta * theta
    t3 = t2 * theta
    h00 = 2.0 * t3 - 3.0 * t2 + 1.0
    h10 = t3 - 2.0 * t2 + theta
    h01 = -2.0 * t3 + 3.0 * t2
    h11 = t3 - t2
    for i in range(y0.shape[0]):
        out[i] = h00 * y0[i] + h10 * h * f0[i] + h01 * y1[i] + h11 * h * f1[i]


@njit(cache=True)
def _root_function(kind, y0, f0, y1, f1, h, theta, p, kernel, work, dwork, diag):
    hermite(y0, f0, y1, f1, h, theta, work)
    if kind == ROOT_TIP_HEIGHT:
        return tip_height(work, p)
    if kind < ROOT_TIP_HEIGHT:
        return work[-2 - kind]
    if rhs(work, p, kernel, dwork, diag) != lay.OK:
        return math.nan
    return diag[kind]


@njit(cache=True)
def locate_root(kind, y0, f0, y1, f1, h, p, kernel, g0, g1):
    """Fraction of the step where a function of the state crosses zero.

    Uses the Illinois variant of regula falsi on the Hermite interpolant,
    bracketed by ``g0`` at ``theta = 0`` and ``g1`` at ``theta = 1`` of
    opposite signs (or ``g1 == 0``).

    Returns
    -------
    float
        ``theta`` in ``[0, 1]``; if the function cannot be evaluated inside
        the step (the model is undefined there), the linear interpolation
        ``g0 / (g0 - g1)`` of the end values.
    """
    if g1 == 0.0:
        return 1.0
    work = np.empty(y0.shape[0])
    dwork = np.empty(y0.shape[0])
    diag = np.empty(lay.N_DIAG)
    a, ga, b, gb = 0.0, g0, 1.0, g1
    c = 1.0
    for _ in range(ROOT_MAX_ITER):
        c = b - gb * (b - a) / (gb - ga)
        gc = _root_function(kind, y0, f0, y1, f1, h, c, p, kernel, work, dwork, diag)
        if not math.isfinite(gc):
            return g0 / (g0 - g1)
        if gc == 0.0 or abs(b - a) < ROOT_XTOL:
            break
        if gc * gb < 0.0:
            a, ga = b, gb
        else:
            ga *= 0.5
        b, gb = c, gc
        if abs(b - a) < ROOT_XTOL:
            break
    return min(1.0, max(0.0, c))


@njit(cache=True)
def resample(t, y, f, t_new):
    """State at the times ``t_new`` (inside ``[t[0], t[-1]]``) by Hermite interpolation."""
    out = np.empty((t_new.shape[0], y.shape[1]))
    n = t.shape[0]
    j = 0
    for i in range(t_new.shape[0]):
        ti = t_new[i]
        while j < n - 2 and t[j + 1] < ti:
            j += 1
        h = t[j + 1] - t[j] if n > 1 else 0.0
        if h <= 0.0:
            out[i] = y[j]
            continue
        theta = min(1.0, max(0.0, (ti - t[j]) / h))
        hermite(y[j], f[j], y[j + 1], f[j + 1], h, theta, out[i])
    return out


@njit(cache=True)
def diagnostics(y, p, kernel):
    """Diagnostic vector (see :mod:`ringwing.core.layout`) at every stored state."""
    n = y.shape[0]
    out = np.full((n, lay.N_DIAG), math.nan)
    dydt = np.empty(y.shape[1])
    for i in range(n):
        rhs(y[i], p, kernel, dydt, out[i])
    return out
