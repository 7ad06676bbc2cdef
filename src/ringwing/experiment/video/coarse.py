"""Searching the whole picture quickly: a coarse look at half resolution, then :func:`locate` in windows.

While the follower has no track (before the object appears, after it leaves, at the start) the
whole region is searched every frame, and :func:`~.locate.locate` on a 1920x1080 frame costs
about 50 ms (float differences of two million pixels and their connected components).  The
coarse look costs a few: the frame's luma is averaged 2 x 2 to the chroma's resolution, and the
largest of the three channel differences from the background (8-bit, ``cv2.absdiff``) is
compared with a seed threshold.  Any pixel of a candidate differs by at least the high
threshold in d, so in its largest channel by at least high/sqrt(3); averaging can halve a small
object's contrast, hence the seed threshold high/(2 sqrt(3)).  The seeds' connected regions,
grown by a margin, are the windows in which :func:`locate` runs at full resolution; a candidate
that a window cuts is located again in a window twice the size.  A frame with more than
``MAX_SEEDS`` seed regions (heavy noise) is searched whole, as before.
"""

from __future__ import annotations

import math

from ._deps import require
from .locate import locate
from .region import Region, cut, even

#: Margin around a seed region (full-resolution pixels), and the most seed regions worth windows.
MARGIN = 12
MAX_SEEDS = 40


class CoarseBackground:
    """The background's planes at the chroma's resolution (luma averaged 2 x 2), for seeding."""

    def __init__(self, background):
        cv2 = require("cv2")
        self.background = background
        rows, cols = background.cb.shape
        self.luma = cv2.resize(background.luma, (cols, rows), interpolation=cv2.INTER_AREA)


def seeds(frame, coarse: CoarseBackground, thresholds) -> list[Region] | None:
    """Windows (full resolution, even corners) around what differs from the background, or None
    when there are too many to be worth it."""
    cv2 = require("cv2")
    model = coarse.background
    region = model.region
    rows, cols = model.cb.shape
    luma = frame.luma[region.y0:region.y1, region.x0:region.x1]
    y0, x0 = region.y0 // 2, region.x0 // 2
    small = cv2.resize(luma, (cols, rows), interpolation=cv2.INTER_AREA)
    largest = cv2.max(cv2.absdiff(small, coarse.luma),
                      cv2.max(cv2.absdiff(frame.cb[y0:y0 + rows, x0:x0 + cols], model.cb),
                              cv2.absdiff(frame.cr[y0:y0 + rows, x0:x0 + cols], model.cr)))
    level = thresholds.high / (2 * math.sqrt(3))
    _, mask = cv2.threshold(largest, level, 1, cv2.THRESH_BINARY)
    count, _, stats, _ = cv2.connectedComponentsWithStats(mask, connectivity=8)
    if count - 1 > MAX_SEEDS:
        return None
    windows = []
    for x, y, w, h, _ in stats[1:]:
        box = Region(region.x0 + 2 * int(x) - MARGIN, region.y0 + 2 * int(y) - MARGIN,
                     region.x0 + 2 * int(x + w) + MARGIN, region.y0 + 2 * int(y + h) + MARGIN)
        windows.append(even(box.clip(region), region))
    return _merged(windows)


def _merged(windows: list[Region]) -> list[Region]:
    """Overlapping windows joined (a candidate must not be split between two)."""
    windows = list(windows)
    joined = True
    while joined:
        joined = False
        for i in range(len(windows)):
            for j in range(i + 1, len(windows)):
                a, b = windows[i], windows[j]
                if a.x0 < b.x1 and b.x0 < a.x1 and a.y0 < b.y1 and b.y0 < a.y1:
                    windows[i] = Region(min(a.x0, b.x0), min(a.y0, b.y0), max(a.x1, b.x1), max(a.y1, b.y1))
                    del windows[j]
                    joined = True
                    break
            if joined:
                break
    return windows


def locate_everywhere(frame, background, coarse: CoarseBackground | None, thresholds, **options) -> list:
    """The candidates of the whole region: coarse seeds, then :func:`locate` in their windows.

    ``coarse`` None (a subtractor background) or a frame with too many seeds: :func:`locate` over
    the whole region.
    """
    region = background.region
    windows = None if coarse is None else seeds(frame, coarse, thresholds)
    if windows is None:
        return locate(frame, background, region, thresholds, **options)
    found = []
    for window in windows:
        candidates = locate(frame, background, window, thresholds, **options)
        while any(cut(c.box, window, region) for c in candidates) and window != region:
            half_w, half_h = window.width, window.height  # twice the size, same centre
            grown = Region(window.x0 - half_w // 2, window.y0 - half_h // 2, window.x1 + half_w // 2,
                           window.y1 + half_h // 2)
            window = even(grown.clip(region), region)
            candidates = locate(frame, background, window, thresholds, **options)
        found.extend(candidates)
    unique = {(c.box.x0, c.box.y0, c.box.x1, c.box.y1): c for c in found}  # grown windows may overlap
    return sorted(unique.values(), key=lambda c: c.score, reverse=True)
