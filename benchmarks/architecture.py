"""The package's import graph: layers, arrows up the layers, circles, private names, largest modules.

Run:  python benchmarks/architecture.py [SRC_DIR]   (default: src/ beside this script)

Reads the source with :mod:`ast` (nothing is imported) and prints
* the number of modules and the largest ones (lines);
* every import of a package module by another, at module level or inside a
  function ("hidden"), and how many are hidden;
* arrows up the layers of docs/architecture.md (:data:`LAYERS`): a module
  importing one of a higher layer;
* circles: modules that import each other, directly or through others, at module
  level or inside functions (strongly connected components of the import graph);
* private names (``_name``) imported from another module.
"""

from __future__ import annotations

import ast
import sys
from pathlib import Path

#: Layers from the bottom up (docs/architecture.md): a module may import its own layer and those below.
#: A module is placed by the longest prefix of its dotted name listed here.
LAYERS = (
    (
        "ringwing._version", "ringwing._validation", "ringwing.errors", "ringwing.core", "ringwing._io",
        "ringwing._system",
    ),
    ("ringwing.parameters", "ringwing.aero"),
    ("ringwing.bodies", "ringwing.launch", "ringwing.wind", "ringwing.disc"),
    ("ringwing._inputs", "ringwing.validity", "ringwing.results", "ringwing.scenario", "ringwing.flight"),
    ("ringwing.analysis",),
    ("ringwing.experiment",),
    ("ringwing.plotting",),
    ("ringwing.app", "ringwing.cli", "ringwing.__main__", "ringwing", "_ringwing_entry"),
)


def module_name(path: Path, src: Path) -> str:
    parts = list(path.relative_to(src).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


def layer_of(module: str) -> int:
    best, level = -1, len(LAYERS) - 1
    for i, prefixes in enumerate(LAYERS):
        for prefix in prefixes:
            if (module == prefix or module.startswith(prefix + ".")) and len(prefix) > best:
                best, level = len(prefix), i
    return level


def _resolve(module: str, is_package: bool, node: ast.ImportFrom) -> str:
    if node.level == 0:
        return node.module or ""
    base = module.split(".") if is_package else module.split(".")[:-1]
    base = base[: len(base) - (node.level - 1)]
    return ".".join([*base, node.module] if node.module else base)


def imports(src: Path):
    """Yield (importer, imported module, names, hidden) for every import of a ringwing module."""
    modules = {}
    for path in sorted(src.rglob("*.py")):
        modules[module_name(path, src)] = path
    for module, path in modules.items():
        tree = ast.parse(path.read_text(), filename=str(path))
        is_package = path.name == "__init__.py"
        functions = [n for n in ast.walk(tree) if isinstance(n, ast.FunctionDef | ast.AsyncFunctionDef)]
        hidden_nodes = {id(n) for f in functions for n in ast.walk(f)}
        # imports for type checkers only never run
        typing_only = {
            id(n)
            for block in ast.walk(tree)
            if isinstance(block, ast.If) and "TYPE_CHECKING" in ast.unparse(block.test)
            for n in ast.walk(block)
        }
        for node in ast.walk(tree):
            if id(node) in typing_only:
                continue
            if isinstance(node, ast.ImportFrom):
                target = _resolve(module, is_package, node)
                names = [a.name for a in node.names]
                # "from . import x" imports the submodule x when there is one
                sub = [n for n in names if f"{target}.{n}" in modules]
                for name in sub:
                    yield module, f"{target}.{name}", [], id(node) in hidden_nodes
                rest = [n for n in names if n not in sub]
                if rest and target.startswith("ringwing"):
                    yield module, target, rest, id(node) in hidden_nodes
            elif isinstance(node, ast.Import):
                for alias in node.names:
                    if alias.name.startswith("ringwing"):
                        yield module, alias.name, [], id(node) in hidden_nodes


def circles(edges: dict[str, set[str]]) -> list[list[str]]:
    """Strongly connected components with more than one module (Tarjan)."""
    index, low, stack, on_stack, out = {}, {}, [], set(), []
    counter = [0]

    def visit(v):
        index[v] = low[v] = counter[0]
        counter[0] += 1
        stack.append(v)
        on_stack.add(v)
        for w in edges.get(v, ()):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on_stack:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            component = []
            while True:
                w = stack.pop()
                on_stack.discard(w)
                component.append(w)
                if w == v:
                    break
            if len(component) > 1:
                out.append(sorted(component))

    sys.setrecursionlimit(10_000)
    for v in list(edges):
        if v not in index:
            visit(v)
    return out


def report(src: Path) -> dict:
    """Every figure this script prints, as a dict."""
    rows = list(imports(src))
    known = {module_name(p, src) for p in src.rglob("*.py")}
    # an import of a package's __init__ that re-exports is an edge to the package itself
    edges: dict[str, set[str]] = {}
    up, private = [], []
    for importer, imported, names, hidden in rows:
        if imported not in known or imported == importer:
            continue
        # a circle through an import inside a function is a circle all the same
        edges.setdefault(importer, set()).add(imported)
        if layer_of(imported) > layer_of(importer):
            up.append((importer, imported, hidden))
        for name in names:
            if name.startswith("_") and not name.startswith("__"):
                private.append((importer, imported, name))
    # a package's own __init__ importing its submodules is not a circle with them
    package_edges = {v: {w for w in ws if not (v and w.startswith(v + "."))} for v, ws in edges.items()}
    pairs = sorted(
        {
            tuple(sorted((a, b)))
            for a, bs in package_edges.items()
            for b in bs
            if a in package_edges.get(b, ())
        }
    )
    sizes = sorted(
        ((len(p.read_text().splitlines()), module_name(p, src)) for p in src.rglob("*.py")), reverse=True
    )
    return {
        "modules": len(known),
        "imports": len(rows),
        "hidden_imports": sum(1 for r in rows if r[3]),
        "arrows_up": up,
        "two_file_circles": pairs,
        "circles": circles(package_edges),
        "private_imports": private,
        "largest": sizes[:5],
    }


def main() -> None:
    src = Path(sys.argv[1]) if len(sys.argv) > 1 else Path(__file__).resolve().parent.parent / "src"
    r = report(src)
    print(
        f"modules: {r['modules']}; package imports: {r['imports']} ({r['hidden_imports']} inside functions)"
    )
    print("largest modules: " + ", ".join(f"{m} {n}" for n, m in r["largest"]))
    print(f"arrows up the layers: {len(r['arrows_up'])}")
    for a, b, hidden in r["arrows_up"]:
        print(f"  {a} -> {b}{' (inside a function)' if hidden else ''}")
    print(f"two-file circles: {len(r['two_file_circles'])}")
    for a, b in r["two_file_circles"]:
        print(f"  {a} <-> {b}")
    print(f"circles (any length): {len(r['circles'])}")
    for c in r["circles"]:
        print("  " + " -> ".join(c))
    print(f"private names imported from another module: {len(r['private_imports'])}")
    for a, b, name in r["private_imports"]:
        print(f"  {a} imports {b}.{name}")


if __name__ == "__main__":
    main()
