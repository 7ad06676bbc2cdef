"""Torque flips seen in a trajectory: where the lateral acceleration changes sign.

The model's torque flips where the centre of pressure passes the centre of mass (the arm changes
sign; :func:`ringwing.results.torque_flips`).  Footage shows no arm, only the swerve: the paper
marks "where the y-acceleration vanishes and the torque on the ring flips", and for the observed
trajectory "an additional confidence interval [...] as the torque flip is not sharply visible in
the data" (fig:AoAComparison_xy, fig:ComparisonColorDrift).

:func:`observed_torque_flips` smooths the observed lateral position y(t) twice differentiated by a
Savitzky-Golay filter (:func:`~ringwing.experiment.derivatives.savgol_derivative`, over
:data:`ACCELERATION_WINDOW_S` of footage, polynomial order 3) with its propagated uncertainty
sigma_a.  A sample's acceleration is significant where ``|a| > sigmas * sigma_a`` (default
:data:`SIGNIFICANCE`: 2 sigma, 95 %); a flip is a change of sign between two consecutive
significant samples.  Its uncertainty interval runs from the
last significant sample of the old sign to the first of the new (the zero may lie anywhere in
between at that confidence), and its time is the zero crossing of the smoothed acceleration in
that interval (the middle of the first and last crossing where the noise crosses more than once).

The position uncertainties are taken as independent from frame to frame.  That is conservative:
of the terms of eq:ErrorPosition only the tracking term is; the camera's distortion, depth and
scale terms change smoothly along the track, scale the acceleration rather than shift its zero,
and so widen the interval more than they move a flip.

The window: the swerve changes on the scale of a second (launch 1 flips at 1.25 s of 4.34 s), and
a 1 s window brings the paper's 1 cm of tracking noise at 30 fps down to sigma_a = 0.045 m/s^2,
against a lateral acceleration that passes through zero at about 0.8 m/s^2 per second and reaches
1.3 m/s^2 (a 0.5 s window would give 0.28 m/s^2 of noise).
"""

from __future__ import annotations

import itertools

import numpy as np

#: Width of the smoothing window of the lateral acceleration, s of footage.
ACCELERATION_WINDOW_S = 1.0
#: Polynomial order of that window.
ACCELERATION_ORDER = 3
#: How many sigma make a lateral acceleration significant: 2 (95 %).  At 1 sigma a sixth of the
#: samples near a flip are "significant" by noise alone, and the smoothed noise is correlated over
#: the window, so an excursion spans several samples: at 1 sigma the interval of the synthetic
#: launch 1 with 1 cm of noise missed the true flip in one of five seeds, at 2 sigma in none.
SIGNIFICANCE = 2.0
#: Fraction of the largest |a| below which a simulated acceleration counts as zero (round-off at
#: release, where the flight starts in the xz-plane with no lateral force).
ZERO_FRACTION = 1e-9


def _window(step: float, n: int, window_s: float, order: int) -> int:
    """Odd number of samples spanning ``window_s``, at least order + 2 and at most n."""
    window = max(order + 2, round(window_s / step))
    window = min(window, n if n % 2 else n - 1)
    window = window if window % 2 else window - 1
    if window <= order:
        raise ValueError(f"observed: {n} lateral samples are too few for a window of order {order}")
    return window


def _crossing(t, a, p: int, q: int) -> float:
    """Time between samples p < q where ``a`` crosses zero (the middle of its crossings there)."""
    times = []
    for j in range(p, q):
        if a[j] == 0.0:
            times.append(float(t[j]))
        elif a[j] * a[j + 1] < 0.0:
            times.append(float(t[j] - a[j] * (t[j + 1] - t[j]) / (a[j + 1] - a[j])))
    if not times:  # the acceleration touches zero only at q
        return float(t[q])
    return 0.5 * (times[0] + times[-1])


def _flip(t, a, p, q, sign_before, x=None) -> dict:
    flip = {
        "t_s": _crossing(t, a, p, q),
        "t_low_s": float(t[p]),
        "t_high_s": float(t[q]),
        "sign_before": int(sign_before),
        "sign_after": int(-sign_before),
    }
    if x is not None:
        flip["x_m"] = float(np.interp(flip["t_s"], t, x))
        flip["x_low_m"], flip["x_high_m"] = float(x[p]), float(x[q])
    return flip


