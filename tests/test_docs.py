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
    # not -q: MkDocs's -q drops warnings before --strict counts them (a broken reference passed)
    done = subprocess.run(
        [sys.executable, "-m", "mkdocs", "build", "--strict", "-d", str(folder)],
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


def test_no_cross_reference_of_the_docstrings_is_broken(site):
    roles = check_site.cross_references(site)
    assert roles["broken"] == []
    assert len(roles["linked"]) > 250  # 300 of 522 on 2026-12-22; the others name internal code
    linked = {row["resolved"] for row in roles["linked"]}
    assert "ringwing.analysis.simulate_many" in linked  # :func:`simulate_many` in ringwing.analysis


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


# ------------------------------------------------ cross-references (docs/hooks/sphinx_roles.py)


def _load_hook(name):
    pytest.importorskip("mkdocs", reason="the docs extra: pip install '.[docs]'")
    spec = importlib.util.spec_from_file_location(name, ROOT / "docs" / "hooks" / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


OBJECTS = {
    "ringwing.analysis.simulate_many",
    "ringwing.analysis.combine",
    "ringwing.Ring",
    "ringwing.Ring.preset",
    "ringwing.experiment.video.locate.locate",
}


@pytest.mark.parametrize(
    ("role", "target", "module", "cls", "expected"),
    [
        # Sphinx's PythonDomain.find_obj, search mode 0: the name, class.name, module.name, module.class.name
        ("func", "simulate_many", "ringwing.analysis", None, "ringwing.analysis.simulate_many"),
        ("func", "ringwing.analysis.simulate_many", "ringwing.core", None, "ringwing.analysis.simulate_many"),
        ("meth", "preset", "ringwing", "Ring", "ringwing.Ring.preset"),
        ("meth", "Ring.preset", "ringwing", None, "ringwing.Ring.preset"),
        ("func", "simulate_many", "ringwing.core", None, None),
        # a module only by its full name ...
        ("mod", "combine", "ringwing.analysis", None, None),
        # ... or, with a leading dot (search mode 1), relative to the module, then by its ending
        ("mod", ".combine", "ringwing.analysis", None, "ringwing.analysis.combine"),
        (
            "func",
            ".locate.locate",
            "ringwing.experiment.video",
            None,
            "ringwing.experiment.video.locate.locate",
        ),
        ("func", ".locate", "ringwing.app", None, "ringwing.experiment.video.locate.locate"),
        ("func", ".nowhere", "ringwing.analysis", None, None),
    ],
)
def test_roles_resolve_as_sphinx_resolves_them(role, target, module, cls, expected):
    roles = _load_hook("sphinx_roles")
    assert roles.resolve(role, target, module, cls, OBJECTS) == expected


def test_a_module_of_an_extra_not_installed_is_in_the_code(tmp_path, monkeypatch):
    """``pip install '.[docs]'`` without dash: ``ringwing.app.layout`` cannot import, but it is code."""
    package = tmp_path / "extra_pkg"
    package.mkdir()
    (package / "__init__.py").write_text("")
    (package / "needs_extra.py").write_text("raise ImportError('an optional dependency is missing')\n")
    monkeypatch.syspath_prepend(str(tmp_path))
    roles = _load_hook("sphinx_roles")
    assert roles.in_code("extra_pkg.needs_extra")
    assert not roles.in_code("extra_pkg.not_there") and not roles.in_code("extra_pkg.NOT_THERE")


def test_a_role_naming_nothing_is_broken_and_one_naming_code_is_not():
    roles = _load_hook("sphinx_roles")
    assert roles.in_code("ringwing.core.layout.QW") and roles.in_code("ringwing.core.layout")
    assert not roles.in_code("ringwing.core.layout.NOT_THERE") and not roles.in_code("ringwing.no_module")

    class Page:
        class file:
            src_uri = "reference/analysis.md"

    owner = "ringwing.analysis.corridor"  # documented in ringwing.analysis, defined in .uncertainty
    linked, coded, source = roles._resolve_everywhere("func", "simulate_many", owner, Page, OBJECTS)
    assert linked == "ringwing.analysis.simulate_many" and source.endswith("uncertainty.py")
    # draws_for_percentile: a function of ringwing.analysis.uncertainty without a reference entry
    linked, coded, _ = roles._resolve_everywhere("func", "draws_for_percentile", owner, Page, OBJECTS)
    assert linked is None and coded == "ringwing.analysis.uncertainty.draws_for_percentile"
    assert roles._resolve_everywhere("class", "ValueError", owner, Page, OBJECTS)[1] == "builtins.ValueError"
    assert roles._resolve_everywhere("func", "simulate_mnay", owner, Page, OBJECTS)[:2] == (None, None)


# ------------------------------------------------ units in the reference (docs/hooks/check_site.py)


def test_every_documented_quantity_of_the_public_api_states_its_unit():
    pytest.importorskip("griffe", reason="the docs extra: pip install '.[docs]'")
    quantities = check_site.documented_quantities()
    names = {(path, name) for path, name, _kind, _text in quantities}
    assert ("ringwing.flight.simulate", "rtol") in names and ("ringwing.launch.Launch", "speed") in names
    assert len(quantities) > 150
    assert check_site.quantities_without_units(quantities) == []


def test_a_quantity_without_a_unit_is_reported():
    griffe = pytest.importorskip("griffe", reason="the docs extra: pip install '.[docs]'")
    code = '''
def throw(height, height_m, speed, cl, fraction, seed, spin):
    """Throw.

    Parameters
    ----------
    height : float
        Height of the release.
    height_m : float
        Height of the release.
    speed : float
        Speed of the release, m/s.
    cl : ndarray
        Lift coefficient.
    fraction : float
        Of the maximum.
    seed : int
        The seed (an int: not a quantity).
    spin : float
        As for :func:`ringwing.simulate`.

    Returns
    -------
    float
        The distance.
    """
'''
    module = griffe.visit("throws", filepath=Path("throws.py"), code=code, docstring_parser="numpy")
    quantities = check_site.documented_quantities({"throws.throw": module["throw"]})
    assert [name for _path, name, _kind, _text in quantities] == [
        "height", "height_m", "speed", "cl", "fraction", "spin", "return",
    ]  # fmt: skip
    assert check_site.quantities_without_units(quantities) == [
        "throws.throw: height (float)",
        "throws.throw: return (float)",
    ]


# ------------------------------------------------ the figures shipped in docs/ (docs/check_figures.py)


def _check_figures():
    spec = importlib.util.spec_from_file_location("check_figures", ROOT / "docs" / "check_figures.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_every_shipped_figure_has_a_maker_or_a_reason():
    figures = _check_figures()
    made = {name for _command, files in figures.MAKERS.values() for name in files}
    assert figures.shipped_figures() - made == set(figures.NOT_CHECKED)
    assert {"figures/sobol.png", "launch1.png", "disc_demo.png", "reliability.png"} <= made


def test_a_changed_figure_is_out_of_date_and_a_redrawn_one_is_not(tmp_path):
    matplotlib = pytest.importorskip("matplotlib")
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    figures = _check_figures()

    def draw(path, height):
        fig, ax = plt.subplots(figsize=(4, 3))
        ax.bar(["a", "b"], [1.0, height])
        ax.set_ylim(0, 2)
        fig.savefig(path, dpi=90)
        plt.close(fig)

    draw(tmp_path / "shipped.png", 1.0)
    draw(tmp_path / "same.png", 1.0)
    draw(tmp_path / "taller.png", 1.02)  # a bar 2 % taller: a few pixel rows
    assert figures.compare(tmp_path / "shipped.png", tmp_path / "same.png") == (True, "identical")
    same, how = figures.compare(tmp_path / "shipped.png", tmp_path / "taller.png")
    assert not same and how.startswith("out of date"), how
    # one pixel off by more than the tolerance passes; the file is no longer byte-identical
    from PIL import Image

    image = Image.open(tmp_path / "shipped.png").convert("RGBA")
    image.putpixel((5, 5), (0, 0, 0, 255))
    image.save(tmp_path / "one_pixel.png")
    same, how = figures.compare(tmp_path / "shipped.png", tmp_path / "one_pixel.png")
    assert same and how.startswith("within tolerance"), how


def _build_small_site(tmp_path, docstring):
    """A site of one module whose ``f`` has ``docstring``, built --strict with the roles hook."""
    (tmp_path / "src" / "tinypkg").mkdir(parents=True)
    (tmp_path / "src" / "tinypkg" / "__init__.py").write_text(
        f'def f():\n    """{docstring}"""\n\n\ndef g():\n    """The other one."""\n'
    )
    (tmp_path / "docs").mkdir()
    (tmp_path / "docs" / "index.md").write_text("# tiny\n\n::: tinypkg\n")
    hook = (ROOT / "docs" / "hooks" / "sphinx_roles.py").as_posix()
    (tmp_path / "mkdocs.yml").write_text(
        "site_name: tiny\nplugins:\n  - mkdocstrings:\n      handlers:\n        python:\n"
        "          paths: [src]\n          options:\n            docstring_style: numpy\n"
        f"hooks:\n  - {hook}\n"
    )
    return subprocess.run(
        [sys.executable, "-m", "mkdocs", "build", "--strict", "-d", str(tmp_path / "site")],
        cwd=tmp_path, capture_output=True, text=True, check=False, timeout=300,
        env=dict(os.environ, NO_MKDOCS_2_WARNING="1", PYTHONPATH=str(tmp_path / "src")),
    )  # fmt: skip


def test_a_broken_reference_fails_the_strict_build_naming_it(tmp_path):
    pytest.importorskip("mkdocs", reason="the docs extra: pip install '.[docs]'")
    done = _build_small_site(tmp_path, "Calls :func:`g` and :func:`gee`.")
    assert done.returncode != 0
    assert "the docstring of tinypkg.f" in done.stderr and ":func:`gee`" in done.stderr, done.stderr
    assert "__init__.py" in done.stderr and ":func:`g`" not in done.stderr


def test_a_relative_reference_becomes_a_link(tmp_path):
    pytest.importorskip("mkdocs", reason="the docs extra: pip install '.[docs]'")
    done = _build_small_site(tmp_path, "Calls :func:`g` (:func:`~tinypkg.g`).")
    assert done.returncode == 0, done.stderr
    page = (tmp_path / "site" / "index.html").read_text()
    assert page.count('href="#tinypkg.g"><code>g</code></a>') == 2
