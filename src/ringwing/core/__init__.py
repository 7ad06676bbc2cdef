"""The numerical core: floats and arrays, SI units, no pandas, plotting or I/O.

Modules: :mod:`.layout` (indices of state, parameters and diagnostics),
:mod:`.aerokernel` (the compiled form of an aerodynamic model),
:mod:`.members` (a family of such kernels stacked for the batch loop),
:mod:`.dynamics` (the right-hand side), :mod:`.integrators`,
:mod:`.interpolation` (Hermite interpolation, event location) and
:mod:`.parabola` (the closed-form reference).  Every compiled function is
decorated with :func:`._cache.njit`, which keys numba's on-disk cache to
the digest of all core sources.
"""
