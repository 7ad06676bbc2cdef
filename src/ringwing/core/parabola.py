"""The reference parabola: the flight without aerodynamic forces, in closed form.

With gravity alone the axis keeps its direction (no torque), so the tip
moves exactly like the centre of mass and lands when
``h + v_z0 t - g t^2 / 2 = 0``.
"""

from __future__ import annotations

import math

import numpy as np

from . import layout as lay


def landing_time(height: float, vz0: float, gravity: float) -> float:
    """Time at which a tip released at ``height`` with vertical speed ``vz0`` lands, s."""
    return (vz0 + math.sqrt(vz0 * vz0 + 2.0 * gravity * height)) / gravity


def states(y0: np.ndarray, gravity: float, t: np.ndarray) -> np.ndarray:
    """State vectors of the gravity-only flight at the times ``t``.

    Parameters
    ----------
    y0 : ndarray, shape (9,)
        Initial state.
    gravity : float
        m/s^2.
    t : ndarray, shape (n,)
        Times, s.

    Returns
    -------
    ndarray, shape (n, 9)
    """
    t = np.asarray(t, dtype=float)[:, None]
    out = np.repeat(np.asarray(y0, dtype=float)[None, :], t.shape[0], axis=0)
    out[:, lay.X : lay.Z + 1] += y0[lay.VX : lay.VZ + 1] * t
    out[:, lay.Z] -= 0.5 * gravity * t[:, 0] ** 2
    out[:, lay.VZ] -= gravity * t[:, 0]
    return out
