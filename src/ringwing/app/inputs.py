"""The form as typed -> a plain flight spec, or a message next to each field that is wrong.

A spec is plain JSON (numbers, strings, lists), kept in the page's
``dcc.Store`` as the last good inputs: a bad field never replaces it, so the
plots keep showing the last flight that could be flown.  The library checks
what it owns (a ring whose wall is thicker than its radius, a launch at
90 deg): its messages start with the name of the value, which
:func:`field_of` maps back to the field that holds it.
"""

from __future__ import annotations

import math
import re

from .fields import (
    INTEGRATION_FIELDS,
    LAUNCH_ATTRIBUTES,
    LAUNCH_FIELDS,
    NUMBER_FIELDS,
    PLUS_MINUS,
    RING_ATTRIBUTES,
    RING_FIELDS,
    UNCERTAINTY_FIELDS,
    FieldError,
)

#: The aero choice that flies the uploaded table.
UPLOADED_TABLE = "uploaded table"
#: The compare choice for no second model.
NO_COMPARISON = "none"
ADAPTIVE = "rk45"
#: Choice fields of the form (drop-downs), each with its default.
CHOICES = {
    "preset": "xzylo-painted",
    "spin_direction": "cw",
    "aero": "k-omega-sst",
    "method": ADAPTIVE,
}
#: The uncertainties of the ring, the air and the CFD that the paper gives, added when asked.
PAPER_TERMS = ("mass", "com", "thickness", "gravity", "shear", "cl", "cd", "cop")

#: Library names of values -> the field that holds them (messages start with the name).
_LIBRARY_NAMES = {
    **{attribute: name for name, (attribute, _) in RING_ATTRIBUTES.items()},
    "com_from_nose": "com",
    **{attribute: name for name, (attribute, _) in LAUNCH_ATTRIBUTES.items()},
    "spin_direction": "spin_direction",
    "method": "method",
    "dt": "dt",
    "rtol": "rtol",
    "aoa": "aoa",
    "table": "aero",
    "aero": "aero",
}
_UNCERTAINTY_OF = re.compile(r"^uncertainty of (\w+)")
_NAME = re.compile(r"^(\w+)(?:\[[^\]]*\])?:")


def field_of(message: str) -> str | None:
    """The field a library message is about (``"thickness: ..."`` -> ``"thickness"``), else None."""
    match = _UNCERTAINTY_OF.match(message)
    if match:
        launch = {parameter: name for name, (_, parameter) in LAUNCH_ATTRIBUTES.items()}
        return launch[match.group(1)] + PLUS_MINUS if match.group(1) in launch else None
    match = _NAME.match(message)
    return _LIBRARY_NAMES.get(match.group(1)) if match else None


def default_form() -> dict:
    """The form as the page first shows it: every number field's default text and every choice."""
    form = {name: f.default_text for name, f in NUMBER_FIELDS.items()}
    form.update(CHOICES)
    form["paper_terms"] = True
    return form


def ring_texts(preset: str) -> dict:
    """The ring fields' texts for a preset (``"xzylo"``, ``"xzylo-painted"``)."""
    from ..bodies import Ring
    from .fields import format_number

    ring = Ring.preset(preset)
    return {
        name: format_number(getattr(ring, attribute) / factor)
        for name, (attribute, factor) in RING_ATTRIBUTES.items()
    }


def _read_numbers(form: dict, fields, messages: dict) -> dict:
    values = {}
    for field in fields:
        try:
            values[field.name] = field.read(form.get(field.name))
        except FieldError as exc:
            messages[field.name] = str(exc)
    return values


def _ring(form: dict, messages: dict) -> dict | None:
    """The ring as plain values in SI units, with ``name`` the preset it equals or ``"custom"``."""
    from ..bodies import Ring

    values = _read_numbers(form, RING_FIELDS, messages)
    if len(values) < len(RING_FIELDS):
        return None
    ring = {RING_ATTRIBUTES[n][0]: v * RING_ATTRIBUTES[n][1] for n, v in values.items()}
    ring["trailing_edge_waves"] = int(values["waves"])
    preset = form.get("preset")
    if preset in Ring.preset_names():
        known = Ring.preset(preset)
        if all(math.isclose(getattr(known, k), v, rel_tol=1e-9) for k, v in ring.items()):
            return {"name": preset}
    try:
        Ring(**ring, name="custom")
    except ValueError as exc:
        messages[field_of(str(exc)) or "diameter"] = str(exc)
        return None
    return {"name": "custom", **ring}


