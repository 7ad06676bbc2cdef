"""The vortex-lattice solver as a model studies can fly: ``aero="solver"`` and its family of geometries.

Issue 11, part B.  Three pieces:

* :func:`solver_model` (``get_model("solver", ring)``, ``--aero solver``): the
  :func:`~ringwing.aero.solver.solve_ring` table of the ring's own geometry
  (diameter = ``outer_diameter``, mean chord, ``trailing_edge_waves`` and the
  crest-to-trough height ``2 * trailing_edge_amplitude``), with a
  :class:`SolverFamily` as its ``family``;
* :class:`SolverFamily`: the family protocol of
  :mod:`ringwing.analysis.parameters` whose parameters are the geometry
  (:data:`GEOMETRY_PARAMETERS`: ``diameter``, ``chord``, ``te_amplitude``,
  ``camber``), so that a study varying them flies one solved member table
  per distinct geometry (a sweep of the chord through ``simulate_many``),
  each member's kernel on its own reference area ``d l`` and chord, solved
  tables cached by geometry (:data:`CACHE_SIZE`);
* :func:`table_source` and :func:`regenerate_table`: what a study file
  records of its table (the data digest, and for a solver table the
  :func:`solve_ring` arguments and table options) and the table rebuilt from
  that record, checked against the digest.

What follows the geometry (:func:`study_notes`): a member changes the
*aerodynamics* (coefficients, reference area ``d l``, COP in metres, the
wall-shear length), and :meth:`SolverFamily.body_geometry` gives the batch
engine each flight's ring geometry, so that the *body* follows it too
(mass, spin inertia, centre of mass, wetted area, spin radius and length;
:data:`ringwing.analysis.parameters.BODY_RULES`: ``"scaled"`` by default,
``"fixed"`` keeps the ``--ring``'s body).
"""

from __future__ import annotations

import functools

from ..parameters import RANGES
from .base import FamilyParameter

#: Family parameters: name -> (low, high, unit, description); nominal from the ring.  The
#: geometry's ranges are the one range of each quantity (:data:`ringwing.parameters.RANGES`: the
#: same for ``aero solve``, a Ring and ``simulate``; docs/validity.md).
GEOMETRY_PARAMETERS = {
    name: (RANGES[name].low, RANGES[name].high, RANGES[name].unit, text)
    for name, text in (
        ("diameter", "ring diameter d of the solved table (its reference area d*l)"),
        ("chord", "mean chord l of the solved table (reference length; COP in metres)"),
        ("te_amplitude", "crest-to-trough height of the trailing-edge waves (< 2 chord)"),
        ("camber", "maximum camber of the section, fraction of the chord, + outwards"),
    )
}
#: Solved member tables kept (their kernels, by rounded geometry).
CACHE_SIZE = 256
#: What a member costs besides its solve, s: its table (0.9-1.1 ms) and its kernel (1.0-1.1 ms),
#: measured for the X-Zylo's geometry at chords of 55 and 90 mm (benchmarks/geometry.py prints a
#: sweep's estimate beside its measured time).
TABLE_SECONDS = 2.5e-3
#: Digits of the geometry in the cache key (0.1 micrometre, as :func:`solve_ring`'s own cache).
_KEY_DIGITS = 7
#: The solve_ring arguments a table's metadata records (metadata key -> argument, type).
_METADATA_INPUTS = {
    "diameter_m": ("diameter", float),
    "te_waves": ("te_waves", int),
    "te_amplitude_m": ("te_amplitude", float),
    "camber": ("camber", float),
    "camber_position": ("camber_position", float),
    "kinematic_viscosity_m2_s": ("nu", float),
    "skin_friction": ("friction", str),
}
_SEPARATION_KEYS = ("onset_deg", "width_deg", "cn90", "cop90")
#: Family parameter -> (Ring field of the body it moves, factor): see SolverFamily.body_geometry.
_BODY_FIELDS = {
    "diameter": ("outer_diameter", 1.0),
    "chord": ("chord_mean", 1.0),
    "te_amplitude": ("trailing_edge_amplitude", 0.5),
}

