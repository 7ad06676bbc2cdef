"""Check a built site: every page there, every public name in the API reference, the gallery's times.

Run after ``mkdocs build --strict -d SITE``:  ``python docs/hooks/check_site.py SITE``.  It prints
the page count and the number of public names checked, and exits 1 naming what is missing:

* pages: the site has one page per Markdown file under docs/ and one per
  ``examples/*.py`` plus the gallery's index and the home page (the hook makes those from
  examples/ and README.md);
* names: every name of :data:`PUBLIC_MODULES`' ``__all__``, and every public function and class
  defined in :data:`MODULES_WITHOUT_ALL`, is an object of the site's ``objects.inv`` (mkdocstrings'
  inventory), under the name it is exported by or where it is defined;
* times: every gallery script ran in under :data:`SCRIPT_LIMIT_S` when the site was built;
* tutorials: each ran and drew at least one figure.
"""

from __future__ import annotations

import importlib
import inspect
import json
import sys
import zlib
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
#: Modules whose ``__all__`` is their public API.
PUBLIC_MODULES = (
    "ringwing",
    "ringwing.aero",
    "ringwing.aero.solver",
    "ringwing.analysis",
    "ringwing.experiment",
    "ringwing.experiment.camera",
    "ringwing.experiment.video",
    "ringwing.plotting",
    "ringwing.errors",
    "ringwing.parameters",
    "ringwing.app",
    "ringwing.cli",
)
#: Public modules without ``__all__``: their public functions and classes are checked.
MODULES_WITHOUT_ALL = ("ringwing.results", "ringwing.validity")
#: The issue's limit on one gallery script, s.
SCRIPT_LIMIT_S = 30.0


def inventory(site: Path) -> set[str]:
    """The object names of the site's Sphinx-format inventory (``objects.inv``)."""
    data = (site / "objects.inv").read_bytes()
    header_end = 0
    for _ in range(4):  # four header lines, then the zlib-compressed body
        header_end = data.index(b"\n", header_end) + 1
    body = zlib.decompress(data[header_end:]).decode("utf-8")
    return {line.split(" ", 1)[0] for line in body.splitlines() if line.strip()}


def public_names() -> dict[str, object]:
    """``{exported name: object}`` of every public name the reference must have."""
    names = {}
    for module_name in PUBLIC_MODULES:
        module = importlib.import_module(module_name)
        for name in module.__all__:
            names[f"{module_name}.{name}"] = getattr(module, name)
    for module_name in MODULES_WITHOUT_ALL:
        module = importlib.import_module(module_name)
        for name, value in vars(module).items():
            defined_here = getattr(value, "__module__", None) == module_name
            if (
                not name.startswith("_")
                and defined_here
                and (inspect.isfunction(value) or inspect.isclass(value))
            ):
                names[f"{module_name}.{name}"] = value
    return names


def _where_defined(value) -> str | None:
    if inspect.ismodule(value):
        return value.__name__
    module, qualname = getattr(value, "__module__", None), getattr(value, "__qualname__", None)
    return f"{module}.{qualname}" if module and qualname else None


def missing_names(site: Path) -> list[str]:
    """Public names with no entry in the site's inventory."""
    documented = inventory(site)
    return [
        name
        for name, value in public_names().items()
        if name not in documented and _where_defined(value) not in documented
    ]


def expected_pages() -> set[str]:
    """The pages the site must have, as URL paths (``physics/``, ``gallery/corridor/``)."""
    pages = set()
    for path in (ROOT / "docs").rglob("*.md"):
        relative = path.relative_to(ROOT / "docs").with_suffix("")
        if relative.parts[0] == "hooks":
            continue
        parts = relative.parts[:-1] if relative.name == "index" else relative.parts
        pages.add("".join(part + "/" for part in parts))
    pages |= {f"gallery/{path.stem}/" for path in (ROOT / "examples").glob("*.py")} | {"gallery/", ""}
    return pages


def site_pages(site: Path) -> set[str]:
    """The pages built, as URL paths: each page is a folder's ``index.html`` (directory URLs)."""
    return {
        "".join(part + "/" for part in path.relative_to(site).parts[:-1])
        for path in site.rglob("index.html")
        if path.relative_to(site).parts[0] not in ("assets", "search")
    }


def slow_scripts(site: Path) -> dict[str, float]:
    """Gallery scripts that took :data:`SCRIPT_LIMIT_S` or longer when the site was built."""
    times = json.loads((site / "gallery" / "timings.json").read_text(encoding="utf-8"))
    return {name: seconds for name, seconds in times.items() if seconds >= SCRIPT_LIMIT_S}


def tutorials_without_figures(site: Path) -> list[str]:
    """Tutorials that ran but drew no figure (a tutorial shows its results as pictures)."""
    outputs = json.loads((site / "tutorials" / "outputs.json").read_text(encoding="utf-8"))
    return [uri for uri, output in outputs.items() if output["figures"] < 1]


def main(argv: list[str]) -> int:
    site = Path(argv[0]) if argv else ROOT / "site"
    problems = []
    pages, expected = site_pages(site), expected_pages()
    if pages != expected:
        problems.append(f"pages missing: {sorted(expected - pages)}; unexpected: {sorted(pages - expected)}")
    missing = missing_names(site)
    checks = (
        ("public names without a reference entry", missing),
        (f"gallery scripts at or over {SCRIPT_LIMIT_S:.0f} s", slow_scripts(site)),
        ("tutorials without a figure", tutorials_without_figures(site)),
    )
    problems += [f"{what}: {found}" for what, found in checks if found]
    times = json.loads((site / "gallery" / "timings.json").read_text(encoding="utf-8"))
    ran = (
        f"gallery scripts {min(times.values()):.1f}-{max(times.values()):.1f} s each" if times else "not run"
    )
    print(f"{len(pages)} pages; {len(public_names())} public names checked in the reference; {ran}")
    for problem in problems:
        print(problem, file=sys.stderr)
    return 1 if problems else 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
