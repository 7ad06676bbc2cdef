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
    DISC_MASS_FIELD,
    GUST_ATTRIBUTES,
    GUST_FIELDS,
    INTEGRATION_FIELDS,
    LAUNCH_ATTRIBUTES,
    LAUNCH_FIELDS,
    MEAN_WIND_FIELDS,
    NUMBER_FIELDS,
    PLUS_MINUS,
    PROFILE_FIELDS,
    PROFILES_OF,
    RING_ATTRIBUTES,
    RING_FIELDS,
    UNCERTAIN_PARAMETERS,
    UNCERTAINTY_FIELDS,
    WIND_ATTRIBUTES,
    WIND_UNCERTAINTY_FIELDS,
    WOBBLE_FIELD,
    FieldError,
)

#: The aero choice that flies the uploaded table.
UPLOADED_TABLE = "uploaded table"
#: The compare choice for no second model.
NO_COMPARISON = "none"
ADAPTIVE = "rk45"
#: The flight model of ``simulate(..., dynamics=...)``: the paper's gyroscopic approximation, the default.
GYROSCOPIC = "gyroscopic"
#: Choice fields of the form (drop-downs), each with its default.
CHOICES = {
    "preset": "xzylo-painted",
    "spin_direction": "cw",
    "aero": "k-omega-sst",
    "wind_profile": "uniform",
    "method": ADAPTIVE,
    "dynamics": GYROSCOPIC,
}
#: The uncertainties of the ring, the air and the CFD that the paper gives, added when asked.
PAPER_TERMS = ("mass", "com", "thickness", "gravity", "shear", "cl", "cd", "cop")
#: The body choice of an uploaded shotshaper disc file (``--disc FILE``).
DISC_FILE = "disc file"
#: The discs the body choice offers beside the ring's presets, as the command line's ``--disc``
#: takes them: ``ultrastar`` (:meth:`ringwing.Disc.ultrastar`: FrisPy's Ultrastar with Hummel's
#: model) or a file (:meth:`ringwing.Disc.from_shotshaper`).
DISCS = ("ultrastar", DISC_FILE)
#: The controls that belong to a ring and change nothing for a disc (it has its own geometry and
#: its own model): the ring's fields, the aero model with its uploaded table, and the paper's
#: terms (the X-Zylo's ring and its CFD's).  The page greys them out; :func:`read_form` does not read them.
RING_ONLY = (*(f.name for f in RING_FIELDS), "aero", "table-upload", "table-clamp", "paper_terms")
#: The controls of a disc file only (``--disc-mass`` applies to a ``--disc FILE``; the ultrastar is 175 g).
DISC_FILE_ONLY = ("disc-upload", DISC_MASS_FIELD.name)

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
    "path": "preset",
    "aoa_rate_deg_s": WOBBLE_FIELD.name,
    "dynamics": "dynamics",
}
_UNCERTAINTY_OF = re.compile(r"^uncertainty of (\w+)")
_NAME = re.compile(r"^(\w+)(?:\[[^\]]*\])?:")


def field_of(message: str) -> str | None:
    """The field a library message is about (``"thickness: ..."`` -> ``"thickness"``), else None."""
    match = _UNCERTAINTY_OF.match(message)
    if match:
        fields = {parameter: name for name, parameter in UNCERTAIN_PARAMETERS.items()}
        return fields[match.group(1)] + PLUS_MINUS if match.group(1) in fields else None
    match = _NAME.match(message)
    return _LIBRARY_NAMES.get(match.group(1)) if match else None


def is_disc(form: dict) -> bool:
    """True when the body chosen in ``form`` is a disc (:data:`DISCS`), not a ring."""
    return form.get("preset") in DISCS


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


def wobble_applies(form: dict) -> bool:
    """True when the wobble field (:data:`~.fields.WOBBLE_FIELD`) is read for ``form``.

    With the full rigid body, always.  With the gyroscopic model a wobble cannot fly: the field
    is greyed out and not read while it reads 0, and read otherwise, so that the library's
    refusal of a wobble without the rigid body stands beside it (and it can be set back to 0).
    """
    rigid = (form.get("dynamics") or CHOICES["dynamics"]) != GYROSCOPIC
    return rigid or not _is_zero(WOBBLE_FIELD, form.get(WOBBLE_FIELD.name))


