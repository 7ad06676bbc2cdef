"""Output paths of the command line, checked before the first flight.

Every file a command will write (``--save``, ``--csv``, ``--plot``) and
every folder (``--checkpoint``, ``demo --out``) is checked when the command
starts: the folder exists (or can be made) and is writable, the suffix is a
known format, a file is not a folder.  A study's ``--save`` (minutes or
hours of flights) refuses an existing file unless ``--overwrite``; the files
of one flight (seconds of work) may be replaced, and the command says so on
standard error.  The writing itself goes through a temporary file
(:func:`ringwing._io.atomic_path`).
"""

from __future__ import annotations

import os
import sys
from pathlib import Path

from ._parser import UsageError

#: Table files of a single flight.
CSV_FORMATS = (".csv",)


def figure_suffixes() -> tuple[str, ...]:
    """Suffixes ``--plot`` accepts: every format matplotlib saves, ``.png`` first (the usual one)."""
    from ..plotting.figures import figure_formats

    names = sorted(figure_formats(), key=lambda name: (name != "png", name))
    return tuple(f".{name}" for name in names)


def _writable_folder(folder: Path, flag: str, text: str) -> None:
    if not folder.exists():
        raise UsageError(f"{flag}: {text!r}: the folder {str(folder)!r} does not exist")
    if not folder.is_dir():
        raise UsageError(f"{flag}: {text!r}: {str(folder)!r} is a file, not a folder")
    if not os.access(folder, os.W_OK | os.X_OK):
        raise UsageError(f"{flag}: {text!r}: the folder {str(folder)!r} is not writable")


def check_file(text: str, flag: str, formats: tuple[str, ...], *, replace: bool) -> Path:
    """Check that ``text`` can be written as an output file; return its path.

    Parameters
    ----------
    text : str
        The path as typed.
    flag : str
        The option, for the message (``"--save"``).
    formats : tuple of str
        Allowed suffixes, with the dot, lower case.
    replace : bool
        Whether an existing file may be replaced (``False``: it is refused).

    Raises
    ------
    UsageError
        Empty, a folder, an unknown or missing suffix, a missing or
        read-only folder, or an existing file that may not be replaced.
    """
    if not text or not text.strip():
        raise UsageError(f"{flag}: {text!r} is not a file name")
    path = Path(text)
    allowed = ", ".join(formats)
    example = f"{text.rstrip('/')}/result{formats[0]}"
    if path.is_dir():
        raise UsageError(f"{flag}: {text!r} is a folder; give a file name such as {example!r}")
    suffix = path.suffix.lower()
    if not suffix:
        raise UsageError(f"{flag}: {text!r} has no suffix; allowed: {allowed}")
    if suffix not in formats:
        raise UsageError(f"{flag}: {text!r}: the suffix {path.suffix} is not allowed; allowed: {allowed}")
    _writable_folder(path.parent, flag, text)
    if path.exists() or path.is_symlink():
        if not path.is_file():
            raise UsageError(f"{flag}: {text!r} exists and is not a regular file")
        if not replace:
            raise UsageError(f"{flag}: {text!r} exists; give --overwrite to replace it, or another name")
    return path


def check_folder(text: str, flag: str) -> Path:
    """Check that ``text`` is a writable folder, or one that can be made; return its path.

    Raises
    ------
    UsageError
        Empty, an existing file, or a folder that cannot be written or made.
    """
    if not text or not text.strip():
        raise UsageError(f"{flag}: {text!r} is not a folder name")
    path = Path(text)
    if path.exists():
        if not path.is_dir():
            raise UsageError(f"{flag}: {text!r} is a file, not a folder; give a folder (made if missing)")
        if not os.access(path, os.W_OK | os.X_OK):
            raise UsageError(f"{flag}: the folder {text!r} is not writable")
        return path
    ancestor = path.absolute().parent
    while not ancestor.exists():
        ancestor = ancestor.parent
    if not ancestor.is_dir():
        raise UsageError(f"{flag}: {text!r} cannot be made: {str(ancestor)!r} is a file, not a folder")
    if not os.access(ancestor, os.W_OK | os.X_OK):
        raise UsageError(f"{flag}: {text!r} cannot be made: the folder {str(ancestor)!r} is not writable")
    return path


def note_replaced(paths) -> None:
    """One line on standard error naming the existing files a command replaced (none: nothing)."""
    replaced = [str(p) for p in paths]
    if replaced:
        print(f"ringwing: replaced {', '.join(replaced)}", file=sys.stderr)


__all__ = ["CSV_FORMATS", "check_file", "check_folder", "figure_suffixes", "note_replaced"]
