"""Writing files whole or not at all, and reading them within a size limit.

Every output of ringwing (study tables, figures, trajectory CSVs, Tracker projects, solver
tables) is written through :func:`atomic_path`: a temporary file in the same folder, renamed
onto the target only when it is complete, so that a crash, a full disk or an interrupt leaves
the previous file (or none), never half a new one.

Every reader of a user's file reads it through :func:`read_limited`: a file larger than its
format's limit (docs/validity.md, "Size limits of input files") is refused before it is read,
and never more than the limit is read (a file that grows, a FIFO, ``/dev/zero``).
"""

from __future__ import annotations

import contextlib
import os
import secrets
from pathlib import Path

__all__ = ["FileTooLarge", "atomic_path", "read_limited"]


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
