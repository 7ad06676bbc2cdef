"""Tracking a clip: background, then every frame located and linked, streaming (trackpy's ``batch``).

:func:`track` is the whole pipeline and the fast path: every frame's candidates go to the
linking over the clip (:mod:`.paths`), and while the best path's prediction holds all that the
last frame showed, the next frame is searched in a window around it, so a 1920x1080 frame costs
little more than its decoding; frames searched whole take the coarse path of :mod:`.coarse`.
A camera that moves or changes its exposure is brought onto the background's reference first
(:mod:`.steady`); the positions are reported in each frame's own pixels.  :func:`batch` locates
candidates in every frame of the region without a motion model (a table, to inspect or to link
yourself; no camera compensation), and :func:`link` links such a table; they give the same track
as :func:`track` where the windows do not cut a candidate.

Memory is bounded whatever the clip's length: one decoded frame at a time, the background's
samples while it is built, and a few numbers per candidate.
"""

from __future__ import annotations

import math

import numpy as np

from .background import MedianBackground, make_background
from .coarse import CoarseBackground, locate_everywhere
from .follow import FollowSettings
from .locate import FAINT_CONTRAST, SMOOTH_MIN_AREA, Thresholds, chroma_of, locate
from .paths import Linker
from .reader import VideoReader
from .region import cut, even, roi_region, window_around
from .result import VideoTrack
from .verdict import rows_of

#: Columns of :func:`batch`'s table.
BATCH_COLUMNS = ["frame", "x_px", "y_px", "area_px", "contrast", "colour", "brightness", "width_px",
                 "height_px", "t_s"]


class NoObjectFound(ValueError):
    """Nothing moving, or nothing moving as a thrown object does (:mod:`.paths`), was found in the
    frames searched (a ``ValueError`` naming them)."""


def frame_range(info, start_frame: int = 0, end_frame: int | None = None) -> tuple[int, int]:
    """The inclusive frame range ``(start, end)`` checked against the video.

    Raises
    ------
    ValueError
        A start or end that is not a whole number >= 0, lies beyond the last frame, or a start
        after the end.
    """
    last = info.frame_count - 1
    end = last if end_frame is None else end_frame
    for name, value in (("start_frame", start_frame), ("end_frame", end)):
        if isinstance(value, bool) or not isinstance(value, int) or value < 0:
            raise ValueError(f"{name}: {value!r} must be a whole number >= 0")
        if value > last:
            raise ValueError(f"{name}: {value} is beyond the last frame of {info.path} "
                             f"(it has {info.frame_count} frames, 0 to {last})")
    if start_frame > end:
        raise ValueError(f"start_frame: {start_frame} is after end_frame {end}; the start must not "
                         "come after the end")
    return start_frame, end


#: Fewest frames a range may hold: a path is three detections (:mod:`.paths`).
MIN_FRAMES = 3


def check_length(info, start: int, end: int) -> None:
    """Refuse a range too short to track (a single-frame video included), naming it.

    Raises
    ------
    ValueError
        ``clip.mp4: the video holds a single frame; tracking needs at least 3``.
    """
    count = end - start + 1
    if count >= MIN_FRAMES:
        return
    if info.frame_count < MIN_FRAMES:
        held = "a single frame" if info.frame_count == 1 else f"{info.frame_count} frames"
        raise ValueError(f"{info.path}: the video holds {held}; tracking needs at least {MIN_FRAMES} "
                         "(a path is three detections)")
    raise ValueError(f"start_frame, end_frame: frames {start} to {end} are {count} frame"
                     f"{'' if count == 1 else 's'}; tracking needs at least {MIN_FRAMES} (a path is three "
                     "detections)")


def reader_of(video, frame_rate_hz: float | None = None) -> VideoReader:
    """``video`` opened (a path) or as given (a reader), with ``frame_rate_hz`` if given."""
    if isinstance(video, VideoReader):
        if frame_rate_hz is not None:
            return VideoReader(video.path, frame_rate_hz=frame_rate_hz)
        return video
    return VideoReader(video, frame_rate_hz=frame_rate_hz)


