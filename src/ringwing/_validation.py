"""Input checks shared by the domain objects.

Every check raises :class:`ValueError` whose message names the field, the
value it got and what is allowed, so that the command line can print it as a
one-line error.
"""

from __future__ import annotations

import math
from numbers import Real


def finite(name: str, value) -> float:
    """Return ``value`` as a float, or raise if it is not a finite real number.

    Booleans and strings are not numbers here (``True`` would silently be 1).
    """
    if isinstance(value, bool) or not isinstance(value, Real):
        raise ValueError(f"{name}: {value!r} is not a number")
    value = float(value)
    if not math.isfinite(value):
        raise ValueError(f"{name}: {value!r} is not allowed; it must be a finite number")
    return value


def positive(name: str, value, unit: str = "") -> float:
    """Return ``value`` if it is finite and > 0."""
    value = finite(name, value)
    if value <= 0.0:
        raise ValueError(f"{name}: {value!r}{unit} is not allowed; it must be > 0{unit}")
    return value


def non_negative(name: str, value, unit: str = "") -> float:
    """Return ``value`` if it is finite and >= 0."""
    value = finite(name, value)
    if value < 0.0:
        raise ValueError(f"{name}: {value!r}{unit} is not allowed; it must be >= 0{unit}")
    return value


def open_interval(name: str, value, low: float, high: float, unit: str = "") -> float:
    """Return ``value`` if it is finite and strictly between ``low`` and ``high``."""
    value = finite(name, value)
    if not low < value < high:
        raise ValueError(
            f"{name}: {value!r}{unit} is outside the allowed range ({low:g}{unit}, {high:g}{unit})"
        )
    return value


def choice(name: str, value, allowed) -> str:
    """Return ``value`` if it is one of ``allowed``."""
    if value not in allowed:
        listed = ", ".join(repr(a) for a in allowed)
        raise ValueError(f"{name}: {value!r} is not allowed; choose one of {listed}")
    return value
