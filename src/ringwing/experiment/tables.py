"""Tracker's exported data tables and plain CSV tracks.

Tracker's export (``ExportDataDialog`` and ``TrackerIO.getData`` in OpenSourcePhysics/tracker):
the first line is the track name with spaces replaced by ``_``, the second the column names
(``t``, ``x``, ``y``, ... as in ``PointMass.dataVariables``), then one line per row; cells are
separated by the chosen delimiter (tab by default; space, comma, semicolon or a custom one), an
empty cell is an undefined value, and unformatted numbers are written with the pattern
``0.000000000E0`` and the decimal separator of the user's locale (so ``1,234E-1`` in German).
Tables with several tracks side by side have a track-name line naming each track at its first
column; each name's columns run up to the next name.  Tracker writes times in seconds and
lengths in the project's unit, which the table does not record: ``length_unit`` must be given.

Whitespace-delimited exports (tabs and spaces mixed, as in ``0.400<TAB>-0.128<TAB>0.09238 0.0``,
which files edited by hand or written by other tools hold) are read as ``numpy.loadtxt`` reads
them with its default ``delimiter=None``: a row whose tab or space cells do not match the column
line is split on runs of whitespace, and taken if that gives one cell per column.  A whitespace
split cannot hold an empty cell, so it never shifts a value into another column silently: a row
that fits neither way is an error naming its line.  ``delimiter="whitespace"`` splits every line
so.

A plain CSV track has a header of named columns: ``frame``, a time (``t_s``, ``t_ms``, or
``t``/``time`` with ``time_unit=``) and the coordinates ``x``, ``y`` with a unit suffix
(``x_m``, ``x_cm``, ``x_mm``) or bare with ``length_unit=``.
"""

from __future__ import annotations

import math
import re
from pathlib import Path

import numpy as np

from .. import _io
from .track import Track, build_track
from .units import LENGTH_UNITS, TIME_UNITS, length_factor, time_factor

#: Column names of a Tracker point-mass table (``PointMass.dataVariables``), with the ASCII forms
#: ``theta``, ``omega``, ``alpha`` some exports use.
_THETA, _OMEGA, _ALPHA = "\u03b8", "\u03c9", "\u03b1"
TRACKER_COLUMNS = frozenset(
    ["t", "x", "y", "r", f"{_THETA}_{{r}}", "v_{x}", "v_{y}", "v", f"{_THETA}_{{v}}", "a_{x}", "a_{y}", "a",
     f"{_THETA}_{{a}}", _THETA, _OMEGA, _ALPHA, "step", "frame", "p_{x}", "p_{y}", "p", f"{_THETA}_{{p}}",
     "pixel_{x}", "pixel_{y}", "L", "K", "m", "theta_{r}", "theta_{v}", "theta_{a}", "theta", "omega",
     "alpha", "theta_{p}"]
)
#: Delimiters Tracker offers (``TrackerIO.delimiters``), tried in this order when none is given;
#: then :data:`WHITESPACE`.
DELIMITERS = ("\t", ",", ";", " ")
#: Any run of spaces and tabs separates cells (``numpy.loadtxt``'s default ``delimiter=None``).
WHITESPACE = "whitespace"
#: Largest track table read, bytes (Tracker's exported tables, plain CSV tracks, the pixel tracks
#: of ``track-video``): about 1,000,000 rows of 50 bytes, 4.6 hours at 60 frames per second.
MAX_TABLE_BYTES = 50_000_000


def _number(text: str, decimal: str) -> float | None:
    text = text.strip()
    if decimal != ".":
        text = text.replace(decimal, ".")
    try:
        value = float(text)
    except ValueError:
        return None
    return value


def read_text(path, what: str = "a track table") -> str:
    """The file as text (UTF-8, a BOM dropped), at most :data:`MAX_TABLE_BYTES`.

    Raises
    ------
    ValueError
        A file too large, unreadable or not UTF-8 (naming the file and the offset of the bad byte).
    """
    raw = _io.read_limited(path, MAX_TABLE_BYTES, what)
    try:
        return raw.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        raise ValueError(
            f"{path}: not a UTF-8 text file (byte 0x{raw[exc.start]:02x} at offset {exc.start}); "
            f"{what} is CSV text"
        ) from None


