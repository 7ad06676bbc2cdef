"""Issue 17, item 3: a flag that changes nothing is an error, in every command.

Each case is a command line whose flag would be ignored: it exits 2 with one line naming the
flag and what it needs.  The new cases of this round are a corridor's ``--output-dt`` without
``--save`` (its summary comes from the flights' own landings: the JSON was byte for byte the
same with 0.01 and 0.2 s) and an ``--uncertainty`` that ``--only`` leaves out; the others were
refused before and are kept here as the list of such rules.  Where a rule is new its flag is
also shown to be accepted with what it needs.
"""

from __future__ import annotations

import inspect

import pytest

from ringwing.analysis.uncertainty import corridor
from ringwing.cli import main
from ringwing.cli._study_flags import CORRIDOR_OUTPUT_DT_S

VIDEO = "tests/data/real/toss15.mp4"
SWEEP = ["sweep", "--param", "angle", "--from", "0", "--to", "10", "--step", "5"]

NO_EFFECT = [
    (
        ["corridor", "--only", "speed", "--output-dt", "0.02"],
        "--output-dt: applies to the trajectories of --save",
    ),
    (
        ["montecarlo", "-n", "60", "--uncertainty", "speed=0.2", "--only", "angle"],
        "--uncertainty: speed=0.2 is left out by --only angle; add --only speed",
    ),
    (["simulate", "--dt", "0.002"], "--dt: applies to the fixed-step methods"),
    (["simulate", "--method", "rk4", "--rtol", "1e-6"], "--rtol: applies to --method rk45 only"),
    (["simulate", "--extrapolate", "clamp"], "--extrapolate: applies to --aero-table FILE only"),
    (["montecarlo", "-n", "60", "--overwrite"], "--overwrite: applies to --save FILE only"),
    (["corridor", "--body", "fixed"], "--body: fixed applies only with --aero solver"),
    ([*SWEEP, "-n", "20"], "-n: applies to --band montecarlo only"),
    ([*SWEEP, "--band", "none", "--uncertainty", "speed=0.2"], "--band none flies no uncertainty"),
    ([*SWEEP, "--from2", "1"], "--from2/--to2/--step2: given without --param2"),
    (["compare", "--speed", "16"], "--speed: applies to compare with observed files"),
    (
        ["aero", "solve", "--diameter", "0.1", "--chord", "0.05", "--camber-position", "0.3"],
        "--camber-position",
    ),
    (["track-video", VIDEO, "--angle", "10"], "--scale/--angle: they need --origin X,Y"),
    (["track-video", VIDEO, "--distance", "1"], "--distance: it needs --points X1,Y1,X2,Y2"),
]


@pytest.mark.parametrize(
    ("argv", "fragment"), NO_EFFECT, ids=lambda v: " ".join(v) if isinstance(v, list) else ""
)
def test_a_flag_that_changes_nothing_is_an_error(argv, fragment, capsys):
    assert main([*argv, "--no-progress"] if argv[0] in ("montecarlo", "corridor", "sweep") else argv) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("ringwing: error: ") and fragment in err[0], err


def test_the_corridor_output_step_applies_with_save(tmp_path, capsys):
    table = tmp_path / "corridor.csv"
    argv = ["corridor", "--only", "speed", "--output-dt", "0.2", "--save", str(table), "--no-progress"]
    assert main(argv) == 0
    capsys.readouterr()
    times = [float(line.split(",")[0]) for line in table.read_text().splitlines()[1:4]]
    assert times == pytest.approx([0.0, 0.2, 0.4], abs=1e-12)  # s


def test_an_uncertainty_kept_by_only_applies(capsys):
    argv = ["montecarlo", "-n", "60", "--uncertainty", "speed=0.2", "--only", "angle", "--only", "speed"]
    assert main([*argv, "--json", "--no-progress"]) == 0
    assert capsys.readouterr().out.count('"speed": 0.2') == 1


def test_the_command_lines_corridor_step_is_the_librarys_default():
    assert inspect.signature(corridor).parameters["output_dt"].default == CORRIDOR_OUTPUT_DT_S
