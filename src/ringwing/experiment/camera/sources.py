"""Board views from image files and videos: the I/O beside the calibration.

An image is read grey as it is stored (``cv2.imread`` with ``IMREAD_GRAYSCALE``); a video's frames
are its luma planes (:class:`~ringwing.experiment.video.VideoReader`), sampled evenly through the
clip (at most ``max_frames``) and named ``"clip.mp4 frame 12"``.  Each view is searched for the
board (:func:`.board.find_corners`).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..video._deps import require
from .board import Board, find_corners, other_board_size
from .intrinsics import ViewCorners

#: Frames of a video searched for the board (spread evenly through the clip).
MAX_VIDEO_FRAMES = 40
#: Suffixes read as still images (everything else is tried as an image, then as a video).
IMAGE_SUFFIXES = (".jpg", ".jpeg", ".png", ".bmp", ".tif", ".tiff", ".pgm", ".ppm", ".webp")


def _image(path: Path, cv2):
    data = np.fromfile(str(path), dtype=np.uint8)
    if data.size == 0:
        return None
    return cv2.imdecode(data, cv2.IMREAD_GRAYSCALE)


def read_views(
    path, board: Board, *, max_frames: int = MAX_VIDEO_FRAMES, videos: bool = True
) -> list[ViewCorners]:
    """The board views of one image or one video (the board searched in each).

    ``videos=False`` refuses anything but an image (a stereo pair's views are images taken at
    the same moment).

    Raises
    ------
    ValueError
        A missing file or folder, a file that is neither an image nor a video, a video without
        frames or with a single frame (give that as an image).
    """
    cv2 = require("cv2")
    path = Path(path)
    if not path.exists():
        raise ValueError(f"{path}: no such file")
    if path.is_dir():
        raise ValueError(f"{path}: is a folder; give image or video files")
    gray = _image(path, cv2)
    if gray is not None:
        return [_view(path.name, gray, board)]
    if path.suffix.lower() in IMAGE_SUFFIXES:
        raise ValueError(f"{path}: not an image that OpenCV can read")
    if not videos:
        raise ValueError(
            f"{path}: not an image; the views of a stereo pair are images taken at the same moment"
        )
    from ..video.reader import VideoReader

    try:
        reader = VideoReader(path, frame_rate_hz=1.0)  # times are not used: any rate will do
    except ValueError as error:
        raise ValueError(f"{error} (neither an image nor a video)") from None
    count = reader.info.frame_count
    if count < 2:
        raise ValueError(
            f"{path}: the video holds a single frame; give it as an image, or a video of the board "
            "moved through several positions"
        )
    wanted = sorted({round(v) for v in np.linspace(0, count - 1, min(count, max_frames))})
    views = []
    for frame in reader.frames(only=set(wanted)):
        views.append(_view(f"{path.name} frame {frame.index}", np.array(frame.luma), board))
    if not views:
        raise ValueError(f"{path}: no frame could be decoded")
    return views


def _view(name: str, gray: np.ndarray, board: Board) -> ViewCorners:
    corners = find_corners(gray, board)
    other = other_board_size(gray, board) if corners is None else None
    return ViewCorners(name, (gray.shape[1], gray.shape[0]), corners, other)


def read_all(paths, board: Board, **options) -> list[ViewCorners]:
    """:func:`read_views` of every path, in order."""
    views = []
    for path in paths:
        views.extend(read_views(path, board, **options))
    return views
