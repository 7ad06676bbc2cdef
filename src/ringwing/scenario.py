"""A flight's inputs resolved once: :class:`Scenario`, and the resolvers of rings and models.

A :class:`Scenario` holds everything one flight needs, resolved and validated at construction:
the body (a :class:`~ringwing.Ring` or a generic :class:`~ringwing.Body`), the
:class:`~ringwing.Launch`, the :class:`~ringwing.Environment`, the aerodynamic model (with its
family of member tables, if it has one), the scale factors and the integration settings.
:func:`ringwing.simulate` flies it; the keyword signature of ``simulate`` is a thin adapter that
makes one (:meth:`Scenario.resolve`).  Built from a scenario, the compiled core's inputs (the
kernel, the per-flight parameter vector, the launch state) are computed once and kept, and the
validity checks (:mod:`ringwing.validity`) run once per scenario.

Resolving a model from a name (``"k-omega-sst"``, a CSV path) is cached: a name is looked up
and its table put on the ring's geometry once per process (a CSV file is assumed not to change
while the program runs, as :func:`ringwing.aero.registry.load_table` assumes); the warnings
the resolution gave are given again at every use.
"""

from __future__ import annotations

import copy
import dataclasses
import functools
import math
import os
import warnings
from collections.abc import Mapping
from functools import cached_property

import numpy as np

from . import _validation as check
from ._inputs import DEFAULT_MAX_STEPS, DEFAULT_T_MAX, SCALE_NAMES, integration_settings, parameter_vectors
from ._validation import show
from .bodies import Body, Ring
from .core import layout as lay
from .core.aerokernel import AeroKernel, gravity_only_kernel, kernel_options, make_kernel
from .disc import Disc
from .errors import InputError
from .launch import Environment, Launch, disc_spin_sign
from .validity import check_flights


@functools.lru_cache(maxsize=64)
def _preset(name: str) -> Ring:
    return Ring.preset(name)


@functools.lru_cache(maxsize=256)
def _body_of(ring: Ring) -> Body:
    # a Ring and its Body are frozen: the same ring always makes the same body
    return ring.body()


def resolve_ring(ring) -> tuple[Ring | None, Body]:
    """Accept a :class:`Ring`, a preset name, a :class:`~ringwing.Disc` or a generic :class:`Body`."""
    if isinstance(ring, str):
        ring = _preset(ring)
    if isinstance(ring, Ring | Disc):
        return (ring if isinstance(ring, Ring) else None), _body_of(ring)
    if isinstance(ring, Body):
        return None, ring
    raise InputError(
        "ring", f"{show(ring)} is not a Ring, a Body or one of the presets {Ring.preset_names()} (or a Disc)",
        value=ring,
    )  # fmt: skip


def own_model(ring, aero):
    """``aero``, or the body's own model when ``aero`` is left at its default and it has one (a Disc)."""
    return ring.aero if isinstance(ring, Disc) and isinstance(aero, str) and aero == DEFAULT_AERO else aero


#: The aerodynamic model of a flight that names none: the paper's k-omega-SST tables.
DEFAULT_AERO = "k-omega-sst"


class KernelModel:
    """A ready :class:`~ringwing.core.aerokernel.AeroKernel` used as an aerodynamic model.

    Parameters
    ----------
    kernel : AeroKernel
        The model's (nominal) kernel.
    name : str
        Name shown in results and study files.
    family : object, optional
        A family of member kernels around ``kernel`` that studies can vary
        (the protocol of :func:`ringwing.analysis.parameters.aero_parameters`);
        default none.
    """

    def __init__(self, kernel: AeroKernel, name: str = "kernel", *, family=None):
        self._kernel = kernel
        self.name = name
        self.family = family

    def kernel(self) -> AeroKernel:
        """The kernel itself."""
        return self._kernel


