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


def test_the_flight_test_limit_is_the_chi_square_quantile():
    """chi-square with 6 degrees of freedom exceeds 22.458 with probability 0.001 (Abramowitz &
    Stegun 1964, table 26.8): six detections fitted by a parabola in each coordinate."""
    from ringwing.experiment.video.flight import FLIGHT_WINDOW, flight_limit

    assert FLIGHT_WINDOW == 6 and flight_limit() == pytest.approx(22.458, abs=1e-3)


def _detections(points, times=None, size=6):
    from ringwing.experiment.video.paths import Detection

    times = range(len(points)) if times is None else times
    pairs = zip(points, times, strict=True)
    return [Detection(i, i, float(t), _ball(x, y, size)) for i, ((x, y), t) in enumerate(pairs)]


@settings(max_examples=60, deadline=None)
@given(st.lists(st.floats(0.4, 2.0), min_size=5, max_size=13), st.floats(-5.0, 5.0), st.floats(-60.0, 60.0),
       st.floats(-40.0, 40.0))
def test_an_exact_parabola_travels_from_its_first_detection_to_its_last(steps, g, vx, vy):
    """Uneven times (a phone's, or dropped frames), any gravity and speed: the detections lie on the
    parabola and keep their size, so the whole path is one run, and its travel is the distance from
    its first detection to its last over its size (6 px: an area of 36)."""
    from ringwing.experiment.video.flight import flight_travel

    times = np.cumsum([0.0, *steps])
    points = [(100 + vx * t, 300 + vy * t + 0.5 * g * t * t) for t in times]
    travel = math.dist(points[0], points[-1]) / 6
    assert flight_travel(_detections(points, times), 0.5) == pytest.approx(travel)


def test_what_does_not_fly():
    """A blob at rest (on a parabola, but travelling nothing), a throw jittered by 1.5 px (a
    residual sum of squares of 12.3 px^2 in each window, over 0.25 x 22.458 = 5.6), and a throw whose
    detection is 36 and 144 px in turn (candidates of different things strung together: 54 px from
    their median, over the 34 px outline of a disk of that area) do not fly; the clean
    throw does."""
    from ringwing.experiment.video.flight import FLIGHT_TRAVEL, flight_travel

    throw = [_throw(i) for i in range(8)]
    assert flight_travel(_detections(throw), 0.5) >= FLIGHT_TRAVEL
    assert flight_travel(_detections([(200.0, 200.0)] * 8), 0.5) == 0.0
    jittered = [(x + 1.5 * (-1) ** i, y) for i, (x, y) in enumerate(throw)]
    assert flight_travel(_detections(jittered), 0.5) == 0.0
    from ringwing.experiment.video.paths import Detection

    resized = [Detection(i, i, float(i), _ball(x, y, size=6 if i % 2 else 12))
               for i, (x, y) in enumerate(throw)]
    assert flight_travel(resized, 0.5) == 0.0


def test_a_clip_without_a_thrown_object_gives_no_path_and_names_the_best():
    """A blob wandering at random (a walker's limb, a leaf: 3 px steps every way) is linked, but
    nothing flies: no path is chosen and the most plausible one is named for the message."""
    rng = np.random.default_rng(5)
    walk = np.cumsum(rng.normal(0.0, 3.0, (16, 2)), axis=0) + np.array([300.0, 200.0])
    choice = _link([[_ball(x, y, size=8)] for x, y in walk])
    assert choice.path is None and choice.refused is not None and len(choice.refused.detections) >= 3


def test_timestamps_stored_in_decoding_order_are_put_back():
    """OpenCV's Megamind.avi (MPEG-4 Part 2 with B-frames in AVI) hands its frames over with these
    timestamps (read with PyAV); they come back increasing, and increasing ones are left as they are."""
    from types import SimpleNamespace

    from ringwing.experiment.video.reader import _in_presentation_order

    stored = [1, 2, 3, 5, 4, 6, 8, 7, 9, 11, 10, 12, 14, 13]
    frames = [SimpleNamespace(pts=p) for p in stored]
    out = list(_in_presentation_order(iter(frames)))
    assert [f for f, _ in out] == frames and [p for _, p in out] == sorted(stored)
    plain = [*(SimpleNamespace(pts=p) for p in (0, 11, 17, 24, 31)), SimpleNamespace(pts=None)]
    assert [p for _, p in _in_presentation_order(iter(plain))] == [0, 11, 17, 24, 31, None]


