"""A compiled pre-check of the validity checks: can any of them fire for these launches?

:func:`ringwing.validity.check_flights` refuses or warns about flights outside the model's
validity; for almost every flight none of its checks fires, and evaluating them with numpy on
one flight costs more than the flight itself.  :func:`quiet_launches` evaluates the same
quantities (the launch speed, spin and angle of attack, the surface speed, the linearised rates
of :func:`ringwing.validity.launch_rates`, the Reynolds numbers) in one compiled loop and answers
whether every check is clear of its limit by the relative margin :data:`MARGIN`.  Only then does
``check_flights`` return at once; otherwise it runs its own numpy checks, which alone word the
messages (so a flight near a limit is judged exactly as before).

All values SI; the limits come in :data:`N_LIMITS` slots (the ``LIMIT_*`` indices below).
"""

from __future__ import annotations

import math

import numpy as np

from . import aerokernel as ak
from . import layout as lay
from ._cache import njit
from .wind import launch_air

#: A check counts as clear when its quantity is this far (relative) inside its limit.
MARGIN = 1e-6

# --- the limits vector -------------------------------------------------------------------------
LIMIT_SPEED = 0  #: largest speed (Mach limit), m/s
LIMIT_SCALE_REFUSE_LOW, LIMIT_SCALE_REFUSE_HIGH = 1, 2  #: scale factors refused outside
LIMIT_SCALE_WARN_LOW, LIMIT_SCALE_WARN_HIGH = 3, 4  #: scale factors warned about outside
LIMIT_STEP_FACTOR = 5  #: safety * stability interval of a fixed-step method (0: adaptive)
LIMIT_DT = 6  #: the fixed step, s
LIMIT_MODEL = 7  #: 1 with an aerodynamic model, 0 for the parabola (only refusals of speed)
LIMIT_REYNOLDS_LOW, LIMIT_REYNOLDS_HIGH = 8, 9  #: the table's Reynolds range (NaN: none)
LIMIT_REFERENCE_LENGTH = 10  #: the model's reference length, m (NaN: none)
LIMIT_TRANSITION_REYNOLDS = 11  #: surface Reynolds number of the laminar wall shear
LIMIT_GYROSCOPIC_RATIO = 12  #: precession over spin rate
LIMIT_THEORY_AOA = 13  #: largest angle of attack of an analytic theory, rad (inf: not a theory)
LIMIT_BODY_LENGTH = 14  #: the body's axial length, m
N_LIMITS = 15


@njit(cache=True)
def _piece_value_and_slope(coef, breaks, x):
    n = breaks.size - 1
    i = np.searchsorted(breaks, x, side="right") - 1
    i = min(max(i, 0), n - 1)
    dx = x - breaks[i]
    c0, c1, c2, c3 = coef[0, i], coef[1, i], coef[2, i], coef[3, i]
    return ((c0 * dx + c1) * dx + c2) * dx + c3, (3.0 * c0 * dx + 2.0 * c1) * dx + c2


@njit(cache=True)
def _spin_factor(spin_poly, row, w):
    return ((spin_poly[row, 3] * w + spin_poly[row, 2]) * w + spin_poly[row, 1]) * w + spin_poly[row, 0]


@njit(cache=True)
def _clear_below(value, limit):
    """value is clearly below limit (NaN is never clear)."""
    return value < limit * (1.0 - MARGIN) if limit > 0.0 else value < limit - MARGIN * abs(limit)


@njit(cache=True)
def _clear_above(value, limit):
    return value > limit * (1.0 + MARGIN) if limit > 0.0 else value > limit + MARGIN * abs(limit)


