"""Time integration of one flight until the tip reaches the ground.

Methods
-------
``euler``
    The paper's forward Euler (section 'Basic Mechanics'), in its update
    order: the velocity and position from the values at ``t_n``, the
    angular momentum direction from ``L_n + dt M_n`` and its magnitude from
    ``|L_n| - dt * T_w`` (the wall-shear torque, eq:RotDecreaseEquation with
    the time step the printed equation omits).  First order.
``ab2``, ``ab3``
    Adams-Bashforth of second and third order, the paper's check of the
    Euler method ("insignificant discrepancy").  Started with classical RK4
    steps so that the start does not spoil the order (Hairer, Norsett &
    Wanner, *Solving ODEs I*, sec. III.1).
``rk4``
    Classical fourth-order Runge-Kutta.
``rk45``
    Dormand-Prince 5(4) with local extrapolation and the usual step-size
    control (Dormand & Prince 1980; Hairer, Norsett & Wanner, sec. II.4),
    the default.

The Runge-Kutta methods are data, a tableau each (:mod:`ringwing.core.tableaux`), taken by one
step function (:func:`rk_step`); every method runs in the one loop of :func:`integrate`, which
shares the guards, the storage and the event location between fixed and adaptive steps.

The landing is located exactly on the cubic Hermite interpolant of the last
step (:mod:`ringwing.core.interpolation`), not at the step after.

Conservation checks
-------------------
No force of the model adds energy: gravity is conservative, drag opposes
the velocity and lift is normal to it by construction (eq:liftDirection),
so the mechanical energy per mass ``e = |v|^2/2 + g z`` can only fall; no
torque adds spin: the aerodynamic torque is normal to ``L`` and the wall
shear reduces ``|L|`` (eq:RotDecreaseEquation).  A step is *unphysical*
when it ends with ``e > e_0 + ENERGY_TOLERANCE * (|v_0|^2/2 + g (h_tip + x_com))``
(the energy scale of the launch, positive because the tip starts above
ground and the COM lies ``x_com`` behind it) or with
``|L| > (1 + SPIN_TOLERANCE) |L_0|``; the flight then ends with
``layout.UNPHYSICAL`` at the last step before it.  Comparing with the launch
values rather than step by step leaves room for the truncation error of a
step (lift does work numerically) without ever calling a physical flight
unphysical.
"""

from __future__ import annotations

import math

import numpy as np

from . import layout as lay
from ._cache import njit
from .dynamics import rhs, tip_height
from .interpolation import ROOT_TIP_HEIGHT, hermite, locate_root
from .rigid import axial_spin, symmetry_axis

# the explicit Runge-Kutta methods are data: one step function (rk_step) for all of them
from .tableaux import DORMAND_PRINCE, RK4
from .wind import steady_uniform

# The tableaux' arrays as module globals: numba compiles them into the loop as constants (the
# step's loops over the stages then unroll and skip the zero weights at compile time).
_DP_A, _DP_SCALE, _DP_B, _DP_DIVISOR, _DP_E, _DP_ORDER = DORMAND_PRINCE
_RK4_A, _RK4_SCALE, _RK4_B, _RK4_DIVISOR, _RK4_E, _RK4_ORDER = RK4

# Step-size control of the adaptive method (as in Hairer, Norsett & Wanner).
SAFETY = 0.9
MIN_FACTOR = 0.2
MAX_FACTOR = 10.0
#: Smallest adaptive step (s); below it the flight ends with STEP_TOO_SMALL.
MIN_STEP = 1e-10
#: First trial step of the adaptive method (s); the controller grows it.
FIRST_STEP = 1e-3
#: Largest rise of the mechanical energy above its launch value, as a fraction of the launch's
#: energy scale (module docstring), before a step counts as unphysical.
ENERGY_TOLERANCE = 1e-2
#: Largest rise of |L| above its launch value (a fraction) before a step counts as unphysical.
SPIN_TOLERANCE = 1e-2


