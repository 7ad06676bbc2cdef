"""The result of tracking a video: one row per frame, in pixels, with what the tracker knows of it."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from .follow import BRIDGED, FOUND


@dataclass(frozen=True)
class VideoTrack:
    """One object followed through a clip: a row per frame of the range searched.

    Attributes
    ----------
    frame : numpy.ndarray of int
        Video frame numbers (0 is the file's first frame, as Tracker numbers them).
    t_s : numpy.ndarray
        The frame's presentation time (s) from the file's first frame (:mod:`.reader`): for a
        constant frame rate ``frame / frame_rate_hz``, Tracker's times for a clip starting at frame 0.
    x_px, y_px : numpy.ndarray
        Image position (pixels, origin top left, x right, y down): the measured centroid where
        ``status`` is ``"found"``, the smoother's estimate where ``"bridged"``, NaN where
        ``"missing"``.
    status : numpy.ndarray of str
        ``"found"``, ``"bridged"`` or ``"missing"``.
    confidence : numpy.ndarray
        0 to 1 for found frames (see :mod:`.follow`), 0 otherwise.
    sigma_px : numpy.ndarray
        Standard deviation of a bridged position (px), NaN otherwise.
    area_px, brightness, clipped : numpy.ndarray
        The detection's pixel count, mean luma, and whether it touched the edge of the region.
    video : VideoInfo
        The video tracked.
    settings : dict
        Everything the tracker was given (range, region, background, thresholds, ...), and what
        the linking reported: ``ambiguous`` (two paths were equally plausible, see :mod:`.paths`)
        and ``rival_frames`` (the frames of the other one).
    candidates : dict
        Frame -> the candidates seen in it, ``(x_px, y_px, x0, y0, x1, y1, chosen)`` (for the
        overlay: the rejected ones beside the one the track took).
    windows : dict
        Frame -> the rectangle searched ``(x0, y0, x1, y1)`` (pixels).
    """

    frame: np.ndarray
    t_s: np.ndarray
    x_px: np.ndarray
    y_px: np.ndarray
    status: np.ndarray
    confidence: np.ndarray
    sigma_px: np.ndarray
    area_px: np.ndarray
    brightness: np.ndarray
    clipped: np.ndarray
    video: object
    settings: dict = field(default_factory=dict)
    candidates: dict = field(default_factory=dict, repr=False)
    windows: dict = field(default_factory=dict, repr=False)

    @classmethod
    def from_rows(cls, rows: list[dict], video, settings: dict, candidates=None, windows=None) -> VideoTrack:
        """Build from per-frame rows (:func:`~.verdict.rows_of` or :meth:`Follower.finish`); rows
        without ``t_s`` take ``frame / frame_rate_hz``."""
        columns = {name: np.array([row[name] for row in rows]) for name in rows[0]} if rows else {}
        frame = columns.get("frame", np.zeros(0, dtype=int)).astype(int)
        times = columns["t_s"].astype(float) if "t_s" in columns else frame / video.frame_rate_hz
        return cls(
            frame=frame,
            t_s=times,
            x_px=columns.get("x_px", np.zeros(0)).astype(float),
            y_px=columns.get("y_px", np.zeros(0)).astype(float),
            status=columns.get("status", np.zeros(0, dtype="<U7")).astype(str),
            confidence=columns.get("confidence", np.zeros(0)).astype(float),
            sigma_px=columns.get("sigma_px", np.zeros(0)).astype(float),
            area_px=columns.get("area_px", np.zeros(0, dtype=int)).astype(int),
            brightness=columns.get("brightness", np.zeros(0)).astype(float),
            clipped=columns.get("clipped", np.zeros(0, dtype=bool)).astype(bool),
            video=video,
            settings=dict(settings),
            candidates=dict(candidates or {}),
            windows=dict(windows or {}),
        )

    @property
    def ambiguous(self) -> bool:
        """Whether another path was as plausible as the one tracked (see :mod:`.paths`)."""
        return bool(self.settings.get("ambiguous", False))

    @property
    def found(self) -> np.ndarray:
        """Frames where the object was seen (``status == "found"``)."""
        return self.status == FOUND

    @property
    def bridged(self) -> np.ndarray:
        """Frames bridged by the motion model (hidden, or not told from noise)."""
        return self.status == BRIDGED

    def counts(self) -> dict:
        """How many frames are found, bridged and missing."""
        return {name: int((self.status == name).sum()) for name in ("found", "bridged", "missing")}

    def world(self, coords) -> tuple[np.ndarray, np.ndarray]:
        """World coordinates (m, x right, y up as Tracker shows them) through a metre ``CoordSystem``."""
        return coords.to_world(self.frame, self.x_px, self.y_px)

    def data(self, coords=None):
        """A DataFrame: ``frame, t_s, x_px, y_px, status, confidence, sigma_px, area_px, brightness,
        clipped``, and ``x_m, y_m`` with a calibration ``coords``."""
        import pandas as pd

        table = pd.DataFrame({
            "frame": self.frame, "t_s": self.t_s, "x_px": self.x_px, "y_px": self.y_px,
            "status": self.status, "confidence": self.confidence, "sigma_px": self.sigma_px,
            "area_px": self.area_px, "brightness": self.brightness, "clipped": self.clipped,
        })
        if coords is not None:
            table["x_m"], table["y_m"] = self.world(coords)
        return table

    def to_dict(self, coords=None) -> dict:
        """Plain lists for JSON: ``frame, t_s, x_px, y_px, found, status, confidence`` (+ ``x_m, y_m``).

        Unknown positions are ``None`` (JSON ``null``), never NaN.
        """
        out = {
            "frame": [int(f) for f in self.frame],
            "t_s": [float(t) for t in self.t_s],
            "x_px": _plain(self.x_px),
            "y_px": _plain(self.y_px),
            "found": [bool(f) for f in self.found],
            "status": [str(s) for s in self.status],
            "confidence": [round(float(c), 4) for c in self.confidence],
        }
        if coords is not None:
            x_m, y_m = self.world(coords)
            out["x_m"], out["y_m"] = _plain(x_m), _plain(y_m)
        return out

    def to_track(self, coords, *, name: str = "ring", statuses=(FOUND,)):
        """The frames of the given statuses as an experiment :class:`~ringwing.experiment.Track` (metres).

        Parameters
        ----------
        coords : CoordSystem
            Calibration in metres (:mod:`.calibration`).
        name : str
        statuses : tuple of str
            Which frames to include: found only by default, so that the launch values and
            corrections use measured positions only.
        """
        from ..track import build_track

        keep = np.isin(self.status, statuses)
        x_m, y_m = self.world(coords)
        return build_track(
            name,
            {"frame": self.frame[keep].astype(float), "t_s": self.t_s[keep], "x_m": x_m[keep],
             "y_m": y_m[keep]},
            source=self.video.path,
            locations=[f"frame {f}" for f in self.frame[keep]],
            provenance={"format": "video-tracker", "statuses": list(statuses), **self.settings},
        )


def _plain(values) -> list:
    return [None if not math.isfinite(v) else float(v) for v in np.asarray(values, dtype=float)]
