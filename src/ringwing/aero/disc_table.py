"""ringwing's own disc table: a flying disc's CL, CD and CM against the angle of attack, as CSV.

File format (``ringwing-disc-table``, version 1), in the style of the ring tables
(:mod:`ringwing.aero.table`): a header of comment lines ``# key: value``, then a CSV block::

    # format: ringwing-disc-table
    # format_version: 1
    # name: my-putter
    # diameter_m: 0.211
    # unit_alpha_deg: deg
    # unit_cl: 1 (on the planform area pi d^2/4)
    # unit_cd: 1 (on the planform area pi d^2/4)
    # unit_cm: 1 (on the planform area and the diameter; nose up positive)
    # provenance: wind-tunnel balance, 20 m/s, ...
    # mass_kg: 0.175                        (optional: Disc.from_csv's mass)
    # spin_inertia_kg_m2: 0.002352          (optional)
    # transverse_inertia_kg_m2: 0.001219    (optional)
    # rim_depth_m: 0.032                    (optional; 0.02 if absent)
    # interpolation: linear                 (optional: linear or pchip)
    alpha_deg,cl,cd,cm
    -90,0.0,1.1,0.0
    ...

``alpha_deg`` is the angle between the airspeed and the disc's plane (positive: the air meets its
underside), as shotshaper's ``alpha`` and Hummel's; ``cm`` is the pitching moment about the
centre over ``q S d`` (shotshaper's ``Cm``).  The angles must increase and cover -90 to 90 deg
(or the reader's ``extrapolate="clamp"`` holds the end values beyond).  A required key missing,
a unit other than these, a cell that is not a finite number, or angles out of order are
ValueErrors naming the file and the line.
"""

from __future__ import annotations

import math
import re
from pathlib import Path

import numpy as np

from ringwing.errors import InputError

FORMAT = "ringwing-disc-table"
FORMAT_VERSION = "1"
COLUMNS = ("alpha_deg", "cl", "cd", "cm")
#: Units written for (and required of) every column.
UNITS = {
    "unit_alpha_deg": "deg",
    "unit_cl": "1 (on the planform area pi d^2/4)",
    "unit_cd": "1 (on the planform area pi d^2/4)",
    "unit_cm": "1 (on the planform area and the diameter; nose up positive)",
}
REQUIRED_KEYS = ("format", "format_version", "name", "diameter_m", *UNITS, "provenance")
#: Optional keys with a number: what :meth:`ringwing.Disc.from_csv` takes from the file.
NUMBER_KEYS = ("diameter_m", "mass_kg", "spin_inertia_kg_m2", "transverse_inertia_kg_m2", "rim_depth_m")
_KEY_LINE = re.compile(r"^#\s*([A-Za-z_][A-Za-z0-9_]*)\s*:\s*(.*)$")


def read_disc_table(path) -> dict:
    """The header (``dict`` of str) and the columns (``alpha_deg``, ``cl``, ``cd``, ``cm``) of a disc table.

    Returns
    -------
    dict
        ``header`` (key -> text, numbers of :data:`NUMBER_KEYS` as floats) and one float array
        per column.

    Raises
    ------
    InputError
        Naming the file, the line and what is wrong.
    """
    path = Path(path)
    try:
        lines = path.read_text(encoding="utf-8-sig").split("\n")
    except FileNotFoundError:
        raise InputError("path", f"{str(path)!r} does not exist; give a disc table (.csv)") from None
    except UnicodeDecodeError:
        raise InputError("path", f"{path.name}: not UTF-8 text; a disc table is a CSV file") from None
    header, rows, column_line = {}, [], None
    for lineno, raw in enumerate(lines, start=1):
        line = raw.strip()
        if not line:
            continue
        if column_line is None:
            if line.startswith("#"):
                match = _KEY_LINE.match(line)
                if match:
                    key, value = match.group(1), match.group(2).strip()
                    header[key] = f"{header[key]}\n{value}" if key in header else value
                continue
            if tuple(c.strip() for c in line.split(",")) != COLUMNS:
                raise InputError(
                    "path", f"{path.name}:{lineno}: column header {line!r}; expected {','.join(COLUMNS)!r}"
                )
            column_line = lineno
            continue
        rows.append(_row(path, lineno, line, rows))
    _check_header(path, header)
    if column_line is None or len(rows) < 2:
        raise InputError("path", f"{path.name}: {len(rows)} data rows; a disc table needs at least 2 angles")
    data = np.array(rows, dtype=float)
    out = {"header": header}
    for i, name in enumerate(COLUMNS):
        out[name] = data[:, i]
    return out


