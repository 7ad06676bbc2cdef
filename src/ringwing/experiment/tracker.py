"""Tracker's own files: ``.trk`` projects and ``.trz`` zips, read as Tracker shows them, and written.

Everything here follows the Tracker and OSP sources (see docs/experiment.md):

* ``ImageCoordSystem`` (OpenSourcePhysics/osp, ``media/core/ImageCoordSystem.java``): the
  image-to-world transform of frame n is the inverse of the affine map
  ``x_img = sx cos(a) X - sx sin(a) Y + x0``, ``y_img = -sy sin(a) X - sy cos(a) Y + y0``
  (``updateTransforms``), with the origin (x0, y0) in pixels, the scale (sx, sy) in pixels per
  world unit and the angle a of the world x axis counter-clockwise from the image x axis; the
  image y axis points down.  The file stores the angle in **degrees** (``FrameData``:
  ``an = getAngle(n)*180/Math.PI``; the loader converts back with ``an*Math.PI/180``) and only
  frame 0 and the key frames; a key frame's values hold until the next key frame, and a
  quantity that is fixed (``fixedorigin`` ...) takes the last value loaded for every frame.
* ``PointMass`` (OpenSourcePhysics/tracker, ``cabrillo/tracker/PointMass.java``): ``framedata``
  is indexed by frame number and holds image positions (``x``, ``y`` in pixels) of the marked
  frames only; ``refreshData`` shows a point only if its frame is a step of the video clip
  (``VideoClip.includesFrame``: ``startframe + i*stepsize``, ``i < stepcount``), at the time
  ``VideoPlayer.getStepTime(step)/1000`` s with ``getStepTime = step*delta_t*stepsize +
  starttime`` (ms; ``StepperClipControl``, ``VideoPlayer``) and ``delta_t`` the clip control's
  frame duration in ms (``ClipControl.Loader``).
* ``.trz`` (``TrackerIO.AsyncLoader.loadTRZ``): a zip whose ``.trk`` entries are the projects.

A Tracker video with a variable frame rate has per-frame times from the video itself, which a
``.trk`` does not hold: the times here assume the constant frame duration ``delta_t`` (exact for
image sequences, no video, and constant-frame-rate videos).  Tracker's ``frameshift`` and a
reference-frame coordinate system change which frame a mark belongs to or what the coordinates
mean; files using them are refused rather than read wrongly.
"""

from __future__ import annotations

import math
import zipfile
import zlib
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .. import _io
from ..errors import InputError
from . import _ospxml
from .track import Track, build_track
from .units import length_factor, resolve_length_unit

TRACKER_PANEL = "org.opensourcephysics.cabrillo.tracker.TrackerPanel"
POINT_MASS = "org.opensourcephysics.cabrillo.tracker.PointMass"
POINT_MASS_DATA = "org.opensourcephysics.cabrillo.tracker.PointMass$FrameData"
COORD_SYSTEM = "org.opensourcephysics.media.core.ImageCoordSystem"
COORD_DATA = "org.opensourcephysics.media.core.ImageCoordSystem$FrameData"
VIDEO_CLIP = "org.opensourcephysics.media.core.VideoClip"
CLIP_CONTROL = "org.opensourcephysics.media.core.StepperClipControl"
#: Largest ``.trk`` read, bytes (also a ``.trk`` inflated from a ``.trz``).  Tracker writes about
#: 250 bytes per mark: 50 MB hold 200,000 marks, an hour of one track at 60 frames per second.
MAX_TRK_BYTES = 50_000_000
#: Largest compression ratio of a ``.trk`` inside a ``.trz`` (inflated over stored size).  Tracker's
#: XML deflates by 5-20 times; a "zip bomb" (a member of zeros or blank lines) by 1000 and more.
MAX_TRZ_RATIO = 200
#: What :func:`read_trk` does with an uncalibrated project (Tracker's default scale of 1 px per unit).
UNCALIBRATED = ("error", "pixels")


