"""The observation error model of the appendix 'Error Approximation for the experimental Trajectory
Observation' (eq:ErrorPosition).

For one coordinate x of a camera (x_camera the camera's own coordinate along that axis, d_camera
its distance to the plane, Delta d the ring's depth offset from it):

    delta x = 1 cm                                                    tracking            (i)
            + |x - x_camera| R_dist                                   barrel distortion  (ii)
            + |x - x_camera| |Delta d| / d_camera (0.1 + R_rot)       drift and rotation (iv, v)
            + |x - x_ref| R_scale                                     scale              (iii)

with the rates of tab:ErrorRatesR (:class:`~ringwing.experiment.observation.ErrorRates`); 0.1 is
the 10 % uncertainty the paper puts on Delta d.  Deviations from the printed equation, all
documented in docs/experiment.md:

* the scale term uses |x - x_ref| (x_ref the calibration's origin, 0 by default) where the paper
  writes x_correct R_scale: a signed x would give a negative uncertainty for negative x and one that
  depends on where the origin was put;
* the text (item v) adds R_rot to R_scale while the equation multiplies it by |Delta d|/d_camera;
  ``rotation="drift"`` follows the equation (the default), ``rotation="scale"`` the text;
* the paper adds the terms linearly although it calls them independent; ``combine="quadrature"``
  adds them in quadrature instead.
"""

from __future__ import annotations

import numpy as np

from .._validation import show
from ..errors import InputError
from .observation import ErrorRates

#: The paper's tracking uncertainty, item (i): 1 cm for every coordinate.
TRACKING_M = 0.01
#: Relative uncertainty of Delta d, item (iv): 10 %.
DEPTH_FRACTION = 0.1