def _row(path: Path, lineno: int, line: str, rows: list) -> list[float]:
    if line.startswith("#"):
        raise InputError("path", f"{path.name}:{lineno}: comment line inside the data block")
    cells = [c.strip() for c in line.split(",")]
    if len(cells) != len(COLUMNS):
        raise InputError(
            "path", f"{path.name}:{lineno}: {len(cells)} cells; {len(COLUMNS)} ({','.join(COLUMNS)}) expected"
        )
    row = []
    for column, cell in zip(COLUMNS, cells, strict=True):
        try:
            value = float(cell)
        except ValueError:
            shown = "an empty cell" if not cell else repr(cell[:60])
            raise InputError(
                "path", f"{path.name}:{lineno}: column {column!r}: non-numeric cell {shown}"
            ) from None
        if not math.isfinite(value):
            raise InputError(
                "path", f"{path.name}:{lineno}: column {column!r}: NaN or infinite value {cell!r}"
            )
        row.append(value)
    if rows and row[0] <= rows[-1][0]:
        raise InputError(
            "path", f"{path.name}:{lineno}: alpha_deg {row[0]:g} is not greater than the previous angle "
            f"{rows[-1][0]:g}; sorted angles are required",
        )  # fmt: skip
    return row


def _check_header(path: Path, header: dict) -> None:
    missing = [k for k in REQUIRED_KEYS if k not in header]
    if missing:
        raise InputError("path", f"{path.name}: the header lacks {', '.join(missing)} (# key: value lines)")
    if header["format"] != FORMAT or header["format_version"] != FORMAT_VERSION:
        raise InputError(
            "path", f"{path.name}: format {header['format']!r} version {header['format_version']!r}; this "
            f"reader takes {FORMAT!r} version {FORMAT_VERSION}",
        )  # fmt: skip
    for key, unit in UNITS.items():
        if header[key] != unit:
            raise InputError("path", f"{path.name}: {key} is {header[key]!r}; the format's unit is {unit!r}")
    for key in NUMBER_KEYS:
        if key in header:
            try:
                header[key] = float(header[key])
            except ValueError:
                raise InputError("path", f"{path.name}: {key} {header[key]!r} is not a number") from None
            if not (math.isfinite(header[key]) and header[key] > 0.0):
                raise InputError("path", f"{path.name}: {key} {header[key]!r} must be a finite number > 0")


def write_disc_table(path, alpha_deg, cl, cd, cm, *, name: str, diameter: float, provenance: str, **numbers):
    """Write a disc table (the module's format); ``numbers`` are optional keys of :data:`NUMBER_KEYS`.

    The file is written whole or not at all (a temporary file renamed over ``path``).
    """
    from ringwing._io import atomic_path

    unknown = sorted(set(numbers) - set(NUMBER_KEYS))
    if unknown:
        raise InputError(unknown[0], f"is not a disc table key; allowed: {', '.join(NUMBER_KEYS[1:])}")
    header = {
        "format": FORMAT,
        "format_version": FORMAT_VERSION,
        "name": name,
        "diameter_m": repr(float(diameter)),
    }
    header.update(UNITS)
    header.update({k: repr(float(v)) for k, v in numbers.items()})
    lines = [f"# {k}: {v}" for k, v in header.items()]
    lines += [f"# provenance: {part}" for part in str(provenance).split("\n")]
    lines.append(",".join(COLUMNS))
    columns = [np.asarray(c, dtype=float) for c in (alpha_deg, cl, cd, cm)]
    lines += [",".join(repr(float(v)) for v in row) for row in zip(*columns, strict=True)]
    with atomic_path(Path(path)) as temporary:
        Path(temporary).write_text("\n".join(lines) + "\n", encoding="utf-8")
    return Path(path)


__all__ = ["COLUMNS", "FORMAT", "FORMAT_VERSION", "NUMBER_KEYS", "read_disc_table", "write_disc_table"]
