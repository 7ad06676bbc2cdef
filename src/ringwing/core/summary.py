"""Summary quantities of one integrated flight, compiled.

One implementation serves :meth:`ringwing.Flight.summary` and the batch
engine (:mod:`ringwing.core.batch`), so a flight summarised alone or among
ten thousand gives the same numbers.  Definitions are in
:func:`ringwing.results.summarize`; the phase rule is that of
:data:`PHASE_SETTLE_RATE`.
"""

from __future__ import annotations

import math

import numpy as np

from . import layout as lay
from ._cache import njit
from .interpolation import diagnostics, hermite, locate_root, root_of_state

#: Root kind of the vertical velocity (a compile-time constant for numba).
_ROOT_VZ = root_of_state(lay.VZ)

# --- the summary vector ----------------------------------------------------------
S_STATUS = 0  #: termination code (layout.LANDED ...)
S_END_T = 1  #: last time, s (the touchdown when landed)
S_END_X, S_END_Y, S_END_Z = 2, 3, 4  #: COM at the last time, m
S_DISTANCE = 5  #: horizontal distance launch point -> COM at touchdown, m (NaN if not landed)
S_DRIFT = 6  #: lateral offset from the launch line at touchdown, m (NaN if not landed)
S_MAX_HEIGHT = 7  #: highest COM position, m
S_MAX_DRIFT_LEFT = 8  #: largest lateral offset to the left of the launch line, m (>= 0)
S_END_SPEED = 9  #: m/s at the last time
S_END_SPIN = 10  #: spin rate at the last time, rad/s
S_END_AOA = 11  #: angle of attack at the last time, rad
S_FLIPS = 12  #: number of torque flips
S_FLIP_T, S_FLIP_X, S_FLIP_AOA = 13, 14, 15  #: first torque flip (NaN if none): s, m, rad
S_FIRST_PHASE_RISE = 16  #: 1.0 if the first phase is a rise, 0.0 a drop, NaN undetermined
S_FIRST_PHASE_END = 17  #: end of the first drop (or rise), s
S_EQUILIBRIUM_AOA = 18  #: median AoA over the equilibrium, rad
S_EQUILIBRIUM_LOAD = 19  #: vertical load factor at the start of the equilibrium
S_SECOND_DROP = 20  #: start of the second drop, s (NaN if none)
S_STEPS = 21  #: stored steps
S_MAX_DRIFT_RIGHT = 22  #: largest lateral offset to the right of the launch line, m (>= 0)
S_MAX_ABS_DRIFT = 23  #: largest distance from the launch line on either side, m (>= 0)
N_SUMMARY = 24

#: Flight phases (section 'First Drop and Equilibrium Phase', fig:allResultPlots
#: e, h, o).  The vertical load factor ``n = (a_z + g) / g`` is the share of
#: the weight that the aerodynamic force carries.  The paper's equilibrium is
#: the phase in which 'this lift force compensates the gravitational pull' at
#: an AoA that 'is stable', until 'flow separation' makes the ring plummet.
#: So the first phase (a drop after the launcher's 0 deg AoA, a rise after a
#: launch with a large AoA) ends at the first time ``n`` settles
#: (``|dn/dt| <= PHASE_SETTLE_RATE``) near 1 (``|n - 1| <=
#: EQUILIBRIUM_LOAD_BAND``: the aerodynamic force carries at least half the
#: weight and no more than one and a half times it) with the flow attached
#: (AoA below ``EQUILIBRIUM_MAX_AOA``); a flight in which that never happens
#: (a steep launch that falls tail first, a drop without speed) has no phases
#: at all.  The equilibrium lasts until ``n`` has fallen ``PHASE_DROP_LOAD``
#: below the largest value it reached since: the start of the second drop.
PHASE_SETTLE_RATE = 0.5  # 1/s
PHASE_DROP_LOAD = 0.1
#: Largest distance of the load factor from 1 at the start of an equilibrium.
EQUILIBRIUM_LOAD_BAND = 0.5
#: Largest AoA at the start of an equilibrium, rad (15 deg): the paper's flow separation starts
#: 'at approximately 8 deg onward' (section 'Validation') and the second drop 'after an AoA of
#: approximately 10 deg' (fig:allResultPlots o); the tables' separation blend spans 10 to 16 deg.
EQUILIBRIUM_MAX_AOA = math.radians(15.0)
#: Time step (s) on which the phase rule is evaluated: the load factor and the
#: angle of attack at the integrator's steps, interpolated linearly.
PHASE_GRID_STEP = 0.005


