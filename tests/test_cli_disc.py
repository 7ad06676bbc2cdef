"""Discs on the command line (issue 18): `--disc ultrastar|FILE`, `--disc-mass`, `demo --disc`.

The flags reach the flight as the API's Disc (the same numbers); a flag that would change
nothing, or a value the Disc refuses, is one line with exit code 2 naming the flag.
"""

from __future__ import annotations

import json
from pathlib import Path

import pandas as pd
import pytest

import ringwing as rw
from ringwing.cli import main

FILE = Path(__file__).parent / "data" / "discs" / "shotshaper_format.yaml"
THROW = ["--speed", "14", "--angle", "5", "--spin", "10", "--height", "1", "--aoa", "5"]
LAUNCH = rw.Launch(speed=14.0, angle_deg=5.0, spin_hz=10.0, height=1.0, aoa_deg=5.0)


@pytest.mark.parametrize(
    ("flags", "disc"),
    [
        (["--disc", "ultrastar"], rw.Disc.ultrastar()),
        (["--disc", str(FILE), "--disc-mass", "0.2"], rw.Disc.from_shotshaper(FILE, mass=0.2)),
    ],
)
def test_disc_flags_fly_the_api_disc(flags, disc, capsys):
    assert main(["simulate", "--json", *THROW, *flags]) == 0
    cli = json.loads(capsys.readouterr().out)
    api = rw.simulate(disc, LAUNCH).summary()
    assert cli["distance_m"] == api["distance_m"] and cli["aero"] == disc.aero.name


@pytest.mark.parametrize(
    ("flags", "fragment"),
    [
        (["--disc", "nope"], "--disc: 'nope' is neither ultrastar nor a file"),
        (["--disc-mass", "0.2"], "--disc-mass: applies only with --disc FILE"),
        (["--disc", "ultrastar", "--disc-mass", "0.2"], "--disc-mass: applies to a --disc FILE"),
        (["--disc", "ultrastar", "--magnus", "0.1"], "--magnus: applies to a ring"),
        (["--disc", str(FILE), "--disc-mass", "-1"], "--disc-mass: -1.0 kg is not allowed"),
        (
            ["--disc", "ultrastar", "--roll", "120"],
            "--roll: 120.0 deg is outside the allowed range [-90, 90] deg",
        ),
    ],
)
def test_bad_disc_flags_are_one_line_and_exit_2(flags, fragment, capsys):
    assert main(["simulate", *flags]) == 2
    err = capsys.readouterr().err.strip()
    assert "\n" not in err and fragment in err, err


def test_a_study_flies_the_disc_and_names_its_model(tmp_path, capsys):
    out = tmp_path / "sweep.csv"
    args = [
        "sweep",
        "--disc",
        "ultrastar",
        *THROW,
        "--param",
        "roll",
        "--from",
        "-20",
        "--to",
        "20",
        "--step",
        "20",
    ]
    assert main([*args, "--band", "none", "--save", str(out)]) == 0
    record = json.loads(out.with_name(out.name + ".ringwing.json").read_text())
    assert record["aero"] == "hummel-2003"
    table = pd.read_csv(out)
    single = rw.simulate(rw.Disc.ultrastar(), LAUNCH.with_changes(roll_deg=-20.0)).summary()
    # the study CSV keeps 12 significant digits: 1e-9 m
    assert table.loc[table["roll_deg"] == -20.0, "distance_m"].item() == pytest.approx(
        single["distance_m"], abs=1e-9
    )


def test_demo_disc_writes_its_files_and_the_flights_are_the_apis(tmp_path, capsys):
    assert main(["demo", "--disc", "--out", str(tmp_path / "d")]) == 0
    text = capsys.readouterr().out
    for name in ("disc_still.csv", "disc_crosswind.csv", "disc.png"):
        assert (tmp_path / "d" / name).stat().st_size > 0
    still = rw.simulate(rw.Disc.ultrastar(), LAUNCH).summary()
    assert f"{still['distance_m']:14.2f}" in text
    windy = rw.simulate(
        rw.Disc.ultrastar(), LAUNCH, env=rw.Environment(wind=rw.Wind.uniform(3.0, direction_deg=-90.0))
    ).summary()
    assert windy["drift_m"] < still["drift_m"]  # blown to the thrower's right
    assert f"{windy['drift_m']:11.2f}" in text


def test_a_disc_corridor_on_the_command_line(capsys):
    """The CLI's default uncertainties for a disc are the launch's, its mass and g (not the X-Zylo's)."""
    assert main(["corridor", "--disc", "ultrastar", *THROW, "--json"]) == 0
    payload = json.loads(capsys.readouterr().out)
    text = json.dumps(payload)
    assert "thickness" not in text and '"com"' not in text


def test_extrapolate_clamp_takes_a_short_disc_file(tmp_path, capsys):
    short = tmp_path / "short.yaml"
    short.write_text(
        "diameter: 0.211\nJ_xy: 3.755e-03\nJ_z: 7.465e-03\nalpha: [-60, 0, 60]\nCd: [1.58, 0.08, 1.58]\n"
        "Cl: [-0.866, 0.0, 0.866]\nCm: [-0.0866, 0.0, 0.0866]\n"
    )
    assert main(["simulate", "--disc", str(short), *THROW]) == 2
    assert "--disc: the table covers -60 to 60 deg" in capsys.readouterr().err
    assert main(["simulate", "--disc", str(short), "--extrapolate", "clamp", *THROW, "--json"]) == 0
    assert main(["simulate", "--disc", "ultrastar", "--extrapolate", "clamp"]) == 2
    assert "--extrapolate: applies to --aero-table FILE only" in capsys.readouterr().err
