"""The explorer's page: inputs on the left, outputs on the right, all in one place.

Every component id is a plain string: a number field's id is its name in
:data:`~.fields.NUMBER_FIELDS` and its message sits in ``<name>-msg``.  The
state the callbacks share lives in ``dcc.Store`` components (the last good
spec, the uploaded table, the observations), never in the server's globals.
"""

from __future__ import annotations

from . import views
from ._dash import dcc, html
from .fields import (
    DISC_MASS_FIELD,
    GUST_FIELDS,
    INTEGRATION_FIELDS,
    LAUNCH_FIELDS,
    MEAN_WIND_FIELDS,
    OBSERVATION_FIELDS,
    PLUS_MINUS,
    PROFILE_FIELDS,
    PROFILES_OF,
    RING_FIELDS,
    UNCERTAINTY_FIELDS,
    WIND_FIELDS,
    WIND_UNCERTAINTY_FIELDS,
    WOBBLE_FIELD,
)
from .figures import CONFIG, empty
from .inputs import (
    CHOICES,
    DISC_FILE,
    DISCS,
    NO_COMPARISON,
    PAPER_TERMS,
    UPLOADED_TABLE,
    default_form,
    model_options,
    wind_fields_applying,
)
from .models import CLAMP_LABEL
from .observations import CAMERAS, LENGTH_UNITS

#: Fields with a message beside them: the number fields of the form and the choices that can be wrong.
MESSAGE_FIELDS = (
    *(f.name for f in (*RING_FIELDS, *LAUNCH_FIELDS, *UNCERTAINTY_FIELDS, *INTEGRATION_FIELDS)),
    *(f.name for f in (*WIND_FIELDS, *WIND_UNCERTAINTY_FIELDS)),
    DISC_MASS_FIELD.name,
    WOBBLE_FIELD.name,
    "preset",
    "aero",
    "method",
    "dynamics",
    "spin_direction",
    "wind_profile",
)


def message(name: str) -> html.Div:
    """The message slot of a field."""
    return html.Div(id=f"{name}-msg", className="field-msg")


def number(field, **extra) -> dcc.Input:
    """A number field as text (see :mod:`.fields`): sent on Enter or when it loses focus."""
    return dcc.Input(
        id=field.name,
        type="text",
        value=field.default_text,
        debounce=True,
        inputMode="decimal",
        className="number",
        **extra,
    )


def _unit(field) -> html.Span:
    return html.Span(field.unit, className="unit")


def _row(field, applies: str = "", disabled: bool = False) -> html.Div:
    """A number field's row; ``applies`` says when it applies (``"log profile"``), if not always."""
    label = f"{field.label} ({applies})" if applies else field.label
    return html.Div(
        [
            html.Label(label, htmlFor=field.name),
            number(field, disabled=disabled),
            _unit(field),
            message(field.name),
        ],
        className="row",
    )


def _launch_row(field, uncertainty, disabled: bool = False) -> html.Div:
    return html.Div(
        [
            html.Label(field.label, htmlFor=field.name),
            number(field, disabled=disabled),
            html.Span("\u00b1", className="pm"),
            number(uncertainty, placeholder="sigma", disabled=disabled),
            _unit(field),
            message(field.name),
            message(uncertainty.name),
        ],
        className="row launch",
    )


def _dropdown(id_, options, value, **extra) -> dcc.Dropdown:
    return dcc.Dropdown(id=id_, options=options, value=value, clearable=False, searchable=False, **extra)


def _options(names) -> list[dict]:
    return [{"label": name, "value": name} for name in names]


def _choice(name: str, label: str, options, value, *, row: str = "row", **extra) -> html.Div:
    """A labelled drop-down, with a message slot in the form's rows."""
    parts = [html.Label(label, htmlFor=name), _dropdown(name, options, value, **extra)]
    return html.Div([*parts, message(name)] if row == "row" else parts, className=row)


def check_options(label: str, disabled: bool = False) -> list[dict]:
    """The one option of a check box (:func:`_check`), greyed out when ``disabled``."""
    return [{"label": f" {label}", "value": "on", "disabled": disabled}]


