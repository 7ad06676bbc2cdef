"""An uploaded video tracked, and what the tracker saw drawn on some of its frames.

The upload is tracked by :func:`ringwing.experiment.video.track` (a private temporary copy under
its own name), and up to :data:`SHOWN` frames spread over the clip, always with the first and
last found, are drawn as ``track-video --overlay`` draws them
(:func:`~ringwing.experiment.video.overlay.drawn_frames`: the search window, the rejected
candidates, the taken one, the track and each frame's status) and laid out in one PNG.  Needs
the ``video`` extra (OpenCV, PyAV); without it the message says so.
"""

from __future__ import annotations

import base64

import numpy as np

from .fields import FieldError
from .uploads import as_file, decode, in_upload_words

SUFFIXES = (".mp4", ".mov", ".avi", ".mkv", ".m4v", ".webm")
#: Frames shown, and the columns of the sheet; each frame at most this wide (px).
SHOWN, COLUMNS, WIDTH_PX = 12, 3, 480


def frames_to_show(result) -> list[int]:
    """Up to :data:`SHOWN` frame numbers spread over the clip, with the first and last found."""
    frames = [int(f) for f in result.frame]
    picks = {frames[round(i)] for i in np.linspace(0, len(frames) - 1, min(SHOWN, len(frames)))}
    found = result.frame[result.found]
    if found.size:
        picks |= {int(found[0]), int(found[-1])}
    chosen = sorted(picks)
    while len(chosen) > SHOWN:  # the found ends were added: drop evenly spread ones, not the ends
        middle = [f for f in chosen if f not in (chosen[0], chosen[-1]) and f not in found[[0, -1]]]
        chosen.remove(middle[len(middle) // 2])
    return chosen


def sheet(images: list) -> np.ndarray:
    """The RGB images side by side in rows of :data:`COLUMNS`, each scaled to at most ``WIDTH_PX``."""
    from ..experiment.video._deps import require

    cv2 = require("cv2")
    scaled = []
    for image in images:
        scale = min(1.0, WIDTH_PX / image.shape[1])
        scaled.append(cv2.resize(image, (round(image.shape[1] * scale), round(image.shape[0] * scale)),
                                 interpolation=cv2.INTER_AREA))
    height, width = scaled[0].shape[:2]
    rows = [scaled[i:i + COLUMNS] for i in range(0, len(scaled), COLUMNS)]
    blank = np.full((height, width, 3), 255, np.uint8)
    return np.vstack([np.hstack([*row, *[blank] * (COLUMNS - len(row))]) for row in rows])


def tracked_video(filename: str | None, contents: str | None) -> dict:
    """Track an upload; ``{"image": PNG data URL, "summary": text, "rows": [[frame, t_s, status, x, y]]}``.

    Raises
    ------
    FieldError
        Nothing or no video uploaded, the video extra missing, or the tracker's refusal (a file
        that is not a video, nothing moving), with the upload's name.
    """
    data = decode("video", filename, contents, SUFFIXES)
    try:
        from ..experiment import video
        from ..experiment.video.overlay import drawn_frames

        with as_file(filename, data) as path:
            try:
                result = video.track(path)
                shown = dict(drawn_frames(result, set(frames_to_show(result))))
            except ValueError as exc:
                raise FieldError("video", in_upload_words(str(exc), path, filename)) from None
            png = _png(sheet([shown[f] for f in sorted(shown)]))
    except RuntimeError as exc:  # the video extra is not installed
        raise FieldError("video", str(exc)) from None
    counts = result.counts()
    summary = (f"{filename}: {result.video.width}x{result.video.height}, {len(result.frame)} frames; found "
               f"{counts['found']}, bridged {counts['bridged']}, missing {counts['missing']}"
               + ("; two paths were equally plausible (give the CLI --first or --colour)"
                  if result.ambiguous else "")
               + f"; frames shown: {', '.join(str(f) for f in sorted(shown))}")
    rows = [[int(f), round(float(t), 4), str(s), None if x != x else round(float(x), 2),
             None if y != y else round(float(y), 2)]
            for f, t, s, x, y in zip(result.frame, result.t_s, result.status, result.x_px, result.y_px,
                                     strict=True)]
    return {"image": "data:image/png;base64," + base64.b64encode(png).decode("ascii"), "summary": summary,
            "rows": rows}


def _png(rgb: np.ndarray) -> bytes:
    from ..experiment.video._deps import require

    cv2 = require("cv2")
    ok, encoded = cv2.imencode(".png", cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR))
    if not ok:
        raise FieldError("video", "the frames could not be drawn as a PNG")
    return encoded.tobytes()