@njit(cache=True)
def uniform_grid(t_end, step):
    """``0, step, 2 step, ...`` below ``t_end`` (by more than 1 % of a step), then ``t_end``."""
    n = math.ceil(t_end / step) if t_end > 0.0 else 0
    # drop a last grid point closer than 1 % of a step to t_end: the one-sided rate
    # of the phase rule would divide by that gap
    while n > 0 and (n - 1) * step >= t_end - 0.01 * step:
        n -= 1
    out = np.empty(n + 1)
    for i in range(n):
        out[i] = i * step
    out[n] = t_end
    return out


@njit(cache=True)
def _apex(t, y, f, p, kernel):
    """Highest COM position: the stored maximum, refined where v_z changes sign."""
    best = y[0, lay.Z]
    for i in range(y.shape[0]):
        best = max(best, y[i, lay.Z])
    state = np.empty(y.shape[1])
    for i in range(y.shape[0] - 1):
        a, b = y[i, lay.VZ], y[i + 1, lay.VZ]
        if a > 0.0 and b <= 0.0:
            h = t[i + 1] - t[i]
            theta = locate_root(_ROOT_VZ, y[i], f[i], y[i + 1], f[i + 1], h, p, kernel, a, b)
            hermite(y[i], f[i], y[i + 1], f[i + 1], h, theta, state)
            best = max(best, state[lay.Z])
    return best


@njit(cache=True)
def lateral(x, y, heading):
    """Signed offset to the left of the launch line through the origin, m."""
    return -x * math.sin(heading) + y * math.cos(heading)


@njit(cache=True)
def _cubic_range(v0, d0, v1, d1, low, high):
    """Smallest and largest value of a Hermite cubic on [0, 1] (ends and interior extrema).

    ``v0, v1`` are the end values, ``d0, d1`` the end slopes times the step;
    returns ``(min(low, ...), max(high, ...))``.
    """
    low = min(low, v0, v1)
    high = max(high, v0, v1)
    # p(s) = a s^3 + b s^2 + d0 s + v0 with the Hermite basis
    a = 2.0 * v0 + d0 - 2.0 * v1 + d1
    b = -3.0 * v0 - 2.0 * d0 + 3.0 * v1 - d1
    # p'(s) = 3 a s^2 + 2 b s + d0 = 0
    qa, qb, qc = 3.0 * a, 2.0 * b, d0
    roots = np.empty(2)
    count = 0
    if abs(qa) < 1e-300:
        if abs(qb) > 1e-300:
            roots[0] = -qc / qb
            count = 1
    else:
        disc = qb * qb - 4.0 * qa * qc
        if disc >= 0.0:
            r = math.sqrt(disc)
            roots[0] = (-qb - r) / (2.0 * qa)
            roots[1] = (-qb + r) / (2.0 * qa)
            count = 2
    for k in range(count):
        x = roots[k]
        if 0.0 < x < 1.0:
            value = ((a * x + b) * x + d0) * x + v0
            low = min(low, value)
            high = max(high, value)
    return low, high


