"""Matplotlib figures of finished studies: corridor, Monte Carlo, sweeps, Sobol indices.

Like :mod:`ringwing.plotting.figures`, these functions only draw: every number
comes from the result objects of :mod:`ringwing.analysis` passed in (nothing
is flown here).  Each returns the :class:`matplotlib.figure.Figure` and, when
``path`` is given, saves it there in the format of its suffix
(:func:`~ringwing.plotting.save_figure`).
"""

from __future__ import annotations

import numpy as np

from ..results import COLUMNS
from .figures import pyplot, save_figure
from .labels import column_label, model_name, set_scale, unit_text

#: Axis labels of summary quantities (columns of sweep tables and batch summaries).
OUTPUT_LABELS = {
    "distance_m": "flight distance [m]",
    "time_aloft_s": "time aloft [s]",
    "drift_m": "sideways drift at touchdown, + left [m]",
    "max_drift_left_m": "largest drift to the left [m]",
    "max_drift_right_m": "largest drift to the right [m]",
    "max_abs_drift_m": "largest sideways distance [m]",
    "max_height_m": "largest height [m]",
    "landing_x_m": "landing point, x downrange [m]",
    "landing_y_m": "landing point, y to the left [m]",
}

#: Default panels of :func:`plot_corridor`: (x column, y column) of the flight table.
CORRIDOR_PANELS = (("x_m", "z_m"), ("x_m", "y_m"), ("t_s", "aoa_deg"), ("t_s", "speed_m_s"))

_DPI = 110


def _output_label(name: str) -> str:
    if name in OUTPUT_LABELS:
        return OUTPUT_LABELS[name]
    if name in COLUMNS:
        return column_label(name)
    stem, _, unit = name.rpartition("_")
    return f"{stem.replace('_', ' ')} [{unit}]" if stem else name


def _parameter_label(name: str) -> str:
    from ..analysis.parameters import PARAMETERS

    p = PARAMETERS[name]
    return f"{p.description} [{unit_text(p.unit)}]"


#: Short names of uncertain parameters on the Sobol bars (the paper's symbols where it has them).
PARAMETER_TICKS = {
    "speed": r"$v_\mathrm{launch}$",
    "angle": r"$\alpha_\mathrm{launch}$",
    "spin": r"$\omega_0/2\pi$",
    "height": r"$h_0$",
    "aoa": r"$\alpha_0$",
    "mass": r"$m$",
    "com": "COM",
    "cop": "COP",
    "cl": r"$C_L$",
    "cd": r"$C_D$",
    "shear": r"$\tau_w$",
    "gravity": r"$g$",
    "thickness": "thickness",
    "density": r"$\rho$",
}

#: Position columns: a panel of two of them is a view of the trajectory, with its scale said.
POSITION_COLUMNS = ("x_m", "y_m", "z_m")


def _save(fig, path):
    if path is not None:
        save_figure(fig, path, dpi=_DPI)
    return fig


def _measured_value(measured, name):
    if isinstance(measured, dict):
        return measured.get(name)
    return getattr(measured, name, None)


def _check_panels(panels):
    panels = tuple(tuple(p) for p in panels)
    if not panels:
        raise ValueError("panels: name at least one (x column, y column) pair")
    for pair in panels:
        if len(pair) != 2:
            raise ValueError(f"panels: {pair!r} is not an (x column, y column) pair")
        for column in pair:
            if column not in COLUMNS:
                raise ValueError(f"panels: unknown column {column!r}; allowed: {', '.join(COLUMNS)}")
    return panels


