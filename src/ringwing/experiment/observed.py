"""Observed flights: positions and velocities in the launch frame, with error bars.

The observed-flight data model of the experiment side: :class:`Observed` is what
:mod:`.compare` lays beside the model, what the fit reads and what the figures draw beside a
simulation (the observed
curves of fig:allResultPlots, fig:TrajGUI and fig:AoAComparison_xy): a table
with ``t_s`` (time since launch) and any of :data:`OBSERVED_COLUMNS` in the
launch frame (x downrange, y to the left, z up), each optionally with its
one-sigma uncertainty ``sigma_<column>`` (``sigma_x_m``, ``sigma_vz_m_s``),
the names :func:`ringwing.experiment.observation_uncertainty` uses.

It is made from the experiment side's output (:mod:`ringwing.experiment`):
a camera's plane data (:meth:`Observation.plane_data`, a corrected plane
from :func:`~ringwing.experiment.correct_observation` or
:func:`~ringwing.experiment.coupled_correction`) with
:meth:`Observed.from_plane`, a tracked file with :meth:`Observed.from_track`,
or a table of launch-frame columns with :meth:`Observed.from_table` and
:meth:`Observed.read_csv`.  Nothing here flies or fits: the figures only
draw what is given.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

#: Launch-frame quantities an observation may give, as the flight table names them.
OBSERVED_COLUMNS = (
    "x_m",
    "y_m",
    "z_m",
    "vx_m_s",
    "vy_m_s",
    "vz_m_s",
    "speed_m_s",
    "velocity_angle_deg",
)
SIGMA_PREFIX = "sigma_"
#: Width of the velocity derivative's window, s (9 samples at 60 fps, the derivative module's default).
VELOCITY_WINDOW_S = 0.15


@dataclass(frozen=True)
class Observed:
    """One observed flight (or one camera's part of it), drawn with error bars.

    Attributes
    ----------
    data : pandas.DataFrame
        ``t_s`` (s since launch, increasing), at least one of
        :data:`OBSERVED_COLUMNS` and, optionally, ``sigma_<column>`` (one
        sigma, same unit, >= 0; NaN where unknown).  Other columns are dropped.
    label : str
        The legend entry (``"observed (GoPro8)"``).
    uncertainty : str
        Where the error bars come from, for the record (the figures do not print it).

    Raises
    ------
    ValueError
        No ``t_s``, none of the observed columns, non-numeric values, times
        that do not increase, or a negative uncertainty.
    """

    data: object
    label: str = "observed"
    uncertainty: str = ""

    def __post_init__(self):
        import pandas as pd

        if not isinstance(self.data, pd.DataFrame):
            raise ValueError(f"Observed.data: a pandas DataFrame is required, got {type(self.data).__name__}")
        if "t_s" not in self.data.columns:
            raise ValueError(
                f"Observed.data: needs a 't_s' column (s since launch); it has {list(self.data.columns)}"
            )
        present = [c for c in OBSERVED_COLUMNS if c in self.data.columns]
        if not present:
            raise ValueError(
                f"Observed.data: none of {', '.join(OBSERVED_COLUMNS)} in its columns "
                f"{list(self.data.columns)}"
            )
        keep = [
            "t_s",
            *present,
            *(f"{SIGMA_PREFIX}{c}" for c in present if f"{SIGMA_PREFIX}{c}" in self.data),
        ]
        table = self.data[keep].copy()
        for column in keep:
            try:
                table[column] = pd.to_numeric(table[column]).astype(float)
            except (TypeError, ValueError):
                raise ValueError(f"Observed.data: column {column!r} is not numeric") from None
        t = table["t_s"].to_numpy()
        if t.size == 0 or not np.all(np.isfinite(t)):
            raise ValueError("Observed.data: 't_s' must hold at least one time, all finite")
        if np.any(np.diff(t) <= 0):
            raise ValueError("Observed.data: 't_s' must increase from row to row")
        for column in keep:
            if column.startswith(SIGMA_PREFIX) and np.any(table[column].to_numpy() < 0):
                raise ValueError(f"Observed.data: {column!r} has a negative uncertainty")
        object.__setattr__(self, "data", table.reset_index(drop=True))
        object.__setattr__(self, "label", str(self.label))

    @property
    def columns(self) -> tuple[str, ...]:
        """The observed quantities it has, in the order of :data:`OBSERVED_COLUMNS`."""
        return tuple(c for c in OBSERVED_COLUMNS if c in self.data.columns)

    def has(self, *columns: str) -> bool:
        """Whether every column is observed (``t_s`` always is)."""
        return all(c == "t_s" or c in self.data.columns for c in columns)

    def values(self, column: str) -> np.ndarray:
        """One column as floats."""
        return self.data[column].to_numpy(dtype=float)

    def sigma(self, column: str) -> np.ndarray | None:
        """The uncertainty of a column, or None when it has none."""
        name = f"{SIGMA_PREFIX}{column}"
        return self.data[name].to_numpy(dtype=float) if name in self.data.columns else None

    # -- construction -----------------------------------------------------------------

    @classmethod
    def from_table(cls, table, label: str = "observed", uncertainty: str = "given") -> Observed:
        """From any table with ``t_s`` and launch-frame columns (a dict of arrays works too)."""
        import pandas as pd

        frame = table if isinstance(table, pd.DataFrame) else pd.DataFrame(table)
        return cls(frame, label, uncertainty)

    @classmethod
    def read_csv(cls, path, label: str | None = None) -> Observed:
        """Read a CSV of launch-frame columns (``t_s,x_m,y_m,z_m,sigma_x_m,...``).

        Raises
        ------
        ValueError
            Naming the file, for anything :class:`Observed` refuses; a bad cell or a time that does
            not increase with its line (as a text editor numbers it) and column.
        """
        from .tables import csv_table, read_text

        table, lines = csv_table(read_text(path, "a table of observed flights"), path)
        _check_rows(table, path, lines)
        try:
            return cls(table, label or Path(path).stem, "from the file")
        except ValueError as exc:
            raise ValueError(f"{path}: {str(exc).removeprefix('Observed.data: ')}") from None

    @classmethod
    def from_plane(
        cls, plane, camera=None, *, sigma=None, label: str | None = None, velocities: str | bool = "auto"
    ) -> Observed:
        """From one camera's plane data: its two coordinates, their error bars and velocities.

        Parameters
        ----------
        plane : pandas.DataFrame
            ``t_s`` (since launch) and the plane's coordinates (``x_m``, ``z_m``
            for an xz camera, ``y_m``, ``z_m`` for a yz camera):
            :meth:`~ringwing.experiment.Observation.plane_data` or a corrected
            plane (:func:`~ringwing.experiment.coupled_correction`).
        camera : ringwing.experiment.Camera, optional
            Gives the error bars when ``sigma`` is not given: the paper's
            error model (:func:`~ringwing.experiment.observation_uncertainty`)
            when the camera's position, distance and rates are known; without
            its position only the tracking term (1 cm) and the scale term
            (``|x| R_scale``, when it has rates) of that model; without a
            camera only the tracking term.
        sigma : pandas.DataFrame, optional
            ``sigma_<axis>_m`` per sample (as ``observation_uncertainty`` returns).
        label : str, optional
            Default ``observed (<camera name>)``.
        velocities : {"auto", True, False}
            Add velocities by a Savitzky-Golay derivative
            (:func:`~ringwing.experiment.savgol_derivative`) over
            :data:`VELOCITY_WINDOW_S` of footage, and for an xz camera the
            in-plane speed and the velocity angle.  Their uncertainty adds the
            tracking term propagated as independent from frame to frame and the
            camera's terms (distortion, depth, scale) as fully correlated, for
            they shift neighbouring frames alike.  ``"auto"`` leaves them out
            where the samples are too few or not evenly spaced (unmarked
            frames, samples a correction could not place); ``True`` raises there.

        Returns
        -------
        Observed
        """
        import pandas as pd

        from .error_model import TRACKING_M

        horizontal = next((a for a in ("x", "y") if f"{a}_m" in plane.columns), None)
        if horizontal is None or "z_m" not in plane.columns or "t_s" not in plane.columns:
            raise ValueError(f"plane: needs t_s, x_m or y_m, and z_m; it has {list(plane.columns)}")
        axes = [horizontal, "z"]
        t = plane["t_s"].to_numpy(dtype=float)
        table = pd.DataFrame({"t_s": t})
        if sigma is None:
            sigma, how = _plane_sigma(plane, camera, axes)
        else:
            how = "given"
        for axis in axes:
            table[f"{axis}_m"] = plane[f"{axis}_m"].to_numpy(dtype=float)
            table[f"{SIGMA_PREFIX}{axis}_m"] = np.broadcast_to(
                np.asarray(sigma.get(f"{SIGMA_PREFIX}{axis}_m", TRACKING_M), dtype=float), t.shape
            )
        ok = np.isfinite(table[[f"{a}_m" for a in axes]]).all(axis=1).to_numpy()
        table = table[ok].reset_index(drop=True)  # samples a correction could not place (NaN) are not drawn
        if velocities:
            try:
                _add_velocities(table, axes)
            except ValueError:
                if velocities is True:
                    raise
        name = getattr(camera, "name", None)
        return cls(table, label or (f"observed ({name})" if name else "observed"), how)

    @classmethod
    def from_observation(
        cls, observation, *, label: str | None = None, velocities: str | bool = "auto"
    ) -> Observed:
        """From an :class:`~ringwing.experiment.Observation` as filmed (uncorrected plane data)."""
        return cls.from_plane(
            observation.plane_data(), observation.camera, label=label, velocities=velocities
        )

    @classmethod
    def from_track(
        cls,
        track,
        *,
        plane: str = "xz",
        time_offset_s: float = 0.0,
        horizontal_sign: int = 1,
        camera: str | None = None,
        label: str | None = None,
    ) -> Observed:
        """From a track as read (:func:`~ringwing.experiment.read_tracks`), its origin at the launch point.

        Parameters
        ----------
        track : ringwing.experiment.Track
        plane : {"xz", "yz"}
            The plane the camera filmed (a ``camera`` preset decides it).
        time_offset_s : float
            The launch's time on the track's clock.
        horizontal_sign : {+1, -1}
            -1 when the image's x axis points along the negative plane axis.
        camera : str, optional
            A camera preset of the paper (:meth:`ringwing.experiment.Camera.preset`),
            for its error rates.
        """
        from .observation import Calibration, Camera, Observation

        if camera is not None:
            cam = Camera.preset(camera)
        else:
            t = track.data["t_s"].to_numpy(dtype=float)
            step = float(np.median(np.diff(t))) if t.size > 1 else 0.0
            cam = Camera(name=track.name, plane=plane, frame_rate_hz=1.0 / step if step > 0 else 1.0)
        observation = Observation(track, cam, Calibration(horizontal_sign=horizontal_sign), time_offset_s)
        default = f"observed ({cam.name})" if camera is not None else f"observed ({track.name})"
        return cls.from_observation(observation, label=label or default)

    def merge(self, other: Observed, label: str | None = None) -> Observed:
        """This observation with the columns only ``other`` has, interpolated at this one's times.

        For a top view (x against y) from two cameras: the xz camera's x and
        z with the yz camera's y.  Times outside ``other``'s span get NaN
        (not drawn).  Uncertainties are interpolated as the values are.
        """
        import pandas as pd

        table = self.data.copy()
        t, t_other = table["t_s"].to_numpy(), other.data["t_s"].to_numpy()
        inside = (t >= t_other[0]) & (t <= t_other[-1])
        for column in other.data.columns:
            if column == "t_s" or column in table.columns:
                continue
            values = np.interp(t, t_other, other.data[column].to_numpy(dtype=float))
            table[column] = np.where(inside, values, np.nan)
        merged = pd.DataFrame(table)
        return Observed(merged, label or self.label, f"{self.uncertainty}; {other.uncertainty}".strip("; "))


def _check_rows(table, path, lines) -> None:
    """The first non-numeric cell, time that does not increase or negative sigma, with its line."""
    import pandas as pd

    read = [c for c in table.columns if c == "t_s" or c in OBSERVED_COLUMNS or c.startswith(SIGMA_PREFIX)]
    for column in read:
        values = pd.to_numeric(table[column], errors="coerce")
        bad = (values.isna() & table[column].notna()).to_numpy()  # pandas' array may be read-only
        if column == "t_s":
            bad = bad | ~np.isfinite(values.to_numpy(dtype=float))
        elif column.startswith(SIGMA_PREFIX):
            bad = bad | (values.to_numpy(dtype=float) < 0)
        if bad.any():
            row = int(np.argmax(bad))
            cell = table[column].iloc[row]
            shown = "an empty cell" if pd.isna(cell) else repr(cell)
            allowed = "a number"
            if column == "t_s":
                allowed = "a finite time (s)"
            elif column.startswith(SIGMA_PREFIX):
                allowed = "a number >= 0 (an uncertainty)"
            raise ValueError(f"{path}: line {lines[row]}, column {column!r}: {shown} is not {allowed}")
    if "t_s" in table.columns:
        t = pd.to_numeric(table["t_s"]).to_numpy(dtype=float)
        if len(t) > 1 and np.any(np.diff(t) <= 0):
            row = int(np.argmax(np.diff(t) <= 0)) + 1
            raise ValueError(
                f"{path}: line {lines[row]}, column 't_s': {float(t[row])!r} s does not increase (line "
                f"{lines[row - 1]} has {float(t[row - 1])!r} s); times must increase from row to row"
            )


def _plane_sigma(plane, camera, axes):
    """Error bars of plane data: the paper's error model as far as the camera is known."""
    from .error_model import TRACKING_M, observation_uncertainty

    if camera is None:
        return {}, "tracking term only (no camera given)"
    try:
        return observation_uncertainty(plane, camera), "the paper's camera error model"
    except ValueError:
        pass  # no position, distance or rates: the terms that need none of them
    sigma = {}
    for axis in axes:
        rates = camera.rates.get(axis)
        scale = 0.0 if rates is None else rates.scale
        sigma[f"{SIGMA_PREFIX}{axis}_m"] = (
            TRACKING_M + np.abs(plane[f"{axis}_m"].to_numpy(dtype=float)) * scale
        )
    return sigma, "tracking and scale terms only (camera position unknown)"


