"""MkDocs hook: run the gallery's scripts and the tutorials at build time, put their output in the site.

The site's home page is the README (its links into docs/ made relative to the site).

The gallery: every ``examples/*.py`` becomes the page ``gallery/<name>.md`` with the script's
docstring as its text, the figure the script draws (made by running it now: no figure is shipped)
and its source.  The tutorials: each ``python`` block of a page under ``tutorials/`` is executed,
in order, in one namespace per page; what it prints and every figure it leaves open are put
under the block.

Each script and each tutorial runs in its own Python process (two at a time: the machines have
two cores) with matplotlib's Agg backend, from the repository's root (so that a page names the
repository's files as a reader in a clone would; none of them writes files).  A script or block that fails
fails the build with its traceback (a tutorial that does not run is a broken page).
``python docs/hooks/gallery.py --script FILE`` and ``--tutorial FILE`` are those processes; they
print one JSON object on standard output.  ``gallery/timings.json`` in the site records each
script's time, ``tutorials/outputs.json`` each tutorial's time and figure count
(docs/hooks/check_site.py checks them).

They run on the clone's ``src/`` (``RINGWING_DOCS_SOURCE=installed``: on the installed ringwing).
``RINGWING_DOCS_RUN=0`` builds without running anything: the gallery's pages then say that they
were not run and show no figure, the tutorials show no output (a quick check of the reference
and the links, tests/test_docs.py; the site itself is built without it).
"""

from __future__ import annotations

import base64
import concurrent.futures
import io
import json
import os
import re
import subprocess
import sys
import time
import warnings
from contextlib import redirect_stdout
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
EXAMPLES = ROOT / "examples"
TUTORIAL_DIR = "tutorials/"
BLOCK = re.compile(r"^```python\n(.*?)^```\n", flags=re.S | re.M)
#: Workers running scripts and tutorials side by side (the project's machines have two cores).
WORKERS = 2
#: Set to "0" to build without running the scripts and tutorials.
RUN_VARIABLE = "RINGWING_DOCS_RUN"
#: Set to "installed" to run them on the installed ringwing rather than the clone's src/ (CI, whose
#: installed copy is this checkout and whose compiled core is then already in numba's cache).
SOURCE_VARIABLE = "RINGWING_DOCS_SOURCE"

_results: dict[str, dict] = {}


# ---------------------------------------------------------------- the child processes


def _figures_png(plt) -> list[str]:
    """Every open figure as base64 PNG (in the order they were made), then closed."""
    images = []
    for number in plt.get_fignums():
        buffer = io.BytesIO()
        plt.figure(number).savefig(buffer, format="png", dpi=90)
        images.append(base64.b64encode(buffer.getvalue()).decode("ascii"))
    plt.close("all")
    return images


def _printed(out: io.StringIO, caught: list) -> str:
    """What a block printed, then each warning it raised (a page shows them, as a notebook does)."""
    lines = [f"{w.category.__name__}: {w.message}" for w in caught]
    return out.getvalue() + "".join(line + "\n" for line in lines)


def _run_script(path: Path) -> dict:
    import runpy

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    out = io.StringIO()
    start = time.perf_counter()
    with redirect_stdout(out), warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        runpy.run_path(str(path), run_name="__main__")
    seconds = time.perf_counter() - start
    return {"stdout": _printed(out, caught), "figures": _figures_png(plt), "seconds": seconds}


def _run_tutorial(path: Path) -> dict:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    namespace: dict = {"__name__": "__main__"}
    blocks = []
    start = time.perf_counter()
    for number, code in enumerate(BLOCK.findall(path.read_text()), start=1):
        out = io.StringIO()
        with redirect_stdout(out), warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            exec(compile(code, f"{path.name}, block {number}", "exec"), namespace)
        blocks.append({"stdout": _printed(out, caught), "figures": _figures_png(plt)})
    return {"blocks": blocks, "seconds": time.perf_counter() - start}


