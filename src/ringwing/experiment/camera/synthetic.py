"""A synthetic stereo pair filming a simulated flight: the 3-D observations of the identifiability study.

Two pinhole cameras with lens distortion (OpenCV's model) stand beside the launch plane and look
along +y at it (fig:coordinate-system: x downrange, y sideways, z up).  Each frame the ring's
centre is projected into both (``projectPoints``), Gaussian pixel noise of ``sigma_px`` is added,
and the pair is triangulated (:func:`.stereo.triangulate`, a covariance per point) and placed in
the launch frame with the left camera's pose: ``x_world = R^T (x_cam - t)``, ``Sigma_world = R^T
Sigma R``.  The result is a :class:`~ringwing.experiment.throws.Throw` of one
:class:`~ringwing.experiment.throws.PointChannel`.
"""

from __future__ import annotations

import numpy as np

from ..video._deps import require
from .intrinsics import CameraModel, Pose
from .stereo import StereoModel, triangulate

#: OpenCV's camera axes (x right, y down, z forward) for a camera looking along the launch frame's
#: +y: right is downrange (+x), down is -z.  World to camera.
LOOKING_ALONG_Y = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]])


def pose_looking_along_y(position_m) -> tuple[np.ndarray, np.ndarray]:
    """(R, t) with x_cam = R x_world + t for a camera at ``position_m`` looking along +y."""
    position = np.asarray(position_m, dtype=float)
    return LOOKING_ALONG_Y, -LOOKING_ALONG_Y @ position


def film_pair(
    trajectory,
    left: CameraModel,
    right: CameraModel,
    left_position_m,
    right_position_m,
    *,
    frame_rate_hz: float = 60.0,
    sigma_px: float = 1.0,
    seed=None,
):
    """Sample, project, noise and triangulate a trajectory (module docstring).

    Returns
    -------
    (t_s, points_m, covariance_m2, truth_m)
        Launch-frame points and covariances at the frames both cameras see, and the true points.
    """
    from scipy.interpolate import CubicSpline

    cv2 = require("cv2")
    t = np.asarray(trajectory["t_s"], dtype=float)
    frames = np.arange(0.0, t[-1], 1.0 / frame_rate_hz)
    truth = np.stack(
        [CubicSpline(t, np.asarray(trajectory[f"{a}_m"], dtype=float))(frames) for a in "xyz"], axis=1
    )
    r_left, t_left = pose_looking_along_y(left_position_m)
    r_right, t_right = pose_looking_along_y(right_position_m)
    seen = []
    for model, r, tvec in ((left, r_left, t_left), (right, r_right, t_right)):
        image, _ = cv2.projectPoints(
            truth.reshape(-1, 1, 3), cv2.Rodrigues(r)[0], tvec, model.camera_matrix, model.distortion
        )
        seen.append(image.reshape(-1, 2))
    inside = np.all(
        [
            (p[:, 0] >= 0) & (p[:, 0] < m.image_size[0]) & (p[:, 1] >= 0) & (p[:, 1] < m.image_size[1])
            for p, m in zip(seen, (left, right), strict=True)
        ],
        axis=0,
    )
    rng = None if seed is None else np.random.default_rng(seed)
    noisy = [
        p[inside] + (rng.normal(0.0, sigma_px, p[inside].shape) if rng is not None else 0.0) for p in seen
    ]
    rotation = r_right @ r_left.T
    stereo = StereoModel(left, right, rotation, t_right - rotation @ t_left)
    result = triangulate(stereo, noisy[0], noisy[1], sigma_px)
    pose = Pose(r_left, t_left, -r_left.T @ t_left)
    points, covariance = pose.to_world(result.points_m, result.covariance_m2)
    return frames[inside], points, covariance, truth[inside]


def synthetic_stereo_throw(
    launch,
    *,
    left_position_m=(16.0, -22.0, 2.0),
    right_position_m=(24.0, -22.0, 2.0),
    focal_px: float = 1408.0,
    image_size=(3840, 2160),
    sigma_px: float = 1.0,
    frame_rate_hz: float = 60.0,
    ring="xzylo-painted",
    aero="k-omega-sst",
    seed=None,
    start=None,
    name="throw",
):
    """A simulated flight seen by a stereo pair, as a Throw of 3-D points with covariances.

    The default pair: two 4K cameras 22 m from the launch plane (as the synthetic GoPro8), 8 m
    apart, 1408 px focal length (60 m of the plane across the image), lens distortion k1 = -0.05,
    1 px tracking noise, 60 fps.

    Returns
    -------
    (Throw, Flight)
    """
    from ...flight import simulate
    from ..throws import PointChannel, Throw

    width, height = image_size
    k = np.array([[focal_px, 0.0, width / 2], [0.0, focal_px, height / 2], [0.0, 0.0, 1.0]])
    camera = CameraModel(k, np.array([-0.05, 0.01, 0.0, 0.0, 0.0]), image_size)
    flight = simulate(ring, launch, aero=aero)
    t, points, covariance, _ = film_pair(
        flight.resample(0.001),
        camera,
        camera,
        left_position_m,
        right_position_m,
        frame_rate_hz=frame_rate_hz,
        sigma_px=sigma_px,
        seed=seed,
    )
    channel = PointChannel(t, points, covariance, label="stereo xyz")
    return Throw((channel,), start or launch, name), flight
