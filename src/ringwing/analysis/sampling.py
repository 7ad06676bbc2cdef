"""The time grids a batch samples its flights on, and their release-time offsets, checked.

:func:`sampling` turns the ``trajectories``, ``output_dt`` and ``t_grid`` arguments of
:func:`ringwing.analysis.simulate_many` into the time grid and the codes the compiled loop
samples; :func:`time_offsets` checks each flight's release-time offset (a fit's ``t0``).
"""

from __future__ import annotations

import numpy as np

from .batch_result import ALL_CODES, ALOFT, GRID_COLUMNS

#: Most samples of a common time grid.
MAX_GRID_POINTS = 1_000_000


def sampling(trajectories, output_dt, t_grid, t_max, n):
    """The sampling times as given (1-D common or 2-D per flight) and the codes to sample."""
    from ..core.batch import GRID_ALOFT

    if trajectories is False:
        return np.empty(0), np.empty(0, dtype=np.int64)
    if t_grid is None and t_max / output_dt > MAX_GRID_POINTS:
        raise ValueError(
            f"output_dt: {output_dt!r} s over t_max {t_max!r} s makes more than {MAX_GRID_POINTS} samples"
        )
    if t_grid is None:
        grid_t = np.arange(0.0, t_max + 0.5 * output_dt, output_dt)
    else:
        try:
            grid_t = np.array(t_grid, dtype=float)
        except (TypeError, ValueError):
            raise ValueError("t_grid: the sampling times must be numbers (s)") from None
    if trajectories is True:
        codes = ALL_CODES
    else:
        known = (*GRID_COLUMNS, ALOFT)
        unknown = [c for c in trajectories if c not in known]
        if unknown:
            raise ValueError(f"trajectories: cannot sample {unknown}; allowed: {', '.join(known)}")
        codes = np.array(
            sorted({GRID_ALOFT if c == ALOFT else GRID_COLUMNS[c][0] for c in trajectories}), dtype=np.int64
        )
    if grid_t.ndim not in (1, 2) or (grid_t.ndim == 2 and grid_t.shape[0] != n):
        raise ValueError(
            f"t_grid: shape {grid_t.shape} is not allowed; one grid (m,) or one row per flight ({n}, m)"
        )
    if grid_t.shape[-1] > MAX_GRID_POINTS or not np.all(np.isfinite(grid_t)):
        raise ValueError(f"t_grid: {grid_t.shape[-1]} samples; at most {MAX_GRID_POINTS} finite times")
    if np.any(np.diff(grid_t, axis=-1) < 0):
        row, j = np.argwhere(np.diff(np.atleast_2d(grid_t), axis=-1) < 0)[0]
        where = f"t_grid[{row}]" if grid_t.ndim == 2 else "t_grid"
        rows = grid_t.reshape(-1, grid_t.shape[-1])
        later, earlier = float(rows[row, j + 1]), float(rows[row, j])
        raise ValueError(f"{where}: {later!r} s after {earlier!r} s; the times must not decrease")
    return grid_t, codes


def time_offsets(time_offset, n) -> np.ndarray:
    """Each flight's release time on the grid's clock, as an array of length n."""
    if time_offset is None:
        return np.zeros(n)
    try:
        offsets = np.array(time_offset, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(f"time_offset: {time_offset!r} is not a number or an array of numbers (s)") from None
    if offsets.ndim > 1 or offsets.size not in (1, n) or not np.all(np.isfinite(offsets)):
        raise ValueError(
            f"time_offset: {offsets.size} values; one finite number or one per flight ({n}) is required (s)"
        )
    return np.broadcast_to(offsets.reshape(-1), (n,)).copy()
