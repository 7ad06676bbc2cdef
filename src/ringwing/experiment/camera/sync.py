"""The time offset between two unsynchronised cameras, from their two tracks of the same object.

Camera B's clock reads ``t_A + offset`` at the moment camera A's reads ``t_A``.  At the right
offset, B's track interpolated at ``t_A + offset`` (a cubic spline through B's measured pixels,
used only between two neighbouring samples at most 1.5 of B's frame intervals apart: nothing is
bridged over a gap) meets A's pixel on the same 3-D point, and the triangulation's reprojection
residual is as small as the pixel noise; elsewhere the object has moved and the two rays miss
each other.  :func:`find_time_offset` scans the offsets at a quarter of the shorter frame
interval over every offset that leaves ``min_common`` common samples, then refines the best with
Brent's method on the mean squared residual (``scipy.optimize.minimize_scalar``, bounded), to a
fraction of a frame.

Its uncertainty is the curvature of chi^2(offset) = sum of the squared residuals over sigma_px^2
at the minimum: sigma = sqrt(2 / chi2''), the usual one-parameter least-squares width.  A motion
along the epipolar lines (horizontal motion for a horizontal baseline) does not change the
residual, and such a track cannot give the offset: the curvature is then near zero and the
result says so.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .stereo import StereoModel, reproject, triangulate_points
from .tracks import PixelTrack

#: Fewest common samples an offset must leave to be scanned.
MIN_COMMON = 5
#: Interpolation of B only between samples at most this many of B's frame intervals apart.
MAX_GAP_INTERVALS = 1.5


def frame_interval_s(track: PixelTrack) -> float:
    """The median time between the track's samples, s."""
    return float(np.median(np.diff(np.asarray(track.t_s, dtype=float))))


class Interpolant:
    """A track's pixels as a function of its own time, built once (see the module for the rule)."""

    def __init__(self, track: PixelTrack):
        from scipy.interpolate import CubicSpline

        self.times = np.asarray(track.t_s, dtype=float)
        self.pixels = track.pixels
        self.limit = MAX_GAP_INTERVALS * frame_interval_s(track) * (1 + 1e-9)
        self.spline = CubicSpline(self.times, self.pixels, axis=0) if self.times.size >= 4 else None

    def __call__(self, t) -> tuple[np.ndarray, np.ndarray]:
        """Pixels (OpenCV's convention) at times ``t``, NaN where not allowed, and where allowed."""
        times, t = self.times, np.asarray(t, dtype=float)
        i = np.searchsorted(times, t, side="right")
        inside = ((i > 0) & (i < times.size)) | (t == times[-1])
        i = np.clip(i, 1, times.size - 1)
        valid = inside & (times[i] - times[i - 1] <= self.limit)
        pixels = np.full((t.size, 2), np.nan)
        if valid.any():
            at = t[valid]
            if self.spline is not None:
                pixels[valid] = self.spline(at)
            else:
                pixels[valid] = np.stack([np.interp(at, times, self.pixels[:, k]) for k in range(2)], axis=1)
        return pixels, valid


def interpolate(track: PixelTrack, t) -> tuple[np.ndarray, np.ndarray]:
    """The track's pixels (OpenCV's convention) at times ``t`` (its own clock), and where allowed."""
    return Interpolant(track)(t)


def common_samples(a: PixelTrack, b: PixelTrack, offset_s: float, b_at: Interpolant | None = None):
    """A's sample indices with B's interpolated pixels at ``t_A + offset``."""
    pixels, valid = (b_at or Interpolant(b))(np.asarray(a.t_s, dtype=float) + offset_s)
    index = np.flatnonzero(valid)
    return index, pixels[index]


def _squared_residuals(stereo: StereoModel, left: np.ndarray, right: np.ndarray) -> np.ndarray:
    points, u1, u2 = triangulate_points(stereo, left, right)
    p1, p2 = stereo.projections()
    return np.sum((reproject(p1, points) - u1) ** 2, axis=1) + np.sum(
        (reproject(p2, points) - u2) ** 2, axis=1
    )


def mean_squared_residual(
    stereo: StereoModel,
    a: PixelTrack,
    b: PixelTrack,
    offset_s: float,
    min_common: int = MIN_COMMON,
    b_at: Interpolant | None = None,
) -> tuple[float, int]:
    """Mean over the common samples of the squared reprojection distances of both cameras, px^2."""
    index, b_pixels = common_samples(a, b, offset_s, b_at)
    if index.size < min_common:
        return math.inf, int(index.size)
    return float(np.mean(_squared_residuals(stereo, a.pixels[index], b_pixels))), int(index.size)


@dataclass(frozen=True)
class TimeOffset:
    """The offset found: B's clock minus A's, with its uncertainty and what it rests on.

    Attributes
    ----------
    offset_s, sigma_s : float
        ``sigma_s`` is NaN where the residual does not curve (the offset is not determined).
    residual_px : float
        RMS reprojection distance per camera at the offset.
    n_common : int
    frames : float
        ``offset_s`` in A's frame intervals.
    runner_up_s, runner_up_ratio : float
        The best other local minimum of the scan (more than two frames away) and its mean squared
        residual over the best one's (near 1: two offsets fit about equally well).
    """

    offset_s: float
    sigma_s: float
    residual_px: float
    n_common: int
    frames: float
    runner_up_s: float
    runner_up_ratio: float


