"""Two cameras to 3-D (issue 15, item 5): triangulation, covariances, time offset, stereo calibration.

Closed forms on synthetic cameras (OpenCV's own projectPoints with lens distortion makes the
pixels), the first-order covariance against a Monte Carlo of the same pixel noise, the time offset
of two unsynchronised cameras with a known sub-frame offset, and the stereo calibration on
OpenCV's real stereo photographs (tests/data/opencv_stereo, Apache-2.0), whose 25 mm squares
the triangulation must give back.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

cv2 = pytest.importorskip("cv2")

from ringwing.experiment.camera import Board, CameraModel, StereoModel, stereo_calibrate, triangulate  # noqa: E402
from ringwing.experiment.camera.sources import read_all  # noqa: E402
from ringwing.experiment.camera.storage import read_stereo, write_stereo  # noqa: E402
from ringwing.experiment.camera.sync import (  # noqa: E402
    check_common_time,
    find_time_offset,
    triangulate_tracks,
)
from ringwing.experiment.camera.tracks import PixelTrack  # noqa: E402

DATA = Path(__file__).parent / "data" / "opencv_stereo"
NUMBERS = ("01", "02", "03", "04", "05", "06", "07", "08", "09", "11", "12", "13", "14")
K = np.array([[1400.0, 0, 960], [0, 1400, 540], [0, 0, 1]])
ROTATION_VECTOR = np.array([0.0, np.radians(20), 0.0])
T = np.array([-4.0, 0.1, 1.0])


def _pair() -> StereoModel:
    left = CameraModel(K, np.array([-0.12, 0.05, 0.0005, -0.0003, 0.0]), (1920, 1080))
    right = CameraModel(
        K * [[1.02], [1.02], [1]], np.array([-0.1, 0.04, -0.0004, 0.0002, 0.01]), (1920, 1080)
    )
    return StereoModel(left, right, cv2.Rodrigues(ROTATION_VECTOR)[0], T)


def _seen(model: CameraModel, rvec, tvec, points) -> np.ndarray:
    image, _ = cv2.projectPoints(points.reshape(-1, 1, 3), rvec, tvec, model.camera_matrix, model.distortion)
    return image.reshape(-1, 2)


def _flight(t):
    """A thrown object's path in the left camera's frame (m): a parabola under gravity along +y (down)."""
    t = np.asarray(t, dtype=float)
    return np.stack([-4 + 12 * t, 1.0 - 4 * t + 4.9 * t**2, 12 + 1.5 * t], axis=1)


def test_triangulation_gives_back_known_points_to_a_nanometre():
    stereo = _pair()
    points = np.random.default_rng(1).uniform([-2, -1, 8], [2, 1, 15], (60, 3))
    left = _seen(stereo.left, np.zeros(3), np.zeros(3), points)
    right = _seen(stereo.right, ROTATION_VECTOR, T, points)
    result = triangulate(stereo, left, right, 0.3)
    assert np.max(np.abs(result.points_m - points)) < 1e-9  # m
    assert np.max(result.residual_px) < 1e-6  # px


def test_the_covariance_matches_a_monte_carlo_of_the_pixel_noise():
    stereo = _pair()
    point = np.array([[0.5, -0.3, 11.0]])
    left = _seen(stereo.left, np.zeros(3), np.zeros(3), point)
    right = _seen(stereo.right, ROTATION_VECTOR, T, point)
    sigma = (0.4, 0.7)  # px, left and right
    first_order = triangulate(stereo, left, right, sigma).covariance_m2[0]
    rng = np.random.default_rng(5)
    n = 4000
    noisy_left = left + rng.normal(0, sigma[0], (n, 2))
    noisy_right = right + rng.normal(0, sigma[1], (n, 2))
    spread = np.cov(triangulate(stereo, noisy_left, noisy_right, sigma).points_m.T)
    # with 4000 draws a variance is known to sqrt(2/4000) = 2.2 %; measured ratios 1.016, 1.001, 1.021
    np.testing.assert_allclose(np.diag(spread), np.diag(first_order), rtol=0.08)
    assert np.linalg.eigvalsh(first_order).min() > 0
    assert first_order[2, 2] > 10 * first_order[0, 0]  # depth is the poorly seen direction


def _tracks(offset_s, noise_px, seed=2):
    stereo = _pair()
    rng = np.random.default_rng(seed)
    t_a = np.arange(48) / 60.0  # camera A: 60 fps
    t_b = np.arange(50) / 50.0 - 0.1  # camera B: 50 fps, started earlier, its own clock
    a = _seen(stereo.left, np.zeros(3), np.zeros(3), _flight(t_a)) + rng.normal(0, noise_px, (48, 2))
    b = _seen(stereo.right, ROTATION_VECTOR, T, _flight(t_b - offset_s)) + rng.normal(0, noise_px, (50, 2))
    a, b = a + 0.5, b + 0.5  # tracks count pixels as Tracker does: OpenCV's + 0.5 px
    return (
        stereo,
        PixelTrack("a", "a.csv", np.arange(48), t_a, a[:, 0], a[:, 1]),
        PixelTrack("b", "b.csv", np.arange(50), t_b, b[:, 0], b[:, 1]),
    )


def test_the_time_offset_is_found_from_the_tracks_to_a_fraction_of_a_frame():
    offset = 0.0123  # s: 0.74 of camera A's frames, 0.62 of B's
    stereo, a, b = _tracks(offset, 0.0)
    exact = find_time_offset(stereo, a, b, sigma_px=0.3)
    assert abs(exact.offset_s - offset) < 1e-6  # s, noise-free: the spline's own error only
    stereo, a, b = _tracks(offset, 0.3)
    noisy = find_time_offset(stereo, a, b, sigma_px=0.3)
    # measured: 0.01204 s (0.26 ms = 0.016 of A's frames off, 1.1 sigma), sigma 0.24 ms
    assert abs(noisy.offset_s - offset) < 3 * noisy.sigma_s
    assert abs(noisy.offset_s - offset) * 60 < 0.05  # of A's frames
    assert noisy.residual_px == pytest.approx(0.3 * np.sqrt(0.5), rel=0.4)  # noise left after the fit
    assert not noisy.runner_up_ratio < 10  # no other offset fits nearly as well
    result = triangulate_tracks(stereo, a, b, noisy.offset_s, 0.3)
    error = result.points_m - _flight(result.t_s)
    rms = np.sqrt(np.mean(np.sum(error**2, axis=1)))
    assert rms < 2 * np.sqrt(np.mean(result.sigma_m**2))  # the covariances describe the errors
    assert result.to_dict()["time_offset_s"] == noisy.offset_s


def test_two_tracks_with_no_common_time_are_refused():
    stereo, a, b = _tracks(0.0123, 0.0)
    with pytest.raises(ValueError, match=r"have 0 common samples at a time offset of 5 s"):
        check_common_time(a, b, 5.0)
    late = PixelTrack("late", "late.csv", b.frame, b.t_s + 100.0, b.x_px, b.y_px)
    with pytest.raises(ValueError, match=r"have no common time: no offset in \[0\.0000, 1\.0000\] s"):
        find_time_offset(stereo, a, late, search_s=(0.0, 1.0))


def test_stereo_calibration_on_real_photographs_measures_the_board(tmp_path):
    board = Board(9, 6, 0.025)
    left = read_all([DATA / f"left{n}.jpg" for n in NUMBERS], board)
    right = read_all([DATA / f"right{n}.jpg" for n in NUMBERS], board)
    stereo = stereo_calibrate(left, right, board)
    # measured: RMS 0.448 px; baseline 83.6 mm, almost all along x (a side-by-side rig)
    assert stereo.rms_px < 0.6
    assert 0.07 < stereo.baseline_m < 0.10 and abs(stereo.translation_m[0]) / stereo.baseline_m > 0.99
    assert len(stereo.pairs) == 13 and not stereo.rejected
    # the triangulated corners of every pair are 25 mm apart: measured mean 24.95 mm
    sides = []
    for lv, rv in zip(left, right, strict=True):
        grid = triangulate(stereo, lv.corners_px, rv.corners_px, 0.3).points_m.reshape(6, 9, 3)
        sides.append(np.linalg.norm(np.diff(grid, axis=1), axis=2).ravel())
    sides = np.concatenate(sides)
    assert abs(np.mean(sides) - 0.025) < 0.025 * 0.005  # within 0.5 % (0.125 mm)
    path = write_stereo(tmp_path / "stereo.yaml", stereo)
    back = read_stereo(path)
    np.testing.assert_array_equal(back.rotation, stereo.rotation)
    np.testing.assert_array_equal(back.translation_m, stereo.translation_m)
    np.testing.assert_array_equal(back.right.camera_matrix, stereo.right.camera_matrix)
    assert back.left.image_size == (640, 480)
    storage = cv2.FileStorage(str(path), cv2.FILE_STORAGE_READ)  # the keys of OpenCV's stereo_calib.cpp
    assert all(not storage.getNode(key).empty() for key in ("M1", "D1", "M2", "D2", "R", "T", "E", "F"))
    storage.release()


def test_stereo_views_that_are_not_pairs():
    board = Board(9, 6, 0.025)
    left = read_all([DATA / f"left{n}.jpg" for n in NUMBERS[:4]], board)
    right = read_all([DATA / f"right{n}.jpg" for n in NUMBERS[:3]], board)
    with pytest.raises(ValueError, match="4 left and 3 right images are not pairs"):
        stereo_calibrate(left, right, board)


def test_a_pair_of_different_cameras_keeps_both_image_sizes(tmp_path):
    stereo = _pair()
    small = CameraModel(stereo.right.camera_matrix / [[2], [2], [1]], stereo.right.distortion, (960, 540))
    mixed = StereoModel(stereo.left, small, stereo.rotation, stereo.translation_m, 0.4)
    back = read_stereo(write_stereo(tmp_path / "mixed.yaml", mixed))
    assert back.left.image_size == (1920, 1080) and back.right.image_size == (960, 540)


@settings(max_examples=40, deadline=None)
@given(
    st.lists(st.tuples(st.floats(-3, 3), st.floats(-1.5, 1.5), st.floats(6, 30)), min_size=1, max_size=20),
    st.floats(0.5, 8.0),
    st.floats(-0.3, 0.3),
)
def test_any_points_in_view_triangulate_back(points, baseline_m, toe_in_rad):
    """A property: points in front of both cameras of any side-by-side rig come back to 1e-9 m."""
    left = CameraModel(K, np.array([-0.12, 0.05, 0.0005, -0.0003, 0.0]), (1920, 1080))
    rvec = np.array([0.0, toe_in_rad, 0.0])
    rotation = cv2.Rodrigues(rvec)[0]
    translation = np.array([-baseline_m, 0.0, 0.0])
    stereo = StereoModel(left, left, rotation, translation)
    x = np.array(points, dtype=float)
    x = x[(x @ rotation.T + translation)[:, 2] > 1.0]  # in front of the right camera too
    if x.size == 0:
        return
    result = triangulate(
        stereo, _seen(left, np.zeros(3), np.zeros(3), x), _seen(left, rvec, translation, x), 0.5
    )
    assert np.max(np.abs(result.points_m - x)) < 1e-9
    assert np.all(np.isfinite(result.covariance_m2)) and np.all(result.sigma_m > 0)