@njit(cache=True)
def _grow(t, y, f, d, n):
    """Double the storage when ``n`` rows are used (``d``, the diagnostics, only if it is kept)."""
    if n < t.shape[0]:
        return t, y, f, d
    size = 2 * t.shape[0]
    t2 = np.empty(size)
    y2 = np.empty((size, y.shape[1]))
    f2 = np.empty((size, y.shape[1]))
    t2[:n] = t[:n]
    y2[:n] = y[:n]
    f2[:n] = f[:n]
    if d.shape[0] > 1:
        d2 = np.empty((size, lay.N_DIAG))
        d2[:n] = d[:n]
        d = d2
    return t2, y2, f2, d


@njit(cache=True)
def _conservation_limits(y0, p):
    """Largest energy per mass and |L| a physical flight from ``y0`` can have (module docstring).

    The energy is the one in the air's frame, ``|v - w|^2/2 + g z`` (in still air the ground's).
    """
    gravity = p[lay.GRAVITY]
    # in a steady uniform wind the air's frame is inertial and the model's forces do no work in it
    # (Galilean invariance); in still air w = 0 and these are the ground-frame numbers, bit for bit
    ux = y0[lay.VX] - p[lay.WIND_X]
    uy = y0[lay.VY] - p[lay.WIND_Y]
    uz = y0[lay.VZ] - p[lay.WIND_Z]
    speed2 = ux**2 + uy**2 + uz**2
    energy = 0.5 * speed2 + gravity * y0[lay.Z]
    scale = 0.5 * speed2 + gravity * (tip_height(y0, p) + p[lay.X_COM])
    return energy + ENERGY_TOLERANCE * scale, (1.0 + SPIN_TOLERANCE) * _spin_momentum(y0, p)


@njit(cache=True)
def _spin_momentum(y, p):
    """What no torque of the model raises: ``|L|``, or the rigid body's spin part ``|<L, n>|``.

    A rigid body's torques can feed its nutation (``<L, M>`` is not 0 when ``L`` is off the axis),
    but only the torque along the axis changes its spin (:mod:`ringwing.core.rigid`).
    """
    if y.shape[0] == lay.N_STATE_RIGID:
        return axial_spin(y, p)
    return math.sqrt(y[lay.LX] ** 2 + y[lay.LY] ** 2 + y[lay.LZ] ** 2)


@njit(cache=True)
def _unphysical(y, p, energy_max, lmag_max, t):
    """True if the state ``y`` at ``t`` has more energy (in the air's frame) or spin than the launch allows.

    The air's frame moves with the wind ``w``: its height is ``z - w_z t``.  A wind that changes
    with height or place (a profile, gusts) can feed a body energy (as the wind shear feeds an
    albatross in dynamic soaring), so only the spin is bounded then.
    """
    lmag = _spin_momentum(y, p)
    if p[lay.EXTRAS] != 0.0 and not steady_uniform(p):
        return not (lmag <= lmag_max)
    # in still air w = 0: the ground-frame energy, bit for bit (v - 0 = v, z - 0 t = z)
    ux = y[lay.VX] - p[lay.WIND_X]
    uy = y[lay.VY] - p[lay.WIND_Y]
    uz = y[lay.VZ] - p[lay.WIND_Z]
    energy = 0.5 * (ux**2 + uy**2 + uz**2) + p[lay.GRAVITY] * (y[lay.Z] - p[lay.WIND_Z] * t)
    return not (energy <= energy_max and lmag <= lmag_max)


@njit(cache=True)
def _disc_end(y, p, diag):
    """A disc's own ends (``layout.OK`` for a ring): its axis turning faster than the spin allows.

    The full rigid body holds at any spin: it has no such end.
    """
    if p[lay.RIM_RADIUS] <= 0.0 or y.shape[0] == lay.N_STATE_RIGID:
        return lay.OK
    lmag = math.sqrt(y[lay.LX] ** 2 + y[lay.LY] ** 2 + y[lay.LZ] ** 2)
    omega = lmag / p[lay.SPIN_INERTIA]
    # the axis turns at |M_perp| / |L|; the aerodynamic torque is normal to L (D_TORQUE its size)
    if diag[lay.D_TORQUE] / lmag > lay.GYROSCOPIC_LIMIT * omega:
        return lay.NOT_GYROSCOPIC
    return lay.OK