@njit(cache=True)
def quiet_launches(y0s, params, breaks, cl_coef, cd_coef, cop_coef, spin_poly, scalars, limits):
    """True when no check of :func:`ringwing.validity.check_flights` can fire for any flight.

    Parameters
    ----------
    y0s : ndarray, shape (n, 9)
    params : ndarray, shape (n, N_PARAMS)
    breaks, cl_coef, cd_coef, cop_coef, spin_poly, scalars
        The fields of the :class:`~ringwing.core.aerokernel.AeroKernel`.
    limits : ndarray, shape (N_LIMITS,)
        The limits of the checks (the ``LIMIT_*`` slots).
    """
    speed_limit = limits[LIMIT_SPEED]
    with_model = limits[LIMIT_MODEL] != 0.0
    spin_max = scalars[ak.SPIN_MAX]
    area = scalars[ak.REFERENCE_AREA]
    length = limits[LIMIT_REFERENCE_LENGTH]
    # the highest COP at the breaks up to 90 deg, scaled below by each flight's cop scale
    cop_max = -math.inf
    for j in range(breaks.size - 1):
        if breaks[j] <= math.pi / 2 + 1e-9:
            cop_max = max(cop_max, cop_coef[3, j])
    for k in range(y0s.shape[0]):
        y, p = y0s[k], params[k]
        # the air's velocity against the body: the ground velocity less the wind (core.wind)
        vx, vy, vz, allowance = launch_air(y, p)
        speed = math.hypot(math.hypot(vx, vy), vz)
        lmag = math.hypot(math.hypot(y[lay.LX], y[lay.LY]), y[lay.LZ])
        if not (math.isfinite(speed) and math.isfinite(lmag) and lmag > 0.0):
            return False
        omega = lmag / p[lay.SPIN_INERTIA]
        sign = p[lay.SPIN_SIGN]
        ax, ay, az = sign * y[lay.LX] / lmag, sign * y[lay.LY] / lmag, sign * y[lay.LZ] / lmag
        cos_aoa = (ax * vx + ay * vy + az * vz) / (speed if speed > 0 else 1.0)
        aoa = math.acos(min(max(cos_aoa, -1.0), 1.0))
        surface = math.hypot(omega * p[lay.SPIN_RADIUS], speed)
        aero_on = p[lay.AERO_ON] != 0.0
        if aero_on and not (_clear_below(speed, speed_limit) and _clear_below(surface, speed_limit)):
            return False
        for slot in (lay.CL_SCALE, lay.CD_SCALE, lay.COP_SCALE, lay.SHEAR_SCALE):
            s = p[slot]
            if aero_on and not (
                _clear_above(s, limits[LIMIT_SCALE_REFUSE_LOW])
                and _clear_below(s, limits[LIMIT_SCALE_REFUSE_HIGH])
            ):
                return False
            if with_model and not (
                _clear_above(s, limits[LIMIT_SCALE_WARN_LOW])
                and _clear_below(s, limits[LIMIT_SCALE_WARN_HIGH])
            ):
                return False
        if not with_model:
            continue
        # the linearised rates at launch (validity.launch_rates)
        tip_z = y[lay.Z] + p[lay.X_COM] * az
        speed_max = math.sqrt(speed**2 + 2.0 * p[lay.GRAVITY] * max(tip_z + p[lay.X_COM], 0.0)) + allowance
        x = min(aoa, breaks[-1])
        w = min(omega, spin_max)
        cl_slope = _piece_value_and_slope(cl_coef, breaks, x)[1]
        cd = _piece_value_and_slope(cd_coef, breaks, x)[0]
        cop = _piece_value_and_slope(cop_coef, breaks, x)[0]
        cl_slope = abs(cl_slope * _spin_factor(spin_poly, ak.SPIN_CL, w) * p[lay.CL_SCALE])
        cd = abs(cd * _spin_factor(spin_poly, ak.SPIN_CD, w) * p[lay.CD_SCALE])
        cop = cop * _spin_factor(spin_poly, ak.SPIN_COP, w) * p[lay.COP_SCALE]
        arm = abs(cop - p[lay.X_COM])
        rho, mass = p[lay.RHO], p[lay.MASS]
        on = 1.0 if aero_on else 0.0
        lift = rho * speed_max * area * cl_slope / (2.0 * mass) * on
        precession = 0.5 * rho * speed_max**2 * area * cl_slope * arm / (p[lay.SPIN_INERTIA] * omega) * on
        drag = rho * speed_max * area * cd / mass * on
        fastest = max(math.hypot(lift, precession), drag)
        if not math.isfinite(fastest):
            return False
        factor = limits[LIMIT_STEP_FACTOR]
        if factor > 0.0 and fastest > 0.0 and not _clear_below(limits[LIMIT_DT], factor / fastest):
            return False
        nu = p[lay.NU]
        low, high = limits[LIMIT_REYNOLDS_LOW], limits[LIMIT_REYNOLDS_HIGH]
        if math.isfinite(low) and math.isfinite(length):
            reynolds = speed * length / nu
            if not (_clear_above(reynolds, low) and _clear_below(reynolds, high)):
                return False
        if math.isfinite(spin_max) and not _clear_below(omega, spin_max):
            return False
        if math.isfinite(length) and not _clear_below(
            surface * length / nu, limits[LIMIT_TRANSITION_REYNOLDS]
        ):
            return False
        if not _clear_below(precession / omega, limits[LIMIT_GYROSCOPIC_RATIO]):
            return False
        if not _clear_below(aoa, limits[LIMIT_THEORY_AOA]):
            return False
        if not _clear_below(cop_max * p[lay.COP_SCALE], limits[LIMIT_BODY_LENGTH]):
            return False
    return True


# --- along the flight (ringwing.validity.check_along_flight) ----------------------------------
#: Slots of the limits of :func:`quiet_flight`.
FLIGHT_REYNOLDS_LOW, FLIGHT_REYNOLDS_HIGH = 0, 1  #: the table's Reynolds range (NaN: none)
FLIGHT_REFERENCE_LENGTH = 2  #: the model's reference length, m (NaN: none)
FLIGHT_GYROSCOPIC_RATIO = 3  #: precession over spin rate
FLIGHT_AOA_END = 4  #: last angle of attack of the table's data, rad (inf: not followed)
N_FLIGHT_LIMITS = 5