def _check(id_: str, label: str, on: bool) -> dcc.Checklist:
    """A single check box (its value ``["on"]`` or ``[]``)."""
    return dcc.Checklist(id=id_, options=check_options(label), value=["on"] if on else [], className="check")


#: The paper's terms, as the check box says them.
PAPER_TERMS_LABEL = f"add the paper's ring, air and CFD uncertainties ({', '.join(PAPER_TERMS)})"
#: The check boxes a disc greys out (:data:`~.inputs.RING_ONLY`) -> their labels.
CHECK_BOXES = {"paper_terms": PAPER_TERMS_LABEL, "table-clamp": CLAMP_LABEL}
#: What each disc is, in the body choice (the command line's ``--disc`` names).
DISC_LABELS = {
    "ultrastar": "disc: ultrastar (FrisPy's Ultrastar, 175 g, Hummel's model)",
    DISC_FILE: "disc: a shotshaper disc file (upload below)",
}


def _upload(id_: str, what: str, **extra) -> dcc.Upload:
    return dcc.Upload(
        id=id_, children=html.Div(["drop or ", html.A("choose"), f" {what}"]), className="upload", **extra
    )


def _ring_section():
    from ..bodies import Ring

    presets = [
        *_options(Ring.preset_names()),
        {"label": "custom ring (edit the fields)", "value": "custom"},
        *[{"label": DISC_LABELS[name], "value": name} for name in DISCS],
    ]
    return html.Fieldset(
        [
            html.Legend("Body"),
            _choice("preset", "body", presets, CHOICES["preset"]),
            *[_row(f) for f in RING_FIELDS],
            _upload("disc-upload", "a shotshaper disc file (.yaml)", accept=".yaml,.yml", disabled=True),
            html.Div(id="disc-upload-msg", className="field-msg"),
            _row(DISC_MASS_FIELD, "a disc file", disabled=True),
            html.P(
                "A ring preset fills in the ring's fields; edit them for a custom ring. A disc flies "
                "with its own geometry and its own model (docs/discs.md), as ringwing simulate --disc "
                "flies it: the ring's fields, the aerodynamic model, the table and the paper's ring "
                "and CFD uncertainties are greyed out and not read, and the second model offers the "
                "disc's models (Hummel's, Hummel's with its rate terms, the uploaded file's). A "
                "shotshaper disc file gives no mass: the mass field applies to it (--disc-mass; the "
                "ultrastar is 175 g).",
                className="hint",
            ),
        ]
    )


def _launch_section():
    uncertainties = {f.name.removesuffix(PLUS_MINUS): f for f in UNCERTAINTY_FIELDS}
    directions = [
        {"label": "clockwise seen from behind (cw)", "value": "cw"},
        {"label": "counter-clockwise (ccw)", "value": "ccw"},
    ]
    return html.Fieldset(
        [
            html.Legend("Launch (value \u00b1 one sigma)"),
            *[_launch_row(f, uncertainties[f.name]) for f in LAUNCH_FIELDS],
            _row(WOBBLE_FIELD, "rigid body", disabled=True),
            _choice("spin_direction", "spin direction", directions, CHOICES["spin_direction"]),
            _check("paper_terms", PAPER_TERMS_LABEL, True),
        ]
    )


#: The wind's profiles, as the drop-down offers them (the hint below says what each takes).
WIND_PROFILE_OPTIONS = [
    {"label": "uniform", "value": "uniform"},
    {"label": "log (boundary layer)", "value": "log"},
    {"label": "power law", "value": "power"},
]


