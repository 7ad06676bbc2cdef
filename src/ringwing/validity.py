"""Where the flight model means something: its validity ranges, and their checks, in one place.

Every range here is stated with its source; docs/validity.md lists them with
what each refusal, warning and termination reason means.  :func:`check_flights`
is called by :func:`ringwing.simulate` (one flight) and by
:func:`ringwing.analysis.simulate_many` (every flight of a study) before
anything is flown:

* a **refusal** (:class:`ValueError` naming the field, the value and the
  limit) where the result could not mean anything: a compressible flow for
  an incompressible model, a scale factor that makes another body, a fixed
  step beyond its method's stability bound;
* a :class:`ValidityWarning` where the model is used outside the range its
  data or its theory covers, but still says something (the paper's own
  simplifications, e.g. coefficients independent of the Reynolds number).

After the flight, the compiled core ends a flight whose energy or spin rises
without a source with ``termination = "unphysical"``
(:mod:`ringwing.core.integrators`), and :func:`check_along_flight` (called by
:func:`ringwing.simulate`) warns with a :class:`FlightValidityWarning` where the
flown flight left the Reynolds numbers, the gyroscopic range or the table's
angles after its launch, saying when (issue 19).

Ranges
------
Compressibility
    The model is incompressible (tables at Mach 0.05, analytic potential-flow
    theories, Blasius wall shear): refused above :data:`MACH_LIMIT` = 0.3,
    where density changes pass about 5 % (Anderson, *Fundamentals of
    Aerodynamics*, 6th ed., sec. 8.4), for the launch speed and for the speed
    of the air over the spinning surface ``sqrt((omega r_a)^2 + v^2)``.
Reynolds number (tables)
    The paper neglects the change of the coefficients with the Reynolds
    number because 'the velocity magnitude of the ring lies between 6 m/s
    and 18 m/s' (section 'Aerodynamic Forces'), for tables made at 17.35 m/s:
    a warning when the launch Reynolds number ``v l / nu`` lies outside
    ``Re_table * [6, 18] / 17.35`` (:data:`PAPER_SPEED_RANGE`,
    :data:`PAPER_TABLE_SPEED`).
Laminar wall shear
    The spin decay uses Blasius' laminar flat plate: a warning when the
    surface Reynolds number exceeds :data:`TRANSITION_REYNOLDS` = 5e5 (the
    flat plate's transition, Schlichting, *Boundary-Layer Theory*, ch. 15).
Spin
    The spin corrections stop at the table's ``spin_correction_max_hz``
    (63 Hz, the fastest measured launch, tab:LaunchComparisonStats) and are
    held constant above: a warning.  The axis is kept on the angular
    momentum (no nutation, section 'Basic Mechanics'), a fast-top
    approximation: a warning when the precession rate at launch exceeds
    :data:`GYROSCOPIC_RATIO` = 0.1 of the spin rate.
Angle of attack
    Tables cover 0 to 90 deg (mirrored to 180 deg); the analytic theories are
    small-angle, linear results: a warning for a launch angle of attack above
    :data:`THEORY_AOA_DEG` = 10 deg, the separation onset ('large flow
    separation occurring at approximately 8 deg onward', section
    'Validation'; the second drop 'after an AoA of approximately 10 deg').
Scale factors
    ``scales`` multiply CL, CD, COP and wall shear for uncertainty studies;
    the paper's CFD margins are 1-15 % (section 'Detailed Results'), and the
    theories it compares differ from its CFD by up to a factor of about 3
    (Tarr's lift slope 'more than 180 %' above it): a warning outside
    [1/3, 3], a refusal outside [0.1, 10] (each scale's ``warn`` and ``refuse`` in the
    registry, :mod:`ringwing.parameters`; outside, not an uncertainty of the same body any
    more), and a warning when the scaled centre of pressure leaves the body.
Fixed time steps
    Refused beyond :func:`fixed_step_limits`: the method's stability
    interval on the negative real axis over the fastest rate of the
    right-hand side at launch, halved.
"""

from __future__ import annotations

import math
import warnings

import numpy as np

from ._validation import show
from .core import aerokernel as ak
from .core import layout as lay
from .errors import FieldWarning, InputError

# the Mach limit and the speed of sound are the registry's: one limit for simulate, the studies and
# aero solve
from .parameters import MACH_LIMIT, PARAMETERS, RANGES, SCALE_NAMES, SPEED_OF_SOUND


class ValidityWarning(FieldWarning):
    """A flight uses the model outside the range its data or theory covers (docs/validity.md).

    Its ``field`` names the input the warning is about (``"speed"``, ``"spin_hz"``).
    """


class FlightValidityWarning(ValidityWarning):
    """A flight left the model's data after its launch (:func:`check_along_flight`).

    A :class:`ValidityWarning` of its own kind, so that a study of many flights, or a test suite,
    can treat the launch checks and the along-flight ones apart (``warnings.simplefilter``).
    """


