"""Many flights at once: one compiled, parallel loop over launches.

Each row of ``y0s`` and ``params`` is one flight; the rows are independent
and run in parallel on all cores (numba ``prange``).  The aerodynamic model
is a stack of ``K`` member kernels (:class:`members.StackedKernel`) and each
flight names its member; one model is the stack of one (``K = 1``).  Each
flight is integrated by :func:`integrators.integrate_diagnosed` and summarised by
:func:`summary.summarize` with its member as an ordinary
:class:`~aerokernel.AeroKernel`, the functions and kernel type a single
``simulate()`` uses, so a batch reproduces single flights to round-off.

Optionally the flights are sampled on a time grid, common to all flights
or one per flight (release-time offsets, joint fits of several throws): any
state component (code ``i < N_STATE``), diagnostic (code ``N_STATE + d``)
or :data:`GRID_ALOFT`.  Before its release a flight keeps its release values
and after its end (the touchdown, or where it stopped) its last values: it
lies where it landed.  The code :data:`GRID_ALOFT` samples 1.0 where the
sample time lies inside the flight (release to end) and 0.0 where such a
frozen value stands in.
"""

from __future__ import annotations

import numpy as np
from numba import prange

from . import layout as lay
from ._cache import njit
from .aerokernel import AeroKernel
from .integrators import integrate_diagnosed
from .interpolation import diagnostics, resample
from .launch_check import departures
from .summary import summarize

#: Sampling code of the aloft mask: 1.0 where the sample lies inside the flight (from its
#: release to its end), 0.0 where the grid holds a frozen value (before the release, after the
#: touchdown or where the flight stopped).  It follows the diagnostics, after every state and
#: diagnostic code.
GRID_ALOFT = lay.N_STATE + lay.N_DIAG


@njit(cache=True)
def _sample(t, y, f, p, kernel, t_grid, codes, out):
    """Values of the requested quantities on ``t_grid`` (non-decreasing), frozen outside the flight."""
    m = t_grid.shape[0]
    inside = np.empty(m)
    for j in range(m):
        inside[j] = min(max(t_grid[j], t[0]), t[-1])
    states = resample(t, y, f, inside)
    diag = diagnostics(states, p, kernel)
    for j in range(m):
        for c in range(codes.shape[0]):
            code = codes[c]
            if code < lay.N_STATE:
                out[j, c] = states[j, code]
            elif code < GRID_ALOFT:
                out[j, c] = diag[j, code - lay.N_STATE]
            else:
                out[j, c] = 1.0 if t[0] <= t_grid[j] <= t[-1] else 0.0


@njit(cache=True, parallel=True)
def fly_batch(
    method,
    y0s,
    params,
    headings,
    stacked,
    members,
    dt,
    rtol,
    max_step,
    t_max,
    max_steps,
    t_grid,
    codes,
    summaries,
    grid,
    flight_limits,
    departed,
):
    """Integrate and summarise every row, each with its member kernel, into ``summaries`` and ``grid``.

    The results are written into arrays the caller made, and nothing is returned: a Ctrl-C
    that landed while numba boxed a returned tuple of arrays left a tuple with an empty item,
    and the caller's unpacking of it crashed the interpreter (SIGSEGV, about one in three
    ``montecarlo`` runs interrupted 1.6 s in; issue 17, item 6).

    Parameters
    ----------
    method : int
        Integration method code (:data:`layout.METHODS`).
    y0s : ndarray, shape (n, N_STATE)
        Initial states.
    params : ndarray, shape (n, N_PARAMS)
        Per-flight parameters.
    headings : ndarray, shape (n,)
        Launch headings (rad), for the lateral drift.
    stacked : StackedKernel
        The ``K`` member kernels (C-contiguous float64, as
        :func:`members.check_stacked` returns them).
    members : ndarray of int64, shape (n,)
        Member of each row, in ``[0, K)`` (not checked here:
        :func:`members.check_members`).
    dt, rtol, max_step, t_max, max_steps
        As for :func:`integrators.integrate`.
    t_grid : ndarray, shape (g, m)
        Sampling times (s since release, non-decreasing along each row): one
        row common to every flight (``g = 1``) or one row per flight
        (``g = n``); ``m`` may be 0.
    codes : ndarray of int64, shape (k,)
        Quantities to sample (see the module docstring); may be empty.
    summaries : ndarray, shape (n, :data:`summary.N_SUMMARY`)
        Filled with each flight's summary.
    grid : ndarray, shape (n, m, k)
        Filled with the sampled quantities (untouched where ``m`` or ``k`` is 0).
    flight_limits : ndarray, shape (N_FLIGHT_LIMITS,) or (0,)
        The limits of the along-flight checks (:func:`launch_check.departures`); empty: none
        (the reference parabola).
    departed : ndarray, shape (n, N_DEPARTURES)
        Filled with each flight's first departures from the model's data (NaN: none), when
        ``flight_limits`` is not empty.
    """
    breaks = stacked.breaks
    cl_coef = stacked.cl_coef
    cd_coef = stacked.cd_coef
    cop_coef = stacked.cop_coef
    spin_poly = stacked.spin_poly
    scalars = stacked.scalars
    cm_coef = stacked.cm_coef
    n = y0s.shape[0]
    # the grid row of each flight: its own, or the common row 0 (an index array, typed as int64
    # where a conditional index of the parallel loop would not be)
    rows = np.zeros(n, dtype=np.int64)
    if t_grid.shape[0] > 1:
        rows[:] = np.arange(n)
    for i in prange(n):
        k = members[i]
        # The member's slices of C-contiguous stacks are C-contiguous arrays, so this kernel has
        # the numba type of a single flight's: the integration, rhs and the summary compile once
        # for both.
        kernel = AeroKernel(breaks, cl_coef[k], cd_coef[k], cop_coef[k], spin_poly[k], scalars[k], cm_coef[k])
        t, y, f, d, status = integrate_diagnosed(
            method, y0s[i], params[i], kernel, dt, rtol, max_step, t_max, max_steps
        )
        summarize(t, y, f, d, status, params[i], kernel, headings[i], summaries[i])
        if flight_limits.shape[0] > 0:
            row = departed[i]
            departures(t, d, params[i], breaks, cl_coef[k], spin_poly[k], scalars[k], flight_limits, row)
        if codes.shape[0] > 0 and t_grid.shape[1] > 0:
            _sample(t, y, f, params[i], kernel, t_grid[rows[i]], codes, grid[i])
