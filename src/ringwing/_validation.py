"""Input checks shared by the domain objects.

Every check raises :class:`~ringwing.errors.InputError` (a ValueError) that names the field, the
value it got and what is allowed, so that the command line can print it as a
one-line error.  Values are shown by :func:`show`: plain numbers as the user
typed them (``-5.0``, never numpy's ``np.float64(-5.0)``).
"""

from __future__ import annotations

import math
from numbers import Integral, Real

from .errors import InputError

#: Most elements of an array shown in a message.
SHOWN_ELEMENTS = 6
#: Most characters of a value (its repr) shown in a message.
SHOWN_CHARACTERS = 200


def show(value) -> str:
    """``value`` for a message: numbers plain (``-5.0``, ``3``, ``nan``), sequences element by element.

    numpy scalars print as their Python number (numpy 2 writes ``np.float64(-5.0)``);
    arrays and lists show at most :data:`SHOWN_ELEMENTS` elements; anything else is its ``repr``,
    cut after :data:`SHOWN_CHARACTERS` characters (a 100,000-character ``--ring`` is not echoed whole).
    """
    if isinstance(value, bool):
        return repr(value)
    if isinstance(value, Integral):
        return str(int(value))
    if isinstance(value, Real):
        return repr(float(value))
    if hasattr(value, "tolist") and hasattr(value, "ndim") and value.ndim == 0:
        return show(value.tolist())
    if isinstance(value, list | tuple) or (hasattr(value, "tolist") and hasattr(value, "ndim")):
        items = list(value) if isinstance(value, list | tuple) else value.ravel().tolist()
        shown = ", ".join(show(v) for v in items[:SHOWN_ELEMENTS])
        more = f", ... ({len(items)} values)" if len(items) > SHOWN_ELEMENTS else ""
        return f"[{shown}{more}]"
    text = repr(value)
    if len(text) > SHOWN_CHARACTERS:  # an echo of what was typed, not all of it
        return f"{text[:SHOWN_CHARACTERS]}... ({len(text)} characters)"
    return text


def finite(name: str, value) -> float:
    """Return ``value`` as a float, or raise if it is not a finite real number.

    Booleans and strings are not numbers here (``True`` would silently be 1).
    """
    if not _is_number(value):
        raise InputError(name, f"{show(value)} is not a number", value=value, allowed="a number")
    value = float(value)
    if not math.isfinite(value):
        raise InputError(
            name,
            f"{show(value)} is not allowed; it must be a finite number",
            value=value,
            allowed="a finite number",
        )
    return value


def positive(name: str, value, unit: str = "") -> float:
    """Return ``value`` as a float if it is a finite real number > 0.

    Parameters
    ----------
    name : str
        Field named in the error message.
    value : float
        The value to check (booleans and strings are refused, as in :func:`finite`).
    unit : str, optional
        Unit written after the value and the bound in the message, e.g. ``" m/s"``.

    Raises
    ------
    ValueError
        Naming the field, the value and the allowed range, also for NaN and inf.
    """
    return _bounded(name, value, unit, "> 0", lambda number: number > 0.0)


def non_negative(name: str, value, unit: str = "") -> float:
    """Return ``value`` as a float if it is a finite real number >= 0 (see :func:`positive`)."""
    return _bounded(name, value, unit, ">= 0", lambda number: number >= 0.0)


def _bounded(name: str, value, unit: str, bound: str, inside) -> float:
    # NaN and inf fail with the same message as out-of-range values: every refusal states the range
    allowed = f"it must be a finite number {bound}{unit}"
    if not _is_number(value):
        raise InputError(name, f"{show(value)} is not a number; {allowed}", value=value, allowed=allowed)
    number = float(value)
    if not (math.isfinite(number) and inside(number)):
        raise InputError(
            name, f"{show(number)}{unit} is not allowed; {allowed}", value=number, allowed=allowed
        )
    return number


def _is_number(value) -> bool:
    """True for real numbers other than booleans (``True`` would silently be 1)."""
    return isinstance(value, Real) and not isinstance(value, bool)


def open_interval(name: str, value, low: float, high: float, unit: str = "") -> float:
    """Return ``value`` if it is finite and strictly between ``low`` and ``high``."""
    value = finite(name, value)
    if not low < value < high:
        allowed = f"({low:g}{unit}, {high:g}{unit})"
        raise InputError(
            name, f"{show(value)}{unit} is outside the allowed range {allowed}", value=value, allowed=allowed
        )
    return value


def choice(name: str, value, allowed) -> str:
    """Return ``value`` if it is one of ``allowed``."""
    if value not in allowed:
        listed = ", ".join(repr(a) for a in allowed)
        raise InputError(
            name, f"{show(value)} is not allowed; choose one of {listed}", value=value, allowed=listed
        )
    return value


def field_names(kind: str, changes: dict, fields) -> None:
    """Raise if ``changes`` names a field that ``kind`` (a dataclass) does not have."""
    unknown = [name for name in changes if name not in fields]
    if unknown:
        raise InputError(unknown[0], f"not a field of {kind}; its fields are {', '.join(fields)}")