#: Modelling assumptions of a study flown with ``--aero solver``, one line each (printed by the
#: study commands, ``notes`` in their JSON), before the line on the body (:func:`study_notes`).
SWEEP_NOTES = (
    "aerodynamics per geometry: ringwing.aero.solve_ring (thin, non-spinning ring, potential flow with a "
    "rigid axial wake, flat-plate laminar skin friction at 17.35 m/s, separated branch and COP above 10 deg "
    "from the X-Zylo v2 tables' assumptions; docs/solver.md)",
    "each geometry's table is flown on its own reference area d*l and chord l (COP in metres = fraction x l, "
    "wall-shear length l)",
    "the geometry not varied stays that of --ring (its outer diameter, mean chord, trailing-edge waves and "
    "their height; no camber)",
    "the uncertainty band uses the k-omega-SST CFD margins for cl, cd and cop (the solver has none)",
    "the validity checks (Reynolds number, COP on the body) use the nominal geometry's table",
)
#: The line on the body, by rule (:data:`ringwing.analysis.parameters.BODY_RULES`).
BODY_NOTES = {
    "scaled": (
        "body follows the geometry (--body scaled): same material and wall, so the mass scales with "
        "the shell volume (d - t) l at the ring's wall thickness t, the centre of mass stays at the "
        "same fraction of the mean chord, and spin inertia, wetted area, spin radius and length are "
        "the new ring's (a mass or com you vary, an uncertainty included, is the ring's at its own "
        "geometry and is scaled likewise; for absolute values use --body fixed); columns "
        "body_mass_kg, body_com_m"
    ),
    "fixed": (
        "body does NOT follow the geometry (--body fixed): mass, spin inertia, centre of mass, wetted area "
        "(spin decay), spin radius and length stay those of --ring"
    ),
}


def study_notes(body: str | None = None) -> tuple:
    """The modelling assumptions of a study flown with the ``"solver"`` model and the body rule ``body``."""
    return (*SWEEP_NOTES, BODY_NOTES["scaled" if body is None else body])


def ring_inputs(ring) -> dict:
    """The :func:`solve_ring` geometry of a :class:`~ringwing.Ring` (diameter = its outer diameter).

    A ring without trailing-edge waves is solved with a straight trailing edge at its mean chord,
    whatever its ``chord_min`` and ``chord_max`` say (a wave height needs waves).
    """
    waves = int(getattr(ring, "trailing_edge_waves", 0) or 0)
    return {
        "diameter": float(ring.outer_diameter),
        "chord": float(ring.chord_mean),
        "te_waves": waves,
        "te_amplitude": 2.0 * float(getattr(ring, "trailing_edge_amplitude", 0.0) or 0.0) if waves else 0.0,
        "camber": 0.0,
        "camber_position": 0.5,
    }


def _key(inputs: dict) -> tuple:
    return tuple(round(v, _KEY_DIGITS) if isinstance(v, float) else v for _, v in sorted(inputs.items()))


@functools.lru_cache(maxsize=CACHE_SIZE)
def _table(key: tuple):
    from .solver import solve_ring

    names = sorted(_SOLVE_NAMES)
    inputs = dict(zip(names, key, strict=True))
    return solve_ring(**inputs).table()


_SOLVE_NAMES = ("diameter", "chord", "te_waves", "te_amplitude", "camber", "camber_position")


def solved_table(**inputs):
    """The solver's table of one geometry (``solve_ring(**inputs).table()``), cached by geometry."""
    unknown = sorted(set(inputs) - set(_SOLVE_NAMES))
    if unknown:
        raise ValueError(f"inputs: unknown {', '.join(unknown)}; allowed: {', '.join(_SOLVE_NAMES)}")
    full = {"te_waves": 0, "te_amplitude": 0.0, "camber": 0.0, "camber_position": 0.5, **inputs}
    full = {k: (int(v) if k == "te_waves" else float(v)) for k, v in full.items()}
    return _table(_key(full))


