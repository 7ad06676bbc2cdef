"""Tracking on real camera footage with a ball composited in (issue 15, 'Real test footage').

The clips (tests/data/real, made by tests/data/real/make_composites.py from OpenCV's sample
videos vtest.avi and tree.avi, Apache-2.0; see tests/data/real/README.md) keep the camera's own
noise, compression and blur; the ball's true sub-pixel centroid is known because it was drawn.
Too short a video or range (a single frame included) is refused in one line.  Targets of the
issue, in pixels: >= 98 % of the in-flight frames found, <= 0.5 px RMS (1.5 px
with heavy compression), no frame assigned to a distractor (a found position more than 3 px
from the ball).  Clips where the tracker misses the targets are marked xfail (strict, so that a
fix shows) with the figures measured when they were written.
"""

from pathlib import Path

import numpy as np
import pandas as pd
import pytest

pytest.importorskip("cv2", reason='the video tests need pip install "ringwing[video]"')
pytest.importorskip("av", reason='the video tests need pip install "ringwing[video]"')

from ringwing.cli import main
from ringwing.experiment import video

REAL = Path(__file__).parent / "data" / "real"
#: A found position this far from the ball is a distractor's (px).
DISTRACTOR_PX = 3.0


def measure(name: str) -> dict:
    """Found fraction of the in-flight frames, RMS over them (px), frames given to a distractor."""
    truth = pd.read_csv(REAL / f"{name}.csv")
    result = video.track(REAL / f"{name}.mp4")
    flight = truth["in_flight"].to_numpy() == 1
    error = np.hypot(result.x_px - truth["x_px"].to_numpy(), result.y_px - truth["y_px"].to_numpy())
    hit = result.found & flight & (error <= DISTRACTOR_PX)
    wrong = result.found & ~(error <= DISTRACTOR_PX) & (flight | (truth["hand"].to_numpy() == 0))
    return {"found": hit.sum() / flight.sum(), "rms": float(np.sqrt(np.mean(error[hit] ** 2))) if hit.any()
            else float("inf"), "wrong": int(wrong.sum()), "result": result, "truth": truth}


MISSED = {  # measured 2026-12-21 when written: on-ball fraction, RMS, frames on a distractor
    "grey30": "12 of 12 but 0.73 px RMS: 0.1-0.6 px in frames 0-10, 2.3 px in frame 11 beside the walkers "
              "at the right edge",
    "shake30": "17 of 18 (94 %), 0.17 px RMS: frame 15 (after the exposure step) has no region on the "
               "ball and is bridged (0.6 px off)",
}
#: toss15 and toss15_heavy since merged regions are split (split.py): their frames where the ball's
#: region merged with the hand or the rolling ball are found, 11 of 11 (0.22 and 0.74 px RMS)
PASSING = ["tree_vfr", "fast15", "vfr30", "short10", "toss15", "toss15_heavy"]


@pytest.mark.parametrize("name", [*PASSING, *(
    pytest.param(n, marks=pytest.mark.xfail(strict=True, reason=r)) for n, r in MISSED.items())])
def test_composited_real_clip_targets(name):
    got = measure(name)
    limit = 1.5 if name.endswith("_heavy") else 0.5
    assert got["found"] >= 0.98 and got["rms"] <= limit and got["wrong"] == 0, (
        f"{name}: {100 * got['found']:.0f} % found, {got['rms']:.3f} px RMS (target {limit} px), "
        f"{got['wrong']} frames on a distractor")


def test_two_equally_plausible_balls_are_reported_and_a_hint_chooses():
    """two_balls30: two balls thrown at once from either side.  Without a hint the result says it
    was ambiguous (and takes one of them, to the targets); --first at either ball's start takes
    that one, without ambiguity."""
    truth = pd.read_csv(REAL / "two_balls30.csv")
    plain = video.track(REAL / "two_balls30.mp4")
    assert plain.ambiguous and plain.settings["rival_frames"]
    for first, (x, y) in (((truth.x_px[0], truth.y_px[0]), ("x_px", "y_px")),
                          ((truth.x2_px[0], truth.y2_px[0]), ("x2_px", "y2_px"))):
        result = video.track(REAL / "two_balls30.mp4", first=first)
        error = np.hypot(result.x_px - truth[x].to_numpy(), result.y_px - truth[y].to_numpy())
        assert result.found.sum() >= 0.98 * len(truth) and np.sqrt(np.mean(error[result.found] ** 2)) < 0.5, x


def test_variable_frame_rate_times_are_the_timestamps():
    """tree_vfr keeps the footage's own instants (0.33-0.73 s apart) and vfr30 a phone's jitter and
    a dropped frame: t_s is each frame's presentation time, to 0.1 ms (the truth's rounding)."""
    for name in ("tree_vfr", "vfr30"):
        truth = pd.read_csv(REAL / f"{name}.csv")
        times = [f.time_s for f in video.VideoReader(REAL / f"{name}.mp4").frames()]
        assert np.allclose(times, truth["t_s"], atol=1e-4), name
        assert np.ptp(np.diff(times)) > 0.01  # not a constant rate
    got = measure("tree_vfr")
    assert np.allclose(got["result"].t_s, got["truth"]["t_s"], atol=1e-4)


def test_overlay_is_written_whole_with_every_frame(tmp_path, capsys):
    import av

    out = tmp_path / "seen.mp4"
    assert main(["track-video", str(REAL / "tree_vfr.mp4"), "--overlay", str(out)]) == 0
    with av.open(str(out)) as container:
        frames = sum(1 for _ in container.decode(video=0))
    assert frames == 14 and not list(tmp_path.glob(".*tmp*"))
    assert main(["track-video", str(REAL / "tree_vfr.mp4"), "--overlay", str(out)]) == 0
    assert "replaced" in capsys.readouterr().err
    assert main(["track-video", str(REAL / "tree_vfr.mp4"), "--overlay", str(tmp_path / "x.avi")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "--overlay" in err[0] and ".avi is not allowed" in err[0]


@pytest.mark.parametrize(("frames", "argv", "fragment"), [
    (1, [], "the video holds a single frame; tracking needs at least 3"),
    (2, [], "the video holds 2 frames; tracking needs at least 3"),
    (5, ["--start-frame", "3"], "--start-frame, --end-frame: frames 3 to 4 are 2 frames; tracking needs"),
])
def test_too_few_frames_are_one_line_and_exit_2(tmp_path, capsys, frames, argv, fragment):
    from tests import _render as render

    path = render.encode([render.background_image(320, 180)] * frames, tmp_path / "short.mp4", 30, 18)
    assert main(["track-video", str(path), *argv]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and fragment in err[0], err
