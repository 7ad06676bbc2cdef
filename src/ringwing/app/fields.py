"""The explorer's number fields: label, unit, default and domain, one list for the page and the checks.

A field holds text as typed (``"15.94"``, ``""``, ``"abc"``): the page uses
text inputs, not the browser's number inputs, so that an empty field and text
in a number field get their own message instead of arriving alike as nothing.
Ring fields are in millimetres and grams, as a ring is measured; everything
else is in the units of the command line (m/s, degrees, Hz, m, s).
"""

from __future__ import annotations

import math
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

    @property
    def default_text(self) -> str:
        """The default as the field shows it."""
        return format_number(self.default)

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
            value = float(text.strip().replace("\u2212", "-")) if isinstance(text, str) else float(text)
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
LAUNCH_ATTRIBUTES = {p.field: (p.launch_field, p.name) for p in _LAUNCH_PARAMETERS}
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

#: The step of a fixed-step method and the tolerance of rk45 (the library's defaults).
INTEGRATION_FIELDS = (
    NumberField("dt", "time step", "s", 1e-3, low=0.0),
    NumberField("rtol", "relative tolerance", "", 1e-6, low=0.0, high=1.0),
)

#: Observations: the launch's time on the track's clock.
OBSERVATION_FIELDS = (NumberField("obs_offset", "launch time on the track's clock", "s", 0.0),)

NUMBER_FIELDS = {
    f.name: f
    for f in (*RING_FIELDS, *LAUNCH_FIELDS, *UNCERTAINTY_FIELDS, *INTEGRATION_FIELDS, *OBSERVATION_FIELDS)
}

__all__ = [
    "INTEGRATION_FIELDS",
    "LAUNCH_ATTRIBUTES",
    "LAUNCH_FIELDS",
    "NUMBER_FIELDS",
    "OBSERVATION_FIELDS",
    "PLUS_MINUS",
    "RING_ATTRIBUTES",
    "RING_FIELDS",
    "UNCERTAINTY_FIELDS",
    "FieldError",
    "NumberField",
    "format_number",
]
