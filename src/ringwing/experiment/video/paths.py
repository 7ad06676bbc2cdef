"""Linking over the whole clip: every frame's candidates, and the one physically plausible path through them.

The greedy follower of issue 10 took the largest candidate and followed it; on real footage
that is the thrower's arm, a walker, or the wrong ball.  Here every candidate of every frame
(up to ``MAX_CANDIDATES``, by score) may start or continue a path, and a path is scored as a
thrown object's track: a dynamic-programming pass (Viterbi) over the frames in which a path's
state is its last three detections, so that the next position is predicted by the parabola
through them (constant acceleration, in the frames' own times: a variable frame rate does not
bend it) and the deviation from that prediction measures the jerk.

* **Prediction and gate.**  Through three detections at times t1 < t2 < t3 (frame units), the
  position at t is the quadratic's (Lagrange weights w_i); the deviation of a measured centroid
  from it has variance ``r^2 (1 + sum w_i^2)`` (the centroids' noise) plus ``(jerk * (t - t1)
  (t - t2) (t - t3) / 6)^2`` (the error of a quadratic through a cubic: a slowly changing
  acceleration, drag, perspective).  Through two detections the line is the prediction and an
  acceleration up to ``max_accel`` is allowed (``(t - t1)(t - t2) max_accel / 2``); after one, any
  candidate within ``max_speed`` per frame.  A candidate is in the gate within ``gate`` squared
  standard deviations, or ``gate_floor_px``.
* **Score.**  Each detection of a path adds ``1 - d^2 / (2 gate)`` (1 on the prediction, 1/2 at
  the gate's edge; 1/2 for the first two, which nothing confirms yet), times its area over
  ``MIN_OBJECT_AREA`` up to 1 (fragments of walkers, leaves and compression noise are smaller
  than the smallest object tracked, and count in part), less ``AREA_COST`` times how far its area
  is from the path's recent areas (log ratio over log 4); each frame the path passes without a
  detection costs ``MISS_COST`` (not counted after its last detection: it may have ended).  A path
  ends after ``max_bridge`` frames in a row without a detection.  Paths whose last three
  detections agree have the same future, so only the best of them is kept (the Viterbi step);
  at most ``PER_DETECTION`` paths through each detection and ``BEAM`` in all are kept per frame.
* **Choice.**  A thrown object moves: each path's score is weighed by a motion term, its net
  speed (first detection to last) over ``FAST_RATIO`` times its size (the square root of its
  median area) per frame, up to 1, so that walkers, a swaying branch, a hand that stops or a
  fragment jittering in place rank low however long they last; the highest wins.  With a hint of
  the first position only paths that begin within ``first_radius_px`` of it count.  When the best
  path that shares less than half of its detections with the winner ranks within
  ``AMBIGUITY_MARGIN`` of it, the two are equally plausible: the moving one, then the one with
  the larger candidates (area x contrast x colour, the follower's old rule), is taken and the
  choice is **reported** (:attr:`Choice.ambiguous`), never made silently.

* **A flight, or nothing.**  Only a path that flies is chosen (:func:`.flight.flight_travel`): one
  holding a run of detections in a row, each ``FLIGHT_WINDOW`` (6) in a row of which lie on a
  parabola in time (constant acceleration, least squares in each coordinate) within the centroid
  noise -- their residual sum of squares over both coordinates at most ``r^2`` times the
  chi-square quantile of probability ``FLIGHT_PROBABILITY`` (0.999) with ``2 (FLIGHT_WINDOW - 3)``
  degrees of freedom, so that a true flight fails it once in a thousand windows -- and keep their
  size (each area within ``FLIGHT_OUTLINES`` (1.5) outlines of their median), along which the
  object travels at least ``FLIGHT_TRAVEL`` (5) times its size: a thrown object moving its own
  size per frame over the shortest such run, or, at a high frame rate, the same distance over
  more frames.  Six
  detections are a parabola's three parameters per coordinate and as many again to test it.  A
  blob jittering in place fits a parabola but does not travel; regions of a film, fragments of
  walkers or leaves that travel jump off any parabola by pixels or change their size.  When no
  path flies, the clip holds no thrown object (:attr:`Choice.refused` names the most plausible
  path).  The linking searches for paths that fit, so a path of candidates strung together by
  chance can pass the test where candidates are many; docs/video.md reports how often that
  happened on footage without a thrown object.

Nothing is invented: the chosen path's detections are the found frames, the frames it passes
between them are bridged by the smoother (:mod:`.verdict`), and the frames before its first or
after its last detection are missing.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from .flight import FLIGHT_TRAVEL, MIN_OBJECT_AREA, flight_travel

#: Candidates per frame that may start or continue a path (the largest scores).
MAX_CANDIDATES = 48
#: Paths kept per frame (at most ``PER_DETECTION`` through each detection), finished paths kept.
BEAM, PER_DETECTION, KEPT = 480, 3, 48
#: Score terms (see the module docstring).
MISS_COST, AREA_COST = 0.5, 0.5
#: A path moving at least this many times its size per frame is a flying object.
FAST_RATIO = 1.0
#: A path whose only candidate in a frame gains this much is not also continued without it.
SURE_GAIN = 0.9
#: Two paths ranking within this of each other are equally plausible.
AMBIGUITY_MARGIN = 1.0
#: Paths whose predictions may have a merged region split (:meth:`Linker.leading`).
LEADING = 8
@dataclass(frozen=True)
class Detection:
    """A candidate in its frame: frame number, time (frame units), and the candidate itself."""

    key: int
    frame: int
    t: float
    candidate: object

    @property
    def xy(self) -> tuple[float, float]:
        return self.candidate.x, self.candidate.y


@dataclass
class Path:
    """A path: its detections (oldest first), their gains, its score and the frames since its last."""

    detections: tuple
    gains: tuple
    score: float
    misses: int = 0
    _plausibility: float | None = field(default=None, repr=False, compare=False)
    _flies: bool | None = field(default=None, repr=False, compare=False)

    @property
    def last(self) -> tuple:
        return tuple(d.key for d in self.detections[-3:])

    def net_speed(self) -> float:
        """From the first detection to the last, per frame unit: a blob jittering in place (a walker's
        limbs, a branch) has little of it however much it jumps from frame to frame."""
        if len(self.detections) < 2:
            return 0.0
        first, last = self.detections[0], self.detections[-1]
        return math.dist(first.xy, last.xy) / max(last.t - first.t, 1e-9)

    def median_extent(self) -> float:
        # the square root of the area: a blurred streak is long along the motion, but its area grows
        # only as the object's size times the streak
        return float(np.median([math.sqrt(d.candidate.area) for d in self.detections]))

    @property
    def fast(self) -> bool:
        return self.motion_term() >= 1.0

    def motion_term(self) -> float:
        """How much it moves like a thrown object, 0 to 1: its net speed over ``FAST_RATIO`` times its
        size (the square root of its area, at least the smallest object's) per frame."""
        if len(self.detections) < 2:
            return 0.0
        size = max(self.median_extent(), math.sqrt(MIN_OBJECT_AREA))
        return min(1.0, self.net_speed() / (FAST_RATIO * size))

    @property
    def plausibility(self) -> float:
        """The score weighed by the motion term: what the choice ranks by (computed once)."""
        if self._plausibility is None:
            self._plausibility = self.score * self.motion_term()
        return self._plausibility

    def flies(self, r: float) -> bool:
        """Whether it holds a flight (see the module docstring), with centroid noise ``r`` (px;
        computed once)."""
        if self._flies is None:
            self._flies = flight_travel(self.detections, r, enough=FLIGHT_TRAVEL) >= FLIGHT_TRAVEL
        return self._flies

    def candidate_score(self) -> float:
        return float(np.mean([d.candidate.score for d in self.detections]))

    def keys(self) -> set:
        return {d.key for d in self.detections}


@dataclass
class Choice:
    """The linking's outcome: the chosen path (None: nothing moving), and whether it was ambiguous.

    Attributes
    ----------
    path : Path or None
    ambiguous : bool
        Another path, mostly disjoint from it, was as plausible (within ``AMBIGUITY_MARGIN``).
    rival : Path or None
        That other path (or the best disjoint one, for the record).
    refused : Path or None
        With no path chosen, the most plausible path, which does not fly (:meth:`Path.flies`).
    """

    path: Path | None
    ambiguous: bool = False
    rival: Path | None = None
    candidates: dict = field(default_factory=dict)
    refused: Path | None = None


class Linker:
    """The dynamic-programming pass over a clip's frames (see the module docstring).

    Parameters
    ----------
    settings : FollowSettings
        ``r`` (centroid noise, px), ``gate``, ``gate_floor_px``, ``max_bridge``, ``first`` and
        ``first_radius_px``, ``jerk``, ``max_accel`` and ``max_speed``.
    diagonal : float
        The region's diagonal (px): the default ``max_speed`` is a quarter of it per frame.
    """

    def __init__(self, settings, diagonal: float):
        self.settings = settings
        self.max_speed = settings.max_speed if settings.max_speed is not None else diagonal / 4
        self.paths: list[Path] = []
        self.finished: list[Path] = []
        self.frames: dict[int, list[Detection]] = {}
        self._next_key = 0
        self.last_frame = None

    # ---------------------------------------------------------------- per frame

    def take(self, frame: int, t: float, candidates: list) -> None:
        """Add one frame's candidates (``t`` in frame units, from the frame's timestamp)."""
        chosen = sorted(candidates, key=lambda c: c.score, reverse=True)[:MAX_CANDIDATES]
        detections = []
        for c in chosen:
            detections.append(Detection(self._next_key, frame, t, c))
            self._next_key += 1
        self.frames[frame] = detections
        self.last_frame = frame
        grown: dict[tuple, Path] = {}
        for path in self.paths:
            best_gain = 0.0
            for detection, gain in self._gated(path, detections):
                best_gain = max(best_gain, gain)
                self._keep(grown, Path((*path.detections, detection), (*path.gains, gain),
                                       path.score + gain - self._area_cost(path, detection)))
            if best_gain >= SURE_GAIN and len(detections) == 1:
                continue  # the only candidate, on the prediction: passing it by is not worth a path
            if path.misses < self.settings.max_bridge:
                self._keep(grown, Path(path.detections, path.gains, path.score - MISS_COST, path.misses + 1))
            else:
                self._finish(path)
        for detection in detections:
            if self._may_start(detection):
                self._keep(grown, Path((detection,), (0.5,), 0.5))
        ranked = sorted(grown.values(), key=lambda p: p.score, reverse=True)
        # the beam keeps the best few paths through each detection, so that a young path (the
        # object just appearing, or seen again after a gap) is not crowded out by old ones elsewhere
        kept, through = [], {}
        for path in ranked:
            last = path.detections[-1].key
            through[last] = through.get(last, 0) + 1
            if through[last] <= PER_DETECTION and len(kept) < BEAM:
                kept.append(path)
            else:
                self._finish(path)
        self.paths = kept

    def following(self):
        """The path to search around in the next frame, or None (search everywhere).

        The best path, of at least two detections, ending on a detection of the last frame: a
        window around its prediction is searched (the fast path of :func:`~.pipeline.track`) when
        it also holds every other candidate of the last frame (:meth:`last_points`), so that the
        window loses nothing that was seen but specks.
        """
        if not self.paths:
            return None
        best = self.paths[0]
        return best if best.misses == 0 and len(best.detections) >= 2 else None

    def leading(self, count: int = LEADING) -> list[Path]:
        """The best ``count`` paths (by score) of at least three detections that end on the last
        frame, one per last detection: those whose next detection a merged region may hide
        (:mod:`.split`)."""
        out, seen = [], set()
        for path in self.paths:
            last = path.detections[-1].key
            if path.misses == 0 and len(path.detections) >= 3 and last not in seen:
                out.append(path)
                seen.add(last)
                if len(out) == count:
                    break
        return out

    def last_points(self) -> list[tuple[float, float]]:
        """The positions of the last frame's candidates, but specks (under half the smallest
        object's area, counting a quarter or less in a path's score) that no window need hold."""
        return [d.xy for d in self.frames.get(self.last_frame, []) if d.candidate.area >= MIN_OBJECT_AREA / 2]

    def predict(self, path: Path, t: float) -> tuple[float, float, float]:
        """``(x, y, reach)``: the path's prediction at ``t`` and how far a gated candidate may be (px)."""
        x, y, sigma, floor = self._prediction(path, t)
        return x, y, math.sqrt(self.settings.gate) * sigma + floor

    def finish(self) -> Choice:
        """Close every path and choose (see the module docstring)."""
        for path in self.paths:
            self._finish(path)
        self.paths = []
        self._prune()
        pool = self.finished
        hint = self.settings.first
        if hint is not None:
            pool = [p for p in pool
                    if math.dist(p.detections[0].xy, hint) <= self.settings.first_radius_px]
        pool.sort(key=lambda p: p.plausibility, reverse=True)
        flying = [p for p in pool if p.flies(self.settings.r)]
        if not flying:
            return Choice(None, candidates=self.frames, refused=pool[0] if pool else None)
        pool = flying
        best = pool[0]
        keys = best.keys()
        rivals = [p for p in pool[1:] if len(p.keys() & keys) < 0.5 * len(keys)]
        rival = rivals[0] if rivals else None
        ambiguous = rival is not None and rival.plausibility >= best.plausibility - AMBIGUITY_MARGIN
        if ambiguous and (rival.fast, rival.candidate_score()) > (best.fast, best.candidate_score()):
            best, rival = rival, best
        return Choice(best, ambiguous, rival, self.frames)

    # ---------------------------------------------------------------- internals

    def _keep(self, grown: dict, path: Path) -> None:
        key = path.last if path.misses == 0 else (*path.last, -path.misses)
        held = grown.get(key)
        if held is None or path.score > held.score:  # the loser has the same future, and less
            grown[key] = path

    def _finish(self, path: Path) -> None:
        if len(path.detections) < 3:
            return
        # the frames after a path's last detection are no evidence against it: it may have ended
        self.finished.append(Path(path.detections, path.gains, path.score + MISS_COST * path.misses))
        if len(self.finished) > 4 * KEPT:
            self._prune()

    def _prune(self) -> None:
        """Keep the best of each family of finished paths (those sharing half their detections).

        Not a family's flying member before its others: on a film trailer that brought out
        flights of candidates strung together by chance inside families led by other paths.
        """
        kept: list[Path] = []
        for path in sorted(self.finished, key=lambda p: p.plausibility, reverse=True):
            keys = path.keys()
            if all(len(keys & other.keys()) < 0.5 * min(len(keys), len(other.keys())) for other in kept):
                kept.append(path)
            if len(kept) == KEPT:
                break
        self.finished = kept

    def _may_start(self, detection) -> bool:
        hint = self.settings.first
        return hint is None or math.dist(detection.xy, hint) <= self.settings.first_radius_px

    def _prediction(self, path: Path, t: float):
        """(x, y, sigma, floor) of the path at ``t`` (plain floats: a few of them, many times)."""
        s = self.settings
        recent = path.detections[-3:]
        times = [d.t for d in recent]
        points = [d.xy for d in recent]
        if len(recent) == 1:
            x, y = points[0]
            span = max(t - times[0], 1.0)
            reach = self.max_speed * span + recent[0].candidate.width
            return x, y, reach / math.sqrt(s.gate), s.gate_floor_px
        weights = []
        for i, ti in enumerate(times):
            w = 1.0
            for j, tj in enumerate(times):
                if j != i:
                    w *= (t - tj) / (ti - tj)
            weights.append(w)
        x = sum(w * p[0] for w, p in zip(weights, points, strict=True))
        y = sum(w * p[1] for w, p in zip(weights, points, strict=True))
        spread = s.r * s.r * (1.0 + sum(w * w for w in weights))
        product = abs(math.prod(t - ti for ti in times))
        if len(recent) == 2:
            # an unknown acceleration: the deviation from the line is up to max_accel (t-t1)(t-t2)/2
            allowance = s.max_accel * product / 2 / math.sqrt(s.gate)
        else:
            allowance = s.jerk * product / 6
        return x, y, math.sqrt(spread + allowance * allowance), s.gate_floor_px

    def _gated(self, path: Path, detections: list):
        if not detections:
            return []
        x, y, sigma, floor = self._prediction(path, detections[0].t)
        gate = self.settings.gate
        out = []
        for detection in detections:
            distance = math.hypot(detection.candidate.x - x, detection.candidate.y - y)
            d2 = (distance / sigma) ** 2
            if d2 <= gate or distance <= floor:
                gain = 0.5 if len(path.detections) < 2 else 1.0 - min(d2, gate) / (2 * gate)
                out.append((detection, gain * self._size_term(detection)))
        return out

    @staticmethod
    def _size_term(detection) -> float:
        """A detection smaller than the smallest object tracked counts in part: fragments of
        walkers, leaves and compression noise are that small."""
        return min(1.0, detection.candidate.area / MIN_OBJECT_AREA)

    @staticmethod
    def _area_cost(path: Path, detection) -> float:
        areas = sorted(d.candidate.area for d in path.detections[-9:])
        middle = len(areas) // 2
        reference = areas[middle] if len(areas) % 2 else 0.5 * (areas[middle - 1] + areas[middle])
        ratio = abs(math.log(max(detection.candidate.area, 1) / max(reference, 1)))
        return AREA_COST * min(1.0, ratio / math.log(4))
