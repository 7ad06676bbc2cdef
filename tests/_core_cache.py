"""The warm numba cache of the core, copied into a fresh cache place by the tests that need one.

Compiling the flight core takes 30-60 s of one core.  Tests of the cache (tests/test_cache.py) and
of the compile notice (tests/test_cli.py) each need the core cached in a place of their own; before
issue 16 each compiled it there, five compilations and most of the suite's wall time.  The machine
code the test process itself loaded (or compiled, on a cold cache: work the suite does anyway)
is valid in any other cache place of the same sources: numba keys an entry to the SHA-256 of its
source file, the function's byte code and the machine, not to the file's path or time
(``numba.core.caching``).  So those tests copy it, and compile only what they are about.
"""

from __future__ import annotations

import hashlib
import os
import shutil
import subprocess
import sys
import tempfile
from collections.abc import Iterable
from pathlib import Path


def digest_folder_name(core: Path) -> str:
    """Name of the cache folder of the sources in ``core`` (``ringwing-core-`` and 16 hex digits of the
    SHA-256 of every ``core/*.py``'s name and contents), computed here, not by the code under test."""
    sha = hashlib.sha256()
    for source in sorted(core.glob("*.py")):
        sha.update(source.name.encode() + source.read_bytes())
    return "ringwing-core-" + sha.hexdigest()[:16]


def warm_folder() -> Path | None:
    """The folder the test process caches the core in (the digest folder), or None if numba compiles
    the core in memory here.  Call it after flying what the copied cache must hold."""
    from ringwing.core import _cache, integrators

    folder = _cache.cache_folder_of(integrators.integrate_diagnosed)
    return Path(folder) if folder and Path(folder).is_dir() else None


def numba_subfolder(pythonpath: Path | None = None) -> str:
    """The folder numba makes for the core below ``NUMBA_CACHE_DIR`` or its user-wide cache (the core's
    directory name and a hash of its path), found by importing the core in a child, as numba names it.

    ``pythonpath`` is where the child imports ringwing from (the test process's ringwing if None).
    """
    with tempfile.TemporaryDirectory(prefix="ringwing-numba-probe-") as cache_dir:
        env = {k: v for k, v in os.environ.items() if not k.startswith("NUMBA_")}
        env["NUMBA_CACHE_DIR"] = cache_dir
        if pythonpath is not None:
            env["PYTHONPATH"] = str(pythonpath)
        done = subprocess.run(
            [sys.executable, "-c", "import ringwing.core.integrators"],
            env=env,
            capture_output=True,
            text=True,
            timeout=120,
        )
        assert done.returncode == 0, done.stderr[-3000:]
        (root,) = Path(cache_dir).iterdir()  # numba's folder for that core (its path, hashed)
        return root.name


def copy_folder(source: Path, target: Path, leave_out: Iterable[str] = ()) -> None:
    """Copy the cache folder ``source`` to ``target``, without the entries of the functions named in
    ``leave_out`` (``module.function``, as numba names the files); each must have been there."""
    shutil.copytree(source, target, dirs_exist_ok=True)
    for name in leave_out:
        entries = list(target.glob(f"{name}-*"))
        assert entries, f"{name} is not in the warm cache {source}: nothing would compile"
        for entry in entries:
            entry.unlink()
