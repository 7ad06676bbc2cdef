"""Video input, calibrations and the Tracker project (issue 10: bad input, world coordinates, --trk).

Bad input names what is wrong: a file that is not a video, an empty one, one without a video
stream, a region outside the frame, a start after the end, a frame beyond the last, no moving
object (with the frames searched).  World coordinates come from a Tracker project's coordinate
system (the experiment readers' transform), an origin, scale and angle, or two calibration
points.  The Tracker project written is read back by the project's own reader.
"""

import math

import numpy as np
import pytest

pytest.importorskip("cv2", reason='the video tests need pip install "ringwing[video]"')
pytest.importorskip("av", reason='the video tests need pip install "ringwing[video]"')

from ringwing.experiment import CoordSystem, read_trk, write_trk
from ringwing.experiment.video import NoObjectFound, VideoReader, calibration, track, write_video_trk
from tests import _render as render

CLEAN = render.Shot(duration_s=0.2)
HIDDEN = render.Shot(duration_s=0.2, occluder=(250, 0, 380, 300))


@pytest.fixture(scope="module")
def still(tmp_path_factory):
    """Ten frames of the scene without the ring: nothing moves."""
    path = tmp_path_factory.mktemp("still") / "still.mp4"
    background = render.background_image(320, 180)
    return render.encode((background for _ in range(10)), path, 30, 18)


def test_not_a_video(tmp_path):
    path = tmp_path / "notes.mp4"
    path.write_text("a text file, not a video\n")
    with pytest.raises(ValueError, match=r"notes\.mp4: not a video file that FFmpeg can read"):
        VideoReader(path)


@pytest.mark.parametrize("kind", ["empty", "missing", "folder"])
def test_empty_missing_or_folder(tmp_path, kind):
    path = tmp_path / "clip.mp4"
    if kind == "empty":
        path.write_bytes(b"")
    elif kind == "folder":
        path.mkdir()
    message = {"empty": "the file is empty", "missing": "no such file", "folder": "is a folder"}[kind]
    with pytest.raises(ValueError, match=message):
        track(path)


def test_a_file_without_video_frames(tmp_path):
    """An MP4 holding only sound (the nearest thing to an empty video that a muxer writes)."""
    import av

    path = tmp_path / "sound.mp4"
    with av.open(str(path), "w") as container:
        stream = container.add_stream("aac", rate=8000)
        for i in range(10):
            frame = av.AudioFrame.from_ndarray(np.zeros((1, 1024), np.float32), format="fltp", layout="mono")
            frame.sample_rate, frame.pts = 8000, i * 1024
            for packet in stream.encode(frame):
                container.mux(packet)
        for packet in stream.encode():
            container.mux(packet)
    with pytest.raises(ValueError, match="holds no video stream"):
        VideoReader(path)


@pytest.mark.parametrize(("kwargs", "message"), [
    ({"roi": (600, 0, 100, 100)}, r"roi: x=600, y=0, width=100, height=100 reaches outside the 640x360"),
    ({"roi": (0, 0, 0, 10)}, "must be > 0 pixels"),
    ({"roi": (0, 0, 10)}, "four whole numbers"),
    ({"start_frame": 9, "end_frame": 3}, "start_frame: 9 is after end_frame 3"),
    ({"end_frame": 13}, r"end_frame: 13 is beyond the last frame .* 13 frames, 0 to 12"),
    ({"start_frame": -1}, "start_frame: -1 must be a whole number >= 0"),
    ({"first": (700, 10)}, "first: .* lies outside the region searched"),
    ({"colour": "purple"}, "colour: 'purple' is not known"),
    ({"colour": (128, 128, 128)}, "is grey"),
    ({"background": "fancy"}, "background: 'fancy' is not known"),
])
def test_bad_arguments_name_what_is_wrong(kwargs, message):
    clip = render.rendered(CLEAN)
    with pytest.raises(ValueError, match=message):
        track(clip.path, **kwargs)


