"""``ringwing track-video`` and ``ringwing spin-rate`` (issue 10): outputs, calibrations, errors.

Bad input is one line on standard error and exit code 2, never a traceback; ``--json`` prints
the documented keys (``x_m``, ``y_m`` only when calibrated, ``null`` where nothing was seen).
"""

import argparse
import json

import numpy as np
import pytest

pytest.importorskip("cv2", reason='the video tests need pip install "ringwing[video]"')
pytest.importorskip("av", reason='the video tests need pip install "ringwing[video]"')

from ringwing.cli import build_parser, main
from ringwing.experiment import read_trk
from tests import _render as render

HIDDEN = render.Shot(duration_s=0.2, occluder=(250, 0, 380, 300))


@pytest.fixture(scope="module")
def clip():
    return render.rendered(HIDDEN)


def _json(capsys, argv):
    assert main(argv) == 0
    return json.loads(capsys.readouterr().out)


def test_json_has_the_documented_keys(clip, capsys):
    out = _json(capsys, ["track-video", str(clip.path), "--json"])
    assert {"frame", "t_s", "x_px", "y_px", "found"} <= set(out) and "x_m" not in out
    assert out["frame"] == list(range(13)) and out["found"] == (clip.truth["visible"] > 0).tolist()
    assert out["status"].count("bridged") == 3 and all(isinstance(v, float) for v in out["x_px"])
    assert np.allclose(out["x_px"], clip.truth["x_px"], atol=1.0)


def test_origin_scale_and_angle_give_metres(clip, capsys):
    (_, x0, y0), (_, scale, _) = clip.coords.origin_keys[0], clip.coords.scale_keys[0]
    out = _json(capsys, ["track-video", str(clip.path), "--json", "--origin", f"{x0},{y0}",
                         "--scale", str(scale), "--angle", "0"])
    assert np.allclose(out["x_m"], clip.truth["x_m"], atol=0.01)
    assert np.allclose(out["y_m"], clip.truth["y_m"], atol=0.01)


def test_calibration_from_a_trk_and_two_points(clip, capsys, tmp_path):
    (_, x0, y0), (_, scale, _) = clip.coords.origin_keys[0], clip.coords.scale_keys[0]
    written = tmp_path / "first.trk"
    assert main(["track-video", str(clip.path), "--trk", str(written), "--origin", f"{x0},{y0}", "--scale",
                 str(scale)]) == 0
    capsys.readouterr()
    from_trk = _json(capsys, ["track-video", str(clip.path), "--json", "--calibration", str(written)])
    points = _json(capsys, ["track-video", str(clip.path), "--json",
                            "--points", f"{x0},{y0},{x0 + scale},{y0}", "--distance", "1"])
    assert np.allclose(from_trk["x_m"], points["x_m"]) and np.allclose(from_trk["y_m"], points["y_m"])
    assert np.allclose(points["x_m"], clip.truth["x_m"], atol=0.01)


def test_trk_and_csv_outputs(clip, capsys, tmp_path):
    import pandas as pd

    trk, csv = tmp_path / "ring.trk", tmp_path / "ring.csv"
    argv = ["track-video", str(clip.path), "--trk", str(trk), "--csv", str(csv),
            "--origin", "0,360", "--scale", "160"]
    assert main(argv) == 0
    text = capsys.readouterr().out
    assert "found 10, bridged 3 (estimated), missing 0" in text
    project = read_trk(trk)
    assert project.video_path is not None and project.video_path.endswith(clip.path.name)
    table = pd.read_csv(csv)
    assert list(table.columns[:6]) == ["frame", "t_s", "x_px", "y_px", "status", "confidence"]
    assert {"x_m", "y_m"} <= set(table.columns) and table["status"].tolist().count("found") == 10
    assert np.allclose(project.track("ring").data["x_m"], table["x_m"][table["status"] == "found"], atol=1e-5)
    assert main(argv) == 0  # replacing is allowed, and said
    assert "replaced" in capsys.readouterr().err


def test_spin_rate_json(capsys):
    shot = render.Shot(fps=960, width=480, height=270, field_width_m=4.0, duration_s=0.25, spin_hz=60.0,
                       marker_width_m=0.015)
    out = _json(capsys, ["spin-rate", str(render.rendered(shot).path), "--json"])
    assert out["spin_hz"] == pytest.approx(60.0, rel=0.01) and out["uncertainty_hz"] > 0
    assert out["passes"] == len(out["pass_frames"]) >= 10 and out["frame_rate_hz"] == 960
    assert main(["spin-rate", str(render.rendered(shot).path), "--fps", "480"]) == 0
    first = capsys.readouterr().out.splitlines()[0]
    assert first.startswith("spin ") and float(first.split()[1]) == pytest.approx(30.0, rel=0.01)


