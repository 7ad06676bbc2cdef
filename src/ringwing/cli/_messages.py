"""Error messages in the words of the command line.

The Python API names its fields (``angle_deg: 95.0 deg is outside...``,
``load it with extrapolate='clamp'``); a user of the command line typed
flags (``--angle``, ``--extrapolate clamp``).  An error that names an input
carries it (:class:`ringwing.errors.InputError`): :func:`input_words` words it with
the flag that sets the field and the command line's remedies, from its structure.
:func:`plain` writes numbers as a person would type them (never ``np.float64(-5.0)``).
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

#: Remedies (:mod:`ringwing.errors`) in the command line's words.
REMEDIES = {"clamp": "--extrapolate clamp", "error": "--extrapolate error"}
#: ``np.float64(-5.0)``, ``np.int64(3)``: numpy scalars as their repr shows them.
_NUMPY_REPR = re.compile(r"\bnp\.(?:float|int|uint|complex)\d*\(([^()]*)\)")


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


def input_words(error) -> str:
    """An :class:`~ringwing.errors.InputError` or a field warning in the command line's words.

    The field is named by the flag that sets it (:data:`FIELD_FLAGS`; a field without a flag
    keeps its name) and remedies are spelled for the command line (``--extrapolate clamp``),
    from the error's structure, not from its text.
    """
    line = error.words(FIELD_FLAGS.get(error.field), REMEDIES)
    line = line.strip().splitlines()[0] if line.strip() else type(error).__name__
    return _NUMPY_REPR.sub(lambda m: m.group(1), line)


def cli_words(message: str) -> str:
    """One line of a message that carries no structure (not an :class:`~ringwing.errors.InputError`).

    Only its first line is kept, with numpy scalars written as numbers (``np.float64(-5.0)`` ->
    ``-5.0``; a value shown without :func:`ringwing._validation.show`).  Field names and
    remedies are not rewritten here: errors that name an input carry it (:func:`input_words`).
    """
    line = message.strip().splitlines()[0] if message.strip() else ""
    return _NUMPY_REPR.sub(lambda m: m.group(1), line)


__all__ = ["FIELD_FLAGS", "cli_words", "input_words", "plain"]
