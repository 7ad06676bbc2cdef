"""Two cameras to 3-D: the stereo calibration, triangulation with a covariance per point.

:func:`stereo_calibrate` calibrates each camera on its own views (:func:`.intrinsics.calibrate`)
and then the pair's relative pose on the simultaneous views with ``stereoCalibrate``
(``CALIB_FIX_INTRINSIC``; OpenCV docs, calib3d): a point x_L in the left camera's frame is
``x_R = R x_L + T`` in the right camera's.  The 3-D frame of everything here is the left
camera's (x right, y down, z along the view, metres), as in OpenCV.

:func:`triangulate` undistorts both cameras' pixels (``undistortPoints``, P = K), triangulates
them with ``triangulatePoints`` (the linear DLT of Hartley & Zisserman, *Multiple View
Geometry*, 2nd ed., sec. 12.2) with ``P1 = K1 [I | 0]`` and ``P2 = K2 [R | T]``, and propagates
each camera's pixel uncertainty to first order: ``Sigma_X = G Sigma_px G^T`` with G (3 x 4) the
Jacobian of the whole map (u_L, v_L, u_R, v_R) -> X, lens distortion included, by central
differences of that map (H&Z sec. 5.2.1, forward propagation).  Its residual is the RMS distance
(px, undistorted) between each camera's point and the triangulated point reprojected.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..video._deps import require
from .board import Board
from .intrinsics import MIN_VIEWS, CameraModel, calibrate, ideal_pixels

#: Step of the central differences of the triangulation, px (the map is smooth on the scale of a
#: pixel; the truncation error goes with the step squared).
JACOBIAN_STEP_PX = 1e-3


@dataclass(frozen=True)
class StereoModel:
    """A calibrated camera pair: both cameras and the right camera's pose in the left's frame.

    Attributes
    ----------
    left, right : CameraModel
    rotation : ndarray (3, 3)
        ``x_R = R x_L + T`` (a rotation matrix: dimensionless).
    translation_m : ndarray (3,)
    rms_px : float or None
        ``stereoCalibrate``'s RMS reprojection error over both cameras' corners.
    pairs : tuple of (name, name)
        The pairs used (left image, right image).
    rejected : tuple of (name, reason)
    essential, fundamental : ndarray (3, 3) or None
        OpenCV's essential matrix (``[T]x R``, in m) and fundamental matrix (on homogeneous
        pixel coordinates); each is defined up to scale.
    """

    left: CameraModel
    right: CameraModel
    rotation: np.ndarray
    translation_m: np.ndarray
    rms_px: float | None = None
    pairs: tuple = ()
    rejected: tuple = ()
    essential: np.ndarray | None = None
    fundamental: np.ndarray | None = None

    def __post_init__(self):
        r = np.array(self.rotation, dtype=float)
        t = np.array(self.translation_m, dtype=float).reshape(-1)
        if r.shape != (3, 3) or not np.allclose(r @ r.T, np.eye(3), atol=1e-6) or not np.linalg.det(r) > 0:
            raise ValueError(f"R: {r.tolist()} is not a rotation matrix")
        if t.shape != (3,) or not np.all(np.isfinite(t)) or not np.linalg.norm(t) > 0:
            raise ValueError(f"T: {t.tolist()} is not a translation (three finite numbers, not all 0)")
        object.__setattr__(self, "rotation", r)
        object.__setattr__(self, "translation_m", t)

    @property
    def baseline_m(self) -> float:
        """Distance between the two camera centres, |T|."""
        return float(np.linalg.norm(self.translation_m))

    def projections(self) -> tuple[np.ndarray, np.ndarray]:
        """``P1 = K1 [I | 0]`` and ``P2 = K2 [R | T]`` (3 x 4, pixels of the undistorted images)."""
        p1 = self.left.camera_matrix @ np.hstack([np.eye(3), np.zeros((3, 1))])
        p2 = self.right.camera_matrix @ np.hstack([self.rotation, self.translation_m.reshape(3, 1)])
        return p1, p2

    def to_dict(self) -> dict:
        """The JSON of ``ringwing camera stereo``."""
        return {
            "rms_px": None if self.rms_px is None else float(self.rms_px),
            "rotation": self.rotation.tolist(),
            "translation_m": self.translation_m.tolist(),
            "baseline_m": self.baseline_m,
            "pairs_used": [list(pair) for pair in self.pairs],
            "pairs_rejected": [{"name": name, "reason": reason} for name, reason in self.rejected],
            "left": self.left.to_dict(),
            "right": self.right.to_dict(),
        }


def stereo_calibrate(left_views, right_views, board: Board) -> StereoModel:
    """Both cameras and their relative pose from simultaneous views of one board.

    Parameters
    ----------
    left_views, right_views : list of ViewCorners
        The i-th left and the i-th right image were taken at the same moment.
    board : Board

    Raises
    ------
    ValueError
        Views that are not pairs (different counts), sizes or boards mixed, the board found in
        both images of fewer than 3 pairs.
    """
    cv2 = require("cv2")
    left_views, right_views = list(left_views), list(right_views)
    if len(left_views) != len(right_views):
        raise ValueError(
            f"stereo: {len(left_views)} left and {len(right_views)} right images are not pairs; give the "
            "simultaneous images of both cameras in the same order"
        )
    left = calibrate(left_views, board)
    right = calibrate(right_views, board)
    pairs, rejected = [], []
    for lv, rv in zip(left_views, right_views, strict=True):
        missing = [side for side, view in (("left", lv), ("right", rv)) if view.corners_px is None]
        if missing:
            rejected.append(
                (f"{lv.name} + {rv.name}", f"no {board.label} board in the {' and '.join(missing)} image")
            )
        else:
            pairs.append((lv, rv))
    if len(pairs) < MIN_VIEWS:
        raise ValueError(
            f"stereo: the board is found in both images of {len(pairs)} of {len(left_views)} pairs; the pose "
            f"between the cameras needs at least {MIN_VIEWS}"
        )
    objects = [board.object_points().astype(np.float32) for _ in pairs]
    image_l = [lv.corners_px.astype(np.float32).reshape(-1, 1, 2) for lv, _ in pairs]
    image_r = [rv.corners_px.astype(np.float32).reshape(-1, 1, 2) for _, rv in pairs]
    criteria = (cv2.TERM_CRITERIA_COUNT + cv2.TERM_CRITERIA_EPS, 100, 1e-6)
    rms, _, _, _, _, r, t, e, f = cv2.stereoCalibrate(
        objects,
        image_l,
        image_r,
        left.camera_matrix,
        left.distortion,
        right.camera_matrix,
        right.distortion,
        left.image_size,
        flags=cv2.CALIB_FIX_INTRINSIC,
        criteria=criteria,
    )
    return StereoModel(
        left,
        right,
        r,
        np.asarray(t).reshape(3),
        float(rms),
        tuple((lv.name, rv.name) for lv, rv in pairs),
        tuple(rejected),
        e,
        f,
    )


def triangulate_points(stereo: StereoModel, left_px: np.ndarray, right_px: np.ndarray):
    """(n, 3) points from measured pixels (``triangulatePoints`` on the undistorted ones), and those."""
    cv2 = require("cv2")
    p1, p2 = stereo.projections()
    u1, u2 = ideal_pixels(stereo.left, left_px), ideal_pixels(stereo.right, right_px)
    homogeneous = cv2.triangulatePoints(p1, p2, u1.T.copy(), u2.T.copy())
    return (homogeneous[:3] / homogeneous[3]).T, u1, u2


def reproject(p: np.ndarray, points: np.ndarray) -> np.ndarray:
    """(n, 2) pixels of (n, 3) points through a 3 x 4 projection matrix."""
    image = np.hstack([points, np.ones((points.shape[0], 1))]) @ p.T
    return image[:, :2] / image[:, 2:3]


@dataclass(frozen=True)
class Triangulated:
    """Triangulated points in the left camera's frame, with their first-order covariances.

    Attributes
    ----------
    points_m : ndarray (n, 3)
    covariance_m2 : ndarray (n, 3, 3)
    residual_px : ndarray (n,)
        RMS over both cameras of the distance between the measured (undistorted) pixel and the
        point reprojected.
    """

    points_m: np.ndarray
    covariance_m2: np.ndarray
    residual_px: np.ndarray

    @property
    def sigma_m(self) -> np.ndarray:
        """sqrt(trace Sigma): the RMS 3-D error of each point, m."""
        return np.sqrt(np.trace(self.covariance_m2, axis1=1, axis2=2))


def _pixels(values, name: str) -> np.ndarray:
    array = np.asarray(values, dtype=float)
    if array.ndim != 2 or array.shape[1] != 2:
        raise ValueError(f"{name}: pixels must be (n, 2), got shape {array.shape}")
    if not np.all(np.isfinite(array)):
        raise ValueError(f"{name}: every pixel position must be finite (drop the frames without one)")
    return array


def triangulate(stereo: StereoModel, left_px, right_px, sigma_px=(0.5, 0.5)) -> Triangulated:
    """3-D points from matching pixels of the two cameras (module docstring).

    Parameters
    ----------
    stereo : StereoModel
    left_px, right_px : array (n, 2)
        Measured pixels (with the lens distortion) of the same points at the same moments.
    sigma_px : float or (float, float)
        One-sigma uncertainty of each pixel coordinate of the left and the right camera, px.
    """
    left, right = _pixels(left_px, "left"), _pixels(right_px, "right")
    if left.shape != right.shape:
        raise ValueError(f"triangulate: {left.shape[0]} left and {right.shape[0]} right points")
    sigmas = np.broadcast_to(np.asarray(sigma_px, dtype=float), (2,))
    if not np.all(np.isfinite(sigmas)) or np.any(sigmas <= 0):
        raise ValueError(f"sigma_px: {sigmas.tolist()} must be finite and > 0 px")
    points, u1, u2 = triangulate_points(stereo, left, right)
    p1, p2 = stereo.projections()
    e1 = np.sum((reproject(p1, points) - u1) ** 2, axis=1)
    e2 = np.sum((reproject(p2, points) - u2) ** 2, axis=1)
    residual = np.sqrt((e1 + e2) / 2)
    n = left.shape[0]
    jacobian = np.empty((n, 3, 4))
    h = JACOBIAN_STEP_PX
    for k in range(4):
        step = np.zeros((n, 4))
        step[:, k] = h
        plus = np.hstack([left, right]) + step
        minus = np.hstack([left, right]) - step
        forward, _, _ = triangulate_points(stereo, plus[:, :2], plus[:, 2:])
        backward, _, _ = triangulate_points(stereo, minus[:, :2], minus[:, 2:])
        jacobian[:, :, k] = (forward - backward) / (2 * h)
    weights = np.repeat(sigmas**2, 2)
    covariance = np.einsum("nik,k,njk->nij", jacobian, weights, jacobian)
    return Triangulated(points, covariance, residual)
