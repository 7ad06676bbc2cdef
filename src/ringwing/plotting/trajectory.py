"""The flight in space (fig:TrajGUI) and its sideways drift with the torque flips (fig:AoAComparison_xy).

:func:`plot_trajectory_3d` draws each prediction's path with the bounds of
its corridor and the observed path, in a box whose sideways and vertical
axes are stretched by stated round factors (a 40 m flight that drifts 2 m
and climbs 3 m is a line at equal scales).  :func:`plot_drift` draws the
sideways drift against the distance downrange with the torque flips: where
the centre of pressure passes the centre of mass and the swerve turns, with
the flip's uncertainty over the corridor's runs (fig:ComparisonColorDrift
compares a painted and an unaltered ring this way).
"""

from __future__ import annotations

import numpy as np

from ..experiment.observed import check_observed
from ._series import series
from .labels import TIMES, column_label, nice_factor, set_scale
from .panels import MARKERS, corridor_label, draw_observed, draw_series

#: Height over length of the 3-D box for the sideways and the vertical axis (before rounding the factors).
BOX_SHAPE = (0.5, 0.4)
#: Legend entries of the torque-flip markers.
FLIP_LABEL = "torque flip (COP passes COM)"
FLIP_RANGE_LABEL = "torque flip, range over the corridor's runs"