def _launch(form: dict, messages: dict) -> dict | None:
    from ..launch import Launch

    fields = (*LAUNCH_FIELDS, WOBBLE_FIELD) if wobble_applies(form) else LAUNCH_FIELDS
    values = _read_numbers(form, fields, messages)
    if len(values) < len(fields):
        return None
    launch = {LAUNCH_ATTRIBUTES[n][0]: v for n, v in values.items() if n in LAUNCH_ATTRIBUTES}
    if WOBBLE_FIELD.name in values:
        launch["aoa_rate_deg_s"] = values[WOBBLE_FIELD.name]
    launch["spin_direction"] = form.get("spin_direction") or CHOICES["spin_direction"]
    try:
        Launch(**launch)
    except ValueError as exc:
        messages[field_of(str(exc)) or "speed"] = str(exc)
        return None
    return launch


def _uncertainties(form: dict, aero: str | None, messages: dict) -> dict:
    from ..analysis.parameters import paper_uncertainties

    applying = wind_fields_applying(form)
    wind = [f for f in WIND_UNCERTAINTY_FIELDS if f.name in applying]
    values = _read_numbers(form, (*UNCERTAINTY_FIELDS, *wind), messages)
    deltas = {UNCERTAIN_PARAMETERS[name.removesuffix(PLUS_MINUS)]: v for name, v in values.items() if v > 0}
    if form.get("paper_terms") and not is_disc(form):
        paper = paper_uncertainties(aero if isinstance(aero, str) else "k-omega-sst")
        deltas.update({k: paper[k] for k in PAPER_TERMS if k in paper})
    return deltas


def _is_zero(field, text) -> bool:
    """True when ``text`` reads as 0 in ``field`` (text that does not read is not 0: it gets a message)."""
    try:
        return field.read(text) == 0
    except FieldError:
        return False


def wind_fields_applying(form: dict) -> set[str]:
    """The wind fields (and their uncertainties, and the profile) that change the flight of ``form``.

    As on the command line (``--wind-profile`` needs ``--wind``, ``--roughness`` needs
    ``--wind-profile log``, ``--gust-length`` needs ``--gusts``): the direction and the profile
    apply when the wind speed is not 0, the reference height to the log and power profiles,
    the roughness length to the log profile, the exponent to the power law, and the gusts'
    length scale and seed when their intensity is not 0.  The page greys the others out and
    :func:`read_form` does not read them.
    """
    speed, direction = MEAN_WIND_FIELDS
    intensity = GUST_FIELDS[0]
    applying = {speed.name, speed.name + PLUS_MINUS, intensity.name}
    if not _is_zero(speed, form.get(speed.name)):
        profile = form.get("wind_profile") or CHOICES["wind_profile"]
        applying |= {direction.name, direction.name + PLUS_MINUS, "wind_profile"}
        applying |= {name for name, profiles in PROFILES_OF.items() if profile in profiles}
    if not _is_zero(intensity, form.get(intensity.name)):
        applying |= {f.name for f in GUST_FIELDS}
    return applying


#: Attributes of a :class:`ringwing.Wind` or :class:`ringwing.Gusts` -> the field that holds them.
_WIND_FIELD_OF = {
    **{attribute: name for name, attribute in WIND_ATTRIBUTES.items()},
    "profile": "wind_profile",
    **{attribute: name for name, attribute in GUST_ATTRIBUTES.items()},
    "vertical_intensity": "gust_intensity",  # half the intensity
}


def wind_of(spec_wind: dict | None):
    """The :class:`ringwing.Wind` of a spec's ``wind`` entry (None: still air)."""
    from ..wind import STILL_AIR, Gusts, Wind

    if spec_wind is None:
        return STILL_AIR
    gusts = spec_wind.get("gusts")
    mean = {k: v for k, v in spec_wind.items() if k != "gusts"}
    return Wind(**mean, gusts=None if gusts is None else Gusts(**gusts))


def _wind(form: dict, messages: dict) -> dict | None:
    """The wind as plain values (the keywords of :class:`ringwing.Wind`), None for still air.

    Only the fields that apply are read (:func:`wind_fields_applying`); the Wind's own checks
    (a roughness length <= 0, a reference height not above it, an exponent outside 0 to 1)
    come back on the field that holds the value.
    """
    from ..errors import InputError

    applying = wind_fields_applying(form)
    fields = [f for f in (*MEAN_WIND_FIELDS, *PROFILE_FIELDS, *GUST_FIELDS) if f.name in applying]
    values = _read_numbers(form, fields, messages)
    if len(values) < len(fields):
        return None
    wind = {WIND_ATTRIBUTES[n]: v for n, v in values.items() if n in WIND_ATTRIBUTES}
    gusts = {GUST_ATTRIBUTES[n]: v for n, v in values.items() if n in GUST_ATTRIBUTES}
    if "wind_profile" in applying:
        wind["profile"] = form.get("wind_profile") or CHOICES["wind_profile"]
    wind["gusts"] = gusts if gusts["intensity"] > 0 else None
    if wind["speed"] == 0 and wind["gusts"] is None:
        return None  # still air: the flight of the paper's gym, as without a wind
    try:
        wind_of(wind)
    except InputError as exc:
        messages[_WIND_FIELD_OF.get(exc.field, MEAN_WIND_FIELDS[0].name)] = exc.words("")
        return None
    return wind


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