#: Speed at which the paper's CFD tables were made, m/s (Mach 0.05, section 'Mesh Independence
#: Study').
PAPER_TABLE_SPEED = 17.35
#: Speeds over which the paper neglects the Reynolds-number dependence, m/s (section
#: 'Aerodynamic Forces').
PAPER_SPEED_RANGE = (6.0, 18.0)
#: Relative slack of the Reynolds-number range of a table: the air's viscosity differs from the
#: paper's rounded value by 0.013 %; 0.1 % keeps a launch at exactly 6 or 18 m/s inside.
REYNOLDS_TOLERANCE = 1e-3
#: Transition Reynolds number of a flat plate (Schlichting, ch. 15): Blasius' laminar wall shear
#: holds below it.
TRANSITION_REYNOLDS = 5e5
#: Largest precession rate at launch, as a fraction of the spin rate, for the no-nutation
#: (fast-top) model.
GYROSCOPIC_RATIO = 0.1
#: Largest launch angle of attack of the small-angle analytic theories, deg.
THEORY_AOA_DEG = 10.0
#: Stability intervals on the negative real axis, ``|h lambda|`` (Hairer & Wanner, *Solving
#: ODEs II*, sec. IV.2 for Runge-Kutta, V.1 for Adams-Bashforth).
STABILITY_INTERVAL = {"euler": 2.0, "ab2": 1.0, "ab3": 6.0 / 11.0, "rk4": 2.785}
#: Fraction of the stability bound a fixed step may use: the rates change during the flight
#: (speed, spin decay, the COP arm), the bound is evaluated at launch.
STEP_SAFETY = 0.5

#: The scale factors a flight carries and their validity ranges (the registry's refuse and warn).
_SCALES = tuple(PARAMETERS[name] for name in SCALE_NAMES)


def _launch_quantities(y0s: np.ndarray, params: np.ndarray) -> dict:
    """Airspeed, spin, angle of attack, heights of each launch (rows of ``y0s`` and ``params``).

    The speed and the angle of attack are against the air (the ground velocity less the wind at
    the launch, :func:`ringwing.core.wind.launch_air`); in still air, against the ground.
    """
    from .core.wind import launch_airs

    air = launch_airs(np.ascontiguousarray(y0s), np.ascontiguousarray(params))
    v = air[:, :3]
    momentum = y0s[:, lay.LX : lay.LZ + 1]
    # hypot does not overflow: a launch at 1e308 m/s is reported as such
    speed = np.hypot(np.hypot(v[:, 0], v[:, 1]), v[:, 2])
    lmag = np.hypot(np.hypot(momentum[:, 0], momentum[:, 1]), momentum[:, 2])
    axis = params[:, lay.SPIN_SIGN, None] * momentum / lmag[:, None]
    cos_aoa = np.einsum("ij,ij->i", axis, v) / np.where(speed > 0, speed, 1.0)
    aoa = np.arccos(np.clip(cos_aoa, -1.0, 1.0))
    tip_z = y0s[:, lay.Z] + params[:, lay.X_COM] * axis[:, 2]
    gravity = params[:, lay.GRAVITY]
    return {
        "speed": speed,
        # the speed is against the air, not the launch speed, where the launch meets a wind
        "windy": np.any(air[:, :3] != y0s[:, lay.VX : lay.VZ + 1], axis=1) | (air[:, 3] > 0.0),
        "omega": lmag / params[:, lay.SPIN_INERTIA],
        "aoa": aoa,
        # the highest airspeed the flight can reach: no force of the model adds energy in the
        # frame of a steady uniform wind; a wind that changes over height or place can add its own
        "speed_max": np.sqrt(speed**2 + 2.0 * gravity * np.maximum(tip_z + params[:, lay.X_COM], 0.0))
        + air[:, 3],
    }


def _against_air(launch: dict, i: int) -> str:
    """Words for a speed against the air that is not the launch speed (a wind), else nothing."""
    return " against the air (the launch speed less the wind)" if launch["windy"][i] else ""


def _piece(kernel, aoa):
    """Piece index and offset of each angle of attack in the kernel's breaks."""
    breaks = kernel.breaks
    i = np.clip(np.searchsorted(breaks, aoa, side="right") - 1, 0, breaks.size - 2)
    return i, aoa - breaks[i]


def _value_and_slope(coef, i, dx):
    c0, c1, c2, c3 = coef[:, i]  # one gather of the four rows
    return ((c0 * dx + c1) * dx + c2) * dx + c3, (3.0 * c0 * dx + 2.0 * c1) * dx + c2


def _spin_factor(kernel, row, omega):
    w = np.minimum(omega, kernel.scalars[ak.SPIN_MAX])
    c = kernel.spin_poly[row]
    return ((c[3] * w + c[2]) * w + c[1]) * w + c[0]


def launch_rates(y0s, params, kernel) -> dict:
    """The fastest rates of the right-hand side at launch, 1/s, per flight.

    Linearising the equations of motion of :mod:`ringwing.core.dynamics` about
    the launch state gives three rates:

    ``lift``
        The flight path relaxes towards the axis: the lift ``q S CL_a alpha``
        turns the velocity at ``L / (m v)``, so the angle of attack changes at
        ``-rho v S CL_a / (2 m)`` times itself (the plunge damping of flight
        mechanics).
    ``precession``
        The torque ``q S CL_a alpha |COP - COM|`` turns the axis at that over
        ``|L| = I omega``: a rotation of the angle of attack about the velocity
        at ``q S CL_a |COP - COM| / (I omega)`` (gyroscopic precession).
    ``drag``
        The speed relaxes at ``rho v S CD / m``.

    ``CL_a``, ``CD`` and the COP are the kernel's at the launch angle of
    attack, with the spin corrections and the ``cl``/``cd``/``cop`` scales;
    ``v`` is the highest speed the flight can reach (launch energy, drag only
    dissipates).  ``fastest`` is ``max(hypot(lift, precession), drag)``, the
    modulus of the fastest eigenvalue.

    Returns
    -------
    dict of ndarray
        ``lift``, ``precession``, ``drag``, ``fastest`` (1/s) and ``omega``
        (rad/s, the spin at launch).
    """
    y0s, params = np.atleast_2d(y0s), np.atleast_2d(params)
    return _rates(_launch_quantities(y0s, params), params, kernel)


