"""Issue 17, item 1: every reader answers any bytes with data or a ValueError naming the file.

Each reader gets, from hypothesis, random bytes and damaged versions of a good file of its
format: truncated at any byte, with a stretch replaced by a hostile token (huge numbers, NaN,
infinity, unicode, NUL bytes, deep nesting, delimiters).  Anything but data or a ``ValueError``
whose message names the file (a ``KeyError``, an ``OverflowError``, ``zipfile.BadZipFile``, a
numpy ``IndexError``...) fails.  The example counts are modest so the file runs in seconds; the
size limits and the hostile XML are tests/test_hostile_files.py.
"""

import io
import os
import zipfile
from importlib import resources
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from ringwing.aero import AeroTable
from ringwing.experiment import (
    CoordSystem,
    load_launches,
    read_csv_track,
    read_tracker_table,
    read_tracks,
    read_trk,
    read_trz,
    write_trk,
)

DATA = Path(__file__).parent / "data"
HOSTILE = [
    b"1e308",
    b"-1e308",
    b"1e999",
    b"NaN",
    b"nan",
    b"Infinity",
    b"-inf",
    b"99999999999999999999999",
    b"4.9e-324",
    b"-0",
    b"",
    b"\x00",
    b"\xff\xfe",
    "\u00e9\u202e\U0001f600".encode(),
    b"<a>" * 200,
    b"]]>",
    b"&amp;",
    b"&lol;",
    b"{",
    b"}",
    b",,,,",
    b"\t\t",
    b"\n" * 50,
    b";",
    b"\r",
    b'"',
    b"#",
    b"[99999999]",
    b"-1",
    b"true",
]
#: RINGWING_FUZZ_EXAMPLES=2000 explores at random; by default a fixed set of 40 per reader (fast, repeatable).
EXAMPLES = int(os.environ.get("RINGWING_FUZZ_EXAMPLES", "0"))
FUZZ = settings(
    max_examples=EXAMPLES or 40,
    derandomize=not EXAMPLES,
    deadline=None,
    database=None,
    suppress_health_check=[HealthCheck.function_scoped_fixture],
)


def _calibrated_trk() -> bytes:
    import tempfile

    frames = np.arange(4)
    with tempfile.TemporaryDirectory() as folder:
        path = write_trk(
            Path(folder) / "p.trk",
            {"ring": (frames, 100.0 + 40 * frames, 500.0 - 10 * frames)},
            coords=CoordSystem.fixed((100.0, 500.0), 0.0, 200.0),
            delta_t_ms=1000 / 60,
            stepcount=4,
        )
        return path.read_bytes()


TRK = _calibrated_trk()
HANDMADE = (DATA / "experiment_handmade.trk").read_bytes()
TABLE = b"mass_A\nt\tx\ty\tframe\n0.0E0\t1.0E0\t2.5E1\t3\n3.3E-2\t1.5E1\t2.6E1\t4\n6.6E-2\t3.0E1\t2.65E1\t5\n"
CSV = b"frame,t_s,x_m,y_m\n0,0.0,0.1,1.4\n1,0.0167,0.35,1.45\n2,0.0333,0.6,1.49\n"
LAUNCHES = (resources.files("ringwing") / "data" / "launches.csv").read_bytes()
AERO = (resources.files("ringwing") / "aero" / "data" / "xzylo_k_omega_sst_v2.csv").read_bytes()
PIXELS = b"frame,t_s,x_px,y_px,status\n0,0.0,10.5,20.5,found\n1,0.0167,12.0,21.0,found\n"


@st.composite
def damaged(draw, good: bytes):
    """``good`` truncated, with a stretch replaced by a hostile token, or random bytes."""
    kind = draw(st.sampled_from(["truncate", "replace", "replace", "random"]))
    if kind == "random":
        return draw(st.binary(max_size=600))
    if kind == "truncate":
        return good[: draw(st.integers(0, len(good)))]
    start = draw(st.integers(0, len(good)))
    end = min(len(good), start + draw(st.integers(0, 12)))
    return good[:start] + draw(st.sampled_from(HOSTILE)) + good[end:]