def plot_trajectory_3d(results, path=None, *, observed=None, elev: float = 22.0, azim: float = -118.0):
    """The 3-D trajectory of each prediction with its corridor, and the observed path (fig:TrajGUI).

    The corridor's bounds (the corners of its bounding box at equal times)
    are thin dashed curves beside the nominal path; observed paths are
    drawn without error bars, as in the paper, for they would hide the
    curves.  The y and z axes are stretched by round factors that the figure
    states in its lower left corner; x is to scale.

    Parameters
    ----------
    results : Flight, CorridorResult, list or dict label -> either
    path : str or Path, optional
        Where to save the figure (format from the suffix).
    observed : Observed or list of Observed, optional
        Those with x, y and z are drawn.
    elev, azim : float
        Viewing angles, degrees (matplotlib's; the default looks from the
        thrower's right, a little behind the launch point).

    Returns
    -------
    matplotlib.figure.Figure
    """
    from .figures import pyplot, save_figure

    items = series(results)
    observations = [o for o in check_observed(observed) if o.has("x_m", "y_m", "z_m")]
    plt = pyplot()
    fig = plt.figure(figsize=(10.0, 6.0), layout="constrained")
    ax = fig.add_subplot(projection="3d")
    for item in items:
        if item.has_corridor:
            for bound in (item.lower, item.upper):
                ax.plot(
                    bound["x_m"], bound["y_m"], bound["z_m"], color=item.colour, linewidth=0.7,
                    linestyle="--", label=corridor_label(item), gid="corridor",
                )  # fmt: skip
        data = item.nominal
        ax.plot(
            data["x_m"],
            data["y_m"],
            data["z_m"],
            color=item.colour,
            linewidth=1.8,
            label=item.label,
            gid="nominal",
        )
        # the shadow on the ground helps the eye place the path in depth
        ax.plot(data["x_m"], data["y_m"], np.zeros(len(data)), color=item.colour, linewidth=0.6, alpha=0.35)
    for i, obs in enumerate(observations):
        ax.plot(
            obs.values("x_m"),
            obs.values("y_m"),
            obs.values("z_m"),
            linestyle="none",
            marker="o",
            markersize=3.0,
            markerfacecolor="white",
            markevery=max(1, len(obs.data) // MARKERS),  # thinned, open: the predictions stay visible
            color=f"{0.1 + 0.25 * (i % 3):.2f}",
            label=obs.label,
            gid="observed",
        )
    spans = [float(np.nanmax(v) - np.nanmin(v)) for v in _extent(ax)]
    factors = []
    for shape, span in zip(BOX_SHAPE, spans[1:], strict=True):
        factors.append(nice_factor(shape * spans[0] / span) if span > 0 else 1)
    spans = [max(span, 1e-3) for span in spans]  # a flat path (no drift) still needs a box
    ax.set_box_aspect((spans[0], spans[1] * factors[0], spans[2] * factors[1]), zoom=1.2)
    ax.view_init(elev=elev, azim=azim)
    ax.set_xlabel(column_label("x_m"), fontsize="small")
    ax.set_ylabel(column_label("y_m"), fontsize="small")
    ax.set_zlabel(column_label("z_m"), fontsize="small")
    ax.tick_params(labelsize="x-small")
    notes = [
        f"{name} stretched {TIMES}{f:g}" if f > 1 else f"{name} to scale"
        for name, f in zip("yz", factors, strict=True)
    ]
    ax.text2D(
        0.02,
        0.02,
        "x to scale; " + ", ".join(notes),
        transform=ax.transAxes,
        fontsize="x-small",
        color="0.3",
        gid="scale-note",
    )
    unique = legend_entries(ax)
    ax.legend(unique.values(), unique.keys(), loc="upper left", fontsize="small")
    if path is not None:
        save_figure(fig, path)
    return fig


def legend_entries(ax) -> dict:
    """Label -> the first handle drawn with it (the same label on several curves is named once)."""
    entries = {}
    for handle, label in zip(*ax.get_legend_handles_labels(), strict=True):
        entries.setdefault(label, handle)
    return entries


def _extent(ax):
    """The x, y and z data drawn on a 3-D axes (every line)."""
    columns = [[], [], []]
    for line in ax.get_lines():
        xs, ys, zs = line.get_data_3d()
        for column, values in zip(columns, (xs, ys, zs), strict=True):
            column.append(np.asarray(values, dtype=float))
    return [np.concatenate(c) if c else np.zeros(1) for c in columns]


def _arm_sides(item, flip_x):
    """Which side of the centre of mass the centre of pressure is on before and after a flip."""
    data = item.nominal
    if "arm_m" not in data.columns:
        return None
    before = data[data["x_m"] < flip_x]["arm_m"].to_numpy()
    after = data[data["x_m"] > flip_x]["arm_m"].to_numpy()
    if before.size == 0 or after.size == 0:
        return None

    def side(arm):
        # arm = COP - COM along the axis, > 0: the COP behind the COM
        return "COP behind COM" if np.median(arm) > 0 else "COP ahead of COM"

    return side(before[-min(5, before.size) :]), side(after[: min(5, after.size)])


def plot_drift(results, path=None, *, observed=None):
    """Sideways drift against distance downrange, with the torque flips and their uncertainty.

    The paper's fig:AoAComparison_xy and fig:ComparisonColorDrift: each
    prediction's drift y with its corridor (the band of y at each time, at
    the nominal downrange position), a dashed vertical line where its torque
    flips (the centre of pressure passes the centre of mass: the swerve
    turns) and, for a corridor, a shaded span over the flip positions of the
    corridor's runs (the corridor's rule applied to the first flip's x).
    Text on either side of the first prediction's first flip says where the
    centre of pressure is.  The y axis is stretched by a stated factor.

    Parameters
    ----------
    results : Flight, CorridorResult, list or dict label -> either
        Flights locate every flip exactly; corridors give the first flip
        with its uncertainty.
    path : str or Path, optional
        Where to save the figure (format from the suffix).
    observed : Observed or list of Observed, optional
        Those with x and y are drawn with their error bars.

    Returns
    -------
    matplotlib.figure.Figure
    """
    from .figures import pyplot, save_figure

    items = series(results)
    observations = check_observed(observed)
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(12.0, 5.0), layout="constrained")
    ax.axhline(0.0, color="0.6", linewidth=0.8)
    for item in items:
        draw_series(ax, item, "x_m", "y_m")
        for flip in item.flips:
            ax.axvline(flip["x_m"], color=item.colour, linestyle="--", linewidth=1.0, gid="flip")
            ax.plot(
                flip["x_m"],
                flip["y_m"],
                "o",
                color=item.colour,
                markerfacecolor="white",
                markersize=6,
                zorder=5,
                label=FLIP_LABEL,
                gid="flip-point",
            )
    # the flips' ranges, one row per prediction along the bottom: drawn at the curves they would hide them
    rows = [item for item in items if "x_m" in item.flip_range]
    for row, item in enumerate(rows):
        lo, hi = item.flip_range["x_m"]
        height = 0.04 + 0.035 * row
        ax.errorbar(
            [item.flips[0]["x_m"]], [height], xerr=[[item.flips[0]["x_m"] - lo], [hi - item.flips[0]["x_m"]]],
            fmt="o", color=item.colour, markerfacecolor="white", markersize=4, capsize=3, elinewidth=1.4,
            transform=ax.get_xaxis_transform(), label=FLIP_RANGE_LABEL, gid="flip-range",
        )  # fmt: skip
    for i, obs in enumerate(observations):
        draw_observed(ax, obs, i, "x_m", "y_m")
    ax.set_xlabel(column_label("x_m"))
    ax.set_ylabel(column_label("y_m"))
    ax.grid(True, alpha=0.3)
    set_scale(ax, name="y")
    first = next((item for item in items if item.flips), None)
    if first is not None:
        sides = _arm_sides(first, first.flips[0]["x_m"])
        if sides is not None:
            x = first.flips[0]["x_m"]
            for text, align, dx in ((sides[0], "right", -1), (sides[1], "left", 1)):
                ax.annotate(
                    text,
                    (x, 1.0),
                    xycoords=("data", "axes fraction"),
                    xytext=(6 * dx, -6),
                    textcoords="offset points",
                    ha=align,
                    va="top",
                    fontsize="small",
                    color="0.3",
                )
    unique = legend_entries(ax)
    for label in (FLIP_LABEL, FLIP_RANGE_LABEL):  # the markers after the curves they mark
        if label in unique:
            unique[label] = unique.pop(label)
    fig.legend(unique.values(), unique.keys(), loc="outside right upper", fontsize="small")
    if path is not None:
        save_figure(fig, path)
    return fig


__all__ = ["plot_drift", "plot_trajectory_3d"]
