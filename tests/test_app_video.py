"""The explorer's Video tab (issue 15, 'See what was tracked'): an uploaded clip tracked, with the
overlay drawn on some of its frames, through the callback's plain function (no browser)."""

import base64
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("cv2", reason='the video tab needs pip install "ringwing[video]"')
pytest.importorskip("av", reason='the video tab needs pip install "ringwing[video]"')

from ringwing.app import callbacks as cb
from ringwing.app import video as app_video

CLIP = Path(__file__).parent / "data" / "real" / "tree_vfr.mp4"


def _data_url(data: bytes) -> str:
    return "data:video/mp4;base64," + base64.b64encode(data).decode("ascii")


def test_an_uploaded_clip_is_tracked_and_its_frames_drawn():
    import cv2

    image, message, rows = cb.upload_video("tree.mp4", _data_url(CLIP.read_bytes()))
    assert message.startswith("tree.mp4: 320x240, 14 frames; found 14, bridged 0, missing 0")
    assert image.startswith("data:image/png;base64,")
    png = cv2.imdecode(np.frombuffer(base64.b64decode(image.split(",", 1)[1]), np.uint8), cv2.IMREAD_COLOR)
    # 12 of the 14 frames, three to a row: 4 rows of 240 px, 3 columns of 320 px
    assert png.shape == (4 * 240, 3 * 320, 3)
    assert len(rows) == 14 and rows[0][:3] == [0, 0.0, "found"] and rows[-1][2] == "found"


def test_frames_shown_keep_the_ends_of_the_track():
    from ringwing.experiment import video

    result = video.track(CLIP)
    shown = app_video.frames_to_show(result)
    assert len(shown) == app_video.SHOWN and shown[0] == 0 and shown[-1] == 13


@pytest.mark.parametrize(("name", "data", "fragment"), [
    ("notes.txt", b"text", "notes.txt: not a file this field reads"),
    ("clip.mp4", b"plain text, not a video\n", "clip.mp4: not a video file that FFmpeg can read"),
])
def test_bad_uploads_say_why_and_keep_what_is_shown(name, data, fragment):
    image, message, rows = cb.upload_video(name, _data_url(data))
    assert image is cb.KEEP and rows is cb.KEEP and fragment in message