def test_no_moving_object_names_the_frames_searched(still):
    searched = r"no moving object found in frames 0 to 9 inside x 0\.\.320, y 0\.\.180"
    with pytest.raises(NoObjectFound, match=searched):
        track(still)
    with pytest.raises(NoObjectFound, match="frames 2 to 5"):
        track(still, start_frame=2, end_frame=5)


def test_frames_above_the_size_limit_are_refused_before_decoding(monkeypatch, capsys):
    """Issue 17, item 1: every reader has a size limit, the video's on the frame (8K video).

    The shipped real clip (640 x 480, tests/data/real) under a limit of 640 x 479 pixels: refused,
    naming the file, its frame size and the limit, by the API and (exit 2, one line) the CLI."""
    from ringwing.cli import main
    from ringwing.experiment.video import reader

    clip = "tests/data/real/toss15.mp4"
    assert VideoReader(clip).info.width * VideoReader(clip).info.height == 640 * 480
    monkeypatch.setattr(reader, "MAX_FRAME_PIXELS", 640 * 479)
    with pytest.raises(ValueError, match=r"toss15.mp4: frames of 640 x 480 pixels; at most 306,560 pixels"):
        VideoReader(clip)
    assert main(["track-video", clip]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "frames of 640 x 480 pixels" in err[0]


def test_reader_streams_only_what_is_asked():
    clip = render.rendered(CLEAN)
    reader = VideoReader(clip.path)
    assert [f.index for f in reader.frames(4, 6)] == [4, 5, 6]
    assert [f.index for f in reader.frames(0, 12, only={1, 7})] == [1, 7]
    frame = next(reader.frames(2, 2))
    assert frame.luma.shape == (360, 640) and frame.cb.shape == frame.cr.shape == (180, 320)
    assert VideoReader(clip.path, frame_rate_hz=960).info.frame_rate_hz == 960


# ---------------------------------------------------------------------------- calibrations


def test_fixed_calibration_is_trackers_transform():
    coords = calibration.fixed((100, 300), 200.0, 10.0)
    # Tracker's ImageCoordSystem: a point 1 m along the world x axis, 10 deg counter-clockwise on screen
    x, y = coords.to_image([0], [1.0], [0.0])
    assert x[0] == pytest.approx(100 + 200 * math.cos(math.radians(10)))
    assert y[0] == pytest.approx(300 - 200 * math.sin(math.radians(10)))
    with pytest.raises(ValueError, match="scale: 0 must be a finite number > 0"):
        calibration.fixed((0, 0), 0)


def test_two_calibration_points_and_their_distance():
    coords = calibration.from_points((100, 400), (500, 100), 2.5)  # 500 px apart, up and to the right
    wx, wy = coords.to_world([0, 0], [100, 500], [400, 100])
    assert np.allclose(wx, [0, 2.5]) and np.allclose(wy, [0, 0], atol=1e-12)
    level = calibration.from_points((100, 400), (500, 100), 2.5, align=False)
    wx, wy = level.to_world([0], [500], [100])
    assert wx[0] == pytest.approx(400 / 200) and wy[0] == pytest.approx(300 / 200)
    with pytest.raises(ValueError, match="coincide"):
        calibration.from_points((1, 1), (1, 1), 1.0)


def test_calibration_from_a_tracker_project_in_centimetres(tmp_path):
    """A project whose world unit is cm: the same image point, the same place in metres."""
    path = tmp_path / "cm.trk"
    coords_cm = CoordSystem.fixed((320.0, 200.0), 5.0, 1.6)  # 1.6 px per cm
    write_trk(path, {"stick": ([0], [320.0], [200.0])}, coords=coords_cm, delta_t_ms=1000 / 60, stepcount=10,
              length_unit="cm")
    metres = calibration.from_trk(path)
    x_cm, y_cm = coords_cm.to_world([3], [500.0], [100.0])
    x_m, y_m = metres.to_world([3], [500.0], [100.0])
    assert x_m[0] == pytest.approx(x_cm[0] / 100) and y_m[0] == pytest.approx(y_cm[0] / 100)


# ---------------------------------------------------------------------------- the Tracker project


def test_tracker_project_reads_back_with_the_video(tmp_path):
    """--trk: read by the project's own reader, the found frames are the track 'ring' in metres at the
    tracker's times, the bridged ones a separate track, and the video is named relative to the project."""
    import shutil

    clip = render.rendered(HIDDEN)
    video = tmp_path / "clips" / "launch.mp4"
    video.parent.mkdir()
    shutil.copy(clip.path, video)
    result = track(video)
    path = write_video_trk(tmp_path / "launch.trk", result, coords=clip.coords)
    project = read_trk(path)
    assert project.video_path == "clips/launch.mp4"
    assert [t.name for t in project.tracks] == ["ring", "ring (bridged)"]
    ring = project.track("ring").data
    x_m, y_m = result.world(clip.coords)
    found = result.found
    assert ring["frame"].tolist() == result.frame[found].tolist()
    assert np.allclose(ring["t_s"], result.t_s[found]) and np.allclose(ring["x_m"], x_m[found])
    assert np.allclose(ring["y_m"], y_m[found])
    bridged = project.track("ring (bridged)").data
    assert bridged["frame"].tolist() == result.frame[result.bridged].tolist()
    text = path.read_text()
    assert 'class="org.opensourcephysics.media.xuggle.XuggleVideo"' in text
    assert '<property name="video_framecount" type="int">13</property>' in text
    assert "org.opensourcephysics.media.core.VideoClipControl" in text


def test_an_uncalibrated_project_states_no_unit(tmp_path):
    """Without a calibration the project holds Tracker's default (1 pixel per unit) and no length unit:
    the reader asks for one instead of calling pixels metres."""
    clip = render.rendered(CLEAN)
    result = track(clip.path, start_frame=2, end_frame=8)
    path = write_video_trk(tmp_path / "plain.trk", result)
    with pytest.raises(ValueError, match="length unit is not in the file"):
        read_trk(path)
    with pytest.raises(ValueError, match=r"no calibration .* its positions are pixels"):
        read_trk(path, length_unit="m")  # issue 17: a unit does not make pixels lengths
    project = read_trk(path, length_unit="m", uncalibrated="pixels")
    data = project.track("ring").data
    assert np.allclose(data["x_m"], result.x_px) and np.allclose(data["y_m"], -result.y_px)
    assert data["frame"].tolist() == list(range(2, 9)) and np.allclose(data["t_s"], np.arange(2, 9) / 60)


def test_a_calibration_with_key_frames_is_not_written(tmp_path):
    clip = render.rendered(CLEAN)
    result = track(clip.path)
    moving = CoordSystem(((0, 0.0, 0.0), (5, 10.0, 0.0)), ((0, 1.0, 0.0),), ((0, 100.0, 100.0),))
    with pytest.raises(ValueError, match="key frames"):
        write_video_trk(tmp_path / "x.trk", result, coords=moving)


def test_the_package_imports_numpy_only():
    """Imported lazily: OpenCV, PyAV, pandas and scipy load on first use, not with the package."""
    import subprocess
    import sys

    code = ("import sys, ringwing.experiment.video, ringwing.cli.video; "
            "print(','.join(m for m in ('cv2', 'av', 'pandas', 'scipy') if m in sys.modules))")
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert result.stdout.strip() == ""


def test_a_missing_extra_names_it(monkeypatch, capsys):
    """Without the extra, the error (and the command line's one line) names what to install."""
    import sys

    from ringwing.cli import main
    from ringwing.experiment.video import _deps

    path = str(render.rendered(CLEAN).path)  # rendered (with PyAV) before PyAV goes missing
    monkeypatch.setitem(sys.modules, "av", None)  # an import of av now fails, as if not installed
    with pytest.raises(RuntimeError, match=r'needs av \(PyAV\): pip install "ringwing\[video\]"'):
        _deps.require("av")
    assert main(["track-video", path]) == 2
    assert capsys.readouterr().err.strip() == (
        'ringwing: error: video tracking needs av (PyAV): pip install "ringwing[video]"')
