"""One camera's calibration on real photographs (issue 15, item 4).

The material: OpenCV's own stereo samples (tests/data/opencv_stereo, Apache-2.0, see its README):
13 real 640x480 photographs of a 9x6 chessboard with 25 mm squares, and the calibration OpenCV
ships beside them (left_intrinsics.yml, written by its calibration.cpp sample with
CALIB_FIX_ASPECT_RATIO).  Our calibration of the same images with the same flag is compared with
that published one; the tolerances are in pixels and radians and were not tuned to pass: the
corner detector of the OpenCV installed here is not the one that wrote the file (4.6 vs the
venv's), and the measured differences are stated beside each tolerance.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

cv2 = pytest.importorskip("cv2")

from ringwing.experiment.camera import Board, CameraModel, calibrate, solve_pose, undistort_points  # noqa: E402
from ringwing.experiment.camera.intrinsics import ViewCorners  # noqa: E402
from ringwing.experiment.camera.sources import read_all, read_views  # noqa: E402
from ringwing.experiment.camera.storage import read_camera, write_camera  # noqa: E402

DATA = Path(__file__).parent / "data" / "opencv_stereo"
NUMBERS = ("01", "02", "03", "04", "05", "06", "07", "08", "09", "11", "12", "13", "14")
BOARD = Board(9, 6, 0.025)


@pytest.fixture(scope="module")
def left_views():
    return read_all([DATA / f"left{n}.jpg" for n in NUMBERS], BOARD)


@pytest.fixture(scope="module")
def published():
    return read_camera(DATA / "left_intrinsics.yml")


def test_the_board_is_found_in_every_real_image(left_views):
    assert [v.name for v in left_views] == [f"left{n}.jpg" for n in NUMBERS]
    assert all(v.image_size == (640, 480) for v in left_views)
    assert all(v.corners_px is not None and v.corners_px.shape == (54, 2) for v in left_views)


def test_opencvs_own_file_is_read_as_opencv_wrote_it(published):
    # the numbers as written in left_intrinsics.yml (OpenCV's calibration.cpp sample)
    assert published.image_size == (640, 480)
    assert published.camera_matrix[0, 0] == 5.3591573396163199e02
    assert published.camera_matrix[1, 2] == 2.3557082909788173e02
    assert published.distortion[0] == -2.6637260909660682e-01
    assert published.rms_px == 3.9259098975581364e-01
    assert len(published.views) == 13 and published.views[1][1] == pytest.approx(1.18204820)
    assert published.board == Board(9, 6, 2.5000000372529030e-02)


def test_the_calibration_agrees_with_opencvs_published_one(left_views, published):
    ours = calibrate(left_views, BOARD, flags=cv2.CALIB_FIX_ASPECT_RATIO)
    k, k_pub = ours.camera_matrix, published.camera_matrix
    # measured: fx 536.109 vs 535.916 (0.19 px), cx 342.374 vs 342.283, cy 235.595 vs 235.571
    assert abs(k[0, 0] - k_pub[0, 0]) < 0.5  # px, 0.1 % of the focal length
    assert abs(k[0, 2] - k_pub[0, 2]) < 0.5 and abs(k[1, 2] - k_pub[1, 2]) < 0.5  # px
    assert k[0, 0] == k[1, 1]  # the aspect ratio held at 1, as the sample did
    # measured: k1 -0.2653 vs -0.2664, k2 -0.045 vs -0.039
    assert abs(ours.distortion[0] - published.distortion[0]) < 0.01
    assert abs(ours.distortion[1] - published.distortion[1]) < 0.05
    # RMS over every corner: measured 0.409 px vs 0.393 px
    assert abs(ours.rms_px - published.rms_px) < 0.05
    # each view's reprojection error, in the sample's definition (RMS per view); measured largest
    # difference 0.081 px (left13), and both find left02 the worst view by far (1.22 vs 1.18 px)
    ours_views = np.array([e for _, e in ours.views])
    published_views = np.array([e for _, e in published.views])
    assert np.max(np.abs(ours_views - published_views)) < 0.1
    assert np.argmax(ours_views) == np.argmax(published_views) == 1
    # the first view's pose (rvec, tvec) against the file's extrinsic_parameters row
    row = [1.6866673097722978e-01, 2.7567195383689680e-01, 1.3463666677617407e-02,
           -7.5217911266918208e-02, -1.0895943925991841e-01, 3.9970206949907272e-01]  # fmt: skip
    pose = ours.extra["extrinsic_parameters"][0]
    np.testing.assert_allclose(pose[:3], row[:3], atol=2e-3)  # rad
    np.testing.assert_allclose(pose[3:], row[3:], atol=5e-4)  # m


def test_the_file_written_is_opencvs_and_reads_back_exactly(left_views, tmp_path):
    model = calibrate(left_views, BOARD)
    path = write_camera(tmp_path / "cam.yaml", model)
    storage = cv2.FileStorage(str(path), cv2.FILE_STORAGE_READ)  # OpenCV itself reads it
    np.testing.assert_array_equal(storage.getNode("camera_matrix").mat(), model.camera_matrix)
    assert storage.getNode("distortion_coefficients").mat().shape == (5, 1)
    assert int(storage.getNode("image_width").real()) == 640
    assert storage.getNode("avg_reprojection_error").real() == model.rms_px
    storage.release()
    back = read_camera(path)
    np.testing.assert_array_equal(back.camera_matrix, model.camera_matrix)
    np.testing.assert_array_equal(back.distortion, model.distortion)
    assert back.views == model.views and back.image_size == model.image_size and back.board == BOARD
    assert not list(tmp_path.glob(".*tmp*"))  # written whole: no temporary left


def test_a_ros_style_file_with_plain_matrices_is_read(tmp_path):
    # the layout ROS's camera_calibration writes (ost.yaml): matrices as rows/cols/data maps
    path = tmp_path / "ost.yaml"
    path.write_text(
        "%YAML:1.0\nimage_width: 640\nimage_height: 480\ncamera_name: narrow_stereo\n"
        "camera_matrix:\n  rows: 3\n  cols: 3\n"
        "  data: [536.1, 0.0, 342.4, 0.0, 536.1, 235.6, 0.0, 0.0, 1.0]\n"
        "distortion_model: plumb_bob\n"
        "distortion_coefficients:\n  rows: 1\n  cols: 5\n  data: [-0.265, -0.045, 0.0018, -0.0003, 0.25]\n"
    )
    model = read_camera(path)
    assert model.camera_matrix[0, 2] == 342.4 and model.distortion.tolist() == [
        -0.265,
        -0.045,
        0.0018,
        -0.0003,
        0.25,
    ]


def test_undistortion_inverts_opencvs_projection():
    # closed form: a point projected with the distortion (projectPoints) undistorts to where a pinhole
    # camera with the same matrix sees it, K [x/z, y/z, 1]
    k = np.array([[1400.0, 0, 960], [0, 1400, 540], [0, 0, 1]])
    d = np.array([-0.28, 0.09, 0.0006, -0.0004, -0.01])
    model = CameraModel(k, d, (1920, 1080))
    points = np.random.default_rng(3).uniform([-1.2, -0.7, 2.0], [1.2, 0.7, 2.5], (200, 3))
    seen, _ = cv2.projectPoints(points.reshape(-1, 1, 3), np.zeros(3), np.zeros(3), k, d)
    x, y = undistort_points(model, *seen.reshape(-1, 2).T)
    pinhole = points[:, :2] / points[:, 2:] * 1400 + [960, 540]
    assert np.max(np.hypot(x - pinhole[:, 0], y - pinhole[:, 1])) < 1e-8  # px
    x, y = undistort_points(model, [100.0, np.nan], [50.0, np.nan])
    assert np.isnan(x[1]) and np.isnan(y[1]) and np.isfinite(x[0])  # nothing invented, nothing dropped


def test_the_pose_from_known_points(left_views):
    # synthetic: six world points (the launcher and floor marks), a camera 6 m away
    k = np.array([[1000.0, 0, 640], [0, 1000, 360], [0, 0, 1]])
    model = CameraModel(k, np.array([-0.1, 0.02, 0, 0, 0]), (1280, 720))
    world = np.array([[0, 0, 0], [4, 0, 0], [8, 0, 0], [0, 2, 0], [4, 2, 0], [0, 0, 1.4]], dtype=float)
    rvec, tvec = np.array([0.1, -0.2, 0.05]), np.array([-4.0, -0.5, 8.0])
    image, _ = cv2.projectPoints(world.reshape(-1, 1, 3), rvec, tvec, k, model.distortion)
    pose = solve_pose(model, world, image.reshape(-1, 2))
    rotation, _ = cv2.Rodrigues(rvec)
    # SQPnP and Levenberg-Marquardt: measured 2e-11 m and 4e-10 px
    np.testing.assert_allclose(pose.translation_m, tvec, rtol=0, atol=1e-9)  # m
    np.testing.assert_allclose(pose.position_m, -rotation.T @ tvec, rtol=0, atol=1e-9)  # m
    assert pose.rms_px < 1e-6  # px
    # real: the board's corners in left01.jpg give the pose calibrateCamera found for that view
    ours = calibrate(left_views, BOARD)
    real = solve_pose(ours, BOARD.object_points(), left_views[0].corners_px)
    np.testing.assert_allclose(real.translation_m, ours.extra["extrinsic_parameters"][0][3:], atol=1e-6)
    with pytest.raises(ValueError, match="3 points; solvePnP needs at least 4"):
        solve_pose(model, world[:3], image.reshape(-1, 2)[:3])


def test_views_without_the_board_are_refused_by_name(tmp_path, left_views):
    blank = tmp_path / "wall.png"
    cv2.imwrite(str(blank), np.full((480, 640), 128, np.uint8))
    views = [*left_views[:4], *read_views(blank, BOARD)]
    model = calibrate(views, BOARD)
    assert [name for name, _ in model.views] == [f"left{n}.jpg" for n in NUMBERS[:4]]
    assert model.rejected == (("wall.png", "no 9x6 board found"),)
    assert model.to_dict()["views_rejected"] == [{"name": "wall.png", "reason": "no 9x6 board found"}]


def test_bad_views(tmp_path, left_views):
    with pytest.raises(
        ValueError,
        match=r"found in 2 of 3 images \(not in: wall\.png\); a calibration needs it in at "
        r"least 3",
    ):
        calibrate([*left_views[:2], ViewCorners("wall.png", (640, 480), None)], BOARD)
    small = ViewCorners("small.jpg", (320, 240), left_views[0].corners_px / 2)
    with pytest.raises(
        ValueError,
        match=r"images of different sizes are mixed \(left01\.jpg is 640x480 px, small\.jpg "
        r"is 320x240 px\)",
    ):
        calibrate([*left_views[:3], small], BOARD)
    other = ViewCorners("other.jpg", (640, 480), left_views[0].corners_px[:35])
    with pytest.raises(
        ValueError, match=r"other\.jpg: 35 corners for a 9x6 board of 54: boards of different sizes"
    ):
        calibrate([*left_views[:3], other], BOARD)
    with pytest.raises(ValueError, match="board: '9by6' is not COLSxROWS"):
        Board.parse("9by6", 0.025)
    with pytest.raises(ValueError, match=r"square 0\.0 m is not allowed"):
        Board.parse("9x6", 0.0)
    with pytest.raises(ValueError, match="for 640x480 px; calibrate the camera at this size"):
        calibrate(left_views, BOARD).check_image_size((1920, 1080), "clip.mp4")


def test_a_video_of_the_board_is_calibrated_frame_by_frame(tmp_path, left_views):
    from tests._render import encode

    frames = [
        np.repeat(cv2.imread(str(DATA / f"left{n}.jpg"), cv2.IMREAD_GRAYSCALE)[:, :, None], 3, axis=2)
        for n in NUMBERS
    ]
    video = encode(frames, tmp_path / "board.mp4", fps=2, crf=12)
    views = read_views(video, BOARD)
    assert [v.name for v in views] == [f"board.mp4 frame {i}" for i in range(13)]
    model = calibrate(views, BOARD)
    still = calibrate(left_views, BOARD)
    # the H.264 copy (crf 12) moves the corners by compression noise only: measured 0.03 px in fx,
    # RMS 0.408 px against 0.409 px for the stills
    assert abs(model.camera_matrix[0, 0] - still.camera_matrix[0, 0]) < 1.0  # px
    assert model.rms_px < 0.6  # px
    single = encode(frames[:1], tmp_path / "one.mp4", fps=2, crf=12)
    with pytest.raises(ValueError, match=r"one\.mp4: the video holds a single frame"):
        read_views(single, BOARD)
    junk = tmp_path / "junk.mp4"
    junk.write_bytes(b"not a video at all" * 10)
    with pytest.raises(
        ValueError, match=r"junk\.mp4: not a video file that FFmpeg can read .* \(neither an image nor"
    ):
        read_views(junk, BOARD)
    empty = tmp_path / "empty.mp4"
    empty.write_bytes(b"")
    with pytest.raises(ValueError, match=r"empty\.mp4: the file is empty"):
        read_views(empty, BOARD)
    broken = tmp_path / "broken.jpg"
    broken.write_bytes(b"\xff\xd8 not really")
    with pytest.raises(ValueError, match=r"broken\.jpg: not an image that OpenCV can read"):
        read_views(broken, BOARD)


def test_a_track_video_csv_is_undistorted_in_trackers_pixels(tmp_path, left_views):
    from ringwing.experiment.camera.tracks import read_pixel_track, undistort

    model = calibrate(left_views, BOARD)
    path = tmp_path / "tracked.csv"
    path.write_text(
        "frame,t_s,x_px,y_px,status,confidence\n"
        "0,0.0,20.5,30.5,found,0.9\n1,0.0333,,,missing,0\n2,0.0667,320.5,240.5,bridged,0\n3,0.1,600.0,450.0,found,0.8\n"
    )
    track = read_pixel_track(path)
    assert track.frame.tolist() == [0, 3]  # measured frames only: bridged and missing are not measurements
    moved = undistort(track, model)
    # OpenCV counts the top-left pixel's centre as (0, 0), Tracker and track-video as (0.5, 0.5)
    x, y = undistort_points(model, [20.0, 599.5], [30.0, 449.5])
    np.testing.assert_allclose(moved.x_px, x + 0.5, rtol=0, atol=1e-12)
    np.testing.assert_allclose(moved.y_px, y + 0.5, rtol=0, atol=1e-12)
    assert abs(moved.x_px[0] - 20.5) > 5  # a corner of this wide lens moves by pixels
    wrong = CameraModel(model.camera_matrix, model.distortion, (320, 240))
    with pytest.raises(
        ValueError, match=r"the pixel \(600\.0, 450\.0\) at t = 0\.1000 s lies outside the 320x240"
    ):
        undistort(track, wrong)
