"""The ``ringwing`` command's entry point: Ctrl-C at any moment is one line and exit code 130.

A module of its own, outside the package, so that its SIGINT handler is in place before the
package and its command line are imported (an interrupt during those imports is reported like
any other), and so that an interrupt in the last moments, after the command finished but before
the process ends, still exits 130 (the issue of the command line's interrupts: ``calibrate`` once
ignored a late Ctrl-C and exited 0).
"""

from __future__ import annotations

import contextlib
import os
import signal
import sys

#: Exit code of an interrupted command (128 + SIGINT), as the shells report it.
INTERRUPTED = 130


def main() -> int:
    """Run the command line (``ringwing.cli.main``) with interrupts counted from the first moment.

    Never returns: the process ends here with the command's exit code (130 if a Ctrl-C came at
    any moment), without the interpreter's teardown, during which a late SIGINT would otherwise
    kill it with no message (the teardown restores the default handler).
    """
    seen = []

    def interrupt(signum, frame):  # Python's own behaviour (KeyboardInterrupt), and a record of it
        seen.append(signum)
        raise KeyboardInterrupt

    def unraisable(info):  # a Ctrl-C that lands in a finalizer or a callback is the same Ctrl-C
        if not issubclass(info.exc_type, KeyboardInterrupt):
            sys.__unraisablehook__(info)

    signal.signal(signal.SIGINT, interrupt)
    sys.unraisablehook = unraisable
    try:
        from ringwing.cli import main as command_line

        code = command_line()
    except KeyboardInterrupt:
        code = None
    except BaseException:
        if not seen:
            raise
        code = None  # an import broken by the interrupt (a C extension half loaded)
    # from here on an interrupt is only counted: the decision is ours
    signal.signal(signal.SIGINT, lambda signum, frame: seen.append(signum))
    for stream in (sys.stdout, sys.stderr):
        with contextlib.suppress(OSError, ValueError):  # a closed pipe: nothing more to say
            stream.flush()
    if late_interrupt():
        seen.append(signal.SIGINT)
    if code is None or (seen and code != INTERRUPTED):
        with contextlib.suppress(OSError, ValueError):
            print("ringwing: interrupted", file=sys.stderr, flush=True)
        code = INTERRUPTED
    os._exit(code if isinstance(code, int) else 1)


def late_interrupt() -> bool:
    """Whether a SIGINT is waiting to be handled, with SIGINT blocked from now to the process's end.

    Blocking closes the last window: a Ctrl-C that arrives after this call stays pending (seen
    here) instead of being lost while the process ends (a clean-clone CI run once saw
    ``launches`` exit 0 after a Ctrl-C that landed in its last milliseconds).  One arrived just
    before the block has already run the counting handler at the call's return, or is pending.
    """
    signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGINT})
    _ = _nothing()  # a Python call: the interpreter runs handlers of signals caught before the block
    return signal.SIGINT in signal.sigpending()


def _nothing() -> None:
    return None


if __name__ == "__main__":
    main()
