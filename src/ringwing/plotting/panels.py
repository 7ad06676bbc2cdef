"""The comparison of one launch in fifteen panels, a to o, as the paper's fig:allResultPlots.

a-c the trajectory projected on the xz-, xy- and yz-planes; d-f the
velocities v_x, v_z and |v| over the whole flight; g-i the same over the
first moments, where the close-up slow-motion cameras film; j the velocity
angle arctan(v_z/v_x) and k its early view; l v_y; m the spin rate; n the
acceleration magnitude; o the angle of attack.  Every prediction is drawn
with its corridor, the no-aerodynamics parabola beside them where it says
something, and observed data with their error bars where given.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..experiment.observed import check_observed
from ._series import series
from .labels import column_label, panel_letter, set_scale


@dataclass(frozen=True)
class Panel:
    """One panel: its letter in the paper, the columns, and whether it shows only the first moments."""

    letter: str
    x: str
    y: str
    early: bool = False
    title: str = ""


#: The panels of fig:allResultPlots, in the paper's order.
ALL_RESULT_PANELS = (
    Panel("a", "x_m", "z_m", title="xz-plane"),
    Panel("b", "x_m", "y_m", title="xy-plane"),
    Panel("c", "y_m", "z_m", title="yz-plane"),
    Panel("d", "t_s", "vx_m_s"),
    Panel("e", "t_s", "vz_m_s"),
    Panel("f", "t_s", "speed_m_s"),
    Panel("g", "t_s", "vx_m_s", early=True),
    Panel("h", "t_s", "vz_m_s", early=True),
    Panel("i", "t_s", "speed_m_s", early=True),
    Panel("j", "t_s", "velocity_angle_deg"),
    Panel("k", "t_s", "velocity_angle_deg", early=True),
    Panel("l", "t_s", "vy_m_s"),
    Panel("m", "t_s", "spin_hz"),
    Panel("n", "t_s", "acceleration_m_s2"),
    Panel("o", "t_s", "aoa_deg"),
)
#: Panels whose ordinate the parabola has and where it is not trivially zero.
PARABOLA_COLUMNS = ("z_m", "vx_m_s", "vz_m_s", "speed_m_s", "velocity_angle_deg", "acceleration_m_s2")
#: Markers of successive observed data sets.
OBSERVED_MARKERS = ("o", "s", "^", "D", "v", "P")
#: About this many error bars per observed curve: more hide the curves.
ERROR_BARS = 30
#: About this many markers per observed curve (a camera at 960 fps has hundreds of samples in a panel).
MARKERS = 45
CORRIDOR_ALPHA = 0.22


def window(table, early_s: float | None):
    """The rows of ``table`` up to ``early_s`` seconds (all rows for None)."""
    if early_s is None:
        return table
    return table[table["t_s"] <= early_s * (1 + 1e-9)]


def parabola_table(parabola):
    """The parabola with its acceleration magnitude (from its velocities: g, as it should be)."""
    if parabola is None or "acceleration_m_s2" in parabola.columns:
        return parabola
    table = parabola.copy()
    t = table["t_s"].to_numpy()
    if len(t) > 2:
        a = [np.gradient(table[c].to_numpy(), t) for c in ("vx_m_s", "vy_m_s", "vz_m_s")]
        table["acceleration_m_s2"] = np.sqrt(sum(component**2 for component in a))
    return table


def corridor_label(item) -> str:
    """The legend entry of a prediction's corridor."""
    return f"{item.label}, uncertainty"


def draw_series(ax, item, x: str, y: str, early_s: float | None = None, *, band: str = "ordinate") -> None:
    """One prediction on one panel: the corridor, then the nominal curve on top.

    ``band="ordinate"``: a shaded band between the ordinate's bounds at each
    time, drawn at the nominal abscissa (over time, and along x downrange,
    which only grows); ``"abscissa"``: a band of the abscissa's bounds at the
    nominal ordinate (the yz view, where the sideways y is what is
    uncertain); ``"lines"``: the bounds as two thin curves (the corners of
    the corridor's bounding box at equal times).
    """
    nominal = window(item.nominal, early_s)
    if item.has_corridor:
        lower, upper = window(item.lower, early_s), window(item.upper, early_s)
        style = dict(
            color=item.colour, alpha=CORRIDOR_ALPHA, linewidth=0, gid="corridor", label=corridor_label(item)
        )
        if band == "ordinate":
            ax.fill_between(nominal[x], lower[y], upper[y], **style)
        elif band == "abscissa":
            ax.fill_betweenx(nominal[y], lower[x], upper[x], **style)
        else:
            for bound in (lower, upper):
                ax.plot(
                    bound[x], bound[y], color=item.colour, linewidth=0.7, linestyle="--", gid="corridor",
                    label=corridor_label(item),
                )  # fmt: skip
    ax.plot(nominal[x], nominal[y], color=item.colour, linewidth=1.6, label=item.label, gid="nominal")


def draw_parabola(ax, parabola, x: str, y: str, early_s: float | None = None) -> None:
    """The no-aerodynamics reference (black dotted)."""
    table = window(parabola, early_s)
    ax.plot(table[x], table[y], color="k", linestyle=":", linewidth=1.2, label="parabola", gid="parabola")


