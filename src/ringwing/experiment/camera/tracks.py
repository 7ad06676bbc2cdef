"""Pixel tracks: one camera's measured image positions, read from the files the tracker writes.

Two sources, both in pixels (x right, y down) as Tracker counts them: the image's top-left corner
is (0, 0), so the centre of the top-left pixel is (0.5, 0.5) (docs/video.md, 'Conventions').  OpenCV
puts that centre at (0, 0) (its calibration's principal point and every function here count so):
:attr:`PixelTrack.pixels` gives the positions in OpenCV's convention, the file's minus 0.5 px.

* a ``ringwing track-video --csv`` file (``frame, t_s, x_px, y_px, status, ...``): the rows whose
  ``status`` is ``found`` (bridged frames are the tracker's estimates, not measurements);
* a Tracker project (``.trk``/``.trz``): a point-mass track's marks, turned back into the pixels
  Tracker stored (``CoordSystem.to_image`` of its world positions in the project's unit), at the
  times Tracker shows; the panel's ``width``/``height`` give the image size.

:func:`undistort` maps a track through a camera's calibration (``undistortPoints`` with P = K).
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

from ..tables import csv_table, read_text
from .intrinsics import CameraModel, undistort_points

#: Tracker's (and ``track-video``'s) pixel coordinates minus OpenCV's: half a pixel.
TRACKER_MINUS_OPENCV_PX = 0.5


@dataclass(frozen=True)
class PixelTrack:
    """One camera's measured pixels over time.

    Attributes
    ----------
    name, source : str
    frame : ndarray of int
        Video frame numbers (-1 where the file has none).
    t_s : ndarray
        The camera's own clock, s, increasing.
    x_px, y_px : ndarray
    image_size : (int, int) or None
        Where the file records it.
    """

    name: str
    source: str
    frame: np.ndarray
    t_s: np.ndarray
    x_px: np.ndarray
    y_px: np.ndarray
    image_size: tuple | None = None

    def __post_init__(self):
        n = len(self.t_s)
        for column in ("frame", "x_px", "y_px"):
            if len(getattr(self, column)) != n:
                raise ValueError(
                    f"{self.source}: {column} has {len(getattr(self, column))} values for {n} times"
                )
        t = np.asarray(self.t_s, dtype=float)
        if n and (not np.all(np.isfinite(t)) or np.any(np.diff(t) <= 0)):
            raise ValueError(f"{self.source}: the times t_s must be finite and increase")
        for column in ("x_px", "y_px"):
            values = np.asarray(getattr(self, column), dtype=float)
            if not np.all(np.isfinite(values)):
                raise ValueError(f"{self.source}: {column} must be finite on every measured row")

    @property
    def pixels(self) -> np.ndarray:
        """(n, 2) positions in OpenCV's convention (pixel centres at whole numbers): the file's - 0.5."""
        xy = np.stack([np.asarray(self.x_px, dtype=float), np.asarray(self.y_px, dtype=float)], axis=1)
        return xy - TRACKER_MINUS_OPENCV_PX

    def check_calibration(self, model: CameraModel, what: str) -> None:
        """Refuse a calibration for another image size (the file's size, or pixels outside the image)."""
        if self.image_size is not None:
            model.check_image_size(self.image_size, f"{self.source}")
            return
        width, height = model.image_size
        outside = (self.x_px < 0) | (self.x_px > width) | (self.y_px < 0) | (self.y_px > height)
        if np.any(outside):
            i = int(np.argmax(outside))
            raise ValueError(
                f"{self.source}: the pixel ({self.x_px[i]:.1f}, {self.y_px[i]:.1f}) at t = "
                f"{self.t_s[i]:.4f} s lies outside the {width}x{height} px image of the {what} calibration: "
                "a calibration for another image size?"
            )


def _frames(frame: np.ndarray, path, lines) -> np.ndarray:
    """Frame numbers as integers (-1 where missing); a number that is not a frame is an error."""
    known = np.isfinite(frame)
    bad = known & ((frame < 0) | (frame > 1e9) | (frame != np.round(frame)))
    if bad.any():
        row = int(np.argmax(bad))
        raise ValueError(
            f"{path}: line {lines[row]}, column 'frame': {float(frame[row])!r} is not a frame number "
            "(an integer 0 to 1,000,000,000)"
        )
    return np.where(known, frame, -1).astype(int)


def _from_csv(path: Path) -> PixelTrack:
    import pandas as pd

    text = read_text(path, "a pixel track")
    table, lines = csv_table(text, path, "a CSV track")
    missing = [c for c in ("t_s", "x_px", "y_px") if c not in table.columns]
    if missing:
        raise ValueError(
            f"{path}: no {', '.join(missing)} column; a pixel track is the CSV of ringwing track-video "
            f"(frame, t_s, x_px, y_px, status) or a Tracker .trk (its columns: "
            f"{', '.join(map(str, table.columns))})"
        )
    for column in ("frame", "t_s", "x_px", "y_px"):
        if column in table.columns:
            values = pd.to_numeric(table[column], errors="coerce")
            bad = values.isna() & table[column].notna()
            if bad.any():
                row = int(np.argmax(bad.to_numpy()))
                cell = table[column].iloc[row]
                raise ValueError(f"{path}: line {lines[row]}, column {column!r}: {cell!r} is not a number")
            table[column] = values
    if "status" in table.columns:
        measured = (table["status"] == "found").to_numpy()
    else:
        measured = (np.isfinite(table["x_px"]) & np.isfinite(table["y_px"])).to_numpy()
    table, lines = table[measured], lines[measured]
    _check_rows(table, path, lines)
    frame = table["frame"].to_numpy(dtype=float) if "frame" in table.columns else np.full(len(table), -1.0)
    return PixelTrack(
        path.stem,
        str(path),
        _frames(frame, path, lines),
        table["t_s"].to_numpy(dtype=float),
        table["x_px"].to_numpy(dtype=float),
        table["y_px"].to_numpy(dtype=float),
    )


def _check_rows(table, path, lines) -> None:
    """The measured rows' times finite and increasing, pixels finite: else the first bad row's line."""
    t = table["t_s"].to_numpy(dtype=float)
    for column in ("t_s", "x_px", "y_px"):
        values = table[column].to_numpy(dtype=float)
        if not np.all(np.isfinite(values)):
            row = int(np.argmax(~np.isfinite(values)))
            shown = "an empty cell" if np.isnan(values[row]) else repr(float(values[row]))
            raise ValueError(f"{path}: line {lines[row]}, column {column!r}: {shown} is not a finite number")
    steps = np.diff(t)
    if np.any(steps <= 0):
        row = int(np.argmax(steps <= 0)) + 1
        raise ValueError(
            f"{path}: line {lines[row]}, column 't_s': {float(t[row])!r} s does not increase (line "
            f"{lines[row - 1]} has {float(t[row - 1])!r} s); the times of the measured rows must increase"
        )


def _from_tracker(path: Path, name: str | None, trk: str | None = None) -> PixelTrack:
    from ..tracker import read_trk, read_trz
    from ..units import length_factor

    # pixels are what is wanted here: a project without a calibration is read as it is
    if path.suffix.lower() in (".trz", ".zip"):
        project = read_trz(path, trk=trk, uncalibrated="pixels")
    else:
        project = read_trk(path, uncalibrated="pixels")
    track = project.track(name)
    data = track.data
    if data["frame"].isna().any():
        raise ValueError(f"{project.source}: track {track.name!r} has marks without a frame number")
    frames = data["frame"].to_numpy(dtype=int)
    factor = length_factor(project.length_unit)
    x_px, y_px = project.coords.to_image(
        frames, data["x_m"].to_numpy() / factor, data["y_m"].to_numpy() / factor
    )
    return PixelTrack(
        track.name,
        project.source,
        frames,
        data["t_s"].to_numpy(dtype=float),
        np.asarray(x_px, dtype=float),
        np.asarray(y_px, dtype=float),
        project.extra.get("image_size_px"),
    )


def read_pixel_track(path, *, track: str | None = None, trk: str | None = None) -> PixelTrack:
    """A pixel track from a ``track-video`` CSV or a Tracker ``.trk``/``.trz`` (module docstring).

    ``track`` names the Tracker track of a project with several, ``trk`` the project of a ``.trz``
    with several (:func:`~ringwing.experiment.tracker.read_trz`).

    Raises
    ------
    ValueError
        A missing file, a CSV without ``t_s``, ``x_px``, ``y_px``, a project with several tracks and
        none named, or fewer than 2 measured rows.
    """
    path = Path(path)
    if not path.exists():
        raise ValueError(f"{path}: no such file")
    if path.is_dir():
        raise ValueError(f"{path}: is a folder; give a track file")
    if path.suffix.lower() in (".trk", ".trz", ".zip"):
        result = _from_tracker(path, track, trk)
    else:
        result = _from_csv(path)
    if len(result.t_s) < 2:
        raise ValueError(f"{path}: {len(result.t_s)} measured position(s); a track needs at least 2")
    return result


def undistort(track: PixelTrack, model: CameraModel) -> PixelTrack:
    """The track as an ideal pinhole camera with the same camera matrix sees it (image size checked)."""
    track.check_calibration(model, "camera")
    shift = TRACKER_MINUS_OPENCV_PX
    x, y = undistort_points(model, np.asarray(track.x_px) - shift, np.asarray(track.y_px) - shift)
    return replace(track, x_px=x + shift, y_px=y + shift)


def read_world_points(path) -> tuple[np.ndarray, np.ndarray]:
    """Known world points and where one camera sees them: a CSV of ``x_m, y_m, z_m, x_px, y_px``.

    For :func:`~.intrinsics.solve_pose` (the launcher, marks on the floor...).  The pixels are
    Tracker's, as the tracks' (module docstring); returned in OpenCV's convention (minus 0.5 px).

    Raises
    ------
    ValueError
        A missing column, a non-numeric cell, or fewer than 4 points.
    """
    import pandas as pd

    path = Path(path)
    if not path.is_file():
        raise ValueError(f"{path}: no such file")
    text = read_text(path, "a table of known points")
    table, lines = csv_table(text, path, "a CSV table")
    columns = ("x_m", "y_m", "z_m", "x_px", "y_px")
    missing = [c for c in columns if c not in table.columns]
    if missing:
        raise ValueError(
            f"{path}: no {', '.join(missing)} column; known points need x_m, y_m, z_m (world) and "
            "x_px, y_px (the left camera's pixels)"
        )
    values = table[list(columns)].apply(pd.to_numeric, errors="coerce").to_numpy(dtype=float)
    if not np.all(np.isfinite(values)):
        row, col = np.argwhere(~np.isfinite(values))[0]
        cell = table[columns[col]].iloc[row]
        shown = "an empty cell" if isinstance(cell, float) and np.isnan(cell) else repr(cell)
        where = f"{path}: line {lines[row]}, column {columns[col]!r}"
        raise ValueError(f"{where}: {shown} is not a finite number")
    if values.shape[0] < 4:
        raise ValueError(f"{path}: {values.shape[0]} known points; the camera's pose needs at least 4")
    return values[:, :3], values[:, 3:] - TRACKER_MINUS_OPENCV_PX
