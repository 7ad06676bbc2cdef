"""Tabulated aerodynamic data (CFD results) interpolated by cubic splines.

The paper interpolates its CFD results with cubic splines in MATLAB
(caption of fig:results); MATLAB's ``spline`` uses not-a-knot end
conditions, and so does :class:`AeroTable` (``scipy.interpolate.CubicSpline``
with ``bc_type="not-a-knot"``) over the angle of attack in radians.

File format (version 1)
-----------------------
A header of comment lines ``# key: value`` followed by a CSV block::

    # format_version: 1
    # name: k-omega-sst
    # ...
    aoa_deg,cl,cd,cop_fraction
    0,0,0.03976,0.1972
    ...

Required keys are listed in :data:`REQUIRED_KEYS`.  A key may be repeated to
continue a multi-line value (``provenance``).  ``#`` lines that are not of
the form ``key: value`` are free comments.  Angles are in degrees in the
file only; ``cop_fraction`` is the centre of pressure as a fraction of
``reference_length_m`` behind the leading edge.
"""

from __future__ import annotations

import hashlib
import math
import os
import re
import warnings
from pathlib import Path

import numpy as np

from ringwing import _validation as check
from ringwing._validation import show
from ringwing.core.aerokernel import SPIN_CD, SPIN_CL, SPIN_COP
from ringwing.errors import InputError

from .base import NU_AIR, AeroModel

#: Precomputed spline coefficients of the shipped tables, by data digest.
SPLINE_DIR = Path(__file__).resolve().parent / "data" / "splines"

FORMAT_VERSION = "1"
COLUMNS = ("aoa_deg", "cl", "cd", "cop_fraction")
#: Units written for (and required of) every column.
UNITS = {
    "unit_aoa_deg": "deg",
    "unit_cl": "1 (on reference_area_m2)",
    "unit_cd": "1 (on reference_area_m2)",
    "unit_cop_fraction": "1 (fraction of reference_length_m behind the leading edge)",
    "unit_spin": "rad/s",
}
REQUIRED_KEYS = (
    "format_version",
    "name",
    *UNITS,
    "reference_area_m2",
    "reference_length_m",
    "reynolds_number",
    "reference_velocity_m_s",
    "turbulence_model",
    "provenance",
    "spin_poly_cl",
    "spin_poly_cd",
    "spin_poly_cop",
)
_SPIN_KEYS = {"spin_poly_cl": SPIN_CL, "spin_poly_cd": SPIN_CD, "spin_poly_cop": SPIN_COP}
_KEY_LINE = re.compile(r"^#\s*([A-Za-z_][A-Za-z0-9_]*)\s*:\s?(.*)$")
#: Angles of attack a table for flight must cover (rad): 0 to 90 deg.
FLIGHT_RANGE = (0.0, math.pi / 2)
_TOL = 1e-9
EXTRAPOLATE = ("error", "clamp")
#: Largest table file :meth:`AeroTable.load` reads, bytes: a larger file is refused before it is
#: read.  1,000,000 rows written by :meth:`AeroTable.save` take about 50 MB and load with their
#: kernel in 0.7-1.7 s (benchmarks/kernel.py); the limit leaves room for 2,000,000 such rows.
MAX_FILE_BYTES = 100_000_000
#: Most rows of a table (from a file or from arrays): its kernel takes about 200 bytes a row
#: (mirrored past 90 deg) and about half a second per million rows to make.
MAX_ROWS = 2_000_000
#: Tables with more rows than this never have stored spline coefficients (the shipped ones have
#: about a hundred): their digest is not computed to look them up.
STORED_SPLINE_MAX_ROWS = 10_000


def _check_column(field: str, values, n: int | None = None) -> np.ndarray:
    try:
        array = np.asarray(values, dtype=np.float64)
    except (TypeError, ValueError):
        raise ValueError(f"{field}: {show(values)} is not allowed; an array of numbers is required") from None
    if array.ndim != 1 or array.size < 2:
        raise ValueError(
            f"{field}: shape {array.shape} is not allowed; a 1-D array of >= 2 values is required"
        )
    if array.size > MAX_ROWS:
        raise ValueError(f"{field}: {array.size} values; a table has at most {MAX_ROWS} rows (docs/aero.md)")
    if n is not None and array.size != n:
        raise ValueError(f"{field}: {array.size} values; the same number as aoa ({n}) is required")
    bad = ~np.isfinite(array)
    if np.any(bad):
        i = int(np.argmax(bad))
        raise ValueError(f"{field}[{i}]: {show(array[i])} is not allowed; finite numbers are required")
    return array