def _read_lines(path) -> tuple[str, list[str]]:
    """The file's name and lines, without trailing blank lines (a BOM is dropped)."""
    lines = read_text(path).splitlines()
    while lines and not lines[-1].strip():
        lines.pop()
    return str(path), lines


def _split(line: str, delimiter: str) -> list[str]:
    if delimiter == WHITESPACE:
        return line.split()
    return line.rstrip("\r\n").split(delimiter)


def _cells(line: str, delimiter: str, width: int) -> tuple[list[str], bool]:
    """A row's cells, and whether they came from a whitespace split (see the module docstring).

    A tab- or space-delimited row that does not split into ``width`` cells is split on runs of
    whitespace as ``numpy.loadtxt`` splits it; that is kept only if it gives ``width`` cells.
    """
    cells = _split(line, delimiter)
    if len(cells) != width and delimiter in ("\t", " "):
        loose = line.split()
        if len(loose) == width:
            return loose, True
    return cells, False


def read_tracker_table(
    path,
    *,
    length_unit: str | None = None,
    time_unit: str = "s",
    frame_rate_hz: float | None = None,
    delimiter: str | None = None,
    decimal: str = ".",
    drop_invalid: bool = False,
) -> list[Track]:
    """Read a data table exported by Tracker (one track, or several side by side).

    Parameters
    ----------
    path : str or Path
        The exported text file.
    length_unit : str
        The unit of ``x`` and ``y`` (the project's length unit, which the table does not record).
    time_unit : str
        Unit of ``t``: Tracker writes seconds (``s``); ``ms`` or ``frames`` (with ``frame_rate_hz``).
    delimiter : str, optional
        The cell delimiter; by default the first of tab, comma, semicolon, space and
        :data:`WHITESPACE` (runs of spaces and tabs) that splits the column line into Tracker column
        names.  Tab- and space-delimited rows may mix tabs and spaces (module docstring).
    decimal : str
        The decimal separator (``","`` for tables written in a German or French locale).
    drop_invalid : bool
        Drop rows with missing or unreadable cells or times that do not increase, and count them.

    Returns
    -------
    list of Track

    Raises
    ------
    ValueError
        Naming the file, the line and the column of the first problem.
    """
    source, lines = _read_lines(path)
    if length_unit is None:
        raise ValueError(
            f"{source}: Tracker's exported tables do not record the length unit; pass length_unit= one of "
            f"{', '.join(LENGTH_UNITS)} (the unit set in the Tracker project)"
        )
    factor = length_factor(length_unit, f"{source}: length_unit")
    if len(lines) < 2:
        raise ValueError(
            f"{source}: a Tracker table has a track-name line and a column line; found {len(lines)} lines"
        )
    delimiter = delimiter or _detect_delimiter(lines[1], source)
    if decimal == delimiter:
        raise ValueError(f"{source}: the decimal separator {decimal!r} cannot also be the delimiter")
    header = [h.strip() for h in _split(lines[1], delimiter)]
    for i, name in enumerate(header):
        if name not in TRACKER_COLUMNS:
            raise ValueError(
                f"{source}: line 2, column {i + 1}: {name!r} is not a Tracker point-mass column "
                f"(known: t, x, y, frame, step, v_{{x}}, ...)"
            )
    groups = _groups(lines[0], delimiter, len(header), source)
    tracks = []
    for name, first, last in groups:
        tracks.append(
            _table_track(name, header, first, last, lines, delimiter, decimal, factor, time_unit,
                         frame_rate_hz, source, drop_invalid, length_unit)
        )
    return tracks


