"""The command line: JSON output, files, and one-line errors with exit code 2."""

import json
import subprocess
import sys
from pathlib import Path

import pytest

from ringwing.cli import main

SIM = ["simulate", "--ring", "xzylo-painted", "--aero", "k-omega-sst", "--speed", "15.94", "--angle", "11.77",
       "--spin", "18.5", "--height", "1.4"]  # fmt: skip


def run(args):
    return subprocess.run(
        [sys.executable, "-m", "ringwing", *args], capture_output=True, text=True, timeout=300
    )


def test_simulate_json_has_the_documented_keys():
    result = run([*SIM, "--json"])
    assert result.returncode == 0, result.stderr
    summary = json.loads(result.stdout)
    for key in ("distance_m", "time_aloft_s", "max_height_m", "drift_m", "landing_x_m", "landing_y_m"):
        assert isinstance(summary[key], float)
    assert summary["torque_flips"] and set(summary["torque_flips"][0]) >= {"t_s", "x_m", "aoa_deg"}


def test_simulate_matches_the_api(capsys, launch1):
    import ringwing as rw

    assert main([*SIM, "--json", "--method", "rk4", "--dt", "0.002"]) == 0
    cli = json.loads(capsys.readouterr().out)
    api = rw.simulate("xzylo-painted", launch1, method="rk4", dt=0.002).summary()
    assert cli["distance_m"] == api["distance_m"]


