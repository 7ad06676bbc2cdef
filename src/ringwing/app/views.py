"""What each plot shows, as plain series: one description for the plotly figure and the PNG.

A :class:`View` is the axes and their labels and a list of :class:`Series`
(lists of numbers and a role: nominal, band, bound, compare, parabola,
observed).  :mod:`.figures` turns it into a plotly figure and :mod:`.png`
into a matplotlib one, so the downloaded PNG shows what the page shows.

Over time (x = ``t_s``) the corridor is a band between the lower and upper
bound; for a projection of the trajectory (x against z, say) its bounds are
two thin curves, as in ``ringwing.plotting.plot_corridor``: the corners of
the bounding box at equal times are not a function of the abscissa.
"""

from __future__ import annotations

import dataclasses
import math
import re

from ..results import COLUMNS

#: Positions in metres: a plot of two of them is a view of the trajectory.
POSITIONS = ("x_m", "y_m", "z_m")
#: Default axes of the main plot: the side view (fig:allResultPlots a).
DEFAULT_AXES = ("x_m", "z_m")


@dataclasses.dataclass
class Series:
    """One curve, band or set of points.

    Attributes
    ----------
    name : str
        Legend entry.
    role : str
        ``"nominal"``, ``"band"`` (between ``y_lo`` and ``y_hi``), ``"bound"``
        (a corridor bound as a thin curve), ``"compare"``, ``"parabola"``,
        ``"observed"`` (points, with ``x_err``/``y_err``) or ``"marker"``.
    x, y : list of float
    y_lo, y_hi, x_err, y_err : list of float, optional
    """

    name: str
    role: str
    x: list
    y: list
    y_lo: list | None = None
    y_hi: list | None = None
    x_err: list | None = None
    y_err: list | None = None


@dataclasses.dataclass
class View:
    """A 2-D plot: its axes, labels, title and series."""

    x: str
    y: str
    x_label: str
    y_label: str
    title: str
    series: list


#: A reference to the paper's labels in a description, ``(eq:angleOfAttack, fig:allResultPlots o)``:
#: for the reader of the source, not of a plot.
_PAPER_LABEL = re.compile(r"\s*\([^()]*\b(?:fig|eq|tab):[^()]*\)")


def description(column: str) -> str:
    """A column's description without references to the paper's labels."""
    return _PAPER_LABEL.sub("", COLUMNS[column][0])


def label(column: str) -> str:
    """An axis label with its unit (``"COM height [m]"``), from :data:`ringwing.results.COLUMNS`."""
    unit = COLUMNS[column][1]
    return f"{description(column)} [{unit}]" if unit != "-" else description(column)


def axis_options() -> list[dict]:
    """The drop-down choices of the axes: every computed variable, time first."""
    return [{"label": label(c), "value": c} for c in COLUMNS]


def _values(table, column) -> list:
    return table[column].to_numpy().tolist()


def _model(summary) -> str:
    return summary["aero"]


def main_view(exploration, x: str, y: str, *, compare=None, parabola=None, observations=None) -> View:
    """The main plot: ``y`` against ``x`` for the nominal flight and its corridor.

    Parameters
    ----------
    exploration : Exploration
        From :func:`~.compute.explore`.
    x, y : str
        Columns of :data:`ringwing.results.COLUMNS`.
    compare : (Flight, dict), optional
        A second model's flight and summary.
    parabola : pandas.DataFrame, optional
        ``Flight.parabola()``: drawn where both axes are among its columns (the kinematics).
    observations : dict, optional
        From :func:`~.observations.read_observations`: drawn with error bars
        where both axes are among its columns.
    """
    for column in (x, y):
        if column not in COLUMNS:
            raise ValueError(f"axis: {column!r} is not a computed variable")
    series = []
    band = exploration.corridor
    model = _model(exploration.summary)
    if band is not None:
        nominal = band.nominal
        if x == "t_s":
            series.append(
                Series(
                    "corridor",
                    "band",
                    _values(nominal, x),
                    [],
                    _values(band.lower, y),
                    _values(band.upper, y),
                )
            )
        else:
            series.append(Series("upper bound", "bound", _values(band.upper, x), _values(band.upper, y)))
            series.append(Series("lower bound", "bound", _values(band.lower, x), _values(band.lower, y)))
    else:
        nominal = exploration.flight.data
    series.append(Series(f"{model} (nominal)", "nominal", _values(nominal, x), _values(nominal, y)))
    if compare is not None:
        flight, summary = compare
        table = flight.resample(0.01) if flight.landed else flight.data
        series.append(Series(_model(summary), "compare", _values(table, x), _values(table, y)))
    if parabola is not None and x in parabola.columns and y in parabola.columns:
        series.append(
            Series("parabola (no aerodynamics)", "parabola", _values(parabola, x), _values(parabola, y))
        )
    for track in (observations or {}).get("tracks", []):
        if x in track and y in track:
            series.append(
                Series(
                    f"observed: {track['name']}",
                    "observed",
                    track[x],
                    track[y],
                    x_err=track.get(f"sigma_{x}"),
                    y_err=track.get(f"sigma_{y}"),
                )
            )
    title = f"{description(y)} against {description(x)}"
    if x in POSITIONS and y in POSITIONS:
        title += " (axes not to scale)"
    return View(x, y, label(x), label(y), title, series)