def _rates(launch: dict, params, kernel) -> dict:
    """:func:`launch_rates` from the launch quantities already computed."""
    aoa = np.minimum(launch["aoa"], kernel.breaks[-1])
    i, dx = _piece(kernel, aoa)
    omega = launch["omega"]
    _, cl_slope = _value_and_slope(kernel.cl_coef, i, dx)
    cd, _ = _value_and_slope(kernel.cd_coef, i, dx)
    cop, _ = _value_and_slope(kernel.cop_coef, i, dx)
    cl_slope = np.abs(cl_slope * _spin_factor(kernel, ak.SPIN_CL, omega) * params[:, lay.CL_SCALE])
    cd = np.abs(cd * _spin_factor(kernel, ak.SPIN_CD, omega) * params[:, lay.CD_SCALE])
    cop = cop * _spin_factor(kernel, ak.SPIN_COP, omega) * params[:, lay.COP_SCALE]
    arm = np.abs(cop - params[:, lay.X_COM])
    rho, mass = params[:, lay.RHO], params[:, lay.MASS]
    area = kernel.scalars[ak.REFERENCE_AREA]
    v = launch["speed_max"]
    lift = rho * v * area * cl_slope / (2.0 * mass)
    precession = 0.5 * rho * v**2 * area * cl_slope * arm / (params[:, lay.SPIN_INERTIA] * omega)
    drag = rho * v * area * cd / mass
    on = params[:, lay.AERO_ON] != 0.0
    rates = {"lift": lift * on, "precession": precession * on, "drag": drag * on}
    rates["fastest"] = np.maximum(np.hypot(rates["lift"], rates["precession"]), rates["drag"])
    rates["omega"] = omega
    return rates


def fixed_step_limits(method: str, y0s, params, kernel) -> np.ndarray:
    """Longest fixed step of ``method`` per flight, s (``inf`` without aerodynamics).

    A linear mode ``dy/dt = lambda y`` stays bounded under a step ``h`` when
    ``h lambda`` lies in the method's stability region; on the negative real
    axis that is ``|h lambda| <= c`` with ``c`` of :data:`STABILITY_INTERVAL`
    (Euler 2, AB2 1, AB3 6/11, RK4 2.785).  With ``|lambda|`` the fastest rate
    at launch (:func:`launch_rates`) the bound is ``STEP_SAFETY * c /
    |lambda|``: launch 1 (15.94 m/s, 18.5 Hz) has ``|lambda|`` = 7.57 /s
    (the lift relaxation, 7.5 /s), so RK4 may take up to 0.184 s, Euler
    0.132 s, AB2 0.066 s, AB3 0.036 s.  Measured (tests/test_validity.py): at
    the bound every method lands within 1 m of the reference; at three times
    it Euler and RK4 end ``unphysical`` and AB2, AB3 miss by 8.3 and 6.6 m.
    """
    return _step_limits(method, launch_rates(y0s, params, kernel)["fastest"])


def _step_limits(method: str, fastest: np.ndarray) -> np.ndarray:
    with np.errstate(divide="ignore"):
        return np.where(fastest > 0.0, STEP_SAFETY * STABILITY_INTERVAL[method] / fastest, np.inf)


def _table_reynolds_range(model):
    """The Reynolds numbers a table is used at without a warning, or None (not a table)."""
    reynolds = float(getattr(model, "reynolds_number", math.nan))
    velocity = float(getattr(model, "reference_velocity", math.nan))
    if not (math.isfinite(reynolds) and math.isfinite(velocity) and reynolds > 0 and velocity > 0):
        return None
    # the paper's tables: made at 17.35 m/s, used from 6 to 18 m/s (same air, same ring); the
    # table's Reynolds number is the paper's air (nu = 1.516e-5 m^2/s, rounded), ours a touch
    # different (1.5158e-5 at 20 C): a launch at the paper's own 6 or 18 m/s must not warn
    low, high = PAPER_SPEED_RANGE
    slack = 1.0 + REYNOLDS_TOLERANCE
    return reynolds * low / PAPER_TABLE_SPEED / slack, reynolds * high / PAPER_TABLE_SPEED * slack


def _table_aoa_end(model, kernel):
    """The last angle of attack (rad) of a table's own data when its kernel goes beyond it, else None."""
    aoa = getattr(model, "aoa", None)
    if aoa is None or _is_theory(model) or np.ndim(aoa) != 1 or len(aoa) < 2:
        return None
    end = float(aoa[-1])
    return end if float(kernel.breaks[-1]) > end + 1e-9 else None


def _is_theory(model) -> bool:
    from .aero.analytic import RingWingTheory

    return isinstance(model, RingWingTheory)


