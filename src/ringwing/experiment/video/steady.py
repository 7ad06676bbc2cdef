"""A camera that moves or changes its exposure: each frame brought to the background's reference.

Hand-held footage shakes, and phones adjust their exposure while filming; both make the whole
picture differ from a median background.  The background's first sample is the reference:

* **Motion.**  Corners of the reference's luma (OpenCV ``goodFeaturesToTrack``, at half
  resolution) are followed into a frame by pyramidal Lucas-Kanade (``calcOpticalFlowPyrLK``) and
  a rotation, uniform scale and translation is fitted to them with RANSAC
  (``estimateAffinePartial2D``): the object and other small movers are outliers.  The frame's
  planes are then warped into the reference (``warpAffine``, bicubic: it smooths a textured
  background less than bilinear; the chroma with the same transform at half scale) before they
  are compared with the background.
* **Exposure.**  The gain of a frame (aligned) is the median of its luma over the reference's,
  on a sparse grid of pixels; the frame's luma is divided by it.

Both are used only where the samples show them (``MOTION_PX``, ``GAIN_TOLERANCE``): a camera on
a tripod with a fixed exposure costs one look at the samples, and nothing per frame.
"""

from __future__ import annotations

import numpy as np

from ._deps import require
from .reader import Frame

#: A camera moves when a sample is displaced this much (px, the largest corner's displacement).
MOTION_PX = 0.5
#: An exposure changes when a sample's gain differs from 1 by this much.
GAIN_TOLERANCE = 0.02
#: Corners tracked, and the grid step of the gain's pixels.
CORNERS, GAIN_STEP = 300, 8


