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


#: A ``docs/...`` path as code and text name it: repository-relative (not inside a URL or a
#: longer path), ending at the last letter, digit, underscore or glob star (not the full stop
#: of a sentence); ``docs/`` alone (the folder) is no path to a file.
DOCS_PATH = re.compile(r"(?<![\w./-])docs/[\w.*/-]*[\w*]")
#: Paths named on purpose that need not exist in the repository, with the reason: only
#: outputs a command writes.  None at present (docs/figures.py rewrites figures that are
#: committed, so they exist).
GENERATED_DOCS_PATHS: dict[str, str] = {}
SKIPPED_PARTS = {"__pycache__", ".pytest_cache", ".ruff_cache", ".hypothesis"}


def files_naming_docs():
    """src/, tests/, benchmarks/ (every text file), docs/*.md, docs/*.py and README.md."""
    trees = [p for top in ("src", "tests", "benchmarks") for p in sorted((ROOT / top).rglob("*"))]
    for path in [
        *trees,
        *sorted((ROOT / "docs").glob("*.md")),
        *sorted((ROOT / "docs").glob("*.py")),
        ROOT / "README.md",
    ]:
        if (
            not path.is_file()
            or SKIPPED_PARTS & set(path.parts)
            or any(p.endswith(".egg-info") for p in path.parts)
        ):
            continue
        try:
            yield path, path.read_text(encoding="utf-8")
        except UnicodeDecodeError:  # binary data (spline .npz files)
            continue


def named_docs_paths():
    """``{docs path: [file:line, ...]}`` of every docs/... path named in :func:`files_naming_docs`."""
    named: dict[str, list[str]] = {}
    for path, text in files_naming_docs():
        for number, line in enumerate(text.splitlines(), start=1):
            for match in DOCS_PATH.finditer(line):
                named.setdefault(match.group(), []).append(f"{path.relative_to(ROOT)}:{number}")
    return named


def test_named_docs_paths_exist():
    """Every docs/... path the code, tests, benchmarks and documentation name is in the repository
    (a glob such as docs/*.png must match at least one file)."""
    named = named_docs_paths()
    assert "docs/studies.md" in named and "docs/launch1.png" in named  # the scan sees README and src
    missing = {
        name: places
        for name, places in named.items()
        if name not in GENERATED_DOCS_PATHS
        and not (any(ROOT.glob(name)) if "*" in name else (ROOT / name).is_file())
    }
    assert not missing, "docs paths named but not in the repository: " + "; ".join(
        f"{name} (named at {', '.join(places)})" for name, places in sorted(missing.items())
    )


def test_docs_path_pattern():
    found = DOCS_PATH.findall(
        "see docs/studies.md. Figures in docs/: docs/*.png, https://example.org/docs/x.md, "
        "src/docs/y.py, (docs/figures.py)"
    )
    assert found == ["docs/studies.md", "docs/*.png", "docs/figures.py"]


def test_license_citation_and_changelog_ship_with_the_package():
    """Issue 7 'Packaging': pyproject says MIT, so the repository has the MIT LICENSE and the installed
    distribution carries it; CITATION.cff cites the software and the paper; CHANGELOG.md records this
    release and the table version it ships."""
    import importlib.metadata

    import ringwing
    from ringwing.aero.reconstruction import VERSION

    assert (ROOT / "LICENSE").read_text().startswith("MIT License")
    dist = importlib.metadata.distribution("ringwing")
    assert dist.version == ringwing.__version__
    assert any(str(f).endswith("LICENSE") for f in dist.files or [])
    citation = (ROOT / "CITATION.cff").read_text()
    assert "cff-version: 1.2.0" in citation and f"version: {ringwing.__version__}" in citation
    assert "Theoretical and Experimental Investigation into the flight of an X-Zylo" in citation
    changelog = (ROOT / "CHANGELOG.md").read_text()
    assert f"## {ringwing.__version__} " in changelog and f"version {VERSION}" in changelog


def test_all_extra_installs_every_extra():
    """Issue 7: pip install "ringwing[all]" brings every optional extra (test and docs tooling excepted)."""
    import tomllib

    extras = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]["optional-dependencies"]
    everything = extras["all"][0]
    for name in extras:
        if name not in ("all", "test", "docs"):
            assert name in everything, f"extra {name!r} is missing from ringwing[all]"


def test_ci_keeps_the_users_environment():
    """Issue 7: .ci/run used to begin with rm -rf .venv, deleting the quick start's environment; it
    now runs the README's command in a copy of the checkout."""
    ci = (ROOT / ".ci" / "run").read_text()
    assert "rm -rf .venv" not in ci and 'cd "$work"' in ci
