"""The command-line battery of issue 7: bad input of every subcommand and flag is refused in one line.

Each case runs ``ringwing.cli.main`` in this process and must give exit code 2, exactly one line on
standard error (``ringwing: error: ...``), no traceback, nothing on standard output (so no "nan"), no
numpy repr such as ``np.float64(...)``, and take less than 10 s: the refusal comes before any
flight.  Paths in braces are made by the ``places`` fixture.
"""

import time

import pytest

from ringwing.cli import main
from tests._places import make_places

SIM = ["simulate"]
SWEEP = ["sweep", "--param", "angle", "--from", "5", "--to", "15", "--step", "5"]
OPT = ["optimize", "--param", "angle"]
MC = ["montecarlo", "-n", "20"]
SOBOL = ["sensitivity", "--n-base", "16"]
AERO = ["aero", "solve", "--diameter", "0.097", "--chord", "0.0545"]

#: (arguments, a fragment the one line must contain)
CASES = [
    # the command itself
    ([], "choose a command"),
    (["fly"], "'fly' is not allowed"),
    (["SIMULATE"], "SIMULATE"),
    (["--bogus"], "--bogus"),
    (["--version", "extra"], "extra"),
    # launch flags: words, NaN and inf, out of range
    ([*SIM, "--speed", "fast"], "--speed: 'fast' is not a number"),
    ([*SIM, "--speed", "nan"], "--speed: 'nan'"),
    ([*SIM, "--speed", "inf"], "--speed: 'inf'"),
    ([*SIM, "--speed", "-inf"], "--speed"),
    ([*SIM, "--speed", "1e400"], "--speed"),
    ([*SIM, "--speed", ""], "--speed"),
    ([*SIM, "--speed", "-3"], "--speed: -3"),
    ([*SIM, "--speed", "0"], "--speed: 0"),
    ([*SIM, "--speed"], "expected one argument"),
    ([*SIM, "--angle", "95"], "--angle: 95"),
    ([*SIM, "--angle", "90"], "--angle"),
    ([*SIM, "--angle", "-90"], "--angle"),
    ([*SIM, "--angle", "nan"], "--angle"),
    ([*SIM, "--angle", "ten"], "--angle"),
    ([*SIM, "--spin", "0"], "--spin: 0"),
    ([*SIM, "--spin", "-18.5"], "--spin"),
    ([*SIM, "--spin", "nan"], "--spin"),
    ([*SIM, "--spin", "1e999"], "--spin"),
    ([*SIM, "--height", "-1"], "--height"),
    ([*SIM, "--height", "0"], "--height"),
    ([*SIM, "--height", "inf"], "--height"),
    ([*SIM, "--aoa", "100"], "--aoa"),
    ([*SIM, "--aoa", "-91"], "--aoa"),
    ([*SIM, "--aoa", "nan"], "--aoa"),
    ([*SIM, "--heading", "1000"], "--heading"),
    ([*SIM, "--heading", "-180"], "--heading"),
    ([*SIM, "--heading", "nan"], "--heading"),
    ([*SIM, "--spin-direction", "left"], "--spin-direction: 'left' is not allowed"),
    # ring and model
    ([*SIM, "--ring", "frisbee"], "--ring: 'frisbee'"),
    ([*SIM, "--ring", ""], "--ring"),
    ([*SIM, "--aero", "nope"], "--aero: 'nope'"),
    ([*SIM, "--aero", ""], "--aero"),
    ([*SIM, "--aero", "{bin}"], "is not a UTF-8 text file"),
    ([*SIM, "--aero-table", "{missing}/t.csv"], "--aero-table"),
    ([*SIM, "--aero-table", "{folder}"], "is a folder"),
    ([*SIM, "--aero-table", "{bin}"], "is not a UTF-8 text file"),
    ([*SIM, "--aero-table", "{short}"], "--extrapolate clamp"),
    ([*SIM, "--aero-table", "{notable}"], "{notable}"),
    ([*SIM, "--aero-table", "{empty}"], "{empty}"),
    ([*SIM, "--aero", "k-omega-sst", "--aero-table", "{short}"], "give one of them"),
    ([*SIM, "--extrapolate", "clamp"], "--extrapolate: applies to --aero-table"),
    ([*SIM, "--extrapolate", "sideways"], "--extrapolate"),
    # integration
    ([*SIM, "--method", "verlet"], "--method: 'verlet'"),
    ([*SIM, "--method", "RK45"], "--method"),
    ([*SIM, "--dt", "0.01"], "--dt: applies to the fixed-step methods"),
    ([*SIM, "--method", "rk4", "--dt", "0"], "--dt"),
    ([*SIM, "--method", "rk4", "--dt", "-1"], "--dt"),
    ([*SIM, "--method", "rk4", "--dt", "nan"], "--dt"),
    ([*SIM, "--method", "euler", "--dt", "1000"], "--dt"),
    ([*SIM, "--method", "rk4", "--rtol", "1e-3"], "--rtol: applies to --method rk45"),
    ([*SIM, "--rtol", "0"], "--rtol"),
    ([*SIM, "--rtol", "2"], "--rtol"),
    ([*SIM, "--rtol", "nan"], "--rtol"),
    ([*SIM, "--max-step", "0"], "--max-step"),
    ([*SIM, "--max-step", "-1"], "--max-step"),
    ([*SIM, "--method", "ab3", "--max-step", "0.1"], "--max-step: applies to --method rk45"),
    ([*SIM, "--t-max", "0"], "--t-max"),
    ([*SIM, "--t-max", "-5"], "--t-max"),
    ([*SIM, "--t-max", "nan"], "--t-max"),
    # simulate's outputs
    ([*SIM, "--json=1"], "--json"),
    ([*SIM, "--csv", "{missing}/x.csv"], "--csv"),
    ([*SIM, "--csv", "{folder}"], "is a folder"),
    ([*SIM, "--csv", "{folder}/x.txt"], "allowed: .csv"),
    ([*SIM, "--csv", ""], "--csv"),
    ([*SIM, "--csv", "{afile}/x.csv"], "is a file, not a folder"),
    ([*SIM, "--plot", "{folder}"], "is a folder"),
    ([*SIM, "--plot", "{folder}/noext"], "has no suffix"),
    ([*SIM, "--plot", "{folder}/a.docx"], "--plot"),
    ([*SIM, "--plot", "{missing}/a.png"], "does not exist"),
    # demo, launches, models
    (["demo", "--out", "{afile}"], "is a file, not a folder"),
    (["demo", "--out", "{afile}/sub"], "cannot be made"),
    (["demo", "--out", ""], "--out"),
    (["demo", "--speed", "3"], "--speed"),
    (["launches", "--file", "{missing}/l.csv"], "--file"),
    (["launches", "--file", "{folder}"], "is a folder"),
    (["launches", "--file", "{bin}"], "is not a UTF-8 text file"),
    (["launches", "--file", "{notable}"], "{notable}"),
    (["launches", "--file", "{empty}"], "{empty}"),
    (["launches", "--aero", "nope"], "--aero: 'nope'"),
    (["launches", "--aero-table", "{short}"], "--aero-table"),
    (["models", "extra"], "extra"),
    (["models", "--json"], "--json"),
    # corridor and the flags of every study
    (["corridor", "--uncertainty", "speed"], "NAME=VALUE"),
    (["corridor", "--uncertainty", "speed=abc"], "'abc' is not a number"),
    (["corridor", "--uncertainty", "speed=nan"], "finite"),
    (["corridor", "--uncertainty", "=3"], "NAME=VALUE"),
    (["corridor", "--uncertainty", "bogus=1"], "bogus"),
    (["corridor", "--uncertainty", "speed=-0.2"], "uncertainty of speed"),
    (["corridor", "--uncertainty", "table=2"], "uncertainty of table"),
    (["corridor", "--only", "bogus"], "--only: bogus"),
    (["corridor", "--output-dt", "0"], "output_dt"),
    (["corridor", "--output-dt", "nan"], "--output-dt"),
    (["corridor", "--chunk-size", "0"], "--chunk-size"),
    (["corridor", "--chunk-size", "1.5"], "--chunk-size"),
    (["corridor", "--chunk-size", "many"], "--chunk-size"),
    (["corridor", "--checkpoint", "{afile}"], "is a file, not a folder"),
    (["corridor", "--save", "{folder}/x.txt"], "allowed: .parquet, .csv"),
    (["corridor", "--save", "{missing}/x.csv"], "does not exist"),
    (["corridor", "--save", "{existing_csv}"], "--overwrite"),
    (["corridor", "--overwrite"], "--overwrite: applies to --save"),
    (["corridor", "--progress=yes"], "--progress"),
    (["corridor", "--dt", "0.01"], "--dt"),
    ([*MC, "--scheduler", "notaurl"], "--scheduler"),
    ([*MC, "--scheduler", "tcp://127.0.0.1:59999"], "--scheduler"),
    (["corridor", "--speed", "nan"], "--speed"),
    # montecarlo
    ([*MC[:1], "-n", "1"], "-n: 1"),
    ([*MC[:1], "-n", "0"], "-n"),
    ([*MC[:1], "-n", "-5"], "-n"),
    ([*MC[:1], "-n", "1.5"], "-n"),
    ([*MC[:1], "-n", "nan"], "-n"),
    ([*MC[:1], "-n", "10000000000000"], "-n: 10000000000000"),
    ([*MC, "--seed", "-1"], "--seed"),
    ([*MC, "--seed", "one"], "--seed"),
    ([*MC, "--distribution", "triangle"], "--distribution"),
    ([*MC, "--uncertainty", "mass=0.01"], "uncertainty of mass"),
    ([*MC, "--save", "{folder}"], "is a folder"),
    ([*MC, "--save", "{sidecar_folder}"], "definition file"),
    ([*MC, "--checkpoint", "{afile}/sub"], "cannot be made"),
    ([*MC, "--method", "rk4", "--rtol", "1e-6"], "--rtol"),
    # sweep
    (["sweep", "--from", "0", "--to", "1", "--step", "1"], "--param"),
    (["sweep", "--param", "angel", "--from", "0", "--to", "1", "--step", "1"], "angel"),
    (["sweep", "--param", "angle", "--from", "abc", "--to", "1", "--step", "1"], "--from"),
    (["sweep", "--param", "angle", "--from", "nan", "--to", "1", "--step", "1"], "--from"),
    (["sweep", "--param", "angle", "--from", "10", "--to", "0", "--step", "1"], "increasing"),
    (["sweep", "--param", "angle", "--from", "0", "--to", "1", "--step", "0"], "--step"),
    (["sweep", "--param", "angle", "--from", "0", "--to", "1", "--step", "-1"], "--step"),
    (["sweep", "--param", "angle", "--from", "0", "--to", "1", "--step", "inf"], "--step"),
    (["sweep", "--param", "angle", "--from", "0", "--to", "90", "--step", "10"], "angle: 90"),
    (["sweep", "--param", "angle", "--from", "0", "--to", "1e308", "--step", "1e-300"], "--step"),
    (["sweep", "--param", "speed", "--from", "1", "--to", "1000000", "--step", "1"], "at most"),
    ([*SWEEP, "--param2", "spin"], "--from2"),
    ([*SWEEP, "--step2", "1"], "without --param2"),
    ([*SWEEP, "--param2", "angle", "--from2", "1", "--to2", "2", "--step2", "1"], "--param2"),
    ([*SWEEP, "--param2", "spinn", "--from2", "1", "--to2", "2", "--step2", "1"], "spinn"),
    ([*SWEEP, "--band", "wide"], "--band"),
    ([*SWEEP, "-n", "20"], "--band montecarlo"),
    ([*SWEEP, "--seed", "2"], "--band montecarlo"),
    ([*SWEEP, "--band", "none", "--uncertainty", "speed=0.2"], "--band none"),
    ([*SWEEP, "--band", "montecarlo", "-n", "1"], "-n"),
    # optimize
    ([*OPT[:1], "--param", "bogus"], "--param: 'bogus'"),
    ([*OPT, "--from", "2"], "give both bounds"),
    ([*OPT, "--from", "20", "--to", "10"], "--from/--to"),
    ([*OPT, "--from", "-100", "--to", "100"], "angle"),
    ([*OPT, "--objective", "height"], "--objective"),
    ([*OPT, "--fraction", "0"], "--fraction"),
    ([*OPT, "--fraction", "1"], "--fraction"),
    ([*OPT, "--fraction", "nan"], "--fraction"),
    # sensitivity
    ([*SOBOL[:1], "--n-base", "3"], "--n-base"),
    ([*SOBOL[:1], "--n-base", "8"], "--n-base"),
    ([*SOBOL[:1], "--n-base", "-16"], "--n-base"),
    ([*SOBOL[:1], "--n-base", "1073741824"], "--n-base"),
    ([*SOBOL[:1], "--n-base", "4194304"], "at most"),
    ([*SOBOL[:1], "--n-base", "many"], "--n-base"),
    ([*SOBOL, "--distribution", "x"], "--distribution"),
    ([*SOBOL, "--seed", "-1"], "--seed"),
    ([*SOBOL, "--only", "speed"], "at least two"),
    # aero solve (issue 11; more in tests/test_aero_cli.py)
    (["aero"], "choose a subcommand"),
    (["aero", "fly"], "'fly' is not allowed"),
    (["aero", "solve", "--chord", "0.05"], "--diameter"),
    (["aero", "solve", "--chord", "0.0545", "--diameter", "-1"], "--diameter: -1"),
    (["aero", "solve", "--chord", "0.0545", "--diameter", "nan"], "--diameter: 'nan'"),
    (["aero", "solve", "--diameter", "0.097", "--chord", "0"], "--chord: 0"),
    ([*AERO, "--te-waves", "-1"], "--te-waves: -1"),
    ([*AERO, "--te-waves", "2.5"], "--te-waves"),
    ([*AERO, "--te-amplitude", "0.2"], "--te-amplitude: 0.2"),
    ([*AERO, "--camber", "0.9"], "--camber: 0.9"),
    ([*AERO, "--camber-position", "1.5"], "--camber-position"),
    ([*AERO, "--speed", "0"], "--speed: 0"),
    ([*AERO, "--friction", "sticky"], "--friction"),
    ([*AERO, "--panels", "4,2"], "--panels"),
    ([*AERO, "--panels", "80"], "--panels"),
    ([*AERO, "--out", "{folder}"], "is a folder"),
    ([*AERO, "--out", "{afile}.txt"], "suffix"),
    ([*AERO, "--out", "{missing}/t.csv"], "does not exist"),
    (["sweep", "--param", "chord", "--from", "0.03", "--to", "0.04", "--step", "0.01"], "'chord'"),
    (["sweep", "--param", "chord", "--from", "0.001", "--to", "0.04", "--step", "0.01", "--aero", "solver"],
     "chord: 0.001"),
    (["sweep", "--param", "angle", "--from", "5", "--to", "6", "--step", "1", "--aero", "solver", "--ring",
      "nobody"], "--ring"),
    # figures (more in tests/test_figures_cli.py)
    (["figures", "--format", "jpg"], "--format: 'jpg' is not allowed"),
    (["figures", "--only", "nope"], "--only: 'nope' is not allowed"),
    (["figures", "--out", "{afile}"], "is a file, not a folder"),
    (["figures", "--observed", "{missing}/x.trk"], "does not exist"),
    (["figures", "--observed", "{bin}"], "is not a UTF-8 text file"),
    (["figures", "--speed", "3"], "--speed"),
]


