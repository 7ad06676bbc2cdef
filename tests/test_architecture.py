"""The rules of docs/architecture.md, read off the package's import graph (benchmarks/architecture.py).

No import up the layers, no circle between modules, no private name imported from another
module, and a compiled core that imports nothing of ringwing outside ``core/`` (plus the layer-0
helpers) and no pandas, plotting or I/O library.
"""

from __future__ import annotations

import ast
import importlib.util
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
SRC = ROOT / "src"


def _graph():
    spec = importlib.util.spec_from_file_location("architecture", ROOT / "benchmarks" / "architecture.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module, module.report(SRC)


MODULE, REPORT = _graph()


def test_no_import_points_up_the_layers():
    assert REPORT["arrows_up"] == []


def test_no_circle_between_modules():
    assert REPORT["circles"] == [] and REPORT["two_file_circles"] == []


def test_no_private_name_is_imported_from_another_module():
    assert REPORT["private_imports"] == []


def test_the_core_imports_only_itself_and_no_pandas_plotting_or_io():
    allowed = ("ringwing.core", "ringwing._validation", "ringwing.errors")
    for importer, imported, _, _ in MODULE.imports(SRC):
        if importer.startswith("ringwing.core"):
            assert imported.startswith(allowed), (importer, imported)
    for path in (SRC / "ringwing" / "core").glob("*.py"):
        for node in ast.walk(ast.parse(path.read_text())):
            names = [a.name for a in node.names] if isinstance(node, ast.Import) else []
            names += [node.module or ""] if isinstance(node, ast.ImportFrom) else []
            for name in names:
                assert name.split(".")[0] not in ("pandas", "matplotlib", "plotly", "dash", "cv2", "av"), (
                    path,
                    name,
                )


def test_the_layers_place_every_module():
    # a module the layers do not list falls in the top layer; only the interfaces may
    tops = {m for m in (MODULE.module_name(p, SRC) for p in SRC.rglob("*.py")) if MODULE.layer_of(m) == 7}
    interfaces = ("ringwing.cli", "ringwing.app", "ringwing.__main__")
    assert all(
        m.startswith(interfaces) or m in ("ringwing", "_ringwing_entry") for m in tops
    ), tops
