"""Inputs of the compiled core shared by ``simulate`` and ``simulate_many``.

A single flight (:func:`ringwing.simulate`) and a batch
(:func:`ringwing.analysis.simulate_many`) hand the core the same two kinds of
input: the per-flight parameter vector of :mod:`ringwing.core.layout` and the
integration settings.  Each is made in one place here, so that the two paths
cannot drift apart in layout or in what they accept.  The module sits below
both callers: :mod:`ringwing.analysis` imports :mod:`ringwing.flight`, never
the reverse, so neither of them could hold the shared code for the other.
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np

from . import _validation as check
from ._validation import show
from .core import layout as lay
from .errors import InputError

# SCALE_NAMES: the multipliers of the aerodynamic model a flight can carry (lift, drag,
# centre-of-pressure distance, wall shear stress; 1 = the model as is), with their slots in the
# parameter vector, come from the registry
from .parameters import PARAMETERS, SCALE_NAMES

#: Default relative tolerance of the adaptive method; the benchmark
#: ``benchmarks/flight.py`` measures the landing error it gives.
DEFAULT_RTOL = 1e-6
#: Default time step of the fixed-step methods, s.
DEFAULT_DT = 1e-3
#: Largest step of the adaptive method, s (keeps the stored trajectory fine
#: enough to plot and to locate torque flips).
DEFAULT_MAX_STEP = 0.05
#: A flight still airborne after this time ends with ``"max_time"``, s.
DEFAULT_T_MAX = 120.0
#: Step budget of one flight (accepted and rejected steps); then ``"max_steps"``.
DEFAULT_MAX_STEPS = 1_000_000



def parameter_vectors(
    *,
    mass,
    spin_inertia,
    com,
    spin_radius,
    wetted_area,
    density,
    nu,
    gravity,
    spin_sign,
    scales: dict,
    aero_on: bool,
    wind=(0.0, 0.0, 0.0),
    wind_shape=None,
    gusts=None,
    magnus_coef=0.0,
    cop_offset=0.0,
    cop_offset_side=0.0,
    rim_radius=0.0,
    spin_damping=0.0,
    disc_damping=(0.0, 0.0, 0.0),
    transverse_inertia=0.0,
    release=(0.0, 0.0),
) -> np.ndarray:
    """The per-flight parameter vectors of :mod:`ringwing.core.layout`, one row per flight.

    Every argument is a scalar or an array of length ``n``; values are taken
    as checked (the callers validate them in their own terms: a single flight
    by field, a batch by study parameter).

    Parameters
    ----------
    mass : float or ndarray
        Mass, kg.
    spin_inertia : float or ndarray
        Moment of inertia about the axis, kg m^2.
    com : float or ndarray
        Centre of mass behind the leading edge, m.
    spin_radius : float or ndarray
        Radius at which the wall shear acts, m.
    wetted_area : float or ndarray
        Area on which the wall shear acts, m^2.
    density, nu : float or ndarray
        Air density (kg/m^3) and kinematic viscosity (m^2/s).
    gravity : float or ndarray
        Gravitational acceleration, m/s^2.
    spin_sign : float
        +1 or -1, the spin direction (:attr:`ringwing.Launch.spin_sign`).
    scales : dict
        Some of :data:`SCALE_NAMES` -> multiplier (scalar or array); the
        others are 1.
    aero_on : bool
        False for the reference parabola.
    wind : sequence of 3 (scalar or array), optional
        Mean velocity of the air over the ground at the profile's reference height, m/s (x
        downrange, y left, z up); still air by default (:data:`ringwing.core.layout.WIND_X`).
    wind_shape : Wind, optional
        Whose profile (and its reference height, roughness length, exponent) the mean wind
        follows over height; uniform by default.
    gusts : ndarray, shape (M,) or (n, M), optional
        Gust modes (:func:`ringwing.core.gusts.gust_modes`) appended to each row.
    magnus_coef, cop_offset, cop_offset_side : float or ndarray, optional
        The body's missing terms (:class:`ringwing.Body`), 0 by default.
    rim_radius, spin_damping : float or ndarray, optional
        A disc's rim radius (m) and spin damping (m s) (:class:`ringwing.Body`); 0 for a ring.
    disc_damping : sequence of 3, optional
        A disc's roll damping, pitch damping and roll from the spin, m s (:class:`ringwing.Body`).
    transverse_inertia : float or ndarray, optional
        Moment of inertia about a diameter, kg m^2, for the full rigid body; 0 where unused.
    release : sequence of 2, optional
        The release point's ground position ``(x, y)``, m (:attr:`ringwing.Launch.release_x`),
        from which the summary measures the distance and the drift.

    Returns
    -------
    ndarray, shape (n, N_PARAMS + M)
        ``n = 1`` when every argument is a scalar; ``M = 0`` without gusts.
    """
    columns = {
        lay.MASS: mass,
        lay.SPIN_INERTIA: spin_inertia,
        lay.X_COM: com,
        lay.SPIN_RADIUS: spin_radius,
        lay.WETTED_AREA: wetted_area,
        lay.RHO: density,
        lay.NU: nu,
        lay.GRAVITY: gravity,
        lay.SPIN_SIGN: spin_sign,
        lay.AERO_ON: 1.0 if aero_on else 0.0,
        lay.WIND_X: wind[0],
        lay.WIND_Y: wind[1],
        lay.WIND_Z: wind[2],
        lay.MAGNUS_COEF: magnus_coef,
        lay.COP_OFFSET: cop_offset,
        lay.COP_OFFSET_SIDE: cop_offset_side,
        lay.RIM_RADIUS: rim_radius,
        lay.SPIN_DAMPING: spin_damping,
        lay.ROLL_DAMPING: disc_damping[0],
        lay.PITCH_DAMPING: disc_damping[1],
        lay.SPIN_ROLL: disc_damping[2],
        lay.TRANSVERSE_INERTIA: transverse_inertia,
        lay.RELEASE_X: release[0],
        lay.RELEASE_Y: release[1],
    }
    if wind_shape is not None:
        columns[lay.WIND_PROFILE] = lay.WIND_PROFILES[wind_shape.profile]
        columns[lay.WIND_REF_HEIGHT] = wind_shape.reference_height
        columns[lay.WIND_ROUGHNESS] = wind_shape.roughness_length
        columns[lay.WIND_EXPONENT] = wind_shape.exponent
    for name in SCALE_NAMES:
        columns[PARAMETERS[name].slot] = scales.get(name, 1.0)
    gusts = np.zeros((1, 0)) if gusts is None else np.atleast_2d(np.asarray(gusts, dtype=float))
    shapes = [np.shape(v) for v in columns.values()]
    shape = np.broadcast_shapes(*shapes, gusts.shape[:1] if gusts.shape[0] > 1 else ())
    p = np.zeros((int(np.prod(shape)), lay.N_PARAMS + gusts.shape[1]))
    for index, value in columns.items():
        p[:, index] = value
    p[:, lay.N_PARAMS :] = gusts
    # the core's fast path: a ring in still air looks at none of the extra entries
    extras = np.any(p[:, list(lay.EXTRA_SLOTS)] != 0.0, axis=1) | (gusts.shape[1] > 0)
    p[:, lay.EXTRAS] = extras.astype(float)
    return p


def integration_settings(
    method: str,
    *,
    dt: float | None = None,
    rtol: float | None = None,
    max_step: float | None = None,
    t_max: float = DEFAULT_T_MAX,
    max_steps: int = DEFAULT_MAX_STEPS,
) -> dict:
    """Check the integration settings and fill in the defaults.

    Parameters
    ----------
    method : str
        One of :data:`ringwing.core.layout.METHODS`.
    dt : float, optional
        Time step of the fixed-step methods, s (default :data:`DEFAULT_DT`);
        not longer than ``t_max``.  Only for those methods: with ``rk45`` it
        would be ignored, so it is an error.
    rtol : float, optional
        Relative tolerance of ``rk45``, in (1e-14, 1) (default :data:`DEFAULT_RTOL`);
        an error with a fixed-step method, which would ignore it.
    max_step : float, optional
        Largest ``rk45`` step, s (default :data:`DEFAULT_MAX_STEP`); an error
        with a fixed-step method.
    t_max : float
        Give up after this time aloft, s.
    max_steps : int
        Step budget, a whole number >= 1.

    Returns
    -------
    dict
        ``method`` (the name), ``dt``, ``rtol``, ``max_step``, ``t_max``, ``max_steps``.

    Raises
    ------
    ValueError
        Naming the setting, its value and the allowed range.
    """
    check.choice("method", method, tuple(lay.METHODS))
    # an option the method does not use would be ignored without a word: refuse it instead
    fixed = ", ".join(lay.FIXED_STEP_METHODS)
    if method == "rk45" and dt is not None:
        raise InputError(
            "dt",
            f"{show(dt)} s applies only to the fixed-step methods ({fixed}); "
            "method 'rk45' chooses its own steps: give rtol (and max_step) instead, or a fixed-step method"
        )
    for name, value in (("rtol", rtol), ("max_step", max_step)):
        if method != "rk45" and value is not None:
            raise ValueError(
                f"{name}: {show(value)} applies only to method 'rk45'; the fixed-step method "
                f"{method!r} takes dt instead"
            )
    dt = DEFAULT_DT if dt is None else check.positive("dt", dt, " s")
    rtol = DEFAULT_RTOL if rtol is None else check.open_interval("rtol", rtol, 1e-14, 1.0)
    max_step = DEFAULT_MAX_STEP if max_step is None else check.positive("max_step", max_step, " s")
    t_max = check.positive("t_max", t_max, " s")
    if isinstance(max_steps, bool) or not isinstance(max_steps, int) or max_steps < 1:
        raise ValueError(f"max_steps: {show(max_steps)} is not allowed; it must be a whole number >= 1")
    if dt > t_max:
        raise InputError("dt", f"{show(dt)} s is longer than t_max {show(t_max)} s")
    return {
        "method": method,
        "dt": dt,
        "rtol": rtol,
        "max_step": max_step,
        "t_max": t_max,
        "max_steps": max_steps,
    }


def study_values(values) -> dict:
    """Check the ``values`` of :func:`ringwing.analysis.simulate_many` before anything else uses them.

    Parameters
    ----------
    values : dict or None
        Parameter name -> a number or a one-dimensional sequence of numbers,
        each with at least one value.

    Returns
    -------
    dict
        The same mapping (a copy), every value checked.

    Raises
    ------
    ValueError
        Naming the parameter and what is wrong: not a mapping, not numbers,
        no value at all, more than one dimension, NaN or infinite.
    """
    if values is None:
        return {}
    if not isinstance(values, Mapping):
        raise ValueError(
            f"values: {show(values)} is not allowed; a dict of parameter name -> value or values is "
            "required, e.g. {'angle': [5, 10, 15], 'cop': 1.05}"
        )
    checked = {}
    for name, value in values.items():
        field = f"values[{name!r}]"
        if not isinstance(name, str):
            raise ValueError(f"values: the key {show(name)} is not a parameter name (a string)")
        array = np.asarray(value) if not isinstance(value, str) else np.asarray(value, dtype=object)
        if array.dtype.kind not in "iuf":
            raise ValueError(
                f"{field}: {show(value)} is not allowed; a number or a list of numbers is required"
            )
        if array.ndim > 1:
            raise ValueError(
                f"{field}: an array of shape {array.shape} is not allowed; a number or a one-dimensional "
                "list of numbers is required"
            )
        if array.size == 0:
            raise ValueError(f"{field}: no values; at least one value is needed")
        bad = ~np.isfinite(array.astype(float).reshape(-1))
        if bad.any():
            i = int(np.argmax(bad))
            where = f"{field}[{i}]" if array.ndim else field
            value_i = show(array.reshape(-1)[i])
            raise ValueError(f"{where}: {value_i} is not allowed; finite numbers are required")
        checked[name] = value
    return checked
