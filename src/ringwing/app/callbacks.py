"""The explorer's callbacks, each a small function of plain values (testable without a browser).

Each takes what the page holds (texts, choices, the stores' JSON) and
returns figures as dictionaries, texts and store values; :mod:`.wiring`
connects them to the page.  :data:`KEEP` means "leave this output as it is":
a bad input keeps the last good spec, and with it the last good plots.

The flow: :func:`apply_inputs` reads the form, flies it (the corridor
included) and stores the spec only when the flight could be flown; a
refusal becomes a message next to its field.  :func:`draw` then draws the
stored spec with the chosen axes, second model, parabola and observations,
and :func:`draw_flight` the 3-D view and the summary (apart, so that other
axes redraw only the main plot); their flights come from the memo of
:mod:`.compute`.  Downloads and the study read the same stored spec.
"""

from __future__ import annotations

import base64

from . import compute, views
from .fields import OBSERVATION_FIELDS, FieldError
from .inputs import (
    DISC_FILE,
    DISC_FILE_ONLY,
    NO_COMPARISON,
    RING_ONLY,
    is_disc,
    model_options,
    read_form,
    ring_texts,
    wind_fields_applying,
    wobble_applies,
)
from .observations import read_observations

#: Leave the output as it is (:mod:`.wiring` turns it into ``dash.no_update``).
KEEP = object()
#: Key of the messages that belong to no field (shown above the plot).
GENERAL = "general"


def _message_of(exc: FieldError) -> dict:
    return {exc.field or GENERAL: str(exc)}


def preset_fields(preset: str | None) -> dict:
    """The ring fields' texts for a chosen preset (``KEEP`` for a custom ring)."""
    from ..bodies import Ring

    if preset not in Ring.preset_names():
        return KEEP
    return ring_texts(preset)


#: The controls that apply to some bodies only: a ring's, then a disc file's.
BODY_DEPENDENT = (*RING_ONLY, *DISC_FILE_ONLY)


def body_controls(preset: str | None) -> tuple[bool, ...]:
    """Which of :data:`BODY_DEPENDENT` are disabled for the body chosen: a ring's controls for a
    disc (its own geometry and model: they would change nothing), a disc file's upload and mass
    for any other body (``--disc-mass`` applies to a ``--disc FILE``; the ultrastar is 175 g)."""
    disc = is_disc({"preset": preset})
    return (disc,) * len(RING_ONLY) + (preset != DISC_FILE,) * len(DISC_FILE_ONLY)


def compare_choices(preset: str | None, current: str | None) -> tuple[list[dict], str]:
    """The second models the body chosen offers, and the choice kept (``current`` if offered).

    A ring offers the ring's models (:func:`~.inputs.model_options`); a disc the disc's
    (:data:`~.models.DISC_COMPARISONS`).  A choice the new body does not offer becomes "no second model".
    """
    from .models import DISC_COMPARISONS

    if is_disc({"preset": preset}):
        models = [{"label": label, "value": value} for value, label in DISC_COMPARISONS.items()]
    else:
        models = model_options()
    options = [{"label": "no second model", "value": NO_COMPARISON}, *models]
    offered = {option["value"] for option in options}
    return options, current if current in offered else NO_COMPARISON


def wobble_field(dynamics: str | None, wobble: str | None) -> bool:
    """True when the wobble field is disabled: with the gyroscopic model while it reads 0
    (:func:`~.inputs.wobble_applies`)."""
    return not wobble_applies({"dynamics": dynamics, "aoa_rate": wobble})


def step_fields(method: str | None) -> tuple[bool, bool]:
    """Which step field is disabled: ``(dt disabled, rtol disabled)`` (rk45 takes rtol, the others dt)."""
    adaptive = (method or "rk45") == "rk45"
    return adaptive, not adaptive


#: The wind's controls that apply only with a wind speed, a profile or gusts (the rest always do).
WIND_DEPENDENT = (
    "wind_direction",
    "wind_direction_pm",
    "wind_profile",
    "wind_height",
    "roughness",
    "wind_exponent",
    "gust_length",
    "gust_seed",
)


def wind_fields(speed: str | None, profile: str | None, gusts: str | None) -> tuple[bool, ...]:
    """Which of :data:`WIND_DEPENDENT` are disabled, for the wind speed's and the gust intensity's
    texts and the profile (:func:`~.inputs.wind_fields_applying`: the fields that change nothing)."""
    applying = wind_fields_applying({"wind_speed": speed, "wind_profile": profile, "gust_intensity": gusts})
    return tuple(name not in applying for name in WIND_DEPENDENT)


#: Key of a stored spec that holds the form's texts as flown (the last good value of each field).
FLOWN_FORM = compute.PAGE_STATE[0]
#: How many times a refused field is replaced by its last good value before the form is refused.
_RETRIES = 3


