"""The ``ringwing`` command line: thin commands over the Python API.

One module per group of commands (:mod:`.flights`: simulate, demo,
launches, models; :mod:`.aero`: aero solve; :mod:`.studies`: corridor, montecarlo, sweep, optimize,
sensitivity; their flags in :mod:`._study_flags`) and private modules for
what they share (:mod:`._parser` the parser and its number types,
:mod:`._options` the flight flags, :mod:`._outputs` the output paths,
:mod:`._messages` the wording of errors, :mod:`._notice` the compile
notice, :mod:`._progress` the study's progress bar, :mod:`._outcome` the
rule for flights that did not land).  Only this module knows all commands;
none of the others imports it, so there is no cycle.

Units on the command line: m/s, degrees, Hz, metres, seconds.  Exit codes:
0 done; 1 a flight or a study's flights did not land (the reason on
standard error); 2 bad input, in one line on standard error, never a
traceback; 3 an internal fault (a bug in ringwing: one line, the traceback with
``RINGWING_TRACEBACK=1``); 130 interrupted.
"""

from __future__ import annotations

import argparse
import os
import sys
import traceback
import warnings

from ..errors import FieldWarning, InputError, MissingExtra, NotConverged, TaskError
from . import aero, app, camera, experiment, figures, flights, studies, video
from ._messages import cli_words, input_words
from ._outcome import NoLanding
from ._parser import OverviewFormatter, Parser, UsageError

#: Commands by group, in the order ``ringwing --help`` lists them.
GROUPS = {
    "flights": flights.DESCRIPTIONS,
    "studies (each takes the flight flags of simulate)": studies.DESCRIPTIONS,
    "figures": figures.DESCRIPTIONS,
    "explorer": app.DESCRIPTIONS,
    "video": video.DESCRIPTIONS,
    "cameras (calibration, stereo, 3-D)": camera.DESCRIPTIONS,
    "aerodynamics": aero.DESCRIPTIONS,
    "experiment (tracked footage, comparison, calibration)": experiment.DESCRIPTIONS,
}
COMMANDS = {**flights.COMMANDS, **studies.COMMANDS, **figures.COMMANDS, **app.COMMANDS, **video.COMMANDS,
            **camera.COMMANDS, **aero.COMMANDS, **experiment.COMMANDS}


def _overview() -> str:
    width = max(len(name) for group in GROUPS.values() for name in group) + 2
    lines = []
    for title, group in GROUPS.items():
        lines.append(f"{title}:")
        lines += [f"  {name:{width}s}{text}" for name, text in group.items()]
        lines.append("")
    lines.append("Units: m/s, degrees, Hz, metres, seconds. Each command's flags: ringwing COMMAND --help.")
    lines.append("Exit codes: 0 done, 1 flights did not land, 2 bad input (one line on stderr), 130 stopped.")
    return "\n".join(lines)


def build_parser() -> argparse.ArgumentParser:
    """The argument parser of ``ringwing``."""
    parser = Parser(
        prog="ringwing",
        description="Flight of spinning ring wings (the X-Zylo): one launch, the paper's launches, studies.",
        epilog=_overview(),
        formatter_class=OverviewFormatter,
    )
    parser.add_argument("--version", action="store_true", help="print the version and exit")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=Parser, title="commands")
    sub.help = "one of the commands below"
    flights.build(sub)
    studies.build(sub)
    figures.build(sub)
    app.build(sub)
    video.build(sub)
    camera.build(sub)
    aero.build(sub)
    experiment.build(sub)
    return parser


def _show_warning(message, category, filename, lineno, file=None, line=None):
    """A warning as one line, in the command line's words (not ``file:line: Category: ...`` and source)."""
    text = input_words(message) if isinstance(message, FieldWarning) else cli_words(str(message))
    # a long run announced before it starts is news, not a warning about the input
    kind = "note" if type(message).__name__ == "LongRunNotice" else "warning"
    print(f"ringwing: {kind}: {text}", file=sys.stderr if file is None else file)