def resolve_aero(aero, ring: Ring | None):
    """Accept ``"none"``/``None``, a model name, a CSV path, an AeroModel or an AeroKernel."""
    if aero is None or (isinstance(aero, str) and aero == "none"):
        return None
    if isinstance(aero, AeroKernel):
        # checked again: a hand-made kernel gets the same validation as a model's
        checked = make_kernel(aero.breaks, aero.cl_coef, aero.cd_coef, aero.cop_coef, **kernel_options(aero))
        return KernelModel(checked)
    if isinstance(aero, KernelModel):
        return aero
    if isinstance(aero, str):
        # a name or a path: resolved once (a relative path in the folder it was given in); the
        # warnings of the resolution are given again at every use
        model, caught = _resolved_name(aero, ring, None if os.path.isabs(aero) else os.getcwd())
        for warning in caught:
            warnings.warn(warning, stacklevel=3)
        return model
    from .aero import get_model

    return fit_to_ring(get_model(aero, ring=ring), ring)


@functools.lru_cache(maxsize=128)
def _resolved_name(aero: str, ring: Ring | None, folder: str | None) -> tuple[object, tuple]:
    from .aero import get_model

    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        model = fit_to_ring(get_model(aero, ring=ring), ring)
    return model, tuple(w.message for w in caught)


class GeometryWarning(UserWarning):
    """An aerodynamic table is flown on a ring that is not geometrically similar to its own."""


#: Relative difference of aspect ratio above which :func:`fit_to_ring` warns.
ASPECT_RATIO_TOLERANCE = 0.02


def fit_to_ring(model, ring: Ring | None):
    """Put a model on the ring's reference area ``d l`` and mean chord.

    The coefficients are non-dimensional, so a table made for the X-Zylo
    applies to a geometrically similar ring of another size after this
    rescaling (``AeroModel.for_geometry``); for a ring of another aspect
    ratio it is only a guess, and a :class:`GeometryWarning` says so.
    """
    if ring is None or not hasattr(model, "for_geometry"):
        return model
    area, length = ring.reference_area, ring.chord_mean
    if math.isclose(model.reference_area, area, rel_tol=1e-9) and math.isclose(
        model.reference_length, length, rel_tol=1e-9
    ):
        return model
    model_aspect = model.reference_length**2 / model.reference_area
    if abs(ring.aspect_ratio / model_aspect - 1.0) > ASPECT_RATIO_TOLERANCE:
        warnings.warn(
            f"aero: {model.name!r} was made for an aspect ratio l/d = {model_aspect:.3f}; flown on a ring "
            f"with l/d = {ring.aspect_ratio:.3f} after rescaling to its d*l and chord",
            GeometryWarning,
            stacklevel=3,
        )
    return model.for_geometry(area, length)


def flight_parameters(
    body: Body, launch: Launch, env: Environment, *, aero_on: bool, scales: dict | None = None
) -> np.ndarray:
    """The per-flight parameter vector of :mod:`ringwing.core.layout`."""
    release = (launch.release_x, launch.release_y)
    return _parameter_vector(body, env, launch.spin_sign, aero_on, _checked_scales(scales), release)