def _detect_delimiter(line: str, source: str) -> str:
    for candidate in (*DELIMITERS, WHITESPACE):
        cells = [c.strip() for c in _split(line, candidate)]
        if len(cells) >= 2 and all(c in TRACKER_COLUMNS for c in cells):
            return candidate
    raise ValueError(
        f"{source}: line 2: no delimiter (tab, comma, semicolon, space, whitespace) splits {line[:60]!r} "
        "into Tracker column names; pass delimiter="
    )


def _groups(line: str, delimiter: str, width: int, source: str) -> list[tuple[str, int, int]]:
    cells = _split(line, delimiter)
    named = [(i, c.strip()) for i, c in enumerate(cells) if c.strip()]
    if not named:
        raise ValueError(f"{source}: line 1: the track-name line is empty")
    if len(named) == 1 and len(cells) == 1:
        return [(named[0][1], 0, width)]
    if named[0][0] != 0:
        raise ValueError(f"{source}: line 1: the first column has no track name")
    bounds = [i for i, _ in named] + [width]
    if bounds[-2] >= width:
        raise ValueError(f"{source}: line 1: track {named[-1][1]!r} starts past the last column")
    return [(name, bounds[k], bounds[k + 1]) for k, (_, name) in enumerate(named)]


def _table_track(name, header, first, last, lines, delimiter, decimal, factor, time_unit, frame_rate_hz,
                 source, drop_invalid, length_unit) -> Track:
    columns = header[first:last]
    where = f"{source}: track {name!r} (columns {first + 1}-{last})"
    for required in ("t", "x", "y"):
        if required not in columns:
            raise ValueError(f"{where}: no {required!r} column; it has {columns}")
    if len(set(columns)) != len(columns):
        raise ValueError(f"{where}: a column name repeats in {columns}")
    index = {c: first + columns.index(c) for c in columns}
    seconds = time_factor(time_unit, frame_rate_hz, f"{source}: time_unit")
    rows = {"frame": [], "t_s": [], "x_m": [], "y_m": []}
    locations, problems, empty = [], {}, 0
    scale = {"t": ("t_s", seconds), "x": ("x_m", factor), "y": ("y_m", factor)}
    loose_rows = 0
    for number, line in enumerate(lines[2:], start=3):
        cells, loose = _cells(line, delimiter, len(header))
        if len(cells) != len(header):
            raise ValueError(f"{source}: line {number}: {len(cells)} cells for {len(header)} columns"
                             f"{_split_hint(delimiter)}")
        loose_rows += loose
        own = [cells[index[c]].strip() for c in ("t", "x", "y")]
        if not any(own):
            empty += 1  # a shorter track beside a longer one: no point of this track on this line
            continue
        row = len(locations)
        locations.append(f"line {number}")
        for column, text in zip(("t", "x", "y"), own, strict=True):
            key, unit_factor = scale[column]
            value = _number(text, decimal)
            if value is None:
                problems[(row, key)] = "an empty cell" if not text else f"{text!r}"
                value = math.nan
            rows[key].append(value * unit_factor)
        frame = math.nan
        if "frame" in index:
            text = cells[index["frame"]].strip()
            value = _number(text, decimal)
            if value is None or not math.isfinite(value) or value != int(value):
                raise ValueError(f"{source}: line {number}, column 'frame': {text!r} is not a frame number")
            frame = value
        rows["frame"].append(frame)
    ignored = [c for c in columns if c not in ("t", "x", "y", "frame")]
    return build_track(
        name,
        rows,
        source=source,
        locations=locations,
        problems=problems,
        drop_invalid=drop_invalid,
        provenance={
            "format": "tracker-table",
            "length_unit": length_unit,
            "time_unit": time_unit,
            "ignored_columns": ignored,
            "lines_without_this_track": empty,
            "rows_split_on_whitespace": loose_rows,
        },
    )


#: A plain CSV column: frame, a time or a coordinate with an optional unit suffix.
PLAIN_COLUMN = re.compile(r"^(?:(?P<frame>frame)|(?P<time>t|time)|(?P<axis>x|y))(?:_(?P<unit>[a-z]+))?$")