@njit(cache=True)
def _drift_range(t, y, f, heading, x0, y0):
    """Smallest and largest lateral offset (left positive) from the launch line through ``(x0, y0)``.

    Exact on the Hermite interpolant.
    """
    low = high = lateral(y[0, lay.X] - x0, y[0, lay.Y] - y0, heading)
    for i in range(t.shape[0] - 1):
        h = t[i + 1] - t[i]
        v0 = lateral(y[i, lay.X] - x0, y[i, lay.Y] - y0, heading)
        v1 = lateral(y[i + 1, lay.X] - x0, y[i + 1, lay.Y] - y0, heading)
        d0 = h * lateral(f[i, lay.X], f[i, lay.Y], heading)
        d1 = h * lateral(f[i + 1, lay.X], f[i + 1, lay.Y], heading)
        low, high = _cubic_range(v0, d0, v1, d1, low, high)
    return low, high


@njit(cache=True)
def torque_flips(t, y, f, p, kernel, diag):
    """Every sign change of the COP-COM arm, located on the Hermite interpolant.

    Returns
    -------
    ndarray, shape (k, 6)
        Per flip: time (s), COM x, y, z (m), angle of attack (rad) and +1 if
        the COP is behind the COM afterwards, -1 if in front.
    """
    arm = diag[:, lay.D_ARM]
    n = arm.shape[0]
    count = 0
    for i in range(n - 1):
        if arm[i] * arm[i + 1] < 0.0 or (arm[i] != 0.0 and arm[i + 1] == 0.0):
            count += 1
    out = np.empty((count, 6))
    state = np.empty(y.shape[1])
    k = 0
    for i in range(n - 1):
        if arm[i] * arm[i + 1] < 0.0 or (arm[i] != 0.0 and arm[i + 1] == 0.0):
            h = t[i + 1] - t[i]
            theta = locate_root(lay.D_ARM, y[i], f[i], y[i + 1], f[i + 1], h, p, kernel, arm[i], arm[i + 1])
            hermite(y[i], f[i], y[i + 1], f[i + 1], h, theta, state)
            at = diagnostics(state.reshape((1, state.shape[0])), p, kernel)
            out[k, 0] = t[i] + theta * h
            out[k, 1] = state[lay.X]
            out[k, 2] = state[lay.Y]
            out[k, 3] = state[lay.Z]
            out[k, 4] = at[0, lay.D_AOA]
            out[k, 5] = 1.0 if arm[i + 1] > arm[i] else -1.0
            k += 1
    return out


@njit(cache=True)
def _linear(t, values, grid):
    """``np.interp(grid, t, values)`` for increasing ``grid`` inside ``[t[0], t[-1]]``."""
    out = np.empty(grid.shape[0])
    j = 0
    n = t.shape[0]
    for i in range(grid.shape[0]):
        while j < n - 2 and t[j + 1] < grid[i]:
            j += 1
        h = t[j + 1] - t[j] if n > 1 else 0.0
        frac = 0.0 if h <= 0.0 else min(1.0, max(0.0, (grid[i] - t[j]) / h))
        out[i] = values[j] + frac * (values[j + 1] - values[j]) if n > 1 else values[0]
    return out