@dataclass(frozen=True)
class CoordSystem:
    """Tracker's image coordinate system: origin, angle and scale per frame.

    Each quantity is piecewise constant: ``*_keys`` are ``(frame, a, b)`` tuples sorted by
    frame, and frame f uses the last key at or before f (frames before the first key use
    Tracker's defaults: origin (0, 0), angle 0, scale 1).  ``angle_keys`` hold (cos, sin) of
    the angle, normalised as ``ImageCoordSystem.setCosineSine`` does.
    """

    origin_keys: tuple
    angle_keys: tuple
    scale_keys: tuple

    @classmethod
    def fixed(cls, origin_px: tuple[float, float], angle_deg: float, scale_px_per_unit: float) -> CoordSystem:
        """One origin (pixels), angle (degrees, counter-clockwise) and scale (pixels per world unit)."""
        c, s = _cos_sin(angle_deg)
        return cls(
            ((0, float(origin_px[0]), float(origin_px[1])),),
            ((0, c, s),),
            ((0, float(scale_px_per_unit), float(scale_px_per_unit)),),
        )

    def _at(self, keys, frames, default):
        frames = np.asarray(frames)
        a = np.full(frames.shape, default[0], dtype=float)
        b = np.full(frames.shape, default[1], dtype=float)
        for frame, va, vb in keys:  # sorted: later keys overwrite from their frame on
            later = frames >= frame
            a[later], b[later] = va, vb
        return a, b

    def _matrices(self, frames):
        x0, y0 = self._at(self.origin_keys, frames, (0.0, 0.0))
        cos, sin = self._at(self.angle_keys, frames, (1.0, 0.0))
        sx, sy = self._at(self.scale_keys, frames, (1.0, 1.0))
        # ImageCoordSystem.updateTransforms: at.setTransform(sx*cos, -sy*sin, -sx*sin, -sy*cos, tx, ty),
        # argument order (m00, m10, m01, m11, m02, m12)
        return sx * cos, -sy * sin, -sx * sin, -sy * cos, x0, y0

    def to_world(self, frames, x_px, y_px):
        """World coordinates (Tracker's units) of image points, as ``TPoint.getWorldPosition``."""
        m00, m10, m01, m11, m02, m12 = self._matrices(frames)
        x_px, y_px = np.asarray(x_px, dtype=float), np.asarray(y_px, dtype=float)
        # java.awt.geom.AffineTransform.createInverse: scale/translate-only transforms take the
        # short branch, sheared ones the general formula (the same numbers up to rounding)
        with np.errstate(divide="ignore", invalid="ignore"):
            det = m00 * m11 - m01 * m10
            general = (
                m11 / det * x_px + -m01 / det * y_px + (m01 * m12 - m11 * m02) / det,
                -m10 / det * x_px + m00 / det * y_px + (m10 * m02 - m00 * m12) / det,
            )
            short = (x_px * (1.0 / m00) + (-m02 / m00), y_px * (1.0 / m11) + (-m12 / m11))
        unsheared = (m01 == 0) & (m10 == 0)
        return np.where(unsheared, short[0], general[0]), np.where(unsheared, short[1], general[1])

    def to_image(self, frames, x_world, y_world):
        """Image pixel positions of world points (``ImageCoordSystem.worldToImageX/Y``)."""
        m00, m10, m01, m11, m02, m12 = self._matrices(frames)
        x_world, y_world = np.asarray(x_world, dtype=float), np.asarray(y_world, dtype=float)
        return x_world * m00 + y_world * m01 + m02, x_world * m10 + y_world * m11 + m12


def _cos_sin(angle_deg: float) -> tuple[float, float]:
    # ImageCoordSystem.Loader: setAngle(n, an*Math.PI/180) -> setCosineSine normalises by the norm
    theta = angle_deg * math.pi / 180
    c, s = math.cos(theta), math.sin(theta)
    d = math.sqrt(c * c + s * s)
    return (1.0, 0.0) if d == 0 else (c / d, s / d)


