"""The callbacks of :mod:`.callbacks` wired to the page of :mod:`.layout`.

Each wrapper here only moves values between components and the plain
function (a list of field values into a form dict, rows into an HTML table,
:data:`~.callbacks.KEEP` into ``dash.no_update``); what happens is in the
plain functions.
"""

from __future__ import annotations

from . import callbacks as cb
from ._dash import Input, Output, State, html, no_update
from .fields import (
    DISC_MASS_FIELD,
    INTEGRATION_FIELDS,
    LAUNCH_FIELDS,
    RING_FIELDS,
    UNCERTAINTY_FIELDS,
    WIND_FIELDS,
    WIND_UNCERTAINTY_FIELDS,
    WOBBLE_FIELD,
)
from .inputs import CHOICES
from .layout import CHECK_BOXES, MESSAGE_FIELDS, check_options

#: Number fields of the form, in the order the flight callback receives them.
FORM_FIELDS = tuple(
    f.name
    for f in (
        *RING_FIELDS,
        *LAUNCH_FIELDS,
        WOBBLE_FIELD,
        *UNCERTAINTY_FIELDS,
        *WIND_FIELDS,
        *WIND_UNCERTAINTY_FIELDS,
        DISC_MASS_FIELD,
        *INTEGRATION_FIELDS,
    )
)
#: Choices of the form, likewise.
FORM_CHOICES = tuple(CHOICES)


def _out(value):
    return no_update if value is cb.KEEP else value


def _checked(value) -> bool:
    return bool(value)  # a Checklist's value: ["on"] or []


def summary_table(summary) -> list:
    """The summary rows as the children of an HTML table."""
    header, rows = summary
    head = html.Thead(html.Tr([html.Th(h) for h in header]))
    body = html.Tbody([html.Tr([html.Td(cell) for cell in row]) for row in rows])
    return [head, body]


def _notes(notices) -> list:
    return [html.Div(text, className="notice") for text in notices]


