"""Finding the moving object in one frame: candidates with a sub-pixel centroid (trackpy's ``locate``).

A pixel differs from the background by the distance ``d = sqrt(dY^2 + dC^2)`` (luma difference and
chroma distance, 8-bit levels).  Candidates are the connected regions (8-neighbours) of pixels
with ``d`` above a low threshold that hold at least one pixel above a high threshold (hysteresis:
the low threshold keeps the object's faint edges, the high one rejects noise), and at least
``min_area`` pixels.  The thresholds follow the noise measured on the background samples
(``LOW_SIGMAS`` and ``HIGH_SIGMAS`` times the noise of ``d``) with floors for compression
artefacts, which are not Gaussian.

**Faint objects.**  A small grey or white ball blurred over a bright background may differ by
fewer levels than the floors.  With the background's smoothed noise measured
(:func:`~.background.noise_of_smoothed_d`), ``d`` of the differences smoothed by a Gaussian of
``SMOOTH_SIGMA_PX`` (signed differences averaged before they are combined: a matched filter of
the object's scale) is thresholded too, at 4 and 8 times its own noise (floors 4 and 8 levels);
its regions that touch no region found as above and cover at least ``SMOOTH_MIN_AREA`` pixels
are candidates as well, and one replaces a weak region found as above (its largest ``d`` under
``FAINT_CONTRAST`` high thresholds, at least ``SMOOTH_MIN_AREA`` pixels) that it holds and
outgrows: the tip of a faint streak.  Other
regions stay exactly as they were.

**Sub-pixel centroid.**  Each pixel of a candidate is weighted by the fraction of it the object
covers: a pixel a fraction c covered shows B + c (P - B) (B the background there, P the object's
luma, the median over the candidate's core, the pixels above the high threshold), so c = dY /
(P - B), clipped to [0, 1].  Weighting by the difference itself would pull the centroid towards parts
with more contrast (the ring's dark marker line); the coverage does not.  Luma is used where the
object's luma contrast is clear (it has full resolution); an object of the background's
brightness but another colour is weighted by ``d`` instead.  A blurred object's centroid is the
mean of its positions during the exposure, the middle of the exposure for steady motion.

**Colour prior.**  With ``colour=(r, g, b)`` (the paper's ring is painted red), each candidate
gets the fraction of its core pixels whose chroma points the colour's way (hue within
``HUE_TOLERANCE_DEG``, at least ``MIN_SATURATION`` of its saturation: motion blur mixes the
object's colour with the background's); candidates below
``MIN_COLOUR_FRACTION`` are dropped.  Chroma is compared as BT.601 Cb/Cr, which is what
cameras and H.264 encoders store.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ._deps import require
from .background import SMOOTH_SIGMA_PX
from .region import Region

#: Hysteresis thresholds in multiples of the noise of d, and their floors (8-bit levels).
LOW_SIGMAS, HIGH_SIGMAS = 4.0, 8.0
LOW_FLOOR, HIGH_FLOOR = 8.0, 18.0
#: Faint objects: d of the differences smoothed by a Gaussian of SMOOTH_SIGMA_PX (px) is thresholded
#: too, at these multiples of its own noise, with these floors (levels): a blurred grey ball a few
#: levels above a bright background stands out of noise averaged over its area (a matched filter,
#: :func:`~.background.smoothed_d`).
SMOOTH_LOW_SIGMAS, SMOOTH_HIGH_SIGMAS = 4.0, 8.0
SMOOTH_LOW_FLOOR, SMOOTH_HIGH_FLOOR = 4.0, 8.0
#: A region whose largest d is under this many high thresholds is weak: its smoothed region is
#: taken instead if larger (the part of a faint streak above the plain thresholds).
FAINT_CONTRAST = 1.5
#: A region found only through the smoothing has at least the area of a disk of 2 sigma radius.
SMOOTH_MIN_AREA = math.ceil(math.pi * (2 * SMOOTH_SIGMA_PX) ** 2)
#: A candidate whose median luma contrast is below this (levels) is weighted by d instead.
LUMA_CONTRAST = 12.0
#: Pixels covered at least this much count for a candidate's brightness.
INNER_COVERAGE = 0.95
#: Colour prior: hue tolerance, least saturation (fraction of the colour's), least fraction of pixels.
HUE_TOLERANCE_DEG = 35.0
MIN_SATURATION = 0.2
MIN_COLOUR_FRACTION = 0.2
#: Named colours for the colour prior (RGB).
COLOURS = {"red": (200, 30, 30), "green": (30, 160, 40), "blue": (30, 60, 200), "yellow": (220, 200, 30),
           "orange": (230, 120, 20)}


@dataclass(frozen=True)
class Candidate:
    """One connected region that differs from the background.

    Attributes
    ----------
    x, y : float
        Sub-pixel centroid, image pixels (origin top left, x right, y down; pixel centres at .5).
    area : int
        Pixels in the region.
    contrast : float
        Its largest difference ``d`` over the high threshold (>= 1).
    colour : float
        Fraction of its core pixels of the prior's colour (1.0 without a colour prior).
    brightness : float
        Mean luma of the pixels it covers wholly (8-bit levels): the marker line's passes modulate it.
    width, height : int
        Its bounding box (pixels).
    box : Region
        The bounding box in image pixels.
    """

    x: float
    y: float
    area: int
    contrast: float
    colour: float
    brightness: float
    width: int
    height: int
    box: Region

    @property
    def score(self) -> float:
        """How much it looks like the object when nothing else decides: area x contrast x colour."""
        return self.area * self.contrast * self.colour


def chroma_of(colour) -> np.ndarray:
    """The BT.601 (Cb, Cr) direction of an RGB colour or a name of :data:`COLOURS`."""
    if isinstance(colour, str):
        if colour not in COLOURS:
            raise ValueError(f"colour: {colour!r} is not known; give R,G,B or one of {', '.join(COLOURS)}")
        colour = COLOURS[colour]
    try:
        r, g, b = (float(c) for c in colour)
    except (TypeError, ValueError):
        raise ValueError(f"colour: {colour!r} must be three numbers R, G, B (0-255)") from None
    if not all(0 <= c <= 255 for c in (r, g, b)):
        raise ValueError(f"colour: {colour!r}: R, G, B must lie in 0-255")
    chroma = np.array([-0.168736 * r - 0.331264 * g + 0.5 * b, 0.5 * r - 0.418688 * g - 0.081312 * b])
    if np.hypot(*chroma) < 10:
        raise ValueError(f"colour: {colour!r} is grey; a colour prior needs a colour (a hue)")
    return chroma


@dataclass(frozen=True)
class Thresholds:
    """The low and high thresholds on ``d`` (8-bit levels), and on ``d`` smoothed (None: not used)."""

    low: float
    high: float
    smooth_low: float | None = None
    smooth_high: float | None = None

    @classmethod
    def from_noise(cls, noise: float, low: float | None = None,
                   smooth_noise: float | None = None) -> Thresholds:
        """From the background's noise (one channel of d), or ``low`` given (the high one twice it);
        with ``smooth_noise`` (the smoothed d's) the faint-object thresholds too."""
        if low is not None:
            if not (isinstance(low, (int, float)) and math.isfinite(low) and low > 0):
                raise ValueError(f"threshold: {low!r} must be a number > 0 (8-bit levels)")
            return cls(float(low), 2.0 * float(low))
        smooth = (None, None) if smooth_noise is None else (
            max(SMOOTH_LOW_FLOOR, SMOOTH_LOW_SIGMAS * smooth_noise),
            max(SMOOTH_HIGH_FLOOR, SMOOTH_HIGH_SIGMAS * smooth_noise))
        return cls(max(LOW_FLOOR, LOW_SIGMAS * noise), max(HIGH_FLOOR, HIGH_SIGMAS * noise), *smooth)


def locate(frame, background, window: Region, thresholds: Thresholds, *, colour=None,
           min_area: int = 4, faint: bool = True) -> list[Candidate]:
    """The candidates of one frame inside ``window``, largest score first.

    Parameters
    ----------
    frame : Frame
        The decoded frame.
    background : MedianBackground or SubtractorBackground
        Its :meth:`~.background.MedianBackground.difference` gives ``(dY, dC)`` over the window.
    window : Region
        Where to look (even corners, inside the background's region).
    thresholds : Thresholds
    colour : array of 2 floats, optional
        The colour prior's (Cb, Cr) direction (:func:`chroma_of`), a dimensionless unit vector.
    min_area : int
        Fewest pixels of a candidate.
    faint : bool
        Look for faint objects too (the smoothed difference, when the thresholds have it).
    """
    cv2 = require("cv2")
    if window.width <= 0 or window.height <= 0:
        return []
    d_luma, d_chroma = background.difference(frame, window)
    d = np.sqrt(d_luma * d_luma + d_chroma * d_chroma)
    low = d > thresholds.low
    high = d > thresholds.high
    count, labels, stats, _ = cv2.connectedComponentsWithStats(low.astype(np.uint8), connectivity=8)
    faint_from = count  # labels from here on are faint regions
    keep = np.unique(labels[high])
    keep = keep[(keep > 0) & (stats[keep, cv2.CC_STAT_AREA] >= min_area)]
    if faint and thresholds.smooth_low is not None and hasattr(background, "smoothed"):
        # faint objects, above the noise averaged over their area: regions of the smoothed d that
        # touch no region found as above, of the filter's scale at least; the others stay as they are
        smoothed = background.smoothed(frame, window, SMOOTH_SIGMA_PX)
        s_low, s_high = smoothed > thresholds.smooth_low, smoothed > thresholds.smooth_high
        _, s_labels, s_stats, _ = cv2.connectedComponentsWithStats(s_low.astype(np.uint8), connectivity=8)
        # a weak region (its largest d under FAINT_CONTRAST times the high threshold) of the filter's
        # scale is the part of a faint streak above the plain thresholds: its smoothed region, if
        # larger, replaces it (a weak region smaller than that is a small object: it stays)
        weak = [k for k in keep if stats[k, cv2.CC_STAT_AREA] >= SMOOTH_MIN_AREA
                and d[labels == k].max() < FAINT_CONTRAST * thresholds.high]
        for k in weak:
            under = np.unique(s_labels[labels == k])
            under = under[under > 0]
            if under.size == 1 and s_stats[under[0], cv2.CC_STAT_AREA] > stats[k, cv2.CC_STAT_AREA]:
                keep = keep[keep != k]
                labels = np.where(labels == k, 0, labels)
        taken = np.unique(s_labels[np.isin(labels, keep) & (labels > 0)])
        faint = np.unique(s_labels[s_high])
        big = s_stats[faint, cv2.CC_STAT_AREA] >= SMOOTH_MIN_AREA
        faint = faint[(faint > 0) & ~np.isin(faint, taken) & big]
        if faint.size:
            offset = count  # the faint regions' labels after the others'
            labels = np.where(np.isin(s_labels, faint), s_labels + offset, labels)
            stats = np.concatenate([stats, s_stats])
            high = high | (np.isin(s_labels, faint) & s_high)
            keep = np.concatenate([keep, faint + offset])
    if keep.size == 0:
        return []
    luma = frame.luma[window.y0:window.y1, window.x0:window.x1]
    chroma = _chroma_vectors(frame, window, luma.shape) if colour is not None else None
    found = []
    for label in keep:
        x, y, w, h, area = (int(v) for v in stats[label])
        box = (slice(y, y + h), slice(x, x + w))
        member = labels[box] == label
        core = member & high[box]
        if background.binary:
            weights = member.astype(float)
        elif label >= faint_from:
            # a faint region: its smoothed difference above the low threshold (smoothing keeps the
            # centroid of what it smooths; the per-pixel coverage is noise at a few levels)
            weights = np.where(member, np.maximum(smoothed[box] - thresholds.smooth_low, 0.0), 0.0)
        else:
            weights = region_coverage(luma[box], d_luma[box], d[box], member, core)
        total = float(weights.sum())
        if total <= 0:
            continue
        rows, cols = np.nonzero(weights)
        wv = weights[rows, cols]
        cx = window.x0 + x + float((wv * (cols + 0.5)).sum()) / total
        cy = window.y0 + y + float((wv * (rows + 0.5)).sum()) / total
        fraction = 1.0 if chroma is None else _colour_fraction(chroma[0][box], chroma[1][box], core, colour)
        if fraction < MIN_COLOUR_FRACTION:
            continue
        found.append(Candidate(
            x=cx, y=cy, area=area, contrast=float(d[box][member].max()) / thresholds.high,
            colour=fraction, brightness=region_brightness(luma[box], weights, core), width=w, height=h,
            box=Region(window.x0 + x, window.y0 + y, window.x0 + x + w, window.y0 + y + h),
        ))
    found.sort(key=lambda c: c.score, reverse=True)
    return found


def region_coverage(luma, d_luma, d, member, core) -> np.ndarray:
    """Per-pixel coverage weights of one candidate (zero outside it).

    With the object's luma P (the median over its core) and the background's B at each pixel, a
    pixel covered by a fraction c of the object shows B + c (P - B): c = dY / (P - B), exact on
    a textured background.  Where P and B are too close to tell, |dY| over the core's median
    stands in, and an object of the background's brightness is weighted by d.
    """
    luma_core = np.abs(d_luma[core])
    full = float(np.median(luma_core)) if luma_core.size else 0.0
    if full < LUMA_CONTRAST:  # about as bright as the background: its colour carries it
        return np.where(member, np.minimum(d / float(np.median(d[core])), 1.0), 0.0)
    paint = float(np.median(luma[core]))
    contrast = paint - (luma - d_luma)  # P - B per pixel
    steady = np.abs(contrast) >= 0.5 * full
    ratio = np.where(steady, d_luma / np.where(steady, contrast, 1.0), np.abs(d_luma) / full)
    return np.where(member, np.clip(ratio, 0.0, 1.0), 0.0)


def region_brightness(luma, weights, core) -> float:
    """Mean luma of the pixels the object covers wholly (the core if none): edge pixels, part
    background, would make it jitter with the object's sub-pixel position."""
    inner = weights >= INNER_COVERAGE
    return float(luma[inner].mean() if inner.any() else luma[core].mean())


def _chroma_vectors(frame, window, shape):
    from .background import chroma_box, upsample

    rows, cols = chroma_box(window)
    cb = upsample(frame.cb[rows, cols], shape).astype(np.float32) - 128.0
    cr = upsample(frame.cr[rows, cols], shape).astype(np.float32) - 128.0
    return cb, cr


def _colour_fraction(cb, cr, member, colour) -> float:
    target = float(np.hypot(*colour))
    size = np.hypot(cb, cr)
    dot = (cb * colour[0] + cr * colour[1]) / target
    # full-range and limited-range chroma differ by 224/255 in length, not in direction
    match = (dot >= math.cos(math.radians(HUE_TOLERANCE_DEG)) * size) & (size >= MIN_SATURATION * 224 / 255
                                                                         * target)
    return float((match & member).sum()) / float(member.sum())
