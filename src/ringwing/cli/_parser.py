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


class Parser(argparse.ArgumentParser):
    """An argument parser whose mistakes raise :class:`UsageError` (one line) instead of exiting.

    Help texts that need imports beyond the parser's (the names a study may
    vary) are given as ``lazy_help`` callables on the action, and made only
    when help is shown.
    """

    def __init__(self, *args, **kwargs):
        kwargs.setdefault("allow_abbrev", False)  # a saved command line must mean the same later
        kwargs.setdefault("formatter_class", HelpFormatter)
        super().__init__(*args, **kwargs)
        # a value that starts with a minus is a value, not a flag: "--roi -10,-10,50,50" and
        # "--first -3,4" as well as "--angle -5" (argparse knows only single negative numbers)
        self._negative_number_matcher = NEGATIVE_VALUES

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
