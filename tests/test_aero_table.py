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