def _wind_section():
    speed, direction = MEAN_WIND_FIELDS
    speed_pm, direction_pm = WIND_UNCERTAINTY_FIELDS
    # greyed out from the start as the page's callback greys them out (no flash of enabled fields)
    applying = wind_fields_applying(default_form())
    return html.Fieldset(
        [
            html.Legend("Wind (default: still air, the paper's gym)"),
            _launch_row(speed, speed_pm),
            _launch_row(direction, direction_pm, disabled=direction.name not in applying),
            _choice(
                "wind_profile",
                "profile",
                WIND_PROFILE_OPTIONS,
                CHOICES["wind_profile"],
                disabled="wind_profile" not in applying,
            ),
            *[
                _row(f, " or ".join(PROFILES_OF[f.name]) + " profile", f.name not in applying)
                for f in PROFILE_FIELDS
            ],
            _row(GUST_FIELDS[0]),
            *[_row(f, "with gusts", f.name not in applying) for f in GUST_FIELDS[1:]],
            html.P(
                "The direction is where the wind blows towards, counter-clockwise from the x axis "
                "seen from above: 180 is a headwind of a launch with heading 0, -90 blows to its "
                "right. The speed is at the reference height; uniform: everywhere, log: a boundary "
                "layer over ground of the roughness length, power: a power law of the exponent "
                "(both weaker near the ground). The launch values are against the ground. The gust "
                "intensity is each horizontal component's standard deviation (the vertical one is "
                "half). Greyed-out fields change nothing and are not read: the direction and the "
                "profile need a wind speed, the reference height the log or power profile, the "
                "roughness length the log one, the exponent the power law, and the gust length "
                "scale and seed a gust intensity.",
                className="hint",
            ),
        ]
    )


def _aero_section():
    models = [*model_options(), {"label": "uploaded table (below)", "value": UPLOADED_TABLE}]
    return html.Fieldset(
        [
            html.Legend("Aerodynamics"),
            _choice("aero", "model", models, CHOICES["aero"]),
            _upload("table-upload", "a table (CSV)", accept=".csv"),
            _check("table-clamp", CLAMP_LABEL, False),
            html.Div(id="table-msg", className="field-msg"),
        ]
    )


#: The flight models (``simulate``'s ``dynamics``), as the drop-down offers them.
DYNAMICS_OPTIONS = [
    {"label": "gyroscopic (the paper's)", "value": "gyroscopic"},
    {"label": "rigid (full rigid body)", "value": "rigid"},
]


def _integration_section():
    from ..core import layout as lay

    methods = [{"label": "rk45 (adaptive)" if m == "rk45" else m, "value": m} for m in lay.METHODS]
    return html.Fieldset(
        [
            html.Legend("Integration"),
            _choice("dynamics", "dynamics", DYNAMICS_OPTIONS, CHOICES["dynamics"]),
            _choice("method", "integrator", methods, CHOICES["method"]),
            *[_row(f) for f in INTEGRATION_FIELDS],
            html.P(
                "dynamics: gyroscopic, the paper's model (the angular momentum kept on the axis), or "
                "rigid, the full rigid body (a quaternion and Euler's equations; docs/physics.md, "
                "'The full rigid body'), "
                "which nutates and flies a hand throw's wobble at release (the launch's wobble "
                "field, deg/s, greyed out with the gyroscopic model).",
                className="hint",
            ),
        ]
    )


def _inputs():
    return html.Div(
        [_ring_section(), _launch_section(), _wind_section(), _aero_section(), _integration_section()],
        className="inputs",
    )


def _plot_controls():
    axes = views.axis_options()
    others = [{"label": "no second model", "value": NO_COMPARISON}, *model_options()]
    x, y = views.DEFAULT_AXES
    return html.Div(
        [
            _choice("y-axis", "y axis", axes, y, row="control"),
            _choice("x-axis", "x axis", axes, x, row="control"),
            _choice("compare", "second model", others, NO_COMPARISON, row="control"),
            _check("parabola", "parabola", True),
        ],
        className="controls",
    )


def _observations():
    (offset,) = OBSERVATION_FIELDS
    return html.Fieldset(
        [
            html.Legend("Observations (Tracker .trk, .trz or a CSV track)"),
            _upload("obs-upload", "a tracked flight"),
            html.Div(
                [
                    _choice("camera", "camera", _options(CAMERAS), CAMERAS[0], row="control"),
                    html.Label(offset.label, htmlFor=offset.name),
                    number(offset),
                    _unit(offset),
                    _choice(
                        "length_unit", "length unit", _options(LENGTH_UNITS), LENGTH_UNITS[0], row="control"
                    ),
                ],
                className="controls",
            ),
            html.Div(id="observations-msg", className="field-msg"),
        ]
    )


