"""The clip with what the tracker saw drawn on it, for any video player (``track-video --overlay``).

Each frame of the range tracked is decoded again and drawn on (OpenCV's drawing functions, on
RGB): the search window (grey rectangle; the whole region when searched everywhere), every
candidate the linking rejected (orange boxes), the one the track took (green box), the track so
far (a green line through the found frames, the bridged ones as yellow dots), and the frame's
number, time and status.  The file is H.264 (libx264, yuv420p) at the clip's frame rate with the
frames' own times, written to a temporary file first and renamed when complete: whole or not at all.
"""

from __future__ import annotations

import math
from fractions import Fraction
from pathlib import Path

import numpy as np

from ._deps import require
from .follow import BRIDGED, FOUND
from .reader import VideoReader

GREEN, ORANGE, YELLOW = (40, 220, 60), (255, 140, 0), (255, 230, 0)
GREY, WHITE = (160, 160, 160), (255, 255, 255)


def drawn_frames(result, only=None):
    """Yield ``(frame, rgb)`` for the frames of ``result``'s range (or only those in ``only``), each
    decoded again and drawn on as in the overlay (RGB ``uint8``, even width and height)."""
    cv2 = require("cv2")
    reader = VideoReader(result.video.path, frame_rate_hz=result.video.frame_rate_hz)
    start, end = int(result.frame[0]), int(result.frame[-1])
    row_of = {int(f): i for i, f in enumerate(result.frame)}
    height, width = result.video.height // 2 * 2, result.video.width // 2 * 2
    trail: list[tuple[int, int]] = []
    for frame in reader.frames(start, end):
        i = row_of[frame.index]
        image = _rgb(cv2, frame)[:height, :width].copy()
        _draw(cv2, image, result, i, frame.index, trail)  # the trail grows on every frame
        if only is None or frame.index in only:
            yield frame.index, image


def write_overlay(path, result, *, crf: int = 20) -> Path:
    """Write ``result``'s clip with its track drawn to ``path`` (MP4); returns the path.

    Parameters
    ----------
    path : str or Path
        The MP4 to write (replaced if it exists: the caller decides whether that is allowed).
    result : VideoTrack
        A track from :func:`~.pipeline.track` (its candidates and windows are drawn).
    crf : int
        libx264 quality (lower is better).
    """
    av = require("av")
    from ..._io import atomic_path

    path = Path(path)
    row_of = {int(f): i for i, f in enumerate(result.frame)}
    base = Fraction(1, 90000)
    rate = Fraction(result.video.frame_rate_hz).limit_denominator(1000)
    with atomic_path(path) as tmp, av.open(str(tmp), "w", format="mp4") as container:
        stream = container.add_stream("libx264", rate=rate)
        stream.width, stream.height = result.video.width // 2 * 2, result.video.height // 2 * 2
        stream.pix_fmt, stream.time_base, stream.codec_context.time_base = "yuv420p", base, base
        stream.options = {"crf": str(int(crf))}
        for index, image in drawn_frames(result):
            i = row_of[index]
            video_frame = av.VideoFrame.from_ndarray(image, format="rgb24")
            video_frame.pts = round(float(result.t_s[i] - result.t_s[0]) / base)
            video_frame.time_base = base
            for packet in stream.encode(video_frame):
                container.mux(packet)
        for packet in stream.encode():
            container.mux(packet)
    return path


def _rgb(cv2, frame) -> np.ndarray:
    height, width = frame.luma.shape
    u = cv2.resize(frame.cb, (width, height), interpolation=cv2.INTER_LINEAR)
    v = cv2.resize(frame.cr, (width, height), interpolation=cv2.INTER_LINEAR)
    return cv2.cvtColor(np.dstack([frame.luma, v, u]), cv2.COLOR_YCrCb2RGB)


def _draw(cv2, image, result, i, index, trail) -> None:
    window = result.windows.get(index)
    if window is not None:
        cv2.rectangle(image, (window[0], window[1]), (window[2] - 1, window[3] - 1), GREY, 1)
    for _x, _y, x0, y0, x1, y1, chosen in result.candidates.get(index, []):
        corner, far = (int(x0) - 2, int(y0) - 2), (int(x1) + 1, int(y1) + 1)
        cv2.rectangle(image, corner, far, GREEN if chosen else ORANGE, 2 if chosen else 1)
    status = str(result.status[i])
    x, y = result.x_px[i], result.y_px[i]
    if math.isfinite(x):
        point = (round(x), round(y))
        if status == FOUND:
            trail.append(point)
        cv2.circle(image, point, 3, GREEN if status == FOUND else YELLOW, -1)
    if len(trail) > 1:
        cv2.polylines(image, [np.array(trail, np.int32)], False, GREEN, 1)
    label = f"frame {index}  t {result.t_s[i]:.3f} s  {status}"
    if status == BRIDGED:
        label += f" (sigma {result.sigma_px[i]:.1f} px)"
    if result.ambiguous:
        label += "  AMBIGUOUS"
    cv2.putText(image, label, (8, 20), cv2.FONT_HERSHEY_SIMPLEX, 0.5, (0, 0, 0), 3, cv2.LINE_AA)
    cv2.putText(image, label, (8, 20), cv2.FONT_HERSHEY_SIMPLEX, 0.5, WHITE, 1, cv2.LINE_AA)