def _span(a: PixelTrack, b: PixelTrack) -> tuple[float, float]:
    return float(b.t_s[0] - a.t_s[-1]), float(b.t_s[-1] - a.t_s[0])


def check_common_time(a: PixelTrack, b: PixelTrack, offset_s: float, min_common: int = MIN_COMMON) -> None:
    """Raise if B interpolated at A's times plus ``offset_s`` leaves fewer than ``min_common`` samples."""
    index, _ = common_samples(a, b, offset_s)
    if index.size < min_common:
        raise ValueError(
            f"tracks: {a.source} ({a.t_s[0]:.4f} to {a.t_s[-1]:.4f} s) and {b.source} ({b.t_s[0]:.4f} to "
            f"{b.t_s[-1]:.4f} s) have {index.size} common samples at a time offset of {offset_s:.6g} s; "
            f"triangulation needs at least {min_common} moments both cameras saw"
        )


def _undistorted(stereo: StereoModel, a: PixelTrack, b: PixelTrack):
    """Both tracks undistorted and a pair without distortion that sees them as the real one sees the
    measured tracks (the scan then triangulates without undistorting at every offset)."""
    from dataclasses import replace

    from .intrinsics import ideal_pixels
    from .tracks import TRACKER_MINUS_OPENCV_PX

    ideal = []
    for track, model in ((a, stereo.left), (b, stereo.right)):
        xy = ideal_pixels(model, track.pixels) + TRACKER_MINUS_OPENCV_PX
        ideal.append(replace(track, x_px=xy[:, 0], y_px=xy[:, 1]))
    pinhole = replace(
        stereo,
        left=replace(stereo.left, distortion=np.zeros(5)),
        right=replace(stereo.right, distortion=np.zeros(5)),
    )
    return pinhole, ideal[0], ideal[1]


def find_time_offset(
    stereo: StereoModel,
    a: PixelTrack,
    b: PixelTrack,
    *,
    search_s=None,
    sigma_px: float = 0.5,
    min_common: int = MIN_COMMON,
) -> TimeOffset:
    """B's clock minus A's from the two tracks (module docstring).

    Parameters
    ----------
    stereo : StereoModel
        A is the left camera, B the right.
    a, b : PixelTrack
        Measured (distorted) pixels.
    search_s : (float, float), optional
        The offsets to scan (default: every offset that leaves ``min_common`` common samples).
    sigma_px : float
        Pixel uncertainty for the offset's uncertainty.

    Raises
    ------
    ValueError
        If no offset in the range leaves ``min_common`` common samples.
    """
    from scipy.optimize import minimize_scalar

    stereo, a, b = _undistorted(stereo, a, b)  # once, not at every offset scanned
    step = 0.25 * min(frame_interval_s(a), frame_interval_s(b))
    low, high = _span(a, b) if search_s is None else (float(search_s[0]), float(search_s[1]))
    if not (math.isfinite(low) and math.isfinite(high) and low <= high):
        raise ValueError(f"search: [{low}, {high}] s is not a range of offsets")
    grid = np.arange(low, high + 0.5 * step, step)
    b_at = Interpolant(b)  # B's spline once for the whole scan
    costs = np.array([mean_squared_residual(stereo, a, b, d, min_common, b_at)[0] for d in grid])
    if not np.isfinite(costs).any():
        full = _span(a, b)
        raise ValueError(
            f"tracks: {a.source} ({a.t_s[0]:.4f} to {a.t_s[-1]:.4f} s) and {b.source} ({b.t_s[0]:.4f} to "
            f"{b.t_s[-1]:.4f} s) have no common time: no offset in [{low:.4f}, {high:.4f}] s leaves "
            f"{min_common} samples both cameras saw (offsets with any overlap: [{full[0]:.4f}, "
            f"{full[1]:.4f}] s)"
        )
    best = int(np.nanargmin(costs))
    refined = minimize_scalar(
        lambda d: mean_squared_residual(stereo, a, b, d, min_common, b_at)[0],
        bounds=(grid[best] - step, grid[best] + step),
        method="bounded",
        options={"xatol": 1e-7 * step * 4},
    )
    offset = float(refined.x) if refined.fun <= costs[best] else float(grid[best])
    cost, n = mean_squared_residual(stereo, a, b, offset, min_common, b_at)

    def chi2(d):
        index, b_pixels = common_samples(a, b, d, b_at)
        index_0, _ = common_samples(a, b, offset, b_at)
        keep = np.isin(index, index_0)  # the same samples on both sides of the minimum
        return float(np.sum(_squared_residuals(stereo, a.pixels[index[keep]], b_pixels[keep]))) / sigma_px**2

    h = 0.1 * step
    curvature = (chi2(offset + h) - 2 * chi2(offset) + chi2(offset - h)) / h**2
    sigma = math.sqrt(2.0 / curvature) if curvature > 0 else math.nan
    far = np.abs(grid - offset) > 2 * max(frame_interval_s(a), frame_interval_s(b))
    local = np.zeros(grid.size, dtype=bool)
    local[1:-1] = (costs[1:-1] <= costs[:-2]) & (costs[1:-1] <= costs[2:])
    candidates = np.flatnonzero(far & local & np.isfinite(costs))
    if candidates.size:
        second = candidates[np.argmin(costs[candidates])]
        runner_up, ratio = float(grid[second]), float(costs[second] / cost) if cost > 0 else math.inf
    else:
        runner_up, ratio = math.nan, math.nan
    return TimeOffset(offset, sigma, math.sqrt(cost / 2), n, offset / frame_interval_s(a), runner_up, ratio)


