"""Repository-level checks: the README's commands, lint, and the lazy, layered imports."""

import ast
import re
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
SRC = ROOT / "src" / "ringwing"


def readme_commands():
    blocks = re.findall(r"```bash\n(.*?)```", (ROOT / "README.md").read_text(), flags=re.S)
    return [b.strip() for b in blocks[:2]]


def test_quick_start_is_two_commands_and_ci_runs_the_test_one():
    demo, tests = readme_commands()
    assert "\n" not in demo and "\n" not in tests
    assert demo.endswith("ringwing demo") and "pytest" in tests
    ci = (ROOT / ".ci" / "run").read_text().splitlines()
    assert tests in ci, "the README's test command must be a line of .ci/run"


def test_ruff_is_clean():
    import ruff  # noqa: F401  (part of the test extra: a missing ruff is a failure, not a skip)

    result = subprocess.run(
        [sys.executable, "-m", "ruff", "check", "src", "tests", "benchmarks"],
        cwd=ROOT,
        capture_output=True,
        text=True,
    )
    assert result.returncode == 0, result.stdout + result.stderr


def test_import_ringwing_is_light():
    """`import ringwing` must not pull in the heavy parts (numba, scipy, pandas, matplotlib)."""
    heavy = "('numba', 'scipy', 'pandas', 'matplotlib')"
    code = f"import sys, ringwing; print(','.join(m for m in {heavy} if m in sys.modules))"
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert result.stdout.strip() == ""


def imported_modules(path):
    tree = ast.parse(path.read_text())
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            yield from (alias.name.split(".")[0] for alias in node.names)
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            yield node.module.split(".")[0]


@pytest.mark.parametrize("path", sorted((SRC / "core").glob("*.py")), ids=lambda p: p.name)
def test_core_is_pure_numerics(path):
    """The core imports only numpy, numba and the standard library: no pandas, plotting or I/O layers."""
    allowed = {"numpy", "numba", "math", "typing", "__future__", "hashlib", "pathlib"}
    assert set(imported_modules(path)) <= allowed


@pytest.mark.parametrize("path", sorted((SRC / "plotting").glob("*.py")), ids=lambda p: p.name)
def test_plotting_never_simulates(path):
    text = path.read_text()
    assert "simulate(" not in text and "integrate(" not in text
