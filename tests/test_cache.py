"""Issue 7, 'Stale compiled code': a changed core source changes the result wherever numba caches.

The cache guard of ringwing <= 0.2.0 cleared only the package's own ``__pycache__``: with
``NUMBA_CACHE_DIR`` set, or from a read-only install (numba then caches in the user-wide
directory), doubling gravity in ``core/dynamics.py`` still flew launch 1 to the old distance.

Every test works on a copy of the package in a temporary directory (never on the repository),
imported through ``PYTHONPATH`` in a subprocess.  One populating run compiles the unchanged copy
into a ``NUMBA_CACHE_DIR``; each test seeds the place numba will look with that cache, checks
that the unchanged copy does load it (numba's ``cache_hits``, so the test is not vacuous), then
changes gravity in the copy and checks that the distance changes.  Each changed run compiles
the core again: 20-40 s per test on the project's 2-core machine, four compilations and 2-3 min
for the module (166 s measured on a busy machine); they are marked slow.
"""

import contextlib
import json
import os
import shutil
import stat
import subprocess
import sys
import tempfile
from pathlib import Path

import pytest

import ringwing

PACKAGE = Path(ringwing.__file__).resolve().parent
GRAVITY_LINE = "    gravity = p[lay.GRAVITY]\n"

CHILD = """
import json, sys
import ringwing as rw
from ringwing import analysis
from ringwing.core import integrators

assert rw.__file__.startswith(sys.argv[1]), rw.__file__  # the copy, not the repository
launch = rw.Launch(speed=15.94, angle_deg=11.77, spin_hz=18.5, height=1.4)
out = {"simulate": rw.simulate("xzylo-painted", launch).summary()["distance_m"]}
if "batch" in sys.argv[2:]:
    batch = analysis.simulate_many("xzylo-painted", launch, values={"angle": [11.77]})
    out["simulate_many"] = float(batch.column("distance_m")[0])
out["cache_hits"] = sum(integrators.integrate_diagnosed.stats.cache_hits.values())  # what simulate flies
print(json.dumps(out))
"""


class Copy:
    """A copy of the package under ``root`` and the caches of its runs."""

    def __init__(self, base: Path):
        self.base = base
        self.root = base / "site"
        self.package = self.root / "ringwing"
        shutil.copytree(PACKAGE, self.package, ignore=shutil.ignore_patterns("__pycache__"))
        self.dynamics = self.package / "core" / "dynamics.py"
        self.original = self.dynamics.read_text()
        assert self.original.count(GRAVITY_LINE) == 1
        self.script = base / "child.py"
        self.script.write_text(CHILD)
        self.snapshot = base / "snapshot"  # numba's cache of the unchanged copy, below its root

    def set_gravity_factor(self, factor: float) -> None:
        text = self.original.replace(GRAVITY_LINE, f"    gravity = {factor!r} * p[lay.GRAVITY]\n")
        self.dynamics.write_text(self.original if factor == 1 else text)

    def run(self, env_changes: dict, *args: str, read_only: bool = False) -> dict:
        env = {k: v for k, v in os.environ.items() if not k.startswith(("NUMBA_", "XDG_"))}
        env.update(PYTHONPATH=str(self.root), HOME=str(self.base / "home"))
        env.update({k: str(v) for k, v in env_changes.items()})
        with _read_only(self.package) if read_only else contextlib.nullcontext():
            done = subprocess.run(
                [sys.executable, str(self.script), str(self.package), *args],
                env=env,
                capture_output=True,
                text=True,
                timeout=600,
                cwd=self.base,
            )
        assert done.returncode == 0, done.stderr[-3000:]
        return json.loads(done.stdout.strip().splitlines()[-1])


@contextlib.contextmanager
def _read_only(path: Path):
    """``path`` read-only while the block runs: without write permission, or for root (who writes
    anyway) as a read-only bind mount; skips the test where neither is possible."""
    if os.geteuid() != 0:
        places = [path, *path.rglob("*")]
        for place in places:
            place.chmod(place.stat().st_mode & ~(stat.S_IWUSR | stat.S_IWGRP | stat.S_IWOTH))
        try:
            yield
        finally:
            _writable(path)
        return
    mount = shutil.which("mount")
    made = mount and subprocess.run([mount, "--bind", str(path), str(path)], capture_output=True)
    if not made or made.returncode != 0:
        pytest.skip("running as root without a read-only bind mount: the copy cannot be made read-only")
    try:
        remount = subprocess.run([mount, "-o", "remount,ro,bind", str(path)], capture_output=True)
        if remount.returncode != 0:
            pytest.skip(f"running as root, read-only remount refused: {remount.stderr.decode().strip()}")
        with pytest.raises(OSError):
            (path / "probe").write_text("")
        yield
    finally:
        subprocess.run([shutil.which("umount") or "umount", str(path)], check=True)


def _writable(path: Path) -> None:
    for place in [path, *path.rglob("*")]:
        if not place.is_symlink():
            place.chmod(place.stat().st_mode | stat.S_IWUSR)


@pytest.fixture(scope="module")
def copy():
    """The copy, its cache populated once with the unchanged sources (one compilation)."""
    base = Path(tempfile.mkdtemp(prefix="ringwing-cache-test-"))
    (base / "home").mkdir()
    try:
        made = Copy(base)
        populated = base / "populated"
        made.reference = made.run({"NUMBA_CACHE_DIR": populated}, "batch")
        (root,) = populated.iterdir()  # numba's folder for the copy's core (its path, hashed)
        made.numba_subfolder = root.name
        shutil.copytree(root, made.snapshot)
        yield made
    finally:
        _writable(base)
        shutil.rmtree(base, ignore_errors=True)


