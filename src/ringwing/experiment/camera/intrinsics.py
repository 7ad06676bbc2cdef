"""One camera's own calibration: intrinsics and lens distortion from board views, and what follows.

:func:`calibrate` is OpenCV's ``calibrateCamera`` (Zhang's method with Brown-Conrady distortion
``k1 k2 p1 p2 k3``; OpenCV docs, "Camera Calibration and 3D Reconstruction") on the corners of
the views in which the board was found; each view's reprojection error is the RMS distance
(px) between its detected corners and the board's corners projected with the result
(``projectPoints``), the figure OpenCV's ``calibration.cpp`` sample lists as
``per_view_reprojection_errors``.  :func:`undistort_points` maps measured pixels to the pixels an
ideal pinhole camera with the same camera matrix would have seen (``undistortPoints`` with
``P = K``), and :func:`solve_pose` places the camera in a world frame from known points
(``solvePnP``).  Everything here takes and returns arrays: reading images and files is
:mod:`.sources` and :mod:`.storage`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ..video._deps import require
from .board import Board, fits_inside

#: Fewest views with the board found that a calibration accepts (the focal length, the principal
#: point and the distortion need the board seen in several orientations; OpenCV's sample warns
#: below 3 as well).
MIN_VIEWS = 3
#: Undistortion iterated until a step moves a point less than this (px), at most this many times.
UNDISTORT_EPS_PX = 1e-12
UNDISTORT_ITERATIONS = 200


@dataclass(frozen=True)
class ViewCorners:
    """One image of the board: its name, the image size and the corners found (None: not found).

    ``other_board`` is the (larger, smaller) inner-corner size of a board of another size seen in
    an image without the board (:func:`.board.other_board_size`), or None.
    """

    name: str
    image_size: tuple
    corners_px: np.ndarray | None
    other_board: tuple | None = None


@dataclass(frozen=True)
class CameraModel:
    """A calibrated camera: OpenCV's camera matrix and distortion, for one image size.

    Attributes
    ----------
    camera_matrix : ndarray, (3, 3)
        ``[[fx, 0, cx], [0, fy, cy], [0, 0, 1]]`` in pixels.
    distortion : ndarray
        OpenCV's ``k1, k2, p1, p2[, k3[, k4, k5, k6[, s1..s4[, tx, ty]]]]`` (dimensionless).
    image_size : (int, int)
        ``(width, height)`` in pixels the calibration holds for.
    rms_px : float or None
        ``calibrateCamera``'s RMS reprojection error over every corner of every view used.
    views : tuple of (name, rms_px)
        Each view used and its own reprojection error (px).
    rejected : tuple of (name, reason)
        Views not used, and why.
    board : Board or None
    extra : dict
        What a file read carried besides (its other keys).
    """

    camera_matrix: np.ndarray
    distortion: np.ndarray
    image_size: tuple
    rms_px: float | None = None
    views: tuple = ()
    rejected: tuple = ()
    board: Board | None = None
    extra: dict = field(default_factory=dict)

    def __post_init__(self):
        k = np.array(self.camera_matrix, dtype=float)
        d = np.array(self.distortion, dtype=float).reshape(-1)
        if k.shape != (3, 3) or not np.all(np.isfinite(k)) or not (k[0, 0] > 0 and k[1, 1] > 0):
            raise ValueError(f"camera_matrix: {k.tolist()} is not a 3x3 camera matrix with fx, fy > 0")
        if d.size not in (4, 5, 8, 12, 14) or not np.all(np.isfinite(d)):
            raise ValueError(
                f"distortion: {d.size} coefficients {d.tolist()}; OpenCV takes 4, 5, 8, 12 or 14 "
                "finite numbers"
            )
        width, height = (int(v) for v in self.image_size)
        if width < 1 or height < 1:
            raise ValueError(f"image_size: {self.image_size!r} must be (width, height) > 0 px")
        object.__setattr__(self, "camera_matrix", k)
        object.__setattr__(self, "distortion", d)
        object.__setattr__(self, "image_size", (width, height))

    def check_image_size(self, image_size, what: str) -> None:
        """Raise if ``what`` (an image, a video, a track) has another size than the calibration's."""
        size = tuple(int(v) for v in image_size)
        if size != self.image_size:
            raise ValueError(
                f"{what}: the images are {size[0]}x{size[1]} px but the calibration is for "
                f"{self.image_size[0]}x{self.image_size[1]} px; calibrate the camera at this size"
            )

    def to_dict(self) -> dict:
        """The JSON of ``ringwing camera calibrate``: rms_px, camera_matrix, distortion, image_size, views."""
        return {
            "rms_px": None if self.rms_px is None else float(self.rms_px),
            "camera_matrix": self.camera_matrix.tolist(),
            "distortion": self.distortion.tolist(),
            "image_size": list(self.image_size),
            "views_used": [{"name": name, "rms_px": float(rms)} for name, rms in self.views],
            "views_rejected": [{"name": name, "reason": reason} for name, reason in self.rejected],
        }


