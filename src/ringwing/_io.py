"""Writing files whole or not at all: the one helper that the CLI, plotting and analysis share.

Every output of ringwing (study tables, figures, trajectory CSVs, Tracker projects, solver
tables) is written through :func:`atomic_path`: a temporary file in the same folder, renamed
onto the target only when it is complete, so that a crash, a full disk or an interrupt leaves
the previous file (or none), never half a new one.
"""

from __future__ import annotations

import contextlib
import os
import secrets
from pathlib import Path

__all__ = ["atomic_path"]


@contextlib.contextmanager
def atomic_path(path):
    """A temporary path beside ``path``; renamed onto ``path`` when the block ends without error.

    The temporary name keeps the suffix of ``path`` (writers that infer a
    format or a compression from it see the same one) and lies in the same
    folder, so that the final :func:`os.replace` is a rename on one file
    system: readers see either the old file or the complete new one.

    Parameters
    ----------
    path : str or path-like
        The file to write.

    Yields
    ------
    pathlib.Path
        Where the block writes the file (it does not exist yet).  If the
        block raises, or is interrupted, the temporary file is removed and
        ``path`` is left as it was.
    """
    path = Path(path)
    tmp = path.with_name(f".{path.name}.{secrets.token_hex(4)}.tmp{path.suffix}")
    try:
        yield tmp
        os.replace(tmp, path)
    except BaseException:
        with contextlib.suppress(OSError):
            tmp.unlink()
        raise
