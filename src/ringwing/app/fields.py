"""The explorer's number fields: label, unit, default and domain, one list for the page and the checks.

A field holds text as typed (``"15.94"``, ``""``, ``"abc"``): the page uses
text inputs, not the browser's number inputs, so that an empty field and text
in a number field get their own message instead of arriving alike as nothing.
Ring fields are in millimetres and grams, as a ring is measured; everything
else is in the units of the command line (m/s, degrees, Hz, m, s).
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass

from ..bodies import XZYLO_PAINTED
from ..parameters import PAPER_UNCERTAINTY, PARAMETERS, RANGES


class FieldError(ValueError):
    """A value the explorer refuses, with the field it belongs to (``None``: the whole form)."""

    def __init__(self, field: str | None, message: str):
        super().__init__(message)
        self.field = field


@dataclass(frozen=True)
class NumberField:
    """One number input.

    Attributes
    ----------
    name : str
        Component id on the page and key of the form.
    label, unit : str
        What the page shows beside the field.
    default : float
        The initial value.
    low, high : float or None
        Allowed values are > ``low`` (>= with ``closed_low``) and < ``high``
        (<= with ``closed_high``); ``None`` is no bound.
    whole : bool
        Only whole numbers.
    shown : str or None
        The default's text when :func:`format_number` would round it (``"1/7"``); read back, it
        is the default exactly.
    """

    name: str
    label: str
    unit: str
    default: float
    low: float | None = None
    high: float | None = None
    closed_low: bool = False
    closed_high: bool = False
    whole: bool = False
    shown: str | None = None

    @property
    def default_text(self) -> str:
        """The default as the field shows it."""
        return self.shown or format_number(self.default)

    def read(self, text) -> float:
        """The number in ``text``.

        Raises
        ------
        FieldError
            For an empty field, text that is not a finite number, a fraction
            in a whole-number field, or a value outside the domain, in words
            that name the value and what is allowed.
        """
        unit = f" {self.unit}" if self.unit else ""
        if text is None or (isinstance(text, str) and not text.strip()):
            raise FieldError(self.name, f"enter a number{f' ({self.unit})' if self.unit else ''}")
        if isinstance(text, bool):
            raise FieldError(self.name, f"{text!r} is not a number")
        try:
            value = _number(text.strip().replace("\u2212", "-")) if isinstance(text, str) else float(text)
        except (TypeError, ValueError):
            raise FieldError(self.name, f"{str(text).strip()!r} is not a number") from None
        if not math.isfinite(value):
            raise FieldError(self.name, f"{str(text).strip()!r} is not allowed; give a finite number{unit}")
        if self.whole and not value.is_integer():
            raise FieldError(self.name, f"{format_number(value)} is not allowed; give a whole number")
        if not self._inside(value):
            raise FieldError(
                self.name,
                f"{format_number(value)}{unit} is not allowed; {self.label} must be {self.domain()}",
            )
        return int(value) if self.whole else value

    def _inside(self, value: float) -> bool:
        if self.low is not None and (value < self.low if self.closed_low else value <= self.low):
            return False
        return not (self.high is not None and (value > self.high if self.closed_high else value >= self.high))

    def domain(self) -> str:
        """The allowed values in words (``"> 0 g"``, ``"from -90 to 90 deg, exclusive"``)."""
        unit = f" {self.unit}" if self.unit else ""
        low = None if self.low is None else (">= " if self.closed_low else "> ") + format_number(self.low)
        high = None if self.high is None else ("<= " if self.closed_high else "< ") + format_number(self.high)
        return " and ".join(b for b in (low, high) if b) + unit if (low or high) else "a number"


#: A fraction as typed, ``1/7``: numerator and denominator.
_FRACTION = re.compile(r"^\s*([^/\s]+)\s*/\s*([^/\s]+)\s*$")


def _number(text: str) -> float:
    """The number in ``text``: a decimal (``"0.03"``, ``"1e-3"``) or a fraction (``"1/7"``).

    A zero denominator gives inf (refused as not finite); anything else raises ValueError.
    """
    try:
        return float(text)
    except ValueError:
        match = _FRACTION.match(text)
        if not match:
            raise
        numerator, denominator = float(match.group(1)), float(match.group(2))
        return numerator / denominator if denominator != 0.0 else math.inf


def format_number(value: float) -> str:
    """A number as a field shows it: at most 6 significant digits, no trailing zeros."""
    return f"{value:.6g}"


MM, GRAM = 1e-3, 1e-3
_P = XZYLO_PAINTED


def _in_mm(name: str) -> dict:
    """The closed range of ``RANGES[name]`` (ringwing.parameters: the one range of the quantity), in mm."""
    r = RANGES[name]
    low, high = round(r.low / MM, 9), round(r.high / MM, 9)  # 0.3 m / 1 mm is 299.99999999999994
    return {"low": low, "high": high, "closed_low": True, "closed_high": True}


#: The ring, in mm and g; defaults: the painted X-Zylo of the paper's launches.
RING_FIELDS = (
    NumberField("diameter", "outer diameter", "mm", _P.outer_diameter / MM, **_in_mm("diameter")),
    NumberField("thickness", "wall thickness", "mm", _P.thickness / MM, low=0.0),
    NumberField("chord_mean", "mean chord", "mm", _P.chord_mean / MM, **_in_mm("chord")),
    NumberField("chord_min", "shortest chord", "mm", _P.chord_min / MM, low=0.0),
    NumberField("chord_max", "longest chord", "mm", _P.chord_max / MM, low=0.0),
    NumberField("mass", "mass", "g", _P.mass / GRAM, low=0.0),
    NumberField(
        "com", "centre of mass behind the leading edge", "mm", _P.com_from_leading_edge / MM, low=0.0
    ),
    NumberField(
        "waves",
        "trailing-edge waves",
        "",
        _P.trailing_edge_waves,
        low=0.0,
        closed_low=True,
        whole=True,
        high=RANGES["te_waves"].high,
        closed_high=True,
    ),
)
#: Ring field -> (Ring attribute, factor from the field's unit to SI).
RING_ATTRIBUTES = {
    "diameter": ("outer_diameter", MM),
    "thickness": ("thickness", MM),
    "chord_mean": ("chord_mean", MM),
    "chord_min": ("chord_min", MM),
    "chord_max": ("chord_max", MM),
    "mass": ("mass", GRAM),
    "com": ("com_from_leading_edge", MM),
    "waves": ("trailing_edge_waves", 1),
}

#: The launch values the explorer shows, with their defaults: the paper's launch 1, as
#: ``ringwing simulate``; labels in the explorer's words.
_LAUNCH_DEFAULTS = {
    "speed": ("launch speed", 15.94),
    "angle": ("launch angle", 11.77),
    "spin": ("spin rate", 18.5),
    "height": ("height of the tip at release", 1.40),
    "aoa": ("initial angle of attack", 0.0),
    "heading": ("heading", 0.0),
    "roll": ("roll about the velocity", 0.0),
}
_LAUNCH_PARAMETERS = tuple(p for p in PARAMETERS.values() if p.field in _LAUNCH_DEFAULTS)
#: The launch fields; unit and domain are the parameter registry's (:mod:`ringwing.parameters`).
LAUNCH_FIELDS = tuple(
    NumberField(
        p.field,
        _LAUNCH_DEFAULTS[p.field][0],
        p.unit,
        _LAUNCH_DEFAULTS[p.field][1],
        low=p.low,
        high=None if math.isinf(p.high) else p.high,
        closed_low=p.closed_low,
        closed_high=p.closed_high,
    )
    for p in _LAUNCH_PARAMETERS
)
#: Launch field -> (Launch attribute, name of the study parameter).
#: Every launch parameter with an explorer field: the launch form's and the wobble (WOBBLE_FIELD).
LAUNCH_ATTRIBUTES = {
    p.field: (p.launch_field, p.name) for p in PARAMETERS.values() if p.launch_field and p.field
}
#: Suffix of the uncertainty field of a launch value.
PLUS_MINUS = "_pm"
#: The uncertainty (one sigma, same unit) of each launch value: the paper's for launch 1.
UNCERTAINTY_FIELDS = tuple(
    NumberField(
        f.name + PLUS_MINUS,
        f"uncertainty of the {f.label}",
        f.unit,
        PAPER_UNCERTAINTY.get(LAUNCH_ATTRIBUTES[f.name][1], 0.0),
        low=0.0,
        closed_low=True,
    )
    for f in LAUNCH_FIELDS
)

#: The wind values in the registry, with their defaults (still air, and a headwind's direction
#: of a launch with heading 0 once a speed is given); labels in the explorer's words.
_WIND_DEFAULTS = {
    "wind_speed": ("wind speed", 0.0),
    "wind_direction": ("wind direction (towards)", 180.0),
    "gust_intensity": ("gust intensity", 0.0),
    "gust_seed": ("gust seed", 0),
}


def _registry_field(name: str) -> NumberField:
    """A wind field whose unit and domain are the parameter registry's (:mod:`ringwing.parameters`)."""
    p = PARAMETERS[name]
    label, default = _WIND_DEFAULTS[name]
    return NumberField(
        p.field or name,
        label,
        "" if p.unit == "1" else p.unit,
        default,
        low=p.low,
        high=None if math.isinf(p.high) else p.high,
        closed_low=p.closed_low,
        closed_high=p.closed_high,
        whole=name == "gust_seed",
    )


