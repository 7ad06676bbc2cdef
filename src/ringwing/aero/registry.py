"""Look up aerodynamic models by name: the shipped tables, calibrated ones and the analytic theories."""

from __future__ import annotations

import os
from functools import cache
from pathlib import Path

from .base import AeroModel

DATA_DIR = Path(__file__).with_name("data")
#: Shipped reconstructed X-Zylo tables by versioned name: version 2
#: (:mod:`ringwing.aero.reconstruction`, the default), version 3
#: (:mod:`ringwing.aero.reconstruction_v3`: v2 with a separated branch smooth
#: at 90 deg, not yet the default) and version 1
#: (:mod:`ringwing.aero.reconstruction_v1`, kept so that old studies rerun).
TABLES = {
    "k-omega-sst@2": "xzylo_k_omega_sst_v2.csv",
    "transition-sst@2": "xzylo_transition_sst_v2.csv",
    "k-omega-sst@3": "xzylo_k_omega_sst_v3.csv",
    "transition-sst@3": "xzylo_transition_sst_v3.csv",
    "k-omega-sst@1": "xzylo_k_omega_sst_v1.csv",
    "transition-sst@1": "xzylo_transition_sst_v1.csv",
}
#: Current version of each shipped table: the unversioned name means this one.
CURRENT = {"k-omega-sst": "k-omega-sst@2", "transition-sst": "transition-sst@2"}
#: Versioned tables that are the nominal member of a family of tables
#: (:class:`ringwing.aero.family.TableFamily`).
FAMILIES = {
    "k-omega-sst@2": ("k-omega-sst", 2),
    "transition-sst@2": ("transition-sst", 2),
    "k-omega-sst@3": ("k-omega-sst", 3),
    "transition-sst@3": ("transition-sst", 3),
}
#: Analytic models; they need the ring's geometry.
THEORIES = ("ribner-pivko", "weissinger", "tarr")
#: Shipped tables calibrated against measured flights, by name -> their data file in
#: ``ringwing/data`` (the scale factors with the fit's provenance; :mod:`ringwing.experiment.calibration`).
CALIBRATED = {"k-omega-sst@2-calibrated": "calibrated_k_omega_sst_v2.json"}
#: Models made for the ring's geometry by the vortex-lattice solver
#: (:func:`ringwing.aero.geometry_family.solver_model`); they need the ring.
SOLVED = ("solver",)
DEFAULT_MODEL = "k-omega-sst"


def available_models() -> tuple[str, ...]:
    """Names accepted by :func:`get_model` (the default first)."""
    return (*CURRENT, *TABLES, *CALIBRATED, *THEORIES)


def versioned_name(name: str) -> str:
    """The versioned table name for ``name`` (``"k-omega-sst"`` -> ``"k-omega-sst@2"``); others unchanged."""
    key = name.strip().lower()
    return CURRENT.get(key, key)


@cache
def _load_table(path: str, extrapolate: str):
    from .table import AeroTable

    return AeroTable.load(path, extrapolate=extrapolate)


def load_table(path, *, extrapolate: str = "error"):
    """Load (and cache by resolved path) a CSV table.

    The cache assumes the file does not change while the program runs.
    """
    return _load_table(str(Path(os.fspath(path)).resolve()), extrapolate)


def get_model(name=DEFAULT_MODEL, ring=None) -> AeroModel:
    """Return an aerodynamic model.

    Parameters
    ----------
    name : str, os.PathLike or AeroModel, optional
        ``"k-omega-sst"`` (default) or ``"transition-sst"`` (the shipped
        tables, current version; ``"k-omega-sst@1"`` and so on name a
        version), ``"ribner-pivko"``, ``"weissinger"`` or ``"tarr"``
        (analytic, need ``ring``), a path to a CSV table, or an :class:`AeroModel`
        (returned as is).
    ring : object, optional
        Anything with ``outer_diameter`` and ``chord_mean`` in metres; needed
        for the analytic models.

    Raises
    ------
    ValueError
        For an unknown name (listing the allowed ones) or a missing ring.

    Examples
    --------
    >>> import math
    >>> from ringwing import aero
    >>> table = aero.get_model("k-omega-sst")
    >>> table.name, round(float(table.cl(math.radians(5.0))), 4)  # CL at 5 deg AoA
    ('k-omega-sst@2', 0.3702)
    """
    if isinstance(name, AeroModel):
        return name
    if isinstance(name, os.PathLike) or (isinstance(name, str) and name.lower().endswith(".csv")):
        return load_table(name)
    if not isinstance(name, str):
        raise ValueError(
            f"name: {name!r} is not allowed; a model name, a CSV path or an AeroModel is required"
        )
    key = versioned_name(name)
    if key in TABLES:
        table = load_table(DATA_DIR / TABLES[key])
        if key in FAMILIES and table.family is None:
            from .family import TableFamily

            model, version = FAMILIES[key]
            table.family = TableFamily(model, table.reference_area, table.reference_length, version)
        return table
    if key in CALIBRATED:
        return calibrated_model(key)
    if key in SOLVED:
        from .geometry_family import solver_model

        return solver_model(ring)
    if key in THEORIES:
        if ring is None:
            raise ValueError(
                f"model {key!r} needs ring=... (an object with outer_diameter and chord_mean in m)"
            )
        from . import analytic

        cls = {
            "ribner-pivko": analytic.RibnerPivko,
            "weissinger": analytic.Weissinger,
            "tarr": analytic.Tarr,
        }[key]
        return cls.from_ring(ring)
    raise ValueError(
        f"name: {name!r} is not a known aerodynamic model; allowed: {', '.join(available_models())}, "
        f"and {', '.join(SOLVED)} (the ring's geometry solved by the vortex lattice)"
    )