def observed_torque_flips(
    observed,
    *,
    window_s: float = ACCELERATION_WINDOW_S,
    polyorder: int = ACCELERATION_ORDER,
    sigmas=SIGNIFICANCE,
) -> list[dict]:
    """Torque flips in an observed flight (module docstring), each with its uncertainty interval.

    Parameters
    ----------
    observed : DataFrame or object with ``.data``
        ``t_s`` and ``y_m`` (evenly sampled: one camera's frames), optionally ``sigma_y_m`` (default
        the paper's 1 cm tracking term) and ``x_m`` (to place the flip downrange).
    window_s : float
        Smoothing window, s.
    polyorder : int
        Polynomial order of the filter.
    sigmas : float
        How many sigma make an acceleration significant (:data:`SIGNIFICANCE`).

    Returns
    -------
    list of dict
        Per flip: ``t_s``, ``t_low_s``, ``t_high_s``, ``sign_before`` and ``sign_after`` of the
        lateral acceleration (+1 towards +y, the thrower's left), and with ``x_m`` observed ``x_m``,
        ``x_low_m``, ``x_high_m``.

    Raises
    ------
    ValueError
        No ``y_m``, too few samples for the window, or samples not evenly spaced.
    """
    from .derivatives import savgol_derivative
    from .error_model import TRACKING_M
    from .observed import observed_table

    table = observed_table(observed)
    if "y_m" not in table.columns:
        raise ValueError("observed: needs 'y_m' (the lateral position) for torque flips")
    if not (np.isfinite(window_s) and window_s > 0 and np.isfinite(sigmas) and sigmas >= 0):
        raise ValueError(f"window_s, sigmas: {window_s!r}, {sigmas!r}; need window_s > 0 s and sigmas >= 0")
    rows = table[np.isfinite(table["y_m"].to_numpy(dtype=float))]
    t = rows["t_s"].to_numpy(dtype=float)
    y = rows["y_m"].to_numpy(dtype=float)
    if t.size < polyorder + 2:
        raise ValueError(f"observed: {t.size} lateral samples are too few for torque flips")
    sigma = np.full(t.shape, TRACKING_M)
    if "sigma_y_m" in rows.columns:
        sigma = rows["sigma_y_m"].to_numpy(dtype=float)
    x = rows["x_m"].to_numpy(dtype=float) if "x_m" in rows.columns else None
    if x is not None and not np.all(np.isfinite(x)):
        x = None
    step = float(np.median(np.diff(t)))
    window = _window(step, t.size, window_s, polyorder)
    a, sigma_a = savgol_derivative(t, y, sigma, deriv=2, window=window, polyorder=polyorder)
    sign = np.where(a > sigmas * sigma_a, 1, np.where(a < -sigmas * sigma_a, -1, 0))
    significant = np.flatnonzero(sign)
    flips = []
    for p, q in itertools.pairwise(significant):
        if sign[p] != sign[q]:
            flips.append(_flip(t, a, int(p), int(q), sign[p], x))
    return flips


def lateral_acceleration_flips(t, a, x=None) -> list[dict]:
    """Sign changes of a simulated lateral acceleration ``a`` at the stored times ``t``.

    Linear interpolation between the two steps around each change; accelerations below
    :data:`ZERO_FRACTION` of the largest count as zero (round-off).  Per flip ``t_s``, the
    bracketing steps ``t_low_s``/``t_high_s``, the signs and, given ``x``, ``x_m``.
    """
    t = np.asarray(t, dtype=float)
    a = np.asarray(a, dtype=float)
    scale = float(np.nanmax(np.abs(a))) if a.size else 0.0
    sign = np.where(np.abs(a) > ZERO_FRACTION * scale, np.sign(a), 0).astype(int)
    significant = np.flatnonzero(sign)
    flips = []
    x = None if x is None else np.asarray(x, dtype=float)
    cleaned = np.where(sign != 0, a, 0.0)
    for p, q in itertools.pairwise(significant):
        if sign[p] != sign[q]:
            flips.append(_flip(t, cleaned, int(p), int(q), sign[p], x))
    return flips