def plot_corridor(result, path=None, *, panels=CORRIDOR_PANELS, measured=None):
    """The nominal prediction inside its uncertainty corridor (fig:allResultPlots, fig:error_approx).

    Mirrors the simulated curves of fig:allResultPlots with the uncertainty
    of appendix 'Error Approximation for the Simulation' (fig:error_approx):
    over time (``x`` column ``t_s``) the corridor is a shaded band between
    the lower and upper bound; for a projection of the trajectory (e.g. x
    against z) the bounding-box corners at equal times are drawn as two thin
    curves, since they are not a function of the abscissa.

    Parameters
    ----------
    result : CorridorResult
        From :func:`ringwing.analysis.uncertainty.corridor`.
    path : str or Path, optional
        Where to save the figure, in the format of its suffix; it is returned either way.
    panels : sequence of (x column, y column)
        Columns of :data:`ringwing.results.COLUMNS`, one panel each.
    measured : dict or MeasuredLaunch, optional
        ``distance_m`` (and ``distance_sigma_m``) marks the measured landing
        on an (x_m, z_m) panel; ``time_aloft_s`` marks the measured touchdown
        on every panel over time.

    Returns
    -------
    matplotlib.figure.Figure
    """
    panels = _check_panels(panels)
    plt = pyplot()
    nominal, upper, lower = result.nominal, result.upper, result.lower
    cols = min(2, len(panels))
    rows = -(-len(panels) // cols)
    fig, axes = plt.subplots(
        rows, cols, figsize=(6.0 * cols, 3.8 * rows), constrained_layout=True, squeeze=False
    )
    distance = _measured_value(measured, "distance_m") if measured is not None else None
    touchdown = _measured_value(measured, "time_aloft_s") if measured is not None else None
    for ax, (x, y) in zip(axes.flat, panels, strict=False):
        if x == "t_s":
            ax.fill_between(
                nominal[x], lower[y], upper[y], color="C0", alpha=0.25, linewidth=0, label="corridor"
            )
        else:
            ax.plot(upper[x], upper[y], color="C0", linewidth=0.8, linestyle="--", label="upper bound")
            ax.plot(lower[x], lower[y], color="C0", linewidth=0.8, linestyle=":", label="lower bound")
        ax.plot(nominal[x], nominal[y], color="C0", linewidth=1.8, label="nominal")
        if distance is not None and (x, y) == ("x_m", "z_m"):
            sigma = _measured_value(measured, "distance_sigma_m")
            ax.errorbar(
                [distance], [0.0], xerr=None if sigma is None else [sigma], fmt="rv",
                markersize=8, capsize=3, label="measured landing",
            )  # fmt: skip
        if touchdown is not None and x == "t_s":
            ax.axvline(touchdown, color="r", linestyle="-.", linewidth=1.0, label="measured touchdown")
        ax.set_xlabel(column_label(x), fontsize="small")
        ax.set_ylabel(column_label(y), fontsize="small")
        ax.grid(True, alpha=0.3)
        ax.legend(loc="best", fontsize="x-small")
    for ax, (x, y) in zip(axes.flat, panels, strict=False):
        if x in POSITION_COLUMNS and y in POSITION_COLUMNS:
            set_scale(ax, name=y[0])
    for ax in list(axes.flat)[len(panels) :]:
        ax.set_visible(False)
    if "distance_m" in result.summary:
        value, lo, hi = result.summary["distance_m"]
        names = list(result.uncertainties)
        spread = ", ".join(names) if len(names) <= 4 else f"{len(names)} uncertain parameters"
        fig.suptitle(f"corridor ({spread}): distance {value:.2f} m [{lo:.2f}, {hi:.2f}]", fontsize="medium")
    return _save(fig, path)


def plot_monte_carlo(result, path=None):
    """Landing points with their dispersion ellipse, and percentile bands over time.

    The Monte Carlo counterpart of the corridor of fig:allResultPlots and
    fig:error_approx: the first panel shows where the sampled flights land
    (x downrange, y to the left) with the :func:`landing_ellipse
    <ringwing.analysis.uncertainty.landing_ellipse>` at its confidence; when
    the result has bands (``monte_carlo(..., bands=True)``) two more panels
    show the 5-95 % band and the median of the height z and the drift y
    over time.

    Parameters
    ----------
    result : MonteCarloResult
        From :func:`ringwing.analysis.uncertainty.monte_carlo`.
    path : str or Path, optional
        Where to save the figure, in the format of its suffix.

    Returns
    -------
    matplotlib.figure.Figure
    """
    from matplotlib.patches import Ellipse

    plt = pyplot()
    bands = result.bands
    n_axes = 1 if bands is None else 3
    fig, axes = plt.subplots(1, n_axes, figsize=(5.2 * n_axes, 4.4), constrained_layout=True, squeeze=False)
    ax = axes[0, 0]
    samples = result.samples
    x = np.asarray(samples["landing_x_m"], dtype=float)
    y = np.asarray(samples["landing_y_m"], dtype=float)
    landed = np.isfinite(x) & np.isfinite(y)
    ax.scatter(x[landed], y[landed], s=6, color="C0", alpha=0.5, linewidths=0,
               label=f"landing points ({landed.sum()})")
    e = result.ellipse
    if e["semi_major_m"] is not None:  # too few flights for the region: no ellipse drawn
        ax.add_patch(
            Ellipse(
                (e["center_x_m"], e["center_y_m"]),
                width=2.0 * e["semi_major_m"],
                height=2.0 * e["semi_minor_m"],
                angle=e["angle_deg"],
                fill=False,
                edgecolor="C3",
                linewidth=1.5,
                label=f"{100 * e['confidence']:g} % ellipse",
            )
        )
    ax.plot(e["center_x_m"], e["center_y_m"], "C3+", markersize=10, label="mean")
    ax.autoscale_view()
    ax.set_xlabel(OUTPUT_LABELS["landing_x_m"], fontsize="small")
    ax.set_ylabel(OUTPUT_LABELS["landing_y_m"], fontsize="small")
    ax.set_title(f"{result.n} flights, seed {result.seed}", fontsize="medium")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="best", fontsize="x-small")
    set_scale(ax, name="y", factor=1)  # an ellipse is only seen as one at equal scales
    if bands is not None:
        last = np.nanmax(np.asarray(samples["time_aloft_s"], dtype=float))
        shown = bands[bands["t_s"] <= last + 0.05 * last] if np.isfinite(last) else bands
        t = shown["t_s"]
        titles = {"z_m": "height over time", "y_m": "sideways drift over time"}
        for ax, column in zip(axes[0, 1:], ("z_m", "y_m"), strict=True):
            ax.fill_between(
                t, shown[f"{column}_p05"], shown[f"{column}_p95"], color="C0", alpha=0.25,
                linewidth=0, label="5-95 %",
            )  # fmt: skip
            ax.plot(t, shown[f"{column}_p50"], color="C0", linewidth=1.5, label="median")
            ax.set_title(titles[column], fontsize="medium")
            ax.set_xlabel(column_label("t_s"), fontsize="small")
            ax.set_ylabel(column_label(column), fontsize="small")
            ax.grid(True, alpha=0.3)
            ax.legend(loc="best", fontsize="x-small")
    return _save(fig, path)


