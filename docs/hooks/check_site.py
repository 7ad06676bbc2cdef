"""Check a built site: every page there, every public name in the API reference, the gallery's times.

Run after ``mkdocs build --strict -d SITE``:  ``python docs/hooks/check_site.py SITE``.  It prints
the page count and the number of public names checked, and exits 1 naming what is missing:

* pages: the site has one page per Markdown file under docs/ and one per
  ``examples/*.py`` plus the gallery's index and the home page (the hook makes those from
  examples/ and README.md);
* names: every name of :data:`PUBLIC_MODULES`' ``__all__``, and every public function and class
  defined in :data:`MODULES_WITHOUT_ALL`, is an object of the site's ``objects.inv`` (mkdocstrings'
  inventory), under the name it is exported by or where it is defined;
* cross-references: none of the docstrings' roles is broken (``reference/crossrefs.json``);
* times: every gallery script ran in under :data:`SCRIPT_LIMIT_S` when the site was built;
* tutorials: each ran and drew at least one figure;
* units: every parameter, attribute and return value of the public API documented as a number or
  an array (``float``, ``ndarray``, ``array_like`` ...) states its unit or that it has none
  (:func:`quantities_without_units`).
"""

from __future__ import annotations

import importlib
import inspect
import json
import re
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


#: A documented type that is a physical quantity or an array of them.
NUMERIC_TYPE = re.compile(
    r"\b(float|floats|ndarray|array|arrays|array_like|array-like|number|real|scalar)\b", re.I
)
#: An array of whole numbers, text or truth values (frame numbers, statuses) is not a quantity.
NOT_A_QUANTITY = re.compile(r"\bof (int|str|bool)\b", re.I)
#: A name that carries its unit (``height_m``, ``spin_hz``), as the project's standards name them.
UNIT_IN_NAME = re.compile(r"_(m|s|ms|mm|cm|deg|rad|hz|px|kg|n|pa|m2|m3|mps|per_s)$", re.I)
#: A unit in the description: SI and its derived units, deg, Hz and px at the edges, spelt out or not.
UNIT = re.compile(
    r"(?<![\w'`])(m|s|kg|g|rad|deg|°|Hz|N|Pa|px|mm|cm|ms|fps|J|W|K|SI|m/s|m/s\^?2|m\^[23]|m\^2/s|"
    r"kg/m\^3|kg m\^2|N m|rad/s|deg/s|1/s|s\^-1|1/m|metres?|meters?|seconds?|degrees?|radians?|"
    r"pixels?|hertz|newtons?|levels?)(?![\w'])"
)
#: Or the description says that the quantity has no unit, or where its unit is stated.
DIMENSIONLESS = re.compile(
    r"\b(dimensionless|unitless|no unit|fractions?|ratios?|coefficients?|factors?|multipliers?|counts?|"
    r"number of|how many|index|indices|probability|probabilities|confidence|percent|share|relative|"
    r"reynolds|mach|weights?|1|same units?|units? of|in (its|their|the \S+) units?)\b|%|as for :\w+:|"
    r"in ``unit``",
    re.I,
)


def _griffe_objects():
    """The griffe objects of the public names and of the public classes' public methods."""
    import griffe

    package = griffe.load("ringwing", search_paths=[str(ROOT / "src")], docstring_parser="numpy")
    objects = {}
    for name, value in public_names().items():
        for path in (_where_defined(value), name):
            try:
                found = package[path.removeprefix("ringwing.")] if path else None
            except (KeyError, griffe.AliasResolutionError):
                continue
            if found is None:
                continue
            objects[found.path] = found
            if found.is_class:
                for member_name, member in found.members.items():
                    if not member_name.startswith("_") and not member.is_alias and member.is_function:
                        objects[member.path] = member
            break
    return objects


def documented_quantities(objects=None) -> list[tuple[str, str, str, str]]:
    """``(object, name or "return", type, description)`` of each numeric parameter, attribute and return."""
    objects = _griffe_objects() if objects is None else objects
    quantities = []
    for path, obj in sorted(objects.items()):
        if obj.docstring is None:
            continue
        for section in obj.docstring.parse(parser="numpy"):
            if section.kind.value not in (
                "parameters",
                "other parameters",
                "attributes",
                "returns",
                "yields",
            ):
                continue
            for item in section.value:
                kind = str(item.annotation or "")
                if NUMERIC_TYPE.search(kind) and not NOT_A_QUANTITY.search(kind):
                    name = item.name if section.kind.value.endswith("parameters") else item.name or "return"
                    quantities.append((path, name, kind, item.description or ""))
    return quantities


def quantities_without_units(quantities=None) -> list[str]:
    """The documented quantities whose name and description state no unit and no 'dimensionless'."""
    quantities = documented_quantities() if quantities is None else quantities
    return [
        f"{path}: {name} ({kind})"
        for path, name, kind, text in quantities
        if not (
            UNIT_IN_NAME.search(name)
            or UNIT.search(spelt := name.replace("_", " "))
            or DIMENSIONLESS.search(spelt)
        )
        and not (UNIT.search(text) or DIMENSIONLESS.search(text))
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


def cross_references(site: Path) -> dict[str, list]:
    """The docstrings' roles by outcome (docs/hooks/sphinx_roles.py): linked, code, broken."""
    rows = json.loads((site / "reference" / "crossrefs.json").read_text(encoding="utf-8"))
    outcome = {"linked": [], "code": [], "broken": []}
    for row in rows:
        found = row["resolved"]
        kind = "broken" if not found else "code" if found.startswith("code:") else "linked"
        outcome[kind].append(row)
    return outcome


def main(argv: list[str]) -> int:
    site = Path(argv[0]) if argv else ROOT / "site"
    problems = []
    pages, expected = site_pages(site), expected_pages()
    if pages != expected:
        problems.append(f"pages missing: {sorted(expected - pages)}; unexpected: {sorted(pages - expected)}")
    missing = missing_names(site)
    quantities = documented_quantities()
    roles = cross_references(site)
    checks = (
        ("public names without a reference entry", missing),
        (f"gallery scripts at or over {SCRIPT_LIMIT_S:.0f} s", slow_scripts(site)),
        ("tutorials without a figure", tutorials_without_figures(site)),
        ("documented quantities without a unit", quantities_without_units(quantities)),
        ("broken cross-references", [f"{r['docstring_of']}: {r['target']}" for r in roles["broken"]]),
    )
    problems += [f"{what}: {found}" for what, found in checks if found]
    times = json.loads((site / "gallery" / "timings.json").read_text(encoding="utf-8"))
    ran = (
        f"gallery scripts {min(times.values()):.1f}-{max(times.values()):.1f} s each" if times else "not run"
    )
    print(
        f"{len(pages)} pages; {len(public_names())} public names checked in the reference; "
        f"{len(quantities)} documented quantities checked for units; cross-references: "
        f"{len(roles['linked'])} linked, {len(roles['code'])} code without an entry, "
        f"{len(roles['broken'])} broken; {ran}"
    )
    for problem in problems:
        print(problem, file=sys.stderr)
    return 1 if problems else 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
