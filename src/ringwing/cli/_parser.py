"""The parser of ``ringwing`` and its number types: mistakes are one line, never a usage dump.

:class:`Parser` raises :class:`UsageError` (exit code 2, one line) where argparse would print its
usage and exit, in the words ``--flag: what is wrong``; the number types refuse words, NaN and
infinities with the flag's unit.  Saved command lines must mean the same later, so flags are never
abbreviated.
"""

from __future__ import annotations

import argparse
import math
import re


class UsageError(Exception):
    """A command-line mistake: reported in one line, exit code 2."""


_ARGUMENT = re.compile(r"^argument ([^:]+): (.*)$", re.S)
_CHOICE = re.compile(r"^invalid choice: (.+?) \(choose from (.+)\)$", re.S)


def argparse_words(message: str) -> str:
    """argparse's ``argument --speed: invalid choice: 'x' (choose from 'a', 'b')`` as ``--speed: 'x'...``."""
    match = _ARGUMENT.match(message)
    if not match:
        return message
    flag, text = match.groups()
    flag = "command" if flag in ("COMMAND", "command") else flag.split("/")[0]
    choice = _CHOICE.match(text)
    if choice:
        value, allowed = choice.groups()
        allowed = ", ".join(a.strip().strip("'") for a in allowed.split(","))
        hint = " (ringwing --help)" if flag == "command" else ""
        text = f"{value} is not allowed; choose one of {allowed}{hint}"
    return f"{flag}: {text}"


class HelpFormatter(argparse.HelpFormatter):
    """Help that never breaks a word at its hyphen (``xzylo-painted``, ``k-omega-sst`` stay whole)."""

    def _split_lines(self, text, width):
        import textwrap

        return textwrap.wrap(" ".join(text.split()), width, break_on_hyphens=False)


class OverviewFormatter(HelpFormatter, argparse.RawDescriptionHelpFormatter):
    """:class:`HelpFormatter` that keeps the description and epilog as written (the command list)."""


#: A negative number or a comma-separated list of numbers starting with one (no flag looks so).
NEGATIVE_VALUES = re.compile(r"^-(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?(,[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?)*$")


def _shown(value) -> str:
    text = value if isinstance(value, str) else repr(value)
    return text if len(text) <= 60 else text[:57] + "..."


#: Where a parse keeps the values of the flags given so far (removed when the parse ends).
_GIVEN = "_ringwing_flags_given"


class StoreOnce(argparse.Action):
    """``store`` that refuses a flag given twice with different values (``--speed 10 --speed 12``).

    argparse keeps the last value silently; a command line that says two things is an error.
    """

    def __call__(self, parser, namespace, values, option_string=None):
        given = namespace.__dict__.setdefault(_GIVEN, {})
        if self.dest in given and given[self.dest] != values:
            parser.error(
                f"{option_string or self.dest}: given twice, as {_shown(given[self.dest])} and as "
                f"{_shown(values)}; give it once"
            )
        given[self.dest] = values
        setattr(namespace, self.dest, values)


class AppendNamed(argparse.Action):
    """``append`` of ``(NAME, VALUE)`` pairs that refuses one NAME with two values.

    ``--uncertainty table=0.5 --uncertainty table=1`` kept the last silently.
    """

    def __call__(self, parser, namespace, values, option_string=None):
        name, value = values
        items = list(getattr(namespace, self.dest, None) or [])
        for known, earlier in items:
            if known == name and earlier != value:
                parser.error(
                    f"{option_string}: {name} is given twice, as {name}={_shown(earlier)} and as "
                    f"{name}={_shown(value)}; give it once"
                )
        setattr(namespace, self.dest, [*items, values])


class Parser(argparse.ArgumentParser):
    """An argument parser whose mistakes raise :class:`UsageError` (one line) instead of exiting.

    Help texts that need imports beyond the parser's (the names a study may
    vary) are given as ``lazy_help`` callables on the action, and made only
    when help is shown.  A flag given twice with different values is an error (:class:`StoreOnce`).
    """

    def __init__(self, *args, **kwargs):
        kwargs.setdefault("allow_abbrev", False)  # a saved command line must mean the same later
        kwargs.setdefault("formatter_class", HelpFormatter)
        super().__init__(*args, **kwargs)
        # a value that starts with a minus is a value, not a flag: "--roi -10,-10,50,50" and
        # "--first -3,4" as well as "--angle -5" (argparse knows only single negative numbers)
        self._negative_number_matcher = NEGATIVE_VALUES
        self.register("action", None, StoreOnce)
        self.register("action", "store", StoreOnce)

    def parse_known_args(self, args=None, namespace=None):
        namespace, extras = super().parse_known_args(args, namespace)
        namespace.__dict__.pop(_GIVEN, None)  # a subcommand's values came up with its namespace
        return namespace, extras

    def error(self, message):
        raise UsageError(argparse_words(message))

    def format_help(self):
        for action in self._actions:
            lazy = getattr(action, "lazy_help", None)
            if lazy is not None:
                action.help = lazy().replace("%", "%%")
        return super().format_help()


def lazy_help(action, make) -> None:
    """Give ``action`` the help text ``make()``, computed only when help is shown."""
    action.help = "(see --help)"
    action.lazy_help = make


def number(unit: str = ""):
    """An argparse type: a finite number (``nan``, ``inf`` and words are refused)."""
    where = f" ({unit})" if unit else ""

    def parse(text: str) -> float:
        try:
            value = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{text!r} is not a number{where}") from None
        if not math.isfinite(value):
            raise argparse.ArgumentTypeError(f"{text!r} is not allowed; give a finite number{where}")
        return value

    return parse


def whole(text: str) -> int:
    """An argparse type: a whole number (``2000``, ``1e3``; not ``1.5`` or ``nan``)."""
    try:
        return int(text)
    except ValueError:
        pass
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a whole number") from None
    if not (math.isfinite(value) and value.is_integer()):
        raise argparse.ArgumentTypeError(f"{text!r} is not a whole number")
    return int(value)


def random_seed(text: str) -> int:
    """An argparse type: a random seed, a whole number >= 0."""
    value = whole(text)
    if value < 0:
        raise argparse.ArgumentTypeError(f"{value} is not allowed; a seed is a whole number >= 0")
    return value


__all__ = [
    "HelpFormatter",
    "OverviewFormatter",
    "Parser",
    "UsageError",
    "argparse_words",
    "lazy_help",
    "number",
    "random_seed",
    "whole",
]
