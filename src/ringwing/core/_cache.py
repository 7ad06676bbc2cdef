"""Keep numba's on-disk cache consistent across the core's modules.

numba invalidates a cached function when *its own* source file changes, but
not when a function it calls, in another module, changes: a cached
integrator would keep the old right-hand side compiled into it.  This guard
stores a digest of all core sources next to the cache and clears the cached
machine code of the core when the digest differs.
"""

from __future__ import annotations

import hashlib
from pathlib import Path

_CORE = Path(__file__).resolve().parent
_STAMP = _CORE / "__pycache__" / "ringwing-core-sources.sha256"


def _digest() -> str:
    sha = hashlib.sha256()
    for source in sorted(_CORE.glob("*.py")):
        sha.update(source.name.encode())
        sha.update(source.read_bytes())
    return sha.hexdigest()


def ensure_fresh_cache() -> None:
    """Delete the core's cached machine code if any core source changed since it was written."""
    digest = _digest()
    try:
        if _STAMP.read_text() == digest:
            return
    except OSError:
        pass
    try:
        _STAMP.parent.mkdir(exist_ok=True)
        for cached in _STAMP.parent.glob("*.nb[ic]"):
            cached.unlink(missing_ok=True)
        _STAMP.write_text(digest)
    except OSError:
        # a read-only install cannot cache at all; numba then compiles in memory
        pass
