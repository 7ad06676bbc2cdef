"""Velocities and accelerations from tracked positions, with propagated uncertainty.

Raw differences of manually tracked positions scatter too much for accelerations (the paper's
fig:allResultPlots n shows none for that reason).  :func:`savgol_derivative` uses a
Savitzky-Golay filter (``scipy.signal.savgol_filter``: a least-squares polynomial over a sliding
window of samples, differentiated), which is linear in the positions: derivative = M @ positions.
The uncertainty is propagated through the same coefficients, for independent position errors
(sigma_i^2 = sum_k M_ik^2 sigma_k^2) or fully correlated ones (sigma_i = |sum_k M_ik sigma_k|,
e.g. a scale error that shifts every point the same way).

Defaults (samples; ``mode="interp"``, so the first and last half windows use the polynomial of
the first and last window):

* velocity: window 9, polynomial order 2 (0.15 s at the GoPro8's 60 fps);
* acceleration: window 15, order 3 (0.25 s at 60 fps).

Wider windows scatter less and smooth more: with 1 cm position noise at 60 fps the defaults give
about 0.08 m/s and 1 m/s^2 of noise (see tests/test_experiment_derivatives.py).
"""

from __future__ import annotations

import numpy as np

#: Default window (samples) and polynomial order by derivative order.
DEFAULTS = {1: (9, 2), 2: (15, 3)}


def _uniform_step(t, what: str) -> float:
    t = np.asarray(t, dtype=float)
    if t.ndim != 1 or t.size < 2:
        raise ValueError(f"{what}: needs at least two sample times")
    steps = np.diff(t)
    dt = float(np.median(steps))
    bad = np.flatnonzero(np.abs(steps - dt) > 1e-6 * abs(dt) + 1e-12)
    if not dt > 0 or bad.size:
        i = int(bad[0]) if bad.size else 0
        raise ValueError(
            f"{what}: the samples must be evenly spaced in time (step {dt:g} s); between t = {t[i]:g} s and "
            f"{t[i + 1]:g} s the step is {steps[i]:g} s (unmarked frames?); split the track or resample it"
        )
    return dt


def filter_matrix(n: int, window: int, polyorder: int, deriv: int, delta: float):
    """The n x n matrix M of ``savgol_filter(..., mode="interp")``: derivative = M @ samples.

    Built from the interior coefficients (``savgol_coeffs``) and the filter applied to the unit
    vectors of the first and last window (the edges of ``mode="interp"`` depend only on them).
    """
    from scipy.signal import savgol_coeffs, savgol_filter

    half = window // 2
    matrix = np.zeros((n, n))
    interior = savgol_coeffs(window, polyorder, deriv=deriv, delta=delta, use="dot")
    for i in range(half, n - half):
        matrix[i, i - half : i + half + 1] = interior
    edge = savgol_filter(np.eye(window), window, polyorder, deriv=deriv, delta=delta, axis=0, mode="interp")
    matrix[:half, :window] = edge[:half]
    matrix[n - half :, n - window :] = edge[window - half :]
    return matrix


def savgol_derivative(t, values, sigma=None, *, deriv: int = 1, window: int | None = None,
                      polyorder: int | None = None, correlation: str = "independent"):
    """Derivative of evenly sampled values by a Savitzky-Golay filter, with propagated uncertainty.

    Parameters
    ----------
    t : array
        Sample times (s), evenly spaced.
    values : array
        The positions, m (or any quantity, in its unit).
    sigma : float or array, optional
        Their uncertainties, in the unit of ``values``; ``None`` gives no uncertainty.
    deriv : {1, 2}
        Velocity or acceleration.
    window, polyorder : int, optional
        Window length (odd, samples) and polynomial order; defaults in :data:`DEFAULTS`.
    correlation : {"independent", "full"}
        How the position errors are correlated.

    Returns
    -------
    derivative, sigma_derivative : array, array or None
        The derivative and its uncertainty, in the unit of ``values`` per s (``deriv=1``) or
        per s^2 (``deriv=2``).

    Raises
    ------
    ValueError
        For uneven sampling, a window that is even, not larger than the order or longer than the data.
    """
    if deriv not in DEFAULTS:
        raise ValueError(f"deriv: {deriv!r} is not allowed; choose 1 (velocity) or 2 (acceleration)")
    if correlation not in ("independent", "full"):
        raise ValueError(f"correlation: {correlation!r} is not allowed; choose 'independent' or 'full'")
    window = DEFAULTS[deriv][0] if window is None else window
    polyorder = DEFAULTS[deriv][1] if polyorder is None else polyorder
    values = np.asarray(values, dtype=float)
    n = values.size
    if isinstance(window, bool) or not isinstance(window, int) or window % 2 == 0 or window < 3:
        raise ValueError(f"window: {window!r} is not allowed; it must be an odd integer >= 3 (samples)")
    if isinstance(polyorder, bool) or not isinstance(polyorder, int) or not deriv <= polyorder < window:
        raise ValueError(f"polyorder: {polyorder!r} is not allowed; it must be an integer with "
                         f"{deriv} <= polyorder < window ({window})")
    if window > n:
        raise ValueError(f"window: {window} samples is longer than the {n} samples given")
    if np.asarray(t).shape != values.shape:
        raise ValueError(f"t and values differ in length ({np.asarray(t).size} and {n})")
    if not np.all(np.isfinite(values)):
        raise ValueError("values: all must be finite (drop or fill missing samples first)")
    dt = _uniform_step(t, "savgol_derivative")
    matrix = filter_matrix(n, window, polyorder, deriv, dt)
    derivative = matrix @ values
    if sigma is None:
        return derivative, None
    sigma = np.broadcast_to(np.asarray(sigma, dtype=float), values.shape)
    if correlation == "independent":
        return derivative, np.sqrt((matrix**2) @ (sigma**2))
    return derivative, np.abs(matrix @ sigma)
