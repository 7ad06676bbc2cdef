"""``ringwing camera calibrate / stereo / undistort`` and ``ringwing triangulate`` (issue 15).

The JSON keys the issue names, files OpenCV reads, and every bad input of the issue as one line on
standard error with exit code 2 and nothing written.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

cv2 = pytest.importorskip("cv2")

from ringwing.cli import main  # noqa: E402

DATA = Path(__file__).parent / "data" / "opencv_stereo"
NUMBERS = ("01", "02", "03", "04", "05", "06", "07", "08", "09", "11", "12", "13", "14")
LEFT = [str(DATA / f"left{n}.jpg") for n in NUMBERS]
RIGHT = [str(DATA / f"right{n}.jpg") for n in NUMBERS]
BOARD = ["--board", "9x6", "--square", "0.025"]


def _run(capsys, argv):
    code = main(argv)
    out, err = capsys.readouterr()
    return code, out, err


def _refused(capsys, argv, message, tmp_path=None):
    before = sorted(p.name for p in tmp_path.iterdir()) if tmp_path is not None else None
    code, _, err = _run(capsys, argv)
    assert code == 2, err
    assert len(err.strip().splitlines()) == 1 and err.startswith("ringwing: error: "), err
    assert message in err, err
    if tmp_path is not None:
        assert sorted(p.name for p in tmp_path.iterdir()) == before  # nothing half-written
    return err


def test_calibrate_prints_the_issues_keys_and_writes_a_file_opencv_reads(capsys, tmp_path):
    out_file = tmp_path / "cam.yaml"
    code, out, _ = _run(capsys, ["camera", "calibrate", *LEFT, *BOARD, "--out", str(out_file), "--json"])
    assert code == 0
    result = json.loads(out)
    assert {"rms_px", "camera_matrix", "distortion", "image_size", "views_used", "views_rejected"} <= set(
        result
    )
    assert result["image_size"] == [640, 480] and len(result["views_used"]) == 13
    assert np.array(result["camera_matrix"]).shape == (3, 3) and len(result["distortion"]) == 5
    assert 0.3 < result["rms_px"] < 0.5  # measured 0.409 px
    storage = cv2.FileStorage(str(out_file), cv2.FILE_STORAGE_READ)
    np.testing.assert_array_equal(storage.getNode("camera_matrix").mat(), result["camera_matrix"])
    storage.release()
    code, out, _ = _run(capsys, ["camera", "calibrate", *LEFT[:4], *BOARD])
    assert code == 0 and "left02.jpg: 1.1" in out  # the worst view named with its error


def test_stereo_and_triangulate(capsys, tmp_path):
    stereo_file = tmp_path / "stereo.yaml"
    code, out, _ = _run(capsys, ["camera", "stereo", "--left", *LEFT, "--right", *RIGHT, *BOARD, "--out",
                                 str(stereo_file), "--json"])  # fmt: skip
    assert code == 0
    result = json.loads(out)
    assert {"rms_px", "rotation", "translation_m", "baseline_m", "left", "right"} <= set(result)
    assert result["baseline_m"] == pytest.approx(np.linalg.norm(result["translation_m"]))
    assert result["left"]["image_size"] == [640, 480] and "views_used" in result["right"]
    # triangulate the chessboard's first corner row as two "tracks" of one moving point (the corners
    # of left01/right01, one per frame): the left and right cameras are synchronised (offset 0)
    from ringwing.experiment.camera import Board
    from ringwing.experiment.camera.sources import read_views

    board = Board(9, 6, 0.025)
    lv, rv = read_views(DATA / "left01.jpg", board)[0], read_views(DATA / "right01.jpg", board)[0]
    for name, view in (("a.csv", lv), ("b.csv", rv)):
        rows = (
            ["frame,t_s,x_px,y_px,status"]
            + [
                f"{i},{i / 30!r},{float(x) + 0.5!r},{float(y) + 0.5!r},found"  # Tracker: OpenCV + 0.5
                for i, (x, y) in enumerate(view.corners_px[:9])
            ]
        )
        (tmp_path / name).write_text("\n".join(rows) + "\n")
    csv = tmp_path / "points.csv"
    a, b = str(tmp_path / "a.csv"), str(tmp_path / "b.csv")
    code, out, _ = _run(capsys, ["triangulate", a, b, "--stereo", str(stereo_file), "--time-offset", "0",
                                 "--json", "--csv", str(csv)])  # fmt: skip
    assert code == 0
    points = json.loads(out)
    assert {"frame", "t_s", "x_m", "y_m", "z_m", "sigma_m", "time_offset_s"} <= set(points)
    assert points["time_offset_s"] == 0.0 and points["frame"] == list(range(9))
    xyz = np.array([points["x_m"], points["y_m"], points["z_m"]]).T
    assert np.mean(np.linalg.norm(np.diff(xyz, axis=0), axis=1)) == pytest.approx(0.025, rel=0.01)
    assert (
        csv.read_text()
        .splitlines()[0]
        .startswith("frame,t_s,x_m,y_m,z_m,sigma_m,sigma_x_m,sigma_y_m,sigma_z_m,cov_xx_m2")
    )


def test_undistort_a_tracker_project_and_refuse_another_image_size(capsys, tmp_path):
    from ringwing.experiment.tracker import CoordSystem, write_trk

    cam = tmp_path / "cam.yaml"
    assert _run(capsys, ["camera", "calibrate", *LEFT, *BOARD, "--out", str(cam)])[0] == 0
    coords = CoordSystem.fixed((320.0, 240.0), 0.0, 500.0)
    marks = {"ball": ([0, 1, 2], [100.0, 300.0, 600.0], [50.0, 240.0, 450.0])}
    small = write_trk(tmp_path / "small.trk", marks, coords=coords, delta_t_ms=1000 / 30, stepcount=3,
                      width=640, height=480)  # fmt: skip
    code, out, _ = _run(capsys, ["camera", "undistort", str(small), "--camera", str(cam), "--json"])
    assert code == 0
    moved = json.loads(out)
    assert abs(moved["x_px"][1] - 300.0) < 2 and abs(moved["x_px"][0] - 100.0) > 5  # the corner moves most
    big = write_trk(tmp_path / "big.trk", {"ball": ([0, 1], [100.0, 300.0], [50.0, 240.0])}, coords=coords,
                    delta_t_ms=1000 / 30, stepcount=2, width=1920, height=1080)  # fmt: skip
    _refused(
        capsys,
        ["camera", "undistort", str(big), "--camera", str(cam), "--csv", str(tmp_path / "u.csv")],
        "the images are 1920x1080 px but the calibration is for 640x480 px",
        tmp_path,
    )


def test_bad_input_is_one_line_and_exit_2(capsys, tmp_path):
    out = ["--out", str(tmp_path / "cam.yaml")]
    junk = tmp_path / "junk.mp4"
    junk.write_bytes(b"nothing of a video" * 20)
    _refused(capsys, ["camera", "calibrate", str(junk), *BOARD, *out], "junk.mp4: not a video file", tmp_path)
    empty = tmp_path / "empty.mp4"
    empty.write_bytes(b"")
    _refused(
        capsys, ["camera", "calibrate", str(empty), *BOARD, *out], "empty.mp4: the file is empty", tmp_path
    )
    import av

    from tests._render import encode

    container = av.open(str(tmp_path / "noframes.mkv"), "w")  # a video stream and no frame in it
    stream = container.add_stream("mpeg4", rate=30)
    stream.width, stream.height, stream.pix_fmt = 640, 480, "yuv420p"
    container.start_encoding()  # writes the header
    container.close()
    _refused(
        capsys,
        ["camera", "calibrate", str(tmp_path / "noframes.mkv"), *BOARD, *out],
        "noframes.mkv: not a video",
        tmp_path,
    )

    one = encode([np.zeros((480, 640, 3), np.uint8)], tmp_path / "one.mp4", fps=30, crf=20)
    _refused(
        capsys, ["camera", "calibrate", str(one), *BOARD, *out], "the video holds a single frame", tmp_path
    )
    _refused(
        capsys,
        ["camera", "calibrate", *LEFT[:3], "--board", "7x5", "--square", "0.025", *out],
        "the 7x5 board is found in 0 of 3 images, and a 9x6 board in the others: is --board 9x6?",
        tmp_path,
    )
    board = tmp_path / "other_board.png"  # a drawn board of 10x7 inner corners, seen at an angle
    squares = np.kron((np.indices((8, 11)).sum(axis=0) % 2) * 255, np.ones((30, 30))).astype(np.uint8)
    sheet = np.full((480, 640), 255, np.uint8)
    sheet[120:360, 155:485] = squares
    corners = np.float32([[0, 0], [640, 0], [640, 480], [0, 480]])
    warp = cv2.getPerspectiveTransform(corners, np.float32([[20, 10], [610, 40], [630, 470], [5, 450]]))
    seen = cv2.warpPerspective(sheet, warp, (640, 480), borderValue=255)
    cv2.imwrite(str(board), cv2.GaussianBlur(seen, (3, 3), 0))
    _refused(
        capsys,
        ["camera", "calibrate", *LEFT[:4], str(board), *BOARD, *out],
        "boards of different sizes are mixed: other_board.png shows a 10x7 board, left01.jpg the 9x6 one",
        tmp_path,
    )
    _refused(capsys, ["camera", "calibrate", *LEFT[:2], *BOARD, *out], "found in 2 of 2 images", tmp_path)
    small = tmp_path / "small.png"
    cv2.imwrite(str(small), cv2.resize(cv2.imread(LEFT[0], cv2.IMREAD_GRAYSCALE), (320, 240)))
    _refused(
        capsys,
        ["camera", "calibrate", *LEFT[:3], str(small), *BOARD, *out],
        "images of different sizes are mixed",
        tmp_path,
    )
    _refused(
        capsys, ["camera", "calibrate", *LEFT[:3], "--board", "9", "--square", "0.025"], "--board: '9' is not"
    )
    _refused(capsys, ["camera", "calibrate", *LEFT[:3], "--board", "9x6", "--square", "-1"], "--square: -1 m")
    _refused(
        capsys,
        [
            "camera",
            "stereo",
            "--left",
            *LEFT[:4],
            "--right",
            *RIGHT[:3],
            *BOARD,
            "--out",
            str(tmp_path / "s.yaml"),
        ],
        "4 left and 3 right images are not pairs",
        tmp_path,
    )
    _refused(
        capsys,
        ["camera", "calibrate", *LEFT[:3], *BOARD, "--out", str(tmp_path / "cam.txt")],
        "the suffix .txt is not allowed",
        tmp_path,
    )
    not_storage = tmp_path / "bad.yaml"
    not_storage.write_text("{ this: is: not yaml")
    _refused(
        capsys, ["triangulate", LEFT[0], LEFT[1], "--stereo", str(not_storage)], "bad.yaml: not an OpenCV"
    )
    _refused(capsys, ["camera"], "camera: choose a subcommand")
    _refused(
        capsys,
        ["camera", "stereo", "--left", *LEFT[:2], str(one), "--right", *RIGHT[:3], *BOARD],
        "one.mp4: not an image; the views of a stereo pair are images",
    )


def test_two_tracks_with_no_common_time(capsys, tmp_path):
    stereo_file = tmp_path / "stereo.yaml"
    assert _run(capsys, ["camera", "stereo", "--left", *LEFT[:5], "--right", *RIGHT[:5], *BOARD, "--out",
                         str(stereo_file)])[0] == 0  # fmt: skip
    for name, start in (("a.csv", 0.0), ("b.csv", 50.0)):
        rows = ["frame,t_s,x_px,y_px,status"] + [
            f"{i},{start + i / 30!r},{300 + i},{200 + i},found" for i in range(8)
        ]
        (tmp_path / name).write_text("\n".join(rows) + "\n")
    args = ["triangulate", str(tmp_path / "a.csv"), str(tmp_path / "b.csv"), "--stereo", str(stereo_file)]
    _refused(
        capsys,
        [*args, "--time-offset", "0", "--csv", str(tmp_path / "p.csv")],
        "have 0 common samples at a time offset of 0 s",
        tmp_path,
    )
    outside = tmp_path / "far.csv"
    outside.write_text("frame,t_s,x_px,y_px,status\n0,0.0,1500.0,900.0,found\n1,0.1,1510.0,905.0,found\n")
    _refused(
        capsys,
        ["triangulate", str(outside), str(tmp_path / "b.csv"), "--stereo", str(stereo_file)],
        "lies outside the 640x480 px image of the left calibration",
    )


def test_triangulate_into_the_launch_frame_and_compare(capsys, tmp_path):
    """A flight filmed by a synthetic pair: tracks (track-video CSVs, with the lens distortion), the pose
    from six known points (solvePnP), 3-D in the launch frame, and ringwing compare on the result."""
    import ringwing as rw
    from ringwing.experiment import synthetic
    from ringwing.experiment.camera import CameraModel, StereoModel
    from ringwing.experiment.camera.storage import write_stereo
    from ringwing.experiment.camera.synthetic import pose_looking_along_y

    k = np.array([[1408.0, 0, 1920], [0, 1408, 1080], [0, 0, 1]])
    camera = CameraModel(k, np.array([-0.05, 0.01, 0, 0, 0]), (3840, 2160), rms_px=0.5)
    (r_l, t_l), (r_r, t_r) = pose_looking_along_y((16, -22, 2)), pose_looking_along_y((24, -22, 2))
    rotation = r_r @ r_l.T
    write_stereo(tmp_path / "pair.yaml", StereoModel(camera, camera, rotation, t_r - rotation @ t_l, 0.5))
    flight = rw.simulate("xzylo-painted", rw.Launch(**synthetic.LAUNCH1))
    t = np.arange(0, 1.5, 1 / 60)
    truth = flight.at(t)[["x_m", "y_m", "z_m"]].to_numpy()
    for name, (r, tvec) in (("a.csv", (r_l, t_l)), ("b.csv", (r_r, t_r))):
        pixels, _ = cv2.projectPoints(
            truth.reshape(-1, 1, 3), cv2.Rodrigues(r)[0], tvec, k, camera.distortion
        )
        rows = ["frame,t_s,x_px,y_px,status"] + [
            f"{i},{float(ti) + 0.5!r},{float(x) + 0.5!r},{float(y) + 0.5!r},found"
            for i, (ti, (x, y)) in enumerate(zip(t, pixels.reshape(-1, 2), strict=True))
        ]  # the camera's clock: the launch at 0.5 s
        (tmp_path / name).write_text("\n".join(rows) + "\n")
    marks = np.array([[0, 0, 0], [10, 0, 0], [20, 0, 0], [30, 0, 0], [0, 2, 0], [0, 0, 1.4]], dtype=float)
    seen, _ = cv2.projectPoints(marks.reshape(-1, 1, 3), cv2.Rodrigues(r_l)[0], t_l, k, camera.distortion)
    lines = ["x_m,y_m,z_m,x_px,y_px"] + [
        f"{float(a)!r},{float(b)!r},{float(c)!r},{float(u) + 0.5!r},{float(v) + 0.5!r}"
        for (a, b, c), (u, v) in zip(marks, seen.reshape(-1, 2), strict=True)
    ]
    (tmp_path / "marks.csv").write_text("\n".join(lines) + "\n")
    out = tmp_path / "flight3d.csv"
    files = [str(tmp_path / name) for name in ("a.csv", "b.csv", "pair.yaml", "marks.csv")]
    argv = ["triangulate", *files[:2], "--stereo", files[2], "--time-offset", "0", "--world-points", files[3]]
    code, text, err = _run(capsys, [*argv, "--t0", "0.5", "--csv", str(out), "--json"])
    assert code == 0, err
    result = json.loads(text)
    assert result["coordinates"] == "world"
    np.testing.assert_allclose(result["left_camera_position_m"], [16, -22, 2], atol=1e-6)
    xyz = np.array([result["x_m"], result["y_m"], result["z_m"]]).T
    np.testing.assert_allclose(result["t_s"], t, atol=1e-12)
    assert np.max(np.abs(xyz - truth)) < 1e-6  # m: exact pixels, exact pose from the marks
    code, text, _ = _run(capsys, ["compare", str(out), "--no-corridor", "--json"])
    assert code == 0
    metrics = json.loads(text)["observed"][0]["metrics"]
    assert {"x_m", "y_m", "z_m"} <= set(metrics) and metrics["z_m"]["rmse"] < 1e-5
