"""World coordinates for a tracked video: Tracker's coordinate system, in metres.

Every calibration here is a :class:`~ringwing.experiment.tracker.CoordSystem` (Tracker's
``ImageCoordSystem``: origin in pixels, angle of the world x axis counter-clockwise from the
image x axis, scale in pixels per world unit) whose world unit is the metre, so the experiment
readers' transform (``CoordSystem.to_world``) gives metres with x to the right and y up:

* :func:`from_trk`: the coordinate system of a Tracker project (its key frames included),
  converted from the project's length unit to metres;
* :func:`fixed`: an origin, an angle and a scale given;
* :func:`from_points`: two marked calibration points and the distance between them (Tracker's
  calibration points): the first is the origin unless another is given, and the world x axis
  runs from the first towards the second (``align=True``) or stays along the image's
  (``align=False``, the points only give the scale, as Tracker's tape measure does).
"""

from __future__ import annotations

import math

from ..tracker import CoordSystem, read_trk
from ..units import length_factor


def _point(value, name: str) -> tuple[float, float]:
    try:
        x, y = (float(v) for v in value)
    except (TypeError, ValueError):
        raise ValueError(f"{name}: {value!r} must be two numbers x, y (pixels)") from None
    if not (math.isfinite(x) and math.isfinite(y)):
        raise ValueError(f"{name}: {value!r} must be two finite numbers x, y (pixels)")
    return x, y


def _positive(value, name: str) -> float:
    number = isinstance(value, (int, float)) and not isinstance(value, bool)
    if not (number and math.isfinite(value) and value > 0):
        raise ValueError(f"{name}: {value!r} must be a finite number > 0")
    return float(value)


def fixed(origin_px, scale_px_per_m: float, angle_deg: float = 0.0) -> CoordSystem:
    """A calibration from an origin (pixels), a scale (pixels per metre) and an angle (degrees).

    Raises
    ------
    ValueError
        A non-finite origin or angle, or a scale that is not > 0.
    """
    origin = _point(origin_px, "origin")
    scale = _positive(scale_px_per_m, "scale")
    if isinstance(angle_deg, bool) or not isinstance(angle_deg, (int, float)) or not math.isfinite(angle_deg):
        raise ValueError(f"angle: {angle_deg!r} must be a finite number (degrees)")
    return CoordSystem.fixed(origin, float(angle_deg), scale)


def from_points(first_px, second_px, distance_m: float, *, origin_px=None, align: bool = True) -> CoordSystem:
    """A calibration from two marked points ``distance_m`` apart (see the module docstring).

    Raises
    ------
    ValueError
        Points that are not two numbers each, that coincide, or a distance that is not > 0.
    """
    p, q = _point(first_px, "first point"), _point(second_px, "second point")
    distance = _positive(distance_m, "distance")
    pixels = math.hypot(q[0] - p[0], q[1] - p[1])
    if pixels == 0:
        raise ValueError(f"calibration points: {p} and {q} coincide; mark two different points")
    # the image's y axis points down, the world's up: the angle counts counter-clockwise on screen
    angle = math.degrees(math.atan2(-(q[1] - p[1]), q[0] - p[0])) if align else 0.0
    origin = p if origin_px is None else _point(origin_px, "origin")
    return CoordSystem.fixed(origin, angle, pixels / distance)


def in_metres(coords: CoordSystem, length_unit: str) -> CoordSystem:
    """``coords`` (world unit ``length_unit``) with the metre as world unit: scales divided by the unit."""
    factor = length_factor(length_unit, "length_unit")
    return CoordSystem(coords.origin_keys, coords.angle_keys,
                       tuple((frame, sx / factor, sy / factor) for frame, sx, sy in coords.scale_keys))


def from_trk(path, *, length_unit: str | None = None, trk: str | None = None) -> CoordSystem:
    """The coordinate system of a Tracker ``.trk`` (or ``.trz``) project, in metres.

    ``length_unit`` is the project's unit where the file does not record it, ``trk`` the project
    of a ``.trz`` holding several (as for :func:`~ringwing.experiment.read_trz`).

    Raises
    ------
    ValueError
        As :func:`~ringwing.experiment.read_trk` does (a file without ``length_unit`` cannot say
        what its scale means); an :class:`~ringwing.errors.InputError` about ``trk`` for a ``.trk``.
    """
    from pathlib import Path

    from ...errors import InputError
    from ..tracker import read_trz

    path = Path(path)
    if path.suffix.lower() in (".trz", ".zip"):
        project = read_trz(path, trk=trk, length_unit=length_unit)
    elif trk is not None:
        raise InputError("trk", "does not apply to a Tracker project (.trk); it is for a Tracker zip (.trz)",
                         value=trk, where=f"{path}: ")
    else:
        project = read_trk(path, length_unit=length_unit)
    return in_metres(project.coords, project.length_unit)


def is_fixed(coords: CoordSystem) -> bool:
    """Whether ``coords`` has one origin, angle and scale for every frame (no key frames)."""
    return len(coords.origin_keys) == len(coords.angle_keys) == len(coords.scale_keys) == 1 and all(
        keys[0][0] == 0 for keys in (coords.origin_keys, coords.angle_keys, coords.scale_keys))
