"""The parameters a study may vary, their units, domains and the paper's uncertainties.

A study names parameters (``"speed"``, ``"angle"``, ``"com"``, ``"cop"``...)
and gives arrays of values in the units of :data:`PARAMETERS` (m/s, degrees,
Hz, m, kg; the aerodynamic scale factors are 1 at the nominal model).
:func:`batch_inputs` turns a nominal ring, launch and air plus those arrays
into the arrays the compiled batch engine flies.

Two kinds of parameter
----------------------
``kind="flight"``
    The parameters of :data:`PARAMETERS`: entries of each flight's initial
    state or parameter vector.
``kind="aero"``
    Parameters of the *family* of member tables an aerodynamic model may
    offer (:func:`aero_parameters`).  Their names, units and ranges come
    from the family, not from this module.  A flight's values of them select
    its member: :func:`member_routing` finds the distinct combinations, each
    becomes one member kernel and each flight gets its member's index.

The family protocol
-------------------
A model's ``family`` attribute is ``None`` (no family) or an object with

* ``parameters``: a mapping name -> :class:`FamilyParameter`, any object
  with its attributes ``nominal, low, high, unit, description``, or a
  5-tuple of them; values must lie in the closed range ``[low, high]``;
* ``stacked_kernels(values)``: ``values`` maps *every* family parameter to a
  float array of length ``K`` (one entry per member); returns the ``K``
  members as a :class:`ringwing.core.members.StackedKernel`, member ``k``
  made from the ``k``-th entries, for the model as flown (its reference
  area and length).  It must be deterministic: the members are built in
  each task of a study (:func:`ringwing.analysis.batch.simulate_many`), and
  for a checkpoint also beforehand, to identify the study.

and optionally

* ``body_geometry(values)``: for a family of ring *geometries* (the
  solver's, :mod:`ringwing.aero.geometry_family`), ``values`` maps the
  family parameters a study varies to arrays of length 1 or ``n`` (one per
  flight); returns some of :data:`GEOMETRY_FIELDS` (fields of
  :class:`~ringwing.Ring`, m) per flight, so that the body of each flight
  follows its geometry (:data:`BODY_RULES`, :func:`batch_inputs`);
* ``work(values, built_twice=False)``: for a family whose members cost time
  to build (the solver's: one vortex lattice each), ``values`` as for
  ``stacked_kernels``; returns ``solves``, ``seconds``, ``bytes`` and
  ``mesh``, which :func:`ringwing.analysis.budget.check_solving` refuses
  above its cap or announces, before anything is built.

For a dask cluster the family must pickle.
"""

from __future__ import annotations

import math

import numpy as np

from .. import _validation as check
from .._inputs import parameter_vectors
from ..aero.base import FamilyParameter
from ..bodies import (
    Body,
    Ring,
    cop_off_body,
    shell_spin_inertia,
    shell_transverse_inertia,
    shell_wetted_area,
)
from ..errors import InputError
from ..launch import Environment, Launch, disc_spin_sign, initial_states, rigid_states

# The registry of every flight parameter lives below this module (ringwing.parameters); its
# names stay importable from here, where studies have always found them.
from ..parameters import (
    PAPER_CFD_UNCERTAINTY,
    PAPER_UNCERTAINTY,
    PARAMETERS,
    SCALE_NAMES,
    Parameter,
    nominal_values,
    paper_uncertainties,
    parameter,
)
from ..scenario import check_wobbles
from ..wind import wind_components

#: Parameters whose uncertainty is relative (a fraction of the nominal 1): the
#: multipliers a single flight takes as ``simulate(scales=...)``.
SCALE_PARAMETERS = SCALE_NAMES


def _model_name(model) -> str:
    return "none" if model is None else str(getattr(model, "name", model))


