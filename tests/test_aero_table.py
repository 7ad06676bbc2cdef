"""AeroTable: not-a-knot splines, CSV format, malformed files, coverage, kernel equivalence."""

import math
import re

import numpy as np
import pytest
from scipy.interpolate import CubicSpline, PPoly

from ringwing.aero import AeroTable, get_model
from ringwing.aero.registry import DATA_DIR, TABLES


def small_table(deg=(0.0, 5.0, 10.0, 20.0), **kwargs):
    deg = np.asarray(deg, dtype=float)
    a = np.deg2rad(deg)
    options = dict(
        name="test",
        reference_area=5.2865e-3,
        reference_length=0.0545,
        reynolds_number=6.24e4,
        reference_velocity=17.35,
        turbulence_model="none",
        provenance="line one\n  line two",
    )
    options.update(kwargs)
    return AeroTable(a, 4.4 * a, 0.04 + 0.3 * a**2, 0.2 + 0.1 * a, **options)


def test_spline_is_scipy_not_a_knot_in_radians():
    # fig:results caption: cubic-spline interpolation (MATLAB spline = not-a-knot).
    t = get_model("k-omega-sst")
    ref = CubicSpline(np.deg2rad(t.aoa_deg), t.cd_values, bc_type="not-a-knot")
    a = np.linspace(0, math.pi / 2, 777)
    np.testing.assert_allclose(t.cd(a), ref(a), rtol=1e-14)


def test_csv_round_trip(tmp_path):
    table = small_table(
        deg=np.linspace(0, 90, 7), spin_poly=[[1, 0, 1e-7, 0], [1, 1e-6, 0, 0], [1, 0, 0, 1e-9]]
    )
    path = table.save(tmp_path / "t.csv")
    back = AeroTable.load(path)
    for attr in ("aoa", "cl_values", "cd_values", "cop_fraction_values", "spin_poly"):
        np.testing.assert_allclose(getattr(back, attr), getattr(table, attr), rtol=1e-9)
    assert back.provenance == "line one\n  line two"
    assert (back.reference_area, back.reference_length, back.reynolds_number) == (5.2865e-3, 0.0545, 6.24e4)
    assert back.to_csv_text() == table.to_csv_text()


@pytest.mark.parametrize("name", list(TABLES))
def test_shipped_files_round_trip_exactly(name):
    path = DATA_DIR / TABLES[name]
    assert AeroTable.load(path).to_csv_text() == path.read_text(encoding="utf-8")


def _lines(tmp_path):
    text = small_table(deg=np.linspace(0, 90, 7)).to_csv_text()
    return text.splitlines()


def _data_start(lines):
    return lines.index("aoa_deg,cl,cd,cop_fraction")  # 0-based index of the column header


@pytest.mark.parametrize(
    "kind, expected",
    [
        ("non-numeric", "non-numeric"),
        ("columns", "columns"),
        ("non-increasing", "not greater"),
        ("nan", "NaN"),
        ("negative-cd", "cd"),
    ],
)
def test_malformed_data_names_file_and_line(tmp_path, kind, expected):
    lines = _lines(tmp_path)
    i = _data_start(lines) + 3  # third data row
    cells = lines[i].split(",")
    if kind == "non-numeric":
        cells[1] = "abc"
    elif kind == "columns":
        cells = cells[:3]
    elif kind == "non-increasing":
        cells[0] = "0"
    elif kind == "nan":
        cells[2] = "nan"
    else:
        cells[2] = "-0.1"
    lines[i] = ",".join(cells)
    path = tmp_path / f"bad_{kind}.csv"
    path.write_text("\n".join(lines) + "\n")
    with pytest.raises(ValueError) as info:
        AeroTable.load(path)
    message = str(info.value)
    assert f"{path}:{i + 1}:" in message and expected in message


