"""Ctrl-C at any moment (issue 17, item 6): every command exits 130 with one line, never a traceback.

Each command runs as a user runs it: the installed ``ringwing`` script under a pseudo-terminal, in
a session of its own, and gets a SIGINT to its process group after a delay, as a terminal's Ctrl-C
sends it.  The signal lands at 0.3 s and half-way through the command's own run time, measured
first in the same test: a Ctrl-C in the command's last milliseconds, after its work, may find the
process already ending, and is not what this checks (a clean-clone CI run once sent one to
``launches`` at 1.0 s of its 1.2 s and saw exit 0).  The window before the interpreter runs the
entry point (its own start-up, about 40 ms) is not covered.
"""

from __future__ import annotations

import math
import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

SCRIPT = Path(sys.executable).with_name("ringwing")
REAL = Path(__file__).parent / "data" / "real"  # OpenCV's sample footage with a ball (README there)

COMMANDS = {
    "simulate": ["simulate"],
    "launches": ["launches"],
    "calibrate": ["calibrate"],
    # montecarlo once ended with SIGSEGV here (a Ctrl-C while numba boxed the batch's returned
    # tuple; the batch now fills arrays it is given, ringwing.core.batch.fly_batch)
    "montecarlo": ["montecarlo", "--no-progress"],
    "sweep": ["sweep", "--param", "angle", "--from", "0", "--to", "40", "--step", "0.5", "--no-progress"],
    "app": ["app", "--no-browser"],
    "demo": ["demo", "--out", "{tmp}/demo"],
    "figures": ["figures", "--out", "{tmp}/figures", "--only", "trajectory-3d", "launch-angle"],
    "corridor": ["corridor", "--no-progress"],
    "optimize": ["optimize", "--param", "angle", "--from", "0", "--to", "30", "--no-progress"],
    "sensitivity": ["sensitivity", "--n-base", "64", "--no-progress"],
    "compare": ["compare"],
    "track-video": ["track-video", str(REAL / "toss15.mp4")],
    # not tracks: it reads a project in 0.5-0.9 s, too short to be signalled inside its work
    "aero solve": [
        *("aero", "solve", "--diameter", "0.097", "--chord", "0.0545", "--panels", "200,40"),
        *("--te-waves", "5", "--te-amplitude", "0.006", "--out", "{tmp}/table.csv"),
    ],
}
#: The first signal's delay, and the least time left to the command's natural end at a signal.
FIRST_DELAY_S = 0.3
MARGIN_S = 0.3
#: A command still running this long (the explorer's server) counts as endless: it is signalled
#: at 0.3 s and at 1 s (every other command here ends within about 3 s on the 2-core machine).
LONGEST_RUN_S = 5
#: A Ctrl-C that lands while numba compiles takes effect when the compilation ends (it runs in
#: LLVM, which Python cannot interrupt): the core is warmed first (below), and a child that still
#: compiles something is given this long.
EXIT_TIMEOUT_S = 240


@pytest.fixture(scope="module", autouse=True)
def warm_core():
    """Compile (or load) what the commands fly, in this process, before any child runs.

    The children then load the machine code from numba's cache, and a SIGINT lands in their work,
    not in a compilation (the explorer's warm-up flies a corridor and draws it).
    """
    from ringwing.app import server

    server.warm()


def run_time(args, cwd) -> float:
    """Seconds ``ringwing args`` runs uninterrupted (infinity past :data:`LONGEST_RUN_S`)."""
    start = time.perf_counter()
    process = subprocess.Popen(
        [str(SCRIPT), *args],
        stdin=subprocess.DEVNULL,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
        start_new_session=True,
        cwd=cwd,
    )
    try:
        process.wait(timeout=LONGEST_RUN_S)
        return time.perf_counter() - start
    except subprocess.TimeoutExpired:
        return float("inf")
    finally:
        if process.poll() is None:
            os.killpg(process.pid, signal.SIGKILL)
            process.wait()


def delays_s(duration_s: float) -> list[float]:
    """The moments to signal a command that runs ``duration_s``: early, and half-way (1 s if endless)."""
    candidates = (FIRST_DELAY_S, duration_s / 2 if math.isfinite(duration_s) else 1.0)
    return sorted({d for d in candidates if d >= FIRST_DELAY_S and d <= duration_s - MARGIN_S})


def interrupted(args, delay, cwd) -> tuple[bool, int, list[str]]:
    """(running at the signal, exit code, stderr lines) of ``ringwing args`` signalled after ``delay``."""
    master, slave = os.openpty()
    process = subprocess.Popen(
        [str(SCRIPT), *args],
        stdin=slave,
        stdout=slave,
        stderr=subprocess.PIPE,
        start_new_session=True,
        cwd=cwd,
    )
    os.close(slave)
    try:
        time.sleep(delay)
        running = process.poll() is None
        if running:
            os.killpg(process.pid, signal.SIGINT)
        _, err = process.communicate(timeout=EXIT_TIMEOUT_S)
        return running, process.returncode, err.decode(errors="replace").strip().splitlines()
    finally:
        if process.poll() is None:
            os.killpg(process.pid, signal.SIGKILL)
        process.communicate()  # the pipe closed, whatever happened
        os.close(master)


@pytest.mark.skipif(not SCRIPT.is_file(), reason=f"no installed ringwing script beside {sys.executable}")
@pytest.mark.parametrize("name", sorted(COMMANDS))
def test_ctrl_c_is_one_line_and_exit_130(name, tmp_path):
    args = [a.format(tmp=tmp_path) for a in COMMANDS[name]]
    duration = run_time(args, tmp_path)
    for folder in ("demo", "figures"):
        shutil.rmtree(tmp_path / folder, ignore_errors=True)
    delays = delays_s(duration)
    assert delays, f"{name} runs {duration:.2f} s: too short to be interrupted in its work"
    signalled = 0
    for delay in delays:
        running, code, err = interrupted(args, delay, tmp_path)
        if not running:
            continue
        signalled += 1
        assert code == 130, (name, delay, code, err)
        assert err and err[-1].startswith("ringwing: interrupted"), (name, delay, err)
        assert not any("Traceback" in line or line.startswith("KeyboardInterrupt") for line in err), err
        # nothing half-written: a multi-file output is all or none, and no temporary file is left
        leftovers = [p.name for p in tmp_path.rglob(".*.tmp*")]
        assert leftovers == [], leftovers
        for folder, whole in (("demo", 3), ("figures", 2)):
            if (tmp_path / folder).exists():
                assert len(list((tmp_path / folder).iterdir())) in (0, whole)  # the set, or none of it
                shutil.rmtree(tmp_path / folder)
    assert signalled, f"{name} (uninterrupted {duration:.2f} s) had ended at every signal {delays}"