def _velocity_window(t) -> int:
    """Samples of the derivative's window: :data:`VELOCITY_WINDOW_S` of footage, odd, at least 9.

    The derivative module's default of 9 samples is 0.15 s at 60 fps; a
    close-up at 960 fps would differentiate over 9 ms and scatter sixteen
    times more, so the window is kept in seconds.
    """
    step = float(np.median(np.diff(t))) if len(t) > 1 else 0.0
    window = round(VELOCITY_WINDOW_S / step) if step > 0 else 9
    window = max(9, window)
    window = min(window, len(t) if len(t) % 2 else len(t) - 1)
    return window if window % 2 else window - 1


def _add_velocities(table, axes) -> None:
    from .derivatives import savgol_derivative
    from .error_model import TRACKING_M

    t = table["t_s"].to_numpy()
    window = _velocity_window(t)
    velocity = {}
    for axis in axes:
        x = table[f"{axis}_m"].to_numpy()
        sigma = table[f"{SIGMA_PREFIX}{axis}_m"].to_numpy()
        # the tracking term scatters from frame to frame; the camera's terms (distortion, depth, scale)
        # shift neighbouring frames alike: propagated as independent they would give metres per second
        tracking = np.minimum(sigma, TRACKING_M)
        v, s_tracking = savgol_derivative(t, x, tracking, window=window)
        _, s_camera = savgol_derivative(t, x, sigma - tracking, window=window, correlation="full")
        velocity[axis] = (v, np.hypot(s_tracking, s_camera))
    for axis, (v, s) in velocity.items():
        table[f"v{axis}_m_s"] = v
        table[f"{SIGMA_PREFIX}v{axis}_m_s"] = s
    if axes[0] == "x":
        (vx, sx), (vz, sz) = velocity["x"], velocity["z"]
        speed = np.hypot(vx, vz)
        safe = np.where(speed > 0, speed, np.nan)
        table["speed_m_s"] = speed  # in the camera's plane: an xz camera does not see v_y
        table[f"{SIGMA_PREFIX}speed_m_s"] = np.hypot(vx * sx, vz * sz) / safe
        table["velocity_angle_deg"] = np.degrees(np.arctan2(vz, vx))
        table[f"{SIGMA_PREFIX}velocity_angle_deg"] = np.degrees(np.hypot(vx * sz, vz * sx) / safe**2)