def trajectory_3d(exploration, compare=None) -> list[dict]:
    """The 3-D trajectories (``{"name", "role", "x", "y", "z"}``): nominal, corridor bounds, second model."""
    band = exploration.corridor
    nominal = band.nominal if band is not None else exploration.flight.data
    lines = [
        {
            "name": f"{_model(exploration.summary)} (nominal)",
            "role": "nominal",
            **{k: _values(nominal, f"{k}_m") for k in "xyz"},
        }
    ]
    if band is not None:
        for name, table in (("upper bound", band.upper), ("lower bound", band.lower)):
            lines.append({"name": name, "role": "bound", **{k: _values(table, f"{k}_m") for k in "xyz"}})
    if compare is not None:
        flight, summary = compare
        lines.append(
            {"name": _model(summary), "role": "compare", **{k: _values(flight.data, f"{k}_m") for k in "xyz"}}
        )
    return lines


def study_view(study) -> View:
    """Distance against launch angle: corridor, parabola, optimum (fig:LaunchAngle_ParameterAnalysis)."""
    table = study.table
    angle = _values(table, "angle_deg")
    series = [
        Series(
            "corridor", "band", angle, [], _values(table, "distance_lo_m"), _values(table, "distance_hi_m")
        ),
        Series("distance (nominal)", "nominal", angle, _values(table, "distance_m")),
        Series("parabola (no aerodynamics)", "parabola", angle, _values(table, "parabola_distance_m")),
    ]
    best = study.optimum
    title = "distance against launch angle"
    if best is not None:
        series.append(
            Series(
                f"optimum {best.best:.1f} deg",
                "marker",
                [best.best],
                [best.value],
                x_err=[max(best.best - best.best_lo, best.best_hi - best.best)],
            )
        )
    return View("angle_deg", "distance_m", "launch angle [deg]", "distance [m]", title, series)


def _number(value, digits: int = 2) -> str:
    if value is None or (isinstance(value, float) and math.isnan(value)):
        return "-"
    return f"{value:.{digits}f}"


#: Summary quantities of the table: key, label, unit, digits.  Keys the summary lacks are skipped.
SUMMARY_ROWS = (
    ("distance_m", "distance", "m", 2),
    ("time_aloft_s", "time aloft", "s", 2),
    ("max_height_m", "largest height", "m", 2),
    ("drift_m", "drift at landing (+ left)", "m", 2),
    ("max_drift_left_m", "largest drift to the left", "m", 2),
    ("max_drift_right_m", "largest drift to the right", "m", 2),
    ("max_abs_drift_m", "largest drift", "m", 2),
    ("max_drift_m", "largest drift (signed)", "m", 2),
    ("landing_spin_hz", "spin at landing", "Hz", 1),
)


#: Summary rows that get the predictive intervals beside the corridor: key -> index in Prediction.
PREDICTIVE_ROWS = {"distance_m": 0, "time_aloft_s": 1}