@njit(cache=True)
def _touchdown_status(y, p):
    """``LANDED``, or ``LANDED_INVERTED`` for a disc whose upper normal points down."""
    if p[lay.RIM_RADIUS] <= 0.0:
        return lay.LANDED
    if y.shape[0] == lay.N_STATE_RIGID:
        upside_down = symmetry_axis(y)[2] < 0.0
    else:
        upside_down = p[lay.SPIN_SIGN] * y[lay.LZ] < 0.0
    if upside_down:
        return lay.LANDED_INVERTED
    return lay.LANDED


@njit(cache=True)
def _land(t0, y0, f0, y1, f1, h, p, kernel, g0, g1, y_out, f_out, diag):
    """Landing time and state inside the step ``[t0, t0 + h]``."""
    theta = locate_root(ROOT_TIP_HEIGHT, y0, f0, y1, f1, h, p, kernel, g0, g1)
    hermite(y0, f0, y1, f1, h, theta, y_out)
    if rhs(y_out, p, kernel, f_out, diag) != lay.OK:
        # the model is not defined at the touchdown state: keep the slope of the step
        for i in range(y0.shape[0]):
            f_out[i] = (y1[i] - y0[i]) / h
    return t0 + theta * h


@njit(cache=True)
def _euler_step(y, f, h, diag, out):
    """The paper's Euler update; ``diag`` holds the torques at ``y``.

    The rigid body's state steps as it is, its quaternion brought back to unit length.
    """
    if y.shape[0] == lay.N_STATE_RIGID:
        for i in range(lay.N_STATE_RIGID):
            out[i] = y[i] + h * f[i]
        norm = math.sqrt(out[lay.QW] ** 2 + out[lay.QX] ** 2 + out[lay.QY] ** 2 + out[lay.QZ] ** 2)
        for i in range(lay.QW, lay.N_STATE_RIGID):
            out[i] /= norm
        return lay.OK
    for i in range(lay.LX):
        out[i] = y[i] + h * f[i]
    lmag = math.sqrt(y[lay.LX] ** 2 + y[lay.LY] ** 2 + y[lay.LZ] ** 2)
    dx = y[lay.LX] + h * diag[lay.D_TORQUE_X]
    dy = y[lay.LY] + h * diag[lay.D_TORQUE_Y]
    dz = y[lay.LZ] + h * diag[lay.D_TORQUE_Z]
    dnorm = math.sqrt(dx * dx + dy * dy + dz * dz)
    new_mag = lmag - h * diag[lay.D_SPIN_TORQUE]
    if new_mag <= 0.0:
        return lay.SPIN_STOPPED
    out[lay.LX] = dx / dnorm * new_mag
    out[lay.LY] = dy / dnorm * new_mag
    out[lay.LZ] = dz / dnorm * new_mag
    return lay.OK


@njit(cache=True)
def _error_norm(y, y_new, err, atol, rtol):
    total = 0.0
    n_state = y.shape[0]
    for i in range(n_state):
        scale = atol[i] + rtol * max(abs(y[i]), abs(y_new[i]))
        total += (err[i] / scale) ** 2
    return math.sqrt(total / n_state)


# The state's loops below run over the gyroscopic model's N_STATE entries with a bound known at
# compile time (numba unrolls them, as before the rigid body), then over the rigid body's
# quaternion, a loop of no iteration for the gyroscopic model.


@njit(cache=True, inline="always")
def _scale_into(out, w, kj, lo, hi):
    for i in range(lo, hi):
        out[i] = w * kj[i]


@njit(cache=True, inline="always")
def _add_scaled(out, w, kj, lo, hi):
    for i in range(lo, hi):
        out[i] += w * kj[i]


@njit(cache=True, inline="always")
def _step_from(out, y, hs, lo, hi):
    for i in range(lo, hi):
        out[i] = y[i] + hs * out[i]