def _wind_field(name: str, label: str, unit: str, default: float, shown: str | None = None) -> NumberField:
    """A wind field the registry does not hold: :class:`ringwing.Wind` checks its domain."""
    return NumberField(name, label, unit, default, shown=shown)


def _wind_fields():
    from ..wind import OPEN_TERRAIN_EXPONENT, OPEN_TERRAIN_ROUGHNESS, STANDARD_HEIGHT

    speed, direction = _registry_field("wind_speed"), _registry_field("wind_direction")
    return (
        (speed, direction),
        (
            _wind_field("wind_height", "reference height", "m", STANDARD_HEIGHT),
            _wind_field("roughness", "roughness length", "m", OPEN_TERRAIN_ROUGHNESS),
            _wind_field("wind_exponent", "exponent", "", OPEN_TERRAIN_EXPONENT, shown="1/7"),
        ),
        (
            _registry_field("gust_intensity"),
            # tens of metres near the ground (ringwing.Gusts); the command line has no default
            _wind_field("gust_length", "gust length scale", "m", DEFAULT_GUST_LENGTH),
            _registry_field("gust_seed"),
        ),
    )


#: Default length scale of the gusts in the explorer, m.
DEFAULT_GUST_LENGTH = 20.0
#: The mean wind (speed, direction), its profile's fields and the gusts' fields, as the command
#: line's ``--wind --wind-direction``, ``--wind-height --roughness --wind-exponent`` and
#: ``--gusts --gust-length --gust-seed`` (docs/physics.md, 'Wind').
MEAN_WIND_FIELDS, PROFILE_FIELDS, GUST_FIELDS = _wind_fields()
WIND_FIELDS = (*MEAN_WIND_FIELDS, *PROFILE_FIELDS, *GUST_FIELDS)
#: Wind field -> the :class:`ringwing.Wind` (or, for the gusts, :class:`ringwing.Gusts`) attribute.
WIND_ATTRIBUTES = {
    "wind_speed": "speed",
    "wind_direction": "direction_deg",
    "wind_height": "reference_height",
    "roughness": "roughness_length",
    "wind_exponent": "exponent",
}
GUST_ATTRIBUTES = {"gust_intensity": "intensity", "gust_length": "length_scale", "gust_seed": "seed"}
#: Profile field -> the profiles it applies to (``--wind-height``: log or power, and so on).
PROFILES_OF = {"wind_height": ("log", "power"), "roughness": ("log",), "wind_exponent": ("power",)}
#: The uncertainty (one sigma) of the wind's speed and direction, default none: the paper's gym.
WIND_UNCERTAINTY_FIELDS = tuple(
    NumberField(f.name + PLUS_MINUS, f"uncertainty of the {what}", f.unit, 0.0, low=0.0, closed_low=True)
    for f, what in zip(MEAN_WIND_FIELDS, ("wind speed", "wind direction"), strict=True)
)
#: Field -> the study parameter (:data:`ringwing.parameters.PARAMETERS`) of every value with an
#: uncertainty field.
UNCERTAIN_PARAMETERS = {
    **{name: parameter for name, (_, parameter) in LAUNCH_ATTRIBUTES.items()},
    "wind_speed": "wind_speed",
    "wind_direction": "wind_direction",
}

