"""Cameras, calibrations and observations: one camera's track placed in the launch frame.

The launch frame is the model's (fig:coordinate-system): x downrange, y sideways, z up.  A
camera films a *plane of measurement* (section 'Camera Setup and Corrections': the plane
perpendicular to the camera's view in which the calibration points are): ``"xz"`` (the plane
y = const, as the GoPro8 and the close-up phones) or ``"yz"`` (x = const, as the S7).  The
camera stands ``distance_m`` in front of that plane and looks along ``facing`` times the
plane's normal axis (y for xz, x for yz).
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, field, replace
from importlib import resources

from .track import Track

#: In-plane (horizontal, vertical) axes and the normal axis of each plane of measurement.
PLANES = {"xz": (("x", "z"), "y"), "yz": (("y", "z"), "x")}
AXIS_INDEX = {"x": 0, "y": 1, "z": 2}


@dataclass(frozen=True)
class ErrorRates:
    """One camera's error rates for one coordinate (tab:ErrorRatesR): R_dist, R_scale, R_rot.

    All are dimensionless fractions (0.01 is 1 %).
    """

    distortion: float
    scale: float
    rotation: float

    def __post_init__(self):
        for name in ("distortion", "scale", "rotation"):
            value = getattr(self, name)
            if not _is_finite(value) or value < 0:
                raise ValueError(
                    f"ErrorRates.{name}: {value!r} is not allowed; it must be a finite number >= 0"
                )


@dataclass(frozen=True)
class Camera:
    """A camera filming a plane of measurement.

    Parameters
    ----------
    name : str
        Label (``"GoPro8"``).
    plane : {"xz", "yz"}
        The plane of measurement it films.
    frame_rate_hz : float
        Frames per second of the footage (> 0).
    position_m : tuple of 3 floats, optional
        Camera position (x, y, z) in the launch frame, m.  Needed by the corrections.
    distance_m : float, optional
        Distance from the camera to its plane of measurement (> 0), m.
    facing : {+1, -1}
        The camera looks along +normal (+y for xz, +x for yz) or -normal.
    rates : dict, optional
        ``{axis: ErrorRates}`` for the in-plane axes the error model needs.
    model, provenance : str
        Free text.
    """

    name: str
    plane: str
    frame_rate_hz: float
    position_m: tuple | None = None
    distance_m: float | None = None
    facing: int = 1
    rates: dict = field(default_factory=dict)
    model: str = ""
    provenance: str = ""

    def __post_init__(self):
        if self.plane not in PLANES:
            raise ValueError(
                f"Camera {self.name!r}: plane {self.plane!r} is not allowed; choose 'xz' or 'yz'"
            )
        _positive(f"Camera {self.name!r}: frame_rate_hz", self.frame_rate_hz)
        if self.distance_m is not None:
            _positive(f"Camera {self.name!r}: distance_m", self.distance_m)
        if self.facing not in (1, -1) or isinstance(self.facing, bool):
            raise ValueError(f"Camera {self.name!r}: facing {self.facing!r} is not allowed; choose +1 or -1")
        if self.position_m is not None:
            if len(self.position_m) != 3 or not all(_is_finite(v) for v in self.position_m):
                raise ValueError(
                    f"Camera {self.name!r}: position_m {self.position_m!r} must be three finite numbers "
                    "(x, y, z)"
                )
            object.__setattr__(self, "position_m", tuple(float(v) for v in self.position_m))
        for axis, rate in self.rates.items():
            if axis not in ("x", "y", "z") or not isinstance(rate, ErrorRates):
                raise ValueError(
                    f"Camera {self.name!r}: rates must map 'x'/'y'/'z' to ErrorRates, got {axis!r}"
                )

    @property
    def axes(self) -> tuple[str, str]:
        """The (horizontal, vertical) launch-frame axes of the plane: ("x", "z") or ("y", "z")."""
        return PLANES[self.plane][0]

    @property
    def normal_axis(self) -> str:
        """The axis perpendicular to the plane: "y" for xz, "x" for yz."""
        return PLANES[self.plane][1]

    def _need_geometry(self, what: str):
        if self.position_m is None or self.distance_m is None:
            raise ValueError(
                f"Camera {self.name!r}: {what} needs position_m and distance_m (the paper gives no position "
                "for its cameras; set them with Camera.preset(..., position_m=, distance_m=))"
            )

    @property
    def plane_position_m(self) -> float:
        """Coordinate of the plane of measurement along the normal axis."""
        self._need_geometry("the plane's position")
        return self.position_m[AXIS_INDEX[self.normal_axis]] + self.facing * self.distance_m

    def foot_m(self, axis: str) -> float:
        """The camera's own coordinate along an in-plane axis (x_camera of eq:x_correction)."""
        self._need_geometry("x_camera")
        return self.position_m[AXIS_INDEX[axis]]

    def depth_offset_m(self, normal_coordinate):
        """Signed Delta d of eq:x_correction: how far a point lies beyond the plane, seen from the camera.

        Negative between camera and plane (as in fig:intercept_theorem_far), positive behind it.
        """
        return self.facing * (normal_coordinate - self.plane_position_m)

    def rate(self, axis: str) -> ErrorRates:
        """The error rates of one axis; a clear error if the camera has none for it."""
        if axis not in self.rates:
            raise ValueError(
                f"Camera {self.name!r} has no error rates for the {axis} coordinate (tab:ErrorRatesR gives "
                f"rates for {sorted(self.rates) or 'no coordinate'}); "
                f"give rates={{{axis!r}: ErrorRates(...)}}"
            )
        return self.rates[axis]

    @classmethod
    def preset(cls, name: str, **overrides) -> Camera:
        """A camera of the paper (GoPro8, GoPro4, S7, S9, S10) from the shipped ``data/cameras.json``.

        ``overrides`` (``position_m``, ``distance_m``, ``facing``, ``rates``, ...) replace the preset's
        values: the paper does not give its cameras' positions.
        """
        presets = camera_presets()
        if name not in presets:
            raise ValueError(f"camera preset {name!r} is not known; choose one of {', '.join(presets)}")
        return replace(presets[name], **overrides)


