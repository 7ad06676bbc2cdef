"""The static scene behind the moving object, and how far each pixel of a frame is from it.

:class:`MedianBackground` (the default) is the per-pixel median of frames sampled evenly over
the clip: a pixel shows the background in most of them as long as the object covers it in fewer
than half, which holds for anything that crosses the picture.  Only the samples are held (at
most ``samples`` frames of the region of interest, luma and chroma), and the median is taken
with a sorting network of element-wise min/max (OpenCV), which is ten times faster than
``numpy.median`` on a stack of frames.  The noise of the video (sensor noise and compression) is
measured on the same samples (a high quantile of their distance from the median), which sets
the detection thresholds.

:class:`SubtractorBackground` wraps OpenCV's adaptive models (MOG2, KNN): for scenes whose light
changes during the clip.  They learn from every frame of the whole region (slower) and give a
foreground mask only, so the centroid uses binary weights (less precise than the median's
sub-pixel coverage weights).

The difference of a frame from the background, :meth:`MedianBackground.difference`, is
``(dY, dC)`` over a window: the signed luma difference and the chroma distance
sqrt(dCb^2 + dCr^2) brought to full resolution (bilinear), both float32 in 8-bit levels.
"""

from __future__ import annotations

import math

import numpy as np

from ._deps import require
from .region import Region

#: The 99th percentile of a chi distribution with 3 degrees of freedom (d of pure Gaussian noise).
CHI3_Q99 = 3.3682
#: The noise is measured on every n-th pixel of the samples (in both directions): plenty of pixels.
NOISE_STRIDE = 4
#: The noise quantile is taken in this many tiles across and down, and their median kept.
NOISE_TILES = 8
#: The faint objects' smoothing (px, :func:`smoothed_d`; :mod:`.locate` thresholds it).
SMOOTH_SIGMA_PX = 1.5