class _Report:
    """Collects refusals (the first one raises) and warnings of one check."""

    def __init__(self, n: int, labels=None):
        self.n = n
        self.labels = labels

    def where(self, i: int) -> str:
        if self.n == 1:
            return ""
        label = f" ({self.labels(i)})" if self.labels is not None else ""
        return f"flight {i} of {self.n}{label}: "

    def refuse(self, bad: np.ndarray, field: str, message) -> None:
        if bad.any():
            i = int(np.argmax(bad))
            raise InputError(field, message(i), where=self.where(i))

    def warn(self, bad: np.ndarray, field: str, message, stacklevel: int) -> None:
        if not bad.any():
            return
        i = int(np.argmax(bad))
        count = int(np.count_nonzero(bad))
        prefix = "" if self.n == 1 else f"{count} of {self.n} flights, e.g. flight {i}: "
        warnings.warn(ValidityWarning(field, message(i), where=prefix), stacklevel=stacklevel)


def check_flights(
    y0s,
    params,
    kernel,
    model,
    settings: dict,
    *,
    body_length: float,
    spin_radius=None,
    labels=None,
    stacklevel: int = 3,
    gyroscopic: bool = True,
) -> None:
    """Refuse or warn about flights outside the model's validity (the module docstring).

    Parameters
    ----------
    y0s : ndarray, shape (n, 9)
        Launch states, SI (in the order of :mod:`ringwing.core.layout`).
    params : ndarray, shape (n, N_PARAMS)
        Flight parameters, SI (:mod:`ringwing.core.layout`).
    kernel : AeroKernel
        The aerodynamic kernel (the nominal member of a family).
    model : object or None
        The aerodynamic model (None: the reference parabola, only the step is checked).
    settings : dict
        :func:`ringwing._inputs.integration_settings`.
    body_length : float or ndarray
        Axial length of the body, m (the centre of pressure must lie on it); one
        per flight when the body follows a geometry the family varies.
    spin_radius : float or ndarray, optional
        Radius of the spinning surface, m (default ``params[:, SPIN_RADIUS]``).
    labels : callable, optional
        ``labels(i)`` describes flight ``i`` of a batch in a message.
    stacklevel : int
        Of the warnings: the caller of ``simulate`` or ``simulate_many``.
    gyroscopic : bool
        False for the full rigid body (``dynamics="rigid"``), which holds at any spin: no
        warning that the spin is slow for the gyroscopic model.

    Raises
    ------
    ValueError
        Naming the field, its value and the limit (with the flight of a batch).
    """
    single_body = spin_radius is None and np.ndim(body_length) == 0
    if single_body and _quiet(y0s, params, kernel, model, settings, body_length):
        return  # no check comes near its limit (the compiled pre-check, core.launch_check)
    # absurd inputs (a speed of 1e308 m/s) overflow here: they are refused below, not warned about
    with np.errstate(over="ignore", invalid="ignore", divide="ignore"):
        _check(
            y0s, params, kernel, model, settings, body_length, spin_radius, labels, stacklevel + 1, gyroscopic
        )  # fmt: skip


def _quiet(y0s, params, kernel, model, settings, body_length) -> bool:
    """True when the compiled pre-check finds every check clear of its limit (the limits of _check)."""
    from .core import launch_check as lc

    limits = _limits(model, settings["method"], settings["dt"], float(body_length))
    y0s = np.ascontiguousarray(np.atleast_2d(y0s), dtype=np.float64)
    params = np.ascontiguousarray(np.atleast_2d(params), dtype=np.float64)
    k = kernel
    arrays = (k.breaks, k.cl_coef, k.cd_coef, k.cop_coef, k.spin_poly, k.scalars)
    return bool(lc.quiet_launches(y0s, params, *arrays, limits))


