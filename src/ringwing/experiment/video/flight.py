"""Whether a linked path flies: the physics of a thrown object, tested on its detections (issue 15).

A path flies (:func:`flight_travel`) when it holds a run of detections in a row, each
``FLIGHT_WINDOW`` in a row of which lie on a parabola in time within the centroid noise (a
chi-square test of probability ``FLIGHT_PROBABILITY``) and keep their size (areas within
``FLIGHT_OUTLINES`` outlines of their median), and along which the object travels at least
``FLIGHT_TRAVEL`` times its size.  :mod:`.paths` chooses only among paths that fly; see its
docstring for why each part is there.
"""

from __future__ import annotations

import math
from functools import cache

import numpy as np

#: The smallest object's area (px): a disk 5 px across, the smallest of issue 15's list.
MIN_OBJECT_AREA = 20.0
#: A flight: detections in a row on a parabola, its chi-square probability, and how many sizes it travels.
FLIGHT_WINDOW, FLIGHT_PROBABILITY, FLIGHT_TRAVEL = 6, 0.999, 5.0
#: How far a flight's areas may stray from their median, in outlines of a disk of that area.
FLIGHT_OUTLINES = 1.5


@cache
def flight_limit() -> float:
    """The chi-square quantile that a window's residual sum of squares over ``r^2`` may reach.

    With an even number ``2k`` of degrees of freedom the chi-square survival function is
    ``exp(-x/2) sum_{i<k} (x/2)^i / i!`` (Abramowitz & Stegun 1964, 26.4.21), decreasing in ``x``:
    the quantile is found by bisection (scipy.stats would cost its two-second import per run).
    """
    half = FLIGHT_WINDOW - 3  # k: 2 (FLIGHT_WINDOW - 3) degrees of freedom

    def survival(x: float) -> float:
        return math.exp(-x / 2) * sum((x / 2) ** i / math.factorial(i) for i in range(half))

    low, high = 0.0, 1000.0
    for _ in range(200):
        middle = 0.5 * (low + high)
        low, high = (middle, high) if survival(middle) > 1.0 - FLIGHT_PROBABILITY else (low, middle)
    return 0.5 * (low + high)


def flight_travel(detections, r: float, enough: float = math.inf) -> float:
    """The longest travel, in the object's sizes, of a run of detections in a row each
    ``FLIGHT_WINDOW`` of which lie on a parabola within the centroid noise ``r`` (px) and keep
    their size; 0 without one.

    A window's parabola is the least-squares quadratic in time of each coordinate (times from the
    window's middle, for the conditioning); its residual sum of squares over both coordinates is
    compared with ``r^2`` times :func:`flight_limit`.  Its detections keep their size when each
    area is within ``FLIGHT_OUTLINES`` outlines of the window's median area (the outline of a
    disk of that area, the shortest there is): the pixels along an object's outline fall in or out
    of its detection from frame to frame (noise, its sub-pixel position, compression), but a
    thrown object does not grow or shrink by layers of them over six frames, as a region of a
    film, a fragment of a walker or two candidates strung together do.  One outline refused
    frames of the real composites at crf 38 (areas 276-390 px about a median of 345, outline 66
    px); half of one refused three composites; 1.5 leaves a margin and, on the film trailer of
    docs/video.md, refuses what one outline refused.  The size is the square root of the run's median area (at
    least the smallest object's).  With ``enough`` given, the search stops at the first run
    that travels that far (its travel is returned).
    """
    count = len(detections)
    if count < FLIGHT_WINDOW:
        return 0.0
    t = np.array([d.t for d in detections])
    xy = np.array([d.xy for d in detections])
    areas = np.array([d.candidate.area for d in detections], dtype=float)
    windows = count - FLIGHT_WINDOW + 1
    best, start = 0.0, None  # start: the first window of the run going on
    for block in range(0, windows, FLIGHT_BLOCK):
        fits = _window_fits(t, xy, areas, r, block, min(windows, block + FLIGHT_BLOCK))
        for i, fit in enumerate(fits, start=block):
            if fit and start is None:
                start = i
            if start is not None and (not fit or i == windows - 1):
                last = (i - 1 if not fit else i) + FLIGHT_WINDOW - 1  # the run's last detection
                best = max(best, _travel(xy, areas, start, last))
                start = None
                if best >= enough:
                    return best
        if start is not None:  # a run going on into the next block: how far it has come so far
            far = _travel(xy, areas, start, min(windows, block + FLIGHT_BLOCK) - 1 + FLIGHT_WINDOW - 1)
            if far >= enough:
                return far
    return best


#: Windows fitted at once by :func:`flight_travel`.
FLIGHT_BLOCK = 32


def _window_fits(t, xy, areas, r: float, first: int, stop: int) -> np.ndarray:
    """Whether each window from ``first`` to ``stop - 1`` lies on a parabola within the noise and
    keeps its size (see :func:`flight_travel`), all at once."""
    span = np.arange(first, stop)[:, None] + np.arange(FLIGHT_WINDOW)  # each window's detections
    times = t[span] - t[span].mean(axis=1, keepdims=True)
    basis = np.stack([times * times, times, np.ones_like(times)], axis=2)
    q, r_factor = np.linalg.qr(basis)
    ok_rank = np.abs(np.diagonal(r_factor, axis1=1, axis2=2)).min(axis=1) > 1e-9
    values = xy[span]  # windows x detections x 2
    fitted = np.einsum("wdk,wdc->wkc", q, values)
    residual = (values * values).sum(axis=(1, 2)) - (fitted * fitted).sum(axis=(1, 2))
    middle = np.median(areas[span], axis=1)
    outline = 2.0 * np.sqrt(np.pi * middle)  # a disk's: the shortest outline of that area
    steady = (np.abs(areas[span] - middle[:, None]) <= FLIGHT_OUTLINES * outline[:, None]).all(axis=1)
    return ok_rank & (residual <= r * r * flight_limit()) & steady


def _travel(xy, areas, first: int, last: int) -> float:
    """From detection ``first`` to ``last``, in sizes (the square root of their median area)."""
    size = max(float(np.median(np.sqrt(areas[first:last + 1]))), math.sqrt(MIN_OBJECT_AREA))
    return math.dist(xy[first], xy[last]) / size
