"""Writing files whole or not at all, and reading them within a size limit.

Every output of ringwing (study tables, figures, trajectory CSVs, Tracker projects, solver
tables) is written through :func:`atomic_path`: a temporary file in the same folder, renamed
onto the target only when it is complete, so that a crash, a full disk or an interrupt leaves
the previous file (or none), never half a new one.

Every reader of a user's file reads it through :func:`read_limited`: a file larger than its
format's limit (docs/validity.md, "Files from elsewhere") is refused before it is read,
and never more than the limit is read (a file that grows, a FIFO, ``/dev/zero``).
"""

from __future__ import annotations

import contextlib
import os
import secrets
import threading
from pathlib import Path

__all__ = ["FileTooLarge", "atomic_path", "atomic_paths", "json_text", "read_limited", "written_together"]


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
        pending = getattr(_together, "pending", None)
        if pending is not None:  # inside written_together(): renamed with the rest of the set
            pending.extend(zip(temps, targets, strict=True))
            return
        _rename(temps, targets)
    except BaseException:
        _remove(temps)
        raise


#: Files of the innermost written_together() block, per thread: (temporary, target) pairs.
_together = threading.local()


@contextlib.contextmanager
def written_together():
    """Files written through :func:`atomic_path` inside the block become visible together at its end.

    For a command that writes a set of files (``ringwing demo``, ``ringwing figures``): if the
    block fails or is interrupted, none of the set replaces anything and every temporary file is
    removed; otherwise all are renamed onto their targets at the end.  Blocks nest: the inner
    files go with the outer set.
    """
    outer = getattr(_together, "pending", None)
    pending: list = []
    _together.pending = pending
    try:
        yield
    except BaseException:
        _together.pending = outer
        _remove([tmp for tmp, _ in pending])
        raise
    _together.pending = outer
    if outer is not None:
        outer.extend(pending)
        return
    temps, targets = [t for t, _ in pending], [target for _, target in pending]
    try:
        _rename(temps, targets)
    except BaseException:
        _remove(temps)
        raise


def _rename(temps, targets) -> None:
    for tmp, target in zip(temps, targets, strict=True):
        try:
            os.replace(tmp, target)
        except OSError as exc:
            raise _named(exc, temps, targets) from exc


def _remove(temps) -> None:
    for tmp in temps:
        with contextlib.suppress(OSError):
            Path(tmp).unlink()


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


class FileTooLarge(ValueError):
    """A file larger than its format's size limit (a ``ValueError``: bad input)."""


def read_limited(path, limit_bytes: int, what: str) -> bytes:
    """The bytes of ``path``, refused if it holds more than ``limit_bytes``.

    Parameters
    ----------
    path : str or path-like
        The file.
    limit_bytes : int
        The most bytes the format may have (docs/validity.md).
    what : str
        The format in words, for the message (``"a Tracker project"``).

    Raises
    ------
    FileTooLarge
        ``"<path>: more than <limit> bytes, the limit for <what> (docs/validity.md)"``, before
        more than ``limit_bytes + 1`` bytes are read.
    ValueError
        When the file cannot be opened or read (naming it and the system's reason).
    """
    path = Path(path)
    try:
        with path.open("rb") as stream:
            # a regular file says its size before it is read; a FIFO or a device is read up to the limit
            too_large = os.fstat(stream.fileno()).st_size > limit_bytes
            data = b"" if too_large else stream.read(limit_bytes + 1)
    except OSError as exc:
        raise ValueError(f"{path}: cannot be read ({exc.strerror or exc}); {what} is expected") from None
    if too_large or len(data) > limit_bytes:
        raise FileTooLarge(
            f"{path}: more than {limit_bytes:,} bytes, the limit for {what} (docs/validity.md)"
        )
    return data


def json_text(value, **options) -> str:
    """``value`` as strict JSON: a NaN or an infinity becomes ``null`` (JSON has neither).

    ``json.dumps`` writes ``NaN`` and ``Infinity``, which no other JSON reader accepts; here every
    non-finite float (numpy's too) in dicts, lists and tuples is ``None`` first, and the text is
    made with ``allow_nan=False`` so that nothing else can slip through.  ``options`` go to
    ``json.dumps`` (``indent``, ``sort_keys``).
    """
    import json
    import math

    def finite(item):
        if isinstance(item, dict):
            return {k: finite(v) for k, v in item.items()}
        if isinstance(item, list | tuple):
            return [finite(v) for v in item]
        if isinstance(item, float) or (type(item).__module__ == "numpy" and hasattr(item, "dtype")):
            number = item.item() if hasattr(item, "item") else item
            if isinstance(number, float) and not math.isfinite(number):
                return None
            return number
        return item

    return json.dumps(finite(value), allow_nan=False, **options)
