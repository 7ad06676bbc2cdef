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
from ..errors import InputError, alternatives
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


#: The delimiters by name, as the command line takes them (``--delimiter tab``).
DELIMITER_NAMES = {"tab": "\t", "comma": ",", "semicolon": ";", "space": " ", "whitespace": WHITESPACE}


def _choices(field: str, values) -> str:
    """The remedy token offering ``values`` for ``field`` (:func:`ringwing.errors.spell`)."""
    return "{remedy:" + field + "=" + "|".join(values) + "}"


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


#: A line break as a text editor counts lines: LF, CRLF or a lone CR (``str.splitlines`` also
#: breaks at form feeds, vertical tabs and U+2028, which would shift the line numbers of messages).
LINE_BREAK = re.compile(r"\r\n|\r|\n")


def text_lines(text: str) -> list[str]:
    """The lines of ``text`` as a text editor numbers them (line ``n`` is ``text_lines(text)[n - 1]``)."""
    lines = LINE_BREAK.split(text)
    return lines[:-1] if lines and lines[-1] == "" else lines


def csv_table(text: str, source, what: str = "a CSV table"):
    """A CSV text read by pandas, and the file line of each row (header included, blank lines counted).

    Blank lines are dropped before pandas reads the text, so that row ``i`` is on line
    ``lines[i]`` as a text editor numbers it (pandas skips blank lines and would shift the count).

    Raises
    ------
    ValueError
        Naming ``source`` and saying it is not ``what``, for a text pandas cannot parse.
    """
    import io

    import pandas as pd

    numbered = [(n, line) for n, line in enumerate(text_lines(text), start=1) if line.strip()]
    try:
        table = pd.read_csv(io.StringIO("\n".join(line for _, line in numbered)))
    except (pd.errors.ParserError, pd.errors.EmptyDataError) as error:
        raise ValueError(f"{source}: not {what} ({str(error).splitlines()[0]})") from None
    lines = np.array([n for n, _ in numbered[1:]], dtype=int)
    if len(lines) != len(table):  # a quoted cell spanning lines: count rows instead
        lines = np.arange(len(table)) + 2
    return table, lines