@dataclass(frozen=True)
class Clip:
    """The video clip's steps and timing (``VideoClip``, ``ClipControl``)."""

    startframe: int
    stepsize: int
    stepcount: int
    starttime_ms: float
    delta_t_ms: float

    @property
    def frame_rate_hz(self) -> float:
        """Frames per second, 1000 / delta_t."""
        return 1000.0 / self.delta_t_ms

    def step_of(self, frames):
        """Step number of each frame, or -1 for frames that are not steps (``VideoClip.includesFrame``)."""
        frames = np.asarray(frames, dtype=int)
        offset = frames - self.startframe
        step = np.where(offset % self.stepsize == 0, offset // self.stepsize, -1)
        return np.where((offset >= 0) & (step < self.stepcount), step, -1)

    def time_s(self, steps):
        """``VideoPlayer.getStepTime(step)/1000``: (step*delta_t*stepsize + starttime)/1000 s."""
        steps = np.asarray(steps, dtype=float)
        return (steps * self.delta_t_ms * self.stepsize + self.starttime_ms) / 1000.0


@dataclass(frozen=True)
class TrackerProject:
    """A Tracker project as Tracker shows it: its point-mass tracks in world units converted to SI.

    Attributes
    ----------
    source : str
        The file (``archive.trz!/inner.trk`` for a zip).
    tracks : tuple of Track
        The ``PointMass`` tracks in file order.
    length_unit : str
        Tracker's world length unit (``length_unit`` in the file, or the one given).
    clip : Clip
        Steps and timing.
    coords : CoordSystem
        The image coordinate system (Tracker's world units, before the unit conversion).
    other_tracks : tuple of (name, class)
        Tracks that are not point masses (axes, tapes, models): not read.
    video_path : str or None
        The video the project refers to.
    extra : dict
        ``image_size_px``: the panel's ``width`` and ``height`` (the image's size), where given.
    """

    source: str
    tracks: tuple
    length_unit: str
    clip: Clip
    coords: CoordSystem
    other_tracks: tuple = ()
    video_path: str | None = None
    description: str = ""
    extra: dict = field(default_factory=dict)

    def track(self, name: str | None = None) -> Track:
        """The track called ``name`` (or the only one when ``name`` is None).

        Raises
        ------
        ValueError
            Naming the file and the tracks it has (an :class:`~ringwing.errors.InputError` about
            ``track`` when none is named and there are several).
        """
        names = [t.name for t in self.tracks]
        if name is None:
            if len(self.tracks) == 1:
                return self.tracks[0]
            remedy = _remedy("track", names)
            raise InputError(
                "track", f"it has {len(names)} point-mass tracks {names}; name one with {remedy}",
                allowed=", ".join(names), where=f"{self.source}: ", named=False,
            )  # fmt: skip
        for t in self.tracks:
            if t.name == name:
                return t
        raise ValueError(f"{self.source}: no point-mass track {name!r}; it has {names}")


def read_trk(path, *, length_unit: str | None = None, drop_invalid: bool = False, data: bytes | None = None,
             source: str | None = None, uncalibrated: str = "error") -> TrackerProject:
    """Read a Tracker ``.trk`` project.

    Parameters
    ----------
    path : str or Path
        The ``.trk`` file.
    length_unit : str, optional
        Tracker's world unit (``m``, ``cm``, ``mm``) if the file does not name it (older
        Tracker versions); it must agree with the file's ``length_unit`` otherwise.
    drop_invalid : bool
        Drop marks with unreadable positions instead of raising (counted per track).
    data, source : optional
        The file's bytes and the name used in messages (for ``.trk`` inside a ``.trz``).
    uncalibrated : {"error", "pixels"}
        A project that was never calibrated (no coordinate system, or Tracker's default scale of
        1 pixel per unit on both axes) holds pixels, not lengths: ``"error"`` refuses it,
        ``"pixels"`` reads it (its "world" positions are the image's pixels, y up; for readers that
        want pixels, such as :func:`~ringwing.experiment.camera.tracks.read_pixel_track`).

    Returns
    -------
    TrackerProject

    Raises
    ------
    ValueError
        For malformed XML, a root that is not a TrackerPanel, a missing or invalid clip or
        coordinate element, an unsupported feature, a bad or repeated mark (naming file, element,
        line), an uncalibrated project (unless ``uncalibrated="pixels"``) or a file larger than
        :data:`MAX_TRK_BYTES`.
    """
    source = source or str(path)
    if uncalibrated not in UNCALIBRATED:
        raise ValueError(f"uncalibrated: {uncalibrated!r} is not allowed; one of {UNCALIBRATED}")
    raw = _io.read_limited(path, MAX_TRK_BYTES, "a Tracker project (.trk)") if data is None else data
    root = _ospxml.decode_object(_ospxml.parse(raw, source), source)
    if root.cls != TRACKER_PANEL:
        raise ValueError(
            f"{source}: line {root.line}: the root object is {root.cls!r}; a Tracker project is a "
            f"{TRACKER_PANEL} (a tabset of several projects is not read: open its .trk files)"
        )
    if root.get("referenceframe"):
        raise ValueError(
            f"{source}: {root.where('referenceframe')}: the project shows coordinates in the reference "
            f"frame of track {root.get('referenceframe')!r}, which is not supported; set the reference "
            "frame to the default in Tracker and save again"
        )
    unit = resolve_length_unit(root.get("length_unit"), length_unit, source)
    factor = length_factor(unit)
    clip = _clip(root, source)
    coords = _coords(root, source)
    if uncalibrated == "error" and _is_uncalibrated(coords):
        raise ValueError(
            f"{source}: {root.where('coords')}: the project has no calibration (Tracker's default "
            "coordinate system, 1 pixel per unit), so its positions are pixels, not lengths; set the "
            "scale in Tracker (a calibration stick or tape of known length) and save again"
        )
    tracks, others = [], []
    for i, item in enumerate(root.get("tracks") or []):
        if item is None:
            continue
        if item.cls != POINT_MASS:
            others.append((item.get("name"), item.cls))
            continue
        tracks.append(_point_mass(item, i, clip, coords, factor, unit, source, drop_invalid))
    video = (root.get("videoclip").get("video") if root.get("videoclip") else None)
    extra = {}
    width, height = root.get("width"), root.get("height")
    if all(isinstance(v, (int, float)) and 0 < v < 1e6 for v in (width, height)):  # a finite size in px
        extra["image_size_px"] = (int(width), int(height))  # TrackerPanel: the image's size, pixels
    return TrackerProject(
        source=source,
        tracks=tuple(tracks),
        length_unit=unit,
        clip=clip,
        coords=coords,
        other_tracks=tuple(others),
        video_path=video.get("path") if video is not None else None,
        description=root.get("description") or "",
        extra=extra,
    )


def read_trz(path, *, trk: str | None = None, length_unit: str | None = None,
             drop_invalid: bool = False, uncalibrated: str = "error") -> TrackerProject:
    """Read the Tracker project inside a ``.trz`` zip (the project and its video).

    Parameters
    ----------
    path : str or Path
        The ``.trz`` (or ``.zip``) file.
    trk : str, optional
        The ``.trk`` entry to read when the zip holds several.
    length_unit, drop_invalid, uncalibrated
        As for :func:`read_trk`.

    Raises
    ------
    ValueError
        If the file is not a zip, holds no ``.trk``, or several and ``trk`` names none of them; if
        the ``.trk`` inflates past :data:`MAX_TRK_BYTES` or :data:`MAX_TRZ_RATIO` times its stored
        size, or is damaged (a bad CRC); and as :func:`read_trk`.
    """
    path = Path(path)
    if not path.is_file():
        raise ValueError(f"{path}: no such file (a .trz is a zip holding the .trk and its video)")
    try:
        archive = zipfile.ZipFile(path)
    except PermissionError as exc:
        raise ValueError(f"{path}: cannot be read ({exc.strerror})") from None
    except (zipfile.BadZipFile, EOFError, OSError, ValueError, NotImplementedError) as exc:
        # a damaged directory sends zipfile seeking before the file's start (OSError: EINVAL)
        raise ValueError(f"{path}: not a zip file (a .trz is a zip holding the .trk and its video): "
                         f"{type(exc).__name__}") from None
    with archive:
        names = [n for n in archive.namelist() if n.endswith(".trk")]
        if not names:
            listed = ", ".join(archive.namelist()[:10]) or "nothing"
            raise ValueError(f"{path}: the zip holds no .trk project (it holds {listed})")
        if trk is None:
            if len(names) > 1:
                remedy = _remedy("trk", names)
                raise InputError(
                    "trk", f"the zip holds several projects {names}; choose one with {remedy}",
                    allowed=", ".join(names), where=f"{path}: ", named=False,
                )  # fmt: skip
            trk = names[0]
        elif trk not in names:
            remedy = _remedy("trk", names)
            raise InputError("trk", f"{trk!r} is not in the zip; its projects are {names}; choose one with "
                             f"{remedy}", value=trk, allowed=", ".join(names), where=f"{path}: ")
        data = _read_member(archive, trk, path)
    return read_trk(path, length_unit=length_unit, drop_invalid=drop_invalid, data=data,
                    source=f"{path}!/{trk}", uncalibrated=uncalibrated)


def _remedy(field: str, names) -> str:
    """The remedy token choosing one of ``names`` for ``field`` (names with ``|{}`` are not offered)."""
    if any(set(name) & set("|{}") for name in names):
        return "{remedy:" + field + "}"
    return "{remedy:" + field + "=" + "|".join(names) + "}"


def _is_uncalibrated(coords: CoordSystem) -> bool:
    """Tracker's default coordinate system: every scale key 1 pixel per unit on both axes."""
    return all(xs == 1.0 and ys == 1.0 for _, xs, ys in coords.scale_keys)


def _read_member(archive: zipfile.ZipFile, name: str, path) -> bytes:
    """A zip member's bytes, its inflated size and ratio capped before and while it is read.

    The sizes in the zip's directory can lie, so the member is read as a stream of at most
    :data:`MAX_TRK_BYTES` + 1 bytes; a bad CRC or a damaged stream is a ``ValueError`` naming it.
    """
    info = archive.getinfo(name)
    where = f"{path}!/{name}"
    limit, ratio_limit = MAX_TRK_BYTES, MAX_TRZ_RATIO * max(info.compress_size, 1)
    if info.file_size > limit:
        raise ValueError(f"{where}: inflates to {info.file_size:,} bytes, more than the {limit:,} bytes "
                         "of a Tracker project (.trk) (docs/validity.md)")
    if info.file_size > ratio_limit:
        raise ValueError(f"{where}: inflates {info.file_size / max(info.compress_size, 1):.0f} times, more "
                         f"than the {MAX_TRZ_RATIO} times of Tracker's XML (a zip bomb?) (docs/validity.md)")
    try:
        with archive.open(info) as stream:
            pieces, total = [], 0
            while piece := stream.read(1 << 20):
                total += len(piece)
                if total > limit or total > ratio_limit:
                    raise ValueError(
                        f"{where}: inflates past {min(limit, ratio_limit):,} bytes, more than its directory "
                        f"says ({info.file_size:,}) and than a Tracker project may have (docs/validity.md)"
                    )
                pieces.append(piece)
    except (zipfile.BadZipFile, zlib.error, EOFError, OSError, NotImplementedError, RuntimeError) as exc:
        raise ValueError(f"{where}: the zip member is damaged ({exc})") from None
    return b"".join(pieces)


def _clip(root, source) -> Clip:
    clip = root.get("videoclip")
    if clip is None:
        raise ValueError(f"{source}: {root.where('videoclip')}: the project has no video clip element")
    shift = clip.get("frameshift") or 0
    if shift:
        raise ValueError(
            f"{source}: {clip.where('frameshift')}: frameshift {shift} is not supported (Tracker shifts the "
            "frame data by it when loading); set it to 0 in Tracker and save again"
        )
    control = root.get("clipcontrol")
    delta_t = control.get("delta_t") if control is not None else None
    if delta_t is None and clip.get("video") is not None:
        delta_t = clip.get("video").get("delta_t")
    if delta_t is None or not (isinstance(delta_t, float) and math.isfinite(delta_t) and delta_t > 0):
        raise ValueError(
            f"{source}: {root.where('clipcontrol/delta_t')}: the frame duration delta_t (ms) is "
            f"{delta_t!r}; it must be a number > 0"
        )
    values = {}
    for name, default in (("startframe", 0), ("stepsize", 1), ("stepcount", None)):
        value = clip.get(name, default)
        if value is None or not isinstance(value, int) or (name != "startframe" and value < 1) or value < 0:
            raise ValueError(f"{source}: {clip.where(name)}: {value!r} is not allowed; it must be an integer"
                             f" >= {0 if name == 'startframe' else 1}")
        values[name] = value
    start = clip.get("starttime", 0.0)
    start = 0.0 if start is None or math.isnan(start) else start  # VideoClip.Loader skips NaN
    return Clip(values["startframe"], values["stepsize"], values["stepcount"], float(start), float(delta_t))


def _coords(root, source) -> CoordSystem:
    coords = root.get("coords")
    if coords is None:
        # a new TrackerPanel's coordinate system: origin (0, 0), angle 0, scale 1
        return CoordSystem(((0, 0.0, 0.0),), ((0, 1.0, 0.0),), ((0, 1.0, 1.0),))
    if coords.cls != COORD_SYSTEM:
        raise ValueError(
            f"{source}: {root.where('coords')}: coordinate system class {coords.cls!r} is not read"
        )
    frames = coords.get("framedata") or []
    origin, angle, scale = [], [], []
    for n, entry in enumerate(frames):
        if entry is None:
            continue
        where = f"{source}: {coords.where(f'framedata/[{n}]')}"
        values = []
        for name in ("xorigin", "yorigin", "angle", "xscale", "yscale"):
            value = entry.get(name)
            if not isinstance(value, float) or not math.isfinite(value):
                raise ValueError(f"{where}: {name} is {value!r}; it must be a finite number")
            values.append(value)
        xo, yo, an, xs, ys = values
        if xs == 0 or ys == 0:
            raise ValueError(f"{where}: a scale of 0 pixels per unit cannot be inverted")
        origin.append((n, xo, yo))
        angle.append((n, *_cos_sin(an)))
        scale.append((n, xs, ys))
    # ImageCoordSystem.Loader: a fixed quantity is set for all frames by every entry, so the last wins
    if coords.get("fixedorigin") and origin:
        origin = [(0, *origin[-1][1:])]
    if coords.get("fixedangle") and angle:
        angle = [(0, *angle[-1][1:])]
    if coords.get("fixedscale") and scale:
        scale = [(0, *scale[-1][1:])]
    return CoordSystem(tuple(origin), tuple(angle), tuple(scale))


def _point_mass(item, index, clip, coords, factor, unit, source, drop_invalid) -> Track:
    name = item.get("name") or f"track {index}"
    marks = item.get("framedata") or []
    frames, xs, ys, locations, problems, outside = [], [], [], [], {}, []
    for n, entry in enumerate(marks):
        if entry is None:
            continue
        if clip.step_of([n])[0] < 0:
            outside.append(n)  # Tracker does not show marks outside the clip's steps
            continue
        row = len(frames)
        frames.append(n)
        locations.append(item.where(f"framedata/[{n}]"))
        point = []
        for axis in ("x", "y"):
            value = entry.get(axis) if entry.cls == POINT_MASS_DATA else None
            if not isinstance(value, float):
                problems[(row, f"{axis}_m")] = f"image {axis} {value!r}"
                value = math.nan
            point.append(value)
        xs.append(point[0])
        ys.append(point[1])
    frames_arr = np.asarray(frames, dtype=int)
    wx, wy = coords.to_world(frames_arr, xs, ys)
    t = clip.time_s(clip.step_of(frames_arr))
    return build_track(
        name,
        {"frame": frames_arr.astype(float), "t_s": t, "x_m": wx * factor, "y_m": wy * factor},
        source=source,
        locations=locations,
        problems=problems,
        drop_invalid=drop_invalid,
        provenance={
            "format": "tracker-trk",
            "length_unit": unit,
            "frames_outside_clip": outside,
            "delta_t_ms": clip.delta_t_ms,
            "startframe": clip.startframe,
            "stepsize": clip.stepsize,
            "starttime_ms": clip.starttime_ms,
        },
    )


# ------------------------------------------------------------------ writing


def write_trk(
    path,
    tracks: dict,
    *,
    coords: CoordSystem,
    delta_t_ms: float,
    stepcount: int,
    startframe: int = 0,
    stepsize: int = 1,
    starttime_ms: float = 0.0,
    length_unit: str = "m",
    width: float = 1920.0,
    height: float = 1080.0,
    description: str = "",
) -> Path:
    """Write a Tracker project (no video) with point-mass tracks of image positions.

    Parameters
    ----------
    path : str or Path
        The ``.trk`` to write.
    tracks : dict
        ``{name: (frames, x_px, y_px)}``: frame numbers and image positions in pixels (y down).
    coords : CoordSystem
        The calibration; only a fixed one (one origin, angle and scale) is written.
    delta_t_ms, stepcount, startframe, stepsize, starttime_ms
        The clip: frame duration (ms), steps and the time of the first step (ms).
    length_unit : str
        Tracker's world unit.
    width, height : float
        Image size in pixels.
    description : str
        Free text stored as the project's description (provenance).

    Returns
    -------
    Path
        The file written.
    """
    length_factor(length_unit, "length_unit")
    if len(coords.origin_keys) != 1 or len(coords.angle_keys) != 1 or len(coords.scale_keys) != 1:
        raise ValueError("coords: only a fixed coordinate system (one key each) can be written")
    (_, xo, yo), (_, cos, sin) = coords.origin_keys[0], coords.angle_keys[0]
    (_, xs, ys) = coords.scale_keys[0]
    w = _ospxml.Writer(TRACKER_PANEL)
    w.value("width", "double", width)
    w.value("height", "double", height)
    if description:
        w.value("description", "string", description)
    w.open_object("videoclip", VIDEO_CLIP)
    for name, value in (("startframe", startframe), ("stepsize", stepsize), ("stepcount", stepcount)):
        w.value(name, "int", value)
    w.value("starttime", "double", starttime_ms)
    w.value("frameshift", "int", 0)
    w.value("readout", "string", "frame")
    w.value("playallsteps", "boolean", True)
    w.close_object()
    w.open_object("clipcontrol", CLIP_CONTROL)
    w.value("rate", "double", 1.0)
    w.value("delta_t", "double", delta_t_ms)
    w.value("frame", "int", startframe)
    w.close_object()
    w.open_object("coords", COORD_SYSTEM)
    for name in ("fixedorigin", "fixedangle", "fixedscale"):
        w.value(name, "boolean", True)
    w.value("locked", "boolean", False)
    w.open_container("framedata", "array", f"[L{COORD_DATA};")
    w.open_object("[0]", COORD_DATA)
    w.value("xorigin", "double", xo)
    w.value("yorigin", "double", yo)
    w.value("angle", "double", math.atan2(sin, cos) * 180 / math.pi)  # FrameData: degrees
    w.value("xscale", "double", xs)
    w.value("yscale", "double", ys)
    w.close_object()
    w.close_container()
    w.close_object()
    w.value("length_unit", "string", length_unit)
    w.value("mass_unit", "string", "kg")
    w.value("units_visible", "boolean", True)
    w.open_container("tracks", "collection", "java.util.ArrayList")
    for name, (frames, x_px, y_px) in tracks.items():
        w.open_object("item", POINT_MASS)
        w.value("mass", "double", 1.0)
        w.value("name", "string", name)
        w.open_object("color", "java.awt.Color")
        for channel, value in (("red", 255), ("green", 0), ("blue", 0), ("alpha", 255)):
            w.value(channel, "int", value)
        w.close_object()
        w.value("footprint", "string", "Footprint.Diamond")
        w.value("visible", "boolean", True)
        w.value("trail", "boolean", True)
        w.open_container("framedata", "array", f"[L{POINT_MASS_DATA};")
        for frame, x, y in sorted(zip((int(f) for f in frames), x_px, y_px, strict=True)):
            w.open_object(f"[{frame}]", POINT_MASS_DATA)
            w.value("x", "double", x)
            w.value("y", "double", y)
            w.close_object()
        w.close_container()
        w.empty_array("keyFrames", "[I")
        w.close_object()
    w.close_container()
    path = Path(path)
    path.write_text(w.text(), encoding="utf-8")
    return path
