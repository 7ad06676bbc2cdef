"""The random Fourier modes of a gust field (:mod:`ringwing.core.wind` reads them).

Pure numpy, without the compiled core, so that :mod:`ringwing.wind` can use it on import.
The field and its statistics are described in :mod:`ringwing.core.wind`.
"""

from __future__ import annotations

import math

import numpy as np

from . import layout as lay

#: Default number of random Fourier modes of the gusts: enough for nearly Gaussian values (a
#: sum of 16 cosines; the kurtosis is 3 - 1.5 / 16) at 32 transcendental functions per model
#: evaluation.
GUST_MODES = 16
#: Default shortest gust wavelength, m (twice the size of a flying disc).
MIN_WAVELENGTH = 0.5


def gust_modes(
    sigma, length_scale: float, seed: int, modes: int = GUST_MODES, min_wavelength: float = MIN_WAVELENGTH
) -> np.ndarray:
    """The random Fourier modes of one gust field, as the entries that follow a parameter row.

    Parameters
    ----------
    sigma : sequence of 3 floats
        Standard deviations of the gusts along x, y and z, m/s (>= 0).
    length_scale : float
        ``L`` of the exponential correlation ``exp(-|s| / L)``, m (> 0).
    seed : int
        Seed of :func:`numpy.random.default_rng`: the same seed gives the same field.
    modes : int
        Number of modes ``N`` (> 0).
    min_wavelength : float
        Wave vectors longer than ``2 pi / min_wavelength`` are drawn again (module docstring), m.

    Returns
    -------
    ndarray, shape (modes * GUST_MODE_SIZE,)
        Per mode: the wave vector (rad/m), then the cosine and sine amplitudes of the x, y and z
        components (m/s), as :func:`wind_velocity` reads them.
    """
    rng = np.random.default_rng(seed)
    sigma = np.asarray(sigma, dtype=float)
    kappa_max = 2.0 * math.pi / min_wavelength
    waves = np.empty((modes, 3))
    filled = 0
    while filled < modes:
        z = rng.standard_normal((modes, 3))
        w = np.abs(rng.standard_normal(modes))
        kappa = z / (length_scale * np.maximum(w, 1e-300))[:, None]
        kept = kappa[np.linalg.norm(kappa, axis=1) <= kappa_max][: modes - filled]
        waves[filled : filled + len(kept)] = kept
        filled += len(kept)
    phases = rng.uniform(0.0, 2.0 * math.pi, (modes, 3))
    amplitude = sigma * math.sqrt(2.0 / modes)
    out = np.empty((modes, lay.GUST_MODE_SIZE))
    out[:, :3] = waves
    out[:, 3::2] = amplitude * np.cos(phases)
    out[:, 4::2] = amplitude * np.sin(phases)
    return out.ravel()


__all__ = ["GUST_MODES", "MIN_WAVELENGTH", "gust_modes"]