def apply_inputs(
    form: dict, table: dict | None = None, last: dict | None = None, disc_file: dict | None = None
) -> tuple[object, dict]:
    """Read and fly the form; a bad value blocks only its own field.

    Parameters
    ----------
    form : dict
        Field name -> text, the choices and ``paper_terms`` (see :func:`~.inputs.read_form`).
    table : dict, optional
        The stored uploaded aero table.
    disc_file : dict, optional
        The stored uploaded shotshaper disc file.
    last : dict, optional
        The stored spec of the last flight that could be flown.  A field that is wrong (its
        text, or the library's refusal of its value) then flies with its last good value, so
        that every other change is still flown; its message stays beside it.

    Returns
    -------
    spec : dict or KEEP
        The spec to store (with the texts it flew under :data:`FLOWN_FORM`), or ``KEEP`` when a
        field is wrong and has no last good value, or the library refused the flight.
    messages : dict
        Field name (or :data:`GENERAL`) -> message; empty when every field is right.
    """
    good = (last or {}).get(FLOWN_FORM) or {}
    messages: dict = {}
    flown = dict(form)
    for _ in range(_RETRIES):
        spec, wrong = read_form(flown, table, disc_file)
        if spec is not None:
            try:
                compute.explore(spec)
            except FieldError as exc:
                wrong = _message_of(exc)
                spec = None
            except ValueError as exc:  # a study refused for its landings, with nothing to show
                return KEEP, {**messages, GENERAL: str(exc)}
        messages.update(wrong)
        if spec is not None:
            return {**spec, FLOWN_FORM: flown}, messages
        # the wrong fields fly with their last good values, if they have any that differs
        fallback = {name: good[name] for name in wrong if name in good and good[name] != flown.get(name)}
        if not fallback or len(fallback) < len(wrong):
            return KEEP, messages
        flown = {**flown, **fallback}
    return KEEP, messages


def _compare(spec: dict, name: str | None, notices: list, disc_file: dict | None = None):
    if not name or name == NO_COMPARISON:
        return None
    from .models import DISC_COMPARISONS

    label = DISC_COMPARISONS.get(name, name)
    try:
        flight, summary, more = compute.compare(spec, name, disc_file)
    except (FieldError, ValueError) as exc:
        notices.append(f"second model {label}: {exc}")
        return None
    notices.extend(f"second model {label}: {m}" for m in more)
    return flight, summary


def _view(spec, x, y, compare_name, parabola, observations, notices, disc_file=None):
    exploration = compute.explore(spec)
    notices.extend(exploration.notices)
    other = _compare(spec, compare_name, notices, disc_file)
    curve = exploration.flight.parabola() if parabola else None
    view = views.main_view(exploration, x, y, compare=other, parabola=curve, observations=observations)
    return exploration, other, view


def draw(spec, x, y, compare_name=None, parabola=True, observations=None, disc_file=None) -> dict:
    """The main plot of a stored spec: ``y`` against ``x``, and the notices.

    ``disc_file`` is the stored uploaded disc file, for a disc's second model of that file.

    Returns
    -------
    dict
        ``figure`` (the main plot) and ``notices`` (list of str); the figure
        is ``KEEP`` when there is nothing stored yet.
    """
    from .figures import figure

    if spec is None:
        return {"figure": KEEP, "notices": KEEP}
    notices: list[str] = []
    try:
        _, _, view = _view(spec, x, y, compare_name, parabola, observations, notices, disc_file)
    except (FieldError, ValueError) as exc:  # a spec stored by another version of the page, say
        return {"figure": KEEP, "notices": [str(exc)]}
    return {"figure": figure(view), "notices": list(dict.fromkeys(notices))}


def draw_flight(spec, compare_name=None, disc_file=None) -> dict:
    """What does not depend on the plot's axes: the 3-D view and the summary table.

    Apart from :func:`draw`, so that choosing other axes redraws only the main plot.

    Returns
    -------
    dict
        ``figure_3d`` and ``summary`` (header and rows of :func:`~.views.summary_rows`),
        each ``KEEP`` when there is nothing stored yet.
    """
    from .figures import figure_3d

    if spec is None:
        return {"figure_3d": KEEP, "summary": KEEP}
    try:
        exploration = compute.explore(spec)
    except (FieldError, ValueError):  # draw() says why
        return {"figure_3d": KEEP, "summary": KEEP}
    other = _compare(spec, compare_name, [], disc_file)
    return {
        "figure_3d": figure_3d(views.trajectory_3d(exploration, other)),
        "summary": views.summary_rows(exploration, other, compute.prediction(spec)),
    }