def _warm_up() -> dict:
    """Fly what the pages fly, once: loads the compiled core, or compiles it on a fresh install.

    numba compiles the core on its first use after an install (20-60 s, more when two processes
    compile at once) and caches it on disk; done here first, alone, the pages' times are their
    own (the issue's 30 s per script is a script's, not the compiler's).
    """
    import ringwing as rw
    from ringwing import analysis

    start = time.perf_counter()
    launch = rw.Launch(speed=15.94, angle_deg=11.77, spin_hz=18.5, height=1.4)
    gusts = rw.Wind.uniform(1.0, direction_deg=0.0).with_gusts(intensity=0.3, length_scale=20.0, seed=1)
    rw.simulate("xzylo-painted", launch)
    analysis.corridor("xzylo-painted", launch)
    analysis.monte_carlo("xzylo-painted", launch, n=20, seed=0, env=rw.Environment(wind=gusts))
    rw.simulate(
        rw.Disc.ultrastar(), rw.Launch(speed=14.0, angle_deg=5.0, spin_hz=10.0, height=1.0, aoa_deg=5.0)
    )
    return {"seconds": time.perf_counter() - start}


def _child(argv: list[str]) -> int:
    kind, file = [*argv, ""][:2]
    os.chdir(ROOT)
    if kind == "--warm-up":
        result = _warm_up()
    else:
        path = Path(file).resolve()
        result = _run_script(path) if kind == "--script" else _run_tutorial(path)
    sys.stdout.write(json.dumps(result))
    return 0


# ---------------------------------------------------------------- the hook


def _not_run(kind: str) -> dict:
    if kind == "--script":
        return {"stdout": "", "figures": [], "seconds": None}
    return {"blocks": [], "seconds": None}


def _run(kind: str, path: Path | None) -> dict:
    if os.environ.get(RUN_VARIABLE) == "0":
        return _not_run(kind)
    env = dict(os.environ, MPLBACKEND="Agg")
    if os.environ.get(SOURCE_VARIABLE) != "installed":
        source = str(ROOT / "src")
        env["PYTHONPATH"] = source + os.pathsep + env["PYTHONPATH"] if env.get("PYTHONPATH") else source
    command = [sys.executable, __file__, kind] + ([str(path)] if path else [])
    done = subprocess.run(command, capture_output=True, text=True, env=env, check=False)
    if done.returncode != 0:
        raise RuntimeError(f"{path.relative_to(ROOT) if path else kind} failed:\n{done.stderr}")
    return json.loads(done.stdout)


def _docstring(path: Path) -> tuple[str, str]:
    """The script's title (first docstring line) and the rest of its docstring."""
    import ast

    text = ast.get_docstring(ast.parse(path.read_text())) or path.stem
    title, _, body = text.partition("\n")
    return title.strip().rstrip("."), body.strip()


def _source_without_docstring(path: Path) -> str:
    import ast

    text = path.read_text()
    tree = ast.parse(text)
    first = tree.body[0]
    if isinstance(first, ast.Expr) and isinstance(first.value, ast.Constant):
        lines = text.splitlines()[first.end_lineno :]
        return "\n".join(lines).strip() + "\n"
    return text


def _image(data: str, alt: str) -> str:
    return f"![{alt}](data:image/png;base64,{data})"


def _gallery_page(path: Path, result: dict) -> str:
    title, body = _docstring(path)
    parts = [f"# {title}\n", body + "\n"]
    parts += [_image(figure, title) + "\n" for figure in result["figures"]]
    if result["stdout"].strip():
        parts.append("```text\n" + result["stdout"].rstrip() + "\n```\n")
    if result["seconds"] is None:
        parts.append(f"*`python examples/{path.name}` (not run in this build: {RUN_VARIABLE}=0)*\n")
    else:
        parts.append(
            f"*`python examples/{path.name}` (ran in {result['seconds']:.1f} s when this page was built)*\n"
        )
    parts.append("```python\n" + _source_without_docstring(path) + "```\n")
    return "\n".join(parts)


def _gallery_index(scripts: list[Path]) -> str:
    lines = [
        "# Gallery\n",
        "Short scripts in the repository's `examples/` folder, each drawing one figure. Every figure "
        "on these pages was drawn by running the script when the site was built.\n",
        "| example | what it shows |",
        "|---|---|",
    ]
    for path in scripts:
        title, body = _docstring(path)
        first = body.split("\n\n")[0].replace("\n", " ")
        lines.append(f"| [{title}]({path.stem}.md) | {first} |")
    return "\n".join(lines) + "\n"


