"""Reading video frames one at a time (PyAV): only the planes the tracker needs, never the whole clip.

Frames are numbered 0, 1, 2, ... in decoding order from the first frame of the file, as Tracker
numbers a video's frames.  Each frame carries its presentation time, ``time_s``: the container's
timestamp (PyAV ``frame.pts * stream.time_base``) from the file's first frame, so a phone's
variable frame rate does not bend a track; with a rate given (a slow-motion clip stored at a
playback rate) the times are scaled by the stream's rate over the given one.  A frame without a
timestamp takes ``index / frame_rate_hz``.  An AVI file with B-frames (MPEG-4 Part 2, DivX and
Xvid) stores its timestamps in decoding order, so the decoder hands the frames over in
presentation order with their times swapped in pairs (OpenCV's ``Megamind.avi``: 1, 2, 3, 5, 4,
6, 8, 7, ...): times are assigned in increasing order over a look-ahead of ``REORDER_DEPTH``
frames (the smallest timestamp not yet given), which leaves increasing timestamps as they are and
puts such swapped ones back in order.  Each frame is handed over as its 8-bit YUV
4:2:0 planes (luma at full resolution, the two chroma planes at half resolution), which is what
H.264 and most camera video store: the tracker works on the luma and uses the chroma only for
the colour, so no frame is ever converted to RGB.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from fractions import Fraction
from pathlib import Path

import numpy as np

from ._deps import require

#: Pixel formats whose planes are read as they are (the same layout; ``yuvj`` is full range).
PLANAR_420 = ("yuv420p", "yuvj420p")
#: Largest frame read (pixels): DCI 8K, 8192 x 4320 = 35.4 MP, and a little more.  The tracker
#: holds up to 15 sampled frames of the background and a few float32 planes of one frame:
#: about 1.5 GB at this size.  A file's size is not limited: frames are decoded one at a time.
MAX_FRAME_PIXELS = 36_000_000


@dataclass(frozen=True)
class VideoInfo:
    """What a video holds: its size, frame rate and number of frames.

    Attributes
    ----------
    path : str
    width, height : int
        Image size in pixels.
    frame_rate_hz : float
        Frames per second (the stream's average rate).
    frame_count : int
        Number of frames (from the container, or counted from its packets).
    codec, pixel_format : str
    """

    path: str
    width: int
    height: int
    frame_rate_hz: float
    frame_count: int
    codec: str
    pixel_format: str

    @property
    def delta_t_ms(self) -> float:
        """Frame duration in milliseconds (Tracker's ``delta_t``)."""
        return 1000.0 / self.frame_rate_hz


@dataclass
class Frame:
    """One decoded frame: its number, its YUV 4:2:0 planes (``uint8``) and its time (s, see above).

    ``luma`` is (height, width); ``cb`` and ``cr`` are (ceil(height/2), ceil(width/2)).  The arrays
    view the decoder's buffers and are valid while the frame is the current one: copy what you keep.
    """

    index: int
    luma: np.ndarray
    cb: np.ndarray
    cr: np.ndarray
    time_s: float = math.nan


def _plane(plane) -> np.ndarray:
    # the buffer rows are line_size bytes long (padding for alignment); keep the image columns
    rows = np.frombuffer(plane, np.uint8).reshape(plane.height, plane.line_size)
    return rows[:, : plane.width]


def _open(path: Path):
    av = require("av")
    if not path.exists():
        raise ValueError(f"{path}: no such file")
    if not path.is_file():
        raise ValueError(f"{path}: is a folder, not a video file")
    if path.stat().st_size == 0:
        raise ValueError(f"{path}: the file is empty (0 bytes), not a video")
    try:
        container = av.open(str(path))
    except av.error.FFmpegError as error:
        reason = getattr(error, "strerror", None) or str(error)
        raise ValueError(f"{path}: not a video file that FFmpeg can read ({reason})") from None
    if not container.streams.video:
        container.close()
        raise ValueError(f"{path}: holds no video stream (an empty video, or audio only)")
    return container


class VideoReader:
    """A video file opened for reading, frame by frame.

    Parameters
    ----------
    path : str or Path
        The video (anything FFmpeg reads: MP4, MOV, AVI, MKV, ...).
    frame_rate_hz : float, optional
        Use this frame rate for the times instead of the stream's (a slow-motion clip stored at
        30 fps but filmed at 960 fps).

    Raises
    ------
    ValueError
        A missing, empty or unreadable file, a file without a video stream or without frames.
    RuntimeError
        PyAV is not installed (``pip install "ringwing[video]"``).
    """

    def __init__(self, path, *, frame_rate_hz: float | None = None):
        self.path = Path(path)
        container = _open(self.path)
        try:
            stream = container.streams.video[0]
            count = int(stream.frames or 0)
            # not in the header (some containers), or an AVI's, which counts the ticks of a variable
            # rate, not the frames stored (tree.avi: 444 for 68): count the packets, which is cheap
            if count <= 0 or "avi" in container.format.name.split(","):
                count = sum(1 for packet in container.demux(stream) if packet.size)
            rate = stream.average_rate or stream.guessed_rate
            self.stream_rate_hz = float(rate) if rate else math.nan
            self.info = VideoInfo(
                path=str(self.path),
                width=int(stream.width),
                height=int(stream.height),
                frame_rate_hz=float(rate) if rate else math.nan,
                frame_count=count,
                codec=stream.codec_context.name,
                pixel_format=str(stream.format.name if stream.format else ""),
            )
        finally:
            container.close()
        if self.info.frame_count <= 0:
            raise ValueError(f"{self.path}: the video holds no frames")
        pixels = self.info.width * self.info.height
        if self.info.width <= 0 or self.info.height <= 0 or pixels > MAX_FRAME_PIXELS:
            raise ValueError(
                f"{self.path}: frames of {self.info.width} x {self.info.height} pixels; at most "
                f"{MAX_FRAME_PIXELS:,} pixels a frame are read (8K video; docs/validity.md)"
            )
        if frame_rate_hz is not None:
            if not (isinstance(frame_rate_hz, (int, float, Fraction)) and math.isfinite(frame_rate_hz)
                    and frame_rate_hz > 0):
                raise ValueError(f"frame_rate_hz: {frame_rate_hz!r} must be a finite number > 0")
            self.info = replace(self.info, frame_rate_hz=float(frame_rate_hz))
        elif not (math.isfinite(self.info.frame_rate_hz) and self.info.frame_rate_hz > 0):
            raise ValueError(f"{self.path}: the video states no frame rate; give frame_rate_hz")

    def frames(self, start: int = 0, end: int | None = None, only=None):
        """Yield :class:`Frame` objects for frames ``start`` to ``end`` (inclusive), in order.

        Parameters
        ----------
        start, end : int
            First and last frame number (``end`` None: the last frame of the file).
        only : collection of int, optional
            Decode every frame (as the codec needs) but hand over only these numbers.

        Raises
        ------
        ValueError
            If the file cannot be decoded at some frame (naming it).
        """
        av = require("av")
        container = _open(self.path)
        try:
            stream = container.streams.video[0]
            stream.thread_type = "AUTO"  # frame and slice threads: decoding is most of the cost
            index, first_pts = -1, None
            # times at a given capture rate: the stream's timestamps scaled by stream rate / given rate
            stretch = (self.stream_rate_hz / self.info.frame_rate_hz
                       if math.isfinite(self.stream_rate_hz) else 1.0)
            for frame, pts in _in_presentation_order(self._decoded(av, container, stream)):
                index += 1
                if pts is not None and first_pts is None:
                    first_pts = pts
                if end is not None and index > end:
                    return
                if index < start or (only is not None and index not in only):
                    continue
                if frame.format.name not in PLANAR_420:
                    frame = frame.reformat(format="yuv420p")
                if pts is None or first_pts is None or stream.time_base is None:
                    time_s = index / self.info.frame_rate_hz
                else:
                    time_s = float((pts - first_pts) * stream.time_base) * stretch
                planes = frame.planes
                yield Frame(index, _plane(planes[0]), _plane(planes[1]), _plane(planes[2]), time_s)
        finally:
            container.close()

    def _decoded(self, av, container, stream):
        decoded, count = container.decode(stream), 0
        while True:
            try:
                frame = next(decoded)
            except StopIteration:
                return
            except av.error.FFmpegError as error:
                raise ValueError(f"{self.path}: cannot decode frame {count} ({error})") from None
            count += 1
            yield frame


#: Frames decoded ahead to put timestamps stored in decoding order back in order (see above).
REORDER_DEPTH = 4


def _in_presentation_order(frames, depth: int = REORDER_DEPTH):
    """``(frame, pts)`` in the decoder's order, each with the smallest timestamp not yet given among
    the frames decoded so far and ``depth`` more (``pts`` None where a frame has none)."""
    import heapq
    from collections import deque

    held, pending = deque(), []
    for frame in frames:
        held.append(frame)
        if frame.pts is not None:
            heapq.heappush(pending, frame.pts)
        if len(held) > depth:
            yield _next_of(held, pending)
    while held:
        yield _next_of(held, pending)


def _next_of(held, pending):
    import heapq

    frame = held.popleft()
    return frame, (None if frame.pts is None or not pending else heapq.heappop(pending))


def open_video(path, *, frame_rate_hz: float | None = None) -> VideoReader:
    """Open a video for reading (see :class:`VideoReader`)."""
    return VideoReader(path, frame_rate_hz=frame_rate_hz)
