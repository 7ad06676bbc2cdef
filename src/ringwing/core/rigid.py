"""The full rigid body: orientation as a quaternion and Euler's equations (``dynamics="rigid"``).

The paper's model (section 'Basic Mechanics') is gyroscopic: it keeps the angular momentum on the
symmetry axis, so the axis is ``L / |L|`` and turns only as the torque turns ``L`` (no nutation).
That holds for a fast top, whose spin's angular momentum dwarfs the torque's impulse over a
nutation period.  The rigid body drops the assumption:

* the state carries the orientation, a unit quaternion ``q = (w, x, y, z)`` that turns the
  body's axes into the ground's (Hamilton's convention; the body's third axis is the symmetry
  axis), after ``(P_COM, v, L)`` (:data:`ringwing.core.layout.QW`);
* Euler's equations are integrated in the ground's frame, ``dL/dt = M``, with the angular
  velocity ``omega = I^-1 L`` of the inertia tensor ``diag(I_t, I_t, I)`` in the body's axes.
  For an axisymmetric body it needs the axis alone:
  ``omega = (<L, n>/I) n + (L - <L, n> n)/I_t`` (Goldstein, Poole & Safko, *Classical
  Mechanics*, 3rd ed., sec. 5.6; Landau & Lifshitz, *Mechanics*, sec. 33);
* the orientation follows ``dq/dt = (0, omega) q / 2`` (the kinematic equation of the
  quaternion with the angular velocity in the ground's frame; Diebel 2006, *Representing
  Attitude*, eq. 110);
* the spin about the axis, ``omega_3 = <L, n> / I``, changes only by the torque along the axis
  (for an axisymmetric body ``<L, omega x n> = 0``): the wall shear and a disc's spin damping.

A torque-free axisymmetric body precesses its axis about ``L`` at ``|L| / I_t`` (the textbook
rate the tests check), and at fast spin the axis' mean motion is the gyroscopic model's:
the nutation's amplitude falls as ``|M| I_t / |L|^2`` (tests/test_rigid.py, docs/physics.md).
"""

from __future__ import annotations

import math

import numpy as np

from . import layout as lay
from ._cache import njit


@njit(cache=True, inline="always")
def symmetry_axis(y):
    """The body's symmetry axis in the ground's frame, ``R(q) e_z`` (unit, for any ``q != 0``)."""
    w = y[lay.QW]
    x = y[lay.QX]
    yq = y[lay.QY]
    z = y[lay.QZ]
    norm2 = w * w + x * x + yq * yq + z * z  # the interpolated quaternion need not be unit
    return (
        2.0 * (x * z + w * yq) / norm2,
        2.0 * (yq * z - w * x) / norm2,
        (w * w - x * x - yq * yq + z * z) / norm2,
    )


@njit(cache=True, inline="always")
def angular_velocity(lx, ly, lz, nx, ny, nz, p):
    """``omega = I^-1 L`` of the axisymmetric tensor, rad/s, and the spin ``omega_3`` about ``n``."""
    axial = lx * nx + ly * ny + lz * nz
    spin = axial / p[lay.SPIN_INERTIA]
    transverse = p[lay.TRANSVERSE_INERTIA]
    return (
        spin * nx + (lx - axial * nx) / transverse,
        spin * ny + (ly - axial * ny) / transverse,
        spin * nz + (lz - axial * nz) / transverse,
        spin,
    )


@njit(cache=True, inline="always")
def tip_height(z, nz, p):
    """Height of the point that touches down first (:func:`ringwing.core.dynamics.tip_height`)."""
    rim = p[lay.RIM_RADIUS]
    if rim > 0.0:
        return z - rim * math.sqrt(max(0.0, 1.0 - nz * nz))
    return z + p[lay.X_COM] * nz


#: Rate at which :func:`quaternion_rate` pulls the quaternion back to unit length, 1/s.
NORM_RESTORING_RATE = 10.0


@njit(cache=True, inline="always")
def quaternion_rate(y, wx, wy, wz, dydt):
    """``dq/dt = (0, omega) q / 2 + k (1 - |q|^2) q`` into ``dydt[QW:QZ+1]`` (``omega``: ground frame).

    The second term is zero on the unit sphere and pulls a quaternion that the steps' truncation
    moved off it back (a constraint stabilisation after Baumgarte 1972, *Comput. Methods Appl.
    Mech. Eng.* 1, 1-16; ``k`` :data:`NORM_RESTORING_RATE`).  It is along ``q``, so it changes
    neither the orientation nor the axis, which are read from ``q / |q|``.
    """
    w = y[lay.QW]
    x = y[lay.QX]
    yq = y[lay.QY]
    z = y[lay.QZ]
    restore = NORM_RESTORING_RATE * (1.0 - (w * w + x * x + yq * yq + z * z))
    dydt[lay.QW] = -0.5 * (wx * x + wy * yq + wz * z) + restore * w
    dydt[lay.QX] = 0.5 * (w * wx + wy * z - wz * yq) + restore * x
    dydt[lay.QY] = 0.5 * (w * wy + wz * x - wx * z) + restore * yq
    dydt[lay.QZ] = 0.5 * (w * wz + wx * yq - wy * x) + restore * z


@njit(cache=True)
def axial_spin(y, p):
    """``|<L, n>|``, the spin's angular momentum about the axis (what no torque of the model raises)."""
    nx, ny, nz = symmetry_axis(y)
    return abs(y[lay.LX] * nx + y[lay.LY] * ny + y[lay.LZ] * nz)


def quaternion_to_axis(axis) -> np.ndarray:
    """Unit quaternions ``(w, x, y, z)`` turning ``e_z`` into ``axis`` (..., 3) by the shortest arc.

    The rotation about ``e_z x axis`` by the angle between them; an axis along ``-e_z`` turns by
    half a turn about ``e_x``.  The spin's phase about the axis is that of this rotation: an
    axisymmetric body's flight does not depend on it.
    """
    axis = np.asarray(axis, dtype=float)
    axis = axis / np.linalg.norm(axis, axis=-1, keepdims=True)
    q = np.empty((*axis.shape[:-1], 4))
    q[..., 0] = 1.0 + axis[..., 2]
    q[..., 1] = -axis[..., 1]
    q[..., 2] = axis[..., 0]
    q[..., 3] = 0.0
    flipped = q[..., 0] < 1e-12
    q[flipped] = (0.0, 1.0, 0.0, 0.0)
    return q / np.linalg.norm(q, axis=-1, keepdims=True)


def gyroscopic_part(states) -> np.ndarray:
    """The gyroscopic model's release states (..., 9) of rigid ones (..., 13): ``L``'s part on the axis.

    What the launch checks of :mod:`ringwing.validity` judge: the spin's angular momentum along
    the body's axis, without a wobble's.  States of 9 entries come back as they are.
    """
    states = np.asarray(states, dtype=float)
    if states.shape[-1] == lay.N_STATE:
        return states
    q = states[..., lay.QW :]
    w, x, y, z = (q[..., i] for i in range(4))
    axis = np.stack([2.0 * (x * z + w * y), 2.0 * (y * z - w * x), w * w - x * x - y * y + z * z], axis=-1)
    axis /= np.sum(q * q, axis=-1, keepdims=True)
    out = states[..., : lay.N_STATE].copy()
    momentum = out[..., lay.LX : lay.LZ + 1]
    out[..., lay.LX : lay.LZ + 1] = np.sum(momentum * axis, axis=-1, keepdims=True) * axis
    return out