def _read_lines(path) -> tuple[str, list[str]]:
    """The file's name and lines, without trailing blank lines (a BOM is dropped)."""
    lines = text_lines(read_text(path))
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
        raise InputError(
            "length_unit",
            "Tracker's exported tables do not record the length unit; pass "
            f"{_choices('length_unit', LENGTH_UNITS)} (the unit set in the Tracker project)",
            allowed=", ".join(LENGTH_UNITS), where=f"{source}: ", named=False,
        )  # fmt: skip
    factor = length_factor(length_unit, source, field="length_unit")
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
    raise InputError(
        "delimiter",
        f"no delimiter (tab, comma, semicolon, space, whitespace) splits {line[:60]!r} into Tracker "
        "column names; pass {remedy:delimiter} if the file has another (Tracker's custom delimiter)",
        allowed=", ".join(DELIMITER_NAMES), where=f"{source}: line 2: ", named=False,
    )  # fmt: skip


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
    seconds = time_factor(time_unit, frame_rate_hz, source, field="time_unit")
    if frame_rate_hz is not None and time_unit != "frames":
        raise _unused_rate(frame_rate_hz, f"{source}: ", f"column 't' is in {time_unit!r}")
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
        column_names={"t_s": "t", "x_m": "x", "y_m": "y"},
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
    ignored, unit_of_time = [], None
    for i, column in enumerate(header):
        match = PLAIN_COLUMN.match(column)
        if match is None:
            if extra_columns == "error":
                raise InputError(
                    "extra_columns",
                    f"{column!r} is not a track column (frame, t_s, t_ms, t, x_m, x_cm, x_mm, x, y_...); "
                    "pass {remedy:extra_columns=ignore} to skip it",
                    value=extra_columns, allowed="'error' or 'ignore'",
                    where=f"{source}: line 1, column {i + 1}: ", named=False,
                )  # fmt: skip
            ignored.append(column)
            continue
        unit = match.group("unit")
        if match.group("frame"):
            if unit:
                raise ValueError(f"{source}: line 1, column {i + 1}: {column!r}: a frame number has no unit")
            role, factor = "frame", 1.0
        elif match.group("time"):
            role = "t_s"
            unit_of_time, factor = _column_factor(source, column, unit, time_unit, "time_unit", frame_rate_hz)
        else:
            role = f"{match.group('axis')}_m"
            _, factor = _column_factor(source, column, unit, length_unit, "length_unit")
        if role in roles:
            raise ValueError(
                f"{source}: line 1: two columns give {role!r} ({header[roles[role][0]]!r}, {column!r})"
            )
        roles[role] = (i, factor)
    if frame_rate_hz is not None and "t_s" in roles and unit_of_time != "frames":
        times = f"column {header[roles['t_s'][0]]!r} is in {unit_of_time!r}"
        raise _unused_rate(frame_rate_hz, f"{source}: ", times)
    if "t_s" not in roles:
        if time_unit == "frames" and "frame" in roles:
            seconds = time_factor("frames", frame_rate_hz, f"{source}: column 'frame'")
            roles["t_s"] = (roles["frame"][0], seconds)
        else:
            raise InputError(
                "time_unit",
                "no time column; name one t_s, t_ms or t (with {remedy:time_unit=s|ms}), or pass "
                "{remedy:time_unit=frames} and {remedy:frame_rate_hz} to take the times from the frame "
                "column",
                value=time_unit, allowed="a time column, or 'frames' with a frame column",
                where=f"{source}: line 1: ", named=False,
            )  # fmt: skip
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
                problems[(row, role)] = repr(text) if text else "an empty cell"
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
        column_names={role: header[column] for role, (column, _) in roles.items()},
    )


def _column_factor(source, column, suffix, given, field, frame_rate_hz=None) -> tuple[str, float]:
    """The unit and SI factor of a time or length column: its suffix's unit or ``given``, which must agree.

    ``field`` is the caller's keyword (``time_unit``, ``length_unit``); an error about the unit
    given names it, with the remedy a token each interface spells (:mod:`ringwing.errors`).
    """
    if suffix and given and suffix != given:
        raise InputError(
            field, f"column {column!r} is in {suffix!r}, not {given!r}; leave the unit out or give "
            f"{{remedy:{field}={suffix}}}", value=given, allowed=repr(suffix), where=f"{source}: ",
        )  # fmt: skip
    time = field == "time_unit"
    units = TIME_UNITS if time else LENGTH_UNITS
    if suffix is None and given is None:
        names = "t_s / t_ms" if time else f"{column}_m / _cm / _mm"
        raise InputError(
            field, f"column {column!r} has no {'time' if time else 'length'} unit; pass "
            f"{_choices(field, units)} (or name it {names})", allowed=", ".join(units), where=f"{source}: ",
            named=False,
        )  # fmt: skip
    unit, by = (suffix, None) if suffix else (given, field)
    where = f"{source}: column {column!r}"
    if time:
        return unit, time_factor(unit, frame_rate_hz, where, field=by)
    return unit, length_factor(unit, where, field=by)


def _unused_rate(frame_rate_hz, where: str, times: str) -> InputError:
    """A frame rate given for times that are not frames: it would change nothing."""
    return InputError(
        "frame_rate_hz", f"{times}, not in frames: a frame rate changes nothing; leave it out",
        value=frame_rate_hz, allowed="only with times in frames", where=where,
    )  # fmt: skip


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