def aero_parameters(model) -> dict[str, Parameter]:
    """The ``kind="aero"`` parameters of ``model``'s family (empty without a family).

    Parameters
    ----------
    model : object or None
        A resolved aerodynamic model (:func:`ringwing.flight.resolve_aero`);
        its ``family`` attribute, if any, follows the protocol of the module
        docstring.

    Returns
    -------
    dict
        Name -> :class:`Parameter` with ``kind="aero"``, the family's
        closed range ``[low, high]`` and ``nominal``; the result-table column
        is the name itself.

    Raises
    ------
    ValueError
        For a family parameter that is malformed, has an empty range or a
        nominal value outside it, or whose name is already a flight parameter.
    """
    family = None if model is None else getattr(model, "family", None)
    if family is None:
        return {}
    out = {}
    for name, spec in dict(family.parameters).items():
        where = f"family parameter {name!r} of the aero model {_model_name(model)!r}"
        if name in PARAMETERS:
            raise ValueError(f"{name}: the {where} has the name of a flight parameter; rename it")
        try:
            if hasattr(spec, "nominal"):  # a FamilyParameter, or a family's own record with these fields
                fields = (spec.nominal, spec.low, spec.high, spec.unit, spec.description)
            else:
                fields = tuple(spec)
            nominal, low, high, unit, description = fields
            nominal, low, high = float(nominal), float(low), float(high)
        except (TypeError, ValueError, AttributeError):
            raise ValueError(
                f"{name}: the {where} is {spec!r}; need (nominal, low, high, unit, description)"
            ) from None
        if not low < high:
            raise ValueError(f"{name}: the {where} has the empty range [{low!r}, {high!r}]")
        out[name] = Parameter(
            name, name, str(unit), str(description), low, high, closed_low=True, closed_high=True,
            kind="aero", nominal=nominal,
        )  # fmt: skip
        out[name].check(nominal)
    return out


def value_arrays(values: dict, model=None, *, n: int | None = None) -> tuple[dict, dict, dict, int]:
    """Split and check a study's values: flight parameters, aero-family parameters, number of flights.

    Parameters
    ----------
    values : dict
        Parameter name -> array of length ``n`` (or a scalar): names of
        :data:`PARAMETERS` and of the family of ``model``
        (:func:`aero_parameters`).
    model : object or None
        The resolved aerodynamic model.
    n : int, optional
        Number of flights; default the length of the longest array.

    Returns
    -------
    flight : dict
        The flight parameters' values, as 1-d float arrays of length 1 or ``n``.
    aero : dict
        The aero-family parameters' values, likewise.
    family : dict
        Every parameter of the model's family (name -> :class:`Parameter`).
    n : int
        Number of flights.

    Raises
    ------
    ValueError
        Naming a parameter that is not known (with the model and the
        allowed names), arrays of different lengths, or a value outside
        a parameter's range.
    """
    family = aero_parameters(model)
    known = {**PARAMETERS, **family}
    for name in values:
        if name in known:
            continue
        allowed = f"parameter: {name!r} is not known; allowed: {', '.join(PARAMETERS)}"
        if family:
            raise ValueError(
                f"{allowed}, and the family parameters of the aero model {_model_name(model)!r}: "
                f"{', '.join(family)}"
            )
        raise ValueError(
            f"{allowed} (the aero model {_model_name(model)!r} has no family of member tables to vary)"
        )
    arrays = {name: np.atleast_1d(np.asarray(v, dtype=float)) for name, v in values.items()}
    n = max((a.size for a in arrays.values()), default=1) if n is None else n
    for name, a in arrays.items():
        if a.ndim != 1 or a.size not in (1, n):
            raise ValueError(f"{name}: {a.size} values given, but other parameters have {n}")
        known[name].check(a)
    flight = {name: a for name, a in arrays.items() if known[name].kind == "flight"}
    aero = {name: a for name, a in arrays.items() if known[name].kind == "aero"}
    return flight, aero, family, n


def member_routing(aero: dict, family: dict[str, Parameter], n: int) -> tuple[dict, np.ndarray]:
    """The distinct members of a study and the member of each flight.

    Parameters
    ----------
    aero : dict
        Values of some family parameters (arrays of length 1 or ``n``);
        the others keep their nominal value.
    family : dict
        Every parameter of the family (:func:`aero_parameters`).
    n : int
        Number of flights.

    Returns
    -------
    members : dict
        Every family parameter -> array of length ``K``: the distinct
        combinations of values (sorted), one per member.  Duplicates fly
        with one member, so a corridor over ``p`` family parameters needs
        ``1 + 2 p`` members however many flights share them.
    index : ndarray of int64, shape (n,)
        The member of each flight.
    """
    names = list(family)
    rows = np.empty((n, len(names)))
    for j, name in enumerate(names):
        rows[:, j] = aero.get(name, family[name].nominal)
    unique, index = np.unique(rows, axis=0, return_inverse=True)
    members = {name: np.ascontiguousarray(unique[:, j]) for j, name in enumerate(names)}
    return members, index.reshape(-1).astype(np.int64)