def _sizes_agree(views) -> tuple[int, int]:
    sizes = {}
    for view in views:
        sizes.setdefault(tuple(view.image_size), view.name)
    if len(sizes) > 1:
        listed = ", ".join(f"{name} is {w}x{h} px" for (w, h), name in sizes.items())
        raise ValueError(
            f"views: images of different sizes are mixed ({listed}); one calibration holds for one image size"
        )
    return next(iter(sizes))


def usable_views(views, board: Board, what: str = "views") -> tuple[list, list]:
    """The views with the board found (checked: one size, one board) and the rejected (name, reason)."""
    views = list(views)
    if not views:
        raise ValueError(f"{what}: no image given")
    _sizes_agree(views)
    n = board.columns * board.rows
    used, rejected, others = [], [], {}
    for view in views:
        if view.corners_px is None:
            reason = f"no {board.label} board found"
            if view.other_board is not None:
                others[view.name] = view.other_board
                a, b = view.other_board
                reason += f" (a {a}x{b} board is: a part of it, or another board)"
            rejected.append((view.name, reason))
            continue
        if view.corners_px.shape != (n, 2):
            raise ValueError(
                f"{view.name}: {view.corners_px.shape[0]} corners for a {board.label} board of {n}: "
                "boards of different sizes are mixed"
            )
        used.append(view)
    larger = {name: size for name, size in others.items() if not fits_inside(size, board)}
    if used and larger:
        name, size = next(iter(larger.items()))
        raise ValueError(
            f"{what}: boards of different sizes are mixed: {name} shows a {size[0]}x{size[1]} board, "
            f"{used[0].name} the {board.label} one; calibrate with one board"
        )
    sizes = set(others.values())
    if len(used) < MIN_VIEWS and len(sizes) == 1 and len(others) == len(views) - len(used):
        (size,) = sizes
        raise ValueError(
            f"{what}: the {board.label} board is found in {len(used)} of {len(views)} images, and a "
            f"{size[0]}x{size[1]} board in the others: is --board {size[0]}x{size[1]}? (COLSxROWS counts "
            "inner corners)"
        )
    if len(used) < MIN_VIEWS:
        names = ", ".join(name for name, _ in rejected) or "none"
        raise ValueError(
            f"{what}: the {board.label} board is found in {len(used)} of {len(views)} images "
            f"(not in: {names}); a calibration needs it in at least {MIN_VIEWS} views at different angles "
            "(is --board the count of inner corners, COLSxROWS?)"
        )
    return used, rejected


def calibrate(views, board: Board, *, flags: int = 0) -> CameraModel:
    """Intrinsics and distortion from the views of a board (module docstring).

    Parameters
    ----------
    views : list of ViewCorners
        Every image, found or not (the rejected are listed in the result).
    board : Board
    flags : int
        ``calibrateCamera`` flags (``cv2.CALIB_FIX_ASPECT_RATIO`` ...); 0 frees every coefficient
        of ``k1 k2 p1 p2 k3``.

    Raises
    ------
    ValueError
        No views, sizes mixed, boards of different sizes, the board in fewer than 3 views.
    """
    cv2 = require("cv2")
    used, rejected = usable_views(views, board)
    size = tuple(used[0].image_size)
    objects = [board.object_points().astype(np.float32) for _ in used]
    images = [v.corners_px.astype(np.float32).reshape(-1, 1, 2) for v in used]
    k0 = np.eye(3)
    rms, k, d, rvecs, tvecs = cv2.calibrateCamera(objects, images, size, k0, None, flags=flags)
    errors = [
        reprojection_rms_px(board.object_points(), v.corners_px, r, t, k, d)
        for v, r, t in zip(used, rvecs, tvecs, strict=True)
    ]
    extra = {
        "extrinsic_parameters": np.hstack([np.reshape(rvecs, (-1, 3)), np.reshape(tvecs, (-1, 3))]),
        "flags": int(flags),
    }
    return CameraModel(
        k,
        np.asarray(d).reshape(-1),
        size,
        float(rms),
        tuple((v.name, e) for v, e in zip(used, errors, strict=True)),
        tuple(rejected),
        board,
        extra,
    )


def reprojection_rms_px(object_points, image_points, rvec, tvec, camera_matrix, distortion) -> float:
    """RMS distance (px) between image points and the object points projected (``projectPoints``)."""
    cv2 = require("cv2")
    projected, _ = cv2.projectPoints(
        np.asarray(object_points, dtype=float).reshape(-1, 1, 3),
        np.asarray(rvec, dtype=float),
        np.asarray(tvec, dtype=float),
        np.asarray(camera_matrix, dtype=float),
        np.asarray(distortion, dtype=float),
    )
    residual = projected.reshape(-1, 2) - np.asarray(image_points, dtype=float).reshape(-1, 2)
    return float(math.sqrt(np.mean(np.sum(residual**2, axis=1))))


