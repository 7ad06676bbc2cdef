"""The documentation site (issue 20): a strict MkDocs build, every page, every public name in the reference.

The build here runs with ``RINGWING_DOCS_RUN=0`` (the gallery's scripts and the tutorials are not
executed: about 15 s instead of 1.5 min); ``.ci/run`` builds the whole site, running them, and
checks it with the same ``docs/hooks/check_site.py``.
"""

import importlib.util
import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


def _check_site():
    spec = importlib.util.spec_from_file_location("check_site", ROOT / "docs" / "hooks" / "check_site.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


check_site = _check_site()


@pytest.fixture(scope="module")
def site(tmp_path_factory):
    pytest.importorskip("mkdocs", reason="the docs extra: pip install '.[docs]'")
    folder = tmp_path_factory.mktemp("site")
    env = dict(os.environ, RINGWING_DOCS_RUN="0", NO_MKDOCS_2_WARNING="1")
    done = subprocess.run(
        [sys.executable, "-m", "mkdocs", "build", "--strict", "-q", "-d", str(folder)],
        cwd=ROOT, env=env, capture_output=True, text=True, check=False, timeout=600,
    )  # fmt: skip
    assert done.returncode == 0, f"mkdocs build --strict failed:\n{done.stderr[-4000:]}"
    return folder


def test_strict_build_has_every_page(site):
    pages = check_site.site_pages(site)
    expected = check_site.expected_pages()
    assert pages == expected, (sorted(expected - pages), sorted(pages - expected))
    # the existing guides, the reference, six tutorials and twelve examples with their index
    for page in ("physics/", "architecture/", "reference/ringwing/", "tutorials/first_flight/", "gallery/"):
        assert page in pages
    assert sum(page.startswith("tutorials/") for page in pages) == 7
    scripts = list((ROOT / "examples").glob("*.py"))
    assert sum(page.startswith("gallery/") for page in pages) == 1 + len(scripts)
    assert len(pages) >= 50


def test_every_public_name_has_a_reference_entry(site):
    names = check_site.public_names()
    assert "ringwing.simulate" in names and "ringwing.analysis.corridor" in names
    assert len(names) > 200
    assert check_site.missing_names(site) == []


def test_a_name_missing_from_the_inventory_is_reported(site, monkeypatch):
    documented = check_site.inventory(site)
    assert "ringwing.analysis.monte_carlo" in documented
    dropped = documented - {"ringwing.analysis.monte_carlo", "ringwing.analysis.uncertainty.monte_carlo"}
    monkeypatch.setattr(check_site, "inventory", lambda _site: dropped)
    assert check_site.missing_names(site) == ["ringwing.analysis.monte_carlo"]


def test_examples_are_eight_to_twelve_scripts_each_with_a_title():
    scripts = sorted((ROOT / "examples").glob("*.py"))
    assert 8 <= len(scripts) <= 12
    for path in scripts:
        first_line = path.read_text().split("\n", 1)[0]
        assert first_line.startswith('"""') and len(first_line) > 6, path.name