#: How the body of a flight follows a ring geometry that its aerodynamic family varies
#: (``simulate_many(body=...)``, ``--body`` on the command line; docs/solver.md):
#: ``"scaled"`` the same material and wall (mass in proportion to the shell's volume at the
#: ring's wall thickness, centre of mass at the same fraction of the mean chord, spin inertia,
#: wetted area, spin radius and length of the new geometry; a varied ``mass`` or ``com`` is the
#: ring's at its own geometry, scaled likewise); ``"fixed"`` the body of the ring as given,
#: whatever the geometry of the aerodynamics.
BODY_RULES = ("scaled", "fixed")
#: Ring fields a family's ``body_geometry`` may give per flight (see the module docstring).
GEOMETRY_FIELDS = ("outer_diameter", "chord_mean", "trailing_edge_amplitude")
#: Result-table columns of the body of each flight when it follows the geometry -> the key of
#: the body :func:`batch_inputs` returns.
BODY_COLUMNS = {
    "body_mass_kg": "mass",
    "body_com_m": "com",
    "body_spin_inertia_kg_m2": "spin_inertia",
    "body_length_m": "length",
}


def _ring_body(ring: Ring, v: dict, geometry: dict, rule: str, n: int) -> dict:
    """Per-flight body columns of a :class:`Ring` whose geometry may differ flight by flight.

    ``v`` holds every flight parameter per flight, ``geometry`` some of
    :data:`GEOMETRY_FIELDS` per flight.  Rules: :data:`BODY_RULES`; with
    ``"scaled"`` the ``mass`` and ``com`` of ``v`` are the ring's at its own
    geometry (a study's uncertainty of them included) and are scaled to the
    flight's geometry.
    """
    unknown = sorted(set(geometry) - set(GEOMETRY_FIELDS))
    if unknown:
        raise ValueError(f"geometry: unknown {', '.join(unknown)}; allowed: {', '.join(GEOMETRY_FIELDS)}")
    if rule == "fixed":
        geometry = {}
    shape = (n,)
    diameter = np.broadcast_to(geometry.get("outer_diameter", ring.outer_diameter), shape)
    chord = np.broadcast_to(geometry.get("chord_mean", ring.chord_mean), shape)
    amplitude = np.broadcast_to(geometry.get("trailing_edge_amplitude", ring.trailing_edge_amplitude), shape)
    # the same material and wall: the shell's volume pi t (d - t) l at the ring's own wall
    # thickness t (a varied thickness is a measurement of the same ring, whose mass is measured),
    # and the same distribution of mass along the chord
    mass, com = v["mass"], v["com"]
    if geometry:  # (without one, the ring's own numbers to the last bit)
        wall = ring.thickness
        mass = mass * ((diameter - wall) * chord / ((ring.outer_diameter - wall) * ring.chord_mean))
        com = com * (chord / ring.chord_mean)
    outer = 0.5 * diameter
    too_thick = v["thickness"] >= outer
    if too_thick.any():
        i = int(np.argmax(too_thick))
        raise ValueError(
            f"thickness: {float(v['thickness'][i])!r} m is not below the outer radius {float(outer[i])!r} m"
        )
    inner = outer - v["thickness"]
    return {
        "mass": np.asarray(mass, dtype=float),
        "com": np.asarray(com, dtype=float),
        "spin_inertia": shell_spin_inertia(mass, outer, inner),
        "transverse_inertia": np.asarray(shell_transverse_inertia(mass, outer, inner, chord), dtype=float),
        "wetted_area": shell_wetted_area(outer, inner, chord),
        "spin_radius": np.asarray(outer, dtype=float),
        # chord_max, moved by the change of the mean chord and of the trailing edge's half height
        "length": ring.chord_max + (chord - ring.chord_mean) + (amplitude - ring.trailing_edge_amplitude),
    }