def test_missing_key_and_bad_header_value(tmp_path):
    lines = _lines(tmp_path)
    path = tmp_path / "nokey.csv"
    path.write_text("\n".join(x for x in lines if not x.startswith("# reference_area_m2")) + "\n")
    with pytest.raises(ValueError, match=re.escape(f"{path}:1: missing header key(s) reference_area_m2")):
        AeroTable.load(path)
    i = next(n for n, x in enumerate(lines) if x.startswith("# reference_area_m2"))
    for value, expected in (("-1", "reference_area"), ("x", "not a number")):
        lines[i] = f"# reference_area_m2: {value}"
        path = tmp_path / "badarea.csv"
        path.write_text("\n".join(lines) + "\n")
        with pytest.raises(ValueError, match=re.escape(f"{path}:{i + 1}:") + ".*" + expected):
            AeroTable.load(path)


def test_coverage_error_and_clamp():
    table = small_table()  # 0 to 20 deg
    with pytest.raises(ValueError, match=r"covers 0 to 20 deg.*0 to 90 deg.*clamp"):
        table.kernel()
    with pytest.raises(ValueError, match="outside"):
        table.cl(math.radians(30))
    clamped = small_table(extrapolate="clamp")
    k = clamped.kernel()
    # CL(90 deg) != 0 after clamping: no continuation past 90 deg by symmetry (the lift would jump)
    assert k.breaks[-1] == pytest.approx(math.pi / 2) and k.scalars[3] == pytest.approx(math.pi / 2)
    a = np.deg2rad([20.0, 30.0, 60.0, 90.0])
    end = float(clamped.cl(math.radians(20)))
    np.testing.assert_allclose(PPoly(k.cl_coef, k.breaks)(a), end, rtol=1e-13)
    np.testing.assert_allclose(clamped.cl(a), end, rtol=1e-13)
    # A table starting above 0 deg extends its first value down to 0 deg.
    late = small_table(deg=(2.0, 10.0, 30.0, 90.0), extrapolate="clamp")
    k = late.kernel()
    assert k.breaks[0] == 0.0
    first = float(late.cd(math.radians(2)))
    assert PPoly(k.cd_coef, k.breaks)(0.01) == pytest.approx(first) and float(late.cd(0.0)) == pytest.approx(
        first
    )
    with pytest.raises(ValueError, match="extrapolate"):
        small_table(extrapolate="linear")


@pytest.mark.parametrize("name", list(TABLES))
def test_kernel_equals_model(name):
    # The kernel is the spline itself (not a resampling): agreement to round-off.
    model = get_model(name)
    k = model.kernel()
    a = np.random.default_rng(1).uniform(0, math.pi / 2, 500)
    np.testing.assert_allclose(PPoly(k.cl_coef, k.breaks)(a), model.cl(a), rtol=1e-12, atol=1e-14)
    np.testing.assert_allclose(PPoly(k.cd_coef, k.breaks)(a), model.cd(a), rtol=1e-12)
    np.testing.assert_allclose(PPoly(k.cop_coef, k.breaks)(a), model.cop(a), rtol=1e-12)
    np.testing.assert_allclose(k.spin_poly, model.spin_poly)
    area, cd_visc, shear, aoa_max, spin_max = k.scalars
    assert spin_max == pytest.approx(2 * math.pi * 63.0)  # corrections held above the fastest launch
    assert area == pytest.approx(0.097 * 0.0545) and cd_visc == 0.0 and aoa_max == pytest.approx(math.pi)
    assert shear == pytest.approx(0.664 / math.sqrt(0.0545))


@pytest.mark.parametrize("name", list(TABLES))
def test_kernel_beyond_90_deg_is_the_mirrored_table(name):
    """Front-back symmetry of a straight ring (core.aerokernel.mirror_beyond_90):
    CL(a) = -CL(pi - a), CD(a) = CD(pi - a), COP(a) = l - COP(pi - a), to round-off."""
    model = get_model(name)
    k = model.kernel()
    a = np.random.default_rng(2).uniform(math.pi / 2, math.pi, 300)
    mirrored = math.pi - a
    np.testing.assert_allclose(PPoly(k.cl_coef, k.breaks)(a), -model.cl(mirrored), rtol=1e-10, atol=1e-13)
    np.testing.assert_allclose(PPoly(k.cd_coef, k.breaks)(a), model.cd(mirrored), rtol=1e-10)
    np.testing.assert_allclose(
        PPoly(k.cop_coef, k.breaks)(a), 0.0545 - model.cop(mirrored), rtol=1e-10, atol=1e-13
    )