@njit(cache=True, inline="always")
def _weighted_sum(weights, k, count, out):
    """``out[i] = sum_j weights[j] k[j, i]`` over the first ``count`` stages, non-zero weights only.

    The terms are added in the order of ``j`` for every ``i``, as the methods' published code
    adds them; the loop over ``i`` inside has no branch.
    """
    first = True
    n_state = out.shape[0]
    for j in range(count):
        w = weights[j]
        if w == 0.0:
            continue
        kj = k[j]
        if first:
            _scale_into(out, w, kj, 0, lay.N_STATE)
            _scale_into(out, w, kj, lay.N_STATE, n_state)
            first = False
        else:
            _add_scaled(out, w, kj, 0, lay.N_STATE)
            _add_scaled(out, w, kj, lay.N_STATE, n_state)
    if first:
        for i in range(n_state):
            out[i] = 0.0


@njit(cache=True, inline="always")
def rk_step(a, scale, b, divisor, y, h, p, kernel, k, tmp, out, diag):
    """One step of an explicit Runge-Kutta method given as data (:mod:`ringwing.core.tableaux`).

    ``k[0]`` holds the derivative at ``y``; the stages go to ``k[1:s]`` and the new state to
    ``out`` (``tmp`` is work space).  Returns ``layout.OK`` or the termination code of a stage
    whose state the model does not cover.
    """
    n_state = y.shape[0]
    stages = b.shape[0]
    for st in range(1, stages):
        hs = h * scale[st]
        _weighted_sum(a[st], k, st, tmp)
        _step_from(tmp, y, hs, 0, lay.N_STATE)
        _step_from(tmp, y, hs, lay.N_STATE, n_state)
        status = rhs(tmp, p, kernel, k[st], diag)
        if status != lay.OK:
            return status
    hb = h / divisor
    _weighted_sum(b, k, stages, out)
    _step_from(out, y, hb, 0, lay.N_STATE)
    _step_from(out, y, hb, lay.N_STATE, n_state)
    return lay.OK


@njit(cache=True)
def _adams_bashforth(order, y, f, f_prev, f_prev2, h, out):
    """Adams-Bashforth of order 2 or 3 from the derivatives at the last steps."""
    for i in range(y.shape[0]):
        if order == 2:
            out[i] = y[i] + h * (1.5 * f[i] - 0.5 * f_prev[i])
        else:
            out[i] = y[i] + h * (23.0 * f[i] - 16.0 * f_prev[i] + 5.0 * f_prev2[i]) / 12.0


@njit(cache=True)
def integrate(method, y0, p, kernel, dt, rtol, max_step, t_max, max_steps):
    """Integrate one flight: :func:`integrate_diagnosed` without the diagnostics (see there)."""
    t, y, f, _, status = _integrate(method, y0, p, kernel, dt, rtol, max_step, t_max, max_steps, False)
    return t, y, f, status


@njit(cache=True)
def integrate_diagnosed(method, y0, p, kernel, dt, rtol, max_step, t_max, max_steps):
    """:func:`integrate`, and the diagnostics at the stored states as a fourth array.

    The diagnostics of a stored state are those its derivative was computed with, kept instead
    of computed again: the same numbers, bit for bit, as :func:`interpolation.diagnostics` of the
    stored states (NaN where the model is not defined, as there), which the batch's summaries
    would otherwise spend about a seventh of a flight's time on.

    Returns
    -------
    t, y, f, status
        As :func:`integrate`.
    d : ndarray, shape (n, N_DIAG)
        Between ``f`` and ``status``: the diagnostics at the stored states.
    """
    return _integrate(method, y0, p, kernel, dt, rtol, max_step, t_max, max_steps, True)


