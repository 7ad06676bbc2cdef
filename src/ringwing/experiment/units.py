"""Length and time units of tracked data, converted to metres and seconds.

Units are never guessed: a reader takes them from the file (Tracker's
``length_unit``, a column suffix such as ``x_cm``) or from the caller, and
refuses data whose unit is unknown or contradicts what the file says.
"""

from __future__ import annotations

from ..errors import InputError

#: Metres per unit of the length units a track may use.
LENGTH_UNITS = {"m": 1.0, "cm": 0.01, "mm": 0.001}

#: Seconds per unit of the time units a track may use; ``frames`` needs a frame rate.
TIME_UNITS = {"s": 1.0, "ms": 0.001, "frames": None}


def length_factor(unit: str, where: str = "length unit", *, field: str | None = None) -> float:
    """Metres per ``unit``.

    ``where`` names the file, column or argument; ``field`` the keyword that gave the unit, when a
    caller gave it (the error is then an :class:`~ringwing.errors.InputError` about that field).

    Raises
    ------
    ValueError
        Naming ``where``, the unit and the allowed units.
    """
    if unit not in LENGTH_UNITS:
        _refuse(
            field,
            f"{unit!r} is not a known length unit; allowed: {', '.join(LENGTH_UNITS)}",
            unit,
            ", ".join(LENGTH_UNITS),
            where,
        )
    return LENGTH_UNITS[unit]


def time_factor(
    unit: str, frame_rate_hz: float | None = None, where: str = "time unit", *, field: str | None = None
) -> float:
    """Seconds per ``unit``; ``frames`` needs ``frame_rate_hz`` (frames per second).

    Raises
    ------
    ValueError
        For an unknown unit (an :class:`~ringwing.errors.InputError` about ``field`` when given), or
        ``frames`` without a positive frame rate (an ``InputError`` about ``frame_rate_hz``).
    """
    if unit not in TIME_UNITS:
        _refuse(
            field,
            f"{unit!r} is not a known time unit; allowed: {', '.join(TIME_UNITS)}",
            unit,
            ", ".join(TIME_UNITS),
            where,
        )
    if unit == "frames":
        if frame_rate_hz is None or not frame_rate_hz > 0:
            detail = (
                "times in frames need the frame rate (frames per second); pass {remedy:frame_rate_hz}"
                if frame_rate_hz is None
                else f"{frame_rate_hz!r} Hz is not allowed; times in frames need a frame rate > 0 Hz"
            )
            raise InputError(
                "frame_rate_hz",
                detail,
                value=frame_rate_hz,
                allowed="a number > 0 Hz",
                where=f"{where}: " if where else "",
                named=frame_rate_hz is not None,
            )
        return 1.0 / float(frame_rate_hz)
    return TIME_UNITS[unit]


def _refuse(field, detail, value, allowed, where):
    if field is not None:
        raise InputError(field, detail, value=value, allowed=allowed, where=f"{where}: " if where else "")
    raise ValueError(f"{where}: {detail}")


def resolve_length_unit(from_file: str | None, given: str | None, where: str) -> str:
    """The length unit of a file: the file's own, the caller's (``length_unit``), and both must agree.

    Raises
    ------
    ~ringwing.errors.InputError
        About ``length_unit`` if neither names a unit, or they contradict each other; the remedy is
        a token ``{remedy:length_unit=...}`` that each interface spells (:mod:`ringwing.errors`).
    """
    if from_file is not None and given is not None and from_file != given:
        raise InputError(
            "length_unit",
            f"the file says its lengths are in {from_file!r}, not {given!r}; leave the unit out or give "
            f"{{remedy:length_unit={from_file}}}",
            value=given, allowed=repr(from_file), where=f"{where}: ",
        )  # fmt: skip
    unit = from_file if from_file is not None else given
    if unit is None:
        raise InputError(
            "length_unit",
            "the length unit is not in the file; pass {remedy:length_unit=" + "|".join(LENGTH_UNITS) + "}",
            allowed=", ".join(LENGTH_UNITS), where=f"{where}: ", named=False,
        )  # fmt: skip
    if from_file is None:
        length_factor(unit, where, field="length_unit")
    else:
        length_factor(unit, f"{where}: the file's length_unit")
    return unit