class Steadier:
    """The reference (the first sample's luma crop) and how to bring a frame onto it.

    Parameters
    ----------
    reference : numpy.ndarray
        Luma of the reference frame over the background's region (``uint8``).
    origin : (int, int)
        The region's top left corner in the image (px).
    """

    def __init__(self, reference: np.ndarray, origin: tuple[int, int]):
        cv2 = require("cv2")
        self.reference, self.origin = reference, origin
        small = cv2.resize(reference, (reference.shape[1] // 2, reference.shape[0] // 2),
                           interpolation=cv2.INTER_AREA)
        self._small = small
        corners = cv2.goodFeaturesToTrack(small, CORNERS, 0.01, 8)
        self._corners = None if corners is None else corners.astype(np.float32)
        self._grid = (slice(GAIN_STEP // 2, None, GAIN_STEP), slice(GAIN_STEP // 2, None, GAIN_STEP))
        self.moving = False
        self.exposure = False

    def matrix(self, luma: np.ndarray) -> np.ndarray:
        """The 2x3 affine taking this luma crop's pixels to the reference's (region coordinates)."""
        cv2 = require("cv2")
        identity = np.array([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0]])
        if self._corners is None or len(self._corners) < 6:
            return identity
        small = cv2.resize(luma, (self._small.shape[1], self._small.shape[0]), interpolation=cv2.INTER_AREA)
        moved, status, _ = cv2.calcOpticalFlowPyrLK(self._small, small, self._corners, None,
                                                   winSize=(21, 21), maxLevel=3)
        good = status.ravel() == 1
        if good.sum() < 6:
            return identity
        matrix, _ = cv2.estimateAffinePartial2D(moved[good], self._corners[good], method=cv2.RANSAC,
                                                ransacReprojThreshold=1.0)
        if matrix is None:
            return identity
        # OpenCV's pixel indices: half-resolution index h is full-resolution index 2 h + 0.5
        full = matrix.copy()
        full[:, 2] = 2 * matrix[:, 2] - 0.5 * (matrix[:, :2] @ np.ones(2)) + 0.5
        return full

    def gain(self, luma: np.ndarray) -> float:
        """The frame's exposure over the reference's (median ratio on a grid of pixels)."""
        ref = self.reference[self._grid].astype(np.float32)
        cur = luma[self._grid].astype(np.float32)
        use = (ref > 16) & (ref < 240) & (cur > 4) & (cur < 250)
        if use.sum() < 50:
            return 1.0
        return float(np.median(cur[use] / ref[use]))

    def learn(self, lumas: list) -> list:
        """Look at the samples: decide whether to align and correct; return their matrices.

        Four samples spread over the clip are looked at first; only if one of them moved are the
        others aligned too (a camera on a tripod costs four optical flows)."""
        h, w = self.reference.shape
        corners = np.array([[0, 0, 1], [w, 0, 1], [0, h, 1], [w, h, 1]], float)
        identity = np.array([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0]])
        probes = sorted({round(v) for v in np.linspace(1, len(lumas) - 1, min(4, len(lumas) - 1))})
        matrices = [identity] * len(lumas)
        for i in probes:
            matrices[i] = self.matrix(lumas[i])
        self.moving = max((np.abs(corners @ matrices[i].T - corners[:, :2]).max() for i in probes),
                          default=0.0) > MOTION_PX
        if self.moving:
            matrices = [identity] + [matrices[i] if i in probes else self.matrix(luma)
                                     for i, luma in enumerate(lumas) if i > 0]
        gains = [self.gain(self.warp_plane(luma, m) if self.moving else luma) for luma, m in
                 zip(lumas, matrices, strict=True)]
        self.exposure = max(abs(g - 1.0) for g in gains) > GAIN_TOLERANCE
        return matrices

    @staticmethod
    def warp_plane(plane: np.ndarray, matrix: np.ndarray, *, half: bool = False) -> np.ndarray:
        """``plane`` warped by ``matrix`` (full-resolution pixels; ``half`` for a chroma plane)."""
        cv2 = require("cv2")
        m = matrix.copy()
        if half:  # the same motion on a plane of half the resolution (full index p = 2 h + 0.5)
            m[:, 2] = 0.5 * matrix[:, 2] + 0.25 * (matrix[:, :2] @ np.ones(2)) - 0.25
        return cv2.warpAffine(plane, m, (plane.shape[1], plane.shape[0]), flags=cv2.INTER_CUBIC,
                              borderMode=cv2.BORDER_REPLICATE)

    def image_matrix(self, local: np.ndarray) -> np.ndarray:
        """A region-coordinates affine in image coordinates."""
        x0, y0 = self.origin
        out = local.copy()
        out[:, 2] = local[:, 2] + np.array([x0, y0]) - local[:, :2] @ np.array([x0, y0])
        return out

    def steady(self, frame: Frame, region) -> tuple[Frame, np.ndarray]:
        """The frame brought onto the reference (a new :class:`Frame`), and the image affine used."""
        luma = frame.luma[region.y0:region.y1, region.x0:region.x1]
        identity = np.array([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0]])
        matrix = self.image_matrix(self.matrix(luma)) if self.moving else identity
        if self.moving:
            y, cb, cr = (self.warp_plane(frame.luma, matrix), self.warp_plane(frame.cb, matrix, half=True),
                         self.warp_plane(frame.cr, matrix, half=True))
        else:
            y, cb, cr = frame.luma, frame.cb, frame.cr
        if self.exposure:
            gain = self.gain(y[region.y0:region.y1, region.x0:region.x1])
            y = np.clip(y.astype(np.float32) / gain + 0.5, 0, 255).astype(np.uint8)
        return Frame(frame.index, y, cb, cr, frame.time_s), matrix


def inverse_point(matrix: np.ndarray, x: float, y: float) -> tuple[float, float]:
    """The point of the reference ``(x, y)`` in the frame that ``matrix`` took to the reference.

    ``(x, y)`` in image coordinates (pixel centres at .5); ``matrix`` on OpenCV's pixel indices.
    """
    A, b = matrix[:, :2], matrix[:, 2]
    fx, fy = np.linalg.solve(A, np.array([x - 0.5, y - 0.5]) - b) + 0.5
    return float(fx), float(fy)