@njit(cache=True)
def _integrate(method, y0, p, kernel, dt, rtol, max_step, t_max, max_steps, keep_diagnostics):
    """Integrate one flight with the method code of :data:`layout.METHODS`, until the tip lands.

    One loop for every method: the step is the method's (the paper's Euler update, an
    Adams-Bashforth step, or a Runge-Kutta tableau of :mod:`ringwing.core.tableaux`); the step
    size is ``dt`` for the fixed-step methods and chosen by the error estimate for ``rk45``; the
    guards (time, step budget, conservation), the storage and the location of the landing on
    the step's Hermite interpolant are shared.

    ``dt`` is used by the fixed-step methods, ``rtol`` and ``max_step`` by ``rk45``, whose error
    is measured against ``atol + rtol * |y|`` per component with ``atol = rtol * (1 m, 1 m/s,
    |L0|)``, so ``rtol`` sets the accuracy in every unit; ``max_steps`` counts its accepted and
    rejected steps.  ``keep_diagnostics`` keeps the diagnostics at the stored states.

    Returns
    -------
    t : ndarray, shape (n,)
    y, f : ndarray, shape (n, 9)
        States and their derivatives at the stored times; the last row is the touchdown when
        ``status == LANDED``.
    d : ndarray, shape (n, N_DIAG), or (1, N_DIAG) without ``keep_diagnostics``
        The diagnostics at the stored states (see :func:`integrate_diagnosed`).
    status : int
        A termination code of :mod:`ringwing.core.layout`; ``MAX_STEPS`` once ``max_steps``
        steps are taken without landing.
    """
    n_state = y0.shape[0]  # the gyroscopic model's 9, or the rigid body's 13 (layout)
    adaptive = method == lay.RK45
    # rk45's tableau, or rk4's (rk4 itself, and the start of the Adams-Bashforth methods)
    capacity = 512 if adaptive else min(int(t_max / dt) + 3, 1 << 14)
    exponent = -1.0 / _DP_ORDER  # of the step-size controller (-1/5 for Dormand-Prince)
    stages = max(_DP_B.shape[0], _RK4_B.shape[0])
    t = np.empty(capacity)
    y = np.empty((capacity, n_state))
    f = np.empty((capacity, n_state))
    # every stored row of d is written whole: the diagnostics of its state, NaN where rhs does not
    # reach (as interpolation.diagnostics makes them)
    d = np.empty((capacity if keep_diagnostics else 1, lay.N_DIAG))
    diag = np.empty(lay.N_DIAG)
    diag_cur = np.full(lay.N_DIAG, math.nan)  # the diagnostics at the current state (Euler's torques)
    k = np.empty((stages, n_state))
    tmp = np.empty(n_state)
    y_new = np.empty(n_state)
    f_new = np.empty(n_state)
    f_prev = np.zeros(n_state)
    f_prev2 = np.zeros(n_state)
    err = np.empty(n_state)
    atol = np.empty(n_state)
    l0 = math.sqrt(y0[lay.LX] ** 2 + y0[lay.LY] ** 2 + y0[lay.LZ] ** 2)
    for i in range(n_state):
        # the quaternion's components are of order 1, as positions in m and velocities in m/s
        atol[i] = rtol * (l0 if lay.LX <= i <= lay.LZ else 1.0)

    y[0] = y0
    t[0] = 0.0
    status = rhs(y[0], p, kernel, f[0], diag_cur)
    if keep_diagnostics:
        d[0] = diag_cur
    if status != lay.OK:
        return t[:1], y[:1], f[:1], d[:1], status
    g_old = tip_height(y[0], p)
    energy_max, lmag_max = _conservation_limits(y0, p)
    n = 1
    step = 0  # accepted steps (the fixed-step methods' time is step * dt, not a running sum)
    attempts = 0
    t_cur = 0.0
    h = min(FIRST_STEP, max_step) if adaptive else dt
    err_norm = 0.0
    status = lay.MAX_TIME
    while True:
        # --- guards before the step
        if adaptive:
            if t_cur >= t_max:
                status = lay.MAX_TIME
                break
            if attempts >= max_steps:
                status = lay.MAX_STEPS
                break
            attempts += 1
            h = min(h, max_step, t_max - t_cur)
            if h < MIN_STEP:
                status = lay.STEP_TOO_SMALL
                break
        else:
            t_cur = step * dt
            if t_cur >= t_max:
                status = lay.MAX_TIME
                break
            if step >= max_steps:
                status = lay.MAX_STEPS
                break
        cur = n - 1
        yc = y[cur]
        fc = f[cur]
        # --- the step: the method's own
        if method == lay.EULER:
            s = _euler_step(yc, fc, h, diag_cur, y_new)
        elif (method == lay.AB2 and step >= 1) or (method == lay.AB3 and step >= 2):
            _adams_bashforth(2 if method == lay.AB2 else 3, yc, fc, f_prev, f_prev2, h, y_new)
            s = lay.OK
        else:
            for i in range(n_state):
                k[0, i] = fc[i]
            if adaptive:
                s = rk_step(_DP_A, _DP_SCALE, _DP_B, _DP_DIVISOR, yc, h, p, kernel, k, tmp, y_new, diag)
            else:
                s = rk_step(_RK4_A, _RK4_SCALE, _RK4_B, _RK4_DIVISOR, yc, h, p, kernel, k, tmp, y_new, diag)
        if keep_diagnostics:  # the rows kept are the diagnostics of the new state alone
            diag[:] = math.nan
        s_new = rhs(y_new, p, kernel, f_new, diag) if s == lay.OK else s
        if adaptive:
            if s_new != lay.OK:
                if s_new == lay.NON_FINITE or s_new == lay.SPIN_STOPPED:
                    status = s_new
                    break
                # a stage left the aerodynamic model's range: approach the edge with smaller steps
                if h <= 4.0 * MIN_STEP:
                    status = s_new
                    break
                h *= 0.25
                continue
            # the embedded estimate over the stages and, last, the derivative at the new state
            n_stages = _DP_B.shape[0]
            _weighted_sum(_DP_E, k, n_stages, err)
            for i in range(n_state):
                err[i] = h * (err[i] + _DP_E[n_stages] * f_new[i])
            err_norm = _error_norm(yc, y_new, err, atol, rtol)
            if not math.isfinite(err_norm):
                h *= 0.25
                continue
            if err_norm > 1.0:
                h *= max(MIN_FACTOR, SAFETY * err_norm**exponent)
                continue
            if _unphysical(y_new, p, energy_max, lmag_max, t_cur + h):
                status = lay.UNPHYSICAL
                break
            g_new = tip_height(y_new, p)
        else:
            if s != lay.OK:  # a stage of the step itself failed
                status = s
                break
            g_new = tip_height(y_new, p)
            if not math.isfinite(g_new):
                status = lay.NON_FINITE
                break
            if _unphysical(y_new, p, energy_max, lmag_max, t_cur + h):
                status = lay.UNPHYSICAL
                break
        # --- storage and the landing
        t, y, f, d = _grow(t, y, f, d, n)
        if g_new <= 0.0 and g_old > 0.0:
            if s_new != lay.OK:  # the model is not defined at the new state: the step's slope
                for i in range(n_state):
                    f_new[i] = (y_new[i] - y[cur, i]) / h
            if keep_diagnostics:
                diag[:] = math.nan
            t[n] = _land(t_cur, y[cur], f[cur], y_new, f_new, h, p, kernel, g_old, g_new, y[n], f[n], diag)
            if keep_diagnostics:
                d[n] = diag
            status = _touchdown_status(y[n], p)
            n += 1
            break
        if s_new != lay.OK:
            status = s_new
            break
        if p[lay.EXTRAS] != 0.0 and _disc_end(y_new, p, diag) != lay.OK:
            status = lay.NOT_GYROSCOPIC  # the flight ends at the last state the model held for
            break
        # --- accept
        if method == lay.AB2 or method == lay.AB3:  # their history of derivatives
            for i in range(n_state):
                f_prev2[i] = f_prev[i]
                f_prev[i] = fc[i]
        step += 1
        t_cur = t_cur + h if adaptive else step * dt
        t[n] = t_cur
        y[n] = y_new
        f[n] = f_new
        if keep_diagnostics:
            d[n] = diag
        if method == lay.EULER:  # the torques at the new state, for the next Euler update
            for i in range(lay.N_DIAG):
                diag_cur[i] = diag[i]
        n += 1
        g_old = g_new
        if adaptive:
            factor = MAX_FACTOR if err_norm == 0.0 else min(MAX_FACTOR, SAFETY * err_norm**exponent)
            h *= factor
    return t[:n].copy(), y[:n].copy(), f[:n].copy(), d[: n if keep_diagnostics else 1].copy(), status