def _sweeps(results) -> list[tuple[str, object]]:
    """One sweep, a list, or a dict label -> sweep, as (label, sweep) pairs."""
    if isinstance(results, dict):
        return [(model_name(label), result) for label, result in results.items()]
    if hasattr(results, "table") and hasattr(results, "params"):
        results = [results]
    pairs = []
    for result in results:
        study = getattr(getattr(result, "batch", None), "study", None)
        aero = study.get("aero") if isinstance(study, dict) else None
        pairs.append((model_name(aero) if aero else "simulation", result))
    return pairs


def plot_launch_angle_study(results, path=None, optimum=None):
    """Distance against launch angle with its band and the parabola (fig:LaunchAngle_ParameterAnalysis).

    Parameters
    ----------
    results : SweepResult, list or dict label -> SweepResult
        From :func:`ringwing.analysis.sweeps.launch_angle_study` (or any
        one-parameter :func:`~ringwing.analysis.sweeps.sweep` of the same
        parameter), one per turbulence model as in the paper; each is a curve
        with its band.  The parabola is drawn once, from the first table
        that has ``parabola_distance_m``.
    path : str or Path, optional
        Where to save the figure, in the format of its suffix.
    optimum : OptimumResult, optional
        From :func:`ringwing.analysis.optimum.optimize` over the same
        parameter: the best value with its bounds ``best_lo``..``best_hi``
        and the operating interval where the objective stays within
        ``fraction`` of its maximum.

    Returns
    -------
    matplotlib.figure.Figure
    """
    from ..analysis.parameters import PARAMETERS

    pairs = _sweeps(results)
    if not pairs:
        raise ValueError("results: give at least one sweep")
    params = {tuple(result.params) for _, result in pairs}
    if any(len(p) != 1 for p in params):
        raise ValueError("result: a one-parameter sweep is needed (this one varies two)")
    if len(params) != 1:
        raise ValueError(f"results: the sweeps vary different parameters ({', '.join(p[0] for p in params)})")
    param = pairs[0][1].params[0]
    if optimum is not None and optimum.param != param:
        raise ValueError(f"optimum: it optimises {optimum.param!r}, the sweep varies {param!r}")
    plt = pyplot()
    column = PARAMETERS[param].column
    fig, ax = plt.subplots(figsize=(8, 5), constrained_layout=True)
    parabola = None
    for i, (label, result) in enumerate(pairs):
        table = result.table.sort_values(column)
        x = table[column]
        colour = f"C{i % 10}"
        if result.band != "none":
            band = "corridor" if result.band == "corridor" else "16-84 %"
            ax.fill_between(
                x, table["distance_lo_m"], table["distance_hi_m"], color=colour, alpha=0.25,
                linewidth=0, label=f"{label}, uncertainty ({band})",
            )  # fmt: skip
        ax.plot(x, table["distance_m"], "-", color=colour, linewidth=1.8, label=label)
        if parabola is None and "parabola_distance_m" in table:
            parabola = (x, table["parabola_distance_m"])
    if parabola is not None:
        ax.plot(*parabola, "k--", linewidth=1.2, label="parabola (no aerodynamics)")
    if optimum is not None:
        low, high = optimum.interval
        ax.axvspan(
            low, high, color="C2", alpha=0.12,
            label=f"operating interval ({100 * optimum.fraction:g} % of max): {low:.1f}-{high:.1f}",
        )  # fmt: skip
        if optimum.objective == "distance_m":
            ax.errorbar(
                [optimum.best], [optimum.value],
                xerr=[[optimum.best - optimum.best_lo], [optimum.best_hi - optimum.best]],
                fmt="C3o", capsize=4, markersize=6,
                label=f"optimum {optimum.best:.2f} [{optimum.best_lo:.2f}, {optimum.best_hi:.2f}]",
            )  # fmt: skip
        else:
            ax.axvline(optimum.best, color="C3", label=f"optimum ({optimum.objective}) {optimum.best:.2f}")
    ax.set_xlabel(_parameter_label(param))
    ax.set_ylabel(OUTPUT_LABELS["distance_m"])
    ax.set_ylim(bottom=0.0)
    ax.grid(True, alpha=0.3)
    ax.legend(loc="best", fontsize="small")
    return _save(fig, path)