def batch_inputs(
    ring: Ring | Body,
    launch: Launch,
    env: Environment,
    values: dict,
    *,
    aero_on: bool = True,
    n=None,
    geometry: dict | None = None,
    body: str = "scaled",
    dynamics: str = "gyroscopic",
):
    """Arrays for :func:`ringwing.core.batch.fly_batch` from nominal objects and varied values.

    Parameters
    ----------
    ring : Ring or Body
        Nominal body; ``thickness`` can only vary for a :class:`Ring`.
    launch, env
        Nominal launch and air.
    values : dict
        Flight-parameter name -> array of length ``n`` (or a scalar), in the
        units of :data:`PARAMETERS`; parameters not named keep their nominal
        value.
    aero_on : bool
        False for the reference parabola.
    n : int, optional
        Number of flights, when other values (an aero family's) set it;
        default the length of the longest array.
    geometry : dict, optional
        Some of :data:`GEOMETRY_FIELDS` (fields of :class:`Ring`, m) -> array
        of length ``n`` or 1: the geometry each flight's aerodynamics was
        solved for (a family's ``body_geometry``).  Only for a :class:`Ring`.
    body : {"scaled", "fixed"}
        How the body follows ``geometry`` (:data:`BODY_RULES`).  With
        ``"scaled"``, a ``mass`` or ``com`` among ``values`` is the ring's at
        its own geometry and is scaled like the nominal one.
    dynamics : {"gyroscopic", "rigid"}
        The flight model (:func:`ringwing.simulate`): the full rigid body's states have 13
        entries and its flights may start with a wobble (``aoa_rate``).

    Returns
    -------
    y0s : ndarray, shape (n, 9) or (n, 13)
    params : ndarray, shape (n, N_PARAMS)
    headings : ndarray, shape (n,)
        Launch headings, rad.
    bodies : dict
        Per flight (arrays of length ``n``): ``mass`` (kg), ``com`` (m),
        ``spin_inertia`` and ``transverse_inertia`` (kg m^2; NaN for a Body without one),
        ``wetted_area`` (m^2), ``spin_radius`` and ``length`` (m) of the body flown.
    """
    check.choice("body", body, BODY_RULES)
    arrays, _, _, n = value_arrays(values, n=n)
    if "thickness" in arrays and not isinstance(ring, Ring):
        raise ValueError("thickness: only a Ring has a wall thickness to vary")
    if geometry and not isinstance(ring, Ring):
        raise ValueError("geometry: only a Ring has a geometry for its body to follow")
    nominal = nominal_values(ring, launch, env)
    v = {
        name: np.broadcast_to(arrays.get(name, nominal.get(name, 0.0)), (n,)).astype(float)
        for name in nominal
    }
    if isinstance(ring, Ring):
        flown = _ring_body(ring, v, dict(geometry or {}), body, n)
    else:
        # the same body with another mass: the same radius of gyration
        flown = {
            "mass": v["mass"],
            "com": v["com"],
            "spin_inertia": ring.spin_inertia * v["mass"] / ring.mass,
            "transverse_inertia": np.nan * v["mass"]
            if ring.transverse_inertia is None
            else ring.transverse_inertia * v["mass"] / ring.mass,
            "wetted_area": np.full(n, ring.wetted_area),
            "spin_radius": np.full(n, ring.spin_radius),
            "length": np.full(n, ring.length),
        }
    for name in ("mass", "spin_inertia", "wetted_area"):
        bad = ~(flown[name] > 0.0)
        if bad.any():
            first = float(flown[name][np.argmax(bad)])
            raise ValueError(f"{name}: {first!r} of the body flown is not > 0")
    for name in ("cop_offset", "cop_offset_side"):  # a COP off the body means nothing
        off = np.abs(v[name]) > flown["spin_radius"]
        if off.any():
            i = int(np.argmax(off))
            raise cop_off_body(name, float(v[name][i]), float(flown["spin_radius"][i]))
    disc = isinstance(ring, Body) and ring.rim_radius > 0.0  # centred on its COM: com 0
    # the core's spin sign: a disc's spin direction is named from above
    spin_sign = disc_spin_sign(launch.spin_sign) if disc else launch.spin_sign
    outside = (flown["com"] != 0.0) if disc else (flown["com"] <= 0.0) | (flown["com"] >= flown["length"])
    if outside.any():
        i = int(np.argmax(outside))
        allowed = "0 m (a disc's centre)" if disc else f"(0, {float(flown['length'][i])!r}) m"
        raise ValueError(f"com: {float(flown['com'][i])!r} m is outside the body; it must lie in {allowed}")

    params = parameter_vectors(
        mass=flown["mass"],
        spin_inertia=flown["spin_inertia"],
        com=flown["com"],
        spin_radius=flown["spin_radius"],
        wetted_area=flown["wetted_area"],
        density=v["density"],
        nu=env.dynamic_viscosity / v["density"],
        gravity=v["gravity"],
        scales={name: v[name] for name in SCALE_PARAMETERS},
        aero_on=aero_on,
        wind=(*wind_components(v["wind_speed"], v["wind_direction"]), env.wind.vertical),
        wind_shape=env.wind,
        gusts=_gust_rows(env.wind.gusts, v["gust_intensity"], v["gust_seed"], arrays),
        magnus_coef=v["magnus"],
        cop_offset=v["cop_offset"],
        cop_offset_side=v["cop_offset_side"],
        rim_radius=ring.rim_radius if disc else 0.0,
        spin_damping=ring.spin_damping if disc else 0.0,
        disc_damping=ring.disc_damping if disc else (0.0, 0.0, 0.0),
        spin_sign=spin_sign,
        transverse_inertia=np.nan_to_num(flown["transverse_inertia"], nan=0.0),
        release=(launch.release_x, launch.release_y),
    )
    headings = np.radians(v["heading"])
    y0s = initial_states(
        v["speed"],
        np.radians(v["angle"]),
        2 * math.pi * v["spin"],
        v["height"],
        np.radians(v["aoa"]),
        headings,
        spin_sign,
        flown["com"],
        flown["spin_inertia"],
        np.radians(v["roll"]),
        disc,
        (launch.release_x, launch.release_y),
    )
    check_wobbles(
        dynamics, v["aoa_rate"], ~np.isnan(flown["transverse_inertia"]), field="aoa_rate", spin_hz=v["spin"]
    )
    if dynamics == "rigid":
        y0s = rigid_states(
            y0s, v["speed"], np.radians(v["angle"]), np.radians(v["aoa"]), headings, np.radians(v["roll"]),
            disc, np.radians(v["aoa_rate"]), flown["transverse_inertia"],
        )  # fmt: skip
    return np.ascontiguousarray(y0s), params, np.ascontiguousarray(headings), flown