def test_simulate_writes_csv_and_plot(tmp_path, capsys):
    csv, png = tmp_path / "f.csv", tmp_path / "f.png"
    assert main([*SIM, "--csv", str(csv), "--plot", str(png)]) == 0
    assert "distance" in capsys.readouterr().out
    header = csv.read_text().splitlines()[0].split(",")
    assert header[:4] == ["t_s", "x_m", "y_m", "z_m"] and "aoa_deg" in header
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_parabola_from_the_cli(capsys):
    assert main([*SIM[:3], "--aero", "none", "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["aero"] == "none"


@pytest.mark.parametrize(
    ("args", "fragment"),
    [
        (["simulate", "--speed", "-3"], "speed"),
        (["simulate", "--speed", "fast"], "--speed"),
        (["simulate", "--angle", "95"], "--angle: 95"),  # the flag typed, not the API field angle_deg
        (["simulate", "--spin", "0"], "--spin: 0"),
        (["simulate", "--height", "-1"], "height"),
        (["simulate", "--aero", "nope"], "nope"),
        (["simulate", "--ring", "frisbee"], "frisbee"),
        (["simulate", "--method", "verlet"], "verlet"),
        (["simulate", "--aero-table", "/no/such/file.csv"], "aero-table"),
        (["simulate", "--bogus"], "--bogus"),
        (["fly"], "fly"),
        ([], "command"),
    ],
)
def test_bad_input_is_one_line_and_exit_2(args, fragment):
    result = run(args)
    assert result.returncode == 2
    assert "Traceback" not in result.stderr
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and fragment in lines[0], result.stderr


def test_launches_table(capsys):
    assert main(["launches", "--json"]) == 0
    rows = json.loads(capsys.readouterr().out)
    assert len(rows) == 8  # launches 1-5 and L1, L2, L4 (L3 is launch 5)
    assert any(r["launch"] == "launch5/L3" for r in rows)
    for r in rows:
        assert r["distance_error_pct"] == pytest.approx(
            100 * (r["distance_simulated_m"] - r["distance_measured_m"]) / r["distance_measured_m"]
        )


def test_demo_writes_its_files(tmp_path):
    result = run(["demo", "--out", str(tmp_path)])
    assert result.returncode == 0, result.stderr
    assert "38.9" in result.stdout and "4.33" in result.stdout
    for name in ("launch1_k-omega-sst.csv", "launch1_transition-sst.csv", "launch1.png"):
        assert (tmp_path / name).stat().st_size > 1000


def _short_table(tmp_path):
    """A table covering only 0-20 deg (a flight needs 0-90 deg), saved as CSV."""
    import numpy as np

    from ringwing.aero import get_model

    full = get_model("k-omega-sst")
    aoa = np.radians(np.arange(0.0, 21.0, 1.0))
    short = full.__class__(
        aoa, full.cl(aoa), full.cd(aoa), full.cop(aoa) / full.reference_length, name="short",
        reference_area=full.reference_area, reference_length=full.reference_length,
    )  # fmt: skip
    return short.save(tmp_path / "short.txt")


def test_flight_that_does_not_land_exits_1(tmp_path):
    """A table covering 0-20 deg, clamped, flown past its range: the summary is printed, exit 1.

    Issue 7, 'Messages': the refusal of the unclamped table suggests the flag ``--extrapolate clamp``
    the user can type, not the API's ``extrapolate='clamp'``."""
    path = _short_table(tmp_path)
    table_args = [a for a in SIM if a not in ("--aero", "k-omega-sst")]
    result = run([*table_args, "--aero-table", str(path), "--json"])
    assert result.returncode == 2 and "--extrapolate clamp" in result.stderr  # not covering 0-90 deg
    assert "extrapolate='clamp'" not in result.stderr and str(path) in result.stderr
    result = run([*table_args, "--aero-table", str(path), "--extrapolate", "clamp", "--json"])
    summary = json.loads(result.stdout)
    assert result.returncode == 0 and summary["termination"] == "landed"


def test_readme_shows_the_launches_table_as_produced(capsys):
    """The README's 'measured and simulated' table is the output of `ringwing launches`, verbatim."""
    import re
    from pathlib import Path

    readme = (Path(__file__).resolve().parents[1] / "README.md").read_text()
    block = re.search(
        r"```\n(measured launches of the paper flown with k-omega-sst@2.*?)```", readme, flags=re.S
    )
    assert block, "README lost its launches table"
    assert main(["launches"]) == 0
    assert capsys.readouterr().out.strip() == block.group(1).strip()


def test_aero_and_aero_table_are_exclusive_and_limits_apply(capsys):
    assert main([*SIM, "--aero-table", "x.csv"]) == 2
    assert "give one of them" in capsys.readouterr().err
    assert main(["simulate", "--t-max", "1", "--json"]) == 1  # stopped in the air: exit 1
    assert json.loads(capsys.readouterr().out)["termination"] == "max_time"


# -- issue 7: the command line as a package ------------------------------------------------------

CLI_DIR = Path(__file__).resolve().parents[1] / "src" / "ringwing" / "cli"
CLI_MODULES = sorted(p.stem for p in CLI_DIR.glob("*.py"))


@pytest.mark.parametrize("module", CLI_MODULES)
def test_each_cli_module_imports_alone(module):
    """Issue 7, 'The command line, as a package': every module of ringwing.cli imports on its own."""
    name = "ringwing.cli" if module == "__init__" else f"ringwing.cli.{module}"
    result = subprocess.run([sys.executable, "-c", f"import {name}"], capture_output=True, text=True)
    assert result.returncode == 0, result.stderr


def _cli_imports(path: Path) -> set[str]:
    """The modules of ringwing.cli that ``path`` imports ("__init__" for the package itself)."""
    import ast

    found = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.ImportFrom):
            if node.level == 1:
                targets = [node.module] if node.module else [a.name for a in node.names]
            elif node.level == 0 and (node.module or "").startswith("ringwing.cli"):
                targets = [node.module.removeprefix("ringwing.cli").lstrip(".") or "__init__"]
            else:
                continue
        elif isinstance(node, ast.Import):
            targets = [
                a.name.removeprefix("ringwing.cli").lstrip(".") or "__init__"
                for a in node.names
                if a.name.startswith("ringwing.cli")
            ]
        else:
            continue
        for target in targets:
            head = target.split(".")[0]
            found.add(head if head in CLI_MODULES else "__init__")
    return found - {path.stem}


def test_cli_package_has_no_import_cycle():
    """Issue 7, 'The command line, as a package': cli.py and cli_studies.py imported each other.

    The package has one module per group of commands and modules for what they share; the graph of
    their imports among each other has no cycle, and only the package's __init__ knows all commands."""
    assert CLI_DIR.is_dir() and {"flights", "studies", "_options"} <= set(CLI_MODULES)
    root = CLI_DIR.parents[0]
    assert not (root / "cli.py").exists() and not (root / "cli_studies.py").exists()
    graph = {module: _cli_imports(CLI_DIR / f"{module}.py") for module in CLI_MODULES}
    assert all("__init__" not in targets for module, targets in graph.items() if module != "__init__")
    state: dict[str, str] = {}

    def visit(module, trail):
        if state.get(module) == "open":
            raise AssertionError("import cycle: " + " -> ".join([*trail, module]))
        if state.get(module) == "done":
            return
        state[module] = "open"
        for target in graph[module]:
            visit(target, [*trail, module])
        state[module] = "done"

    for module in graph:
        visit(module, [])


def test_entry_point_and_python_m_run_the_package():
    """The `ringwing` entry point and `python -m ringwing` reach the package.

    Since issue 17 the entry point is `_ringwing_entry:main`, which counts a Ctrl-C from before the
    package's imports and then runs `ringwing.cli.main` (it was `ringwing.cli:main`)."""
    from importlib.metadata import entry_points

    import _ringwing_entry

    (script,) = [e for e in entry_points(group="console_scripts") if e.name == "ringwing"]
    assert script.value == "_ringwing_entry:main" and script.load() is _ringwing_entry.main
    result = run(["--version"])
    assert result.returncode == 0 and result.stdout.startswith("ringwing ")


# -- issue 7: --help teaches ---------------------------------------------------------------------


def _subparsers():
    from ringwing.cli import build_parser

    parser = build_parser()
    (action,) = [a for a in parser._actions if a.dest == "command"]
    return parser, action.choices


def test_top_help_groups_the_commands(capsys):
    """Issue 7, '--help': `ringwing --help` groups the commands (flights / studies), one line each."""
    assert main(["--help"]) == 0
    text = capsys.readouterr().out
    flights_at, studies_at = text.index("\nflights:"), text.index("\nstudies")
    groups = {
        "flights": ("simulate", "demo", "launches", "models"),
        "studies": ("corridor", "montecarlo", "sweep", "optimize", "sensitivity"),
    }
    for group, names in groups.items():
        start, end = (flights_at, studies_at) if group == "flights" else (studies_at, len(text))
        block = text[start:end]
        for name in names:
            line = next(line for line in block.splitlines() if line.strip().startswith(name + " "))
            assert len(line.split(name, 1)[1].strip()) > 20, line  # a description, not just the name


@pytest.mark.parametrize(
    "command",
    ["simulate", "demo", "launches", "models", "corridor", "montecarlo", "sweep", "optimize", "sensitivity"],
)
def test_every_subcommand_and_flag_has_help(command):
    """Issue 7, '--help': every subcommand a one-line description, every flag a help text that states its
    default when it has one."""
    import argparse

    _, commands = _subparsers()
    sub = commands[command]
    text = sub.format_help()  # also makes the help texts computed on demand
    assert sub.description and "\n" not in sub.description
    for action in sub._actions:
        if isinstance(action, argparse._HelpAction):
            continue
        assert action.help and action.help != argparse.SUPPRESS and "see --help" not in action.help, action
        if action.default not in (None, False, [], argparse.SUPPRESS) and action.nargs != 0:
            assert "default" in action.help, (command, action.option_strings, action.help)
    assert "Traceback" not in text and "%%" not in text


def test_flight_flags_state_units_and_launch1_defaults(capsys):
    """Issue 7, '--help': every flag with its unit and default, the launch-1 values included."""
    assert main(["simulate", "--help"]) == 0
    text = " ".join(capsys.readouterr().out.split())
    for flag, words in {
        "--speed": ("m/s", "default: 15.94"),
        "--angle": ("degrees", "default: 11.77"),
        "--spin": ("Hz", "default: 18.5"),
        "--height": (", m", "default: 1.4"),
        "--dt": (", s", "default: 0.001"),
        "--rtol": ("default: 1e-06",),
        "--max-step": (", s", "default: 0.05"),
        "--t-max": (", s", "default: 120"),
        "--ring": ("xzylo-painted",),
        "--aero": ("k-omega-sst", "transition-sst", "none"),
    }.items():
        after = text.split(f" {flag} ", 1)[1][:300]
        for word in words:
            assert word in after, (flag, word, after)


def test_param_and_uncertainty_help_list_the_valid_names(capsys):
    """Issue 7, '--help': the valid names of --param and --uncertainty are listed (the study parameters,
    and the `table` term with the shape parameters of the tables' family it expands to)."""
    from ringwing.aero.reconstruction import SHAPE_PARAMETERS
    from ringwing.analysis.parameters import PARAMETERS
    from ringwing.analysis.uncertainty import TABLE_TERM

    _, commands = _subparsers()
    for command, flag in (("sweep", "--param"), ("sweep", "--param2"), ("optimize", "--param")):
        commands[command].format_help()
        (action,) = [a for a in commands[command]._actions if flag in a.option_strings]
        assert all(name in action.help for name in PARAMETERS), (command, flag, action.help)
    commands["corridor"].format_help()
    (action,) = [a for a in commands["corridor"]._actions if "--uncertainty" in a.option_strings]
    for name in [*PARAMETERS, f"{TABLE_TERM}=", *SHAPE_PARAMETERS]:
        assert name in action.help, name


# -- issue 7: ignored flags are errors ------------------------------------------------------------

SWEEP_5_6 = ["sweep", "--param", "angle", "--from", "5", "--to", "6", "--step", "1"]


@pytest.mark.parametrize(
    ("args", "fragment"),
    [
        (["simulate", "--dt", "0.01"], "--dt: applies to the fixed-step methods"),
        (["simulate", "--method", "rk45", "--dt", "0.01"], "--rtol or --max-step"),
        (["simulate", "--method", "rk4", "--rtol", "1e-3"], "--rtol: applies to --method rk45"),
        (["simulate", "--method", "euler", "--max-step", "0.01"], "use --dt"),
        (["simulate", "--extrapolate", "clamp"], "--extrapolate: applies to --aero-table"),
        (["montecarlo", "--dt", "0.01"], "--dt"),
        (["corridor", "--method", "ab2", "--rtol", "1e-6"], "--rtol"),
        ([*SWEEP_5_6, "-n", "20"], "--band"),
        ([*SWEEP_5_6, "--band", "none", "--only", "speed"], "--band none"),
        (["montecarlo", "--overwrite"], "--overwrite: applies to --save"),
    ],
)
def test_ignored_flags_are_errors(args, fragment, capsys):
    """Issue 7, 'Nonsense refused': a flag that would be ignored is an error saying which option applies."""
    assert main(args) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and fragment in err[0], err


# -- issue 7: the compile notice ------------------------------------------------------------------


#: Core functions left out of the compile-notice test's cache: the first one `simulate` calls, a
#: function it calls from compiled code (a compilation inside another), and one called after the flight.
COLD_FUNCTIONS = ("launch_check.quiet_launches", "launch_check._clear_above", "summary.torque_flips")


def test_compile_notice_only_when_the_cache_is_cold(tmp_path, capsys):
    """Issue 7: the first flight after installing compiles the core (20-60 s) in silence.

    With a cold numba cache (NUMBA_CACHE_DIR), one line on stderr before compiling; the next
    run, from the warm cache, prints nothing.

    The cache is cold for three of the functions the command flies, not all (issue 16: the test
    takes 9-18 s on the loaded 2-core machine instead of 90 s): the rest is this process's warm
    cache, copied.  The notice listens to
    numba's compile event, which fires for each function that is not in the cache, whichever it is:
    three compilations (one inside another, one after the flight) must still print one line, and
    a cache that holds everything must print none.  Where numba cannot cache the core here, the
    cache is fully cold, as before.
    """
    import os

    from ringwing.cli._notice import NOTICE
    from tests import _core_cache

    assert main(["simulate", "--json"]) == 0  # warms this process's cache with what the command flies
    capsys.readouterr()
    cache_dir = tmp_path / "numba-cache"
    env = {**os.environ, "NUMBA_CACHE_DIR": str(cache_dir)}
    warm = _core_cache.warm_folder()
    if warm is not None:
        root = cache_dir / _core_cache.numba_subfolder()
        _core_cache.copy_folder(warm, root / warm.name, leave_out=COLD_FUNCTIONS)
    args = [sys.executable, "-m", "ringwing", "simulate", "--json"]
    cold = subprocess.run(args, capture_output=True, text=True, timeout=600, env=env)
    assert cold.returncode == 0, cold.stderr
    assert cold.stderr.splitlines() == [NOTICE]
    assert json.loads(cold.stdout)["termination"] == "landed"
    if warm is not None:  # each function left out compiled and is cached now
        assert all(list(root.glob(f"{warm.name}/{name}-*.nbi")) for name in COLD_FUNCTIONS)
    warm_run = subprocess.run(args, capture_output=True, text=True, timeout=120, env=env)
    assert warm_run.returncode == 0 and warm_run.stderr == ""


def test_compile_notice_names_only_the_core(capsys):
    """The notice listens to numba's compile events: only a function of ringwing.core prints it, once;
    where numba cannot cache the core (it compiles in memory every run), the notice says so."""
    import types

    from ringwing.cli import _notice

    def event(module, cached=True):
        func = types.FunctionType((lambda: None).__code__, {})
        func.__module__ = module
        locator = types.SimpleNamespace(get_cache_path=lambda: "/cache")
        cache = types.SimpleNamespace(_impl=types.SimpleNamespace(locator=locator)) if cached else None
        return types.SimpleNamespace(data={"dispatcher": types.SimpleNamespace(py_func=func, _cache=cache)})

    shown = _notice._shown
    try:
        _notice._shown = False
        _notice._show(event("somebody.else"))
        assert capsys.readouterr().err == ""
        _notice._show(event("ringwing.core.integrators"))
        _notice._show(event("ringwing.core.batch"))
        assert capsys.readouterr().err.splitlines() == [_notice.NOTICE]
        _notice._shown = False
        _notice._show(event("ringwing.core.batch", cached=False))
        assert capsys.readouterr().err.splitlines() == [_notice.NOTICE_UNCACHED]
    finally:
        _notice._shown = shown


# -- issue 7: one progress bar per study ----------------------------------------------------------


def _bars(stderr: str) -> int:
    import re

    return len(re.findall(r"\d+/\d+ flights", stderr))


def test_study_bar_adds_every_batch_to_one_bar(capsys):
    """A StudyBar shown to several batches (as run_tasks is to) draws one bar of all their flights."""
    from ringwing.cli._progress import StudyBar

    with StudyBar() as bar:
        for _ in range(3):
            with bar.batch("flights", 10) as part:
                part.start(0)
                part.advance(4)
                part.advance(6)
    err = capsys.readouterr().err
    assert _bars(err) == 1 and "30/30 flights" in err


def test_optimize_progress_draws_one_bar(capsys):
    """Issue 7: `optimize --progress` printed 43 progress bars (one per batch); one study gets one bar,
    of all its flights (the grid, the golden-section points and the optimum, 3 variants each)."""
    args = ["optimize", "--param", "angle", "--from", "2", "--to", "12", "--only", "speed", "--json"]
    assert main([*args, "--progress"]) == 0
    err = capsys.readouterr().err
    assert _bars(err) == 1 and f"{3 * (91 + 2 + 40 + 1)}/{3 * (91 + 2 + 40 + 1)} flights" in err, err


# -- issue 7: one outcome rule for the studies -----------------------------------------------------

SHORT = ["--t-max", "0.5"]  # every flight is still in the air at 0.5 s
STUDIES_NOT_LANDING = {
    "sweep": ["sweep", "--param", "angle", "--from", "5", "--to", "15", "--step", "5", "--only", "speed"],
    "montecarlo": ["montecarlo", "-n", "20", "--only", "speed"],
    "corridor": ["corridor", "--only", "speed"],
    "optimize": ["optimize", "--param", "angle", "--from", "2", "--to", "12", "--only", "speed"],
    "sensitivity": ["sensitivity", "--n-base", "16", "--only", "speed", "--only", "cop"],
}


@pytest.mark.parametrize("study", list(STUDIES_NOT_LANDING))
def test_a_study_whose_flights_do_not_land_exits_1(study, capsys):
    """Issue 7: `sweep ... --t-max 0.5` exited 0 with every row "-", while montecarlo said "only 0 of 100
    flights landed" (exit 2). One rule: the study says that its flights did not land, exit code 1,
    nothing on stdout."""
    assert main([*STUDIES_NOT_LANDING[study], *SHORT]) == 1
    captured = capsys.readouterr()
    err = captured.err.strip().splitlines()
    assert len(err) == 1 and "land" in err[0] and "no result" in err[0], err
    assert captured.out == ""


@pytest.mark.parametrize("study", ["sweep", "montecarlo", "corridor", "sensitivity"])
def test_a_study_counts_why_its_flights_did_not_land(study, capsys):
    """Issue 7: the outcome line counts the flights that did not land by termination reason."""
    assert main([*STUDIES_NOT_LANDING[study], *SHORT]) == 1
    assert "max_time:" in capsys.readouterr().err


def test_a_study_reports_the_flights_that_did_not_land(capsys):
    """Some flights of a Monte Carlo still in the air at --t-max: its statistics stand on the others,
    exit 0, and one line counts the rest by reason."""
    import re

    import ringwing as rw

    nominal = rw.simulate("xzylo-painted", rw.Launch(speed=15.94, angle_deg=11.77, spin_hz=18.5, height=1.4))
    t_max = f"{nominal.summary()['time_aloft_s']:.3f}"  # about half the draws land before it
    assert main(["montecarlo", "-n", "40", "--seed", "1", "--only", "speed", "--t-max", t_max, "--json"]) == 0
    captured = capsys.readouterr()
    landed = json.loads(captured.out)["landed"]
    assert 2 <= landed < 40
    (line,) = captured.err.strip().splitlines()
    assert re.search(rf"{40 - landed} of 40 flights did not land \(max_time: {40 - landed}\)", line), line


# -- issue 7: messages -----------------------------------------------------------------------------


def test_binary_inputs_are_named_as_not_text(tmp_path, capsys):
    """Issue 7, 'Messages': a binary --aero-table or launches --file gave "'utf-8' codec can't decode
    byte 0xd4"; the message names the file and says it is not UTF-8 text."""
    binary = tmp_path / "photo.csv"
    binary.write_bytes(b"\xd4\xff\x00\x89PNG" * 50)
    for args in (["simulate", "--aero-table", str(binary)], ["launches", "--file", str(binary)]):
        assert main(args) == 2
        (line,) = capsys.readouterr().err.strip().splitlines()
        assert str(binary) in line and "is not a UTF-8 text file" in line and "codec" not in line


def test_existing_files_as_folders_are_explained(tmp_path, capsys):
    """Issue 7, 'Messages': `--checkpoint afile` and `demo --out afile` said "afile: File exists"."""
    afile = tmp_path / "afile"
    afile.write_text("x")
    for args in (["montecarlo", "-n", "20", "--checkpoint", str(afile)], ["demo", "--out", str(afile)]):
        assert main(args) == 2
        (line,) = capsys.readouterr().err.strip().splitlines()
        assert "File exists" not in line and "is a file, not a folder" in line and str(afile) in line


def test_messages_write_numbers_plainly():
    """Issue 7, 'Messages': values printed as `np.float64(-5.0)`; the command line writes numbers."""
    from ringwing.cli._messages import cli_words, input_words, plain
    from ringwing.errors import InputError

    assert cli_words("uncertainty of speed: np.float64(-5.0) is not allowed") == (
        "uncertainty of speed: -5.0 is not allowed"
    )
    # issue 16: the field and the remedy come from the error's structure, not from its text
    assert input_words(InputError("angle_deg", "95.0 deg is outside")) == "--angle: 95.0 deg is outside"
    clamp = input_words(InputError("aoa", "load it with {remedy:clamp} to extend it"))
    assert clamp == "aoa: load it with --extrapolate clamp to extend it"
    assert str(InputError("aoa", "load it with {remedy:clamp}")) == "aoa: load it with extrapolate='clamp'"
    assert cli_words("angle_deg: 95.0 deg is outside") == "angle_deg: 95.0 deg is outside"  # no rewriting
    assert [plain(v) for v in (15.94, 1e-6, -5.0, 2000)] == ["15.94", "1e-06", "-5", "2000"]


def test_an_interrupt_is_one_line_and_exit_130(monkeypatch, capsys):
    """A Ctrl-C: exit code 130 and one line; a study's interrupt says what its checkpoint kept, in the
    command line's words (its ``message``)."""
    import ringwing.cli as cli

    class StudyInterrupted(KeyboardInterrupt):
        message = "interrupted: 3 of 6 chunks kept in ck (rerun the same command to resume)"

    cases = [
        (KeyboardInterrupt(), "ringwing: interrupted"),
        (StudyInterrupted("checkpoint=DIR"), f"ringwing: {StudyInterrupted.message}"),
    ]
    for raised, line in cases:

        def interrupted(args, raised=raised):
            raise raised

        monkeypatch.setitem(cli.COMMANDS, "models", interrupted)
        assert main(["models"]) == 130
        assert capsys.readouterr().err.strip().splitlines() == [line]


def test_docs_cli_lists_the_commands_as_help_does(capsys):
    """docs/cli.md shows the grouped command list of `ringwing --help`, verbatim."""
    import re

    doc = (Path(__file__).resolve().parents[1] / "docs" / "cli.md").read_text()
    block = re.search(r"```\n(flights:\n.*?)```", doc, flags=re.S).group(1).strip()
    assert main(["--help"]) == 0
    assert block in capsys.readouterr().out


def test_a_warning_is_one_line_in_the_flags_words(monkeypatch, capsys):
    """A warning of the API shows as one line (not Python's `file:line: UserWarning:` and the source)."""
    import warnings

    import ringwing.cli as cli
    from ringwing.errors import FieldWarning

    def warns(args):
        # issue 16: a warning about an input carries its field, which the command line words as its flag
        warnings.warn(FieldWarning("speed", "340.0 m/s is beyond the incompressible model"), stacklevel=1)
        return 0

    monkeypatch.setitem(cli.COMMANDS, "models", warns)
    with warnings.catch_warnings():
        warnings.simplefilter("always")  # as outside the test suite, which makes warnings errors
        assert main(["models"]) == 0
    assert capsys.readouterr().err.splitlines() == [
        "ringwing: warning: --speed: 340.0 m/s is beyond the incompressible model"
    ]


def test_a_reader_that_leaves_early_gets_no_error_message():
    """``ringwing launches | head -1``: a closed pipe ends the command quietly (exit 141, no message)."""
    import os

    read_end, write_end = os.pipe()
    os.close(read_end)  # the reader is gone before the command writes anything
    try:
        command = [sys.executable, "-m", "ringwing", "models"]
        done = subprocess.run(command, stdout=write_end, stderr=subprocess.PIPE, timeout=120)
    finally:
        os.close(write_end)
    assert done.stderr == b"", done.stderr
    assert done.returncode == 141
