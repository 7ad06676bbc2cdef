"""Benchmark of the cameras (issue 15): calibration, stereo, triangulation and the time offset.

Run:  python benchmarks/cameras.py

Prints (median of 3 runs each, s, on the machine it runs on)
* the board's corners found in OpenCV's 13 left sample images (tests/data/opencv_stereo) and
  ``calibrateCamera`` on them;
* ``stereoCalibrate`` on the 13 pairs (each camera calibrated first);
* triangulation of 10,000 points with their covariances (a synthetic pair with lens distortion);
* the time offset between two cameras from two tracks of the whole flight of launch 1
  (4.3 s: 261 samples at 60 fps and 217 at 50 fps), scanned over every offset with 5 common
  samples and refined, with the offset's error against the truth in frames.
No targets are set by the issue; the figures go into docs/cameras.md.
"""

from __future__ import annotations

import statistics
import time
from pathlib import Path

import numpy as np

DATA = Path(__file__).resolve().parents[1] / "tests" / "data" / "opencv_stereo"
NUMBERS = ("01", "02", "03", "04", "05", "06", "07", "08", "09", "11", "12", "13", "14")


def _median_time(function, runs: int = 3):
    times, result = [], None
    for _ in range(runs):
        started = time.perf_counter()
        result = function()
        times.append(time.perf_counter() - started)
    return statistics.median(times), result


def main() -> int:
    import cv2

    import ringwing as rw
    from ringwing.experiment import synthetic
    from ringwing.experiment.camera import (
        Board,
        CameraModel,
        StereoModel,
        calibrate,
        stereo_calibrate,
        triangulate,
    )
    from ringwing.experiment.camera.sources import read_all
    from ringwing.experiment.camera.sync import find_time_offset
    from ringwing.experiment.camera.synthetic import pose_looking_along_y
    from ringwing.experiment.camera.tracks import PixelTrack

    board = Board(9, 6, 0.025)
    left_paths = [DATA / f"left{n}.jpg" for n in NUMBERS]
    right_paths = [DATA / f"right{n}.jpg" for n in NUMBERS]
    seconds, left = _median_time(lambda: read_all(left_paths, board))
    print(f"corners in 13 images (640x480): {seconds:.3f} s")
    seconds, model = _median_time(lambda: calibrate(left, board))
    print(f"calibrateCamera, 13 views: {seconds:.3f} s (RMS {model.rms_px:.3f} px)")
    right = read_all(right_paths, board)
    seconds, pair = _median_time(lambda: stereo_calibrate(left, right, board))
    print(
        f"stereoCalibrate with both cameras' calibrations, 13 pairs: {seconds:.3f} s "
        f"(RMS {pair.rms_px:.3f} px)"
    )

    k = np.array([[1408.0, 0, 1920], [0, 1408, 1080], [0, 0, 1]])
    camera = CameraModel(k, np.array([-0.05, 0.01, 0, 0, 0]), (3840, 2160))
    (r_l, t_l), (r_r, t_r) = pose_looking_along_y((16, -22, 2)), pose_looking_along_y((24, -22, 2))
    rotation = r_r @ r_l.T
    stereo = StereoModel(camera, camera, rotation, t_r - rotation @ t_l)
    world = np.random.default_rng(1).uniform([0, -1, 0], [40, 2, 5], (10_000, 3))

    def seen(r, t, points):
        image, _ = cv2.projectPoints(points.reshape(-1, 1, 3), cv2.Rodrigues(r)[0], t, k, camera.distortion)
        return image.reshape(-1, 2)

    left_px, right_px = seen(r_l, t_l, world), seen(r_r, t_r, world)
    seconds, _ = _median_time(lambda: triangulate(stereo, left_px, right_px, 1.0))
    print(
        f"triangulation of 10,000 points with covariances: {seconds:.3f} s "
        f"({seconds / 1e4 * 1e6:.1f} us a point)"
    )

    flight = rw.simulate("xzylo-painted", rw.Launch(**synthetic.LAUNCH1))
    offset = 0.0123
    t_a = np.arange(0, flight.t[-1], 1 / 60)
    t_b = np.arange(-0.3, flight.t[-1] - 0.3, 1 / 50)
    rng = np.random.default_rng(2)
    a = (
        seen(r_l, t_l, flight.at(t_a)[["x_m", "y_m", "z_m"]].to_numpy())
        + rng.normal(0, 1, (t_a.size, 2))
        + 0.5
    )
    truth_b = flight.at(np.clip(t_b - offset, 0, flight.t[-1]))[["x_m", "y_m", "z_m"]].to_numpy()
    b = seen(r_r, t_r, truth_b) + rng.normal(0, 1, (t_b.size, 2)) + 0.5
    track_a = PixelTrack("a", "a", np.arange(t_a.size), t_a, a[:, 0], a[:, 1])
    track_b = PixelTrack("b", "b", np.arange(t_b.size), t_b, b[:, 0], b[:, 1])
    seconds, found = _median_time(lambda: find_time_offset(stereo, track_a, track_b, sigma_px=1.0))
    print(
        f"time offset from {t_a.size} and {t_b.size} samples (1 px noise): {seconds:.2f} s; "
        f"{found.offset_s:.5f} s +- {found.sigma_s * 1e3:.3f} ms against {offset} s "
        f"({(found.offset_s - offset) * 60:+.4f} of A's frames)"
    )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