def camera_presets() -> dict[str, Camera]:
    """The paper's cameras with their tab:ErrorRatesR rates (model axes; see data/cameras.json)."""
    table = json.loads(resources.files("ringwing").joinpath("data/cameras.json").read_text(encoding="utf-8"))
    mapping = table["table_axis_to_model_axis"]
    presets = {}
    for name, entry in table["cameras"].items():
        rates = {}
        for column, axis in mapping.items():
            table_rates = entry["rates"] or {}
            keys = [key for key in ("R_dist", "R_scale", "R_rot") if key in table_rates]
            values = [table_rates[key][column] for key in keys]
            if len(values) == 3 and all(v is not None for v in values):
                rates[axis] = ErrorRates(*values)
        presets[name] = Camera(
            name=name,
            plane=entry["plane"],
            frame_rate_hz=entry["frame_rate_hz"],
            position_m=entry["position_m"],
            distance_m=entry["distance_to_plane_m"],
            rates=rates,
            model=entry["model"],
            provenance=f"{table['source']}; {entry['role']}",
        )
    return presets


@dataclass(frozen=True)
class Calibration:
    """How a track's world coordinates (Tracker's) sit in the plane of measurement.

    plane horizontal = ``origin_m[0] + horizontal_sign * x``, plane vertical = ``origin_m[1] + y``,
    with x, y the track's coordinates (Tracker: x right, y up, both in m after unit conversion).

    Attributes
    ----------
    origin_m : (float, float)
        Launch-frame coordinates (horizontal, vertical axis of the plane) of the track's origin.
    horizontal_sign : {+1, -1}
        -1 when the image's x axis points along the negative plane axis (a camera looking along
        -y sees +x to its left).
    scale_px_per_m : float, optional
        The calibration's scale, for the record (Tracker's ``xscale``).
    reference : str
        What it was calibrated with (a stick, calibration points).
    """

    origin_m: tuple = (0.0, 0.0)
    horizontal_sign: int = 1
    scale_px_per_m: float | None = None
    reference: str = ""

    def __post_init__(self):
        if len(self.origin_m) != 2 or not all(_is_finite(v) for v in self.origin_m):
            raise ValueError(f"Calibration: origin_m {self.origin_m!r} must be two finite numbers")
        if self.horizontal_sign not in (1, -1) or isinstance(self.horizontal_sign, bool):
            raise ValueError(f"Calibration: horizontal_sign {self.horizontal_sign!r} must be +1 or -1")
        if self.scale_px_per_m is not None:
            _positive("Calibration: scale_px_per_m", self.scale_px_per_m)


@dataclass(frozen=True)
class Observation:
    """One camera's track, its camera, its calibration and its clock.

    Attributes
    ----------
    track : Track
        As read (Tracker's world coordinates in m, the file's times in s).
    camera : Camera
    calibration : Calibration
    time_offset_s : float
        The launch's time on the track's clock: time since launch = ``t_s - time_offset_s``.
    """

    track: Track
    camera: Camera
    calibration: Calibration = field(default_factory=Calibration)
    time_offset_s: float = 0.0

    def __post_init__(self):
        if not isinstance(self.track, Track):
            raise ValueError(f"Observation: track must be a Track, got {type(self.track).__name__}")
        if not isinstance(self.camera, Camera):
            raise ValueError(f"Observation: camera must be a Camera, got {type(self.camera).__name__}")
        if not _is_finite(self.time_offset_s):
            raise ValueError(f"Observation: time_offset_s {self.time_offset_s!r} must be a finite number")

    def plane_data(self):
        """The track in the launch frame: ``frame``, ``t_s`` (since launch) and the plane's two axes.

        Columns ``x_m``, ``z_m`` for an xz camera, ``y_m``, ``z_m`` for a yz camera (the raw
        projection onto the plane: no correction applied).
        """
        import pandas as pd

        h, v = self.camera.axes
        data = self.track.data
        origin, sign = self.calibration.origin_m, self.calibration.horizontal_sign
        return pd.DataFrame(
            {
                "frame": data["frame"].to_numpy(),
                "t_s": data["t_s"].to_numpy() - self.time_offset_s,
                f"{h}_m": origin[0] + sign * data["x_m"].to_numpy(),
                f"{v}_m": origin[1] + data["y_m"].to_numpy(),
            }
        )


def _is_finite(value) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value)


def _positive(name: str, value) -> float:
    if not _is_finite(value) or not value > 0:
        raise ValueError(f"{name}: {value!r} is not allowed; it must be a finite number > 0")
    return float(value)