def read_csv_track(
    path,
    *,
    name: str | None = None,
    length_unit: str | None = None,
    time_unit: str | None = None,
    frame_rate_hz: float | None = None,
    delimiter: str = ",",
    extra_columns: str = "error",
    drop_invalid: bool = False,
) -> Track:
    """Read one track from a CSV file with named columns.

    Parameters
    ----------
    path : str or Path
        The CSV file.
    name : str, optional
        Track name (default: the file name without extension).
    length_unit, time_unit : str, optional
        Units of bare ``x``/``y`` and ``t`` columns; a suffix (``x_cm``, ``t_ms``) names the unit
        in the file, and the two must agree.  ``time_unit="frames"`` takes the times from the
        ``frame`` column (or a ``t`` column counted in frames) with ``frame_rate_hz``.
    extra_columns : {"error", "ignore"}
        Whether a column other than frame, time, x and y is an error or is skipped (and listed).
    delimiter : str
        The cell delimiter (``","``), or :data:`WHITESPACE` for runs of spaces and tabs as
        ``numpy.loadtxt`` splits them; tab- and space-delimited rows may mix the two.
    drop_invalid : bool
        Drop bad rows (counted in the track's provenance) instead of raising.

    Raises
    ------
    ValueError
        Naming the file, the line and the column of the first problem.
    """
    if extra_columns not in ("error", "ignore"):
        raise ValueError(f"extra_columns: {extra_columns!r} is not allowed; choose 'error' or 'ignore'")
    source, lines = _read_lines(path)
    if not lines:
        raise ValueError(f"{source}: the file is empty")
    header = [h.strip() for h in _split(lines[0], delimiter)]
    roles: dict[str, tuple[int, float]] = {}
    ignored = []
    for i, column in enumerate(header):
        match = PLAIN_COLUMN.match(column)
        if match is None:
            if extra_columns == "error":
                raise ValueError(
                    f"{source}: line 1, column {i + 1}: {column!r} is not a track column (frame, t_s, t_ms, "
                    "t, x_m, x_cm, x_mm, x, y_...); pass extra_columns='ignore' to skip it"
                )
            ignored.append(column)
            continue
        unit = match.group("unit")
        if match.group("frame"):
            if unit:
                raise ValueError(f"{source}: line 1, column {i + 1}: {column!r}: a frame number has no unit")
            role, factor = "frame", 1.0
        elif match.group("time"):
            role = "t_s"
            if unit and time_unit and unit != time_unit:
                raise ValueError(f"{source}: column {column!r} is in {unit!r} but time_unit={time_unit!r}")
            unit = unit or time_unit
            if unit is None:
                raise ValueError(f"{source}: column {column!r} has no time unit; pass time_unit= one of "
                                 f"{', '.join(TIME_UNITS)} or name it t_s / t_ms")
            factor = time_factor(unit, frame_rate_hz, f"{source}: column {column!r}")
        else:
            role = f"{match.group('axis')}_m"
            if unit and length_unit and unit != length_unit:
                raise ValueError(
                    f"{source}: column {column!r} is in {unit!r} but length_unit={length_unit!r}"
                )
            unit = unit or length_unit
            if unit is None:
                raise ValueError(f"{source}: column {column!r} has no length unit; pass length_unit= one of "
                                 f"{', '.join(LENGTH_UNITS)} or name it {column}_m / _cm / _mm")
            factor = length_factor(unit, f"{source}: column {column!r}")
        if role in roles:
            raise ValueError(
                f"{source}: line 1: two columns give {role!r} ({header[roles[role][0]]!r}, {column!r})"
            )
        roles[role] = (i, factor)
    if "t_s" not in roles:
        if time_unit == "frames" and "frame" in roles:
            roles["t_s"] = (roles["frame"][0], time_factor("frames", frame_rate_hz, f"{source}: frame"))
        else:
            raise ValueError(
                f"{source}: line 1: no time column; name one t_s, t_ms or t (with time_unit=), or pass "
                "time_unit='frames' and frame_rate_hz= to take the times from the frame column"
            )
    for axis in ("x_m", "y_m"):
        if axis not in roles:
            raise ValueError(f"{source}: line 1: no {axis[0]!r} column in {header}")
    rows = {"frame": [], "t_s": [], "x_m": [], "y_m": []}
    locations, problems = [], {}
    loose_rows = 0
    for number, line in enumerate(lines[1:], start=2):
        cells, loose = _cells(line, delimiter, len(header))
        if len(cells) != len(header):
            raise ValueError(f"{source}: line {number}: {len(cells)} cells for {len(header)} columns"
                             f"{_split_hint(delimiter)}")
        loose_rows += loose
        row = len(locations)
        locations.append(f"line {number}")
        for role in ("t_s", "x_m", "y_m"):
            column, factor = roles[role]
            text = cells[column].strip()
            value = _number(text, ".")
            if value is None:
                shown = repr(text) if text else "an empty cell"
                problems[(row, role)] = f"column {header[column]!r}: {shown}"
                value = math.nan
            rows[role].append(value * factor)
        frame = math.nan
        if "frame" in roles:
            text = cells[roles["frame"][0]].strip()
            value = _number(text, ".")
            if value is None or not math.isfinite(value) or value != int(value):
                message = f"column 'frame': {text!r} is not a frame number"
                if not drop_invalid:
                    raise ValueError(f"{source}: line {number}, {message}")
                rows["t_s"][-1] = math.nan  # build_track then drops and counts the row
                problems[(row, "t_s")] = message
            else:
                frame = value
        rows["frame"].append(frame)
    return build_track(
        name or Path(path).stem,
        {k: np.asarray(v, dtype=float) for k, v in rows.items()},
        source=source,
        locations=locations,
        problems=problems,
        drop_invalid=drop_invalid,
        provenance={"format": "csv", "columns": header, "ignored_columns": ignored,
                    "rows_split_on_whitespace": loose_rows},
    )