@pytest.mark.parametrize(("extra", "fragment"), [
    (["--roi", "600,0,100,100"], "--roi: x=600, y=0, width=100, height=100 reaches outside the 640x360"),
    (["--roi", "1,2,3"], "--roi: '1,2,3' must be X,Y,W,H"),
    (["--start-frame", "9", "--end-frame", "3"], "--start-frame: 9 is after --end-frame 3"),
    (["--end-frame", "99"], "--end-frame: 99 is beyond the last frame"),
    (["--roi", "0,0,40,40"], "no moving object found in frames 0 to 12 inside x 0..40, y 0..40"),
    (["--scale", "100"], "--scale/--angle: they need --origin X,Y"),
    (["--origin", "1,2"], "--origin: it needs --scale PX_PER_M"),
    (["--points", "0,0,10,0"], "--points: it needs --distance M"),
    (["--origin", "1,2", "--scale", "3", "--points", "0,0,1,1", "--distance", "1"], "give one calibration"),
    (["--calibration", "nowhere.trk"], "nowhere.trk"),
    (["--colour", "purple"], "--colour: 'purple' is not known"),
    (["--trk", "out.txt"], "--trk: 'out.txt': the suffix .txt is not allowed"),
    (["--first", "900,10"], "--first: (900.0, 10.0) lies outside the region searched"),
])
def test_bad_input_is_one_line_and_exit_2(clip, capsys, extra, fragment):
    assert main(["track-video", str(clip.path), *extra]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("ringwing: error: ") and fragment in err[0], err


@pytest.mark.parametrize(("content", "fragment"), [
    (b"", "the file is empty (0 bytes), not a video"),
    (b"plain text, not a video\n", "not a video file that FFmpeg can read"),
])
@pytest.mark.parametrize("command", ["track-video", "spin-rate"])
def test_files_that_are_no_video(tmp_path, capsys, content, fragment, command):
    path = tmp_path / "clip.mp4"
    path.write_bytes(content)
    assert main([command, str(path)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and fragment in err[0]


@pytest.mark.parametrize("command", ["track-video", "spin-rate"])
def test_every_flag_has_help_with_its_default(command):
    """As test_cli's rule for the other commands: a one-line description, every flag a help text that
    states its default when it has one."""
    parser = build_parser()
    (action,) = [a for a in parser._actions if a.dest == "command"]
    sub = action.choices[command]
    text = sub.format_help()
    assert sub.description and "\n" not in sub.description and "Traceback" not in text
    for flag in sub._actions:
        if isinstance(flag, argparse._HelpAction):
            continue
        assert flag.help, flag
        if flag.default not in (None, False, [], argparse.SUPPRESS) and flag.nargs != 0:
            assert "default" in flag.help, (command, flag.option_strings, flag.help)


def test_top_help_lists_the_video_group(capsys):
    assert main(["--help"]) == 0
    text = capsys.readouterr().out
    block = text[text.index("\nvideo:"):]
    assert "track-video " in block and "spin-rate " in block


def test_a_clip_without_a_thrown_object_is_one_line_and_exit_2(tmp_path, capsys):
    """A dark blob wandering at random (3 px steps every way, 16 frames) moves, but not as a thrown
    object does: no track, the one line says so and names the most plausible path (paths.py)."""
    image = render.background_image(320, 180)
    rng = np.random.default_rng(2)
    walk = np.cumsum(rng.normal(0.0, 3.0, (16, 2)), axis=0) + np.array([160.0, 90.0])
    y, x = np.mgrid[0:180, 0:320]
    frames = []
    for cx, cy in walk:
        frame = image.astype(np.float32)
        frame[(x - cx) ** 2 + (y - cy) ** 2 <= 25] = 30.0
        frames.append(frame.astype(np.uint8))
    path = render.encode(frames, tmp_path / "wander.mp4", 30, 18)
    assert main(["track-video", str(path)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "no thrown object found in frames 0 to 15" in err[0], err
    assert "the most plausible path (frames" in err[0] and "does not fly" in err[0]