class SolverFamily:
    """Solved tables of other geometries as the members of the ``"solver"`` model.

    Parameters
    ----------
    base : dict
        The nominal geometry (:func:`ring_inputs`); each member replaces the
        values of :data:`GEOMETRY_PARAMETERS` it is given.
    """

    def __init__(self, base: dict):
        self.base = {k: base[k] for k in _SOLVE_NAMES}

    @property
    def name(self) -> str:
        return "solver"

    @property
    def parameters(self) -> dict:
        out = {}
        for name, (low, high, unit, text) in GEOMETRY_PARAMETERS.items():
            out[name] = FamilyParameter(self.base[name], low, high, unit, text)
        return out

    def for_geometry(self, reference_area: float, reference_length: float) -> SolverFamily:
        """The same family: its members are absolute geometries, each on its own ``d l`` and chord."""
        return self

    def __repr__(self) -> str:
        return f"SolverFamily({self.base!r})"

    def member_inputs(self, values: dict, k: int) -> dict:
        """The :func:`solve_ring` geometry of member ``k`` of ``values``."""
        import numpy as np

        inputs = dict(self.base)
        for name, v in values.items():
            inputs[name] = float(np.atleast_1d(v)[k] if np.size(v) > 1 else np.atleast_1d(v)[0])
        return inputs

    def body_geometry(self, values: dict) -> dict:
        """The :class:`~ringwing.Ring` fields each flight's geometry gives its body (the family protocol).

        ``diameter`` is the outer diameter, ``chord`` the mean chord and
        ``te_amplitude`` (crest to trough) twice the ring's
        ``trailing_edge_amplitude``; the camber leaves the body as it is.
        """
        import numpy as np

        out = {}
        for name, (field, factor) in _BODY_FIELDS.items():
            if name in values:
                out[field] = factor * np.asarray(values[name], dtype=float)
        return out

    def work(self, values: dict, *, built_twice: bool = False) -> dict:
        """What building the members of ``values`` costs, before any solve: one solve per geometry.

        Parameters
        ----------
        values : dict
            Family parameter -> one value per member (the distinct members of a study).
        built_twice : bool
            The members are built twice (a checkpointed study: for its key, then in the tasks):
            geometries beyond the :data:`CACHE_SIZE` solved tables kept are solved twice.

        Returns
        -------
        dict
            ``solves`` (distinct geometries at the cache's rounding, times two where they are
            built twice beyond the cache), ``seconds`` (:func:`~ringwing.aero.solver.cost.estimate_solve`
            of each geometry's default mesh plus :data:`TABLE_SECONDS`), ``bytes`` (the largest
            solve: they run one after the other), ``mesh`` (the nominal geometry's panels).
        """
        import numpy as np

        from .solver import default_panels
        from .solver.cost import estimate_solve

        count = max((np.size(v) for v in values.values()), default=1)
        keys = {_key(self.member_inputs(values, k)) for k in range(count)}
        names = sorted(_SOLVE_NAMES)
        seconds, peak = 0.0, 0.0
        for key in keys:
            inputs = dict(zip(names, key, strict=True))
            waves = int(inputs["te_waves"])
            need = estimate_solve(default_panels(inputs["chord"] / inputs["diameter"], waves), waves)
            seconds += need["seconds"] + TABLE_SECONDS
            peak = max(peak, need["bytes"])
        repeats = 2 if built_twice and len(keys) > CACHE_SIZE else 1
        base = self.base
        return {
            "solves": repeats * len(keys),
            "seconds": repeats * seconds,
            "bytes": peak,
            "mesh": default_panels(base["chord"] / base["diameter"], int(base["te_waves"])),
        }

    def stacked_kernels(self, values: dict):
        """One member kernel per geometry: ``solved_table(...).kernel()`` of each, stacked."""
        import numpy as np

        from ..core.members import stack_kernels

        unknown = sorted(set(values) - set(GEOMETRY_PARAMETERS))
        if unknown:
            raise ValueError(
                f"values: unknown {', '.join(unknown)}; allowed: {', '.join(GEOMETRY_PARAMETERS)}"
            )
        count = max((np.size(v) for v in values.values()), default=1)
        return stack_kernels([solved_table(**self.member_inputs(values, k)).kernel() for k in range(count)])


@functools.lru_cache(maxsize=32)
def _ring_model(key: tuple):
    inputs = dict(zip(sorted(_SOLVE_NAMES), key, strict=True))
    table = solved_table(**inputs)
    model = table.for_geometry(table.reference_area, table.reference_length)  # a copy: the family is its own
    model.family = SolverFamily(inputs)
    return model