def _answers(read, path: Path, data: bytes):
    path.write_bytes(data)
    try:
        read(path)
    except ValueError as error:
        assert path.name in str(error), f"{type(error).__name__} without the file: {error}"
        assert "\n" not in str(error).strip(), f"a message of several lines: {error!r}"


def _fuzz(good, read, suffix):
    @FUZZ
    @given(data=damaged(good))
    def check(tmp_path_factory, data):
        _answers(read, tmp_path_factory.mktemp("fuzz") / f"fuzzed{suffix}", data)

    return check


test_trk_written_by_ringwing = _fuzz(TRK, read_trk, ".trk")
test_trk_written_by_hand = _fuzz(HANDMADE, read_trk, ".trk")
test_trk_as_pixels = _fuzz(TRK, lambda p: read_trk(p, uncalibrated="pixels"), ".trk")
test_tracker_table = _fuzz(TABLE, lambda p: read_tracker_table(p, length_unit="cm"), ".txt")
test_csv_track = _fuzz(CSV, read_csv_track, ".csv")
test_read_tracks_on_tables = _fuzz(CSV, lambda p: read_tracks(p, length_unit="m"), ".csv")
test_launches_file = _fuzz(LAUNCHES, load_launches, ".csv")
test_aero_table = _fuzz(AERO, AeroTable.load, ".csv")


def _zipped(member: bytes) -> bytes:
    buffer = io.BytesIO()
    with zipfile.ZipFile(buffer, "w", zipfile.ZIP_DEFLATED) as archive:
        archive.writestr("p.trk", member)
    return buffer.getvalue()


@FUZZ
@given(data=damaged(_zipped(TRK)))
def test_trz_damaged_as_a_zip(tmp_path_factory, data):
    _answers(read_trz, tmp_path_factory.mktemp("fuzz") / "fuzzed.trz", data)


@FUZZ
@given(member=damaged(TRK))
def test_trz_holding_a_damaged_project(tmp_path_factory, member):
    _answers(read_trz, tmp_path_factory.mktemp("fuzz") / "fuzzed.trz", _zipped(member))


@pytest.fixture(scope="module")
def cv2():
    return pytest.importorskip("cv2")


@FUZZ
@given(data=damaged((DATA / "opencv_stereo" / "left_intrinsics.yml").read_bytes()))
def test_camera_file(cv2, tmp_path_factory, data):
    from ringwing.experiment.camera.storage import read_camera

    _answers(read_camera, tmp_path_factory.mktemp("fuzz") / "fuzzed.yml", data)


@FUZZ
@given(data=damaged(PIXELS))
def test_pixel_track(cv2, tmp_path_factory, data):
    from ringwing.experiment.camera.tracks import read_pixel_track

    _answers(read_pixel_track, tmp_path_factory.mktemp("fuzz") / "fuzzed.csv", data)


@FUZZ
@given(data=damaged(b"x_m,y_m,z_m,x_px,y_px\n0,0,0,10,10\n1,0,0,20,10\n0,1,0,10,20\n1,1,0,20,20\n"))
def test_world_points(cv2, tmp_path_factory, data):
    from ringwing.experiment.camera.tracks import read_world_points

    _answers(read_world_points, tmp_path_factory.mktemp("fuzz") / "fuzzed.csv", data)


@pytest.fixture(scope="module")
def video_bytes():
    pytest.importorskip("av")
    from . import _render as render

    return Path(render.rendered(render.Shot()).path).read_bytes()


@settings(
    max_examples=15,
    derandomize=not EXAMPLES,
    deadline=None,
    database=None,
    suppress_health_check=[HealthCheck.function_scoped_fixture],
)
@given(data=st.data())
def test_video(video_bytes, tmp_path_factory, data):
    """A damaged video opens and decodes to its end, or is a ValueError naming it (frames are streamed)."""
    from ringwing.experiment.video.reader import open_video

    path = tmp_path_factory.mktemp("fuzz") / "fuzzed.mp4"
    path.write_bytes(data.draw(damaged(video_bytes)))
    try:
        for _ in open_video(path).frames():
            pass
    except ValueError as error:
        assert path.name in str(error) and "\n" not in str(error).strip()