def position_uncertainty(
    coordinate,
    camera_coordinate: float,
    rates: ErrorRates,
    *,
    depth_offset_m=0.0,
    distance_m: float | None = None,
    tracking_m: float = TRACKING_M,
    depth_fraction: float = DEPTH_FRACTION,
    scale_reference_m: float = 0.0,
    rotation: str = "drift",
    combine: str = "linear",
) -> dict:
    """The terms of eq:ErrorPosition and their total for one coordinate (m).

    Parameters
    ----------
    coordinate : float or array
        The corrected coordinate, m.
    camera_coordinate : float
        The camera's coordinate along the same axis, m.
    rates : ErrorRates
        R_dist, R_scale, R_rot of this camera and coordinate.
    depth_offset_m : float or array
        Delta d, m (the drift term needs ``distance_m`` when it is not zero).
    distance_m : float, optional
        d_camera, m.
    tracking_m, depth_fraction : float
        The paper's 1 cm and 10 %.
    scale_reference_m : float
        x_ref of the scale term (the calibration origin).
    rotation : {"drift", "scale"}
        Where R_rot enters (the equation or item v of the text).
    combine : {"linear", "quadrature"}
        How the terms add up.

    Returns
    -------
    dict
        Arrays ``tracking``, ``distortion``, ``drift``, ``scale`` and ``total``, m.
    """
    if rotation not in ("drift", "scale"):
        raise ValueError(f"rotation: {rotation!r} is not allowed; choose 'drift' or 'scale'")
    if combine not in ("linear", "quadrature"):
        raise ValueError(f"combine: {combine!r} is not allowed; choose 'linear' or 'quadrature'")
    if not isinstance(rates, ErrorRates):
        raise ValueError(f"rates: expected ErrorRates, got {type(rates).__name__}")
    for name, number, low in (("tracking_m", tracking_m, 0.0), ("depth_fraction", depth_fraction, 0.0),
                              ("camera_coordinate", camera_coordinate, None),
                              ("scale_reference_m", scale_reference_m, None)):
        # a number, or one per sample (a camera whose coordinate follows the track, say)
        try:
            values = np.asarray(number, dtype=float)
        except (TypeError, ValueError):
            values = None
        good = (
            values is not None
            and not isinstance(number, bool | str)
            and bool(np.all(np.isfinite(values)))
            and (low is None or bool(np.all(values >= low)))
        )
        if not good:
            allowed = "a finite number" + ("" if low is None else " >= 0")
            raise InputError(name, f"{show(number)} is not allowed; {allowed}", value=number, allowed=allowed)
    if distance_m is not None and not (np.isfinite(distance_m) and distance_m > 0):
        raise InputError("distance_m", f"{distance_m!r} is not allowed; a finite distance > 0 m",
                         value=distance_m, allowed="a finite number > 0 m")
    x = np.asarray(coordinate, dtype=float)
    depth = np.abs(np.asarray(depth_offset_m, dtype=float))
    for name, values in (("coordinate", x), ("depth_offset_m", depth)):
        if not np.all(np.isfinite(values)):
            bad = float(np.ravel(values)[np.argmax(~np.isfinite(np.ravel(values)))])
            raise InputError(name, f"{bad!r} is not allowed; finite numbers (m) are required", value=bad,
                             allowed="finite numbers")
    if np.any(depth > 0) and not (distance_m and distance_m > 0):
        raise ValueError("distance_m: a depth offset needs the camera's distance to its plane (> 0 m)")
    with np.errstate(over="ignore", invalid="ignore"):  # 1e308 m: refused below, without a warning
        lever = np.abs(x - camera_coordinate)
        rot_drift = rates.rotation if rotation == "drift" else 0.0
        rot_scale = rates.rotation if rotation == "scale" else 0.0
        terms = {
            "tracking": np.full(x.shape, float(tracking_m)),
            "distortion": lever * rates.distortion,
            "drift": lever * depth / (distance_m or 1.0) * (depth_fraction + rot_drift) * (depth > 0),
            "scale": np.abs(x - scale_reference_m) * (rates.scale + rot_scale),
        }
    parts = np.stack(list(terms.values()))
    with np.errstate(over="ignore", invalid="ignore"):
        if combine == "linear":
            total = parts.sum(axis=0)
        else:  # scaled by the largest term, so that squares of 1e200 m do not overflow
            largest = parts.max(axis=0)
            safe = np.where(largest > 0, largest, 1.0)
            total = largest * np.sqrt(((parts / safe) ** 2).sum(axis=0))
    if not np.all(np.isfinite(total)):
        where = int(np.argmax(~np.isfinite(np.ravel(total))))
        raise InputError(
            "coordinate",
            f"{float(np.ravel(np.broadcast_to(x, total.shape))[where])!r} m makes an uncertainty beyond the "
            "largest float; coordinates of a flight are metres, not 1e308",
            allowed="coordinates whose uncertainty is a finite number",
        )
    terms["total"] = total
    return terms


def observation_uncertainty(corrected, camera, *, scale_reference_m=(0.0, 0.0), **options):
    """eq:ErrorPosition for both plane coordinates of a corrected observation.

    Parameters
    ----------
    corrected : pandas.DataFrame
        Plane data as :func:`~ringwing.experiment.corrections.correct_observation` or
        :func:`~ringwing.experiment.corrections.coupled_correction` return (with ``depth_offset_m``).
    camera : Camera
        With rates for both axes of its plane and its geometry.
    scale_reference_m : (float, float)
        The scale term's reference point on each axis.
    options
        Passed to :func:`position_uncertainty`.

    Returns
    -------
    pandas.DataFrame
        ``t_s`` and ``sigma_<axis>_m`` for the plane's two axes.
    """
    import pandas as pd

    out = pd.DataFrame({"t_s": corrected["t_s"].to_numpy()})
    depth = corrected["depth_offset_m"].to_numpy() if "depth_offset_m" in corrected else 0.0
    for axis, reference in zip(camera.axes, scale_reference_m, strict=True):
        terms = position_uncertainty(
            corrected[f"{axis}_m"].to_numpy(), camera.foot_m(axis), camera.rate(axis),
            depth_offset_m=depth, distance_m=camera.distance_m, scale_reference_m=reference, **options,
        )
        out[f"sigma_{axis}_m"] = terms["total"]
    return out