def register(app) -> None:
    """Register every callback of the explorer on ``app``."""

    @app.callback(
        [Output(f.name, "value") for f in RING_FIELDS], Input("preset", "value"), prevent_initial_call=True
    )
    def _preset(preset):
        texts = cb.preset_fields(preset)
        return [no_update] * len(RING_FIELDS) if texts is cb.KEEP else [texts[f.name] for f in RING_FIELDS]

    @app.callback(
        [Output(name, "options" if name in CHECK_BOXES else "disabled") for name in cb.BODY_DEPENDENT],
        Input("preset", "value"),
    )
    def _body_controls(preset):
        # a check box has no disabled property of its own: its one option is disabled
        return [
            check_options(CHECK_BOXES[name], off) if name in CHECK_BOXES else off
            for name, off in zip(cb.BODY_DEPENDENT, cb.body_controls(preset), strict=True)
        ]

    @app.callback(
        Output("compare", "options"),
        Output("compare", "value"),
        Input("preset", "value"),
        State("compare", "value"),
    )
    def _compare_choices(preset, current):
        options, value = cb.compare_choices(preset, current)
        return options, no_update if value == current else value

    @app.callback(
        Output(WOBBLE_FIELD.name, "disabled"), Input("dynamics", "value"), Input(WOBBLE_FIELD.name, "value")
    )
    def _wobble(dynamics, wobble):
        return cb.wobble_field(dynamics, wobble)

    @app.callback(Output("dt", "disabled"), Output("rtol", "disabled"), Input("method", "value"))
    def _steps(method):
        return cb.step_fields(method)

    @app.callback(
        [Output(name, "disabled") for name in cb.WIND_DEPENDENT],
        Input("wind_speed", "value"),
        Input("wind_profile", "value"),
        Input("gust_intensity", "value"),
    )
    def _wind(speed, profile, gusts):
        return list(cb.wind_fields(speed, profile, gusts))

    @app.callback(
        Output("spec", "data"),
        [Output(f"{name}-msg", "children") for name in MESSAGE_FIELDS],
        Output("form-msg", "children"),
        [Input(name, "value") for name in FORM_FIELDS],
        [Input(name, "value") for name in FORM_CHOICES],
        Input("paper_terms", "value"),
        Input("table", "data"),
        Input("disc-file", "data"),
        State("spec", "data"),
    )
    def _inputs(*values):
        numbers, rest = values[: len(FORM_FIELDS)], values[len(FORM_FIELDS) :]
        choices, (paper_terms, table, disc_file, last) = rest[: len(FORM_CHOICES)], rest[len(FORM_CHOICES) :]
        form = {
            **dict(zip(FORM_FIELDS, numbers, strict=True)),
            **dict(zip(FORM_CHOICES, choices, strict=True)),
        }
        form["paper_terms"] = _checked(paper_terms)
        spec, messages = cb.apply_inputs(form, table, last, disc_file)
        general = messages.get(cb.GENERAL, "")
        return (_out(spec), *[messages.get(name, "") for name in MESSAGE_FIELDS], general)

    @app.callback(
        Output("main-graph", "figure"),
        Output("notices", "children"),
        Input("spec", "data"),
        Input("x-axis", "value"),
        Input("y-axis", "value"),
        Input("compare", "value"),
        Input("parabola", "value"),
        Input("observed", "data"),
        Input("disc-file", "data"),
    )
    def _draw(spec, x, y, compare, parabola, observed, disc_file):
        shown = cb.draw(spec, x, y, compare, _checked(parabola), observed, disc_file)
        notices = shown["notices"]
        return _out(shown["figure"]), no_update if notices is cb.KEEP else _notes(notices)

    @app.callback(
        Output("graph-3d", "figure"),
        Output("summary", "children"),
        Input("spec", "data"),
        Input("compare", "value"),
        Input("disc-file", "data"),
    )
    def _flight(spec, compare, disc_file):
        shown = cb.draw_flight(spec, compare, disc_file)
        summary = shown["summary"]
        return _out(shown["figure_3d"]), no_update if summary is cb.KEEP else summary_table(summary)

    @app.callback(
        Output("table", "data"),
        Output("table-msg", "children"),
        Input("table-upload", "contents"),
        Input("table-clamp", "value"),
        State("table-upload", "filename"),
        prevent_initial_call=True,
    )
    def _table(contents, clamp, filename):
        if contents is None:
            return no_update, ""
        table, text = cb.upload_table(filename, contents, _checked(clamp))
        return _out(table), text

    @app.callback(
        Output("disc-file", "data"),
        Output("disc-upload-msg", "children"),
        Input("disc-upload", "contents"),
        State("disc-upload", "filename"),
        prevent_initial_call=True,
    )
    def _disc_file(contents, filename):
        if contents is None:
            return no_update, ""
        disc_file, text = cb.upload_disc(filename, contents)
        return _out(disc_file), text

    @app.callback(
        Output("observed", "data"),
        Output("observations-msg", "children"),
        Input("obs-upload", "contents"),
        Input("camera", "value"),
        Input("obs_offset", "value"),
        Input("length_unit", "value"),
        State("obs-upload", "filename"),
        prevent_initial_call=True,
    )
    def _observations(contents, camera, offset, unit, filename):
        if contents is None:
            return no_update, ""
        observed, messages = cb.upload_observations(filename, contents, camera, offset, unit)
        return _out(observed), "; ".join(messages.values())

    @app.callback(
        Output("video-frames", "src"),
        Output("video-msg", "children"),
        Output("video-table", "children"),
        Input("video-upload", "contents"),
        State("video-upload", "filename"),
        prevent_initial_call=True,
    )
    def _video(contents, filename):
        image, message, rows = cb.upload_video(filename, contents)
        header = ["frame", "t (s)", "status", "x (px)", "y (px)"]
        cells = [] if rows is cb.KEEP else [["" if v is None else v for v in row] for row in rows]
        table = no_update if rows is cb.KEEP else summary_table((header, cells))
        return _out(image), message, table

    @app.callback(
        Output("csv-file", "data"),
        Input("download-csv", "n_clicks"),
        State("spec", "data"),
        prevent_initial_call=True,
    )
    def _csv(_, spec):
        return _out(cb.download_csv(spec))

    @app.callback(
        Output("png-file", "data"),
        Input("download-png", "n_clicks"),
        State("spec", "data"),
        State("x-axis", "value"),
        State("y-axis", "value"),
        State("compare", "value"),
        State("parabola", "value"),
        State("observed", "data"),
        State("disc-file", "data"),
        prevent_initial_call=True,
    )
    def _png(_, spec, x, y, compare, parabola, observed, disc_file):
        return _out(cb.download_png(spec, x, y, compare, _checked(parabola), observed, disc_file))

    @app.callback(
        Output("study-graph", "figure"),
        Output("study-text", "children"),
        Input("study-run", "n_clicks"),
        State("spec", "data"),
        prevent_initial_call=True,
    )
    def _study(_, spec):
        figure, text = cb.run_study(spec)
        return _out(figure), text


__all__ = ["FORM_CHOICES", "FORM_FIELDS", "register", "summary_table"]
