"""Matplotlib figures that take :class:`~ringwing.flight.Flight` results.

These functions only draw: every number comes from the flights passed in.
The non-interactive Agg backend is selected when nothing else has been.
Figures are saved through :func:`save_figure`: the format follows the file's
suffix (:func:`figure_formats`), and the file is written whole or not at all.
"""

from __future__ import annotations

from pathlib import Path

from .labels import column_label, model_name, set_scale


def pyplot():
    """matplotlib.pyplot on the Agg backend (no window), imported on first use."""
    import matplotlib

    if matplotlib.get_backend().lower() not in ("agg", "module://matplotlib_inline.backend_inline"):
        matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def figure_formats() -> dict[str, str]:
    """Suffix (without the dot) -> description of every format matplotlib can save."""
    from matplotlib.backend_bases import FigureCanvasBase

    return dict(FigureCanvasBase.get_supported_filetypes())


def figure_format(path) -> str:
    """The format of a figure file, from its suffix: ``"png"`` for ``launch1.png``.

    Raises
    ------
    ValueError
        The suffix is missing or not a format matplotlib saves (the allowed
        ones are listed).
    """
    suffix = Path(path).suffix.lower().lstrip(".")
    formats = figure_formats()
    if suffix not in formats:
        what = f"suffix .{suffix} is not a figure format" if suffix else "has no suffix"
        allowed = ", ".join(f".{name}" for name in sorted(formats))
        raise ValueError(f"path: {str(path)!r} {what}; allowed: {allowed}")
    return suffix


def save_figure(fig, path, *, dpi: int = 110, format: str | None = None):
    """Save ``fig`` to ``path`` atomically (:func:`ringwing._io.atomic_path`).

    Parameters
    ----------
    fig : matplotlib.figure.Figure
    path : str or Path
        The file; its suffix gives the format (:func:`figure_format`) unless
        ``format`` is given.
    dpi : int
        Resolution of raster formats.
    format : str, optional
        Force a format whatever the suffix.

    Returns
    -------
    pathlib.Path
        ``path``.
    """
    from .._io import atomic_path

    path = Path(path)
    kind = figure_format(path) if format is None else format
    # the temporary file's name is not the target's: name the format, never let matplotlib guess it
    with atomic_path(path) as tmp:
        fig.savefig(tmp, dpi=dpi, format=kind)
    return path


#: The axis label of a flight-table column (kept under its old name for the study figures).


def _flights(flights):
    if isinstance(flights, dict):
        return [(model_name(label), flight) for label, flight in flights.items()]
    if hasattr(flights, "data"):
        return [(model_name(flights.aero_name), flights)]
    return [(model_name(flight.aero_name), flight) for flight in flights]


def plot_trajectories(flights, path=None, *, parabola: bool = True, measured=None, title: str | None = None):
    """The xz and xy projections and the angle of attack over time (the demo figure).

    The projections say how much their vertical axis is stretched
    (:func:`~ringwing.plotting.labels.set_scale`); the xy view marks each
    torque flip with a tick.

    Parameters
    ----------
    flights : Flight, list of Flight or dict label -> Flight
        Flights to draw.
    path : str or Path, optional
        Where to save the figure, in the format of its suffix (``.png``,
        ``.pdf``, ``.svg``...: :func:`figure_formats`); it is returned either way.
    parabola : bool
        Also draw the reference parabola of the first flight
        (:meth:`~ringwing.Flight.parabola`).
    measured : dict, optional
        ``{"distance_m": ..., "time_aloft_s": ...}`` to mark the measured landing.
    title : str, optional
        Figure title.

    Returns
    -------
    matplotlib.figure.Figure
    """
    plt = pyplot()
    items = _flights(flights)
    fig, axes = plt.subplots(3, 1, figsize=(9, 10), constrained_layout=True)
    ax_xz, ax_xy, ax_aoa = axes
    for label, flight in items:
        data = flight.data
        ax_xz.plot(data["x_m"], data["z_m"], label=label)
        ax_xy.plot(data["x_m"], data["y_m"], label=label)
        ax_aoa.plot(data["t_s"], data["aoa_deg"], label=label)
        for flip in flight.summary()["torque_flips"]:
            ax_xy.plot(flip["x_m"], flip["y_m"], "k|", markersize=14)
    if parabola and items:
        reference = items[0][1].parabola()
        ax_xz.plot(reference["x_m"], reference["z_m"], "k:", label="parabola (no aerodynamics)")
    if any(flight.summary()["torque_flips"] for _, flight in items):
        ax_xy.plot([], [], "k|", markersize=14, label="torque flip")
    if measured is not None:
        ax_xz.plot(measured["distance_m"], 0.0, "rv", markersize=10, label="measured landing")
    ax_xz.set_xlabel(column_label("x_m"))
    ax_xz.set_ylabel(column_label("z_m"))
    ax_xz.set_title("side view (xz)")
    ax_xy.set_xlabel(column_label("x_m"))
    ax_xy.set_ylabel(column_label("y_m"))
    ax_xy.set_title("top view (xy); negative y is to the thrower's right")
    ax_aoa.set_xlabel(column_label("t_s"))
    ax_aoa.set_ylabel(column_label("aoa_deg"))
    ax_aoa.set_title("angle of attack")
    for ax in axes:
        ax.grid(True, alpha=0.3)
        ax.legend(loc="best", fontsize="small")
    set_scale(ax_xz, name="z")
    set_scale(ax_xy, name="y")
    if title:
        fig.suptitle(title)
    if path is not None:
        save_figure(fig, path)
    return fig