_HEADER_FIELDS = {
    "name": "name",
    "reference_area": "reference_area_m2",
    "reference_length": "reference_length_m",
    "spin_poly": "spin_poly_cl",
}


def _error_line(message: str, header_line: dict, row_lines) -> int:
    """Line of the file that a constructor error ``message`` ("field[i]: ...") refers to.

    ``row_lines()`` gives the line number of every data row (computed only here, on an error).
    """
    field = message.split(":", 1)[0]
    base, _, index = field.partition("[")
    if base in _HEADER_FIELDS and _HEADER_FIELDS[base] in header_line:
        return header_line[_HEADER_FIELDS[base]]
    lines = row_lines()
    if index.rstrip("]").isdigit() and int(index.rstrip("]")) < len(lines):
        return lines[int(index.rstrip("]"))]
    return lines[0]


def _check_size(path: Path) -> None:
    """Refuse a missing file, or one above :data:`MAX_FILE_BYTES` before anything reads it."""
    try:
        size = path.stat().st_size
    except OSError as exc:
        raise ValueError(
            f"{path}: cannot be read ({exc.strerror or exc}); an aero table is a CSV file"
        ) from None
    if not path.is_file():
        raise ValueError(f"{path}: not a file; an aero table is a CSV file (docs/aero.md)")
    if size > MAX_FILE_BYTES:
        raise ValueError(
            f"{path}: {size} bytes is more than the {MAX_FILE_BYTES} bytes an aero table may have "
            f"(about {MAX_ROWS} rows; docs/aero.md)"
        )


def _read_text(path: Path) -> str:
    """The whole file as text (UTF-8 with or without a byte-order mark, universal newlines).

    Only the paths that report an error read the whole text: a good file is read in pieces.
    """
    raw = path.read_bytes()
    try:
        text = raw.decode("utf-8-sig")  # a byte-order mark (spreadsheet exports) is not part of the text
    except UnicodeDecodeError as exc:
        raise ValueError(
            f"{path}: the file is not a UTF-8 text file (byte 0x{raw[exc.start]:02x} at offset "
            f"{exc.start}); an aero table is a CSV text file (docs/aero.md)"
        ) from None
    return text.replace("\r\n", "\n").replace("\r", "\n")


def _not_text(path: Path) -> ValueError:
    """The error for a file that does not decode as UTF-8 (with the offset of the first bad byte)."""
    try:
        _read_text(path)
    except ValueError as exc:
        return exc
    return ValueError(f"{path}: the file is not a UTF-8 text file")


def _line_count(path: Path) -> int:
    """Number of lines of the file (for messages about its end)."""
    text = _read_text(path)
    return text.count("\n") + (0 if text.endswith("\n") or not text else 1)


def _header(path: Path):
    """Header keys, their lines, and the line of the column header (None if there is none).

    Reads the file line by line up to the column header only.
    """
    header: dict[str, str] = {}
    header_line: dict[str, int] = {}
    try:
        with path.open(encoding="utf-8-sig", newline=None) as lines:
            for lineno, raw in enumerate(lines, start=1):
                line = raw.strip()
                if not line:
                    continue
                if line.startswith("#"):
                    match = _KEY_LINE.match(line)
                    if match:
                        key, value = match.group(1), match.group(2).rstrip()
                        header[key] = f"{header[key]}\n{value}" if key in header else value
                        header_line.setdefault(key, lineno)
                    continue
                if tuple(c.strip() for c in line.split(",")) != COLUMNS:
                    raise ValueError(
                        f"{path}:{lineno}: column header {line!r}; expected {','.join(COLUMNS)!r}"
                    )
                return header, header_line, lineno
    except UnicodeDecodeError:
        raise _not_text(path) from None
    return header, header_line, None