@dataclasses.dataclass(frozen=True, eq=False)
class Scenario:
    """Body, launch, air, aerodynamic model and integration settings of one flight, resolved once.

    Make one with :meth:`resolve` (the keywords of :func:`ringwing.simulate`); fly it with
    ``ringwing.simulate(scenario)``.  Every input is checked at construction, and the validity
    checks of :mod:`ringwing.validity` run on the first flight (their warnings then come with
    every flight of the scenario).

    Attributes
    ----------
    ring : Ring or None
        The ring, or None for a generic body.
    body : Body
        What the core flies (mass, inertia, centre of mass, ...).
    launch : Launch
    env : Environment
    aero : object or None
        The resolved aerodynamic model (an :class:`~ringwing.aero.AeroModel` or a
        :class:`KernelModel`, with its ``family`` if any); None for the reference parabola.
    settings : dict
        The integration settings (:func:`ringwing._inputs.integration_settings`).
    scales : dict
        Multipliers of ``"cl"``, ``"cd"``, ``"cop"``, ``"shear"`` (the others are 1).
    aero_name : str or None
        The model's name or path as given to :meth:`resolve` (studies record it), else None.
    dynamics : str
        ``"gyroscopic"`` (the paper's model: the angular momentum on the axis) or ``"rigid"``
        (the full rigid body, :mod:`ringwing.core.rigid`).
    """

    ring: Ring | None
    body: Body
    launch: Launch
    env: Environment
    aero: object | None
    settings: Mapping
    scales: Mapping
    aero_name: str | None = None
    dynamics: str = "gyroscopic"

    @classmethod
    def resolve(
        cls,
        ring="xzylo-painted",
        launch: Launch | None = None,
        aero="k-omega-sst",
        env: Environment | None = None,
        method: str = "rk45",
        *,
        dt: float | None = None,
        rtol: float | None = None,
        max_step: float | None = None,
        t_max: float = DEFAULT_T_MAX,
        max_steps: int = DEFAULT_MAX_STEPS,
        scales: dict | None = None,
        dynamics: str = "gyroscopic",
    ) -> Scenario:
        """Resolve and check the inputs of one flight (the parameters of :func:`ringwing.simulate`).

        Raises
        ------
        ValueError
            For a bad input, naming the field, its value and what is allowed.
        """
        if launch is None:
            raise ValueError(
                "launch: a Launch is required, e.g. Launch(speed=15.94, angle_deg=11.77, spin_hz=18.5)"
            )
        if not isinstance(launch, Launch):
            raise ValueError(f"launch: {launch!r} is not a Launch")
        env = _default_environment() if env is None else env
        if not isinstance(env, Environment):
            raise ValueError(f"env: {env!r} is not an Environment")
        settings = integration_settings(
            method, dt=dt, rtol=rtol, max_step=max_step, t_max=t_max, max_steps=max_steps
        )
        aero = own_model(ring, aero)  # a disc flies its own model unless aero= says otherwise
        ring_obj, body = resolve_ring(ring)
        model = resolve_aero(aero, ring_obj)
        name = aero if isinstance(aero, str) else None
        check_dynamics(dynamics, body, launch)
        scenario = cls(ring_obj, body, launch, env, model, settings, _checked_scales(scales), name, dynamics)
        if dynamics == "rigid":
            check_rigid_steps(settings, scenario.y0[None, :], scenario.params[None, :])
        return scenario

    def with_launch(self, launch: Launch) -> Scenario:
        """The same scenario with another launch (everything else stays resolved)."""
        if not isinstance(launch, Launch):
            raise ValueError(f"launch: {launch!r} is not a Launch")
        check_dynamics(self.dynamics, self.body, launch)
        scenario = dataclasses.replace(self, launch=launch)
        if self.dynamics == "rigid":
            check_rigid_steps(self.settings, scenario.y0[None, :], scenario.params[None, :])
        return scenario

    @property
    def method(self) -> str:
        """The integration method's name."""
        return self.settings["method"]

    @cached_property
    def kernel(self) -> AeroKernel:
        """The aerodynamic kernel the core flies (a gravity-only one for the parabola)."""
        return gravity_only_kernel() if self.aero is None else self.aero.kernel()

    @cached_property
    def params(self) -> np.ndarray:
        """The per-flight parameter vector (:mod:`ringwing.core.layout`)."""
        return _parameter_vector(
            self.body, self.env, body_spin_sign(self.body, self.launch.spin_sign), self.aero is not None,
            self.scales, (self.launch.release_x, self.launch.release_y),
        )  # fmt: skip

    @cached_property
    def y0(self) -> np.ndarray:
        """The state at release (:meth:`ringwing.Launch.initial_state`): 9 entries, or 13 for ``"rigid"``."""
        rigid = self.body.transverse_inertia if self.dynamics == "rigid" else None
        return _initial_state(
            self.launch, self.body.com_from_nose, self.body.spin_inertia, self.body.rim_radius > 0.0, rigid
        ).copy()

    @cached_property
    def launch_state(self) -> np.ndarray:
        """The gyroscopic model's state at release, whose launch the validity checks judge."""
        return self.y0[: lay.N_STATE] if self.dynamics == "gyroscopic" else _initial_state(
            self.launch, self.body.com_from_nose, self.body.spin_inertia, self.body.rim_radius > 0.0, None
        ).copy()  # fmt: skip

    def check(self, stacklevel: int = 2) -> None:
        """Refuse or warn about a flight outside the model's validity (:mod:`ringwing.validity`).

        The checks run once; later calls give the same warnings again (and a refusal raises again).
        """
        outcome = self.__dict__.get("_validity")
        if outcome is None:
            with warnings.catch_warnings(record=True) as caught:
                warnings.simplefilter("always")
                try:
                    check_flights(
                        self.launch_state, self.params, self.kernel, self.aero, self.settings,
                        body_length=self.body.length, gyroscopic=self.dynamics == "gyroscopic",
                    )  # fmt: skip
                    refusal = None
                except ValueError as error:
                    refusal = error
            outcome = (refusal, tuple(w.message for w in caught))
            self.__dict__["_validity"] = outcome  # frozen: cached like the cached properties
        refusal, caught = outcome
        for warning in caught:
            warnings.warn(warning, stacklevel=stacklevel + 1)
        if refusal is not None:
            raise copy.copy(refusal)  # a fresh error each time, with its structure (field, value)