#: The mass of an uploaded shotshaper disc file (its files give none), kg, as ``--disc-mass KG``
#: (default 0.175, as the command line's and ``Disc.from_shotshaper``'s).
DISC_MASS_FIELD = NumberField("disc_mass", "mass of the disc file", "kg", 0.175, low=0.0)

#: A hand throw's wobble: the rate at which the axis pitches at release, deg/s
#: (:attr:`ringwing.Launch.aoa_rate_deg_s`, the registry's ``aoa_rate``; default 0).  Only the full
#: rigid body flies one; the Launch checks that it is at most the spin's rate.
WOBBLE_FIELD = NumberField(PARAMETERS["aoa_rate"].name, "wobble at release", PARAMETERS["aoa_rate"].unit, 0.0)

#: The step of a fixed-step method and the tolerance of rk45 (the library's defaults).
INTEGRATION_FIELDS = (
    NumberField("dt", "time step", "s", 1e-3, low=0.0),
    NumberField("rtol", "relative tolerance", "", 1e-6, low=0.0, high=1.0),
)

#: Observations: the launch's time on the track's clock.
OBSERVATION_FIELDS = (NumberField("obs_offset", "launch time on the track's clock", "s", 0.0),)

NUMBER_FIELDS = {
    f.name: f
    for f in (
        *RING_FIELDS,
        *LAUNCH_FIELDS,
        WOBBLE_FIELD,
        *UNCERTAINTY_FIELDS,
        *WIND_FIELDS,
        *WIND_UNCERTAINTY_FIELDS,
        DISC_MASS_FIELD,
        *INTEGRATION_FIELDS,
        *OBSERVATION_FIELDS,
    )
}

__all__ = [
    "DEFAULT_GUST_LENGTH",
    "DISC_MASS_FIELD",
    "GUST_ATTRIBUTES",
    "GUST_FIELDS",
    "INTEGRATION_FIELDS",
    "LAUNCH_ATTRIBUTES",
    "LAUNCH_FIELDS",
    "MEAN_WIND_FIELDS",
    "NUMBER_FIELDS",
    "OBSERVATION_FIELDS",
    "PLUS_MINUS",
    "PROFILES_OF",
    "PROFILE_FIELDS",
    "RING_ATTRIBUTES",
    "RING_FIELDS",
    "UNCERTAINTY_FIELDS",
    "UNCERTAIN_PARAMETERS",
    "WIND_ATTRIBUTES",
    "WIND_FIELDS",
    "WIND_UNCERTAINTY_FIELDS",
    "WOBBLE_FIELD",
    "FieldError",
    "NumberField",
    "format_number",
]