def _flight_tab():
    return dcc.Tab(
        label="Flight",
        value="flight",
        children=[
            dcc.Graph(id="main-graph", figure=empty("computing..."), config=CONFIG, className="graph"),
            html.Div(
                [
                    html.Button("trajectory CSV", id="download-csv", className="button"),
                    html.Button("figure PNG", id="download-png", className="button"),
                    dcc.Download(id="csv-file"),
                    dcc.Download(id="png-file"),
                ],
                className="downloads",
            ),
            html.Table(id="summary", className="summary"),
            html.P(
                "corridor: the paper's spread of this model under the launch and CFD uncertainties. "
                "predictive: where a measured flight of these launch values should land, fitted on the "
                "paper's 8 measured flights (k-omega-sst@2 with the table family, the fit's covariance and "
                "the model discrepancy they show; painted X-Zylo from the launcher in still air only; "
                "docs/experiment.md).",
                className="hint",
            ),
            _observations(),
        ],
    )


def _study_tab():
    return dcc.Tab(
        label="Launch-angle study",
        value="study",
        children=[
            html.P(
                "Distance against launch angle, 0 to 45 deg, each with its corridor, beside the "
                "parabola, and the best angle with its uncertainty (the optimum's shifts under each "
                "uncertainty, root-sum-square), for the body, launch, model and uncertainties on the left."
            ),
            html.Button("run the study", id="study-run", className="button"),
            dcc.Loading(
                [
                    dcc.Graph(
                        id="study-graph", figure=empty("run the study"), config=CONFIG, className="graph"
                    ),
                    html.Div(id="study-text", className="result"),
                ],
            ),
        ],
    )


def _video_tab():
    return dcc.Tab(
        label="Video",
        value="video",
        children=[
            html.P(
                "A video of a throw, tracked as ringwing track-video tracks it: on the frames shown, "
                "the search window (grey), the candidates rejected (orange), the one taken (green), "
                "the track and each frame's status (found, bridged, missing)."
            ),
            _upload("video-upload", "a video (MP4, MOV, AVI, MKV)"),
            html.Div(id="video-msg", className="field-msg"),
            dcc.Loading(
                [
                    html.Img(id="video-frames", className="video-frames", alt="frames of the tracked video"),
                    html.Table(id="video-table", className="summary"),
                ]
            ),
        ],
    )


def build() -> html.Div:
    """The page."""
    return html.Div(
        [
            html.Header(
                [
                    html.H1("ringwing explorer"),
                    html.Span("flight of a spinning ring wing, on this machine", className="tagline"),
                ]
            ),
            html.Main(
                [
                    _inputs(),
                    html.Div(
                        [
                            _plot_controls(),
                            html.Div(id="form-msg", className="field-msg general"),
                            html.Div(id="notices", className="notices"),
                            dcc.Tabs(
                                id="tabs",
                                value="flight",
                                className="tabs",
                                children=[
                                    _flight_tab(),
                                    dcc.Tab(
                                        label="3-D view",
                                        value="3d",
                                        children=[
                                            dcc.Graph(
                                                id="graph-3d",
                                                figure=empty("computing..."),
                                                config=CONFIG,
                                                className="graph",
                                            )
                                        ],
                                    ),
                                    _study_tab(),
                                    _video_tab(),
                                ],
                            ),
                        ],
                        className="outputs",
                    ),
                ]
            ),
            dcc.Store(id="spec"),
            dcc.Store(id="table"),
            dcc.Store(id="disc-file"),
            dcc.Store(id="observed"),
        ],
        className="page",
    )


__all__ = ["CHECK_BOXES", "MESSAGE_FIELDS", "build", "check_options", "message", "number"]