@functools.lru_cache(maxsize=1)
def _default_environment() -> Environment:
    # the paper's 20 C air; frozen, so one is shared
    return Environment()


@functools.lru_cache(maxsize=1024)
def _initial_state(
    launch: Launch, com_from_nose: float, spin_inertia: float, disc: bool, transverse_inertia: float | None
) -> np.ndarray:
    # a copy is flown: the cached state is shared by every flight of this launch and body
    return launch.initial_state(com_from_nose, spin_inertia, disc, transverse_inertia)


#: The flight models of :func:`ringwing.simulate`'s ``dynamics``.
DYNAMICS = ("gyroscopic", "rigid")


def check_dynamics(dynamics, body: Body, launch: Launch) -> None:
    """Refuse a ``dynamics`` not in :data:`DYNAMICS`, and what the chosen one cannot fly.

    The full rigid body needs the body's transverse inertia; the gyroscopic model cannot start
    with a wobble (its axis turns with the torque alone).
    """
    check.choice("dynamics", dynamics, DYNAMICS)
    has_inertia = body.transverse_inertia is not None
    check_wobbles(dynamics, launch.aoa_rate_deg_s, has_inertia, field="aoa_rate_deg_s")


def check_wobbles(
    dynamics: str, aoa_rate_deg_s, has_transverse_inertia, *, field: str, spin_hz=None
) -> None:  # fmt: skip
    """:func:`check_dynamics` of one flight or of a batch's (``aoa_rate_deg_s`` a scalar or an array).

    ``has_transverse_inertia`` says, per flight, whether the body has one; ``field`` names the
    wobble in the messages (a Launch's ``aoa_rate_deg_s``, a study's ``aoa_rate``); with
    ``spin_hz`` a wobble faster than the spin is refused too (a Launch refuses that itself).
    """
    rates = np.atleast_1d(np.asarray(aoa_rate_deg_s, dtype=float))
    if dynamics == "rigid" and not np.all(has_transverse_inertia):
        raise InputError(
            "transverse_inertia", "None: dynamics='rigid' needs the body's moment of inertia about a "
            "diameter (Body(transverse_inertia=...), in kg m^2); a Ring or a Disc has its own",
            value=None, allowed="> 0 kg m^2",
        )  # fmt: skip
    wobbling = rates != 0.0
    if dynamics == "gyroscopic" and wobbling.any():
        first = float(rates[np.argmax(wobbling)])
        raise InputError(
            field, f"{show(first)} deg/s needs dynamics='rigid': the gyroscopic model's axis turns with "
            "the torque alone and cannot start with a wobble",
            value=first, allowed="0 deg/s with dynamics='gyroscopic'",
        )  # fmt: skip
    if spin_hz is None:
        return
    spin_deg_s = 360.0 * np.broadcast_to(np.asarray(spin_hz, dtype=float), rates.shape)
    fast = np.abs(rates) > spin_deg_s
    if fast.any():
        i = int(np.argmax(fast))
        raise InputError(
            field, f"{show(float(rates[i]))} deg/s is faster than the spin, {show(float(spin_deg_s[i]))} "
            "deg/s", value=float(rates[i]), allowed="at most the spin's rate, 360 spin_hz deg/s",
        )  # fmt: skip