def _disc(form: dict, disc_file: dict | None, messages: dict) -> dict | None:
    """The disc as plain values: ``{"name": "ultrastar"}``, or an uploaded file with its mass.

    A missing or refused file gets its message on the body choice (``preset``), the mass on its field.
    """
    from ..errors import InputError
    from .models import disc_of

    name = form["preset"]
    if name != DISC_FILE:
        return {"name": name}
    values = _read_numbers(form, (DISC_MASS_FIELD,), messages)
    if not disc_file:
        messages["preset"] = "upload a shotshaper disc file first (.yaml, as shotshaper writes it)"
        return None
    if not values:
        return None
    disc = {"name": DISC_FILE, "text": disc_file["text"], "filename": disc_file["filename"]}
    disc["mass"] = values[DISC_MASS_FIELD.name]
    try:
        disc_of(disc)
    except InputError as exc:  # the file's (the upload's words) or the Disc's checks
        messages[DISC_MASS_FIELD.name if exc.field == "mass" else "preset"] = exc.words("")
        return None
    return disc


def _integration(form: dict, messages: dict) -> dict:
    from ..core import layout as lay
    from ..scenario import DYNAMICS

    dynamics = form.get("dynamics") or GYROSCOPIC
    if dynamics not in DYNAMICS:
        messages["dynamics"] = f"{dynamics!r} is not a flight model; choose one of {', '.join(DYNAMICS)}"
    method = form.get("method") or ADAPTIVE
    if method not in lay.METHODS:
        messages["method"] = f"{method!r} is not an integrator; choose one of {', '.join(lay.METHODS)}"
        return {}
    used = [f for f in INTEGRATION_FIELDS if f.name == ("rtol" if method == ADAPTIVE else "dt")]
    return {"method": method, **_read_numbers(form, used, messages), "dynamics": dynamics}


def read_form(
    form: dict, table: dict | None = None, disc_file: dict | None = None
) -> tuple[dict | None, dict]:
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
    disc_file : dict, optional
        The uploaded shotshaper disc file (``text``, ``filename``), for the body choice
        :data:`DISC_FILE`.

    Returns
    -------
    spec : dict or None
        ``ring`` (None for a disc), ``disc`` (only for a disc: ``{"name": "ultrastar"}``, or
        ``name`` :data:`DISC_FILE` with the file's ``text``, ``filename`` and ``mass`` in kg; it
        flies its own model, so ``aero`` is None and the paper's terms are left out), ``launch``,
        ``wind`` (the keywords of :class:`ringwing.Wind`, with ``gusts``
        those of :class:`ringwing.Gusts` or None; the whole entry None for still air),
        ``uncertainties``, ``aero``, ``method`` and ``dt`` or ``rtol``, and ``dynamics``
        (``simulate``'s: ``"gyroscopic"`` or ``"rigid"``; the launch's ``aoa_rate_deg_s`` is the
        wobble field's when it is read, :func:`wobble_applies`), as plain values; None when any
        field is wrong.
    messages : dict
        Field name -> what is wrong with it (empty when ``spec`` is given).
    """
    messages: dict[str, str] = {}
    disc = is_disc(form)
    # a disc reads none of the ring's controls (RING_ONLY): they change nothing for it
    body = _disc(form, disc_file, messages) if disc else _ring(form, messages)
    launch = _launch(form, messages)
    wind = _wind(form, messages)
    aero = None if disc else _aero(form, table, messages)
    uncertainties = _uncertainties(form, (aero or {}).get("name"), messages)
    integration = _integration(form, messages)
    if messages:
        return None, messages
    spec = {"ring": None if disc else body, "launch": launch, "wind": wind, "aero": aero}
    spec["uncertainties"] = uncertainties
    if disc:
        spec["disc"] = body
    return {**spec, **integration}, {}


__all__ = [
    "CHOICES",
    "DISCS",
    "DISC_FILE",
    "DISC_FILE_ONLY",
    "GYROSCOPIC",
    "NO_COMPARISON",
    "PAPER_TERMS",
    "RING_ONLY",
    "UPLOADED_TABLE",
    "default_form",
    "field_of",
    "is_disc",
    "read_form",
    "ring_texts",
    "wind_fields_applying",
    "wind_of",
    "wobble_applies",
]