def _check(
    y0s, params, kernel, model, settings, body_length, spin_radius, labels, stacklevel, gyroscopic=True
) -> None:  # fmt: skip
    y0s = np.atleast_2d(y0s)
    params = np.atleast_2d(params)
    report = _Report(y0s.shape[0], labels)
    launch = _launch_quantities(y0s, params)
    aero_on = params[:, lay.AERO_ON] != 0.0
    speed, omega = launch["speed"], launch["omega"]
    radius = params[:, lay.SPIN_RADIUS] if spin_radius is None else spin_radius
    limit_speed = RANGES["speed"].high  # Mach 0.3: the one airspeed range

    # --- refusals: the result could not mean anything -------------------------------------
    report.refuse(
        aero_on & (speed > limit_speed),
        "speed",
        lambda i: (
            f"{speed[i]:.6g} m/s{_against_air(launch, i)} is Mach {speed[i] / SPEED_OF_SOUND:.3g}; the "
            "model is "
            f"incompressible (tables made at Mach 0.05) and valid below Mach {MACH_LIMIT:g} "
            f"({limit_speed:.0f} m/s, docs/validity.md)"
        ),
    )
    surface = np.hypot(omega * radius, speed)
    spin_limit_hz = np.sqrt(np.maximum(limit_speed**2 - speed**2, 0.0)) / (2 * math.pi * radius)
    spin_limit_hz = np.broadcast_to(spin_limit_hz, speed.shape)
    report.refuse(
        aero_on & (surface > limit_speed),
        "spin_hz",
        lambda i: (
            f"{omega[i] / (2 * math.pi):.6g} Hz moves the ring's surface through the "
            f"air at {surface[i]:.4g} m/s (Mach {surface[i] / SPEED_OF_SOUND:.3g}); the wall shear and the "
            f"spin corrections are incompressible, valid below Mach {MACH_LIMIT:g}: below "
            f"{spin_limit_hz[i]:.0f} Hz at this speed (docs/validity.md)"
        ),
    )
    for p in _SCALES:
        (low, high), name, scale = p.refuse, p.name, params[:, p.slot]
        report.refuse(
            aero_on & ((scale < low) | (scale > high)),
            f"scales[{name!r}]",
            lambda i, name=name, scale=scale, low=low, high=high: (
                f"{show(scale[i])} is not allowed; a scale factor is an uncertainty of "
                f"the model and must lie in [{low:g}, {high:g}] (docs/validity.md)"
            ),
        )
    method = settings["method"]
    rates = _rates(launch, params, kernel) if model is not None else None
    if method in STABILITY_INTERVAL and model is not None:
        limits = _step_limits(method, rates["fastest"])
        dt = settings["dt"]
        report.refuse(
            dt > limits,
            "dt",
            lambda i: (
                f"{show(dt)} s is beyond the stability bound of {method!r} for this launch, "
                f"{limits[i]:.3g} s: half of {STABILITY_INTERVAL[method]:.4g} over the fastest rate of the "
                f"flight at launch, {rates['fastest'][i]:.3g} /s (lift relaxation "
                f"{rates['lift'][i]:.3g} /s, precession {rates['precession'][i]:.3g} /s, drag "
                f"{rates['drag'][i]:.3g} /s; docs/validity.md); use a smaller dt or method 'rk45'"
            ),
        )
    if model is None:
        return

    # --- warnings: outside the range of the data or the theory --------------------------
    level = stacklevel + 1
    table_range = _table_reynolds_range(model)
    reference_length = float(getattr(model, "reference_length", math.nan))
    nu = params[:, lay.NU]
    if table_range is not None and math.isfinite(reference_length):
        reynolds = speed * reference_length / nu
        low, high = table_range
        report.warn(
            (reynolds < low) | (reynolds > high),
            "speed",
            lambda i: (
                f"{speed[i]:.6g} m/s{_against_air(launch, i)} gives a Reynolds number of {reynolds[i]:.3g}, "
                f"outside {low:.3g} to {high:.3g}, where the coefficients of {model.name!r} hold (the "
                f"paper neglects the Reynolds number from {PAPER_SPEED_RANGE[0]:g} to "
                f"{PAPER_SPEED_RANGE[1]:g} m/s for tables made at {PAPER_TABLE_SPEED:g} m/s; "
                "docs/validity.md)"
            ),
            level,
        )
    spin_max = float(kernel.scalars[ak.SPIN_MAX])
    if math.isfinite(spin_max):
        report.warn(
            omega > spin_max * (1 + 1e-12),
            "spin_hz",
            lambda i: (
                f"{omega[i] / (2 * math.pi):.6g} Hz is above "
                f"{spin_max / (2 * math.pi):.4g} Hz, where the spin corrections of {model.name!r} end; "
                "they are held at their last value above (docs/validity.md)"
            ),
            level,
        )
    if math.isfinite(reference_length):
        surface_reynolds = surface * reference_length / nu
        report.warn(
            surface_reynolds > TRANSITION_REYNOLDS,
            "speed",
            lambda i: (
                f"the surface Reynolds number {surface_reynolds[i]:.3g} is above "
                f"{TRANSITION_REYNOLDS:.0e}, where the laminar (Blasius) wall shear of the spin decay "
                "holds (docs/validity.md)"
            ),
            level,
        )
    ratio = rates["precession"] / omega
    report.warn(
        (ratio > GYROSCOPIC_RATIO) & gyroscopic,
        "spin_hz",
        lambda i: (
            f"{omega[i] / (2 * math.pi):.6g} Hz is slow for the gyroscopic model: the "
            f"axis precesses at {rates['precession'][i]:.3g} rad/s, {ratio[i]:.2g} of the spin rate (the "
            f"model keeps the axis on the angular momentum, valid below {GYROSCOPIC_RATIO:g}; "
            "docs/validity.md)"
        ),
        level,
    )
    if _is_theory(model):
        aoa_deg = np.degrees(launch["aoa"])
        report.warn(
            aoa_deg > THEORY_AOA_DEG,
            "aoa_deg",
            lambda i: (
                f"{aoa_deg[i]:.4g} deg is above {THEORY_AOA_DEG:g} deg, where the small-angle "
                f"theory {model.name!r} holds (flow separation; docs/validity.md)"
            ),
            level,
        )
    for p in _SCALES:
        (low, high), name, scale = p.warn, p.name, params[:, p.slot]
        report.warn(
            (scale < low) | (scale > high),
            f"scales[{name!r}]",
            lambda i, name=name, scale=scale, low=low, high=high: (
                f"{show(scale[i])} is outside [{low:.3g}, {high:g}], the spread of the "
                "paper's models around its CFD (docs/validity.md)"
            ),
            level,
        )
    # the COP at the breaks up to 90 deg (beyond, a mirrored kernel measures it from the trailing edge)
    forward = kernel.breaks[:-1] <= math.pi / 2 + 1e-9
    cop_max = float(np.max(kernel.cop_coef[3][forward]))
    scaled_cop = cop_max * params[:, lay.COP_SCALE]
    length = np.broadcast_to(np.asarray(body_length, dtype=float), scaled_cop.shape)
    report.warn(
        scaled_cop > length,
        "scales['cop']",
        lambda i: (
            f"{show(params[i, lay.COP_SCALE])} puts the centre of pressure up to "
            f"{scaled_cop[i] * 1e3:.3g} mm behind the leading edge, off the body ({length[i] * 1e3:.3g} mm "
            "long; docs/validity.md)"
        ),
        level,
    )