#: Largest ``h |lambda|`` of a fixed-step method on the imaginary axis, where the rigid body's
#: nutation puts an eigenvalue ``i |L| / I_t`` (the axis' precession about L): the stability
#: regions of Hairer & Wanner, *Solving ODEs II*, sec. IV.2 and V.1 (computed here from the
#: methods' stability polynomials: RK4 ``2 sqrt 2``, AB3 0.7236).  Euler and AB2 have none: their
#: steps make any nutation grow.
IMAGINARY_STABILITY = {"ab3": 0.7236, "rk4": 2.0 * math.sqrt(2.0)}


def check_rigid_steps(settings, y0s, params) -> None:
    """Refuse a fixed step under which the rigid body's nutation would grow (``rk45`` chooses its own).

    The nutation turns the axis about L at ``|L| / I_t`` (:mod:`ringwing.core.rigid`); a fixed
    step must keep ``dt |L| / I_t`` within half of :data:`IMAGINARY_STABILITY` (the safety of
    :data:`ringwing.validity.STEP_SAFETY`: the spin changes in flight).

    Raises
    ------
    InputError
        Naming ``method`` (Euler, AB2) or ``dt`` (too long), and what is allowed.
    """
    method = settings["method"]
    if method == "rk45":
        return
    if method not in IMAGINARY_STABILITY:
        raise InputError(
            "method", f"{method!r} makes the rigid body's nutation grow at every step (no stability on "
            "the imaginary axis); with dynamics='rigid' use rk45, rk4 or ab3",
            value=method, allowed="rk45, rk4, ab3",
        )  # fmt: skip
    momentum = np.linalg.norm(np.asarray(y0s)[:, lay.LX : lay.LZ + 1], axis=1)
    rate = float(np.max(momentum / np.asarray(params)[:, lay.TRANSVERSE_INERTIA]))
    limit = 0.5 * IMAGINARY_STABILITY[method] / rate
    if settings["dt"] > limit:
        raise InputError(
            "dt", f"{show(settings['dt'])} s is too long for the rigid body's nutation at "
            f"{rate:.4g} rad/s with {method}; at most {limit:.3g} s",
            value=settings["dt"], allowed=f"(0, {limit:.3g}] s",
        )  # fmt: skip


def body_spin_sign(body: Body, spin_sign):
    """The core's spin sign of a launch's ``spin_sign`` for ``body``: a disc's spin is named from above."""
    return disc_spin_sign(spin_sign) if body.rim_radius > 0.0 else spin_sign


#: The keyword defaults of the functions that take a Scenario in place of their first five arguments.
_STUDY_DEFAULTS = {"launch": None, "aero": "k-omega-sst", "env": None, "method": "rk45"}
#: Integration settings a study passes to the batch engine, by method kind.
_ADAPTIVE_SETTINGS = ("rtol", "max_step", "t_max", "max_steps")
_FIXED_SETTINGS = ("dt", "t_max", "max_steps")