def main(argv=None) -> int:
    """Entry point of the ``ringwing`` command; returns the exit code."""
    argv = list(sys.argv[1:] if argv is None else argv)
    with warnings.catch_warnings():
        warnings.showwarning = _show_warning
        try:
            args = build_parser().parse_args(argv)
            if args.version:
                from .. import __version__

                print(f"ringwing {__version__}")
                return 0
            if args.command is None:
                raise UsageError("choose a command: " + ", ".join(COMMANDS) + " (ringwing --help)")
            args.argv = argv
            return COMMANDS[args.command](args)
        except SystemExit as exc:  # --help printed its text
            return exc.code if isinstance(exc.code, int) else 0
        except NoLanding as exc:
            print(f"ringwing: {exc}", file=sys.stderr)
            return 1
        except BrokenPipeError:
            # the reader left (``ringwing simulate | head``): stop quietly, as the shell's tools do,
            # with standard output pointed at nothing so that its flush at exit cannot fail again
            devnull = os.open(os.devnull, os.O_WRONLY)
            os.dup2(devnull, sys.stdout.fileno())
            return 141  # 128 + SIGPIPE
        except InputError as exc:
            print(f"ringwing: error: {input_words(exc)}", file=sys.stderr)
            return 2
        except (UsageError, ValueError, MissingExtra, NotConverged, TaskError) as exc:
            message = cli_words(str(exc)) if str(exc) else type(exc).__name__
            print(f"ringwing: error: {message}", file=sys.stderr)
            return 2
        except OSError as exc:
            if hasattr(exc, "words"):  # an unreachable scheduler names its flag
                message = input_words(exc)
            elif exc.filename:  # "x.csv: Permission denied", not "[Errno 13] Permission denied: 'x.csv'"
                message = f"{exc.filename}: {exc.strerror or exc}"
            else:
                message = cli_words(str(exc)) if str(exc) else type(exc).__name__
            print(f"ringwing: error: {message}", file=sys.stderr)
            return 2
        except MemoryError:
            print("ringwing: error: not enough memory for this command; fly fewer flights", file=sys.stderr)
            return 2
        except KeyboardInterrupt as exc:
            # a study's interrupt says what its checkpoint kept, in the flags' words (its .message,
            # ringwing.analysis.execution.StudyInterrupted); a bare Ctrl-C says nothing more
            detail = getattr(exc, "message", None) or "interrupted"
            print(f"ringwing: {detail}", file=sys.stderr)
            return 130
        except Exception as exc:  # anything else is a fault of ringwing, not of the input
            opencv = sys.modules.get("cv2")
            if opencv is not None and isinstance(exc, opencv.error):
                # OpenCV asserting on degenerate data (a board it cannot fit, a frame it cannot read)
                lines = [line.strip() for line in str(exc).splitlines() if line.strip()]
                print(f"ringwing: error: OpenCV: {lines[-1] if lines else 'failed'}", file=sys.stderr)
                return 2
            return _internal_fault(exc)


#: Set to 1 to see the traceback of an internal fault.
TRACEBACK_VARIABLE = "RINGWING_TRACEBACK"


def _internal_fault(exc: BaseException) -> int:
    """Report a fault of ringwing itself (a bug): one line, exit code 3, the traceback on request."""
    if os.environ.get(TRACEBACK_VARIABLE):
        traceback.print_exception(exc, file=sys.stderr)
    detail = str(exc).strip().splitlines()[0] if str(exc).strip() else ""
    print(
        f"ringwing: internal error (a bug in ringwing, not in your input): {type(exc).__name__}"
        f"{': ' + detail if detail else ''}; please report it with the command line "
        f"({TRACEBACK_VARIABLE}=1 shows the traceback)",
        file=sys.stderr,
    )
    return 3


__all__ = ["COMMANDS", "UsageError", "build_parser", "main"]
