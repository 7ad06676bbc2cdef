"""Every command line of the README and of docs/usage.md runs as it stands (issue 17, 'README').

The README's command section moved to docs/usage.md when the README became a landing page
(issue 20); both are read.  Each ``ringwing ...`` line of their shell blocks runs through the
installed script, in a folder that holds the clone's ``src`` and ``tests/data`` (the paths the
lines name), and must exit 0; ``ringwing app`` serves until Ctrl-C, so it is started, seen to
print its URL and interrupted (exit 130).  The quick start's lines (a new virtual environment,
an install) are what CI's ``.ci/run`` itself runs.  A synopsis line (``[--flag]``) in a README
shell block is an error: those live in docs/cli.md.
"""

from __future__ import annotations

import os
import re
import shlex
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
README = ROOT / "README.md"
#: The files whose shell blocks are pasted by readers: the README and the page its commands moved to.
COMMAND_FILES = (README, ROOT / "docs" / "usage.md")
SCRIPT = Path(sys.executable).with_name("ringwing")


def shell_lines() -> list[str]:
    blocks = [
        block
        for path in COMMAND_FILES
        for block in re.findall(r"```bash\n(.*?)```", path.read_text(), flags=re.S)
    ]
    return [line.strip() for block in blocks for line in block.splitlines() if line.strip()]


COMMANDS = [line for line in shell_lines() if line.startswith("ringwing ")]


def test_every_shell_line_is_a_whole_command():
    for line in shell_lines():
        if line.startswith("#"):  # a comment, as pasted it does nothing
            continue
        assert not re.search(r"\[--|\.\.\.|\|", line.replace("||", "")), f"a synopsis, not a command: {line}"
        assert line.startswith(("ringwing ", "python3 -m venv")), line
    assert len(COMMANDS) >= 15


@pytest.fixture(scope="module")
def clone(tmp_path_factory):
    folder = tmp_path_factory.mktemp("clone")
    (folder / "src").symlink_to(ROOT / "src")
    (folder / "tests").mkdir()
    (folder / "tests" / "data").symlink_to(ROOT / "tests" / "data")
    return folder


@pytest.mark.skipif(not SCRIPT.is_file(), reason=f"no installed ringwing script beside {sys.executable}")
@pytest.mark.parametrize("line", COMMANDS)
def test_readme_command_runs(line, clone):
    args = shlex.split(line)[1:]
    if args[0] == "app":
        with subprocess.Popen(
            [str(SCRIPT), *args, "--no-browser"], cwd=clone, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
            start_new_session=True, text=True,
        ) as process:  # fmt: skip
            try:
                url = process.stdout.readline()
                assert url.startswith("http://127.0.0.1:"), url
                os.killpg(process.pid, signal.SIGINT)
                process.communicate(timeout=30)
                assert process.returncode == 130
            finally:
                if process.poll() is None:
                    os.killpg(process.pid, signal.SIGKILL)
                    process.communicate()
        return
    # as pasted into a shell, with the environment active (its globs expanded by the shell)
    env = {**os.environ, "PATH": f"{SCRIPT.parent}{os.pathsep}{os.environ.get('PATH', '')}"}
    start = time.monotonic()
    done = subprocess.run(line, shell=True, cwd=clone, env=env, capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, (line, done.stderr[-2000:])
    assert time.monotonic() - start < 120, line