def _launch(form: dict, messages: dict) -> dict | None:
    from ..launch import Launch

    values = _read_numbers(form, LAUNCH_FIELDS, messages)
    if len(values) < len(LAUNCH_FIELDS):
        return None
    launch = {LAUNCH_ATTRIBUTES[n][0]: v for n, v in values.items()}
    launch["spin_direction"] = form.get("spin_direction") or CHOICES["spin_direction"]
    try:
        Launch(**launch)
    except ValueError as exc:
        messages[field_of(str(exc)) or "speed"] = str(exc)
        return None
    return launch


def _uncertainties(form: dict, aero: str | None, messages: dict) -> dict:
    from ..analysis.parameters import paper_uncertainties

    values = _read_numbers(form, UNCERTAINTY_FIELDS, messages)
    deltas = {LAUNCH_ATTRIBUTES[name.removesuffix(PLUS_MINUS)][1]: v for name, v in values.items() if v > 0}
    if form.get("paper_terms"):
        paper = paper_uncertainties(aero if isinstance(aero, str) else "k-omega-sst")
        deltas.update({k: paper[k] for k in PAPER_TERMS if k in paper})
    return deltas


def model_names() -> tuple[str, ...]:
    """The models the page offers: the library's, and the solver's table of the ring on the page."""
    from ..aero import available_models
    from ..aero.registry import SOLVED

    return (*available_models(), *SOLVED)


def model_options() -> list[dict]:
    """Drop-down options of :func:`model_names` (the solver's labelled with what it is)."""
    from ..aero.registry import SOLVED

    labels = {name: f"{name} (vortex lattice of this ring, docs/solver.md)" for name in SOLVED}
    return [{"label": labels.get(name, name), "value": name} for name in model_names()]


def _aero(form: dict, table: dict | None, messages: dict) -> dict | None:
    name = form.get("aero") or CHOICES["aero"]
    if name == UPLOADED_TABLE:
        if not table:
            messages["aero"] = "upload a table first (CSV, the format of docs/aero.md)"
            return None
        return {"table": table["text"], "filename": table["filename"], "clamp": bool(table.get("clamp"))}
    if name not in model_names():
        messages["aero"] = f"{name!r} is not a model; choose one of {', '.join(model_names())}"
        return None
    return {"name": name}


def _integration(form: dict, messages: dict) -> dict:
    from ..core import layout as lay

    method = form.get("method") or ADAPTIVE
    if method not in lay.METHODS:
        messages["method"] = f"{method!r} is not an integrator; choose one of {', '.join(lay.METHODS)}"
        return {}
    used = [f for f in INTEGRATION_FIELDS if f.name == ("rtol" if method == ADAPTIVE else "dt")]
    return {"method": method, **_read_numbers(form, used, messages)}


def read_form(form: dict, table: dict | None = None) -> tuple[dict | None, dict]:
    """Read the explorer's form.

    Parameters
    ----------
    form : dict
        Field name -> text as typed (:data:`~.fields.NUMBER_FIELDS`), the
        choices of :data:`CHOICES`, and ``paper_terms`` (add the paper's ring,
        air and CFD uncertainties).
    table : dict, optional
        The uploaded aero table (``text``, ``filename``, ``clamp``), for the
        aero choice :data:`UPLOADED_TABLE`.

    Returns
    -------
    spec : dict or None
        ``ring``, ``launch``, ``uncertainties``, ``aero``, ``method`` and
        ``dt`` or ``rtol``, as plain values; None when any field is wrong.
    messages : dict
        Field name -> what is wrong with it (empty when ``spec`` is given).
    """
    messages: dict[str, str] = {}
    ring = _ring(form, messages)
    launch = _launch(form, messages)
    aero = _aero(form, table, messages)
    uncertainties = _uncertainties(form, (aero or {}).get("name"), messages)
    integration = _integration(form, messages)
    if messages:
        return None, messages
    return {"ring": ring, "launch": launch, "aero": aero, "uncertainties": uncertainties, **integration}, {}


__all__ = [
    "CHOICES",
    "NO_COMPARISON",
    "PAPER_TERMS",
    "UPLOADED_TABLE",
    "default_form",
    "field_of",
    "read_form",
    "ring_texts",
]