def chroma_box(window: Region) -> tuple[slice, slice]:
    """The rows and columns of the half-resolution chroma planes that cover ``window`` (even x0, y0)."""
    return slice(window.y0 // 2, (window.y1 + 1) // 2), slice(window.x0 // 2, (window.x1 + 1) // 2)


def crop(frame, window: Region):
    """``(luma, cb, cr)`` of ``frame`` inside ``window`` (views)."""
    rows, cols = chroma_box(window)
    luma = frame.luma[window.y0:window.y1, window.x0:window.x1]
    return luma, frame.cb[rows, cols], frame.cr[rows, cols]


def median_network(images: list) -> np.ndarray:
    """The element-wise median of ``images`` (equal-shape ``uint8`` arrays; the upper one if even).

    Odd-even transposition sort with ``cv2.min``/``cv2.max``: n rounds of compare-exchange of
    neighbours sort every pixel's n values, and the middle image is the median.
    """
    cv2 = require("cv2")
    values = [np.ascontiguousarray(image) for image in images]
    n = len(values)
    for round_ in range(n):
        for i in range(round_ % 2, n - 1, 2):
            low = cv2.min(values[i], values[i + 1])
            values[i + 1] = cv2.max(values[i], values[i + 1])
            values[i] = low
    return values[n // 2]


def _noise_of_d(lumas, cbs, crs, luma, cb, cr) -> float:
    """The noise scale of ``d`` over the samples: its 99th percentile over that of a chi with 3 dof.

    A quantile and not the median absolute deviation: a compressed static scene repeats most of
    its blocks exactly from frame to frame, so the median residual is 0 however noisy the coded
    blocks are.  The quantile is taken in each of ``NOISE_TILES`` x ``NOISE_TILES`` tiles of the
    picture and the median over the tiles is kept: what moves (the object, and in real footage
    people walking, a hand, a branch) fills a few tiles, not most of them, so it does not raise
    the noise the thresholds follow.  Every ``NOISE_STRIDE``-th pixel is used (chroma at half the
    stride).
    """
    step, half = NOISE_STRIDE, NOISE_STRIDE // 2
    values = []
    for y, u, v in zip(lumas, cbs, crs, strict=True):
        d_luma = y[::step, ::step].astype(np.float32) - luma[::step, ::step]
        d_cb = u[::half, ::half].astype(np.float32) - cb[::half, ::half]
        d_cr = v[::half, ::half].astype(np.float32) - cr[::half, ::half]
        rows, cols = min(d_luma.shape[0], d_cb.shape[0]), min(d_luma.shape[1], d_cb.shape[1])
        d2 = d_luma[:rows, :cols] ** 2 + d_cb[:rows, :cols] ** 2 + d_cr[:rows, :cols] ** 2
        values.append(np.sqrt(d2))
    stack = np.stack(values)  # (samples, rows, cols)
    rows = np.array_split(np.arange(stack.shape[1]), NOISE_TILES)
    cols = np.array_split(np.arange(stack.shape[2]), NOISE_TILES)
    tiles = [np.percentile(stack[:, r[0]:r[-1] + 1, c[0]:c[-1] + 1], 99) for r in rows for c in cols
             if r.size and c.size]
    return float(np.median(tiles) / CHI3_Q99)


def smoothed_d(d_luma, d_cb, d_cr, sigma_px: float) -> np.ndarray:
    """``d`` of the differences smoothed by a Gaussian of ``sigma_px`` before they are combined.

    The signed differences are smoothed (luma at full resolution, chroma at half with half the
    sigma), so that noise averages out over the object's area while the object's own difference,
    of one sign, does not: a matched filter for a blob of about that size.
    """
    cv2 = require("cv2")
    s_luma = cv2.GaussianBlur(d_luma, (0, 0), sigma_px)
    s_cb = cv2.GaussianBlur(d_cb, (0, 0), sigma_px / 2)
    s_cr = cv2.GaussianBlur(d_cr, (0, 0), sigma_px / 2)
    s_chroma = upsample(np.sqrt(s_cb * s_cb + s_cr * s_cr), s_luma.shape)
    return np.sqrt(s_luma * s_luma + s_chroma * s_chroma)


def noise_of_smoothed_d(lumas, cbs, crs, luma, cb, cr, sigma_px: float, count: int = 3,
                        patch: int = 64) -> float:
    """The noise scale of :func:`smoothed_d` (as :func:`_noise_of_d`, on ``count`` of the samples).

    Compression noise comes in blocks and falls less under smoothing than white noise would, so
    it is measured, not derived: in a ``patch`` x ``patch`` square at the centre of each of the
    ``NOISE_TILES`` x ``NOISE_TILES`` tiles (smoothed with a margin, so that its edges are not
    the blur's), the 99th percentile over the samples, and the median over the tiles.
    """
    height, width = luma.shape
    margin = 2 * math.ceil(1.5 * sigma_px + 1)
    picks = np.linspace(0, len(lumas) - 1, min(count, len(lumas))).round().astype(int)
    tiles = []
    for row in range(NOISE_TILES):
        for col in range(NOISE_TILES):
            cy, cx = (row + 0.5) * height / NOISE_TILES, (col + 0.5) * width / NOISE_TILES
            y0 = max(0, int(cy - patch / 2 - margin) // 2 * 2)
            x0 = max(0, int(cx - patch / 2 - margin) // 2 * 2)
            y1, x1 = min(height, y0 + patch + 2 * margin), min(width, x0 + patch + 2 * margin)
            if y1 - y0 <= 2 * margin or x1 - x0 <= 2 * margin:
                continue
            rows, cols = slice(y0 // 2, (y1 + 1) // 2), slice(x0 // 2, (x1 + 1) // 2)
            values = []
            for i in picks:
                d = smoothed_d(lumas[i][y0:y1, x0:x1].astype(np.float32) - luma[y0:y1, x0:x1],
                               cbs[i][rows, cols].astype(np.float32) - cb[rows, cols],
                               crs[i][rows, cols].astype(np.float32) - cr[rows, cols], sigma_px)
                values.append(d[margin:-margin, margin:-margin].ravel())
            tiles.append(np.percentile(np.concatenate(values), 99))
    if not tiles:
        return None
    return float(np.median(tiles) / CHI3_Q99)


def upsample(plane: np.ndarray, shape: tuple[int, int]) -> np.ndarray:
    """A half-resolution plane brought to ``shape`` (rows, columns) by bilinear interpolation."""
    cv2 = require("cv2")
    rows, cols = plane.shape
    full = cv2.resize(plane, (2 * cols, 2 * rows), interpolation=cv2.INTER_LINEAR)
    return full[: shape[0], : shape[1]]


class MedianBackground:
    """The median of frames sampled over the clip, inside a region (see the module docstring).

    Attributes
    ----------
    region : Region
        The rectangle the background covers (even corners).
    luma, cb, cr : numpy.ndarray
        The background planes of the region (``uint8``, 8-bit levels; chroma at half resolution).
    noise : float
        Noise of one channel of ``d`` (8-bit levels), from the samples.
    samples : tuple of int
        The frame numbers the median was taken from.
    """

    kind = "median"
    #: Differences are levels (sub-pixel coverage weights), not a mask.
    binary = False

    def __init__(self, region, luma, cb, cr, noise, samples):
        self.region, self.luma, self.cb, self.cr = region, luma, cb, cr
        self.noise, self.samples = noise, tuple(samples)
        #: A :class:`~.steady.Steadier` when the camera moves or its exposure changes, else None.
        self.steadier = None
        #: Noise of d smoothed at the object's scale (:func:`noise_of_smoothed_d`), None: not measured.
        self.smooth_noise = None

    @classmethod
    def from_video(cls, reader, start: int, end: int, region: Region, *, samples: int = 15,
                   progress=None) -> MedianBackground:
        """Sample ``samples`` frames evenly between ``start`` and ``end`` and take their median.

        Parameters
        ----------
        reader : VideoReader
        start, end : int
            The frame range (inclusive).
        region : Region
            The rectangle to model (even corners).
        samples : int
            Frames to sample (at least 3; fewer if the range is shorter).
        progress : callable, optional
            ``progress(frames_read)`` after each decoded frame of the range.
        """
        if samples < 3:
            raise ValueError(f"samples: {samples!r} must be at least 3 frames")
        count = end - start + 1
        picks = sorted({round(v) for v in np.linspace(start, end, min(samples, count))})
        wanted = set(picks)
        lumas, cbs, crs = [], [], []
        for frame in reader.frames(start, picks[-1], only=wanted):
            luma, cb, cr = crop(frame, region)
            lumas.append(luma.copy())
            cbs.append(cb.copy())
            crs.append(cr.copy())
            if progress is not None:
                progress(frame.index - start + 1)
        if len(lumas) < len(picks):
            raise ValueError(f"{reader.path}: the video ends after {len(lumas)} of the sampled frames; "
                             f"it holds fewer frames than its header says ({reader.info.frame_count})")
        from .steady import Steadier

        steadier = Steadier(lumas[0], (region.x0, region.y0))
        matrices = steadier.learn(lumas)
        if steadier.moving:  # a hand-held camera: the samples aligned on the first before the median
            lumas = [steadier.warp_plane(y, m) for y, m in zip(lumas, matrices, strict=True)]
            cbs = [steadier.warp_plane(c, m, half=True) for c, m in zip(cbs, matrices, strict=True)]
            crs = [steadier.warp_plane(c, m, half=True) for c, m in zip(crs, matrices, strict=True)]
        if steadier.exposure:  # the exposure changed: each sample's luma brought to the first's
            lumas = [np.clip(y.astype(np.float32) / steadier.gain(y) + 0.5, 0, 255).astype(np.uint8)
                     for y in lumas]
        luma, cb, cr = median_network(lumas), median_network(cbs), median_network(crs)
        model = cls(region, luma, cb, cr, _noise_of_d(lumas, cbs, crs, luma, cb, cr), picks)
        model.smooth_noise = noise_of_smoothed_d(lumas, cbs, crs, luma, cb, cr, SMOOTH_SIGMA_PX)
        model.steadier = steadier if (steadier.moving or steadier.exposure) else None
        return model

    def update(self, frame) -> None:
        """Nothing to learn: the median is fixed for the clip."""

    def difference(self, frame, window: Region):
        """``(dY, dC)`` of ``frame`` inside ``window`` (float32; see the module docstring)."""
        luma, cb, cr = crop(frame, window)
        local = Region(window.x0 - self.region.x0, window.y0 - self.region.y0,
                       window.x1 - self.region.x0, window.y1 - self.region.y0)
        bg_luma, bg_cb, bg_cr = crop(self, local)
        d_luma = luma.astype(np.float32) - bg_luma
        d_cb = cb.astype(np.float32) - bg_cb
        d_cr = cr.astype(np.float32) - bg_cr
        d_chroma = np.sqrt(d_cb * d_cb + d_cr * d_cr)
        return d_luma, upsample(d_chroma, luma.shape)

    def smoothed(self, frame, window: Region, sigma_px: float) -> np.ndarray:
        """:func:`smoothed_d` of ``frame`` inside ``window`` (float32)."""
        luma, cb, cr = crop(frame, window)
        local = Region(window.x0 - self.region.x0, window.y0 - self.region.y0,
                       window.x1 - self.region.x0, window.y1 - self.region.y0)
        bg_luma, bg_cb, bg_cr = crop(self, local)
        return smoothed_d(luma.astype(np.float32) - bg_luma, cb.astype(np.float32) - bg_cb,
                          cr.astype(np.float32) - bg_cr, sigma_px)

    def foreground(self, frame, window: Region):
        """No separate mask: the thresholds of :func:`~.locate.locate` decide."""
        return None


class SubtractorBackground:
    """OpenCV's MOG2 or KNN background subtractor on the region's luma (see the module docstring).

    It learns first from the frames sampled over the clip (as the median does), so that the first
    frame tracked is not all foreground, and then from every frame it sees.
    """

    binary = True
    #: The adaptive models follow slow changes themselves; no alignment, no smoothed detection.
    steadier = None
    smooth_noise = None

    def __init__(self, region: Region, kind: str = "mog2", history: int = 100):
        cv2 = require("cv2")
        if kind == "mog2":
            self.model = cv2.createBackgroundSubtractorMOG2(history=history, detectShadows=False)
        elif kind == "knn":
            self.model = cv2.createBackgroundSubtractorKNN(history=history, detectShadows=False)
        else:
            raise ValueError(f"background: {kind!r} is not known; choose 'median', 'mog2' or 'knn'")
        self.kind, self.region = kind, region
        self.noise = 0.0
        self.samples = ()
        self._mask = None

    def learn(self, reader, start: int, end: int, samples: int = 15, progress=None) -> SubtractorBackground:
        """Learn the background from ``samples`` frames spread over the clip; returns itself."""
        picks = sorted({round(v) for v in np.linspace(start, end, min(max(samples, 3), end - start + 1))})
        for frame in reader.frames(start, picks[-1], only=set(picks)):
            self.update(frame)
            if progress is not None:
                progress(frame.index - start + 1)
        self.samples = tuple(picks)
        return self

    def update(self, frame) -> None:
        """Learn from the frame and keep its foreground mask."""
        luma = frame.luma[self.region.y0:self.region.y1, self.region.x0:self.region.x1]
        self._mask = self.model.apply(np.ascontiguousarray(luma))

    def difference(self, frame, window: Region):
        """The mask as a difference: 255 levels on the foreground, 0 elsewhere (no chroma)."""
        mask = self.foreground(frame, window).astype(np.float32)
        return mask, np.zeros_like(mask)

    def foreground(self, frame, window: Region):
        """The subtractor's mask inside ``window``."""
        return self._mask[window.y0 - self.region.y0:window.y1 - self.region.y0,
                          window.x0 - self.region.x0:window.x1 - self.region.x0]


def make_background(kind: str, reader, start: int, end: int, region: Region, *, samples: int = 15,
                    progress=None):
    """The background model ``kind`` (``"median"``, ``"mog2"``, ``"knn"``) for a clip."""
    if kind == "median":
        return MedianBackground.from_video(reader, start, end, region, samples=samples, progress=progress)
    return SubtractorBackground(region, kind).learn(reader, start, end, samples, progress)