class ScaledFamily:
    """A family of tables whose members' lift and drag are multiplied by fixed factors.

    The family of a calibrated model: the members of ``family`` with the calibration's ``cl`` and
    ``cd`` scales applied to their coefficients, so that a study over the family
    (``--uncertainty table=1``) varies the calibrated model, not the table it came from.
    """

    def __init__(self, family, scales: dict):
        self.family = family
        self.scales = dict(scales)

    def __getattr__(self, name):  # parameters, name, version, nominal, ...: the family's own
        return getattr(self.family, name)

    def __repr__(self) -> str:
        return f"ScaledFamily({self.family!r}, {self.scales!r})"

    def for_geometry(self, reference_area: float, reference_length: float):
        """The same on another reference area and length."""
        return ScaledFamily(self.family.for_geometry(reference_area, reference_length), self.scales)

    def stacked_kernels(self, values: dict):
        """The family's members (see :meth:`TableFamily.stacked_kernels`) with the scales applied."""
        from ringwing.core.aerokernel import CD_VISCOUS

        stacked = self.family.stacked_kernels(values)
        scalars = stacked.scalars.copy()
        # a member's laminar drag part (reynolds_share) is drag too: the cd scale multiplies it
        scalars[:, CD_VISCOUS] *= self.scales.get("cd", 1.0)
        return stacked._replace(
            cl_coef=stacked.cl_coef * self.scales.get("cl", 1.0),
            cd_coef=stacked.cd_coef * self.scales.get("cd", 1.0),
            scalars=scalars,
        )


def calibration_record(name: str) -> dict:
    """The data file of a calibrated model (:data:`CALIBRATED`): scales, provenance, validation."""
    import json
    from importlib import resources

    if name not in CALIBRATED:
        raise ValueError(f"name: {name!r} is not a calibrated model; allowed: {', '.join(CALIBRATED)}")
    text = (resources.files("ringwing") / "data" / CALIBRATED[name]).read_text(encoding="utf-8")
    return json.loads(text)


@cache
def calibrated_model(name: str):
    """A calibrated model: its base table with the lift and drag coefficients scaled.

    The coefficients themselves are scaled (a table of ``cl * s_cl`` and ``cd * s_cd``, the same
    spline up to round-off), so that ``simulate(aero=name)`` flies the calibration without
    ``scales=`` and a study's own scale factors still multiply on top.
    """
    from .table import AeroTable

    record = calibration_record(name)
    base = get_model(record["base_model"])
    if base.data_digest() != record["base_table_digest"]:
        raise ValueError(
            f"{CALIBRATED[name]}: calibrated on {record['base_model']} with digest "
            f"{record['base_table_digest'][:12]}..., but that table now has {base.data_digest()[:12]}...; "
            "rerun the calibration (python -m ringwing.experiment.calibration)"
        )
    scales = record["scales"]
    unknown = set(scales) - {"cl", "cd"}
    if unknown:
        raise ValueError(f"{CALIBRATED[name]}: scales {sorted(unknown)} are not applied; only cl and cd")
    fitted = ", ".join(f"{k} x {v:.4f}" for k, v in scales.items())
    where = record["fitted_on"]
    provenance = (
        f"{record['base_model']} with {fitted}, fitted on {', '.join(where['launches'])} ({where['source']}) "
        f"on {record['date']} by ringwing {record['ringwing_version']} ({CALIBRATED[name]})"
    )
    table = AeroTable(
        base.aoa,
        base.cl_values * scales.get("cl", 1.0),
        base.cd_values * scales.get("cd", 1.0),
        base.cop_fraction_values,
        name=name,
        reference_area=base.reference_area,
        reference_length=base.reference_length,
        reynolds_number=base.reynolds_number,
        reference_velocity=base.reference_velocity,
        turbulence_model=base.turbulence_model,
        provenance=f"{provenance}\n{base.provenance}",
        spin_poly=base.spin_poly,
        metadata={**base.metadata, "calibration": CALIBRATED[name]},
    )
    if base.family is not None:
        table.family = ScaledFamily(base.family, scales)
    return table