def _gust_rows(gusts, intensity: np.ndarray, seed: np.ndarray, varied: dict):
    """Each flight's gust modes (one row for all when they share their gusts), or None."""
    if gusts is None:
        asked = [name for name in ("gust_intensity", "gust_seed") if name in varied]
        if asked:
            raise InputError(
                asked[0],
                "gusts need a gust field to vary: Environment(wind=Wind(...).with_gusts(intensity, "
                "length_scale)) gives it its length scale",
            )
        return None
    if np.any(seed != np.round(seed)):
        i = int(np.argmax(seed != np.round(seed)))
        raise InputError("gust_seed", f"{seed[i]!r} is not a whole number", value=float(seed[i]))
    pairs = np.stack([seed, intensity], axis=1)
    unique, index = np.unique(pairs, axis=0, return_inverse=True)
    rows = np.stack([gusts.modes_array(seed=int(s), intensity=float(u)) for s, u in unique])
    return rows[0] if len(unique) == 1 else rows[np.ravel(index)]


__all__ = [
    "BODY_COLUMNS",
    "BODY_RULES",
    "GEOMETRY_FIELDS",
    "PAPER_CFD_UNCERTAINTY",
    "PAPER_UNCERTAINTY",
    "PARAMETERS",
    "SCALE_PARAMETERS",
    "FamilyParameter",
    "Parameter",
    "aero_parameters",
    "batch_inputs",
    "member_routing",
    "nominal_values",
    "paper_uncertainties",
    "parameter",
    "value_arrays",
]
