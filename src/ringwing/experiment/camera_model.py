"""A synthetic camera: a simulated 3-D flight filmed, tracked and saved as Tracker would.

:func:`film` samples a trajectory (``ringwing.simulate(...).data`` or any table with ``t_s``,
``x_m``, ``y_m``, ``z_m``, time since launch) at the camera's frame rate and projects each point
through the camera position onto its plane of measurement (the pinhole geometry that
eq:x_correction inverts, :func:`~ringwing.experiment.corrections.intercept_projection`).  A
close-up camera can track the ring's foremost edge, which changes side as the ring passes
(fig:intercept_theorem_near).  The result is an :class:`~ringwing.experiment.observation.Observation`
with the true positions beside it; :func:`write_trk` saves it as a Tracker project (pixels through
a Tracker coordinate system) and :func:`write_csv` as a plain track CSV.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .corrections import close_up_depth_offset, intercept_projection
from .observation import Calibration, Camera, Observation
from .track import build_track


@dataclass(frozen=True)
class Footage:
    """A filmed flight: what the camera saw and where the ring really was.

    Attributes
    ----------
    observation : Observation
        The camera's track (frames numbered from the video's start, times on the camera's clock).
    truth : pandas.DataFrame
        Per sample: ``frame``, ``t_s`` (since launch), the true ``x_m``, ``y_m``, ``z_m`` (the
        centre of mass) and the depth offset of the tracked point ``depth_offset_m``.
    """

    observation: Observation
    truth: object


def film(
    trajectory,
    camera: Camera,
    *,
    calibration: Calibration | None = None,
    time_offset_s: float = 0.0,
    t_start_s: float = 0.0,
    t_end_s: float | None = None,
    ring_diameter_m: float | None = None,
    flight_direction: int = 1,
    name: str | None = None,
) -> Footage:
    """Film a trajectory with a camera.

    Parameters
    ----------
    trajectory : pandas.DataFrame
        Columns ``t_s`` (since launch), ``x_m``, ``y_m``, ``z_m``; interpolated with a cubic spline.
    camera : Camera
        With ``position_m`` and ``distance_m``.
    calibration : Calibration, optional
        Where the track's (Tracker's) origin lies in the plane; default: at the launch-frame origin.
    time_offset_s : float
        The launch's time on the camera's clock (s): video frame n is at ``n / fps - time_offset_s``
        since launch.
    t_start_s, t_end_s : float
        Film the frames between these times since launch (default: the whole trajectory).
    ring_diameter_m : float, optional
        Track the ring's foremost edge (a close-up camera) instead of its centre.
    flight_direction : {+1, -1}
        Direction of flight along the plane's horizontal axis (for the edge that leads).
    name : str, optional
        Track name (default: ``"<camera> track"``).

    Raises
    ------
    ValueError
        For a trajectory without the columns, a camera without geometry, or no frame in the span.
    """
    import pandas as pd
    from scipy.interpolate import CubicSpline

    calibration = calibration or Calibration()
    for column in ("t_s", "x_m", "y_m", "z_m"):
        if column not in trajectory:
            raise ValueError(f"film: the trajectory has no {column!r} column (it needs t_s, x_m, y_m, z_m)")
    t = np.asarray(trajectory["t_s"], dtype=float)
    t_end_s = t[-1] if t_end_s is None else t_end_s
    if not (t[0] <= t_start_s < t_end_s <= t[-1]):
        raise ValueError(f"film: the span [{t_start_s}, {t_end_s}] s must lie inside the trajectory's "
                         f"[{t[0]}, {t[-1]}] s")
    fps = camera.frame_rate_hz
    delta_t_ms = 1000.0 / fps
    # the frames of the camera's clock whose time since launch lies in the span; times as Tracker
    # computes them (frame * delta_t / 1000, startframe 0, starttime 0) so that a written and read
    # project gives back exactly these times
    first = math.ceil((t_start_s + time_offset_s) * fps - 1e-9)
    last = math.floor((t_end_s + time_offset_s) * fps + 1e-9)
    frames = np.arange(max(first, 0), last + 1)
    t_clock = frames * delta_t_ms / 1000.0
    t_launch = t_clock - time_offset_s
    frames, t_clock, t_launch = (a[(t_launch >= t_start_s) & (t_launch <= t_end_s)] for a in
                                 (frames, t_clock, t_launch))
    if frames.size == 0:
        raise ValueError(f"film: no frame of {camera.name!r} falls in [{t_start_s}, {t_end_s}] s")
    true = {axis: CubicSpline(t, np.asarray(trajectory[f"{axis}_m"], dtype=float))(t_launch)
            for axis in ("x", "y", "z")}
    h, v = camera.axes
    depth = camera.depth_offset_m(true[camera.normal_axis])
    if ring_diameter_m is not None:
        # the edge's side follows the observed position, which is on the same side of the camera
        depth = close_up_depth_offset(true[h], camera, depth, ring_diameter_m, flight_direction)
    seen = {axis: intercept_projection(true[axis], camera.foot_m(axis), depth, camera.distance_m)
            for axis in (h, v)}
    origin, sign = calibration.origin_m, calibration.horizontal_sign
    track = build_track(
        name or f"{camera.name} track",
        {"frame": frames.astype(float), "t_s": t_clock, "x_m": sign * (seen[h] - origin[0]),
         "y_m": seen[v] - origin[1]},
        source=f"synthetic camera {camera.name}",
        locations=[f"frame {n}" for n in frames],
        provenance={"format": "synthetic", "camera": camera.name, "time_offset_s": time_offset_s,
                    "ring_diameter_m": ring_diameter_m},
    )
    observation = Observation(track, camera, calibration, time_offset_s)
    truth = pd.DataFrame({"frame": frames, "t_s": t_launch, "x_m": true["x"], "y_m": true["y"],
                          "z_m": true["z"], "depth_offset_m": depth})
    return Footage(observation, truth)


def tracker_coords(camera: Camera, calibration: Calibration, width_px: float, height_px: float,
                   field_width_m: float, angle_deg: float = 0.0):
    """A Tracker coordinate system for a synthetic camera: the image spans ``field_width_m`` of the plane.

    The origin is placed where the launch-frame point (camera foot, camera height) falls, i.e.
    the image centre looks at the camera's foot point on the plane.
    """
    from .tracker import CoordSystem

    scale = width_px / field_width_m
    h, v = camera.axes
    centre = (camera.foot_m(h), camera.foot_m(v))
    # the world origin (Tracker's) sits at -offset from the image centre
    ox = calibration.horizontal_sign * (centre[0] - calibration.origin_m[0])
    oy = centre[1] - calibration.origin_m[1]
    c, s = math.cos(math.radians(angle_deg)), math.sin(math.radians(angle_deg))
    x0 = width_px / 2 - scale * (c * ox - s * oy)
    y0 = height_px / 2 + scale * (s * ox + c * oy)
    return CoordSystem.fixed((x0, y0), angle_deg, scale)


def write_trk(footage: Footage, path, coords, *, width_px: float = 1920.0, height_px: float = 1080.0,
              description: str = ""):
    """Save a footage's track as a Tracker project (pixel positions through ``coords``, no video)."""
    from .tracker import write_trk as write

    obs = footage.observation
    data = obs.track.data
    frames = data["frame"].to_numpy(dtype=int)
    x_px, y_px = coords.to_image(frames, data["x_m"].to_numpy(), data["y_m"].to_numpy())
    return write(
        path,
        {obs.track.name: (frames, x_px, y_px)},
        coords=coords,
        delta_t_ms=1000.0 / obs.camera.frame_rate_hz,
        stepcount=int(frames[-1]) + 1,
        length_unit="m",
        width=width_px,
        height=height_px,
        description=description,
    )


def write_csv(footage: Footage, path):
    """Save a footage's track as a plain CSV (``frame,t_s,x_m,y_m``)."""
    from .tables import write_track_csv

    return write_track_csv(footage.observation.track, path)

