"""The linking over the clip, its motion model in uneven time steps, and the camera compensation (issue 15).

Closed forms: the constant-acceleration transition over dt is the Taylor polynomial, so two
steps compose to one (F(a) F(b) = F(a + b)), and the white-jerk noise over dt is Bar-Shalom et
al. 2001, eq. 6.3.3-5.  The linking is checked on hand-made candidates whose paths are known;
the camera compensation on a real frame (tests/data/real) shifted by a known sub-pixel amount.
"""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from ringwing.experiment.video import kalman
from ringwing.experiment.video.follow import FollowSettings
from ringwing.experiment.video.locate import Candidate
from ringwing.experiment.video.paths import Linker
from ringwing.experiment.video.region import Region


@settings(max_examples=50, deadline=None)
@given(st.floats(0.05, 5.0), st.floats(0.05, 5.0))
def test_transitions_compose_over_uneven_steps(a, b):
    assert np.allclose(kalman.transition(a) @ kalman.transition(b), kalman.transition(a + b), atol=1e-12)


def test_one_frame_step_is_the_issue_10_model():
    assert np.array_equal(kalman.transition(1.0), kalman.F)
    assert np.allclose(kalman.process_noise(0.1, 1.0), kalman.ConstantAcceleration(0.1, 0.5).Q)


def _ball(x, y, size=6):
    half = size // 2
    box = Region(math.floor(x) - half, math.floor(y) - half, math.floor(x) + half, math.floor(y) + half)
    return Candidate(x, y, size * size, 3.0, 1.0, 100.0, size, size, box)


def _link(frames, **kwargs):
    linker = Linker(FollowSettings(**kwargs), diagonal=800.0)
    for i, candidates in enumerate(frames):
        linker.take(i, float(i), candidates)
    return linker.finish()


def _throw(i, x0=50.0, y0=300.0, vx=40.0, vy=-20.0, g=3.0):
    return x0 + vx * i, y0 + vy * i + 0.5 * g * i * i


def test_the_thrown_ball_is_chosen_over_a_larger_walker_and_noise():
    """A 30 px 'walker' drifting 1 px per frame is larger and seen longer than the ball; specks of
    noise come and go.  The ball's parabola is chosen, every frame of it."""
    rng = np.random.default_rng(3)
    frames = []
    for i in range(14):
        listed = [_ball(400 + i, 100, size=30)]
        if 2 <= i <= 12:
            listed.append(_ball(*_throw(i - 2)))
        listed += [_ball(*rng.uniform(0, 640, 2), size=2) for _ in range(5)]
        frames.append(listed)
    choice = _link(frames)
    assert [d.frame for d in choice.path.detections] == list(range(2, 13))
    assert not choice.ambiguous


def test_two_equal_balls_are_reported_and_a_hint_chooses():
    frames = [[_ball(*_throw(i)), _ball(*_throw(i, x0=600.0, vx=-40.0))] for i in range(12)]
    choice = _link(frames)
    assert choice.ambiguous and choice.rival is not None
    for start in ((50.0, 300.0), (600.0, 300.0)):
        hinted = _link(frames, first=start)
        assert math.dist(hinted.path.detections[0].xy, start) < 1 and not hinted.ambiguous


def test_a_variable_frame_rate_does_not_break_the_path():
    """The same throw sampled at uneven instants (a phone's 25-41 ms and a dropped frame, in frame
    units): linked whole when the times are the timestamps, as the parabola through them predicts."""
    times = np.cumsum([0.0, 0.8, 1.2, 0.9, 1.1, 2.0, 0.75, 1.2, 1.0, 0.8, 1.25])
    linker = Linker(FollowSettings(), diagonal=800.0)
    for i, t in enumerate(times):
        linker.take(i, float(t), [_ball(*_throw(t))])
    assert len(linker.finish().path.detections) == len(times)


def test_nothing_is_linked_from_fewer_than_three_detections():
    assert _link([[_ball(10, 10)], [_ball(50, 10)], [], []]).path is None


@pytest.fixture(scope="module")
def real_frame():
    pytest.importorskip("cv2")
    pytest.importorskip("av")
    from pathlib import Path

    from ringwing.experiment.video import VideoReader

    reader = VideoReader(Path(__file__).parent / "data" / "real" / "short10.mp4")
    return next(iter(reader.frames(0, 0))).luma.copy()


def test_a_known_sub_pixel_shift_and_gain_are_recovered(real_frame):
    """The real frame shifted by (2.3, -1.7) px and rotated 0.3 degrees (OpenCV's warpAffine,
    bicubic), then darkened to 0.85: the fitted affine maps it back within 0.05 px, the gain
    within 1 %."""
    import cv2

    from ringwing.experiment.video.steady import Steadier

    h, w = real_frame.shape
    moved = cv2.getRotationMatrix2D((w / 2, h / 2), 0.3, 1.0)
    moved[:, 2] += (2.3, -1.7)
    shaken = cv2.warpAffine(real_frame, moved, (w, h), flags=cv2.INTER_CUBIC, borderMode=cv2.BORDER_REFLECT)
    steadier = Steadier(real_frame, (0, 0))
    back = steadier.matrix(shaken)
    inner = np.array([[x, y, 1.0] for x in (100, 320, 540) for y in (100, 240, 380)])
    original = inner[:, :2]
    seen = inner @ np.vstack([moved, [0, 0, 1]]).T
    assert np.abs(seen @ back.T - original).max() < 0.05
    darker = np.clip(shaken.astype(float) * 0.85, 0, 255).astype(np.uint8)
    assert steadier.gain(steadier.warp_plane(darker, back)) == pytest.approx(0.85, rel=0.01)
