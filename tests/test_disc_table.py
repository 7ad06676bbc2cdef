"""ringwing's own disc table (issue 18, item 2: "tabulated CL, CD, CM against AoA from ... our own CSV").

A table written from Hummel's model (the coefficients FrisPy uses, :meth:`DiscAero.hummel`) at
1 deg reads back to the same numbers, and flies within the linear interpolation's error of the
model itself; every malformed file is refused naming the file, the line and the fault.
"""

from __future__ import annotations

import warnings

import numpy as np
import pytest

import ringwing as rw
from ringwing.aero.disc import DiscAero
from ringwing.aero.disc_table import read_disc_table, write_disc_table
from ringwing.cli import main
from ringwing.errors import InputError

ULTRASTAR = rw.Disc.ultrastar()
THROW = rw.Launch(speed=14.0, angle_deg=5.0, spin_hz=10.0, height=1.0, aoa_deg=5.0)


def hummel_table(path, alpha_deg=None, **numbers):
    alpha_deg = np.arange(-90.0, 90.5, 1.0) if alpha_deg is None else alpha_deg
    model = DiscAero.hummel(ULTRASTAR.diameter)
    c = model.coefficients(alpha_deg)
    numbers = {
        "mass_kg": ULTRASTAR.mass, "spin_inertia_kg_m2": ULTRASTAR.spin_inertia,
        "transverse_inertia_kg_m2": ULTRASTAR.transverse_inertia, "rim_depth_m": ULTRASTAR.rim_depth,
        **numbers,
    }  # fmt: skip
    return write_disc_table(
        path, alpha_deg, c["cl"], c["cd"], c["cm"], name="hummel-sampled", diameter=ULTRASTAR.diameter,
        provenance="DiscAero.hummel() sampled every 1 deg (tests/test_disc_table.py)", **numbers,
    )  # fmt: skip


def test_a_written_table_reads_back_exactly(tmp_path):
    path = hummel_table(tmp_path / "hummel.csv")
    data = read_disc_table(path)
    expected = DiscAero.hummel(ULTRASTAR.diameter).coefficients(data["alpha_deg"])
    for name in ("cl", "cd", "cm"):
        assert np.array_equal(data[name], expected[name])
    model = DiscAero.from_csv(path)
    got = model.coefficients(data["alpha_deg"])
    for name in ("cl", "cd", "cm"):
        assert np.allclose(got[name], expected[name], rtol=0, atol=1e-12)
    disc = rw.Disc.from_csv(path)
    assert (disc.mass, disc.spin_inertia, disc.transverse_inertia, disc.rim_depth) == (
        ULTRASTAR.mass, ULTRASTAR.spin_inertia, ULTRASTAR.transverse_inertia, ULTRASTAR.rim_depth,
    )  # fmt: skip


def test_the_table_flies_as_the_model_it_samples(tmp_path):
    """1 deg linear pieces of Hummel's quadratic drag: the landing within 0.05 m of the model's."""
    disc = rw.Disc.from_csv(hummel_table(tmp_path / "hummel.csv"))
    table = rw.simulate(disc, THROW).summary()
    model = rw.simulate(ULTRASTAR, THROW).summary()
    assert table["distance_m"] == pytest.approx(model["distance_m"], abs=0.05)
    assert table["drift_m"] == pytest.approx(model["drift_m"], abs=0.05)


def test_arguments_take_the_place_of_the_header(tmp_path):
    path = hummel_table(tmp_path / "bare.csv", mass_kg=0.2)
    assert rw.Disc.from_csv(path).mass == 0.2
    assert rw.Disc.from_csv(path, mass=0.15, rim_depth=0.01).mass == 0.15
    bare = write_disc_table(
        tmp_path / "no_body.csv", [-90.0, 90.0], [0.0, 0.0], [1.0, 1.0], [0.0, 0.0], name="flat",
        diameter=0.2, provenance="test",
    )  # fmt: skip
    with pytest.raises(InputError, match="mass"):
        rw.Disc.from_csv(bare)
    assert rw.Disc.from_csv(bare, mass=0.1, spin_inertia=1e-3, transverse_inertia=5e-4).rim_depth == 0.02


def _corrupt(tmp_path, old, new):
    path = hummel_table(tmp_path / "table.csv")
    text = path.read_text()
    assert old in text
    path.write_text(text.replace(old, new, 1))
    return path


@pytest.mark.parametrize(
    "old, new, words",
    [
        ("# name: hummel-sampled\n", "", "lacks name"),
        ("# unit_alpha_deg: deg", "# unit_alpha_deg: rad", "unit_alpha_deg is 'rad'"),
        ("-89.0,", "-95.0,", "not greater than the previous"),
        ("alpha_deg,cl,cd,cm", "aoa,cl,cd,cm", "column header"),
        ("\n0.0,", "\nzero,", "non-numeric cell"),
        ("\n1.0,", "\nnan,", "NaN or infinite value"),
        ("# format: ringwing-disc-table", "# format: something-else", "this reader takes"),
        ("# diameter_m: 0.", "# diameter_m: -0.", "must be a finite number > 0"),
    ],
)
def test_malformed_tables_are_refused_by_line(tmp_path, old, new, words):
    path = _corrupt(tmp_path, old, new)
    with pytest.raises(InputError, match=words.replace("(", r"\(")) as error:
        DiscAero.from_csv(path)
    assert path.name in str(error.value)


def test_a_table_short_of_90_deg_needs_clamp(tmp_path):
    path = hummel_table(tmp_path / "short.csv", alpha_deg=np.arange(-30.0, 30.5, 1.0))
    with pytest.raises(InputError, match="extrapolate='clamp'"):
        DiscAero.from_csv(path)
    assert DiscAero.from_csv(path, extrapolate="clamp").coefficients([60.0])["cl"][0] == pytest.approx(
        DiscAero.hummel(ULTRASTAR.diameter).coefficients([30.0])["cl"][0], abs=1e-12
    )


def test_the_command_line_flies_a_disc_table(tmp_path, capsys):
    path = hummel_table(tmp_path / "hummel.csv")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        expected = rw.simulate(rw.Disc.from_csv(path), THROW).summary()["distance_m"]
    argv = ["simulate", "--disc", str(path), "--speed", "14", "--angle", "5", "--spin", "10", "--height", "1",
            "--aoa", "5", "--json"]  # fmt: skip
    assert main(argv) == 0
    import json

    assert json.loads(capsys.readouterr().out)["distance_m"] == pytest.approx(expected, abs=1e-9)
    broken = _corrupt(tmp_path, "-89.0,", "-95.0,")
    assert main(["simulate", "--disc", str(broken)]) == 2
    err = capsys.readouterr().err.strip()
    assert "not greater than the previous" in err and "\n" not in err