#: The keywords each kind of file takes in :func:`read_tracks`, and how a message names the kind.
FILE_OPTIONS = {
    "trk": ({"length_unit", "drop_invalid", "uncalibrated"}, "a Tracker project (.trk)"),
    "trz": ({"trk", "length_unit", "drop_invalid", "uncalibrated"}, "a Tracker zip (.trz)"),
    "table": ({"length_unit", "time_unit", "frame_rate_hz", "delimiter", "decimal", "drop_invalid"},
              "a Tracker table"),
    "csv": ({"name", "length_unit", "time_unit", "frame_rate_hz", "delimiter", "extra_columns",
             "drop_invalid"}, "a track CSV"),
}  # fmt: skip


def track_file_kind(path, delimiter: str | None = None) -> str:
    """Which reader :func:`read_tracks` gives ``path``: ``"trk"``, ``"trz"``, ``"csv"`` or ``"table"``."""
    path = Path(path)
    suffix = path.suffix.lower()
    if suffix == ".trk":
        return "trk"
    if suffix in (".trz", ".zip"):
        return "trz"
    first = read_text(path).split("\n", 1)[0]
    if _csv_delimiter(first, delimiter) is not None:
        return "csv"
    return "table"


def is_tracker_table(path, delimiter: str | None = None) -> bool:
    """Whether the file's second line is a column line of Tracker's table (split by ``delimiter``)."""
    lines = read_text(path).split("\n", 2)
    if len(lines) < 2:
        return False
    line = lines[1].rstrip("\r")
    for candidate in (delimiter,) if delimiter else (*DELIMITERS, WHITESPACE):
        cells = [c.strip() for c in _split(line, candidate)]
        if len(cells) >= 2 and all(c in TRACKER_COLUMNS for c in cells):
            return True
    return False


def _csv_delimiter(first: str, delimiter: str | None) -> str | None:
    """The delimiter that splits ``first`` into a header of a plain CSV track, or None.

    A header has no empty cell and at least two track columns (frame, t, x, y with their
    suffixes); other columns are :func:`read_csv_track`'s to refuse or skip.  A Tracker table's
    first line is its track names, one cell or names with empty cells between them.
    """
    for candidate in (delimiter,) if delimiter is not None else (",", WHITESPACE):
        cells = [c.strip() for c in _split(first.rstrip("\r"), candidate)]
        if all(cells) and sum(bool(PLAIN_COLUMN.match(c)) for c in cells) >= 2:
            return candidate
    return None


def read_tracks(path, **options) -> list[Track]:
    """Read every track of a file: ``.trk``, ``.trz``, a Tracker table or a plain CSV.

    ``options`` go to :func:`~ringwing.experiment.tracker.read_trk`,
    :func:`~ringwing.experiment.tracker.read_trz`, :func:`read_tracker_table` or
    :func:`read_csv_track` (:data:`FILE_OPTIONS`).  A text file whose first line is a header with
    track columns (split on commas, or else on runs of whitespace; see :func:`track_file_kind`) is
    a plain CSV; otherwise it is read as a Tracker table (track-name line first).

    Raises
    ------
    ~ringwing.errors.InputError
        About an option that the file's reader does not take (``time_unit`` for a ``.trk``).
    """
    from .tracker import read_trk, read_trz

    path = Path(path)
    kind = track_file_kind(path, options.get("delimiter"))
    accepted, what = FILE_OPTIONS[kind]
    for option in options:
        if option not in accepted:
            takers = [name for keywords, name in FILE_OPTIONS.values() if option in keywords]
            if not takers:
                raise TypeError(f"read_tracks() got an unexpected keyword argument {option!r}")
            raise InputError(option, f"does not apply to {what}; it is for {alternatives(takers)}",
                             value=options[option], allowed=", ".join(sorted(accepted)), where=f"{path}: ")
    if kind == "trk":
        return list(read_trk(path, **options).tracks)
    if kind == "trz":
        return list(read_trz(path, **options).tracks)
    if kind == "csv":
        first = read_text(path).split("\n", 1)[0]
        delimiter = _csv_delimiter(first, options.get("delimiter"))
        return [read_csv_track(path, **{**options, "delimiter": delimiter})]
    return read_tracker_table(path, **options)