def _rows_line_by_line(path: Path, column_line: int) -> np.ndarray:
    """The data rows parsed one line at a time, raising the precise error of the first bad line.

    Used where the fast parse (:func:`_rows`) finds a problem: this is the path that names it.
    """
    lines = _read_text(path).split("\n")
    rows = []
    for lineno, raw in enumerate(lines[column_line:], start=column_line + 1):
        line = raw.strip()
        if not line:
            continue
        if line.startswith("#"):
            raise ValueError(f"{path}:{lineno}: comment line inside the data block")
        cells = [c.strip() for c in line.split(",")]
        if len(cells) != len(COLUMNS):
            raise ValueError(
                f"{path}:{lineno}: {len(cells)} columns; {len(COLUMNS)} ({','.join(COLUMNS)}) expected"
            )
        row = []
        for column, cell in zip(COLUMNS, cells, strict=True):
            try:
                value = float(cell)
            except ValueError:
                shown = "an empty cell" if not cell else repr(cell[:60])
                raise ValueError(f"{path}:{lineno}: column {column!r}: non-numeric cell {shown}") from None
            if not math.isfinite(value):
                raise ValueError(f"{path}:{lineno}: column {column!r}: NaN or infinite value {cell!r}")
            row.append(value)
        if rows and row[0] <= rows[-1][0]:
            raise ValueError(
                f"{path}:{lineno}: aoa_deg {show(row[0])} is not greater than the previous angle"
            )
        rows.append(row)
    return np.array(rows, dtype=np.float64).reshape(-1, len(COLUMNS))


def _rows(path: Path, column_line: int) -> np.ndarray:
    """The data rows ``(n, 4)`` after the column header on line ``column_line``.

    numpy's C parser reads them from the file and every row is checked at once; a block that does
    not parse or check so is parsed again line by line, which raises the error with its line (the
    fast parse of 1,000,000 rows takes about 0.4 s, the line-by-line one about 8 s).
    """
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("error")  # numpy warns about an empty block: that is not a table
            data = np.loadtxt(
                path,
                delimiter=",",
                dtype=np.float64,
                ndmin=2,
                comments=None,
                skiprows=column_line,
                encoding="utf-8-sig",
            )
    except (ValueError, UserWarning):  # UnicodeDecodeError is a ValueError
        data = None
    good = (
        data is not None
        and data.shape[1] == len(COLUMNS)
        and bool(np.isfinite(data).all())
        and bool(np.all(np.diff(data[:, 0]) > 0))
    )
    return data if good else _rows_line_by_line(path, column_line)


def _row_lines(path: Path, column_line: int) -> list[int]:
    """Line number of every data row (blank lines do not count as rows)."""
    lines = _read_text(path).split("\n")
    return [k for k, line in enumerate(lines[column_line:], start=column_line + 1) if line.strip()]