def check_observed(observed) -> list[Observed]:
    """``observed`` as a list of :class:`Observed` (None: none; one: a list of one)."""
    if observed is None:
        return []
    if isinstance(observed, Observed):
        return [observed]
    items = list(observed)
    for item in items:
        if not isinstance(item, Observed):
            raise ValueError(
                f"observed: {type(item).__name__} is not an Observed (ringwing.experiment.Observed."
                "from_table, from_plane, from_track or read_csv make one)"
            )
    return items


def observed_table(observed):
    """The observed flight as a DataFrame (``t_s`` and quantities), checked.

    Raises
    ------
    ValueError
        Not a table, no ``t_s``, non-finite or decreasing times.
    """
    import pandas as pd

    table = getattr(observed, "data", observed)
    if isinstance(table, dict):
        table = pd.DataFrame(table)
    if not isinstance(table, pd.DataFrame):
        raise ValueError(f"observed: a table (DataFrame) with t_s is required, got {type(observed).__name__}")
    if "t_s" not in table.columns:
        raise ValueError(f"observed: needs a 't_s' column (s since launch); it has {list(table.columns)}")
    t = table["t_s"].to_numpy(dtype=float)
    if t.size == 0 or not np.all(np.isfinite(t)) or np.any(np.diff(t) < 0):
        raise ValueError("observed: 't_s' must hold finite times that do not decrease")
    return table


__all__ = ["OBSERVED_COLUMNS", "Observed", "check_observed", "observed_table"]