def track(video, *, start_frame: int = 0, end_frame: int | None = None, roi=None, first=None,
          colour=None, background: str = "median", samples: int = 15, threshold: float | None = None,
          min_area: int = 4, settings: FollowSettings | None = None, frame_rate_hz: float | None = None,
          progress=None) -> VideoTrack:
    """Find and follow the one moving object of a clip.

    Parameters
    ----------
    video : str, Path or VideoReader
        The video file.
    start_frame, end_frame : int, optional
        The frames to track (inclusive; default: all).
    roi : (x, y, width, height), optional
        Look only inside this rectangle (pixels).
    first : (x, y), optional
        Hint of the object's position in the first frames (pixels): the first detection is the
        candidate nearest to it (within ``settings.first_radius_px``).
    colour : str or (r, g, b), optional
        Colour prior: keep only candidates of this colour (``"red"`` for the paper's ring).
    background : {"median", "mog2", "knn"}
        The background model (:mod:`.background`).
    samples : int
        Frames sampled for the median background.
    threshold : float, optional
        Low detection threshold (8-bit levels; the high one is twice it); default: from the noise.
    min_area : int
        Fewest pixels of a detection.
    settings : FollowSettings, optional
        Gating and bridging (:mod:`.follow`).
    frame_rate_hz : float, optional
        Frame rate for the times if the file's is not the capture rate.
    progress : callable, optional
        ``progress(done, total)`` in frames, through the background's pass and the tracking pass.

    Returns
    -------
    VideoTrack

    Raises
    ------
    ValueError
        Not a video, an empty one, one or a range of fewer than 3 frames, a frame range or region
        that does not fit the video, a hint outside the region; :class:`NoObjectFound` when
        nothing moving is found (naming the frames searched).
    """
    reader = reader_of(video, frame_rate_hz)
    info = reader.info
    start, end = frame_range(info, start_frame, end_frame)
    check_length(info, start, end)
    roi_box = roi_region(roi, info.width, info.height)
    frame_box = roi_region(None, info.width, info.height)
    region = even(roi_box, frame_box)
    settings = _with_hint(settings or FollowSettings(), first)
    _check_hint(settings, roi_box)
    diagonal = math.hypot(region.width, region.height)
    linker = Linker(settings, diagonal)
    prior = chroma_of(colour) if colour is not None else None
    if not isinstance(min_area, int) or isinstance(min_area, bool) or min_area < 1:
        raise ValueError(f"min_area: {min_area!r} must be a whole number >= 1 (pixels)")
    count = end - start + 1
    report = _progress(progress, 2 * count)  # the background's pass, then the tracking pass
    model = make_background(background, reader, start, end, region, samples=samples,
                            progress=None if report is None else report)
    thresholds = Thresholds.from_noise(model.noise, threshold, model.smooth_noise)
    coarse = CoarseBackground(model) if isinstance(model, MedianBackground) else None
    options = {"colour": prior, "min_area": min_area}
    done, seen, windows, matrices = count, [], {}, {}
    steadier = model.steadier
    for frame in reader.frames(start, end):
        model.update(frame)
        if steadier is not None:  # a moving camera or exposure: the frame brought onto the reference
            frame, matrices[frame.index] = steadier.steady(frame, region)
        t_s = _time_of(frame, info)
        t = t_s * info.frame_rate_hz  # frame units: the motion model's px/frame keep their meaning
        window = _window(linker, t, region)
        if window == region:
            candidates = locate_everywhere(frame, model, coarse, thresholds, **options)
        else:
            # in the window the plain regions first; the faint ones too only if there are none, or
            # all are weak and large enough for their smoothed region to replace them (locate)
            candidates = locate(frame, model, window, thresholds, faint=False, **options)
            if all(c.contrast < FAINT_CONTRAST and c.area >= SMOOTH_MIN_AREA for c in candidates):
                candidates = locate(frame, model, window, thresholds, **options)
            if any(cut(c.box, window, region) for c in candidates):
                # the window cut a candidate (the object moved further than predicted): look everywhere
                window = region
                candidates = locate_everywhere(frame, model, coarse, thresholds, **options)
        if prior is None and coarse is not None:
            candidates = _with_parts(candidates, linker, t, frame, model, thresholds, region, min_area)
        candidates = _inside(candidates, roi_box)
        linker.take(frame.index, t, candidates)
        seen.append((frame.index, t, t_s))
        windows[frame.index] = (window.x0, window.y0, window.x1, window.y1)
        if report is not None:
            report(done + frame.index - start + 1)
    choice = linker.finish()
    rows = rows_of(choice, seen, settings, roi_box, diagonal)
    candidates = _candidates(choice)
    if steadier is not None and steadier.moving:
        rows, candidates, windows = _to_frames(rows, candidates, windows, matrices)
    recorded = {
        "start_frame": start, "end_frame": end, "roi": list(roi_box.as_roi()),
        "first": None if first is None else [float(v) for v in first],
        "colour": None if colour is None else (colour if isinstance(colour, str) else list(colour)),
        "background": background, "background_samples": list(model.samples),
        "threshold_low": thresholds.low, "threshold_high": thresholds.high,
        "noise": model.noise,
        "min_area": min_area, "gate": settings.gate, "max_bridge": settings.max_bridge,
        **_linking(choice),
        "camera_moves": bool(steadier is not None and steadier.moving),
        "exposure_changes": bool(steadier is not None and steadier.exposure),
    }
    result = VideoTrack.from_rows(rows, info, recorded, candidates, windows)
    if not result.found.any():
        where = (f"in frames {start} to {end} inside x {roi_box.x0}..{roi_box.x1}, "
                 f"y {roi_box.y0}..{roi_box.y1} (detection threshold {thresholds.low:.3g} levels"
                 + (f", colour {colour}" if colour is not None else "")
                 + (f", near the hint {tuple(first)}" if first is not None else "") + ")")
        if choice.refused is not None:
            why = _refusal(choice.refused, settings)
            raise NoObjectFound(f"{info.path}: no thrown object found {where}: {why}")
        raise NoObjectFound(f"{info.path}: no moving object found {where}")
    return result