def solver_model(ring):
    """The ``"solver"`` model of ``ring``: its geometry solved, a :class:`SolverFamily` of other geometries.

    Raises
    ------
    ValueError
        Without a ring (a generic body has no geometry to solve).
    """
    if ring is None or not hasattr(ring, "outer_diameter"):
        raise ValueError("model 'solver' needs ring=... (a Ring: its geometry is solved)")
    return _ring_model(_key(ring_inputs(ring)))


def table_source(model) -> dict | None:
    """What a study file records of its aerodynamic model; None for the parabola.

    Returns
    -------
    dict
        ``name``; for a table ``digest`` (:meth:`AeroTable.data_digest`); for a
        table the solver made (its metadata's ``generator``) ``generator``,
        ``inputs`` (the :func:`solve_ring` arguments), ``table_options``
        (separation model and its options) so that :func:`regenerate_table`
        rebuilds it; for the ``"solver"`` model ``family_base`` (the nominal
        geometry the members' values in the result table replace).
    """
    if model is None:
        return None
    out = {"name": str(getattr(model, "name", model))}
    if hasattr(model, "data_digest"):
        out["digest"] = model.data_digest()
    metadata = getattr(model, "metadata", None) or {}
    if metadata.get("generator") == "ringwing.aero.solve_ring":
        inputs = {
            arg: kind(metadata[key]) for key, (arg, kind) in _METADATA_INPUTS.items() if key in metadata
        }
        inputs["chord"] = float(model.reference_length)
        inputs["speed"] = float(model.reference_velocity)
        if "panels" in metadata:
            inputs["panels"] = [int(p) for p in str(metadata["panels"]).split()]
        separation = metadata.get("separation_model", "yes") == "yes"
        options = {"separation_model": separation}
        if separation:
            options.update({k: float(metadata[f"separation_{k}"]) for k in _SEPARATION_KEYS
                            if f"separation_{k}" in metadata})  # fmt: skip
        out.update(generator="ringwing.aero.solve_ring", inputs=inputs, table_options=options)
    family = getattr(model, "family", None)
    if isinstance(family, SolverFamily):
        out["family_base"] = dict(family.base)
    return out


def regenerate_table(source: dict):
    """The solver table a study recorded (:func:`table_source`), rebuilt and checked against its digest.

    Raises
    ------
    ValueError
        The record has no solver inputs, or the rebuilt table's digest differs
        (another ringwing version's solver, or inputs rounded on the way).
    """
    from .solver import solve_ring

    if not isinstance(source, dict) or source.get("generator") != "ringwing.aero.solve_ring":
        raise ValueError(
            "aero_source: the study's table was not made by the solver; it cannot be regenerated"
        )
    inputs = dict(source["inputs"])
    if "panels" in inputs:
        inputs["panels"] = tuple(inputs["panels"])
    options = dict(source.get("table_options", {}))
    separation = options.pop("separation_model", True)
    table = solve_ring(**inputs).table(separation_model=separation, name=source.get("name"), **options)
    digest = source.get("digest")
    if digest is not None and table.data_digest() != digest:
        # a study that flew the table from its CSV file (10 digits) recorded that file's digest
        table = _as_written(table)
    if digest is not None and table.data_digest() != digest:
        raise ValueError(
            f"aero_source: the regenerated table's digest {table.data_digest()[:12]} differs from the "
            f"study's {digest[:12]}; this ringwing's solver gives other numbers for these inputs"
        )
    return table


def _as_written(table):
    """``table`` written to CSV and read back (the numbers at the file's 10 digits)."""
    import tempfile
    from pathlib import Path

    from .table import AeroTable

    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "table.csv"
        table.save(path)
        return AeroTable.load(path, extrapolate=table.extrapolate)


def clear_cache() -> None:
    """Forget the solved member tables and ring models."""
    _table.cache_clear()
    _ring_model.cache_clear()


__all__ = [
    "BODY_NOTES",
    "GEOMETRY_PARAMETERS",
    "SWEEP_NOTES",
    "SolverFamily",
    "clear_cache",
    "regenerate_table",
    "ring_inputs",
    "solved_table",
    "solver_model",
    "study_notes",
    "table_source",
]
