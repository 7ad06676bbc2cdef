"""Issue 7, 'Stale compiled code': a changed core source changes the result wherever numba caches.

The cache guard of ringwing <= 0.2.0 cleared only the package's own ``__pycache__``: with
``NUMBA_CACHE_DIR`` set, or from a read-only install (numba then caches in the user-wide
directory), doubling gravity in ``core/dynamics.py`` still flew launch 1 to the old distance.

Every test works on a copy of the package in a temporary directory (never on the repository),
imported through ``PYTHONPATH`` in a subprocess.  Each test seeds the place numba will look with the
machine code of the unchanged sources (stale once gravity changes), checks that the unchanged copy
does load it (numba's ``cache_hits``, so the test is not vacuous), then doubles gravity in the copy
and checks that the distance changes and that numba looked for the code in the folder of the
changed sources' digest, not in the stale one.

Compilations (issue 16: five of them made most of the suite's wall time, 30-60 s of one core each):
the unchanged sources' code is the test process's own warm cache, copied (tests/_core_cache.py);
the changed sources are compiled once, in the ``NUMBA_CACHE_DIR`` test, the original case of
issue 7.  The in-tree and read-only tests then seed their place with both the stale code and that
compiled change: what they assert about the stale code is unchanged (it is there, it is loaded
for the unchanged sources, and the changed sources never run it), they do not compile again.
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
from types import SimpleNamespace

import pytest

import ringwing
from tests import _core_cache

PACKAGE = Path(ringwing.__file__).resolve().parent
GRAVITY_LINE = "    gravity = p[lay.GRAVITY]\n"
#: Gravity times this in the changed copy: stale machine code would fly the old distance exactly.
GRAVITY_FACTOR = 2.0
#: Launch 1 of the paper, as CHILD flies it.
LAUNCH = dict(speed=15.94, angle_deg=11.77, spin_hz=18.5, height=1.4)

CHILD = """
import json, sys
import ringwing as rw
from ringwing import analysis
from ringwing.core import _cache, integrators

assert rw.__file__.startswith(sys.argv[1]), rw.__file__  # the copy, not the repository
launch = rw.Launch(**json.loads(sys.argv[2]))
out = {"simulate": rw.simulate("xzylo-painted", launch).summary()["distance_m"]}
batch = analysis.simulate_many("xzylo-painted", launch, values={"angle": [launch.angle_deg]})
out["simulate_many"] = float(batch.column("distance_m")[0])
out["cache_hits"] = sum(integrators.integrate_diagnosed.stats.cache_hits.values())  # what simulate flies
out["folder"] = _cache.cache_folder_of(integrators.integrate_diagnosed)  # where numba looked for it
print(json.dumps(out))
"""
#: What CHILD prints that is a flown distance.
DISTANCES = ("simulate", "simulate_many")


def _fly_here() -> dict:
    """CHILD's distances flown in this process: the reference, and the warm cache the copies load."""
    from ringwing import analysis

    launch = ringwing.Launch(**LAUNCH)
    batch = analysis.simulate_many("xzylo-painted", launch, values={"angle": [launch.angle_deg]})
    return {
        "simulate": ringwing.simulate("xzylo-painted", launch).summary()["distance_m"],
        "simulate_many": float(batch.column("distance_m")[0]),
    }


