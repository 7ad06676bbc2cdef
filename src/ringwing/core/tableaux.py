"""The explicit Runge-Kutta methods of the core, as data: one tableau each over one step function.

A method is a :class:`Tableau`; :func:`ringwing.core.integrators.rk_step` takes any of them, and
the one integration loop (:func:`ringwing.core.integrators.integrate`) adds event location,
guards and storage.  Adding an explicit method is adding its tableau here, its name in
:data:`ringwing.core.layout.METHODS` and the line of ``integrate`` that hands its arrays to
``rk_step`` (as module globals, which numba compiles in as constants: the loops over the stages
unroll and the zero weights drop out, so a tableau costs nothing against hand-written stages).

A stage is written as the method's published code computes it, so that its rounding is that
code's: stage ``i`` is ``y + (h * scale[i]) * sum_j a[i, j] k_j`` and the step is
``y + (h / divisor) * sum_j b[j] k_j`` (the sums over the non-zero weights, in order).  The
Butcher tableau is ``A[i, j] = scale[i] * a[i, j]`` and ``b[j] / divisor``; classical RK4's
second stage is ``y + (h/2) k_1`` (``scale = 1/2``, ``a = 1``) and its step
``y + (h/6) (k_1 + 2 k_2 + 2 k_3 + k_4)`` (``divisor = 6``).

An embedded error estimate is ``h * sum_j e[j] k_j`` over the stages and, last, the derivative
at the new state (first-same-as-last); a method without one has no ``e`` weights (zeros).
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np


class Tableau(NamedTuple):
    """An explicit Runge-Kutta method (the module docstring gives the form).

    Attributes
    ----------
    a : ndarray, shape (s, s)
        Stage weights, strictly lower triangular (row 0 is the derivative at the step's start).
    scale : ndarray, shape (s,)
        Each stage's factor of the step ``h``.
    b : ndarray, shape (s,)
        Weights of the step.
    divisor : float
        The step is ``(h / divisor) * sum b_j k_j``.
    e : ndarray, shape (s + 1,)
        Weights of the error estimate over the stages and the derivative at the new state;
        zeros for a method without an embedded estimate.
    order : int
        Order of the step (the controller's exponent is ``-1 / order`` of the embedded pair's
        lower order plus one).
    """

    a: np.ndarray
    scale: np.ndarray
    b: np.ndarray
    divisor: float
    e: np.ndarray
    order: int


def _tableau(a, scale, b, divisor, e, order) -> Tableau:
    tableau = Tableau(
        np.array(a, dtype=np.float64),
        np.array(scale, dtype=np.float64),
        np.array(b, dtype=np.float64),
        float(divisor),
        np.array(e, dtype=np.float64),
        int(order),
    )
    s = tableau.b.size
    if tableau.a.shape != (s, s) or np.any(np.triu(tableau.a) != 0.0) or tableau.scale.shape != (s,):
        raise ValueError("tableau: a must be (s, s) strictly lower triangular and scale (s,)")
    if tableau.e.shape != (s + 1,):
        raise ValueError("tableau: e must have s + 1 weights (the stages and the new state)")
    return tableau


#: Classical fourth-order Runge-Kutta (Hairer, Norsett & Wanner, *Solving ODEs I*, table II.1.2).
RK4 = _tableau(
    a=[[0, 0, 0, 0], [1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]],
    scale=[0.0, 0.5, 0.5, 1.0],
    b=[1.0, 2.0, 2.0, 1.0],
    divisor=6.0,
    e=[0.0] * 5,
    order=4,
)

#: Dormand-Prince 5(4) with local extrapolation (Dormand & Prince 1980, table 2): the fifth-order
#: step, and the difference to the embedded fourth-order one as the error estimate.
DORMAND_PRINCE = _tableau(
    a=[
        [0, 0, 0, 0, 0, 0],
        [1, 0, 0, 0, 0, 0],
        [3.0 / 40.0, 9.0 / 40.0, 0, 0, 0, 0],
        [44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0, 0, 0, 0],
        [19372.0 / 6561.0, -25360.0 / 2187.0, 64448.0 / 6561.0, -212.0 / 729.0, 0, 0],
        [9017.0 / 3168.0, -355.0 / 33.0, 46732.0 / 5247.0, 49.0 / 176.0, -5103.0 / 18656.0, 0],
    ],
    scale=[0.0, 1.0 / 5.0, 1.0, 1.0, 1.0, 1.0],
    b=[35.0 / 384.0, 0.0, 500.0 / 1113.0, 125.0 / 192.0, -2187.0 / 6784.0, 11.0 / 84.0],
    divisor=1.0,
    e=[
        71.0 / 57600.0,
        0.0,
        -71.0 / 16695.0,
        71.0 / 1920.0,
        -17253.0 / 339200.0,
        22.0 / 525.0,
        -1.0 / 40.0,
    ],
    order=5,
)

__all__ = ["DORMAND_PRINCE", "RK4", "Tableau"]