def check_batch(y0s, params, model, settings: dict, *, body_length, values: dict, gyroscopic=True) -> None:
    """:func:`check_flights` for the flights of :func:`ringwing.analysis.simulate_many`.

    A message names the flight by its index and its varied ``values``; the
    kernel is the model's own (for a family of tables, the nominal member).
    """
    from .core.aerokernel import gravity_only_kernel

    n = np.shape(y0s)[0]
    kernel = gravity_only_kernel() if model is None else model.kernel()
    shown = {name: np.broadcast_to(np.asarray(v, dtype=float), (n,)) for name, v in values.items()}

    def labels(i: int) -> str:
        return ", ".join(f"{name}={show(v[i])}" for name, v in shown.items())

    check_flights(
        y0s, params, kernel, model, settings, body_length=body_length, labels=labels if shown else None,
        gyroscopic=gyroscopic,
    )  # fmt: skip


#: Limits vectors of the pre-check by (id(model), method, dt, body length), with the model kept
#: beside each so that an id is never reused for another model while its entry lives.
_LIMITS: dict = {}
_LIMITS_KEPT = 64


def _limits(model, method: str, dt: float, body_length: float) -> np.ndarray:
    """The limits of the checks of :func:`_check` for :func:`ringwing.core.launch_check.quiet_launches`."""
    key = (id(model), method, dt, body_length)
    entry = _LIMITS.get(key)
    if entry is not None and entry[0] is model:
        return entry[1]
    from .core import launch_check as lc

    limits = np.empty(lc.N_LIMITS)
    limits[lc.LIMIT_SPEED] = RANGES["speed"].high
    scale = PARAMETERS[SCALE_NAMES[0]]  # every scale factor has the same ranges (asserted in the tests)
    limits[lc.LIMIT_SCALE_REFUSE_LOW], limits[lc.LIMIT_SCALE_REFUSE_HIGH] = scale.refuse
    limits[lc.LIMIT_SCALE_WARN_LOW], limits[lc.LIMIT_SCALE_WARN_HIGH] = scale.warn
    fixed = method in STABILITY_INTERVAL and model is not None
    limits[lc.LIMIT_STEP_FACTOR] = STEP_SAFETY * STABILITY_INTERVAL[method] if fixed else 0.0
    limits[lc.LIMIT_DT] = dt
    limits[lc.LIMIT_MODEL] = 0.0 if model is None else 1.0
    table_range = None if model is None else _table_reynolds_range(model)
    limits[lc.LIMIT_REYNOLDS_LOW], limits[lc.LIMIT_REYNOLDS_HIGH] = table_range or (math.nan, math.nan)
    limits[lc.LIMIT_REFERENCE_LENGTH] = float(getattr(model, "reference_length", math.nan))
    limits[lc.LIMIT_TRANSITION_REYNOLDS] = TRANSITION_REYNOLDS
    limits[lc.LIMIT_GYROSCOPIC_RATIO] = GYROSCOPIC_RATIO
    theory = model is not None and _is_theory(model)
    limits[lc.LIMIT_THEORY_AOA] = math.radians(THEORY_AOA_DEG) if theory else math.inf
    limits[lc.LIMIT_BODY_LENGTH] = body_length
    if len(_LIMITS) >= _LIMITS_KEPT:
        _LIMITS.clear()
    _LIMITS[key] = (model, limits)
    return limits


# -- along the flight ---------------------------------------------------------------------------
#: Limits of the along-flight pre-check by (id(model), id(kernel)), with both kept (as _LIMITS).
_FLIGHT_LIMITS: dict = {}


def _flight_limits(model, kernel) -> np.ndarray:
    """The limits of :func:`ringwing.core.launch_check.quiet_flight` for ``model`` and ``kernel``."""
    key = (id(model), id(kernel))
    entry = _FLIGHT_LIMITS.get(key)
    if entry is not None and entry[0] is model and entry[1] is kernel:
        return entry[2]
    from .core import launch_check as lc

    limits = np.empty(lc.N_FLIGHT_LIMITS)
    table_range = _table_reynolds_range(model)
    limits[lc.FLIGHT_REYNOLDS_LOW], limits[lc.FLIGHT_REYNOLDS_HIGH] = table_range or (math.nan, math.nan)
    limits[lc.FLIGHT_REFERENCE_LENGTH] = float(getattr(model, "reference_length", math.nan))
    limits[lc.FLIGHT_GYROSCOPIC_RATIO] = GYROSCOPIC_RATIO
    end = _table_aoa_end(model, kernel)
    limits[lc.FLIGHT_AOA_END] = math.inf if end is None else end + 1e-9
    if len(_FLIGHT_LIMITS) >= _LIMITS_KEPT:
        _FLIGHT_LIMITS.clear()
    _FLIGHT_LIMITS[key] = (model, kernel, limits)
    return limits


def flight_limits(model, kernel, *, gyroscopic: bool = True) -> np.ndarray:
    """The along-flight checks' limits for a batch (:func:`ringwing.core.launch_check.departures`).

    Empty for the reference parabola (``model`` None: nothing is checked); the full rigid body
    (``gyroscopic=False``) is not followed for its spin.
    """
    from .core import launch_check as lc

    if model is None:
        return np.empty(0)
    limits = _flight_limits(model, kernel).copy()
    if not gyroscopic:
        limits[lc.FLIGHT_GYROSCOPIC_RATIO] = math.inf
    return limits