class AeroTable(AeroModel):
    """Aerodynamic coefficients tabulated against the angle of attack.

    Parameters
    ----------
    aoa : array_like
        Angles of attack (rad), strictly increasing, within 0 to pi/2.
    cl, cd : array_like
        Lift and drag coefficients on ``reference_area`` (``cd >= 0``).
    cop_fraction : array_like
        Centre of pressure as a fraction of ``reference_length`` behind the
        leading edge, within 0 to 1.
    name : str
        Identifier of the table.
    reference_area : float
        Reference area (m^2) of the coefficients.
    reference_length : float
        Reference length (m): the mean chord.
    reynolds_number, reference_velocity : float, optional
        Conditions of the data: the Reynolds number (dimensionless) and the
        velocity, m/s (metadata; the coefficients are used at every speed, as in
        the paper).
    turbulence_model : str, optional
        Turbulence model of the CFD (metadata).
    provenance : str, optional
        Where the numbers come from (multi-line allowed).
    spin_poly : array_like, shape (3, 4), optional
        Multiplicative spin corrections (see :mod:`ringwing.aero.base`): per row (C_L, C_D, COP)
        the coefficients c0..c3 of a dimensionless factor ``c0 + c1 w + c2 w^2 + c3 w^3`` in the
        spin rate ``w`` (rad/s).
    extrapolate : {"error", "clamp"}, optional
        What :meth:`kernel` does if the table does not cover 0 to 90 deg:
        raise a :class:`ValueError` (default) or extend the end values as
        constants to 0 and 90 deg (explicit opt-in).
    metadata : dict, optional
        Further ``key: value`` header entries kept and written back.
    """

    #: Tables covering 0-90 deg continue past 90 deg by front-back symmetry
    #: (:func:`ringwing.core.aerokernel.mirror_beyond_90`); set ``"stop"`` to end
    #: such flights instead.
    beyond_90 = "mirror"

    def __init__(
        self,
        aoa,
        cl,
        cd,
        cop_fraction,
        *,
        name: str,
        reference_area,
        reference_length,
        reynolds_number=float("nan"),
        reference_velocity=float("nan"),
        turbulence_model: str = "",
        provenance: str = "",
        spin_poly=None,
        extrapolate: str = "error",
        metadata: dict | None = None,
        laminar_drag: float = 0.0,
    ):
        aoa = _check_column("aoa", aoa)
        n = aoa.size
        cl = _check_column("cl", cl, n)
        cd = _check_column("cd", cd, n)
        cop_fraction = _check_column("cop_fraction", cop_fraction, n)
        if np.any(np.diff(aoa) <= 0):
            i = int(np.argmax(np.diff(aoa) <= 0)) + 1
            raise ValueError(
                f"aoa[{i}]: {show(aoa[i])} rad is not allowed; strictly increasing angles are required"
            )
        lo, hi = FLIGHT_RANGE
        if aoa[0] < lo - _TOL or aoa[-1] > hi + _TOL:
            raise ValueError(
                f"aoa: range {show(aoa[0])} to {show(aoa[-1])} rad is not allowed; "
                "angles within 0 to pi/2 are required"
            )
        if np.any(cd < 0):
            i = int(np.argmax(cd < 0))
            raise ValueError(f"cd[{i}]: {show(cd[i])} is not allowed; drag coefficients >= 0 are required")
        if np.any((cop_fraction < 0) | (cop_fraction > 1)):
            i = int(np.argmax((cop_fraction < 0) | (cop_fraction > 1)))
            raise ValueError(f"cop_fraction[{i}]: {show(cop_fraction[i])} is not allowed; 0 to 1 is required")
        if extrapolate not in EXTRAPOLATE:
            raise InputError(
                "extrapolate", f"{extrapolate!r} is not allowed; one of {EXTRAPOLATE} is required"
            )
        self.extrapolate = extrapolate
        covers = aoa[0] <= lo + _TOL and aoa[-1] >= hi - _TOL
        super().__init__(
            name,
            reference_area,
            reference_length,
            spin_poly=spin_poly,
            aoa_max=hi if (extrapolate == "clamp" or covers) else float(aoa[-1]),
        )
        self.aoa = aoa
        self.aoa_deg = np.rad2deg(aoa)
        self.cl_values, self.cd_values, self.cop_fraction_values = cl, cd, cop_fraction
        self.reynolds_number = float(reynolds_number)
        self.reference_velocity = float(reference_velocity)
        self.turbulence_model = str(turbulence_model)
        self.provenance = str(provenance)
        self.metadata = dict(metadata or {})
        if "spin_correction_max_hz" in self.metadata:
            limit = check.positive("spin_correction_max_hz", float(self.metadata["spin_correction_max_hz"]))
            self.spin_max = 2 * math.pi * limit
        laminar_drag = float(laminar_drag)
        if laminar_drag != 0.0 and not (
            0.0 < laminar_drag <= float(np.min(cd)) and math.isfinite(self.reynolds_number)
        ):
            raise ValueError(
                f"laminar_drag: {show(laminar_drag)} is not allowed; 0 to the smallest drag coefficient "
                f"({show(float(np.min(cd)))}), with a finite reynolds_number, is required"
            )
        self.laminar_drag = laminar_drag
        self._splines = None
        self._coefficients = None

    # -- the Reynolds-number dependence of a family member (ringwing.aero.family) ------------------
    @property
    def cd_viscous_coef(self) -> float:
        """Coefficient of ``sqrt(nu / v)`` of the laminar part (0 for a shipped table).

        A table's drag holds at its :attr:`reynolds_number`; with ``laminar_drag = a`` the part
        ``a`` of it follows Blasius' laminar flat plate, ``a sqrt(Re_table / Re)`` with ``Re = v l
        / nu`` (Schlichting, eq. 2.9; ringwing.aero.solver.viscous), so the kernel's drag is
        ``cd - a + c sqrt(nu / v)`` with ``c = a sqrt(Re_table / l)``, ``l`` the reference length
        flown (a ring of other size: its own Reynolds number).
        """
        if self.laminar_drag == 0.0:
            return 0.0
        return self.laminar_drag * math.sqrt(self.reynolds_number / self.reference_length)

    def cd(self, aoa, speed=None, spin=0.0, nu=NU_AIR):
        """Drag coefficient (:meth:`AeroModel.cd`): the data at the table's Reynolds number, or at ``speed``.

        Without ``speed`` (or without a laminar part) the table's own numbers; with ``speed`` and
        ``laminar_drag`` the laminar part is moved to that speed's Reynolds number.
        """
        if speed is None or self.laminar_drag == 0.0:
            return super().cd(aoa, None, spin, nu)
        moved = super().cd(aoa, speed, spin, nu)
        return moved - self.laminar_drag * self._spin_factor(SPIN_CD, spin)

    # -- interpolation ------------------------------------------------------------------
    @property
    def covers_flight_range(self) -> bool:
        """True if the data span 0 to 90 deg (no extrapolation needed)."""
        return bool(self.aoa[0] <= FLIGHT_RANGE[0] + _TOL and self.aoa[-1] >= FLIGHT_RANGE[1] - _TOL)

    def _spline(self, i: int):
        if self._splines is None:
            from scipy.interpolate import CubicSpline

            self._splines = tuple(
                CubicSpline(self.aoa, y, bc_type="not-a-knot", extrapolate=False)
                for y in (self.cl_values, self.cd_values, self.cop_fraction_values)
            )
        return self._splines[i]

    def data_digest(self) -> str:
        """SHA-256 of the tabulated numbers (AoA, CL, CD, COP fraction) as float64."""
        data = np.stack([self.aoa, self.cl_values, self.cd_values, self.cop_fraction_values])
        return hashlib.sha256(np.ascontiguousarray(data, dtype="<f8").tobytes()).hexdigest()

    def spline_coefficients(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """PPoly coefficients ``(4, m)`` of the CL, CD and COP-fraction splines.

        For the shipped tables they are read from ``data/splines/<digest>.npz``,
        written by ``python -m ringwing.aero.reconstruction`` with the same
        :class:`scipy.interpolate.CubicSpline` and checked by the tests: this
        keeps scipy.interpolate (about 0.4 s to import) out of a command-line
        flight.  Any other table computes them here.
        """
        if self._coefficients is None:
            # a large table has no stored coefficients: do not hash its rows to look for them
            small = self.aoa.size <= STORED_SPLINE_MAX_ROWS
            cached = SPLINE_DIR / f"{self.data_digest()}.npz" if small else None
            if cached is not None and cached.is_file():
                with np.load(cached) as stored:
                    self._coefficients = (stored["cl"], stored["cd"], stored["cop_fraction"])
            else:
                # CubicSpline's coefficients are C-contiguous float64 already: no copy
                self._coefficients = tuple(
                    np.ascontiguousarray(self._spline(i).c, dtype=np.float64) for i in range(3)
                )
        return self._coefficients

    def save_spline_coefficients(self, directory=None) -> Path:
        """Write :meth:`spline_coefficients` (computed with scipy) to ``directory/<digest>.npz``."""
        directory = SPLINE_DIR if directory is None else Path(directory)
        directory.mkdir(parents=True, exist_ok=True)
        coefs = [np.array(self._spline(i).c, dtype=np.float64) for i in range(3)]
        path = directory / f"{self.data_digest()}.npz"
        np.savez(path, cl=coefs[0], cd=coefs[1], cop_fraction=coefs[2])
        return path

    def _check_aoa(self, aoa) -> np.ndarray:
        a = super()._check_aoa(aoa)
        if self.extrapolate == "clamp":
            return np.clip(a, self.aoa[0], self.aoa[-1])
        if np.any(a < self.aoa[0] - 1e-12):
            raise InputError(
                "aoa",
                f"{show(aoa)} rad is below the table {self.name!r}, which starts at "
                f"{show(self.aoa[0])} rad; load it with {{remedy:clamp}} to extend it",
                value=aoa,
            )
        return np.clip(a, self.aoa[0], self.aoa[-1])

    def _cl(self, aoa):
        return self._spline(0)(aoa)

    def _cd(self, aoa):
        return self._spline(1)(aoa)

    def _cop_m(self, aoa):
        return self._spline(2)(aoa) * self.reference_length

    def _pieces(self):
        if not self.covers_flight_range and self.extrapolate != "clamp":
            raise InputError(
                "table",
                f"{self.name!r} covers {self.aoa_deg[0]:g} to {self.aoa_deg[-1]:g} deg, but flight needs "
                "0 to 90 deg; extend the data or load it with {remedy:clamp} (constant extension)",
            )
        breaks = self.aoa  # the spline's knots are the data points (make_kernel copies what it keeps)
        cl, cd, cop_fraction = self.spline_coefficients()
        if self.laminar_drag != 0.0:  # the laminar part goes to the kernel's sqrt(nu / v) term
            cd = cd.copy()
            cd[3] -= self.laminar_drag
        coefs = [cl, cd, cop_fraction * self.reference_length]  # COP fraction -> metres
        lo, hi = FLIGHT_RANGE
        if breaks[0] > lo + _TOL:  # constant piece down to 0 deg
            breaks = np.concatenate(([lo], breaks))
            coefs = [np.hstack((self._constant_piece(c, 0), c)) for c in coefs]
        if breaks[-1] < hi - _TOL:  # constant piece up to 90 deg
            # the spline passes through the data: its end values are the last row
            ends = [
                self.cl_values[-1],
                self.cd_values[-1],
                self.cop_fraction_values[-1] * self.reference_length,
            ]
            breaks = np.concatenate((breaks, [hi]))
            coefs = [
                np.hstack((c, [[0.0], [0.0], [0.0], [float(e)]])) for c, e in zip(coefs, ends, strict=True)
            ]
        return breaks, coefs[0], coefs[1], coefs[2]

    @staticmethod
    def _constant_piece(coef: np.ndarray, column: int) -> np.ndarray:
        piece = np.zeros((4, 1))
        piece[3, 0] = coef[3, column]  # value at the first break
        return piece

    # -- I/O ----------------------------------------------------------------------------
    @classmethod
    def load(cls, path, *, extrapolate: str = "error") -> AeroTable:
        """Read a table from a CSV file (format version 1, see the module docstring).

        The file must be UTF-8 text (a byte-order mark is accepted) of at most
        :data:`MAX_FILE_BYTES` bytes, refused before it is read; the data
        block is parsed by numpy at once (1,000,000 rows in about 0.4 s) and
        only a block with a problem is parsed again line by line to name it.

        Raises
        ------
        ValueError
            For a missing, malformed, binary or too large file, naming the
            file (and the line number).
        """
        path = Path(path)
        _check_size(path)
        header, header_line, column_line = _header(path)
        if column_line is None:
            raise ValueError(f"{path}:{_line_count(path)}: no column header {','.join(COLUMNS)!r} found")
        data = _rows(path, column_line)
        missing = [k for k in REQUIRED_KEYS if k not in header]
        if missing:
            raise ValueError(f"{path}:1: missing header key(s) {', '.join(missing)}")
        if len(data) < 2:
            raise ValueError(
                f"{path}:{_line_count(path)}: at least two data rows are required, found {len(data)}"
            )

        def fail(key: str, message: str):
            raise ValueError(f"{path}:{header_line[key]}: {key}: {message}")

        if header["format_version"].strip() != FORMAT_VERSION:
            fail(
                "format_version",
                f"{header['format_version']!r} is not supported; {FORMAT_VERSION!r} is required",
            )
        if header["unit_aoa_deg"].strip() != "deg":
            fail("unit_aoa_deg", f"{header['unit_aoa_deg']!r} is not allowed; 'deg' is required")
        if header["unit_spin"].strip() != "rad/s":
            fail("unit_spin", f"{header['unit_spin']!r} is not allowed; 'rad/s' is required")
        numbers = {}
        for key in ("reference_area_m2", "reference_length_m", "reynolds_number", "reference_velocity_m_s"):
            try:
                numbers[key] = float(header[key])
            except ValueError:
                fail(key, f"{header[key]!r} is not a number")
        spin = np.zeros((3, 4))
        for key, row_index in _SPIN_KEYS.items():
            try:
                values = [float(x) for x in header[key].split()]
            except ValueError:
                fail(key, f"{header[key]!r}: four numbers c0 c1 c2 c3 are required")
            if len(values) != 4:
                fail(key, f"{header[key]!r}: four numbers c0 c1 c2 c3 are required")
            spin[row_index] = values
        known = set(REQUIRED_KEYS)
        try:
            return cls(
                np.deg2rad(data[:, 0]),
                data[:, 1],
                data[:, 2],
                data[:, 3],
                name=header["name"].strip(),
                reference_area=numbers["reference_area_m2"],
                reference_length=numbers["reference_length_m"],
                reynolds_number=numbers["reynolds_number"],
                reference_velocity=numbers["reference_velocity_m_s"],
                turbulence_model=header["turbulence_model"].strip(),
                provenance=header["provenance"],
                spin_poly=spin,
                extrapolate=extrapolate,
                metadata={k: v for k, v in header.items() if k not in known},
            )
        except ValueError as exc:
            line = _error_line(str(exc), header_line, lambda: _row_lines(path, column_line))
            raise ValueError(f"{path}:{line}: {exc}") from None

    def to_csv_text(self) -> str:
        """The table in the CSV format of :meth:`load` (deterministic text)."""

        def num(x: float) -> str:
            return f"{float(x):.10g}"

        out = [f"# format_version: {FORMAT_VERSION}", f"# name: {self.name}"]
        out += [f"# {k}: {v}" for k, v in UNITS.items()]
        out += [
            f"# reference_area_m2: {num(self.reference_area)}",
            f"# reference_length_m: {num(self.reference_length)}",
            f"# reynolds_number: {num(self.reynolds_number)}",
            f"# reference_velocity_m_s: {num(self.reference_velocity)}",
            f"# turbulence_model: {self.turbulence_model}",
        ]
        for key, row in _SPIN_KEYS.items():
            out.append(f"# {key}: " + " ".join(f"{c:.10g}" for c in self.spin_poly[row]))
        out += [f"# {k}: {line}" for k, v in self.metadata.items() for line in str(v).split("\n")]
        out += [f"# provenance: {line}" for line in (self.provenance or "-").split("\n")]
        out.append(",".join(COLUMNS))
        for row in zip(self.aoa_deg, self.cl_values, self.cd_values, self.cop_fraction_values, strict=True):
            out.append(",".join(num(x) for x in row))
        return "\n".join(out) + "\n"

    def save(self, path) -> Path:
        """Write the table to ``path`` (see :meth:`to_csv_text`); return the path."""
        if self.laminar_drag != 0.0:
            raise ValueError(
                f"{self.name!r}: a table with a laminar (Reynolds-dependent) drag part is a family member, "
                "not written as a file (the format has no field for it)"
            )
        path = Path(os.fspath(path))
        path.write_text(self.to_csv_text(), encoding="utf-8")
        return path


def write_table_files(tables: dict, files: dict, directory) -> list[Path]:
    """Write shipped tables and their precomputed spline coefficients; return the paths.

    Parameters
    ----------
    tables : dict
        Versioned name -> :class:`AeroTable`.
    files : dict
        Versioned name -> CSV file name inside ``directory``.
    directory : path
        Where the CSV files go; the coefficients go to its ``splines`` folder.
    """
    directory = Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    paths = []
    for name, table in tables.items():
        paths.append(table.save(directory / files[name]))
        # the coefficients of the reloaded file (the CSV rounds the numbers)
        paths.append(AeroTable.load(paths[-1]).save_spline_coefficients(directory / "splines"))
    return paths


def rebuild_main(write_tables, what: str, argv=None) -> int:
    """``python -m ringwing.aero.reconstruction[_v1] --out DIR``: write the rebuilt tables where asked.

    The folder is required: an installed package's data folder is not a place to write into
    (the shipped tables of a clone are rebuilt with ``--out src/ringwing/aero/data``).
    """
    import argparse

    parser = argparse.ArgumentParser(description=f"Rebuild {what} and write them as CSV files.")
    parser.add_argument(
        "--out", required=True, metavar="DIR", help="folder to write the tables into (made if missing)"
    )
    args = parser.parse_args(argv)
    out = Path(args.out)
    if out.exists() and not out.is_dir():
        parser.error(f"--out: {args.out!r} is a file, not a folder")
    out.mkdir(parents=True, exist_ok=True)
    for path in write_tables(out):
        print(f"wrote {path}")
    return 0