def summary_rows(exploration, compare=None, prediction=None) -> tuple[list[str], list[list[str]]]:
    """The summary table: header and rows of text (quantity, nominal, corridor, second model).

    Distance, time aloft, heights and drifts with their corridor where the
    corridor gives one, the torque flips (time, place, angle of attack) and
    the flight phases.  With a ``prediction`` (:class:`ringwing.experiment.Prediction`), the
    distance and time aloft rows are followed by its 68 % and 95 % intervals in the corridor's
    column, labelled as predictive: the corridor is the paper's spread of the model under its
    uncertainties, the predictive interval adds the table family and the discrepancy the measured
    flights show (docs/experiment.md).
    """
    summary = exploration.summary
    band = exploration.corridor.summary if exploration.corridor is not None else {}
    other = compare[1] if compare is not None else None
    header = ["quantity", _model(summary), "corridor"] + ([_model(other)] if other else [])
    rows = []
    for key, name, unit, digits in SUMMARY_ROWS:
        if key not in summary:
            continue
        corridor = (
            f"{_number(band[key][1], digits)} to {_number(band[key][2], digits)}" if key in band else ""
        )
        row = [f"{name} [{unit}]", _number(summary[key], digits), corridor]
        rows.append(row + ([_number(other.get(key), digits)] if other else []))
        if prediction is not None and key in PREDICTIVE_ROWS:
            rows += _predictive_rows(prediction, PREDICTIVE_ROWS[key], digits, bool(other))
    rows.append(
        ["torque flips", str(len(summary["torque_flips"])), ""]
        + ([str(len(other["torque_flips"]))] if other else [])
    )
    for i, flip in enumerate(summary["torque_flips"], start=1):
        where = f"t = {flip['t_s']:.2f} s, x = {flip['x_m']:.2f} m, AoA {flip['aoa_deg']:.2f} deg"
        rows.append([f"  flip {i}", where, ""] + ([""] if other else []))
    rows += [row + ([phase] if other else []) for row, phase in _phase_rows(summary, other)]
    rows.append(["termination", summary["termination"], ""] + ([other["termination"]] if other else []))
    return header, rows


def _predictive_rows(prediction, i: int, digits: int, other: bool) -> list[list[str]]:
    mean, sigma = prediction.mean[i], prediction.sigma[i]
    rows = []
    for level in ("68", "95"):
        low, high = prediction.interval(level)[:, i]
        centre = f"{_number(mean, digits)} +- {_number(sigma, digits)}" if level == "68" else ""
        label = f"  predictive {level} % ({len(prediction.train)} measured flights)"
        rows.append(
            [label, centre, f"{_number(low, digits)} to {_number(high, digits)}"] + ([""] if other else [])
        )
    return rows


def _phase_text(phases, key, digits=2, unit="s") -> str:
    value = phases.get(key)
    return "-" if value is None else f"{value:.{digits}f} {unit}"


def _phase_rows(summary, other):
    def texts(s):
        p = s["phases"]
        first = p.get("first_phase") or "-"
        return [
            f"{first} until {_phase_text(p, 'first_drop_end_s')}" if p.get("first_phase") else "none",
            _phase_text(p, "equilibrium_aoa_deg", 2, "deg"),
            _phase_text(p, "second_drop_start_s"),
        ]

    mine = texts(summary)
    theirs = texts(other) if other else [""] * 3
    names = ("first phase", "equilibrium AoA", "second drop from")
    return [([name, value, ""], their) for name, value, their in zip(names, mine, theirs, strict=True)]


def csv_text(exploration) -> str:
    """The nominal flight on the corridor's grid (0.01 s) with each quantity's bounds, as CSV.

    Columns: ``t_s``, then every quantity of :data:`ringwing.results.COLUMNS`
    followed by ``<quantity>_lo`` and ``<quantity>_hi`` (the corridor) when
    there is a corridor; without one, the flight at its integrator's steps.
    """
    band = exploration.corridor
    if band is None:
        table = exploration.flight.data
    else:
        table = band.nominal.copy()
        for column in [c for c in band.nominal.columns if c != "t_s"]:
            at = table.columns.get_loc(column) + 1
            table.insert(at, f"{column}_hi", band.upper[column].to_numpy())
            table.insert(at, f"{column}_lo", band.lower[column].to_numpy())
    return table.to_csv(index=False, float_format="%.9g")


__all__ = [
    "DEFAULT_AXES",
    "Series",
    "View",
    "axis_options",
    "csv_text",
    "description",
    "label",
    "main_view",
    "study_view",
    "summary_rows",
    "trajectory_3d",
]
