"""The wind flags (issue 18, item 1): `--wind SPEED --wind-direction DEG [--wind-profile ...]`.

Each flag reaches the flight as the API's :class:`ringwing.Wind` (the same numbers, bit for bit),
studies take it and record it, and a flag that would change nothing or a value the Wind refuses
is one line with exit code 2, naming the flag.
"""

from __future__ import annotations

import json
import warnings

import pytest

import ringwing as rw
from ringwing.cli import main

# a headwind raises the airspeed of launch 1 above the tables' Reynolds range: a warning, not an error
pytestmark = pytest.mark.filterwarnings("ignore::ringwing.validity.ValidityWarning")

LAUNCH = rw.Launch(speed=15.94, angle_deg=11.77, spin_hz=18.5, height=1.4)


def api(wind):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return rw.simulate("xzylo-painted", LAUNCH, env=rw.Environment(wind=wind)).summary()


@pytest.mark.parametrize(
    ("flags", "wind"),
    [
        ("--wind 3 --wind-direction 180", rw.Wind.uniform(3.0, 180.0)),
        (
            "--wind 4 --wind-direction -90 --wind-profile log --roughness 0.1",
            rw.Wind.log_profile(4.0, 10.0, 0.1, -90.0),
        ),
        (
            "--wind 2 --wind-direction 30 --wind-profile power --wind-height 5 --wind-exponent 0.25",
            rw.Wind.power_law(2.0, 5.0, 0.25, 30.0),
        ),
        (
            "--wind 3 --wind-direction 180 --gusts 0.6 --gust-length 20 --gust-seed 3",
            rw.Wind.uniform(3.0, 180.0).with_gusts(0.6, 20.0, seed=3),
        ),
    ],
)
def test_wind_flags_fly_the_api_wind(flags, wind, capsys):
    assert main(["simulate", "--json", *flags.split()]) == 0
    cli = json.loads(capsys.readouterr().out)
    expected = api(wind)
    assert cli["distance_m"] == expected["distance_m"] and cli["drift_m"] == expected["drift_m"]


W = ["--wind", "3", "--wind-direction", "180"]
LOG = ["--wind", "3", "--wind-direction", "0", "--wind-profile", "log"]


@pytest.mark.parametrize(
    ("flags", "fragment"),
    [
        (["--wind", "3"], "--wind: needs --wind-direction DEG"),
        (["--wind-direction", "180"], "--wind-direction: needs --wind M/S"),
        ([*W, "--roughness", "0.1"], "--roughness: applies only with --wind-profile log"),
        ([*W, "--wind-height", "5"], "--wind-height: applies only with --wind-profile log or power"),
        ([*W, "--wind-exponent", "0.2"], "--wind-exponent: applies only"),
        (["--wind-profile", "log"], "--wind-profile: applies only with --wind M/S"),
        ([*W, "--gusts", "0.5"], "--gusts: needs --gust-length M"),
        (["--gust-seed", "2"], "--gust-seed: applies only with --gusts"),
        (["--wind", "-1", "--wind-direction", "180"], "--wind: -1.0 m/s is not allowed"),
        (["--wind", "nan", "--wind-direction", "180"], "--wind:"),
        (["--wind", "300", "--wind-direction", "180"], "--wind: 300.0 m/s is above Mach 0.3"),
        (["--wind", "3", "--wind-direction", "400"], "--wind-direction: 400.0 deg is outside [-360, 360]"),
        ([*LOG, "--roughness", "0"], "--roughness: 0.0 m is not allowed"),
        ([*LOG, "--wind-height", "0.02"], "--wind-height: 0.02 m is not above the roughness length 0.03 m"),
        ([*W, "--wind-profile", "power", "--wind-exponent", "2"], "--wind-exponent: 2.0 is outside [0, 1]"),
        ([*W, "--gusts", "0.5", "--gust-length", "-4"], "--gust-length: -4.0 m is not allowed"),
    ],
)
def test_bad_wind_flags_are_one_line_and_exit_2(flags, fragment, capsys):
    assert main(["simulate", *flags]) == 2
    err = capsys.readouterr().err.strip()
    assert "\n" not in err and "Traceback" not in err
    assert fragment in err, err


def test_a_study_flies_in_the_wind_and_records_it(tmp_path, capsys):
    out = tmp_path / "sweep.csv"
    flags = ["--wind", "3", "--wind-direction", "180", "--wind-profile", "log"]
    args = ["sweep", "--param", "angle", "--from", "6", "--to", "10", "--step", "2", "--band", "none"]
    assert main([*args, *flags, "--save", str(out), "--json"]) == 0
    payload = json.loads(capsys.readouterr().out)
    record = json.loads(out.with_name(out.name + ".ringwing.json").read_text())
    wind = record["env"]["wind"]
    assert (wind["speed"], wind["direction_deg"], wind["profile"]) == (3.0, 180.0, "log")
    # the sweep's point at 10 deg is the single flight in the same wind
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        single = rw.simulate(
            "xzylo-painted", LAUNCH.with_changes(angle_deg=10.0),
            env=rw.Environment(wind=rw.Wind.log_profile(3.0, direction_deg=180.0)),
        ).summary()  # fmt: skip
    at_10 = [point["distance_m"] for point in payload["points"] if point["value"] == 10.0]
    assert at_10 == [single["distance_m"]]


def test_the_best_launch_angle_into_a_headwind(capsys):
    """'the launch angle that flies farthest into a 3 m/s headwind' (the issue): found, and the
    flights there fly farther than 2 deg to either side."""
    assert main(["optimize", "--param", "angle", "--wind", "3", "--wind-direction", "180", "--json"]) == 0
    best = json.loads(capsys.readouterr().out)
    angle = best["best"]
    headwind = rw.Wind.uniform(3.0, 180.0)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        at = [
            rw.simulate(
                "xzylo-painted", LAUNCH.with_changes(angle_deg=a), env=rw.Environment(wind=headwind)
            ).summary()["distance_m"]
            for a in (angle - 2.0, angle, angle + 2.0)
        ]
    assert at[1] > at[0] and at[1] > at[2]