def test_wall_shear_is_blasius_on_mean_chord():
    # U = 20 m/s, L = 0.0545 m, nu = 1.516e-5: Re = 71900.3, Cf = 1.328/268.142 = 0.0049526,
    # tau = 0.5*1.204*400*0.0049526 = 1.19258 Pa.
    model = get_model()
    assert float(model.wall_shear(20.0, 1.204, 1.516e-5)) == pytest.approx(1.19258, rel=1e-4)
    k = model.kernel()
    assert k.scalars[2] * 1.204 * math.sqrt(1.516e-5) * 20.0**1.5 == pytest.approx(1.19258, rel=1e-4)
    with pytest.raises(ValueError, match="surface_speed"):
        model.wall_shear(-1.0)


def test_evaluate_deg_and_spin_factor():
    model = get_model()
    out = model.evaluate_deg([0.0, 5.0])
    assert out["cl"][1] == pytest.approx(0.3702) and out["cop_fraction"][1] == pytest.approx(0.2224)
    assert out["cop_m"][1] == pytest.approx(0.2224 * 0.0545)


# --- issue 7: large inputs and messages ---------------------------------------------------------
def _write_rows(path, table_header: str, data: np.ndarray) -> None:
    """A table file: the header of a real table, then ``data`` (n, 4) as CSV rows (fast)."""
    import pandas as pd

    with open(path, "w", encoding="utf-8") as out:
        out.write(table_header)
        pd.DataFrame(data).to_csv(out, header=False, index=False, float_format="%.10g")


def _header_of(table) -> str:
    text = table.to_csv_text()
    return text[: text.index("aoa_deg,cl,cd,cop_fraction\n") + len("aoa_deg,cl,cd,cop_fraction\n")]


@pytest.fixture(scope="module")
def million_row_file(tmp_path_factory):
    """A table of 1,000,000 rows over 0-90 deg (smooth X-Zylo-like columns), 50 MB."""
    path = tmp_path_factory.mktemp("large") / "million.csv"
    deg = np.linspace(0.0, 90.0, 1_000_000)
    a = np.deg2rad(deg)
    data = np.column_stack([deg, 1.2 * np.sin(2 * a), 0.04 + 1.3 * np.sin(a) ** 2, 0.2 + 0.3 * np.sin(a)])
    _write_rows(path, _header_of(small_table(deg=np.linspace(0, 90, 7))), data)
    return path


def test_a_million_row_table_loads_with_its_kernel_in_seconds(million_row_file):
    """Issue 7: --aero-table with 20k rows took 44 s, 100k rows 189 s.  A 1,000,000-row file now
    loads and makes its kernel in 0.7-1.7 s (benchmarks/kernel.py: fresh processes, target 2 s,
    where the speed is measured).  Here the bound is a guard against the old quadratic cost only
    (the old code would take minutes): a loaded CI machine running two test workers took 6.8 s."""
    import time

    import scipy.interpolate  # noqa: F401  (its import is not the table's cost)

    start = time.perf_counter()
    table = AeroTable.load(million_row_file)
    kernel = table.kernel()
    elapsed = time.perf_counter() - start
    assert table.aoa.size == 1_000_000 and kernel.breaks.size == 1_999_999
    assert elapsed < 60.0, f"{elapsed:.2f} s"
    a = np.deg2rad([3.0, 45.0, 89.0])
    np.testing.assert_allclose(table.cl(a), 1.2 * np.sin(2 * a), rtol=1e-8)


