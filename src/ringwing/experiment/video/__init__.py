"""Automated video tracking (issue 10): a camera's video to a track, a Tracker project and the spin rate.

The paper clicked every position in Tracker by hand and named "an automated tracking procedure"
as what its experiment lacked.  This package finds and follows one moving object (the ring, a
ball: anything small moving against a mostly static background) in a video, one verb a step as
trackpy does it:

* :func:`locate` (:mod:`.locate`): the candidates of one frame against a background model
  (:mod:`.background`: the median of sampled frames, or OpenCV's MOG2/KNN), with an optional
  colour prior and a sub-pixel centroid;
* :func:`track` (:mod:`.pipeline`): every frame, streaming with bounded memory, its candidates
  linked over the whole clip into the physically plausible path (:mod:`.paths`: a Viterbi pass
  with a constant-acceleration model in the frames' own times, reporting when two paths are
  equally plausible), the frames where the object is hidden bridged by the smoother
  (:mod:`.verdict`, :mod:`.kalman`); a moving camera or exposure is compensated (:mod:`.steady`);
  :func:`batch` and :func:`link` are the same two steps apart;
* :func:`write_overlay` (:mod:`.overlay`): the clip with what was tracked drawn on it;
* world coordinates (:mod:`.calibration`): a Tracker project's coordinate system, an origin,
  angle and scale, or two calibration points;
* :func:`write_video_trk` (:mod:`.trk`): a Tracker project with the track on the video;
* :func:`spin_rate` (:mod:`.spin`): the spin from the marker line's passes in slow motion.

Each frame of a :class:`VideoTrack` has an image position (Tracker's convention: origin top
left, x right, y down, pixels), a confidence and a status, ``found``, ``bridged`` (estimated,
flagged) or ``missing``: positions are never invented silently.  See docs/video.md.

Needs ``pip install "ringwing[video]"`` (opencv-python-headless, PyAV), imported on first use:
importing this package loads numpy only.
"""

from . import calibration
from .background import MedianBackground, SubtractorBackground
from .follow import BRIDGED, FOUND, MISSING, Follower, FollowSettings
from .locate import Candidate, Thresholds, locate
from .overlay import write_overlay
from .pipeline import NoObjectFound, batch, frame_range, link, track
from .reader import Frame, VideoInfo, VideoReader, open_video
from .region import Region, roi_region
from .result import VideoTrack
from .spin import SpinRate, brightness_signal, spin_from_signal, spin_rate
from .trk import write_video_trk

__all__ = [
    "BRIDGED",
    "FOUND",
    "MISSING",
    "Candidate",
    "FollowSettings",
    "Follower",
    "Frame",
    "MedianBackground",
    "NoObjectFound",
    "Region",
    "SpinRate",
    "SubtractorBackground",
    "Thresholds",
    "VideoInfo",
    "VideoReader",
    "VideoTrack",
    "batch",
    "brightness_signal",
    "calibration",
    "frame_range",
    "link",
    "locate",
    "open_video",
    "roi_region",
    "spin_from_signal",
    "spin_rate",
    "track",
    "write_overlay",
    "write_video_trk",
]
