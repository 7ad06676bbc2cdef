"""Following one object from frame to frame: gating, bridging and the per-frame verdict (trackpy's ``link``).

A :class:`Follower` takes each frame's candidates (:func:`~.locate.locate`) in order:

* **Acquiring** (no track yet, or the track was lost): the candidate with the largest score
  (area x contrast x colour), or, before the first acquisition with a hint of the first position,
  the candidate nearest to the hint within ``first_radius_px``.  The filter starts there with an
  unknown velocity.
* **Following**: the filter predicts the position; candidates whose squared Mahalanobis distance
  from the prediction is within ``gate`` (chi-square with 2 degrees of freedom: 16 leaves out a
  true detection once in 3000 frames), or closer than ``gate_floor_px``, are in the gate, and the
  nearest one is taken.  Its centroid is the frame's position: the measurement, not the filter's
  estimate, so a found position never depends on the motion model.
* **Bridging**: a frame without a candidate in the gate (the object hidden or lost in noise) is
  ``bridged``.  Its position is the Rauch-Tung-Striebel smoother's, from the found frames on both
  sides of the gap, with its standard deviation in ``sigma_px``; its confidence is 0.  After
  ``max_bridge`` frames in a row the track is lost and the follower acquires anew.  A gap that no
  later detection closes is not bridged: those frames are ``missing`` (no position), so nothing
  is extrapolated.

The confidence of a found frame (0 to 1, a heuristic, not a probability) is the product of how
well its area matches the track's recent areas, how close it lies to the prediction (1 at the
prediction, 1/2 at the gate's edge; 1/2 for an acquisition, which nothing confirms yet), its
contrast (1 from twice the high threshold on), its colour fraction (with a colour prior, 1 from
half the pixels on), and 1/2 when it touches the edge of the region of interest or the frame
(``clipped``: part of it may be outside, which pulls the centroid inwards).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .kalman import ConstantAcceleration, smooth
from .region import Region, cut, window_around

#: Status of a frame whose object was located in it.
FOUND = "found"
#: Status of a frame the object crossed unseen, its position predicted across the gap.
BRIDGED = "bridged"
#: Status of a frame without the object.
MISSING = "missing"
#: Found areas the area consistency compares with.
AREA_MEMORY = 9


@dataclass(frozen=True)
class FollowSettings:
    """How the follower gates and bridges (pixels and frames).

    Attributes
    ----------
    q : float
        Jerk spectral density of the motion model (px^2/frame^5).
    r : float
        Centroid noise (px).
    gate : float
        Squared Mahalanobis distance (dimensionless) that a candidate may have from the prediction.
    gate_floor_px : float
        A candidate this close to the prediction is always in the gate.
    max_bridge : int
        Frames in a row without the object before the track is lost.
    first : (float, float), optional
        Hint of the object's first position (image pixels).
    first_radius_px : float
        How far from the hint the first detection may be.
    sigma_v, sigma_a : float, optional
        The unknown velocity's (px/frame) and acceleration's (px/frame^2) spread at an
        acquisition; default: an eighth of the region's diagonal, and 2.
    jerk : float
        The linking's allowance for a changing acceleration (px/frame^3, :mod:`.paths`).
    max_accel : float
        The largest acceleration a path may show between its second and third detection
        (px/frame^2).
    max_speed : float, optional
        The fastest a path may move between its first two detections (px/frame); default: a
        quarter of the region's diagonal.
    """

    q: float = 0.1
    r: float = 0.5
    gate: float = 16.0
    gate_floor_px: float = 4.0
    max_bridge: int = 10
    first: tuple | None = None
    first_radius_px: float = 40.0
    sigma_v: float | None = None
    sigma_a: float = 2.0
    jerk: float = 1.0
    max_accel: float = 10.0
    max_speed: float | None = None

    def __post_init__(self):
        for name in ("q", "r", "gate", "first_radius_px", "sigma_a", "jerk", "max_accel"):
            value = getattr(self, name)
            if not (isinstance(value, (int, float)) and math.isfinite(value) and value > 0):
                raise ValueError(f"{name}: {value!r} must be a finite number > 0")
        if isinstance(self.max_bridge, bool) or not isinstance(self.max_bridge, int) or self.max_bridge < 0:
            raise ValueError(f"max_bridge: {self.max_bridge!r} must be a whole number >= 0 (frames)")


class Follower:
    """The follower's state over a clip (see the module docstring).

    ``region`` is where the windows may lie (even corners for 4:2:0 chroma), ``roi`` the region of
    interest inside it (default: the same), whose edges make a detection ``clipped``.

    Use :meth:`window` before locating in a frame and :meth:`take` after; :meth:`finish` at the
    end returns the per-frame rows.
    """

    def __init__(self, region: Region, settings: FollowSettings = FollowSettings(),
                 roi: Region | None = None):
        self.region, self.settings, self.roi = region, settings, roi or region
        if settings.first is not None and not self.roi.contains(*settings.first):
            raise ValueError(f"first: {tuple(settings.first)!r} lies outside the region searched "
                             f"(x {self.roi.x0}..{self.roi.x1}, y {self.roi.y0}..{self.roi.y1})")
        self.filter = ConstantAcceleration(settings.q, settings.r)
        self.rows: list[dict] = []
        self.segment: list[tuple] = []  # (row, filtered (x, P), predicted (x, P)) of the current track
        self.following = False
        self.acquired_once = False
        self.misses = 0
        self.areas: list[int] = []
        self.extent = 0.0

    # ---------------------------------------------------------------- per frame

    def window(self) -> Region:
        """Predict the next frame and return where to look (the whole region when acquiring)."""
        if not self.following:
            return self.region
        self.filter.predict()
        self._predicted = (self.filter.x.copy(), self.filter.P.copy())
        S = self.filter.innovation_covariance()
        reach = math.sqrt(self.settings.gate * max(S[0, 0], S[1, 1])) + self.settings.gate_floor_px
        half = reach + 1.5 * self.extent + 4.0
        if 2 * half >= max(self.region.width, self.region.height):
            return self.region
        x, y = self.filter.position
        window = window_around(x, y, half, half, self.region)
        # a prediction that left the region leaves nothing to search near it: search everywhere
        return window if window.width > 0 and window.height > 0 else self.region

    def cut_by(self, candidate, window: Region) -> bool:
        """Whether ``candidate`` touches an edge of ``window`` that is not the region's (look wider)."""
        return cut(candidate.box, window, self.region)

    def take(self, frame: int, candidates: list) -> str:
        """Decide frame ``frame`` from its candidates; returns its status."""
        if not self.following:
            return self._acquire(frame, candidates)
        chosen, d2 = self._gated(candidates)
        if chosen is None:
            return self._miss(frame)
        self.filter.update(chosen.x, chosen.y)
        gate_term = 1.0 - 0.5 * min(1.0, d2 / self.settings.gate)
        self._found(frame, chosen, gate_term)
        return FOUND

    def finish(self) -> list[dict]:
        """Close the last track and return the rows, one per frame taken."""
        self._close()
        return self.rows

    # ---------------------------------------------------------------- decisions

    def _acquire(self, frame, candidates) -> str:
        pool = candidates
        hint = self.settings.first
        if hint is not None and not self.acquired_once:
            pool = [c for c in candidates if math.hypot(c.x - hint[0], c.y - hint[1])
                    <= self.settings.first_radius_px]
            pool.sort(key=lambda c: math.hypot(c.x - hint[0], c.y - hint[1]))
        if not pool:
            self._row(frame, MISSING)
            return MISSING
        chosen = pool[0]
        sigma_v = self.settings.sigma_v or math.hypot(self.region.width, self.region.height) / 8
        self.filter.start(chosen.x, chosen.y, sigma_v, self.settings.sigma_a)
        self.following, self.acquired_once, self.misses, self.areas = True, True, 0, []
        self._predicted = (self.filter.x.copy(), self.filter.P.copy())
        self._found(frame, chosen, 0.5)
        return FOUND

    def _gated(self, candidates):
        if not candidates:
            return None, math.inf
        points = np.array([(c.x, c.y) for c in candidates])
        d2 = self.filter.distances(points)
        x, y = self.filter.position
        near = np.hypot(points[:, 0] - x, points[:, 1] - y) <= self.settings.gate_floor_px
        inside = (d2 <= self.settings.gate) | near
        if not inside.any():
            return None, math.inf
        best = int(np.argmin(np.where(inside, d2, np.inf)))
        return candidates[best], float(d2[best])

    def _miss(self, frame) -> str:
        self.misses += 1
        if self.misses > self.settings.max_bridge:
            self._close()
            self._row(frame, MISSING)
            return MISSING
        self._row(frame, BRIDGED)
        self._keep_state()
        return BRIDGED

    def _found(self, frame, candidate, gate_term) -> None:
        self.misses = 0
        reference = float(np.median(self.areas)) if self.areas else candidate.area
        area_term = min(candidate.area, reference) / max(candidate.area, reference)
        self.areas = [*self.areas[-(AREA_MEMORY - 1):], candidate.area]
        self.extent = float(max(candidate.width, candidate.height))
        clipped = self._clipped(candidate)
        colour_term = min(1.0, candidate.colour / 0.5)
        confidence = area_term * gate_term * min(1.0, candidate.contrast / 2.0) * colour_term
        self._row(frame, FOUND, x=candidate.x, y=candidate.y, area=candidate.area, clipped=clipped,
                  confidence=confidence * (0.5 if clipped else 1.0), brightness=candidate.brightness)
        self._keep_state()

    def _keep_state(self) -> None:
        """Remember the last row's filtered and predicted states, for the smoother."""
        filtered = (self.filter.x.copy(), self.filter.P.copy())
        self.segment.append((len(self.rows) - 1, filtered, self._predicted))

    def _clipped(self, candidate) -> bool:
        box, region = candidate.box, self.roi
        return box.x0 <= region.x0 or box.y0 <= region.y0 or box.x1 >= region.x1 or box.y1 >= region.y1

    def _row(self, frame, status, *, x=math.nan, y=math.nan, confidence=0.0, area=0, brightness=math.nan,
             clipped=False) -> None:
        self.rows.append({"frame": int(frame), "status": status, "x_px": x, "y_px": y,
                          "confidence": float(confidence), "sigma_px": math.nan, "area_px": int(area),
                          "brightness": brightness, "clipped": bool(clipped)})

    def _close(self) -> None:
        """End the current track: smooth its bridged frames, drop the gap no detection closed."""
        segment, self.segment, self.following = self.segment, [], False
        while segment and self.rows[segment[-1][0]]["status"] == BRIDGED:
            row = segment.pop()[0]
            self.rows[row]["status"] = MISSING
        if not any(self.rows[row]["status"] == BRIDGED for row, _, _ in segment):
            return
        states = smooth([f for _, f, _ in segment], [p for _, _, p in segment])
        for (row, _, _), (x, P) in zip(segment, states, strict=True):
            if self.rows[row]["status"] == BRIDGED:
                self.rows[row].update(x_px=float(x[0]), y_px=float(x[3]),
                                      sigma_px=float(math.sqrt(max(P[0, 0], P[3, 3]))))
