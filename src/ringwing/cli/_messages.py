"""Error messages in the words of the command line.

The Python API names its fields (``angle_deg: 95.0 deg is outside...``,
``load it with extrapolate='clamp'``); a user of the command line typed
flags (``--angle``, ``--extrapolate clamp``).  :func:`cli_words` rewrites an
API message into the flags, and :func:`plain` writes numbers as a person
would type them (never ``np.float64(-5.0)``).
"""

from __future__ import annotations

import math
import re

from ..parameters import PARAMETERS

#: API field named at the start of a message -> the flag that sets it: the launch fields of the
#: parameter registry (:mod:`ringwing.parameters`), then the other fields.  Study fields whose
#: flag differs only in spelling (``n`` -> ``-n``) are here too.
FIELD_FLAGS = {
    **{p.launch_field: p.flag for p in PARAMETERS.values() if p.launch_field and p.flag},
    "spin_direction": "--spin-direction",
    "ring": "--ring",
    "method": "--method",
    "dt": "--dt",
    "rtol": "--rtol",
    "max_step": "--max-step",
    "t_max": "--t-max",
    "extrapolate": "--extrapolate",
    "n": "-n",
    "seed": "--seed",
    "n_base": "--n-base",
    "chunk_size": "--chunk-size",
    "fraction": "--fraction",
    "bounds": "--from/--to",
    "scheduler": "--scheduler",
    "checkpoint": "--checkpoint",
}

#: API spellings inside a message -> the command line's.
_PHRASES = (
    (re.compile(r"extrapolate\s*=\s*['\"]clamp['\"]"), "--extrapolate clamp"),
    (re.compile(r"extrapolate\s*=\s*['\"]error['\"]"), "--extrapolate error"),
)
#: ``np.float64(-5.0)``, ``np.int64(3)``: numpy scalars as their repr shows them.
_NUMPY_REPR = re.compile(r"\bnp\.(?:float|int|uint|complex)\d*\(([^()]*)\)")
_LEADING_FIELD = re.compile(r"^([a-z_]+):(\s)")


def plain(value) -> str:
    """A number as one types it: ``15.94``, ``1e-06``, ``-5``; anything else as ``str``."""
    try:
        number = float(value)
    except (TypeError, ValueError):
        return str(value)
    if isinstance(value, bool) or not math.isfinite(number):
        return str(value)
    if number.is_integer() and abs(number) < 1e15:
        return str(int(number))
    return f"{number:.10g}"


def cli_words(message: str) -> str:
    """One line of ``message`` with numpy reprs made plain and API field names made flags.

    Parameters
    ----------
    message : str
        An error message of the Python API or of the command line.

    Returns
    -------
    str
        Its first line, rewritten.
    """
    line = message.strip().splitlines()[0] if message.strip() else ""
    line = _NUMPY_REPR.sub(lambda m: m.group(1), line)
    for pattern, words in _PHRASES:
        line = pattern.sub(words, line)
    match = _LEADING_FIELD.match(line)
    if match and match.group(1) in FIELD_FLAGS:
        line = FIELD_FLAGS[match.group(1)] + ":" + line[match.end(1) + 1 :]
    return line


__all__ = ["FIELD_FLAGS", "cli_words", "plain"]