def upload_table(filename: str | None, contents: str | None, clamp: bool = False) -> tuple[object, str]:
    """Check an uploaded aero table: ``(table store, message)``; a bad one keeps the stored (``KEEP``)."""
    from .models import read_table
    from .uploads import decode, text_of

    try:
        text = text_of("aero", filename, decode("aero", filename, contents, (".csv",)))
        table = read_table(text, filename, clamp)
    except FieldError as exc:
        return KEEP, str(exc)
    covers = f"{table.aoa_deg[0]:g} to {table.aoa_deg[-1]:g} deg"
    return {"text": text, "filename": filename, "clamp": bool(clamp)}, f"{table.name}: {covers}"


def upload_disc(filename: str | None, contents: str | None) -> tuple[object, str]:
    """Check an uploaded shotshaper disc file: ``(disc file store, message)``; a bad one keeps the
    stored (``KEEP``).  Read at the command line's default mass (the mass field's is read with the form)."""
    from ..errors import InputError
    from .fields import DISC_MASS_FIELD
    from .models import disc_of
    from .uploads import decode, text_of

    try:
        text = text_of("disc", filename, decode("disc", filename, contents, (".yaml", ".yml")))
        disc = disc_of(
            {"name": DISC_FILE, "text": text, "filename": filename, "mass": DISC_MASS_FIELD.default}
        )
    except FieldError as exc:
        return KEEP, str(exc)
    except InputError as exc:
        return KEEP, exc.words("")
    return {"text": text, "filename": filename}, f"{disc.aero.name}: diameter {disc.diameter * 1e3:g} mm"


def upload_observations(filename, contents, camera, offset_text, length_unit) -> tuple[object, dict]:
    """Read uploaded observations: ``(store, messages by field)``; bad input keeps the stored ones."""
    (offset_field,) = OBSERVATION_FIELDS
    try:
        offset = offset_field.read(offset_text)
        observed = read_observations(filename, contents, camera, offset, length_unit)
    except FieldError as exc:
        return KEEP, _message_of(exc)
    count = sum(len(t["t_s"]) for t in observed["tracks"])
    names = ", ".join(t["name"] for t in observed["tracks"])
    return observed, {"observations": f"{filename}: {count} points ({names}), plane {observed['plane']}"}


def upload_video(filename, contents) -> tuple[object, str, list]:
    """Track an uploaded video: ``(PNG data URL of frames drawn, message, rows)``; bad input keeps the
    frames shown and says why."""
    from .video import tracked_video

    try:
        tracked = tracked_video(filename, contents)
    except FieldError as exc:
        return KEEP, str(exc), KEEP
    return tracked["image"], tracked["summary"], tracked["rows"]


def download_csv(spec) -> object:
    """The nominal flight with its corridor as CSV, for ``dcc.Download`` (``KEEP`` before any flight)."""
    if spec is None:
        return KEEP
    text = views.csv_text(compute.explore(spec))
    return {"content": text, "filename": "ringwing-flight.csv", "type": "text/csv", "base64": False}


def download_png(spec, x, y, compare_name=None, parabola=True, observations=None, disc_file=None) -> object:
    """The main plot as a PNG (matplotlib, see :mod:`.png`), for ``dcc.Download``."""
    from .png import png_bytes

    if spec is None:
        return KEEP
    _, _, view = _view(spec, x, y, compare_name, parabola, observations, [], disc_file)
    content = base64.b64encode(png_bytes(view)).decode("ascii")
    return {"content": content, "filename": f"ringwing-{y}-{x}.png", "type": "image/png", "base64": True}


def run_study(spec) -> tuple[object, str]:
    """The launch-angle study of the stored spec: ``(figure, text of the optimum)``."""
    from .figures import figure

    if spec is None:
        return KEEP, "nothing to study yet"
    try:
        result = compute.study(spec)
    except (FieldError, ValueError) as exc:
        return KEEP, str(exc)
    best = result.optimum
    if best is None:
        text = "no optimum: " + "; ".join(result.notices)
    else:
        low, high = best.interval
        text = (
            f"best launch angle {best.best:.2f} deg ({best.best_lo:.2f} to {best.best_hi:.2f}) for "
            f"{best.value:.2f} m; within {best.fraction:.0%} of it from {low:.1f} to {high:.1f} deg"
            + (" (at the edge of 0-45 deg: the optimum may lie outside)" if best.at_bound else "")
        )
    return figure(views.study_view(result)), text


__all__ = [
    "BODY_DEPENDENT",
    "GENERAL",
    "KEEP",
    "apply_inputs",
    "body_controls",
    "compare_choices",
    "download_csv",
    "download_png",
    "draw",
    "draw_flight",
    "preset_fields",
    "run_study",
    "step_fields",
    "upload_disc",
    "upload_observations",
    "upload_table",
    "wind_fields",
    "wobble_field",
]
