"""The per-frame verdict of a linked path: found, bridged or missing, with positions and confidences.

The chosen path (:mod:`.paths`) gives the found frames: each its detection's centroid, the
measurement itself.  The frames the path passes between two detections are ``bridged``: their
positions come from the Rauch-Tung-Striebel smoother of the constant-acceleration filter
(:mod:`.kalman`) run over the path in the frames' own time steps, with their standard deviation
in ``sigma_px`` and confidence 0.  The frames before the path's first detection or after its last
are ``missing``: nothing is extrapolated.

The confidence of a found frame (0 to 1, a heuristic, not a probability) is the product of how
well its area matches the path's areas (the median of the last nine), its gain in the linking (1
on the prediction, 1/2 at the gate's edge and for the first two detections), its contrast (1 from
twice the high threshold on), its colour fraction (with a colour prior, 1 from half the pixels
on), and 1/2 when it touches the edge of the region of interest (``clipped``).
"""

from __future__ import annotations

import math

import numpy as np

from .follow import BRIDGED, FOUND, MISSING
from .kalman import ConstantAcceleration, smooth


def rows_of(choice, frames: list, settings, roi, diagonal: float) -> list[dict]:
    """One row per frame of ``frames`` (``(frame, t_frames, t_s)`` in order) for a :class:`Choice`."""
    rows = [_row(frame, t_s, MISSING) for frame, _, t_s in frames]
    path = choice.path
    if path is None:
        return rows
    found = {d.frame: (d, g) for d, g in zip(path.detections, path.gains, strict=True)}
    first, last = path.detections[0].frame, path.detections[-1].frame
    inside = [i for i, (frame, _, _) in enumerate(frames) if first <= frame <= last]
    kf = ConstantAcceleration(settings.q, settings.r)
    filtered, predicted, transitions, previous, areas = [], [], [], None, []
    for i in inside:
        frame, t, t_s = frames[i]
        if previous is None:
            d = found[frame][0]
            sigma_v = settings.sigma_v or diagonal / 8
            kf.start(d.candidate.x, d.candidate.y, sigma_v, settings.sigma_a)
            predicted.append((kf.x.copy(), kf.P.copy()))
            transitions.append(kf.F)
        else:
            kf.predict(t - previous)
            predicted.append((kf.x.copy(), kf.P.copy()))
            transitions.append(kf.F)
            if frame in found:
                kf.update(*found[frame][0].xy)
        filtered.append((kf.x.copy(), kf.P.copy()))
        previous = t
        if frame in found:
            d, gain = found[frame]
            c = d.candidate
            reference = float(np.median(areas)) if areas else c.area
            areas = [*areas[-8:], c.area]
            area_term = min(c.area, reference) / max(c.area, reference)
            clipped = (c.box.x0 <= roi.x0 or c.box.y0 <= roi.y0 or c.box.x1 >= roi.x1 or c.box.y1 >= roi.y1)
            confidence = area_term * gain * min(1.0, c.contrast / 2.0) * min(1.0, c.colour / 0.5)
            rows[i] = _row(frame, t_s, FOUND, x=c.x, y=c.y, area=c.area, clipped=clipped,
                           confidence=confidence * (0.5 if clipped else 1.0), brightness=c.brightness)
        else:
            rows[i] = _row(frame, t_s, BRIDGED)
    if any(rows[i]["status"] == BRIDGED for i in inside):
        states = smooth(filtered, predicted, transitions)
        for i, (x, P) in zip(inside, states, strict=True):
            if rows[i]["status"] == BRIDGED:
                rows[i].update(x_px=float(x[0]), y_px=float(x[3]),
                               sigma_px=float(math.sqrt(max(P[0, 0], P[3, 3]))))
    return rows


def _row(frame, t_s, status, *, x=math.nan, y=math.nan, confidence=0.0, area=0, brightness=math.nan,
         clipped=False) -> dict:
    return {"frame": int(frame), "t_s": float(t_s), "status": status, "x_px": x, "y_px": y,
            "confidence": float(confidence), "sigma_px": math.nan, "area_px": int(area),
            "brightness": brightness, "clipped": bool(clipped)}