def _case_id(case):
    args, _ = case
    return " ".join(args) or "(nothing)"


@pytest.fixture
def places(tmp_path):
    return make_places(tmp_path)


def test_the_battery_is_large_and_covers_every_command():
    commands = {args[0] for args, _ in CASES if args and not args[0].startswith("-")}
    assert len(CASES) >= 100
    assert {"simulate", "demo", "launches", "models", "corridor", "montecarlo", "sweep", "optimize",
            "sensitivity"} <= commands  # fmt: skip


@pytest.mark.parametrize(("args", "fragment"), CASES, ids=[_case_id(c) for c in CASES])
def test_bad_command_line_is_one_line_and_exit_2(args, fragment, places, capsys):
    """Issue 7, 'The command line battery': exit 2, one line on stderr, no traceback, no NaN, no hang."""
    argv = [a.format(**places) for a in args]
    start = time.monotonic()
    code = main(argv)
    elapsed = time.monotonic() - start
    captured = capsys.readouterr()
    lines = captured.err.strip().splitlines()
    assert code == 2, (code, captured.err)
    assert len(lines) == 1 and lines[0].startswith("ringwing: error: "), captured.err
    assert fragment.format(**places) in lines[0], lines[0]
    assert "Traceback" not in captured.err and "np.float" not in lines[0] and "np.int" not in lines[0]
    assert captured.out == ""  # nothing printed, so no "nan" either
    assert elapsed < 10.0, f"{elapsed:.1f} s"


# --- issue 17, 'Messages in the wrong words' ---------------------------------------------------


def test_a_long_echo_is_cut(capsys):
    assert main(["simulate", "--ring", "x" * 100_000]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and len(err[0]) < 400 and "(100002 characters)" in err[0], err


@pytest.mark.parametrize("value", ["-10,-10,50,50", "-1.5e1,2,3,4"])
def test_a_value_that_starts_with_a_minus_is_a_value(value, tmp_path, capsys):
    clip = tmp_path / "x.mp4"
    clip.write_text("not a video")
    assert main(["track-video", str(clip), "--roi", value]) == 2
    err = capsys.readouterr().err
    assert "expected one argument" not in err and "not a video file" in err