class _Flat:
    """A background whose difference is a given image (luma only): what split() reads."""

    binary = False

    def __init__(self, d):
        self.d = d

    def difference(self, frame, window):
        return self.d[window.y0:window.y1, window.x0:window.x1], np.zeros((window.height, window.width))


def test_a_region_merged_from_two_disks_is_split_into_their_own_centroids():
    """Two bright disks (radius 6 px, 60 levels over the background) 13.3 px apart, joined by a
    faint bridge (12 levels) so that the low threshold (8) sees one region: split() gives two
    parts whose centroids are within 0.05 px of each disk's centroid found alone by locate() (the
    bridge's few pixels, at a fifth of the disks' weight, go to one side or the other)."""
    from types import SimpleNamespace

    from ringwing.experiment.video.locate import Thresholds, locate
    from ringwing.experiment.video.split import merged, split

    y, x = np.mgrid[0:80, 0:80] + 0.5
    thresholds, whole = Thresholds(8.0, 18.0), Region(0, 0, 80, 80)

    def frame_of(d):
        luma = (100 + d).astype(np.uint8)
        grey = np.full((40, 40), 128, np.uint8)
        return SimpleNamespace(luma=luma, cb=grey, cr=grey)

    disks = [((x - cx) ** 2 + (y - 40.2) ** 2 <= 36).astype(np.float32) * 60 for cx in (30.3, 43.6)]
    alone = [locate(frame_of(d), _Flat(d), whole, thresholds, faint=False)[0] for d in disks]
    d = disks[0] + disks[1]
    d[(np.abs(y - 40.2) <= 1.5) & (x > 30) & (x < 44) & (d == 0)] = 12.0
    (region,) = locate(frame_of(d), _Flat(d), whole, thresholds, faint=False)
    assert merged([region], alone[0].x, alone[0].y, area=113.0) == [region]  # a disk of radius 6: 113 px
    parts = sorted(split(frame_of(d), _Flat(d), region, thresholds, whole), key=lambda c: c.x)
    assert len(parts) == 2 and math.hypot(region.x - alone[0].x, region.y - alone[0].y) > 6
    for part, disk in zip(parts, alone, strict=True):
        assert math.hypot(part.x - disk.x, part.y - disk.y) < 0.05, (part, disk)


def test_an_avi_with_a_variable_rate_counts_the_frames_it_holds(tmp_path):
    """FFmpeg's AVI muxer (through PyAV) stores 6 frames three ticks apart with a header that
    counts 16 (the ticks, as tree.avi's counts 444 for its 68 frames): the reader counts 6, and
    their times are the ticks' (0, 3, 6, ... at 15 fps)."""
    pytest.importorskip("av")
    from fractions import Fraction

    import av

    from ringwing.experiment.video import VideoReader
    from tests import _render as render

    path, image = tmp_path / "vfr.avi", render.background_image(160, 96)
    with av.open(str(path), "w", format="avi") as container:
        stream = container.add_stream("mjpeg", rate=15)
        stream.width, stream.height, stream.pix_fmt = 160, 96, "yuvj420p"
        stream.time_base = Fraction(1, 15)
        for i in range(6):
            frame = av.VideoFrame.from_ndarray(image, format="rgb24")
            frame.pts, frame.time_base = 3 * i, Fraction(1, 15)
            for packet in stream.encode(frame):
                container.mux(packet)
        for packet in stream.encode():
            container.mux(packet)
    with av.open(str(path)) as container:
        assert container.streams.video[0].frames == 16
    reader = VideoReader(path)
    assert reader.info.frame_count == 6
    assert [round(f.time_s * 15, 6) for f in reader.frames()] == [0, 3, 6, 9, 12, 15]
