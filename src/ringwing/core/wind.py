"""The wind a flying body meets: a mean wind with a height profile, and gusts.

The air moves over the ground with the velocity ``w(P)`` at the centre of mass ``P``; the
aerodynamics see the airspeed ``v - w`` (:func:`ringwing.core.dynamics.rhs`).  ``w`` is the
mean wind of the per-flight parameters (:mod:`ringwing.core.layout`, ``WIND_X`` to
``WIND_EXPONENT``) scaled by its height profile, plus the gusts that follow the row's
``N_PARAMS`` entries (made by :func:`ringwing.core.gusts.gust_modes`).

Profiles of the horizontal mean wind, with ``U_ref`` the wind at the reference height
``z_ref`` (the vertical component ``WIND_Z`` is uniform):

* uniform: ``U(z) = U_ref``;
* logarithmic boundary layer (the neutral surface layer; Stull, *An Introduction to Boundary
  Layer Meteorology*, 1988, eq. 9.7.5c): ``U(z) = U_ref ln(z / z0) / ln(z_ref / z0)`` above the
  roughness length ``z0``, and 0 at and below it (where the law would turn negative);
* power law (Hellmann's; e.g. Stull, sec. 9.7.5; ``alpha`` about 1/7 over open ground):
  ``U(z) = U_ref (z / z_ref)**alpha`` above the ground, 0 at and below it.

Gusts are a frozen random field of Kraichnan's random Fourier modes (R. H. Kraichnan,
"Diffusion by a random velocity field", Phys. Fluids 13, 22 (1970)): per velocity component
``i``, ``u_i(P) = sum_k a_i cos(kappa_k . P + phi_ik)`` over ``N`` modes with ``a_i = sigma_i
sqrt(2 / N)`` and phases uniform in ``[0, 2 pi)``, so ``<u_i^2> = sigma_i^2``.  The wave vectors
are drawn from the isotropic multivariate Cauchy distribution of scale ``1 / L``
(``kappa = Z / (L |W|)`` with ``Z`` standard normal in 3-D and ``W`` standard normal), whose
projection on every direction is a Cauchy variable: ``<cos(kappa . s)> = exp(-|s| / L)``, so
along any line the correlation is the exponential one of an Ornstein-Uhlenbeck process of length
scale ``L``.  A body moving at ``V`` through the field meets gusts of time scale ``L / V``
(Taylor's frozen turbulence).  Wavelengths shorter than ``min_wavelength`` are drawn again: a
body averages the air over its own size, and such modes would only force the integrator into
tiny steps.  The field is frozen over the ground: the mean wind does not carry it along (a
throw of 4 s in a 3 m/s wind would carry it 12 m; docs/physics.md, 'Wind').
"""

from __future__ import annotations

import math

import numpy as np

from . import layout as lay
from ._cache import njit


@njit(cache=True, inline="always")
def profile_factor(z, p):
    """The mean wind's horizontal speed at height ``z`` (m) over its speed at the reference height."""
    profile = p[lay.WIND_PROFILE]
    if profile == lay.WIND_LOG:
        z0 = p[lay.WIND_ROUGHNESS]
        if z <= z0:
            return 0.0
        return math.log(z / z0) / math.log(p[lay.WIND_REF_HEIGHT] / z0)
    if profile == lay.WIND_POWER:
        if z <= 0.0:
            return 0.0
        return (z / p[lay.WIND_REF_HEIGHT]) ** p[lay.WIND_EXPONENT]
    return 1.0


@njit(cache=True, inline="always")
def wind_velocity(x, y, z, p):
    """The air's velocity over the ground at the point ``(x, y, z)`` (m), m/s, as three floats.

    The mean wind scaled by its profile (module docstring), plus the gusts of a row longer
    than ``N_PARAMS``.  In still air (every wind entry 0, no gusts) it is exactly zero.
    """
    wx = p[lay.WIND_X]
    wy = p[lay.WIND_Y]
    wz = p[lay.WIND_Z]
    if p[lay.WIND_PROFILE] != lay.WIND_UNIFORM:
        factor = profile_factor(z, p)
        wx *= factor
        wy *= factor
    if p.shape[0] > lay.N_PARAMS:
        for start in range(lay.N_PARAMS, p.shape[0], lay.GUST_MODE_SIZE):
            phase = p[start] * x + p[start + 1] * y + p[start + 2] * z
            c = math.cos(phase)
            s = math.sin(phase)
            wx += p[start + 3] * c - p[start + 4] * s
            wy += p[start + 5] * c - p[start + 6] * s
            wz += p[start + 7] * c - p[start + 8] * s
    return wx, wy, wz


@njit(cache=True)
def steady_uniform(p) -> bool:
    """True for a wind the same everywhere (no profile, no gusts): the energy in its frame is kept."""
    return p[lay.WIND_PROFILE] == lay.WIND_UNIFORM and p.shape[0] == lay.N_PARAMS


@njit(cache=True)
def launch_air(y, p):
    """The airspeed at the state ``y`` and a bound on how much faster the air can get, m/s.

    Returns ``(ux, uy, uz, allowance)``: the velocity against the air at ``y`` and, for a wind
    that changes over height or place (a profile, gusts), twice the fastest wind the flight can
    meet below the height it could reach (0 for a steady uniform wind, in whose frame no force
    of the model adds energy).  For the validity checks of launches (:mod:`ringwing.validity`).
    """
    wx, wy, wz = wind_velocity(y[lay.X], y[lay.Y], y[lay.Z], p)
    ux, uy, uz = y[lay.VX] - wx, y[lay.VY] - wy, y[lay.VZ] - wz
    if steady_uniform(p):
        return ux, uy, uz, 0.0
    ground = math.sqrt(y[lay.VX] ** 2 + y[lay.VY] ** 2 + y[lay.VZ] ** 2)
    air = math.sqrt(ux * ux + uy * uy + uz * uz)
    top = max(y[lay.Z], 0.0) + p[lay.X_COM] + (ground + air) ** 2 / (2.0 * p[lay.GRAVITY])
    horizontal = math.hypot(p[lay.WIND_X], p[lay.WIND_Y])
    # the profiles grow with height: their fastest wind below the top is the one at the top
    fastest = horizontal * max(profile_factor(top, p), 1.0) + abs(p[lay.WIND_Z])
    for start in range(lay.N_PARAMS, p.shape[0], lay.GUST_MODE_SIZE):
        for k in range(3):
            fastest += math.hypot(p[start + 3 + 2 * k], p[start + 4 + 2 * k])
    return ux, uy, uz, 2.0 * fastest


@njit(cache=True)
def launch_airs(y0s, params):
    """:func:`launch_air` of every row, shape (n, 4)."""
    out = np.empty((y0s.shape[0], 4))
    for k in range(y0s.shape[0]):
        out[k, 0], out[k, 1], out[k, 2], out[k, 3] = launch_air(y0s[k], params[k])
    return out


__all__ = ["launch_air", "launch_airs", "profile_factor", "steady_uniform", "wind_velocity"]