def _seed(copy: Copy, target: Path) -> None:
    """Put the unchanged copy's cache at ``target`` (numba's folder below one of its roots)."""
    shutil.rmtree(target, ignore_errors=True)
    shutil.copytree(copy.snapshot, target)


def _check_fresh(copy: Copy, env: dict, factor: float, *args, read_only: bool = False) -> None:
    copy.set_gravity_factor(1)
    unchanged = copy.run(env, *args, read_only=read_only)
    assert unchanged["cache_hits"] > 0, "the seeded cache was not used: the test would prove nothing"
    assert unchanged["simulate"] == copy.reference["simulate"]
    copy.set_gravity_factor(factor)
    changed = copy.run(env, *args, read_only=read_only)
    for key, distance in changed.items():
        if key != "cache_hits":
            # stale machine code would fly the old distance exactly; g times `factor` flies much shorter
            assert distance < 0.9 * copy.reference[key], (key, distance, copy.reference[key])


@pytest.mark.slow
def test_numba_cache_dir_sees_a_changed_core_source(copy):
    """Issue 7: with NUMBA_CACHE_DIR set, doubling gravity in core/dynamics.py changes simulate and
    simulate_many (they returned the old 37.868 m)."""
    cache_dir = copy.base / "numba-cache-dir"
    _seed(copy, cache_dir / copy.numba_subfolder)
    _check_fresh(copy, {"NUMBA_CACHE_DIR": cache_dir}, 2.0, "batch")


@pytest.mark.slow
def test_in_tree_cache_sees_a_changed_core_source(copy):
    """Issue 7: without NUMBA_CACHE_DIR numba caches in the package's __pycache__; a changed core
    source changes the result there too."""
    pycache = copy.package / "core" / "__pycache__"
    _seed(copy, pycache)
    try:
        _check_fresh(copy, {"XDG_CACHE_HOME": copy.base / "xdg-unused"}, 3.0)
    finally:
        shutil.rmtree(pycache, ignore_errors=True)


@pytest.mark.slow
def test_read_only_install_sees_a_changed_core_source(copy):
    """Issue 7: a read-only install falls back to numba's user-wide cache (not to compiling in
    memory, as the old guard's comment said); a changed core source changes the result there too.

    The copy is read-only while each run lasts (its sources change in between, as an upgrade
    in place would change them).
    """
    xdg = copy.base / "xdg"
    _seed(copy, xdg / "numba" / copy.numba_subfolder)
    _check_fresh(copy, {"XDG_CACHE_HOME": xdg}, 4.0, read_only=True)
    assert not (copy.package / "core" / "__pycache__").exists()  # numba could not write there


def test_core_functions_cache_in_the_digest_folder():
    """Every compiled core function caches below a folder named by the digest of all core sources."""
    import hashlib

    from ringwing.core import _cache, batch, dynamics, integrators, interpolation, summary

    sha = hashlib.sha256()
    for source in sorted((PACKAGE / "core").glob("*.py")):
        sha.update(source.name.encode() + source.read_bytes())
    expected = _cache.FOLDER_PREFIX + sha.hexdigest()[: _cache.DIGEST_CHARS]
    for function in (dynamics.rhs, integrators.integrate, interpolation.diagnostics, summary.summarize,
                     batch.fly_batch):  # fmt: skip
        assert Path(_cache.cache_folder_of(function)).name == expected, function


def test_a_function_numba_would_cache_elsewhere_compiles_in_memory():
    """Outside the core numba's own locators apply; _cache.njit then refuses to cache at all
    (numba would key the cache to that file only), so no stale code can be loaded."""
    from ringwing.core import _cache

    @_cache.njit(cache=True)
    def add_one(x):
        return x + 1

    assert add_one(1) == 2
    assert _cache.cache_folder_of(add_one) is None


def test_stale_digest_folders_and_old_layout_files_are_pruned(tmp_path):
    """Folders of other digests go once idle for PRUNE_AGE_S; a recently used one stays (another
    process may still run those sources); the old guard's files directly in numba's folder go."""
    from ringwing.core import _cache

    keep = tmp_path / _cache.folder_name()
    keep.mkdir()
    idle, busy = (tmp_path / f"{_cache.FOLDER_PREFIX}{c * _cache.DIGEST_CHARS}" for c in "01")
    (idle / "sub").mkdir(parents=True)
    (idle / "sub" / "integrators.integrate-356.py311.1.nbc").write_text("")
    (idle / "integrators.integrate-356.py311.nbi").write_text("")
    busy.mkdir()
    (busy / "dynamics.rhs-92.py311.nbi").write_text("")
    old = keep.stat().st_mtime - 2 * _cache.PRUNE_AGE_S
    for path in [*idle.rglob("*"), idle]:
        os.utime(path, (old, old))
    for name in ("dynamics.rhs-92.py311.nbi", "ringwing-core-sources.sha256", "other_package.f-1.py311.nbi"):
        (tmp_path / name).write_text("")
    _cache._prune(tmp_path, keep.name)
    assert sorted(p.name for p in tmp_path.iterdir()) == sorted(
        [keep.name, busy.name, "other_package.f-1.py311.nbi"]
    )
