"""Errors that carry their structure: which field, what value, what is allowed, what to do.

A bad input is an :class:`InputError` (a ValueError, so ``except ValueError`` keeps working):
besides its message it keeps the ``field`` it is about (the API's name, ``"angle_deg"``), the
``value`` it got and what is ``allowed``.  Each interface words it in its own terms from that
structure, never by rewriting the text: the command line names the flag that sets the field
(``--angle``), the explorer the control.

A remedy that differs between interfaces (``load it with extrapolate='clamp'`` in Python,
``--extrapolate clamp`` on the command line) is written in the message as a token
``{remedy:NAME}``, spelled by :data:`API_REMEDIES` in ``str(error)`` and by each interface's
own spellings in :meth:`InputError.words`.  A remedy that sets a choice carries the values to
offer, ``{remedy:length_unit=m|cm|mm}``: its spelling is then a function of those values
(``length_unit='m', 'cm' or 'mm'`` in Python, ``--length-unit m, cm or mm`` for ``ringwing
tracks``, ``FILE,length_unit=m|cm|mm`` for a file of ``ringwing compare``); without values
(``{remedy:frame_rate_hz}``) it gets an empty list and names a placeholder.

:class:`MissingExtra` is an optional dependency that is not installed (the message names the
extra to install); :class:`NotConverged` a fit that was required to converge and did not.
Anything else that escapes the library is a fault of ringwing itself, a bug: the command line
reports it as such (exit code 3), never as bad input.
"""

from __future__ import annotations

import re


def alternatives(values, quote: bool = False) -> str:
    """``"'m', 'cm' or 'mm'"`` (``quote``) or ``"m, cm or mm"``: choices as a sentence lists them."""
    shown = [repr(v) if quote else str(v) for v in values]
    return shown[0] if len(shown) == 1 else ", ".join(shown[:-1]) + " or " + shown[-1]


def keyword(name: str, placeholder: str):
    """The Python spelling of a remedy that sets keyword ``name``: ``name='m', 'cm' or 'mm'``."""
    return lambda values: f"{name}={alternatives(values, quote=True) if values else placeholder}"


#: How the Python API spells each remedy token ``{remedy:NAME}`` or ``{remedy:NAME=V1|V2}``: a
#: string, or a function of the values offered; another interface passes its own spellings to
#: :meth:`InputError.words` (the command line: ``--extrapolate clamp``, ``--length-unit cm``).
API_REMEDIES = {
    "clamp": "extrapolate='clamp'",
    "error": "extrapolate='error'",
    "length_unit": keyword("length_unit", "UNIT"),
    "time_unit": keyword("time_unit", "UNIT"),
    "frame_rate_hz": keyword("frame_rate_hz", "HZ"),
    "trk": keyword("trk", "NAME"),
    "track": keyword("track", "NAME"),
    "delimiter": keyword("delimiter", "'CHAR'"),
    "extra_columns": keyword("extra_columns", "'ignore'"),
}
_MISSING = object()
_TOKEN = re.compile(r"\{remedy:(?P<name>[A-Za-z_][A-Za-z0-9_]*)(?:=(?P<values>[^{}]*))?\}")


def spell(text: str, remedies: dict | None = None) -> str:
    """``text`` with every ``{remedy:NAME}`` token spelled by ``remedies`` (default :data:`API_REMEDIES`).

    A spelling is a string, or a function of the token's values (``{remedy:trk=a.trk|b.trk}``
    gives it ``["a.trk", "b.trk"]``); a token no spelling knows is left as it is.
    """
    words = {**API_REMEDIES, **(remedies or {})}

    def spelled(match):
        word = words.get(match.group("name"))
        if word is None:
            return match.group(0)
        if callable(word):
            values = match.group("values")
            return word(values.split("|") if values else [])
        return word

    return _TOKEN.sub(spelled, text)


class InputError(ValueError):
    """A bad input, with the field it is about, the value it got and what is allowed.

    Parameters
    ----------
    field : str
        The API's name of the input (``"angle_deg"``, ``"scales['cl']"``, ``"dt"``).
    detail : str
        The message after ``"field: "``; may hold ``{remedy:NAME}`` tokens.
    value : object, optional
        The value refused.
    allowed : str, optional
        What is allowed, in words (``"a finite number > 0 m/s"``).
    where : str, optional
        Which of several it is about, written before the field (``"flight 3 of 10: "``).
    named : bool
        Whether the message names the field before the detail; False for a choice the caller did
        not make but has to (``length_unit`` of a file that does not record it), whose remedy in
        the detail names the keyword to pass.

    Notes
    -----
    ``str(error)`` is ``"where field: detail"`` in the API's words; :meth:`words` gives it for
    another audience and with another name for the field.

    Examples
    --------
    >>> import ringwing as rw
    >>> from ringwing.errors import InputError
    >>> try:
    ...     rw.Launch(speed=-1.0, angle_deg=10.0, spin_hz=20.0)
    ... except InputError as error:
    ...     print(error.field, error.value)
    speed -1.0
    """

    def __init__(
        self,
        field: str,
        detail: str,
        *,
        value=_MISSING,
        allowed: str | None = None,
        where: str = "",
        named: bool = True,
    ):
        self.field = field
        self.named = named
        self.detail = detail
        self.value = None if value is _MISSING else value
        self.allowed = allowed
        self.where = where
        super().__init__(self.words())

    def words(self, field: str | None = None, remedies: dict | None = None) -> str:
        """The message with the field named ``field`` and remedies spelled by ``remedies``.

        Without arguments it is ``str(error)``, the API's words; the field is left out when ``field``
        is ``""`` or the error is not ``named``.
        """
        name = (self.field if field is None else field) if self.named else ""
        return f"{self.where}{name + ': ' if name else ''}{spell(self.detail, remedies)}"

    def __reduce__(self):  # pickles across processes (a dask worker's error) with its structure
        return (_rebuild, (self.field, self.detail, self.value, self.allowed, self.where, self.named))


def _rebuild(field, detail, value, allowed, where, named=True):
    return InputError(field, detail, value=value, allowed=allowed, where=where, named=named)


class FieldWarning(UserWarning):
    """A warning about one input, with its field (the CLI names the flag, as for an :class:`InputError`)."""

    def __init__(self, field: str, detail: str, *, where: str = ""):
        self.field = field
        self.detail = detail
        self.where = where
        super().__init__(f"{where}{field}: {detail}")

    def words(self, field: str | None = None, remedies: dict | None = None) -> str:
        """The message with the field named ``field`` and remedies spelled by ``remedies``."""
        return f"{self.where}{field or self.field}: {spell(self.detail, remedies)}"


class MissingExtra(RuntimeError):
    """An optional dependency is not installed; the message says which extra brings it."""


class NotConverged(RuntimeError):
    """A fit that was required to converge did not."""


class TaskError(RuntimeError):
    """A task of a study failed permanently (after its retries); ``index`` is its position in ``tasks``."""

    def __init__(self, index, n_tasks, cause):
        self.index = index
        super().__init__(f"task {index} of {n_tasks} failed: {type(cause).__name__}: {cause}")


__all__ = [
    "API_REMEDIES",
    "FieldWarning",
    "InputError",
    "MissingExtra",
    "NotConverged",
    "TaskError",
    "alternatives",
    "keyword",
    "spell",
]