def _split_hint(delimiter: str) -> str:
    if delimiter in ("\t", " "):
        return " (split on the delimiter and on runs of whitespace)"
    if delimiter == WHITESPACE:
        return " (split on runs of whitespace)"
    return ""


def write_track_csv(track: Track, path) -> Path:
    """Write a track as CSV (``frame,t_s,x_m,y_m``, full double precision; empty frame if unknown)."""
    import pandas as pd

    path = Path(path)
    out = ["frame,t_s,x_m,y_m"]
    data = track.data
    for frame, t, x, y in zip(data["frame"], data["t_s"], data["x_m"], data["y_m"], strict=True):
        out.append(f"{'' if pd.isna(frame) else int(frame)},{float(t)!r},{float(x)!r},{float(y)!r}")
    path.write_text("\n".join(out) + "\n", encoding="utf-8")
    return path


def read_tracks(path, **options) -> list[Track]:
    """Read every track of a file: ``.trk``, ``.trz``, a Tracker table or a plain CSV.

    ``options`` go to :func:`~ringwing.experiment.tracker.read_trk`,
    :func:`~ringwing.experiment.tracker.read_trz`, :func:`read_tracker_table` or
    :func:`read_csv_track`.  A text file whose first line is a header of track columns (split on
    commas, or else on runs of whitespace) is a plain CSV; otherwise it is read as a Tracker table
    (track-name line first).
    """
    from .tracker import read_trk, read_trz

    path = Path(path)
    suffix = path.suffix.lower()
    if suffix == ".trk":
        return list(read_trk(path, **options).tracks)
    if suffix in (".trz", ".zip"):
        return list(read_trz(path, **options).tracks)
    first = read_text(path).split("\n", 1)[0]
    for delimiter in (options["delimiter"],) if "delimiter" in options else (",", WHITESPACE):
        cells = [c.strip() for c in _split(first.rstrip("\r"), delimiter)]
        if len(cells) >= 2 and all(PLAIN_COLUMN.match(c) for c in cells):
            return [read_csv_track(path, **{**options, "delimiter": delimiter})]
    return read_tracker_table(path, **options)