class Copy:
    """A copy of the package under ``root`` and the caches of its runs."""

    def __init__(self, base: Path):
        self.base = base
        self.root = base / "site"
        self.package = self.root / "ringwing"
        shutil.copytree(PACKAGE, self.package, ignore=shutil.ignore_patterns("__pycache__"))
        self.core = self.package / "core"
        self.dynamics = self.core / "dynamics.py"
        self.original = self.dynamics.read_text()
        assert self.original.count(GRAVITY_LINE) == 1
        self.script = base / "child.py"
        self.script.write_text(CHILD)

    def set_gravity_factor(self, factor: float) -> None:
        text = self.original.replace(GRAVITY_LINE, f"    gravity = {factor!r} * p[lay.GRAVITY]\n")
        self.dynamics.write_text(self.original if factor == 1 else text)

    def run(self, env_changes: dict, read_only: bool = False) -> dict:
        env = {k: v for k, v in os.environ.items() if not k.startswith(("NUMBA_", "XDG_"))}
        # no .pyc files: the copy's __pycache__ holds only what numba writes (the read-only test)
        env.update(PYTHONPATH=str(self.root), HOME=str(self.base / "home"), PYTHONDONTWRITEBYTECODE="1")
        env.update({k: str(v) for k, v in env_changes.items()})
        with _read_only(self.package) if read_only else contextlib.nullcontext():
            done = subprocess.run(
                [sys.executable, str(self.script), str(self.package), json.dumps(LAUNCH)],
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
    """The copy, with numba's cache of its unchanged sources (``copy.stale``, stale once they change).

    That cache is the test process's own, of the same sources, after flying what CHILD flies (no
    compilation on a warm cache); only where numba cannot cache the core here does the copy
    compile it, once, as before issue 16.
    """
    base = Path(tempfile.mkdtemp(prefix="ringwing-cache-test-"))
    (base / "home").mkdir()
    try:
        made = Copy(base)
        made.reference = _fly_here()
        made.stale_name = _core_cache.digest_folder_name(made.core)
        made.numba_subfolder = _core_cache.numba_subfolder(made.root)
        warm = _core_cache.warm_folder()
        if warm is None or warm.name != made.stale_name:
            populated = base / "populated"
            made.run({"NUMBA_CACHE_DIR": populated})
            warm = populated / made.numba_subfolder / made.stale_name
        made.stale = base / "stale"
        _core_cache.copy_folder(warm, made.stale)
        yield made
    finally:
        _writable(base)
        shutil.rmtree(base, ignore_errors=True)


def _seed(root: Path, folders: dict) -> None:
    """Make ``root`` (the folder numba uses for the copy's core at one place) hold ``folders``:
    digest folder name -> the cache to put there."""
    shutil.rmtree(root, ignore_errors=True)
    for name, cache in folders.items():
        assert cache.is_dir(), f"no cache at {cache}"
        _core_cache.copy_folder(cache, root / name)


def _check_loads_the_seeded_cache(copy: Copy, root: Path, env: dict, read_only: bool = False) -> None:
    """The unchanged copy finds the stale code in ``root``'s digest folder and flies launch 1 with it."""
    copy.set_gravity_factor(1)
    unchanged = copy.run(env, read_only=read_only)
    assert unchanged["folder"] == str(root / copy.stale_name), unchanged["folder"]
    assert unchanged["cache_hits"] > 0, "the seeded cache was not used: the test would prove nothing"
    assert {key: unchanged[key] for key in DISTANCES} == copy.reference


def _check_flies_the_change(copy: Copy, changed: dict, root: Path, fresh_name: str) -> None:
    """The changed copy looked for its code in the new digest's folder beside the stale one, and flew
    the changed gravity."""
    assert fresh_name != copy.stale_name
    assert changed["folder"] == str(root / fresh_name), changed["folder"]
    for key in DISTANCES:
        # stale machine code would fly the old distance exactly; g times 2 flies much shorter
        assert changed[key] < 0.9 * copy.reference[key], (key, changed[key], copy.reference[key])


@pytest.fixture(scope="module")
def compiled_change(copy):
    """The module's one compilation: with ``NUMBA_CACHE_DIR`` seeded with the stale code, the unchanged
    copy flies launch 1 (loading it), then the copy with gravity doubled (compiling the changed core
    into its digest folder there, ``fresh``)."""
    cache_dir = copy.base / "numba-cache-dir"
    env = {"NUMBA_CACHE_DIR": cache_dir}
    root = cache_dir / copy.numba_subfolder
    _seed(root, {copy.stale_name: copy.stale})
    _check_loads_the_seeded_cache(copy, root, env)
    copy.set_gravity_factor(GRAVITY_FACTOR)
    fresh_name = _core_cache.digest_folder_name(copy.core)
    changed = copy.run(env)
    copy.set_gravity_factor(1)
    return SimpleNamespace(root=root, changed=changed, fresh_name=fresh_name, fresh=root / fresh_name)


@pytest.mark.slow
def test_numba_cache_dir_sees_a_changed_core_source(copy, compiled_change):
    """Issue 7: with NUMBA_CACHE_DIR set, doubling gravity in core/dynamics.py changes simulate and
    simulate_many (they returned the old 37.868 m); the changed core compiled, it loaded nothing."""
    changed = compiled_change.changed
    _check_flies_the_change(copy, changed, compiled_change.root, compiled_change.fresh_name)
    assert changed["cache_hits"] == 0, "the changed core loaded cached code"


def _check_sees_the_change(copy: Copy, compiled_change, root: Path, env: dict, read_only=False) -> None:
    """At the place whose core folder is ``root``: the unchanged copy loads the stale code seeded there;
    the copy with gravity doubled looks in the new digest's folder (seeded with the change compiled
    by :func:`compiled_change`, so that nothing compiles again) and flies the change."""
    _seed(root, {copy.stale_name: copy.stale, compiled_change.fresh_name: compiled_change.fresh})
    _check_loads_the_seeded_cache(copy, root, env, read_only=read_only)
    copy.set_gravity_factor(GRAVITY_FACTOR)
    changed = copy.run(env, read_only=read_only)
    copy.set_gravity_factor(1)
    assert changed["cache_hits"] > 0, "the seeded change was not loaded: it compiled again"
    _check_flies_the_change(copy, changed, root, compiled_change.fresh_name)


@pytest.mark.slow
def test_in_tree_cache_sees_a_changed_core_source(copy, compiled_change):
    """Issue 7: without NUMBA_CACHE_DIR numba caches in the package's __pycache__; a changed core
    source changes the result there too.

    Before issue 16 the changed core compiled here; now the same change, compiled once by
    :func:`compiled_change`, is seeded beside the stale code.  The stale code still sits where
    numba looks and is loaded for the unchanged sources, and the changed sources must not run it:
    a guard that missed the change here would find the stale folder and fly the old distance, as
    before.
    """
    pycache = copy.core / "__pycache__"
    try:
        _check_sees_the_change(copy, compiled_change, pycache, {"XDG_CACHE_HOME": copy.base / "xdg-unused"})
    finally:
        shutil.rmtree(pycache, ignore_errors=True)


@pytest.mark.slow
def test_read_only_install_sees_a_changed_core_source(copy, compiled_change):
    """Issue 7: a read-only install falls back to numba's user-wide cache (not to compiling in
    memory, as the old guard's comment said); a changed core source changes the result there too.

    The copy is read-only while each run lasts (its sources change in between, as an upgrade
    in place would change them).  As in the in-tree test, the change compiled once by
    :func:`compiled_change` is seeded beside the stale code (issue 16), and the changed sources
    must look for their code in its folder, not run the stale code.
    """
    xdg = copy.base / "xdg"
    root = xdg / "numba" / copy.numba_subfolder
    _check_sees_the_change(copy, compiled_change, root, {"XDG_CACHE_HOME": xdg}, read_only=True)
    assert not (copy.core / "__pycache__").exists()  # numba could not write there


def test_core_functions_cache_in_the_digest_folder():
    """Every compiled core function caches below a folder named by the digest of all core sources."""
    from ringwing.core import _cache, batch, dynamics, integrators, interpolation, summary

    expected = _core_cache.digest_folder_name(PACKAGE / "core")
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