def _refusal(path, settings) -> str:
    """Why the most plausible path is not a flight (:meth:`~.paths.Path.flies`), in a clause."""
    from .flight import FLIGHT_TRAVEL, FLIGHT_WINDOW

    frames = [d.frame for d in path.detections]
    return (f"the most plausible path (frames {frames[0]} to {frames[-1]}, {len(frames)} detections) "
            f"does not fly: no {FLIGHT_WINDOW} or more detections in a row on parabolas within the centroid "
            f"noise ({settings.r:g} px), keeping their size, travel {FLIGHT_TRAVEL:g} times it")


def batch(video, *, start_frame: int = 0, end_frame: int | None = None, roi=None, colour=None,
          samples: int = 15, threshold: float | None = None, min_area: int = 4,
          frame_rate_hz: float | None = None):
    """Every candidate of every frame, without a motion model: a DataFrame with a ``frame`` column.

    Columns ``frame, x_px, y_px, area_px, contrast, colour, brightness, width_px, height_px, t_s``
    (``t_s``: the frame's presentation time).  Each frame is searched whole (inside ``roi``), which
    is slower than :func:`track` on large video.
    """
    import pandas as pd

    reader = reader_of(video, frame_rate_hz)
    info = reader.info
    start, end = frame_range(info, start_frame, end_frame)
    roi_box = roi_region(roi, info.width, info.height)
    region = even(roi_box, roi_region(None, info.width, info.height))
    prior = chroma_of(colour) if colour is not None else None
    model = make_background("median", reader, start, end, region, samples=samples)
    thresholds = Thresholds.from_noise(model.noise, threshold, model.smooth_noise)
    coarse = CoarseBackground(model)
    rows, times = [], {}
    for frame in reader.frames(start, end):
        t_s = _time_of(frame, info)
        times[frame.index] = t_s
        found = locate_everywhere(frame, model, coarse, thresholds, colour=prior, min_area=min_area)
        for c in _inside(found, roi_box):
            rows.append((frame.index, c.x, c.y, c.area, c.contrast, c.colour, c.brightness, c.width,
                         c.height, t_s))
    table = pd.DataFrame(rows, columns=BATCH_COLUMNS)
    table.attrs.update(video=info, start_frame=start, end_frame=end, roi=list(roi_box.as_roi()), t_s=times)
    return table


def link(candidates, *, first=None, settings: FollowSettings | None = None) -> VideoTrack:
    """Follow the object through a table of candidates (:func:`batch`'s, or your own with its columns).

    The frames are those from the table's ``start_frame`` to ``end_frame`` (its ``attrs``, set by
    :func:`batch`); frames without a row have no candidate.
    """
    from .locate import Candidate
    from .region import Region

    info, start, end = (candidates.attrs[k] for k in ("video", "start_frame", "end_frame"))
    x, y, w, h = candidates.attrs["roi"]
    roi = Region(x, y, x + w, y + h)
    settings = _with_hint(settings or FollowSettings(), first)
    _check_hint(settings, roi)
    diagonal = math.hypot(w, h)
    linker = Linker(settings, diagonal)
    by_frame = {frame: group for frame, group in candidates.groupby("frame")}
    times = candidates.attrs.get("t_s", {})
    seen = []
    for index in range(start, end + 1):
        group = by_frame.get(index)
        listed = [] if group is None else [
            Candidate(r.x_px, r.y_px, int(r.area_px), r.contrast, r.colour, r.brightness, int(r.width_px),
                      int(r.height_px), _box(r)) for r in group.itertuples()]
        t_s = float(times.get(index, index / info.frame_rate_hz))
        linker.take(index, t_s * info.frame_rate_hz, listed)
        seen.append((index, t_s * info.frame_rate_hz, t_s))
    choice = linker.finish()
    rows = rows_of(choice, seen, settings, roi, diagonal)
    return VideoTrack.from_rows(rows, info, {"start_frame": start, "end_frame": end, "roi": [x, y, w, h],
                                             "linked": True, **_linking(choice)}, _candidates(choice))


