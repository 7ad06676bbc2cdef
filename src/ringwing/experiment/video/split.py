"""Splitting a region where the followed object merged with another (the hand, a walker).

When a thrown ball passes a hand or a walker, their difference regions touch and
:func:`~.locate.locate` finds one region, whose centroid is neither's: the linking then rightly
passes the frame by (bridged), and the ball's own position in it is lost.  Where the followed
path's prediction falls on a region that has not kept the path's size (larger by more than the
outline of a disk of the path's area, the test of :func:`~.flight.flight_travel`), the region is
split here: its difference ``d`` is thresholded at rising levels (from the low threshold, by
``LEVEL_STEP``) until it falls apart into pieces of at least ``MIN_OBJECT_AREA`` pixels (the smallest object
tracked, :mod:`.flight`: smaller pieces are specks of noise or compression on one object); those pieces are
the markers of a watershed on ``d`` inside the region (``scipy.ndimage.watershed_ift``, flooding
from the pieces' peaks down to the low threshold: each pixel goes to the piece whose slope it
lies on), and each part's centroid is computed as :func:`~.locate.locate` computes a region's
(the coverage weights).  The parts become candidates beside the whole region, and the linking
chooses among them as it does among any; a part is a measurement from the frame, so a frame
whose ball was found this way is ``found`` (never an invented position).
"""

from __future__ import annotations

import math

import numpy as np

from ._deps import require
from .flight import MIN_OBJECT_AREA
from .locate import Candidate, region_brightness, region_coverage
from .region import Region, even

#: Each level of the ladder is this many times the one before.
LEVEL_STEP = 1.15
#: Levels tried before giving up (1.15^24: up to 28 times the low threshold).
MAX_LEVELS = 24


def merged(candidates, x: float, y: float, area: float) -> list:
    """The candidates whose box holds ``(x, y)`` (a prediction) and whose area exceeds ``area`` (the
    path's) by more than the outline of a disk of that area."""
    outline = 2.0 * math.sqrt(math.pi * area)
    return [c for c in candidates
            if c.box.x0 <= x < c.box.x1 and c.box.y0 <= y < c.box.y1 and c.area - area > outline]


def split(frame, background, candidate, thresholds, bounds: Region, *, min_area: int = 4) -> list[Candidate]:
    """The parts of ``candidate``'s region (see the module docstring); [] if it does not fall apart.

    Parameters
    ----------
    frame : Frame
    background : MedianBackground
        Its :meth:`difference` over the region's box.
    candidate : Candidate
        The region found by :func:`~.locate.locate`.
    thresholds : Thresholds
    bounds : Region
        The background's region (the box is widened to even corners inside it).
    min_area : int
        Fewest pixels of a part.
    """
    cv2 = require("cv2")
    from scipy.ndimage import watershed_ift

    window = even(Region(candidate.box.x0 - 1, candidate.box.y0 - 1, candidate.box.x1 + 1,
                         candidate.box.y1 + 1).clip(bounds), bounds)
    d_luma, d_chroma = background.difference(frame, window)
    d = np.sqrt(d_luma * d_luma + d_chroma * d_chroma)
    count, labels, stats, _ = cv2.connectedComponentsWithStats((d > thresholds.low).astype(np.uint8),
                                                               connectivity=8)
    if count < 2:
        return []
    region = labels == 1 + int(np.argmax(stats[1:, cv2.CC_STAT_AREA]))  # the candidate's own region
    peak = float(d[region].max())
    level = thresholds.low
    for _ in range(MAX_LEVELS):
        level *= LEVEL_STEP
        if level >= peak:
            return []
        pieces, markers = _pieces(cv2, region & (d > level), max(min_area, MIN_OBJECT_AREA))
        if pieces >= 2:
            break
    else:
        return []
    # flood from the pieces down the slopes of d, inside the region; outside it is a background marker
    elevation = np.round((peak - np.minimum(d, peak)) / peak * 65535).astype(np.uint16)
    markers[~region] = -1
    parts = watershed_ift(elevation, markers.astype(np.int32))
    luma = frame.luma[window.y0:window.y1, window.x0:window.x1]
    high = d > thresholds.high
    out = []
    for label in range(1, pieces + 1):
        member = (parts == label) & region
        core = member & high
        if member.sum() < min_area or not core.any():
            continue
        weights = region_coverage(luma, d_luma, d, member, core)
        total = float(weights.sum())
        if total <= 0:
            continue
        rows, cols = np.nonzero(member)
        wv = weights[rows, cols]
        x0, y0, x1, y1 = cols.min(), rows.min(), cols.max() + 1, rows.max() + 1
        out.append(Candidate(
            x=window.x0 + float((wv * (cols + 0.5)).sum()) / total,
            y=window.y0 + float((wv * (rows + 0.5)).sum()) / total,
            area=int(member.sum()), contrast=float(d[member].max()) / thresholds.high, colour=1.0,
            brightness=region_brightness(luma, weights, core), width=int(x1 - x0), height=int(y1 - y0),
            box=Region(window.x0 + int(x0), window.y0 + int(y0), window.x0 + int(x1), window.y0 + int(y1)),
        ))
    return out


def _pieces(cv2, mask, min_area):
    """The connected pieces of ``mask`` of at least ``min_area`` pixels, as watershed markers 1..n."""
    count, labels, stats, _ = cv2.connectedComponentsWithStats(mask.astype(np.uint8), connectivity=8)
    markers = np.zeros(mask.shape, dtype=np.int32)
    pieces = 0
    for label in range(1, count):
        if stats[label, cv2.CC_STAT_AREA] >= min_area:
            pieces += 1
            markers[labels == label] = pieces
    return pieces, markers