@njit(cache=True)
def phases(t, f, diag, p, out):
    """Fill the phase entries of a summary vector (see :data:`PHASE_SETTLE_RATE`).

    The load factor comes from the stored vertical accelerations ``f[:, VZ]``
    and the angle of attack from ``diag``, both at the integrator's steps.
    """
    out[S_FIRST_PHASE_RISE] = math.nan
    out[S_FIRST_PHASE_END] = math.nan
    out[S_EQUILIBRIUM_AOA] = math.nan
    out[S_EQUILIBRIUM_LOAD] = math.nan
    out[S_SECOND_DROP] = math.nan
    if p[lay.AERO_ON] == 0.0 or t[-1] < 4 * PHASE_GRID_STEP:
        return
    gravity = p[lay.GRAVITY]
    grid = uniform_grid(t[-1], PHASE_GRID_STEP)
    load = _linear(t, (f[:, lay.VZ] + gravity) / gravity, grid)
    aoa = _linear(t, diag[:, lay.D_AOA], grid)
    m = grid.shape[0]
    start = -1
    for i in range(1, m):
        # the derivative of np.gradient: central inside, one-sided at the end
        if i < m - 1:
            rate = (load[i + 1] - load[i - 1]) / (grid[i + 1] - grid[i - 1])
        else:
            rate = (load[i] - load[i - 1]) / (grid[i] - grid[i - 1])
        near_weight = abs(load[i] - 1.0) <= EQUILIBRIUM_LOAD_BAND
        if abs(rate) <= PHASE_SETTLE_RATE and near_weight and aoa[i] < EQUILIBRIUM_MAX_AOA:
            start = i
            break
    if start < 0:
        return
    stop = m - 1
    dropped = False
    running = load[start]
    for i in range(start, m):
        running = max(running, load[i])
        if load[i] < running - PHASE_DROP_LOAD:
            stop = i
            dropped = True
            break
    out[S_FIRST_PHASE_RISE] = 1.0 if load[start] < load[0] else 0.0
    out[S_FIRST_PHASE_END] = grid[start]
    out[S_EQUILIBRIUM_AOA] = np.median(aoa[start : stop + 1])
    out[S_EQUILIBRIUM_LOAD] = load[start]
    if dropped:
        out[S_SECOND_DROP] = grid[stop]


@njit(cache=True)
def summarize(t, y, f, diag, status, p, kernel, heading, out):
    """Fill ``out`` (shape ``(N_SUMMARY,)``) for one flight.

    ``diag`` holds the diagnostics at the stored states, as the integrator kept them
    (:func:`integrators.integrate_diagnosed`) or :func:`interpolation.diagnostics` computes them.
    """
    n = t.shape[0]
    last = y[n - 1]
    out[S_STATUS] = status
    out[S_END_T] = t[n - 1]
    out[S_END_X] = last[lay.X]
    out[S_END_Y] = last[lay.Y]
    out[S_END_Z] = last[lay.Z]
    landed = status == lay.LANDED
    # from the release point on the ground (the origin unless the launch stands elsewhere)
    x0 = p[lay.RELEASE_X]
    y0 = p[lay.RELEASE_Y]
    out[S_DISTANCE] = math.hypot(last[lay.X] - x0, last[lay.Y] - y0) if landed else math.nan
    out[S_DRIFT] = lateral(last[lay.X] - x0, last[lay.Y] - y0, heading) if landed else math.nan
    out[S_MAX_HEIGHT] = _apex(t, y, f, p, kernel)
    # the two sides separately (the release lies on the launch line, so neither is negative):
    # one signed extreme flips its sign from flight to flight and means nothing in statistics
    right, left = _drift_range(t, y, f, heading, x0, y0)
    out[S_MAX_DRIFT_LEFT] = max(left, 0.0)
    out[S_MAX_DRIFT_RIGHT] = max(-right, 0.0)
    out[S_MAX_ABS_DRIFT] = max(left, -right, 0.0)
    out[S_END_SPEED] = diag[n - 1, lay.D_SPEED]
    out[S_END_SPIN] = diag[n - 1, lay.D_OMEGA]
    out[S_END_AOA] = diag[n - 1, lay.D_AOA]
    flips = torque_flips(t, y, f, p, kernel, diag) if p[lay.AERO_ON] != 0.0 else np.empty((0, 6))
    out[S_FLIPS] = flips.shape[0]
    out[S_FLIP_T] = flips[0, 0] if flips.shape[0] else math.nan
    out[S_FLIP_X] = flips[0, 1] if flips.shape[0] else math.nan
    out[S_FLIP_AOA] = flips[0, 4] if flips.shape[0] else math.nan
    phases(t, f, diag, p, out)
    out[S_STEPS] = n - 1
