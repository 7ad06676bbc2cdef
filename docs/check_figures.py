"""Check that the figures shipped in docs/ are what the code draws now: ``python docs/check_figures.py``.

Every PNG under docs/ is made by one of :data:`MAKERS` (or is listed in :data:`NOT_CHECKED` with
the reason).  Each maker runs in its own Python process (two at a time) and writes into a temporary
folder; each of its figures is then compared with the shipped file:

* byte for byte first (matplotlib's Agg writer is deterministic: the same data, the same
  matplotlib and FreeType give the same file);
* else pixel by pixel: the same size, and at most :data:`MAX_CHANGED_SHARE` of the pixels with a
  channel more than :data:`LEVEL_TOLERANCE` levels (of 255) apart (a rendering difference of
  another FreeType or a last-bit difference of a curve passes; a moved curve, a bar of another
  height or a changed label does not).

It prints one line per figure (identical, within tolerance, or out of date with the share of
pixels changed) and each maker's time, and exits 1 if a figure is out of date or missing.
``--update`` copies the figures that are out of date over the shipped ones (then commit them).
The makers use the ringwing that the Python running this script imports (CI: the installed one;
in a clone: set ``PYTHONPATH=src``).
"""

from __future__ import annotations

import argparse
import concurrent.futures
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
DOCS = ROOT / "docs"
#: How a pixel may differ (any channel, of 255 levels) and still count as the same.
LEVEL_TOLERANCE = 8
#: The share of pixels that may differ by more than :data:`LEVEL_TOLERANCE` in a figure that passes.
MAX_CHANGED_SHARE = 5e-4

_RELIABILITY = (
    "import importlib.util, sys; from pathlib import Path; "
    "spec = importlib.util.spec_from_file_location('reliability', 'docs/reliability.py'); "
    "module = importlib.util.module_from_spec(spec); spec.loader.exec_module(module); "
    "module.cross_validation(Path(sys.argv[1]) / 'reliability.png')"
)
_DEMO_DISC = (
    "import sys; from ringwing.cli import main; sys.exit(main(['demo', '--disc', '--out', sys.argv[1]]))"
)
_FIGURE_SET = ("trajectory-3d", "all-results", "aero-coefficients", "launch-angle", "initial-aoa", "drift")
_FIGURE_SET += ("monte-carlo", "sobol")
_OLDER_NAMES = ("launch_angle_study.png", "initial_aoa_study.png", "launch1.png", "corridor.png")
#: ``{maker: (command, {shipped file under docs/: the file it writes under its folder})}``; the
#: folder is appended to the command.
MAKERS = {
    "python docs/figures.py OUT": (
        ["docs/figures.py"],
        {f"figures/{name}.png": f"figures/{name}.png" for name in _FIGURE_SET} | {n: n for n in _OLDER_NAMES},
    ),
    "ringwing demo --disc --out OUT": (["-c", _DEMO_DISC], {"disc_demo.png": "disc.png"}),
    "docs/reliability.py (its figure)": (["-c", _RELIABILITY], {"reliability.png": "reliability.png"}),
}
#: Shipped figures no maker here draws, with the reason.
NOT_CHECKED = {
    "explorer.png": "a screenshot of the explorer in Chromium (a browser's rendering, not matplotlib's), "
    "renewed by RINGWING_SCREENSHOT=1 python -m pytest tests/test_app_browser.py -k uploading",
}


def shipped_figures() -> set[str]:
    """Every PNG under docs/, relative to docs/."""
    return {path.relative_to(DOCS).as_posix() for path in DOCS.rglob("*.png")}


def compare(shipped: Path, made: Path) -> tuple[bool, str]:
    """``(the same, how they compare)`` of a shipped figure and the one made now."""
    if shipped.read_bytes() == made.read_bytes():
        return True, "identical"
    import numpy as np
    from PIL import Image

    old = np.asarray(Image.open(shipped).convert("RGBA"), dtype=np.int16)
    new = np.asarray(Image.open(made).convert("RGBA"), dtype=np.int16)
    if old.shape != new.shape:
        sizes = f"{old.shape[1]}x{old.shape[0]} px shipped, {new.shape[1]}x{new.shape[0]} px now"
        return False, f"out of date: {sizes}"
    changed = float((np.abs(old - new).max(axis=2) > LEVEL_TOLERANCE).mean())
    apart = f"of the pixels more than {LEVEL_TOLERANCE} levels apart"
    if changed <= MAX_CHANGED_SHARE:
        return True, f"within tolerance ({changed:.3%} {apart})"
    return False, f"out of date: {changed:.2%} {apart}"


def _make(command: list[str], out: Path) -> float:
    """Run one maker into ``out``; its time, s."""
    out.mkdir(parents=True, exist_ok=True)
    start = time.perf_counter()
    done = subprocess.run(
        [sys.executable, *command, str(out)], cwd=ROOT, capture_output=True, text=True, check=False
    )
    if done.returncode != 0:
        raise RuntimeError(f"{' '.join(command)} failed:\n{done.stderr[-3000:]}")
    return time.perf_counter() - start


def _check_made(maker: str, out: Path, update: bool) -> list[str]:
    """Compare a maker's figures with the shipped ones (print each); the problems found."""
    problems = []
    for shipped, made in MAKERS[maker][1].items():
        made_path, shipped_path = out / made, DOCS / shipped
        if not made_path.is_file():
            problems.append(f"docs/{shipped}: {maker} did not write {made}")
            continue
        same, how = compare(shipped_path, made_path) if shipped_path.is_file() else (False, "not shipped")
        print(f"  docs/{shipped}: {how}")
        if same:
            continue
        if update:
            shutil.copyfile(made_path, shipped_path)
            print(f"  docs/{shipped}: updated")
        else:
            problems.append(f"docs/{shipped} is out of date ({maker}; --update renews it)")
    return problems


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n", 1)[0])
    parser.add_argument("--update", action="store_true", help="copy the figures out of date over docs/'s")
    parser.add_argument("--keep", metavar="DIR", help="make the figures in DIR and keep them there")
    args = parser.parse_args(argv)
    problems = []
    covered = {name for _, files in MAKERS.values() for name in files} | set(NOT_CHECKED)
    if unmade := shipped_figures() - covered:
        problems.append(f"figures in docs/ that no maker draws: {sorted(unmade)}")
    start = time.perf_counter()
    with tempfile.TemporaryDirectory() as temporary, concurrent.futures.ThreadPoolExecutor(2) as pool:
        outs = {maker: Path(args.keep or temporary) / str(number) for number, maker in enumerate(MAKERS)}
        futures = {maker: pool.submit(_make, MAKERS[maker][0], outs[maker]) for maker in MAKERS}
        for maker, future in futures.items():
            print(f"{maker}: {future.result():.1f} s")
            problems += _check_made(maker, outs[maker], args.update)
    for name, reason in NOT_CHECKED.items():
        print(f"  docs/{name}: not checked: {reason}")
    count = sum(len(files) for _, files in MAKERS.values())
    print(f"{count} figures made and compared in {time.perf_counter() - start:.1f} s")
    for problem in problems:
        print(problem, file=sys.stderr)
    return 1 if problems else 0


if __name__ == "__main__":
    raise SystemExit(main())
