"""The one registry of the per-flight parameters: what each is, where it goes and what it may be.

Every parameter a study, a fit, the command line or the explorer can vary is one
:class:`Parameter` in :data:`PARAMETERS`, and every part of ringwing reads it from here:

* its name (``"speed"``), result-table column (``"speed_m_s"``), unit and description;
* where its value goes: a field of the :class:`~ringwing.Launch` (``launch_field``), of the body
  (``body_field``), of the :class:`~ringwing.Environment` (``env_field``), of the
  :class:`~ringwing.Ring` (``ring_field``), or a slot of the compiled core's per-flight
  parameter vector (``slot``, :mod:`ringwing.core.layout`; the scale factors);
* its domain (values outside mean nothing: a ValueError) and, for the scale factors, the
  validity range of :mod:`ringwing.validity` (a refusal outside ``refuse``, a warning outside
  ``warn``);
* its default uncertainty (the paper's one sigma for launch 1, ``uncertainty``), the default
  interval of an optimum search (``search``), the default bounds and typical step of a fit
  (``fit_bounds``, ``fit_step``);
* its command-line flag (``flag``) and explorer field (``field``).

Adding a parameter is one entry here plus the physics that uses it (a slot in
:mod:`ringwing.core.layout` read by :mod:`ringwing.core.dynamics`, or a field of a domain
object).  Parameters of an aerodynamic model's *family* (``kind="aero"``) are made from the
family's own description by :func:`ringwing.analysis.parameters.aero_parameters`.

Angles are in degrees and the spin in Hz here, as on the command line and in result tables;
the core converts them to SI once (:func:`ringwing.analysis.parameters.batch_inputs`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .core import layout as lay
from .errors import InputError

_INF = math.inf

#: Speed of sound in dry air at 20 C, m/s: ``sqrt(1.4 * 287.05 J/(kg K) * 293.15 K)``, the
#: paper's air (rho = 1.204 kg/m^3 at 20 C).
SPEED_OF_SOUND = math.sqrt(1.4 * 287.05 * 293.15)
#: Largest Mach number of an incompressible model (Anderson, sec. 8.4: density changes < 5 %):
#: the tables, the theories and the solver (the paper's CFD ran at Mach 0.05).  One limit for
#: ``simulate``, the studies and ``aero solve``.
MACH_LIMIT = 0.3


@dataclass(frozen=True)
class Range:
    """The validity range of one quantity of a ring or its flow, read by every command that takes it.

    ``aero solve`` (:func:`ringwing.aero.solve_ring`), a :class:`~ringwing.Ring` (and so
    ``simulate`` and every study) and the geometry studies (the ``"solver"`` family,
    :data:`ringwing.aero.geometry_family.GEOMETRY_PARAMETERS`) check the same :data:`RANGES`.

    Attributes
    ----------
    name, unit : str
        The quantity (the solver's name) and its unit.
    low, high : float
        Allowed values, in ``unit``: ``low <= value <= high`` (``low < value`` when not ``closed_low``).
    why : str
        Where the bounds come from, in a few words for the messages.
    """

    name: str
    unit: str
    low: float
    high: float
    why: str
    closed_low: bool = True

    def contains(self, value) -> bool:
        """True when ``value`` is a finite number inside the range."""
        try:
            value = float(value)
        except (TypeError, ValueError):
            return False
        above = value >= self.low if self.closed_low else value > self.low
        return math.isfinite(value) and above and value <= self.high

    @property
    def allowed(self) -> str:
        """The range as an interval, ``"[0.02, 1] m"`` (``(`` for an open end)."""
        return f"{'[' if self.closed_low else '('}{self.low:g}, {self.high:.5g}] {self.unit}".rstrip()

    def check(self, value, field: str | None = None):
        """``value`` when inside the range, else an :class:`InputError` naming ``field``, value and range."""
        if self.contains(value) and not isinstance(value, bool):
            return value
        from ._validation import show

        unit = f" {self.unit}" if self.unit else ""
        raise InputError(
            field or self.name,
            f"{show(value)}{unit} is outside {self.allowed}, {self.why} (docs/validity.md)",
            value=value,
            allowed=self.allowed,
        )


#: Largest |magnus_coef| (:class:`ringwing.Body`'s Magnus term): in potential flow a cylinder whose
#: surface drags the air round with it has the lift coefficient 2 pi times its spin ratio
#: (Kutta-Joukowski), and Prandtl's limit bounds a rotating cylinder's lift coefficient by 4 pi
#: (W. M. Swanson, "The Magnus effect: a summary of investigations to date", J. Basic Eng. 83,
#: 1961); real ones lie far below both.
MAGNUS_LIMIT = 10.0

#: One range per quantity (docs/validity.md, "Ring geometry and airspeed"), from the physics and
#: the solver's validity:
#:
#: * ``chord`` (mean chord ``l``), 5 mm to 0.3 m: at the paper's speeds, 6 to 18 m/s ('Aerodynamic
#:   Forces'), the chord Reynolds number ``v l / nu`` stays between 2.0e3 (5 mm at 6 m/s) and
#:   3.6e5 (0.3 m at 18 m/s): below the 5e5 laminar-turbulent transition of the flat plate
#:   (:data:`ringwing.validity.TRANSITION_REYNOLDS`, the Blasius wall shear of the spin decay and
#:   the solver's laminar skin friction) and with a boundary layer thinner than ``5 l / sqrt(Re)``
#:   = 11 % of the chord (Blasius; Schlichting, *Boundary-Layer Theory*, ch. 7), the attached
#:   thin-layer flow the potential-flow vortex lattice assumes.
#: * ``diameter`` (outer diameter ``d``), 0.02 to 1 m: the potential flow depends on ``l/d`` only,
#:   so the bounds are the thin-ring model's scope: at 20 mm a 1 mm wall (the X-Zylo's, 1 % of its
#:   97 mm) is 5 % of the diameter, still thin for a model that ignores the thickness; 1 m covers
#:   the wind-tunnel annular wings the solver is validated on (NACA TN 4117, 0.235 to 0.704 m;
#:   docs/solver.md).
#: * ``te_waves`` 0 to 64 and ``te_amplitude`` (crest-to-trough height ``h``) 0 to 0.1 m, also below
#:   twice the mean chord (the shortest chord ``l - h/2`` stays positive): the vortex lattice
#:   resolves a wave with 4 panels around the ring (``aero.solver.geometry.PANELS_PER_WAVE``), so
#:   64 waves need 256; the X-Zylo has 5 waves of 13 mm.
#: * ``camber`` (maximum camber of the mean line, fraction of the chord) -0.1 to 0.1: thin-aerofoil
#:   theory takes small mean-line slopes (the NACA four-digit lines reach 9 %; Abbott and von
#:   Doenhoff, *Theory of Wing Sections*, sec. 6.4).
#: * ``speed`` (airspeed) up to Mach :data:`MACH_LIMIT`: the incompressible model.
RANGES = {
    r.name: r
    for r in (
        Range("diameter", "m", 0.02, 1.0, "where ringwing's thin-ring models hold"),
        Range("chord", "m", 0.005, 0.3, "where the flow over the ring stays laminar and attached"),
        Range("te_waves", "", 0, 64, "the waves the vortex lattice resolves"),
        Range("te_amplitude", "m", 0.0, 0.1, "the trailing-edge wave heights ringwing's models hold for"),
        Range("camber", "", -0.1, 0.1, "the small mean-line slopes of thin-aerofoil theory"),
        Range(
            "speed", "m/s", 0.0, MACH_LIMIT * SPEED_OF_SOUND, f"below Mach {MACH_LIMIT:g}: the model is "
            "incompressible", closed_low=False,
        ),
    )
}  # fmt: skip


@dataclass(frozen=True)
class Parameter:
    """One variable of a flight: its meaning, where it goes, its domain and its defaults.

    Attributes
    ----------
    name : str
        The name studies, fits and ``--param`` use (``"angle"``).
    column : str
        Its column in result tables, with the unit (``"angle_deg"``).
    unit : str
        Unit of its values (``"deg"``; ``"x"`` for a scale factor).
    description : str
        What it is, for help texts and messages.
    low, high : float
        Domain, in ``unit``: allowed values are ``> low`` (``>= low`` when ``closed_low``) and ``< high``
        (``<= high`` when ``closed_high``).
    kind : {"flight", "aero"}
        ``"flight"``: an entry of each flight's state or parameter vector; ``"aero"``: selects
        the member of the aerodynamic model's family.
    nominal : float, optional
        Nominal value (in ``unit``) of an ``"aero"`` parameter (a flight parameter's comes from the nominal
        ring, launch and air).
    launch_field, body_field, env_field, ring_field : str, optional
        The attribute of the :class:`~ringwing.Launch`, :class:`~ringwing.Body`,
        :class:`~ringwing.Environment` or :class:`~ringwing.Ring` that holds its nominal value.
    slot : int, optional
        Its index in the per-flight parameter vector (:mod:`ringwing.core.layout`), for a
        parameter that no domain object holds (the scale factors, nominally 1).
    refuse, warn : tuple of float, optional
        Closed validity range (in ``unit``) of a flight (:mod:`ringwing.validity`): outside ``refuse`` the
        flight is refused, outside ``warn`` it warns.
    uncertainty : float, optional
        Default one-sigma uncertainty: the paper's for launch 1 (section 'Detailed Results for
        a single Launch'), in the parameter's unit (relative for a scale factor).
    search : tuple of float, optional
        Default interval (in ``unit``) of :func:`ringwing.analysis.optimize`.
    fit_bounds : tuple of float, optional
        Default bounds (in ``unit``) of a fit (:class:`ringwing.experiment.FitParameter`).
    fit_step : float, optional
        Typical scale (in ``unit``) of the parameter in a fit (its finite-difference step).
    flag : str, optional
        The command-line flag that sets its nominal value (``"--angle"``).
    field : str, optional
        The explorer's input field (:mod:`ringwing.app.fields`).
    """

    name: str
    column: str
    unit: str
    description: str
    low: float
    high: float
    closed_low: bool = False
    closed_high: bool = False
    kind: str = "flight"
    nominal: float | None = None
    launch_field: str | None = None
    body_field: str | None = None
    env_field: str | None = None
    ring_field: str | None = None
    slot: int | None = None
    refuse: tuple[float, float] | None = None
    warn: tuple[float, float] | None = None
    uncertainty: float | None = None
    search: tuple[float, float] | None = None
    fit_bounds: tuple[float, float] | None = None
    fit_step: float | None = None
    flag: str | None = None
    field: str | None = None

    def check(self, values: np.ndarray) -> np.ndarray:
        """Raise a ValueError naming the parameter and the first value outside its domain."""
        values = np.asarray(values, dtype=float)
        bad = ~np.isfinite(values)
        bad |= (values < self.low) if self.closed_low else (values <= self.low)
        bad |= (values > self.high) if self.closed_high else (values >= self.high)
        if bad.any():
            first = values[np.argmax(bad)] if values.ndim else float(values)
            low = "[" if self.closed_low else "("
            high = "]" if self.closed_high else ")"
            allowed = f"{low}{self.low:g}, {self.high:g}{high} {self.unit}"
            raise InputError(
                self.name,
                f"{float(first)!r} {self.unit} is outside the allowed range {allowed}",
                value=float(first),
                allowed=allowed,
            )
        return values


#: Where a scale factor stops meaning an uncertainty of the model (docs/validity.md): refused
#: outside [0.1, 10], a warning outside [1/3, 3] (the spread of the paper's models around its CFD).
_SCALE_REFUSE = (0.1, 10.0)
_SCALE_WARN = (1.0 / 3.0, 3.0)


def _scale(name: str, what: str, slot: int, uncertainty: float | None = None) -> Parameter:
    return Parameter(
        name, f"{name}_scale", "x", f"{what} scale", 0.0, _INF, closed_low=True, slot=slot,
        refuse=_SCALE_REFUSE, warn=_SCALE_WARN, uncertainty=uncertainty,
        # a fit of a scale stops where the flight would be refused
        fit_bounds=_SCALE_REFUSE,
    )  # fmt: skip


#: Everything a flight can vary, in the order of result tables.  Angles in degrees and spin in
#: Hz, as on the command line.  Uncertainties: the paper's for launch 1; the ring thickness is
#: listed there as uncertain without a value: 0.05 mm (caliper resolution) is our assumption.
PARAMETERS = {
    p.name: p
    for p in (
        Parameter(
            "speed", "speed_m_s", "m/s", "launch speed", 0.0, _INF, launch_field="speed",
            uncertainty=0.21, search=(5.0, 30.0), fit_bounds=(0.5, 100.0), fit_step=1.0,
            flag="--speed", field="speed",
        ),
        Parameter(
            "angle", "angle_deg", "deg", "launch angle", -90.0, 90.0, launch_field="angle_deg",
            uncertainty=0.34, search=(0.0, 45.0), fit_bounds=(-89.5, 89.5), fit_step=1.0,
            flag="--angle", field="angle",
        ),
        Parameter(
            "spin", "spin_hz", "Hz", "spin rate", 0.0, _INF, launch_field="spin_hz",
            uncertainty=0.4, search=(5.0, 100.0), fit_bounds=(0.5, 300.0), fit_step=1.0,
            flag="--spin", field="spin",
        ),
        Parameter(
            "height", "height_m", "m", "tip height at release", 0.0, _INF, launch_field="height",
            uncertainty=0.01, fit_bounds=(0.01, 20.0), fit_step=0.1, flag="--height", field="height",
        ),
        Parameter(
            "aoa", "aoa_deg", "deg", "initial angle of attack", -90.0, 90.0, launch_field="aoa_deg",
            search=(-10.0, 20.0), fit_bounds=(-89.5, 89.5), fit_step=1.0, flag="--aoa", field="aoa",
        ),
        Parameter(
            "heading", "heading_deg", "deg", "launch heading", -180.0, 180.0, closed_high=True,
            launch_field="heading_deg", fit_bounds=(-180.0, 180.0), fit_step=1.0, flag="--heading",
            field="heading",
        ),
        Parameter(
            "roll", "roll_deg", "deg", "roll about the velocity at release (a disc's hyzer or anhyzer)",
            -90.0, 90.0, closed_low=True, closed_high=True, launch_field="roll_deg", search=(-45.0, 45.0),
            fit_bounds=(-90.0, 90.0), fit_step=1.0, flag="--roll", field="roll",
        ),
        # a hand throw's wobble: only the full rigid body (dynamics="rigid") flies one; at most
        # the spin's rate (ringwing.Launch.aoa_rate_deg_s)
        Parameter(
            "aoa_rate", "aoa_rate_deg_s", "deg/s", "pitch rate of the axis at release (a wobble)",
            -_INF, _INF, launch_field="aoa_rate_deg_s", search=(-500.0, 500.0),
            fit_bounds=(-3600.0, 3600.0), fit_step=10.0, flag="--aoa-rate", field="aoa_rate",
        ),
        Parameter(
            "mass", "mass_kg", "kg", "ring mass", 0.0, _INF, body_field="mass", uncertainty=0.16e-3,
            fit_step=1e-3,
        ),
        Parameter(
            "com", "com_m", "m", "centre of mass behind the leading edge", 0.0, _INF,
            body_field="com_from_nose", uncertainty=0.1e-3, fit_step=1e-3,
        ),
        Parameter(
            "thickness", "thickness_m", "m", "wall thickness at the leading edge", 0.0, _INF,
            ring_field="thickness", uncertainty=0.05e-3, fit_step=1e-4,
        ),
        Parameter(
            "gravity", "gravity_m_s2", "m/s^2", "gravitational acceleration", 0.0, _INF,
            env_field="gravity", uncertainty=0.02,
        ),
        Parameter("density", "density_kg_m3", "kg/m^3", "air density", 0.0, _INF, env_field="density"),
        # the wind (ringwing.wind): the mean wind's speed at its reference height and where it
        # blows towards (counter-clockwise from x seen from above: 180 is a headwind of heading 0)
        Parameter(
            "wind_speed", "wind_speed_m_s", "m/s", "mean wind speed at its reference height", 0.0,
            MACH_LIMIT * SPEED_OF_SOUND, closed_low=True, closed_high=True, env_field="wind_speed",
            search=(0.0, 10.0), fit_bounds=(0.0, 30.0), fit_step=0.5, flag="--wind", field="wind_speed",
        ),
        Parameter(
            "wind_direction", "wind_direction_deg", "deg", "direction the wind blows towards", -360.0,
            360.0, closed_low=True, closed_high=True, env_field="wind_direction_deg",
            search=(-180.0, 180.0), fit_bounds=(-360.0, 360.0), fit_step=10.0, flag="--wind-direction",
            field="wind_direction",
        ),
        Parameter(
            "gust_intensity", "gust_intensity_m_s", "m/s", "standard deviation of the horizontal gusts",
            0.0, MACH_LIMIT * SPEED_OF_SOUND, closed_low=True, closed_high=True,
            env_field="gust_intensity", flag="--gusts", field="gust_intensity",
        ),
        Parameter(
            "gust_seed", "gust_seed", "1", "seed of the gust field", 0.0, 2.0**53, closed_low=True,
            closed_high=True, env_field="gust_seed", flag="--gust-seed",
        ),
        # the ring's missing terms (sec:OpenIssues, item v), 0 for every shipped body
        Parameter(
            "magnus", "magnus_coef", "1", "Magnus side-force coefficient", -MAGNUS_LIMIT, MAGNUS_LIMIT,
            closed_low=True, closed_high=True, body_field="magnus_coef", search=(-1.0, 1.0),
            fit_bounds=(-MAGNUS_LIMIT, MAGNUS_LIMIT),
            fit_step=0.05, flag="--magnus",
        ),
        Parameter(
            "cop_offset", "cop_offset_m", "m", "centre-of-pressure offset from the axis, along the lift",
            -_INF, _INF, body_field="cop_offset", search=(-0.005, 0.005), fit_step=1e-4, flag="--cop-offset",
        ),
        Parameter(
            "cop_offset_side", "cop_offset_side_m", "m", "centre-of-pressure offset from the axis, sideways",
            -_INF, _INF, body_field="cop_offset_side", search=(-0.005, 0.005), fit_step=1e-4,
            flag="--cop-offset-side",
        ),
        _scale("cl", "lift coefficient", lay.CL_SCALE),
        _scale("cd", "drag coefficient", lay.CD_SCALE),
        _scale("cop", "centre-of-pressure distance", lay.COP_SCALE),
        _scale("shear", "wall shear stress", lay.SHEAR_SCALE, uncertainty=0.15),
    )
}  # fmt: skip

#: The multipliers of the aerodynamic model a flight carries (``simulate(scales=...)``), 1 at
#: the model as it is: the parameters with a slot of their own.
SCALE_NAMES = tuple(name for name, p in PARAMETERS.items() if p.slot is not None)
#: Launch parameters: name -> the :class:`~ringwing.Launch` attribute that holds it.
LAUNCH_FIELDS = {name: p.launch_field for name, p in PARAMETERS.items() if p.launch_field}

#: The paper's one-sigma uncertainties for launch 1, in the order the paper lists them (the order
#: in which a corridor adds up their squares).
PAPER_UNCERTAINTY = {
    name: PARAMETERS[name].uncertainty
    for name in ("speed", "angle", "spin", "mass", "com", "height", "gravity", "thickness", "shear")
}
#: The paper's CFD margins for each turbulence model, chosen from the mesh study (tab:MeshStudy).
PAPER_CFD_UNCERTAINTY = {
    "k-omega-sst": {"cl": 0.01, "cd": 0.01, "cop": 0.05},
    "transition-sst": {"cl": 0.02, "cd": 0.02, "cop": 0.08},
}


def parameter(name: str) -> Parameter:
    """The :class:`Parameter` called ``name``, or a ValueError listing the allowed names."""
    if name not in PARAMETERS:
        raise ValueError(f"parameter: {name!r} is not known; allowed: {', '.join(PARAMETERS)}")
    return PARAMETERS[name]


def paper_uncertainties(aero: str = "k-omega-sst") -> dict[str, float]:
    """The paper's uncertainties for launch 1 with the CFD margins of ``aero``.

    For a model other than the two turbulence models the CFD margins of
    k-omega-SST are used; a version (``"transition-sst@1"``) does not change them.
    """
    # the paper's margins belong to the turbulence model, whatever the table version
    model = aero.split("@", 1)[0].strip().lower() if isinstance(aero, str) else ""
    cfd = PAPER_CFD_UNCERTAINTY.get(model, PAPER_CFD_UNCERTAINTY["k-omega-sst"])
    return {**PAPER_UNCERTAINTY, **cfd}


#: The paper's uncertainties that belong to the X-Zylo (its COM, wall, wall shear and CFD tables),
#: not to a flying disc: a disc's default study uncertainties are the launch's, its mass and g.
RING_ONLY_UNCERTAINTY = ("com", "thickness", "shear", "cl", "cd", "cop")


def default_uncertainties(body, aero="k-omega-sst") -> dict[str, float]:
    """:func:`paper_uncertainties`, without the X-Zylo's own terms for a disc (a body with a rim).

    ``body`` is the :class:`~ringwing.Body` a study flies (a Ring, or None, is no disc).
    """
    uncertainties = paper_uncertainties(aero)
    if getattr(body, "rim_radius", 0.0) > 0.0:
        return {k: v for k, v in uncertainties.items() if k not in RING_ONLY_UNCERTAINTY}
    return uncertainties


def nominal_values(ring, launch, env) -> dict[str, float]:
    """The value of every parameter for the nominal flight, in the units of :data:`PARAMETERS`.

    ``ring`` is a :class:`~ringwing.Ring` or a :class:`~ringwing.Body`; ``thickness`` is there
    only for a Ring.
    """
    body = ring.body() if hasattr(ring, "body") else ring  # a Ring makes its Body
    values = {}
    for name, p in PARAMETERS.items():
        if p.launch_field:
            values[name] = getattr(launch, p.launch_field)
        elif p.body_field:
            values[name] = getattr(body, p.body_field)
        elif p.env_field:
            values[name] = getattr(env, p.env_field)
        elif p.slot is not None:
            values[name] = 1.0
    # the ring's own fields last (a Body has none)
    for name, p in PARAMETERS.items():
        if p.ring_field and hasattr(ring, "body") and hasattr(ring, p.ring_field):
            values[name] = getattr(ring, p.ring_field)
    return values


__all__ = [
    "LAUNCH_FIELDS",
    "MACH_LIMIT",
    "MAGNUS_LIMIT",
    "PAPER_CFD_UNCERTAINTY",
    "PAPER_UNCERTAINTY",
    "PARAMETERS",
    "RANGES",
    "RING_ONLY_UNCERTAINTY",
    "SCALE_NAMES",
    "SPEED_OF_SOUND",
    "Parameter",
    "Range",
    "default_uncertainties",
    "nominal_values",
    "paper_uncertainties",
    "parameter",
]