def warn_departures(departed, model, values: dict, *, stacklevel: int = 2) -> dict:
    """Warn, one line per quantity, where a batch's flights left the model's data along the flight.

    ``departed`` (n, N_DEPARTURES) is the batch's first departure times
    (:func:`ringwing.core.launch_check.departures`, NaN: none).  Each line says how many flights
    left the data, the first of them (its index and varied ``values``) and when
    (:class:`FlightValidityWarning`, as a single flight's :func:`check_along_flight`).

    Returns
    -------
    dict
        Quantity name -> the flights' first departure times, s (NaN: none), for the ones that
        occur.
    """
    from .core import launch_check as lc

    departed = np.asarray(departed, dtype=float)
    n = departed.shape[0]
    name = getattr(model, "name", "the model")
    shown = {k: np.broadcast_to(np.asarray(v, dtype=float), (n,)) for k, v in values.items()}
    table_range = _table_reynolds_range(model)
    low, high = table_range if table_range is not None else (math.nan, math.nan)
    what = {
        lc.DEPART_REYNOLDS_LOW: ("speed", "reynolds_number_below", f"the airspeed falls until the "
                                 f"Reynolds number is below {low:.4g}, where the coefficients of {name!r} "
                                 f"hold (the paper's {PAPER_SPEED_RANGE[0]:g} to "
                                 f"{PAPER_SPEED_RANGE[1]:g} m/s),"),
        lc.DEPART_REYNOLDS_HIGH: ("speed", "reynolds_number_above", f"the airspeed rises until the "
                                  f"Reynolds number is above {high:.4g}, where the coefficients of {name!r} "
                                  "hold,"),
        lc.DEPART_PRECESSION: ("spin_hz", "precession_ratio", "the spin decays until it is slow for the "
                               f"gyroscopic model (precession above {GYROSCOPIC_RATIO:g} of the spin rate),"),
        lc.DEPART_AOA: ("aoa_deg", "aoa", f"the angle of attack passes the end of the data of {name!r},"),
    }  # fmt: skip
    found = {}
    for column, (field, quantity, words) in what.items():
        times = departed[:, column]
        left = np.isfinite(times)
        if not left.any():
            continue
        found[quantity] = times
        first = int(np.argmax(left))
        label = ", ".join(f"{k}={show(v[first])}" for k, v in shown.items())
        detail = (
            f"{int(left.sum())} of {n} flights: {words} after their launch; the first, flight {first}"
            f"{f' ({label})' if label else ''}, at {times[first]:{_TIME_FORMAT}} s (docs/validity.md)"
        )
        warnings.warn(FlightValidityWarning(field, detail), stacklevel=stacklevel + 1)
    return found


#: Digits of the times in the along-flight messages (the stored steps are some 0.05 s apart).
_TIME_FORMAT = ".2f"


def _spans(t: np.ndarray, bad: np.ndarray) -> list[tuple[float, float]]:
    """The time spans ``(start, end)`` of the runs of ``bad`` samples, s, in order."""
    edges = np.diff(np.concatenate(([0], bad.view(np.int8), [0])))
    starts, ends = np.flatnonzero(edges == 1), np.flatnonzero(edges == -1) - 1
    return [(float(t[i]), float(t[j])) for i, j in zip(starts, ends, strict=True)]


def _when(t: np.ndarray, spans, touchdown: bool) -> str:
    """Words for the spans: ``from 3.21 s to 4.02 s (touchdown)``, the first two and how many more."""
    words = []
    for start, end in spans[:2]:
        last = " (touchdown)" if touchdown and end == float(t[-1]) else ""
        words.append(f"from {start:{_TIME_FORMAT}} s to {end:{_TIME_FORMAT}} s{last}")
    more = f" and {len(spans) - 2} more spans" if len(spans) > 2 else ""
    return " and ".join(words) + more


def check_along_flight(
    t, diagnostics, params, kernel, model, *, landed: bool, stacklevel: int = 2, gyroscopic: bool = True
) -> list:  # fmt: skip
    """Warn where a flown flight leaves the model's data after its launch (docs/validity.md).

    The launch checks (:func:`check_flights`) see the release only; a flight slows, its spin
    decays and its angle of attack grows.  This looks at every stored step, vectorised over the
    trajectory (a few tens of microseconds for a flight of 100 steps, benchmarks/flight.py):

    * the Reynolds number ``v l / nu`` leaving the table's range (:func:`_table_reynolds_range`,
      the paper's 6 to 18 m/s for tables made at 17.35 m/s);
    * the spin becoming slow for the gyroscopic model: the precession rate of the axis (the
      linearised torque ``q S |CL_a| |COP - COM|`` over ``I omega``, as at launch) above
      :data:`GYROSCOPIC_RATIO` of the spin rate;
    * the angle of attack beyond a table's data: above its last angle (90 deg for the shipped
      tables; beyond, the front-back mirror of :func:`ringwing.core.aerokernel.mirror_beyond_90`,
      an approximation for the X-Zylo).  The small-angle theories are not followed along the
      flight: every flight passes their 10 deg in its second drop.

    A span that starts at release is left to the launch check (one warning for one fact).
    Each warning is one line: what left the data, its farthest value and the time spans.

    Parameters
    ----------
    t : ndarray, shape (n,)
        Stored times, s.
    diagnostics : ndarray, shape (n, N_DIAG)
        The flight's diagnostics, SI (:mod:`ringwing.core.layout`).
    params : ndarray, shape (N_PARAMS,)
        Flight parameters, SI (:mod:`ringwing.core.layout`).
    kernel : AeroKernel
    model : object or None
        The aerodynamic model (None: the reference parabola, nothing is checked).
    landed : bool
        Whether the last time is the touchdown (the message says so).
    stacklevel : int
        Of the warnings: 2 (default) is the caller of the function that calls this one.
    gyroscopic : bool
        False for the full rigid body, which holds at any spin: the spin is not followed.

    Returns
    -------
    list of dict
        One per quantity that left the data: ``field``, ``quantity``, ``spans`` (list of
        ``(start_s, end_s)``) and ``extreme`` (the farthest value, in the quantity's unit); the
        same facts as the warnings.
    """
    if model is None or params[lay.AERO_ON] == 0.0 or len(t) < 2:
        return []
    from .core import launch_check as lc

    limits = _flight_limits(model, kernel)
    k = kernel
    if lc.quiet_flight(diagnostics, params, k.breaks, k.cl_coef, k.spin_poly, k.scalars, limits):
        return []  # no check comes near its limit at any step (the compiled pre-check)
    return _along_flight(t, diagnostics, params, kernel, model, landed, stacklevel + 1, gyroscopic)