def study_arguments(ring, launch, aero, env, method, options: dict) -> tuple:
    """A study's ``(ring, launch, aero, env, method, options)``, with a Scenario's contents for a Scenario.

    Every study (:func:`ringwing.analysis.simulate_many`, ``corridor``, ``monte_carlo``,
    ``sobol_indices``, ``sweep``, ``optimize``, ``optimize_many``) takes a :class:`Scenario`
    as its first argument in place of ``ring, launch, aero, env, method`` and the integration
    settings; this unpacks it (the model by the name it was resolved from, so that study files
    record the name; its resolution is cached).  Other arguments pass through unchanged.

    Raises
    ------
    ValueError
        When the Scenario comes with one of the arguments it carries, or with scale factors (a
        study varies those as ``values``).
    """
    if not isinstance(ring, Scenario):
        # a disc flies its own model unless aero= says otherwise, in studies as alone
        return ring, launch, own_model(ring, aero), env, method, options
    scenario = ring
    given = {"launch": launch, "aero": aero, "env": env, "method": method}
    extra = [name for name, value in given.items() if value != _STUDY_DEFAULTS[name]]
    settings_names = _ADAPTIVE_SETTINGS if scenario.method == "rk45" else _FIXED_SETTINGS
    settings_given = ("dt", "rtol", "max_step", "t_max", "max_steps")
    extra += [name for name in settings_given if options.get(name) is not None]
    if options.get("dynamics", "gyroscopic") != "gyroscopic":
        extra.append("dynamics")
    if extra:
        raise InputError(
            extra[0],
            f"a Scenario carries its own {', '.join(extra)}; give them to Scenario.resolve",
        )
    if scenario.scales:
        raise InputError(
            "scales",
            f"{show(dict(scenario.scales))} in a Scenario is not a study's nominal; vary them as "
            "values={'cl': ...} instead",
        )
    settings = {name: scenario.settings[name] for name in settings_names}
    if scenario.dynamics != "gyroscopic":  # (a gyroscopic study's arguments stay as they were)
        settings["dynamics"] = scenario.dynamics
    aero = scenario.aero_name if scenario.aero_name is not None else (scenario.aero or "none")
    ring = scenario.ring if scenario.ring is not None else scenario.body
    return ring, scenario.launch, aero, scenario.env, scenario.method, {**options, **settings}


def _checked_scales(scales) -> dict:
    if scales is None:
        return {}
    if not isinstance(scales, Mapping):
        raise ValueError(
            f"scales: {show(scales)} is not allowed; a dict of multipliers by name is required, "
            f"e.g. {{'cl': 1.01, 'cop': 0.95}}, with names from {', '.join(SCALE_NAMES)}"
        )
    scales = dict(scales)
    unknown = set(scales) - set(SCALE_NAMES)
    if unknown:
        raise ValueError(f"scales: unknown name(s) {sorted(unknown)}; allowed: {list(SCALE_NAMES)}")
    return {name: check.positive(f"scales[{name!r}]", value) for name, value in scales.items()}


@functools.lru_cache(maxsize=256)
def _parameter_row(
    body: Body, env: Environment, spin_sign: float, aero_on: bool, scales: tuple, release: tuple
):
    row = parameter_vectors(
        mass=body.mass,
        spin_inertia=body.spin_inertia,
        com=body.com_from_nose,
        spin_radius=body.spin_radius,
        wetted_area=body.wetted_area,
        density=env.density,
        nu=env.kinematic_viscosity,
        gravity=env.gravity,
        spin_sign=spin_sign,
        scales=dict(scales),
        aero_on=aero_on,
        wind=tuple(env.wind.velocity),
        wind_shape=env.wind,
        gusts=None if env.wind.gusts is None else env.wind.gusts.modes_array(),
        magnus_coef=body.magnus_coef,
        cop_offset=body.cop_offset,
        cop_offset_side=body.cop_offset_side,
        rim_radius=body.rim_radius,
        spin_damping=body.spin_damping,
        disc_damping=body.disc_damping,
        transverse_inertia=0.0 if body.transverse_inertia is None else body.transverse_inertia,
        release=release,
    )[0]
    return row


def _parameter_vector(body, env, spin_sign, aero_on, scales, release=(0.0, 0.0)) -> np.ndarray:
    # a copy: the cached row is shared by every flight with these inputs
    key = tuple(sorted(scales.items()))
    release = (float(release[0]), float(release[1]))
    return _parameter_row(body, env, float(spin_sign), bool(aero_on), key, release).copy()
