"""The paper's measured launches (tab:LaunchComparisonStats, tab:AoAComparisonStats).

:func:`load_launches` only reads the shipped file (or a user's file in the
same format); flying the launches is the caller's business.
"""

from __future__ import annotations

import csv
import math
from dataclasses import dataclass
from importlib import resources
from pathlib import Path

from .. import _io
from ..bodies import Ring
from ..errors import InputError
from ..launch import Launch
from .tables import text_lines

#: Largest launches file read, bytes: about 10,000 launches of 100 bytes.
MAX_LAUNCHES_BYTES = 1_000_000
#: Where the format of a launches file is shown by example.
FORMAT_HINT = "ringwing/data/launches.csv"
#: The launch's fields (:class:`~ringwing.Launch`) by the launches file's columns that give them.
LAUNCH_COLUMNS = {"speed": "speed_m_s", "angle_deg": "angle_deg", "spin_hz": "spin_hz", "height": "height_m"}
#: Columns of the launches file, in order.
FIELDS = (
    "id",
    "aliases",
    "ring",
    "speed_m_s",
    "speed_sigma_m_s",
    "angle_deg",
    "angle_sigma_deg",
    "spin_hz",
    "spin_sigma_hz",
    "height_m",
    "height_sigma_m",
    "distance_m",
    "distance_sigma_m",
    "time_aloft_s",
    "time_aloft_sigma_s",
    "source",
)


@dataclass(frozen=True)
class MeasuredLaunch:
    """One measured launch with its one-sigma uncertainties (SI, degrees and Hz as named)."""

    id: str
    aliases: tuple[str, ...]
    ring: str
    speed_m_s: float
    speed_sigma_m_s: float
    angle_deg: float
    angle_sigma_deg: float
    spin_hz: float
    spin_sigma_hz: float
    height_m: float
    height_sigma_m: float
    distance_m: float
    distance_sigma_m: float
    time_aloft_s: float
    time_aloft_sigma_s: float
    source: str

    @property
    def names(self) -> tuple[str, ...]:
        """The id and its aliases."""
        return (self.id, *self.aliases)

    def launch(self, **overrides) -> Launch:
        """The :class:`~ringwing.Launch` of the measured values (initial AoA 0, the launcher's)."""
        values = {
            "speed": self.speed_m_s,
            "angle_deg": self.angle_deg,
            "spin_hz": self.spin_hz,
            "height": self.height_m,
        }
        values.update(overrides)
        return Launch(**values)


def _parse_row(row: list[str], path: str, line: int) -> MeasuredLaunch:
    if len(row) != len(FIELDS):
        raise ValueError(f"{path}:{line}: expected {len(FIELDS)} columns, found {len(row)}")
    values = dict(zip(FIELDS, row, strict=True))
    parsed = {}
    for name, text in values.items():
        if name in ("id", "ring", "source"):
            parsed[name] = text.strip()
        elif name == "aliases":
            parsed[name] = tuple(a.strip() for a in text.split(";") if a.strip())
        else:
            try:
                parsed[name] = float(text)
            except ValueError:
                raise ValueError(f"{path}:{line}: column {name!r}: {text!r} is not a number") from None
            if not math.isfinite(parsed[name]) or ("sigma" in name and parsed[name] < 0):
                allowed = "a finite number >= 0" if "sigma" in name else "a finite number"
                raise ValueError(
                    f"{path}:{line}: column {name!r}: {text.strip()!r} is not allowed; {allowed}"
                )
    if not parsed["id"]:
        raise ValueError(f"{path}:{line}: column 'id' is empty; every launch needs an id")
    rings = Ring.preset_names()
    if parsed["ring"] not in rings:
        raise ValueError(
            f"{path}:{line}: column 'ring': {parsed['ring'][:60]!r} is not a ring preset; choose one of "
            f"{', '.join(rings)}"
        )
    for name in ("distance_m", "time_aloft_s"):  # measured, and the divisor of the relative errors
        if not parsed[name] > 0:
            raise ValueError(f"{path}:{line}: column {name!r}: {parsed[name]:g} is not allowed; a number > 0")
    measured = MeasuredLaunch(**parsed)
    try:  # the launch's own checks (speed > 0, angle in (-90, 90) deg...), named by the file's column
        measured.launch()
    except InputError as exc:
        column = LAUNCH_COLUMNS.get(exc.field, exc.field)
        raise ValueError(f"{path}:{line}: column {column!r}: {exc.words('')}") from None
    return measured


def load_launches(path: str | Path | None = None) -> list[MeasuredLaunch]:
    """Read measured launches; default the paper's, shipped with ringwing.

    Lines starting with ``#`` are comments (provenance); the first other
    line is the header, which must list :data:`FIELDS`.
    """
    if path is None:
        source = resources.files("ringwing") / "data" / "launches.csv"
        text, name = source.read_text(encoding="utf-8"), "launches.csv"
    else:
        path = Path(path)
        try:
            text = _io.read_limited(path, MAX_LAUNCHES_BYTES, "a launches file").decode("utf-8")
        except UnicodeDecodeError:
            # the codec's "can't decode byte 0xd4 in position 3" names neither the file nor the cause
            raise ValueError(
                f"{path}: is not a UTF-8 text file; a launches file is CSV text (see {FORMAT_HINT})"
            ) from None
        name = str(path)
    rows = [
        (n, line)
        for n, line in enumerate(text_lines(text), start=1)
        if line.strip() and not line.startswith("#")
    ]
    if not rows:
        raise ValueError(f"{name}: no header line")
    header_line, header = rows[0]
    if tuple(c.strip() for c in header.split(",")) != FIELDS:
        raise ValueError(f"{name}:{header_line}: header must be {','.join(FIELDS)}")
    launches, seen = [], {}
    for number, line in rows[1:]:
        launch = _parse_row(next(csv.reader([line])), name, number)
        for key in launch.names:  # an id or alias given twice would fly one launch twice, or hide one
            if key in seen:
                raise ValueError(
                    f"{name}:{number}: launch {key!r} is already named on line {seen[key]}; ids and "
                    "aliases must be unique"
                )
            seen[key] = number
        launches.append(launch)
    if not launches:
        raise ValueError(f"{name}:{header_line}: the file has a header but no launch (see {FORMAT_HINT})")
    return launches