@dataclass(frozen=True)
class TriangulatedTrack:
    """A's samples that B also saw, in 3-D (the left camera's frame), on A's clock.

    Attributes
    ----------
    frame, t_s : ndarray
        A's frame numbers and times.
    points_m, covariance_m2, residual_px : ndarray
        As :class:`~.stereo.Triangulated`.
    time_offset_s : float
        B's clock minus A's, as used.
    """

    frame: np.ndarray
    t_s: np.ndarray
    points_m: np.ndarray
    covariance_m2: np.ndarray
    residual_px: np.ndarray
    time_offset_s: float
    coordinates: str = "left camera"

    def in_world(self, pose, t0_s: float = 0.0) -> TriangulatedTrack:
        """The points in the world frame of the left camera's ``pose`` (:func:`~.intrinsics.solve_pose`),
        and the times since ``t0_s`` (the launch's time on A's clock)."""
        points, covariance = pose.to_world(self.points_m, self.covariance_m2)
        return TriangulatedTrack(
            self.frame, self.t_s - t0_s, points, covariance, self.residual_px, self.time_offset_s, "world"
        )

    @property
    def sigma_m(self) -> np.ndarray:
        """sqrt(trace Sigma) of each point, m."""
        return np.sqrt(np.trace(self.covariance_m2, axis1=1, axis2=2))

    def to_dict(self) -> dict:
        """The JSON of ``ringwing triangulate``."""
        x, y, z = self.points_m.T
        return {
            "frame": [int(f) for f in self.frame],
            "t_s": [float(v) for v in self.t_s],
            "x_m": [float(v) for v in x],
            "y_m": [float(v) for v in y],
            "z_m": [float(v) for v in z],
            "sigma_m": [float(v) for v in self.sigma_m],
            "covariance_m2": [c.tolist() for c in self.covariance_m2],
            "residual_px": [float(v) for v in self.residual_px],
            "time_offset_s": float(self.time_offset_s),
            "coordinates": self.coordinates,
        }

    def rows(self):
        """CSV header and rows: frame, t_s, x/y/z, sigma_m, sigma_x/y/z (the covariance's diagonal, as
        ``ringwing compare`` reads launch-frame tables), the six covariance terms and the residual."""
        pairs = {"xx": (0, 0), "xy": (0, 1), "xz": (0, 2), "yy": (1, 1), "yz": (1, 2), "zz": (2, 2)}
        header = (
            "frame",
            "t_s",
            "x_m",
            "y_m",
            "z_m",
            "sigma_m",
            "sigma_x_m",
            "sigma_y_m",
            "sigma_z_m",
            *(f"cov_{name}_m2" for name in pairs),
            "residual_px",
        )
        marginal = np.sqrt(np.diagonal(self.covariance_m2, axis1=1, axis2=2))
        rows = [
            (
                int(f),
                float(t),
                *map(float, p),
                float(s),
                *map(float, m),
                *(float(c[i, j]) for i, j in pairs.values()),
                float(r),
            )
            for f, t, p, s, m, c, r in zip(
                self.frame,
                self.t_s,
                self.points_m,
                self.sigma_m,
                marginal,
                self.covariance_m2,
                self.residual_px,
                strict=True,
            )
        ]
        return header, rows


def triangulate_tracks(
    stereo: StereoModel,
    a: PixelTrack,
    b: PixelTrack,
    offset_s: float,
    sigma_px=(0.5, 0.5),
    min_common: int = MIN_COMMON,
) -> TriangulatedTrack:
    """A's samples with B interpolated at ``t_A + offset_s``, triangulated with their covariances.

    Raises
    ------
    ValueError
        Fewer than ``min_common`` common samples (no common time).
    """
    from .stereo import triangulate

    check_common_time(a, b, offset_s, min_common)
    index, b_pixels = common_samples(a, b, offset_s)
    result = triangulate(stereo, a.pixels[index], b_pixels, sigma_px)
    return TriangulatedTrack(
        np.asarray(a.frame)[index],
        np.asarray(a.t_s, dtype=float)[index],
        result.points_m,
        result.covariance_m2,
        result.residual_px,
        float(offset_s),
    )
