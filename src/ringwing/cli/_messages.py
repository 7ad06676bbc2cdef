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

from ..errors import alternatives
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

#: The track readers' choices (:func:`ringwing.experiment.read_tracks`): field -> the flag of
#: ``ringwing tracks``, the key of a file's comma option (``FILE,length_unit=cm`` for ``compare``
#: and ``figures --observed``) and the placeholder of a remedy that offers no values.
READER_OPTIONS = {
    "length_unit": ("--length-unit", "length_unit", "UNIT"),
    "time_unit": ("--time-unit", "time_unit", "UNIT"),
    "frame_rate_hz": ("--frame-rate", "frame_rate", "HZ"),
    "trk": ("--trk-name", "trk", "NAME"),
    "track": ("--track-name", "track", "NAME"),
    "delimiter": ("--delimiter", "delimiter", "CHAR"),
    "extra_columns": ("--extra-columns", "extra_columns", "ignore"),
}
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


def input_words(error, fields: dict | None = None, remedies: dict | None = None) -> str:
    """An :class:`~ringwing.errors.InputError` or a field warning in the command line's words.

    The field is named by the flag that sets it (:data:`FIELD_FLAGS`, or ``fields`` of one
    command, whose values may be functions of the error; a field without a flag keeps its name)
    and remedies are spelled for the command line (``--extrapolate clamp``, and ``remedies``),
    from the error's structure, not from its text.
    """
    name = (FIELD_FLAGS if fields is None else fields).get(error.field)
    if callable(name):
        name = name(error)
    line = error.words(name, {**REMEDIES, **(remedies or {})})
    line = line.strip().splitlines()[0] if line.strip() else type(error).__name__
    return _NUMPY_REPR.sub(lambda m: m.group(1), line)


def reader_flag_words(error) -> str:
    """A track reader's error as ``ringwing tracks`` words it: ``--length-unit cm``, ``--trk-name``."""
    fields = {**FIELD_FLAGS, **{field: flag for field, (flag, _, _) in READER_OPTIONS.items()}}
    remedies = {
        field: (lambda values, flag=flag, meta=meta: f"{flag} {alternatives(values) if values else meta}")
        for field, (flag, _, meta) in READER_OPTIONS.items()
    }
    return input_words(error, fields, remedies)


def file_option_words(error, entry) -> str:
    """A track reader's error in the words of a file's comma options (``FILE,length_unit=cm``).

    ``entry(key)`` is the entry as the user typed it without option ``key``: a remedy reads
    ``track.csv,time_unit=frames,frame_rate=HZ``, a field names the option given
    (``,length_unit=m: the file says its lengths are in 'cm'``).
    """

    def given(key):
        return lambda e: f",{key}={plain(e.value)}" if e.value is not None else f",{key}="

    fields = {**FIELD_FLAGS, **{field: given(key) for field, (_, key, _) in READER_OPTIONS.items()}}
    remedies = {
        field: (
            lambda values, key=key, meta=meta: f"{entry(key)},{key}={'|'.join(values) if values else meta}"
        )
        for field, (_, key, meta) in READER_OPTIONS.items()
    }
    return input_words(error, fields, remedies)


def cli_words(message: str) -> str:
    """One line of a message that carries no structure (not an :class:`~ringwing.errors.InputError`).

    Only its first line is kept, with numpy scalars written as numbers (``np.float64(-5.0)`` ->
    ``-5.0``; a value shown without :func:`ringwing._validation.show`).  Field names and
    remedies are not rewritten here: errors that name an input carry it (:func:`input_words`).
    """
    line = message.strip().splitlines()[0] if message.strip() else ""
    return _NUMPY_REPR.sub(lambda m: m.group(1), line)


__all__ = [
    "FIELD_FLAGS",
    "READER_OPTIONS",
    "cli_words",
    "file_option_words",
    "input_words",
    "plain",
    "reader_flag_words",
]