def test_a_file_over_the_size_limit_is_refused_before_it_is_read(tmp_path, monkeypatch):
    """Issue 7: a file over the documented limit (table.MAX_FILE_BYTES) is refused before it is read
    whole (a 2M-row file took more than 5 min)."""
    from pathlib import Path

    from ringwing.aero import table as table_module

    path = tmp_path / "huge.csv"
    with open(path, "wb") as out:
        out.truncate(table_module.MAX_FILE_BYTES + 1)  # sparse: no disk, no time

    def never(*args, **kwargs):
        raise AssertionError("the file was read")

    monkeypatch.setattr(Path, "read_bytes", never)
    monkeypatch.setattr(Path, "open", never)
    monkeypatch.setattr(np, "loadtxt", never)
    with pytest.raises(ValueError, match=re.escape(f"{path}: 100000001 bytes is more than the 100000000")):
        AeroTable.load(path)


def test_too_many_rows_from_arrays_is_refused():
    """The row limit (table.MAX_ROWS) holds for tables made from arrays too."""
    from ringwing.aero.table import MAX_ROWS

    a = np.linspace(0.0, math.pi / 2, MAX_ROWS + 1)
    with pytest.raises(ValueError, match=rf"aoa: {MAX_ROWS + 1} values; a table has at most {MAX_ROWS} rows"):
        AeroTable(a, a, a, a * 0.5 / a[-1], name="x", reference_area=1.0, reference_length=1.0)


def test_a_byte_order_mark_is_accepted(tmp_path):
    """Issue 7: a CSV with a UTF-8 byte-order mark (a spreadsheet export) gave "column header
    '\\ufeff# format_version...'"; it loads as the same table."""
    table = small_table(deg=np.linspace(0, 90, 7))
    path = tmp_path / "bom.csv"
    path.write_bytes(b"\xef\xbb\xbf" + table.to_csv_text().encode("utf-8"))
    assert AeroTable.load(path).to_csv_text() == table.to_csv_text()
    crlf = tmp_path / "crlf.csv"
    crlf.write_bytes(b"\xef\xbb\xbf" + table.to_csv_text().replace("\n", "\r\n").encode("utf-8"))
    assert AeroTable.load(crlf).to_csv_text() == table.to_csv_text()


@pytest.mark.parametrize("where", ["start", "data"])
def test_a_binary_file_is_named_as_not_a_text_file(tmp_path, where):
    """Issue 7: a binary --aero-table gave "'utf-8' codec can't decode byte 0xd4"; the message names
    the file and says what it is not, wherever the bad byte is."""
    text = small_table(deg=np.linspace(0, 90, 7)).to_csv_text().encode("utf-8")
    path = tmp_path / f"binary_{where}.csv"
    binary = bytes([0xD4, 0x00, 0xFF])  # 0xd4 starts a two-byte sequence; 0x00 cannot continue it
    path.write_bytes(binary + text if where == "start" else text + binary)
    offset = 0 if where == "start" else len(text)
    message = f"{path}: the file is not a UTF-8 text file (byte 0xd4 at offset {offset})"
    with pytest.raises(ValueError, match=re.escape(message)):
        AeroTable.load(path)


def test_errors_name_the_line_after_blank_lines_in_the_data(tmp_path):
    """The fast parse keeps every message's line: a negative drag coefficient after a blank line is
    reported on its own line (found by the table's checks, then traced to the file)."""
    lines = _lines(tmp_path)
    i = _data_start(lines) + 4
    lines.insert(i - 1, "")  # a blank line before the third data row (allowed), now on line i + 1
    cells = lines[i].split(",")
    cells[2] = "-0.25"
    lines[i] = ",".join(cells)
    path = tmp_path / "blank.csv"
    path.write_text("\n".join(lines) + "\n")
    with pytest.raises(ValueError, match=re.escape(f"{path}:{i + 1}: cd[2]: -0.25 is not allowed")):
        AeroTable.load(path)
