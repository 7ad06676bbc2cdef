"""Launch values from footage (section 'Detailed Results for a single Launch').

"As the parameters change rapidly after launch, only the first five frames of each video are
used.  From those frames the median as well as the standard deviation ... are computed using the
Student's t-distribution ... Additionally, a systematic uncertainty is estimated for each camera."

* :func:`first_frames_value`: the median of the first ``n`` per-frame values, the Student-t
  uncertainty ``t_{(1+c)/2, n-1} s / sqrt(n)`` (s the sample standard deviation, confidence c =
  68.27 % by default: one sigma) and the systematic uncertainty given.
* :func:`launch_values`: speed and launch angle of one observation from its first frames: per-frame
  velocities are the differences of consecutive marked frames (value i from frames i and i+1, so
  n values use n+1 frames), speed ``|v|`` in the plane and angle ``atan2(v_z, v_x)``.  Systematic
  uncertainties default to the camera's scale rates (R_scale of tab:ErrorRatesR): a scale error
  changes a speed in proportion, ``sys_v = R_scale,x |v|`` (the larger of the two axes' rates),
  and tilts the angle by at most ``sin a cos a (R_scale,x + R_scale,z)``; the paper does not say
  how it estimated its systematic uncertainties, so pass your own where you know better.
* :func:`rotation_frequency`: the spin from frame numbers of successive passes of a marker line.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..errors import InputError

#: One sigma.
ONE_SIGMA = 0.6826894921370859


@dataclass(frozen=True)
class LaunchValue:
    """A launch value from one camera: ``value +- stat +- sys`` (``unit``), from ``n`` frames."""

    value: float
    stat: float
    sys: float
    n: int
    unit: str = ""
    source: str = ""


def student_t_uncertainty(values, confidence: float = ONE_SIGMA) -> float:
    """``t_{(1+confidence)/2, n-1} * s / sqrt(n)`` of ``n >= 2`` values."""
    from scipy.stats import t as student

    values = np.asarray(values, dtype=float)
    if values.size < 2:
        raise ValueError(f"the Student-t uncertainty needs at least 2 values, got {values.size}")
    if not 0 < confidence < 1:
        raise ValueError(f"confidence: {confidence!r} must lie strictly between 0 and 1")
    quantile = student.ppf(0.5 * (1 + confidence), values.size - 1)
    return float(quantile * values.std(ddof=1) / math.sqrt(values.size))


def first_frames_value(values, *, n: int = 5, systematic: float = 0.0, confidence: float = ONE_SIGMA,
                       unit: str = "", source: str = "") -> LaunchValue:
    """Median, Student-t and systematic uncertainty of the first ``n`` per-frame values.

    Raises
    ------
    ValueError
        If fewer than ``n`` values are given, ``n < 2``, or a value is not finite.
    """
    if isinstance(n, bool) or not isinstance(n, int) or n < 2:
        raise InputError("n", f"{n!r} is not allowed; it must be an integer >= 2 (frames)")
    values = np.asarray(values, dtype=float)
    if values.size < n:
        raise ValueError(f"{source or 'values'}: {values.size} values for the first n={n} frames")
    first = values[:n]
    if not np.all(np.isfinite(first)):
        raise ValueError(f"{source or 'values'}: the first {n} values must be finite, got {first.tolist()}")
    if not (math.isfinite(systematic) and systematic >= 0):
        raise ValueError(f"systematic: {systematic!r} must be a finite number >= 0")
    return LaunchValue(float(np.median(first)), student_t_uncertainty(first, confidence), float(systematic),
                       n, unit, source)


def launch_values(plane_data, camera, *, n: int = 5, speed_factor=1.0,
                  systematic_speed_m_s: float | None = None, systematic_angle_deg: float | None = None,
                  confidence: float = ONE_SIGMA) -> dict:
    """Launch speed and angle from the first ``n`` frames of an xz camera.

    Parameters
    ----------
    plane_data : pandas.DataFrame
        ``t_s``, ``x_m``, ``z_m`` in time order
        (:meth:`~ringwing.experiment.Observation.plane_data`, corrected or not).
    camera : Camera
        An xz camera; its scale rates give the default systematic uncertainties.
    n : int
        Frames (values) used; the paper uses 5.
    speed_factor : float or array
        Factor applied to the per-frame velocities, e.g. the close-up correction
        (:func:`~ringwing.experiment.corrections.close_up_velocity_factor`), per value or one for all.
    systematic_speed_m_s, systematic_angle_deg : float, optional
        Override the default systematic uncertainties.

    Returns
    -------
    dict
        ``{"speed": LaunchValue (m/s), "angle": LaunchValue (deg)}``.
    """
    if camera.plane != "xz":
        raise ValueError(f"launch_values: {camera.name!r} films the {camera.plane} plane; speed and launch "
                         "angle need an xz camera")
    t = plane_data["t_s"].to_numpy(dtype=float)
    x, z = plane_data["x_m"].to_numpy(dtype=float), plane_data["z_m"].to_numpy(dtype=float)
    if t.size < n + 1:
        raise ValueError(f"launch_values: {camera.name!r} has {t.size} frames; n={n} values need {n + 1}")
    dt = np.diff(t[: n + 1])
    factor = np.broadcast_to(np.asarray(speed_factor, dtype=float), (t.size,))[:n]
    vx = np.diff(x[: n + 1]) / dt * factor
    vz = np.diff(z[: n + 1]) / dt * factor
    speed = np.hypot(vx, vz)
    angle = np.degrees(np.arctan2(vz, vx))
    value_speed, value_angle = float(np.median(speed)), float(np.median(angle))
    if systematic_speed_m_s is None or systematic_angle_deg is None:
        rx, rz = camera.rate("x").scale, camera.rate("z").scale
        a = math.radians(value_angle)
        if systematic_speed_m_s is None:
            systematic_speed_m_s = max(rx, rz) * value_speed
        if systematic_angle_deg is None:
            systematic_angle_deg = math.degrees(abs(math.sin(a) * math.cos(a)) * (rx + rz))
    return {
        "speed": first_frames_value(speed, n=n, systematic=systematic_speed_m_s, confidence=confidence,
                                    unit="m/s", source=camera.name),
        "angle": first_frames_value(angle, n=n, systematic=systematic_angle_deg, confidence=confidence,
                                    unit="deg", source=camera.name),
    }


def rotation_frequency(pass_frames, frame_rate_hz: float, *, passes_per_revolution: int = 1,
                       frame_uncertainty: float = 1 / math.sqrt(12)) -> LaunchValue:
    """Spin (Hz) from the frame numbers of successive passes of a marker line (slow-motion footage).

    The period in frames is the slope of a straight-line fit of frame number against pass index;
    the spin is ``frame_rate / (slope * passes_per_revolution)``.  Its uncertainty is the larger of
    the fit's standard error (with three or more passes) and the limit a pass's frame quantisation
    sets (each pass known to a frame: uniform, ``1/sqrt(12)`` frames), propagated to Hz.

    Parameters
    ----------
    pass_frames : sequence of int
        Frame numbers of successive passes (at least two), increasing.
    frame_rate_hz : float
        Capture frame rate (960 for the paper's S9 and S10).
    passes_per_revolution : int
        How often the marker passes per revolution (1 for one line seen from one side).

    Returns
    -------
    LaunchValue
        ``value`` in Hz, ``stat`` its uncertainty, ``sys`` 0 (the frame rate taken as exact).
    """
    frames = np.asarray(pass_frames, dtype=float)
    if frames.ndim != 1 or frames.size < 2 or not np.all(np.isfinite(frames)):
        raise ValueError(f"pass_frames: {list(pass_frames)!r} must be at least two finite frame numbers")
    if not np.all(np.diff(frames) > 0):
        raise ValueError(f"pass_frames: {frames.tolist()} must increase")
    if not (math.isfinite(frame_rate_hz) and frame_rate_hz > 0):
        raise ValueError(f"frame_rate_hz: {frame_rate_hz!r} must be a finite number > 0")
    if isinstance(passes_per_revolution, bool) or not isinstance(passes_per_revolution, int) \
            or passes_per_revolution < 1:
        raise ValueError(f"passes_per_revolution: {passes_per_revolution!r} must be an integer >= 1")
    k = np.arange(frames.size, dtype=float)
    spread = float(((k - k.mean()) ** 2).sum())
    slope = float(((k - k.mean()) * (frames - frames.mean())).sum() / spread)
    quantised = frame_uncertainty / math.sqrt(spread)
    if frames.size >= 3:
        residual = frames - (frames.mean() + slope * (k - k.mean()))
        fitted = math.sqrt(float((residual**2).sum()) / (frames.size - 2) / spread)
    else:
        fitted = 0.0
    sigma_slope = max(fitted, quantised)
    hz = frame_rate_hz / (slope * passes_per_revolution)
    return LaunchValue(hz, hz * sigma_slope / slope, 0.0, int(frames.size), "Hz", "marker passes")