def _along_flight(
    t, diagnostics, params, kernel, model, landed: bool, stacklevel: int, gyroscopic: bool = True
) -> list:  # fmt: skip
    """The numpy checks of :func:`check_along_flight` (which words the messages), without the pre-check."""
    t = np.asarray(t, dtype=np.float64)
    speed, omega, aoa = (diagnostics[:, k] for k in (lay.D_SPEED, lay.D_OMEGA, lay.D_AOA))
    name = getattr(model, "name", "the model")
    found = []

    def report(bad, field, quantity, extreme, words):
        if bad[0]:  # a span from the release is the launch check's (one warning for one fact)
            bad[: np.argmin(bad) if not bad.all() else bad.size] = False
        if not bad.any():
            return
        spans = _spans(t, bad)
        found.append({"field": field, "quantity": quantity, "spans": spans, "extreme": extreme(bad)})
        detail = f"{words(bad)} {_when(t, spans, landed)} (docs/validity.md)"
        # warn <- report <- check_along_flight <- its caller <- that caller's caller
        warnings.warn(FlightValidityWarning(field, detail), stacklevel=stacklevel + 2)

    table_range = _table_reynolds_range(model)
    length = float(getattr(model, "reference_length", math.nan))
    if table_range is not None and math.isfinite(length):
        low, high = table_range
        reynolds = speed * (length / params[lay.NU])
        slow = reynolds < low
        fast = reynolds > high
        for bad, side, pick in ((slow, "below", np.min), (fast, "above", np.max)):
            report(
                bad,
                "speed",
                "reynolds_number",
                lambda b, pick=pick: float(pick(reynolds[b])),
                lambda b, side=side, pick=pick: (
                    f"the airspeed {'falls' if side == 'below' else 'rises'} to "
                    f"{float(pick(speed[b])):.3g} m/s (Reynolds number {float(pick(reynolds[b])):.4g}, "
                    f"{side} {low if side == 'below' else high:.4g}, where the coefficients of "
                    f"{name!r} hold: the paper's {PAPER_SPEED_RANGE[0]:g} to {PAPER_SPEED_RANGE[1]:g} m/s)"
                ),
            )
    # the precession rate of the launch check, at every step
    i, dx = _piece(kernel, np.minimum(aoa, kernel.breaks[-1]))
    _, cl_slope = _value_and_slope(kernel.cl_coef, i, dx)
    cl_slope = np.abs(cl_slope * _spin_factor(kernel, ak.SPIN_CL, omega) * params[lay.CL_SCALE])
    arm = np.abs(diagnostics[:, lay.D_ARM])
    q_area = 0.5 * params[lay.RHO] * speed**2 * kernel.scalars[ak.REFERENCE_AREA]
    with np.errstate(divide="ignore", invalid="ignore"):
        ratio = q_area * cl_slope * arm / (params[lay.SPIN_INERTIA] * omega * omega)
    report(
        (ratio > GYROSCOPIC_RATIO) & gyroscopic,
        "spin_hz",
        "precession_ratio",
        lambda b: float(np.max(ratio[b])),
        lambda b: (
            f"the spin decays to {float(np.min(omega[b])) / (2 * math.pi):.3g} Hz, slow for the gyroscopic "
            f"model (precession up to {float(np.max(ratio[b])):.2g} of the spin rate, valid below "
            f"{GYROSCOPIC_RATIO:g})"
        ),
    )
    # the angle of attack beyond a table's data (a small-angle theory is not followed: every
    # flight passes 10 deg in its second drop, and the launch check says where the theory ends)
    data_end = _table_aoa_end(model, kernel)
    if data_end is not None:
        report(
            aoa > data_end + 1e-9,
            "aoa_deg",
            "aoa_deg",
            lambda b: math.degrees(float(np.max(aoa[b]))),
            lambda b: (
                f"the angle of attack reaches {math.degrees(float(np.max(aoa[b]))):.3g} deg, beyond "
                f"{math.degrees(data_end):.3g} deg, where the data of {name!r} end (beyond, the table "
                "is mirrored by front-back symmetry)"
            ),
        )
    return found