def _box(row):
    from .region import Region

    x0, y0 = math.floor(row.x_px - row.width_px / 2), math.floor(row.y_px - row.height_px / 2)
    return Region(x0, y0, x0 + int(row.width_px), y0 + int(row.height_px))


def _time_of(frame, info) -> float:
    """The frame's presentation time (s), or ``index / fps`` without a timestamp."""
    return frame.time_s if math.isfinite(frame.time_s) else frame.index / info.frame_rate_hz


def _window(linker, t: float, region):
    """Where to search the frame at ``t``: around the followed path's prediction, or everywhere."""
    path = linker.following()
    if path is None:
        return region
    x, y, reach = linker.predict(path, t)
    last = path.detections[-1].candidate
    half = reach + 1.5 * max(last.width, last.height) + 4.0
    if 2 * half >= max(region.width, region.height):
        return region
    window = window_around(x, y, half, half, region)
    # a prediction that left the region leaves nothing to search near it, and a window that does
    # not hold all that the last frame showed would lose it: search everywhere
    if window.width <= 0 or window.height <= 0 or not all(window.contains(*p) for p in linker.last_points()):
        return region
    return window


def _with_parts(candidates, linker, t: float, frame, model, thresholds, region, min_area):
    """The candidates and, where a leading path's prediction falls on a region that has not kept
    the path's size, that region's parts (:mod:`.split`), each region split once."""
    from .split import merged, split

    done, parts = set(), []
    for path in linker.leading():
        x, y, _ = linker.predict(path, t)
        area = float(np.median([d.candidate.area for d in path.detections[-9:]]))
        for c in merged(candidates, x, y, area):
            if id(c) not in done:
                done.add(id(c))
                parts += split(frame, model, c, thresholds, region, min_area=min_area)
    return candidates + parts if parts else candidates


def _linking(choice) -> dict:
    rival = choice.rival
    return {"linking": "paths", "ambiguous": bool(choice.ambiguous),
            "rival_frames": [] if rival is None or not choice.ambiguous else
            [int(d.frame) for d in rival.detections]}


def _candidates(choice) -> dict:
    taken = set() if choice.path is None else choice.path.keys()
    return {frame: [(d.candidate.x, d.candidate.y, d.candidate.box.x0, d.candidate.box.y0, d.candidate.box.x1,
                     d.candidate.box.y1, d.key in taken) for d in detections]
            for frame, detections in choice.candidates.items()}


def _to_frames(rows, candidates, windows, matrices):
    """Positions, boxes and windows linked on the reference brought back into each frame's own
    image coordinates (a box or window: the bounding rectangle of its corners, whole pixels)."""
    from .steady import inverse_point

    def box_back(matrix, x0, y0, x1, y1):
        xs, ys = zip(*(inverse_point(matrix, x, y) for x in (x0, x1) for y in (y0, y1)), strict=True)
        return math.floor(min(xs)), math.floor(min(ys)), math.ceil(max(xs)), math.ceil(max(ys))

    for row in rows:
        if math.isfinite(row["x_px"]):
            row["x_px"], row["y_px"] = inverse_point(matrices[row["frame"]], row["x_px"], row["y_px"])
    moved = {frame: [(*inverse_point(matrices[frame], x, y), *box_back(matrices[frame], *box[:4]), box[4])
                     for x, y, *box in listed] for frame, listed in candidates.items()}
    return rows, moved, {frame: box_back(matrices[frame], *w) for frame, w in windows.items()}


def _check_hint(settings, roi) -> None:
    if settings.first is not None and not roi.contains(*settings.first):
        raise ValueError(f"first: {tuple(settings.first)!r} lies outside the region searched "
                         f"(x {roi.x0}..{roi.x1}, y {roi.y0}..{roi.y1})")


def _inside(candidates, roi_box):
    # the search rectangle has even corners; a centroid in its extra column or row is outside the ROI
    return [c for c in candidates if roi_box.contains(c.x, c.y)]


def _with_hint(settings: FollowSettings, first) -> FollowSettings:
    from dataclasses import replace

    if first is None:
        return settings
    try:
        point = tuple(float(v) for v in first)
    except (TypeError, ValueError):
        raise ValueError(f"first: {first!r} must be two numbers x, y (pixels)") from None
    if len(point) != 2 or not all(math.isfinite(v) for v in point):
        raise ValueError(f"first: {first!r} must be two finite numbers x, y (pixels)")
    return replace(settings, first=point)


def _progress(progress, total):
    if progress is None:
        return None
    return lambda done: progress(done, total)
