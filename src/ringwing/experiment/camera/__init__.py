"""The cameras' own geometry (issue 15): calibration, undistortion, pose, stereo and triangulation.

The paper measured in planes with a scale from calibration points and neglected the lenses
(sec:OpenIssues iii, iv ask for "two synchronized high resolution cameras" and corrections of
"camera induced errors").  This package does it with OpenCV (docs/cameras.md):

* :mod:`.board`: the chessboard (inner corners COLSxROWS as ``findChessboardCorners`` counts them)
  and its corners in one image, sub-pixel;
* :mod:`.intrinsics`: :func:`calibrate` (``calibrateCamera``, each view's reprojection error),
  :func:`undistort_points` (``undistortPoints`` with P = K), :func:`solve_pose` (``solvePnP``);
* :mod:`.stereo`: :func:`stereo_calibrate` (``stereoCalibrate``) and :func:`triangulate`
  (``triangulatePoints``, a covariance per point from each camera's pixel uncertainty);
* :mod:`.sync`: the time offset between two unsynchronised cameras from their tracks;
* :mod:`.tracks`: pixel tracks read from ``track-video`` CSV files and Tracker projects,
  undistorted;
* :mod:`.storage` and :mod:`.sources`: OpenCV's FileStorage files, images and videos (the I/O).

Needs the ``video`` extra (opencv-python-headless, PyAV), imported on first use.
"""

from .board import Board, find_corners
from .intrinsics import CameraModel, Pose, ViewCorners, calibrate, solve_pose, undistort_points
from .stereo import StereoModel, Triangulated, stereo_calibrate, triangulate

__all__ = [
    "Board",
    "CameraModel",
    "Pose",
    "StereoModel",
    "Triangulated",
    "ViewCorners",
    "calibrate",
    "find_corners",
    "solve_pose",
    "stereo_calibrate",
    "triangulate",
    "undistort_points",
]