@njit(cache=True)
def quiet_flight(diagnostics, params, breaks, cl_coef, spin_poly, scalars, limits):
    """True when no along-flight check can fire at any stored step after the release.

    The quantities of :func:`ringwing.validity.check_along_flight` (the Reynolds number, the
    precession ratio, the angle of attack) in one compiled loop over ``diagnostics`` (shape (n,
    N_DIAG)); the numpy checks run, and word the messages, only when this says no.  ``params``
    is one flight's vector; the kernel's fields as in :func:`quiet_launches`.
    """
    low, high = limits[FLIGHT_REYNOLDS_LOW], limits[FLIGHT_REYNOLDS_HIGH]
    length = limits[FLIGHT_REFERENCE_LENGTH]
    reynolds_on = math.isfinite(low) and math.isfinite(length)
    spin_max = scalars[ak.SPIN_MAX]
    half_rho_area = 0.5 * params[lay.RHO] * scalars[ak.REFERENCE_AREA]
    for i in range(1, diagnostics.shape[0]):
        d = diagnostics[i]
        speed, omega, aoa = d[lay.D_SPEED], d[lay.D_OMEGA], d[lay.D_AOA]
        if not (math.isfinite(speed) and math.isfinite(omega) and omega > 0.0):
            return False
        if reynolds_on:
            reynolds = speed * (length / params[lay.NU])
            if not (_clear_above(reynolds, low) and _clear_below(reynolds, high)):
                return False
        if not _clear_below(aoa, limits[FLIGHT_AOA_END]):
            return False
        cl_slope = _piece_value_and_slope(cl_coef, breaks, min(aoa, breaks[-1]))[1]
        factor = _spin_factor(spin_poly, ak.SPIN_CL, min(omega, spin_max))
        cl_slope = abs(cl_slope * factor * params[lay.CL_SCALE])
        ratio = half_rho_area * speed * speed * cl_slope * abs(d[lay.D_ARM])
        ratio /= params[lay.SPIN_INERTIA] * omega * omega
        if not _clear_below(ratio, limits[FLIGHT_GYROSCOPIC_RATIO]):
            return False
    return True


#: Columns of :func:`departures`: the Reynolds number below and above the table's range, the
#: precession ratio above its limit, the angle of attack beyond the table's data.
DEPART_REYNOLDS_LOW, DEPART_REYNOLDS_HIGH, DEPART_PRECESSION, DEPART_AOA = 0, 1, 2, 3
N_DEPARTURES = 4


@njit(cache=True)
def departures(t, diagnostics, params, breaks, cl_coef, spin_poly, scalars, limits, out):
    """The first time, s, at which each along-flight check fires after the release, into ``out``.

    The checks of :func:`ringwing.validity.check_along_flight`, exactly (no margin, as the numpy
    checks that word the messages): ``out[DEPART_*]`` is the first stored time at which its
    quantity is outside its range, not counting a run that starts at the release (the launch
    check's), NaN where it never is.  For a batch (:func:`ringwing.core.batch.fly_batch`), which
    keeps no steps.
    """
    low, high = limits[FLIGHT_REYNOLDS_LOW], limits[FLIGHT_REYNOLDS_HIGH]
    length = limits[FLIGHT_REFERENCE_LENGTH]
    reynolds_on = math.isfinite(low) and math.isfinite(length)
    spin_max = scalars[ak.SPIN_MAX]
    half_rho_area = 0.5 * params[lay.RHO] * scalars[ak.REFERENCE_AREA]
    for k in range(N_DEPARTURES):
        out[k] = math.nan
    leading = np.ones(N_DEPARTURES, dtype=np.bool_)  # still in a run that started at the release
    bad = np.zeros(N_DEPARTURES, dtype=np.bool_)
    for i in range(diagnostics.shape[0]):
        d = diagnostics[i]
        speed, omega, aoa = d[lay.D_SPEED], d[lay.D_OMEGA], d[lay.D_AOA]
        reynolds = speed * (length / params[lay.NU])
        bad[DEPART_REYNOLDS_LOW] = reynolds_on and reynolds < low
        bad[DEPART_REYNOLDS_HIGH] = reynolds_on and reynolds > high
        cl_slope = _piece_value_and_slope(cl_coef, breaks, min(aoa, breaks[-1]))[1]
        factor = _spin_factor(spin_poly, ak.SPIN_CL, min(omega, spin_max))
        slope = abs(cl_slope * factor * params[lay.CL_SCALE])
        ratio = half_rho_area * speed * speed * slope * abs(d[lay.D_ARM])
        divisor = params[lay.SPIN_INERTIA] * omega * omega
        ratio = ratio / divisor if divisor > 0.0 else (math.inf if ratio > 0.0 else math.nan)
        bad[DEPART_PRECESSION] = ratio > limits[FLIGHT_GYROSCOPIC_RATIO]
        bad[DEPART_AOA] = aoa > limits[FLIGHT_AOA_END]
        for k in range(N_DEPARTURES):
            if not bad[k]:
                leading[k] = False
            elif not leading[k] and math.isnan(out[k]):
                out[k] = t[i]