def on_config(config):
    """List the gallery's pages under the nav's ``Gallery`` entry, each by its script's title."""
    pages = ["gallery/index.md"] + [
        {_docstring(path)[0]: f"gallery/{path.stem}.md"} for path in sorted(EXAMPLES.glob("*.py"))
    ]
    for number, entry in enumerate(config["nav"] or []):
        if isinstance(entry, dict) and entry.get("Gallery") == "gallery/index.md":
            config["nav"][number] = {"Gallery": pages}
    return config


def _home() -> str:
    """The README as the site's home page, its links to docs/ and examples/ made the site's."""
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    return text.replace("](docs/", "](").replace("](examples)", "](gallery/index.md)")


def _figure_count(result: dict) -> int:
    return sum(len(block["figures"]) for block in result["blocks"])


def on_files(files, config):
    """Run every script and tutorial (two at a time), add the gallery's pages and the home page."""
    from mkdocs.structure.files import File

    files.append(File.generated(config, "index.md", content=_home()))

    scripts = sorted(EXAMPLES.glob("*.py"))
    tutorials = [f for f in files if f.src_uri.startswith(TUTORIAL_DIR) and f.src_uri.endswith(".md")]
    jobs = [("--script", path, f"gallery/{path.stem}.md") for path in scripts]
    jobs += [
        ("--tutorial", Path(f.abs_src_path), f.src_uri)
        for f in tutorials
        if f.src_uri != "tutorials/index.md"
    ]
    start = time.perf_counter()
    if jobs and os.environ.get(RUN_VARIABLE) != "0":
        warm = _run("--warm-up", None)["seconds"]
        print(f"gallery hook: the compiled core loaded (or compiled) in {warm:.1f} s")
        start = time.perf_counter()
    with concurrent.futures.ThreadPoolExecutor(WORKERS) as pool:
        futures = {uri: pool.submit(_run, kind, path) for kind, path, uri in jobs}
        for uri, future in futures.items():
            _results[uri] = future.result()
    took = time.perf_counter() - start
    print(
        f"gallery hook: {len(scripts)} examples and {len(jobs) - len(scripts)} tutorials ran in {took:.1f} s"
    )
    for _kind, _path, uri in jobs:
        if _results[uri]["seconds"] is not None:
            print(f"  {uri}: {_results[uri]['seconds']:.1f} s")
    for path in scripts:
        files.append(
            File.generated(
                config,
                f"gallery/{path.stem}.md",
                content=_gallery_page(path, _results[f"gallery/{path.stem}.md"]),
            )
        )
    files.append(File.generated(config, "gallery/index.md", content=_gallery_index(scripts)))
    timings = {
        path.stem: _results[f"gallery/{path.stem}.md"]["seconds"]
        for path in scripts
        if _results[f"gallery/{path.stem}.md"]["seconds"] is not None
    }
    files.append(File.generated(config, "gallery/timings.json", content=json.dumps(timings, indent=1)))
    tutorial_outputs = {
        uri: {"seconds": result["seconds"], "figures": _figure_count(result)}
        for uri, result in _results.items()
        if uri.startswith(TUTORIAL_DIR) and result["seconds"] is not None
    }
    files.append(
        File.generated(config, "tutorials/outputs.json", content=json.dumps(tutorial_outputs, indent=1))
    )
    return files


def on_page_markdown(markdown, page, config, files):
    """Put each tutorial block's output and figures under it."""
    uri = page.file.src_uri
    if not uri.startswith(TUTORIAL_DIR) or uri not in _results:
        return markdown
    blocks = iter(_results[uri]["blocks"])

    def with_output(match: re.Match) -> str:
        block = next(blocks, {"stdout": "", "figures": []})
        parts = [match.group(0)]
        if block["stdout"].strip():
            parts.append("\n```text\n" + block["stdout"].rstrip() + "\n```\n")
        parts += ["\n" + _image(figure, "figure") + "\n" for figure in block["figures"]]
        return "".join(parts)

    return BLOCK.sub(with_output, markdown)


if __name__ == "__main__":
    raise SystemExit(_child(sys.argv[1:]))