def undistort_points(model: CameraModel, x_px, y_px) -> tuple[np.ndarray, np.ndarray]:
    """Pixels as an ideal pinhole camera with the same camera matrix sees them (``undistortPoints``, P=K).

    NaN positions (frames without a measurement) stay NaN; nothing else changes length.
    """
    x = np.asarray(x_px, dtype=float).reshape(-1)
    y = np.asarray(y_px, dtype=float).reshape(-1)
    if x.shape != y.shape:
        raise ValueError(f"undistort: {x.size} x values for {y.size} y values")
    out_x, out_y = np.full(x.shape, np.nan), np.full(y.shape, np.nan)
    known = np.isfinite(x) & np.isfinite(y)
    if known.any():
        ideal = ideal_pixels(model, np.stack([x[known], y[known]], axis=1))
        out_x[known], out_y[known] = ideal.T
    return out_x, out_y


def ideal_pixels(model: CameraModel, pixels_px: np.ndarray) -> np.ndarray:
    """(n, 2) measured pixels to ideal ones: ``undistortPoints`` with P = K, iterated to convergence.

    OpenCV's default runs a fixed 5 iterations, which leaves errors of microns towards the corners
    of a distorted image (its documentation says so); here it iterates until a step moves less than
    :data:`UNDISTORT_EPS_PX`.
    """
    cv2 = require("cv2")
    points = np.asarray(pixels_px, dtype=float).reshape(-1, 1, 2)
    criteria = (cv2.TERM_CRITERIA_COUNT + cv2.TERM_CRITERIA_EPS, UNDISTORT_ITERATIONS, UNDISTORT_EPS_PX)
    k, d = model.camera_matrix, model.distortion
    if hasattr(cv2, "undistortPointsIter"):  # OpenCV 4: the iterated form has its own name
        ideal = cv2.undistortPointsIter(points, k, d, None, k, criteria)
    else:
        ideal = cv2.undistortPoints(points, k, d, P=k, criteria=criteria)
    return ideal.reshape(-1, 2)


@dataclass(frozen=True)
class Pose:
    """Where a camera stands in a world frame (``solvePnP``): x_cam = R x_world + t.

    Attributes
    ----------
    rotation : ndarray, (3, 3)
        World to camera (a rotation matrix: dimensionless).
    translation_m : ndarray, (3,)
    position_m : ndarray, (3,)
        The camera centre in the world frame, -R^T t.
    rms_px : float
        Reprojection error of the points used.
    """

    rotation: np.ndarray
    translation_m: np.ndarray
    position_m: np.ndarray
    rms_px: float = 0.0

    def to_world(self, points_m, covariance_m2=None):
        """Camera-frame points (n, 3) in the world frame, ``R^T (x - t)``, and covariances ``R^T S R``."""
        points = (np.asarray(points_m, dtype=float) - self.translation_m) @ self.rotation
        if covariance_m2 is None:
            return points, None
        r = self.rotation
        return points, np.einsum("ji,njk,kl->nil", r, np.asarray(covariance_m2, dtype=float), r)


def solve_pose(model: CameraModel, world_m, image_px) -> Pose:
    """The camera's pose from known world points (the launcher, marks on the floor) and their pixels.

    Parameters
    ----------
    model : CameraModel
    world_m : array (n, 3)
        The points in the world frame, m (n >= 4; four or more on one plane, or six in general).
    image_px : array (n, 2)
        Where the camera sees them (pixels as measured, with the lens distortion).

    Raises
    ------
    ValueError
        Fewer than 4 points, shapes that disagree, non-finite values, or no solution.
    """
    cv2 = require("cv2")
    world = np.asarray(world_m, dtype=float)
    image = np.asarray(image_px, dtype=float)
    if world.ndim != 2 or world.shape[1] != 3 or image.shape != (world.shape[0], 2):
        raise ValueError(
            f"pose: world points {world.shape} and image points {image.shape} must be (n, 3) and (n, 2)"
        )
    if world.shape[0] < 4:
        raise ValueError(f"pose: {world.shape[0]} points; solvePnP needs at least 4 known points")
    if not (np.all(np.isfinite(world)) and np.all(np.isfinite(image))):
        raise ValueError("pose: the points must be finite numbers")
    # SQPnP (Terzakis & Lourakis 2020) finds the global minimum for any n >= 3 points, where the
    # default (a DLT start for non-planar points) can settle in a wrong pose with few or collinear marks
    ok, rvec, tvec = cv2.solvePnP(
        world, image, model.camera_matrix, model.distortion, flags=cv2.SOLVEPNP_SQPNP
    )
    if not ok:
        raise ValueError("pose: solvePnP found no pose for these points")
    rvec, tvec = cv2.solvePnPRefineLM(world, image, model.camera_matrix, model.distortion, rvec, tvec)
    rotation, _ = cv2.Rodrigues(rvec)
    t = tvec.reshape(3)
    rms = reprojection_rms_px(world, image, rvec, tvec, model.camera_matrix, model.distortion)
    return Pose(rotation, t, -rotation.T @ t, rms)
