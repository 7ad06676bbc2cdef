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

__all__ = ["atomic_path", "atomic_paths"]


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

    Raises
    ------
    OSError
        An error of the file system (no space left, no permission) names ``path``, the file the
        user asked for, never the temporary file.
    """
    with atomic_paths(path) as (tmp,):
        yield tmp


@contextlib.contextmanager
def atomic_paths(*paths):
    """Temporary paths beside ``paths``, all renamed onto them when the block ends, or none.

    For files that belong together (a study's CSV table and its definition beside it): if the
    block fails, every temporary file is removed and every target left as it was.  The renames
    come last, one after the other in the same folder (a rename needs no space, so a full disk
    fails the block, before them).  Errors of the file system name the target, as
    :func:`atomic_path` does.
    """
    targets = [Path(p) for p in paths]
    temps = [t.with_name(f".{t.name}.{secrets.token_hex(4)}.tmp{t.suffix}") for t in targets]
    try:
        try:
            yield tuple(temps)
        except OSError as exc:
            raise _named(exc, temps, targets) from exc
        for tmp, target in zip(temps, targets, strict=True):
            try:
                os.replace(tmp, target)
            except OSError as exc:
                raise _named(exc, temps, targets) from exc
    except BaseException:
        for tmp in temps:
            with contextlib.suppress(OSError):
                tmp.unlink()
        raise


def _named(exc: OSError, temps, targets) -> OSError:
    """``exc`` naming the target a temporary file stands for (or the first target when it names none)."""
    name = str(targets[0])
    for tmp, target in zip(temps, targets, strict=True):
        if exc.filename in (str(tmp), tmp):
            name = str(target)
    named = type(exc)(exc.errno, exc.strerror or str(exc), name) if exc.errno else OSError(str(exc))
    if not exc.errno:
        named.filename = name
    return named