def draw_observed(ax, observed, i: int, x: str, y: str, early_s: float | None = None) -> bool:
    """One observed data set with its error bars; False when it lacks a column of the panel."""
    if not observed.has(x, y):
        return False
    table = window(observed.data, early_s)
    ok = np.isfinite(table[x].to_numpy()) & np.isfinite(table[y].to_numpy())
    if not ok.any():
        return False
    table = table[ok]

    def error(column):
        name = f"sigma_{column}"
        return table[name].to_numpy() if name in table.columns else None

    # open markers, thinned: the observation is drawn over the predictions and must not hide them
    ax.errorbar(
        table[x], table[y], xerr=error(x) if x != "t_s" else None, yerr=error(y),
        fmt=OBSERVED_MARKERS[i % len(OBSERVED_MARKERS)], markersize=3.5, markerfacecolor="white",
        markeredgewidth=0.8, color=f"{0.1 + 0.25 * (i % 3):.2f}", ecolor="0.45", elinewidth=0.7, capsize=0,
        errorevery=max(1, len(table) // ERROR_BARS), markevery=max(1, len(table) // MARKERS),
        linestyle="none", label=observed.label, gid="observed",
    )  # fmt: skip
    return True


def figure_legend(fig, axes, ncols: int = 4):
    """One legend at the top of the figure naming every curve of ``axes`` once.

    For figures whose panels draw the same curves in the same styles: one
    legend names them for all panels, where one per panel would repeat it.
    """
    entries = {}
    for ax in axes:
        for handle, label in zip(*ax.get_legend_handles_labels(), strict=True):
            entries.setdefault(label, handle)  # the same label on several panels is named once
    return fig.legend(
        list(entries.values()), list(entries), loc="outside upper center", ncols=min(ncols, len(entries)),
        fontsize="small", frameon=False,
    )  # fmt: skip


def plot_all_results(
    results, path=None, *, parabola=None, observed=None, early_s: float = 0.2, measured=None
):
    """Fifteen panels a-o comparing predictions, their corridors, the parabola and observations.

    The paper's fig:allResultPlots for one launch: a-c the trajectory in the
    xz-, xy- and yz-planes (each says how much its vertical axis is
    stretched, or that its scales are equal); d-f v_x, v_z and |v|; g-i the
    same over the first ``early_s`` seconds (the slow-motion close-ups); j
    the velocity angle arctan(v_z/v_x) and k its first moments; l v_y; m the
    spin rate; n the acceleration magnitude; o the angle of attack.  One
    legend at the top names every curve (all panels share them).

    Parameters
    ----------
    results : Flight, CorridorResult, list or dict label -> either
        The predictions (typically both turbulence models' corridors,
        :func:`ringwing.analysis.corridor`).  A corridor draws its band; a
        Flight has none.
    path : str or Path, optional
        Where to save the figure, in the format of its suffix
        (:func:`~ringwing.plotting.save_figure`).
    parabola : pandas.DataFrame, optional
        The no-aerodynamics flight (:meth:`~ringwing.Flight.parabola`); default the
        first Flight's own.  Drawn on the panels where it is not zero.
    observed : Observed or list of Observed, optional
        Observed data with error bars (:class:`~ringwing.plotting.Observed`),
        on every panel whose two columns it has.
    early_s : float
        The window of the close-up panels g, h, i and k, s.
    measured : dict, optional
        ``{"distance_m": ...}`` marks the measured landing on panel a.

    Returns
    -------
    matplotlib.figure.Figure
    """
    from .figures import pyplot, save_figure

    if not (isinstance(early_s, (int, float)) and early_s > 0):
        raise ValueError(f"early_s: {early_s!r} is not allowed; give a time > 0 s")
    items = series(results)
    observations = check_observed(observed)
    if parabola is None:
        parabola = next((item.parabola for item in items if item.parabola is not None), None)
    parabola = parabola_table(parabola)
    plt = pyplot()
    fig, axes = plt.subplots(5, 3, figsize=(13.5, 17.0), layout="constrained")
    for ax, panel in zip(axes.flat, ALL_RESULT_PANELS, strict=True):
        early = early_s if panel.early else None
        for item in items:
            draw_series(
                ax, item, panel.x, panel.y, early, band="abscissa" if panel.x == "y_m" else "ordinate"
            )
        # the parabola flies straight (y = 0): it is left out where y is an axis
        if (
            parabola is not None
            and panel.y in PARABOLA_COLUMNS
            and panel.y in parabola.columns
            and panel.x != "y_m"
        ):
            draw_parabola(ax, parabola, panel.x, panel.y, early)
        for i, obs in enumerate(observations):
            draw_observed(ax, obs, i, panel.x, panel.y, early)
        if panel.letter == "b":
            for item in items:
                for flip in item.flips:
                    ax.plot(flip["x_m"], flip["y_m"], "k|", markersize=12, label="torque flip")
        if panel.letter == "a" and measured is not None and measured.get("distance_m") is not None:
            ax.plot(measured["distance_m"], 0.0, "rv", markersize=8, label="measured landing")
        ax.set_xlabel(column_label(panel.x), fontsize="small")
        ax.set_ylabel(column_label(panel.y), fontsize="small")
        ax.tick_params(labelsize="small")
        ax.grid(True, alpha=0.3)
        panel_letter(ax, panel.letter)
        if panel.early:
            ax.set_title(f"first {early_s:g} s", loc="right", fontsize="small")
            ax.set_xlim(0.0, early_s)
        elif panel.title:
            ax.set_title(panel.title, loc="right", fontsize="small")
    for ax, panel in zip(axes.flat[:3], ALL_RESULT_PANELS[:3], strict=True):
        set_scale(ax, name=panel.y[0])
    figure_legend(fig, axes.flat)
    if path is not None:
        save_figure(fig, path)
    return fig


__all__ = ["ALL_RESULT_PANELS", "Panel", "figure_legend", "plot_all_results"]