def signed_aoa(rows) -> np.ndarray:
    """The angle of attack with a sign: + where the ring's axis points above the velocity.

    The flight table's AoA is unsigned (eq:angleOfAttack); the sign is that
    of the axis's elevation minus the velocity's, so that a launch with a
    negative initial AoA (fig:HumanInducedLaunch) starts below zero.
    """
    v = rows[["vx_m_s", "vy_m_s", "vz_m_s"]].to_numpy()
    pitch = np.arcsin(np.clip(rows["axis_z"].to_numpy(), -1.0, 1.0))
    elevation = np.arctan2(v[:, 2], np.hypot(v[:, 0], v[:, 1]))
    return np.where(pitch >= elevation, 1.0, -1.0) * rows["aoa_deg"].to_numpy()


def plot_initial_aoa_study(batch, path=None, *, aoa_window_s: float = 1.0):
    """Trajectories and angle of attack for several initial angles of attack (fig:HumanInducedLaunch).

    The angle of attack is drawn with its sign (:func:`signed_aoa`), as a
    negative initial AoA is one of the cases; the side view says how much its
    height is stretched.

    Parameters
    ----------
    batch : BatchResult
        From :func:`ringwing.analysis.sweeps.initial_aoa_study` (sampled
        trajectories of flights that differ in the initial AoA).
    path : str or Path, optional
        Where to save the figure, in the format of its suffix.
    aoa_window_s : float
        The angle of attack is drawn over the first ``aoa_window_s`` seconds.

    Returns
    -------
    matplotlib.figure.Figure
    """
    plt = pyplot()
    columns = ["x_m", "z_m", "aoa_deg", "axis_z", "vx_m_s", "vy_m_s", "vz_m_s"]
    trajectories = batch.trajectories(columns)
    trajectories = trajectories[trajectories["aloft"].astype(bool)]
    initial = batch.table().get("aoa_deg")
    fig, (ax_xz, ax_aoa) = plt.subplots(1, 2, figsize=(12, 4.6), constrained_layout=True)
    cmap = plt.get_cmap("viridis")
    for i, (flight, rows) in enumerate(trajectories.groupby("flight", sort=True)):
        colour = cmap(i / max(1, batch.n - 1))
        label = f"initial AoA {initial.iloc[flight]:g}\u00b0" if initial is not None else f"flight {flight}"
        ax_xz.plot(rows["x_m"], rows["z_m"], color=colour, label=label)
        early = rows[rows["t_s"] <= aoa_window_s]
        ax_aoa.plot(early["t_s"], signed_aoa(early), color=colour, label=label)
    ax_aoa.axhline(0.0, color="0.6", linewidth=0.8)
    ax_xz.set_xlabel(column_label("x_m"))
    ax_xz.set_ylabel(column_label("z_m"))
    ax_xz.set_title("side view (xz)", fontsize="medium")
    ax_aoa.set_xlabel(column_label("t_s"))
    ax_aoa.set_ylabel(r"angle of attack $\alpha$, + axis above the velocity [°]")
    ax_aoa.set_title(f"angle of attack, first {aoa_window_s:g} s", fontsize="medium")
    for ax in (ax_xz, ax_aoa):
        ax.grid(True, alpha=0.3)
    ax_xz.legend(loc="best", fontsize="small")
    set_scale(ax_xz, name="z")
    return _save(fig, path)


def plot_sensitivity(result, path=None):
    """Total and first-order Sobol indices per parameter, one panel per output.

    The variance-based check of section 'Sideways Drift' (the COM position
    as the most sensitive parameter for the drift); the paper has no figure
    of its own for it, so the bars stand beside the corridor of
    fig:error_approx, which varies one parameter at a time.  Error bars are
    SALib's 95 % bootstrap half-widths.

    Parameters
    ----------
    result : SensitivityResult
        From :func:`ringwing.analysis.sensitivity.sobol_indices`.
    path : str or Path, optional
        Where to save the figure, in the format of its suffix.

    Returns
    -------
    matplotlib.figure.Figure
    """
    plt = pyplot()
    indices = result.indices
    outputs = list(dict.fromkeys(indices["output"]))
    parameters = list(dict.fromkeys(indices["parameter"]))
    # one row per output: the parameters along x read the same in every row
    fig, axes = plt.subplots(
        len(outputs), 1, figsize=(max(6.0, 0.7 * len(parameters) + 2.0), 2.5 * len(outputs) + 0.6),
        constrained_layout=True, squeeze=False, sharey=True,
    )  # fmt: skip
    width = 0.38
    position = np.arange(len(parameters))
    for ax, output in zip(axes[:, 0], outputs, strict=True):
        rows = indices[indices["output"] == output].set_index("parameter").reindex(parameters)
        ax.bar(
            position - width / 2, rows["ST"], width, yerr=rows["ST_conf"], capsize=3,
            color="C0", label="total (ST)",
        )  # fmt: skip
        ax.bar(
            position + width / 2, rows["S1"], width, yerr=rows["S1_conf"], capsize=3,
            color="C1", label="first order (S1)",
        )  # fmt: skip
        ax.axhline(0.0, color="k", linewidth=0.8)
        ax.set_xticks(position, [PARAMETER_TICKS.get(name, name) for name in parameters])
        ax.set_title(_output_label(output).split(" [")[0], fontsize="medium")
        ax.set_ylabel("Sobol index")
        ax.grid(True, axis="y", alpha=0.3)
    axes[-1, 0].set_xlabel("uncertain parameter")
    axes[0, 0].legend(loc="best", fontsize="small")
    fig.suptitle(f"Sobol indices ({result.n_flights} flights)", fontsize="medium")
    return _save(fig, path)


__all__ = [
    "CORRIDOR_PANELS",
    "OUTPUT_LABELS",
    "plot_corridor",
    "plot_initial_aoa_study",
    "plot_launch_angle_study",
    "plot_monte_carlo",
    "plot_sensitivity",
    "signed_aoa",
]
