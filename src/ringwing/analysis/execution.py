"""Run the tasks of a large study locally or on a dask cluster, with checkpoints.

A study (Monte Carlo, sweep, Sobol) is split by the caller into *tasks*, each a
picklable chunk of thousands of flights, and flown by a top-level, importable
function ``func(task) -> dict of numpy arrays``.  :func:`run_tasks` runs them:

* locally, one after another in this process (each task already uses every core
  through numba's ``prange``, so running tasks side by side would only compete);
* on a dask cluster (``scheduler="tcp://host:port"`` or ``client=``), one dask
  task per study task, surviving lost workers;

and, given ``checkpoint=``, saves each finished task so that an interrupted study
resumes where it stopped.  Ctrl-C stops a study *between* tasks: it raises
:class:`StudyInterrupted`, which says how many tasks were kept
(:func:`interrupt_message` gives the one line to print).  A scheduler address is
checked, and the scheduler probed with a short timeout, before a client
connects (:func:`check_scheduler_address`, :class:`SchedulerUnavailable`).
See ``docs/execution.md``.

Neither dask nor rich is imported until they are needed: ``import
ringwing.analysis.execution`` stays light, and both remain optional.
"""

from __future__ import annotations

import json
import math
import os
import signal
import socket
import struct
import sys
import tempfile
import threading
import time
import uuid
import warnings
import zipfile
from pathlib import Path

import numpy as np

from ..errors import InputError, MissingExtra, TaskError

__all__ = [
    "DEFAULT_CONNECT_TIMEOUT",
    "CheckpointWarning",
    "SchedulerUnavailable",
    "StudyInterrupted",
    "TaskError",
    "check_scheduler_address",
    "interrupt_message",
    "run_tasks",
]

_DASK_HINT = 'install dask to run on a cluster: pip install "ringwing[dask]"'
_RICH_HINT = 'install rich to show progress: pip install "rich>=13" (a dependency of ringwing)'

#: Checkpoint layout: ``<dir>/manifest.json`` and ``<dir>/task-000042.npz``.
_MANIFEST = "manifest.json"
_FORMAT = "ringwing-checkpoint"
_FORMAT_VERSION = 1


class CheckpointWarning(UserWarning):
    """A damaged file in a checkpoint folder: its task is computed again instead of loaded."""


class StudyInterrupted(KeyboardInterrupt):
    """Ctrl-C stopped :func:`run_tasks` between two tasks.

    A ``KeyboardInterrupt``, so that code which lets a Ctrl-C through (``except
    Exception``) still does.  ``str(exc)`` is the line for a Python user;
    :attr:`message` is the line for the command line.

    Attributes
    ----------
    kept : int
        Tasks saved in the checkpoint (0 without one), including tasks loaded
        from an earlier run.
    n_tasks : int
        Tasks of the study.
    checkpoint : pathlib.Path or None
        The checkpoint directory.
    """

    def __init__(self, kept, n_tasks, checkpoint):
        self.kept, self.n_tasks = int(kept), int(n_tasks)
        self.checkpoint = None if checkpoint is None else Path(checkpoint)
        super().__init__(interrupt_message(self, interface="python"))

    @property
    def message(self) -> str:
        """The one line the command line prints (flags, not keyword arguments)."""
        return interrupt_message(self, interface="cli")


def interrupt_message(exc=None, interface="cli") -> str:
    """The one line to print for a Ctrl-C, saying what was kept.

    Parameters
    ----------
    exc : BaseException, optional
        The ``KeyboardInterrupt`` caught; a :class:`StudyInterrupted` says how
        many tasks its checkpoint kept, anything else gives ``"interrupted"``.
    interface : {"cli", "python"}
        Words of the command line (``--checkpoint DIR``, "rerun the same
        command") or of the Python API (``checkpoint=DIR``).

    Returns
    -------
    str
        For example ``interrupted: 14 of 100 chunks kept in runs/mc (rerun the
        same command to resume)``, or ``interrupted; nothing saved (use
        --checkpoint DIR to keep finished chunks)``.
    """
    if interface not in ("cli", "python"):
        raise ValueError(f"interface: {interface!r}; allowed: 'cli', 'python'")
    if not isinstance(exc, StudyInterrupted):
        return "interrupted"
    cli = interface == "cli"
    if exc.checkpoint is None:
        option = "--checkpoint DIR" if cli else "checkpoint=DIR"
        return f"interrupted; nothing saved (use {option} to keep finished chunks)"
    again = "rerun the same command" if cli else "call again with the same arguments"
    return f"interrupted: {exc.kept} of {exc.n_tasks} chunks kept in {exc.checkpoint} ({again} to resume)"


def _is_interrupt(exc) -> bool:
    """True for a Ctrl-C, also when it surfaced as the ``SystemError`` of a compiled call.

    A Python signal handler that raises while numba's dispatcher is still
    inside a compiled function leaves the exception set when the call
    returns, and CPython reports ``SystemError: ... returned a result with an
    exception set`` with the ``KeyboardInterrupt`` as its cause.
    """
    seen = set()
    while exc is not None and id(exc) not in seen:
        if isinstance(exc, KeyboardInterrupt):
            return True
        if not isinstance(exc, SystemError):
            return False
        seen.add(id(exc))
        exc = exc.__cause__ or exc.__context__
    return False


class _Interrupts:
    """Defers Ctrl-C to the gaps between tasks while :func:`run_tasks` runs.

    Numba cannot be interrupted inside a compiled ``prange`` loop, and a
    ``KeyboardInterrupt`` raised in the middle of a dask call (for example
    while ``Future.result`` waits) cancels dask's shared gather of the client
    and can break the client's later calls.  So the first SIGINT only sets
    :attr:`requested`, which the task loops check between tasks; a second one
    raises at once (the user insists).  Installed only in the main thread and
    only over Python's default handler: a handler of the caller's, or an
    ignored SIGINT (a background job), is left alone.
    """

    def __init__(self):
        self.requested = False
        self._old = None

    def __enter__(self):
        if (
            threading.current_thread() is threading.main_thread()
            and signal.getsignal(signal.SIGINT) is signal.default_int_handler
        ):
            self._old = signal.signal(signal.SIGINT, self._handle)
        return self

    def __exit__(self, *exc):
        if self._old is not None:
            signal.signal(signal.SIGINT, self._old)
            self._old = None
        return False

    def _handle(self, signum, frame):
        if self.requested:
            raise KeyboardInterrupt
        self.requested = True

    def check(self):
        """Raise ``KeyboardInterrupt`` if a Ctrl-C came since the last task."""
        if self.requested:
            raise KeyboardInterrupt


#: Seconds to connect to a scheduler and exchange dask's handshake, unless
#: ``connect_timeout=`` or the environment variable ``RINGWING_CONNECT_TIMEOUT`` says otherwise.
DEFAULT_CONNECT_TIMEOUT = 5.0
_CONNECT_TIMEOUT_ENV = "RINGWING_CONNECT_TIMEOUT"
#: Address schemes of dask's comm backends; those with a TCP socket underneath get probed.
_HOST_PORT_SCHEMES = ("tcp", "tls", "ws", "wss", "ucx")
_SCHEMES = (*_HOST_PORT_SCHEMES, "inproc")
#: Largest dask handshake accepted by the probe: the real one is about 60 bytes, and a
#: length read from another protocol's bytes is usually absurd (``HTTP/1.1`` reads as 3.5e18).
_MAX_HANDSHAKE_BYTES = 1 << 16
#: How often the task loops look for a Ctrl-C while they wait for a cluster, s.
_POLL = 0.05


class SchedulerUnavailable(ConnectionError):
    """No dask scheduler answers at the address given.

    Attributes
    ----------
    address : str
        The address tried.
    reason : str
        ``"refused"`` (nothing listens), ``"unreachable"`` (no answer or no
        route), ``"unknown-host"``, ``"not-dask"`` (the peer does not speak
        dask's protocol) or ``"not-scheduler"`` (a dask worker or nanny).
    """

    #: The input this error is about (the command line names its flag).
    field = "scheduler"

    def __init__(self, address, reason, detail):
        self.address, self.reason, self.detail = address, reason, detail
        super().__init__(self.words())

    def words(self, field: str | None = None, remedies: dict | None = None) -> str:
        """The message with the field named ``field`` (as :meth:`ringwing.errors.InputError.words`)."""
        return f"{field or self.field}: {self.address}: {self.detail}"


def check_scheduler_address(address) -> str:
    """Check a scheduler address without connecting; return it with its scheme.

    Parameters
    ----------
    address : str
        ``tcp://HOST:PORT`` (also ``tls://``, ``ws://``, ``wss://``, ``ucx://``),
        ``inproc://...``, or ``HOST:PORT`` (taken as ``tcp://``).

    Returns
    -------
    str
        The address with an explicit scheme.

    Raises
    ------
    ValueError
        The address is not a string of that form: its message names the
        value and says what is allowed.
    """
    expected = "expected tcp://HOST:PORT (or tls://, ws://, wss://, ucx://, inproc://) with a port 1-65535"
    if not isinstance(address, str) or not address.strip():
        raise InputError("scheduler", f"{address!r} is not a scheduler address; {expected}")
    text = address.strip()
    scheme, sep, rest = text.partition("://")
    if not sep:
        scheme, rest = "tcp", text
    elif scheme not in _SCHEMES:
        raise InputError("scheduler", f"{address!r} has the unknown scheme {scheme!r}; {expected}")
    if scheme == "inproc":
        if not rest:
            raise InputError("scheduler", f"{address!r} names no in-process scheduler; {expected}")
        return f"{scheme}://{rest}"
    host, port = _host_port(rest)
    if not host or port is None or "/" in host:
        raise InputError("scheduler", f"{address!r} is not a scheduler address; {expected}")
    if not 1 <= port <= 65535:
        raise InputError("scheduler", f"{address!r} has the port {port}; {expected}")
    return f"{scheme}://{rest}"


def _host_port(rest):
    """``("host", port)`` of ``host:port`` or ``[v6]:port``; port ``None`` if missing or not a number."""
    if rest.startswith("["):
        host, _, tail = rest[1:].partition("]")
        port = tail[1:] if tail.startswith(":") else ""
    else:
        host, _, port = rest.rpartition(":")
    return host, (int(port) if port.isdigit() else None)


def _connect_timeout(value):
    """The connect timeout in seconds: ``value``, else the environment variable, else the default."""
    where = "connect_timeout"
    if value is None:
        value = os.environ.get(_CONNECT_TIMEOUT_ENV)
        if value is None:
            return DEFAULT_CONNECT_TIMEOUT
        where = f"environment variable {_CONNECT_TIMEOUT_ENV}"
    try:
        seconds = float(value)
    except (TypeError, ValueError):
        seconds = math.nan
    if isinstance(value, bool) or not (math.isfinite(seconds) and seconds > 0):
        raise ValueError(f"{where}: {value!r} is not allowed; it must be a number of seconds > 0")
    return seconds


def _probe_scheduler(address, timeout):
    """Make sure a dask scheduler answers at ``address`` within ``timeout`` s, else raise.

    ``distributed.Client`` has no timeout for dask's handshake: a peer that
    accepts the connection and stays silent (any other server) hangs it for
    good, and garbage sent back can make it allocate exabytes.  This probe
    speaks the first messages of the protocol itself, on a plain socket with a
    deadline: connect, read the peer's handshake (a dask server sends it
    first), send ours, and ask for its identity.  Only then does a client
    connect.  For ``tls``, ``ws``, ``wss`` and ``ucx`` it only checks that
    something accepts TCP connections there; ``inproc`` is not probed.
    """
    scheme, _, rest = address.partition("://")
    if scheme == "inproc":
        return
    host, port = _host_port(rest)
    deadline = time.monotonic() + timeout

    def fail(reason, why):
        raise SchedulerUnavailable(address, reason, why)

    try:
        sock = socket.create_connection((host, port), timeout=timeout)
    except ConnectionRefusedError:
        fail("refused", "nothing listens there (connection refused); is the dask scheduler running?")
    except socket.gaierror:
        fail("unknown-host", f"the host {host!r} is unknown")
    except TimeoutError:
        fail("unreachable", f"no answer within {timeout:g} s (host down, or a firewall drops the connection)")
    except OSError as exc:
        fail("unreachable", f"cannot connect ({exc.strerror or exc})")
    if scheme != "tcp":
        sock.close()
        return

    def receive(n):
        data = bytearray()
        while len(data) < n:
            left = deadline - time.monotonic()
            if left <= 0:
                raise TimeoutError
            sock.settimeout(left)
            chunk = sock.recv(n - len(data))
            if not chunk:
                raise ConnectionResetError
            data += chunk
        return bytes(data)

    not_dask = "is not a Dask scheduler"
    with sock:
        try:
            reply = _read_message(receive)
        except TimeoutError:
            silent = f"it accepted the connection but sent no dask handshake within {timeout:g} s"
            fail("not-dask", f"{not_dask} ({silent})")
        except OSError:
            fail("not-dask", f"{not_dask} (it closed the connection without a dask handshake)")
        except ValueError:
            fail("not-dask", f"{not_dask} (it answered in another protocol)")
        if not (isinstance(reply, dict) and "pickle-protocol" in reply):
            fail("not-dask", f"{not_dask} (it answered in another protocol)")
        try:
            # our handshake without compression (the peer then sends nothing compressed), then
            # the "identity" request every dask server answers with its type
            for message in ({"compression": None, "python": tuple(sys.version_info)[:3],
                             "pickle-protocol": 5}, {"op": "identity", "reply": True}):  # fmt: skip
                sock.settimeout(max(deadline - time.monotonic(), 1e-3))
                sock.sendall(_frame_message(message))
            identity = _read_message(receive)
        except TimeoutError:
            fail("not-dask", f"{not_dask} (it sent no identity within {timeout:g} s)")
        except (OSError, ValueError):
            fail("not-dask", f"{not_dask} (it did not answer dask's identity request)")
    kind = identity.get("type") if isinstance(identity, dict) else None
    if kind != "Scheduler":
        fail("not-scheduler", f"{not_dask} but a dask {kind or 'peer'}; give the scheduler's address")


def _frame_message(message) -> bytes:
    """``message`` as dask's TCP comm writes it: total length, frame count and lengths, frames."""
    from distributed.protocol.core import dumps
    from distributed.protocol.utils import pack_frames

    body = pack_frames(dumps(message))
    return struct.pack("Q", len(body)) + body


def _read_message(receive):
    """One dask TCP message read through ``receive(n) -> bytes``; ``ValueError`` if it is not one."""
    from distributed.protocol.core import loads
    from distributed.protocol.utils import unpack_frames

    (length,) = struct.unpack("Q", receive(8))
    if not 8 <= length <= _MAX_HANDSHAKE_BYTES:
        raise ValueError(f"a message of {length} bytes")
    body = receive(length)
    try:
        return loads(unpack_frames(body))
    except Exception as exc:  # any decoding failure means: not dask's protocol
        raise ValueError(str(exc)) from exc


def _connect(distributed, address, timeout):
    """A client of the scheduler at ``address``, probed first, every step bounded by ``timeout``."""
    import dask

    _probe_scheduler(address, timeout)
    # Not the default client: a call to run_tasks must not redirect the caller's own dask code.
    # The comm timeout bounds the client's own connection attempts (dask's default is 30 s).
    with dask.config.set({"distributed.comm.timeouts.connect": timeout}):
        try:
            return distributed.Client(address, timeout=timeout, set_as_default=False)
        except OSError as exc:  # the scheduler went away between the probe and the client
            raise SchedulerUnavailable(address, "unreachable", str(exc)) from exc


def run_tasks(
    func,
    tasks,
    *,
    client=None,
    scheduler=None,
    checkpoint=None,
    study_key="",
    progress=None,
    task_sizes=None,
    retries=3,
    description="flights",
    connect_timeout=None,
) -> list:
    """Run func on every task, return the results in task order (each exactly once).

    Parameters
    ----------
    func : callable
        ``func(task) -> result``, a top-level function importable on the workers
        (pickled by reference: its module must be installed where it runs).
        With a checkpoint, ``result`` must be a dict of numpy arrays.
    tasks : sequence
        Picklable task objects (dicts of numpy arrays and plain values).
    client : distributed.Client, optional
        Run on this client's cluster; the client is left open.
    scheduler : str, optional
        Scheduler address (``"tcp://host:port"``, see
        :func:`check_scheduler_address`): checked, probed, then a client is
        connected for this call and closed at the end.  Neither ``client`` nor
        ``scheduler``: run sequentially in this process.
    checkpoint : str or path-like, optional
        Directory where each finished task is saved; calling again with the same
        directory and ``study_key`` loads finished tasks instead of running them.
    study_key : str
        Identifies the study (derived by the caller from its full definition);
        resuming a checkpoint written under another key raises ``ValueError``.
    progress : bool, None or a study's bar
        Rich progress bar on stderr.  ``None``: only if stderr is a terminal
        (and rich is installed); ``False``: never.  An object with a method
        ``batch(description, total)`` (a bar shared by the batches of one
        study) gets this call's flights instead of a bar of its own.
    task_sizes : sequence of int, optional
        Flights in each task, for the progress bar (default 1 per task).
    retries : int
        Cluster only: times dask re-runs a task whose function raised.  Tasks
        lost with a dying worker are rescheduled by dask itself, up to
        ``distributed.scheduler.allowed-failures`` times.  Local runs never retry.
    description : str
        Unit shown by the progress bar.
    connect_timeout : float, optional
        ``scheduler=`` only: seconds to connect and exchange dask's handshake
        (default: the environment variable ``RINGWING_CONNECT_TIMEOUT``, else
        :data:`DEFAULT_CONNECT_TIMEOUT`).

    Returns
    -------
    list
        ``[func(task) for task in tasks]``, whatever the order in which they finished.

    Raises
    ------
    TaskError
        A task failed permanently; finished tasks are already checkpointed.
    StudyInterrupted
        Ctrl-C (SIGINT), after saving every finished task.  In the main thread
        the first Ctrl-C stops the study at the end of the task that runs (on a
        cluster: at once), a second one at once.
    ValueError
        Bad arguments, or a checkpoint from another study (key or task count).
    SchedulerUnavailable
        No dask scheduler answers at ``scheduler`` (nothing listens, another
        kind of server, no answer within ``connect_timeout``).
    RuntimeError
        A cluster, or ``progress=True``, was requested without dask/rich installed.
    """
    tasks = list(tasks)
    n = len(tasks)
    if client is not None and scheduler is not None:
        raise ValueError("give either client= or scheduler=, not both")
    sizes = [1] * n if task_sizes is None else [int(s) for s in task_sizes]
    if len(sizes) != n:
        raise ValueError(f"task_sizes has {len(sizes)} entries for {n} tasks")
    if scheduler is not None:
        # before anything is created or connected: a typo costs nothing
        scheduler = check_scheduler_address(scheduler)
        timeout = _connect_timeout(connect_timeout)

    store = _Checkpoint(checkpoint, study_key, n) if checkpoint is not None else None
    results = [None] * n
    done = [False] * n
    if store is not None:
        for i in store.finished():
            try:
                results[i], done[i] = store.load(i), True
            except ValueError as exc:
                # a damaged chunk: its task is deterministic, so it is computed again
                warnings.warn(CheckpointWarning(f"{exc}; its task is computed again"), stacklevel=2)
    todo = [i for i in range(n) if not done[i]]

    def finish(i, result):
        # Save before counting the task as done: whatever is reported is on disk.
        if store is not None:
            result = store.save(i, result)
        results[i], done[i] = result, True
        bar.advance(sizes[i])

    interrupts = _Interrupts()
    try:
        with interrupts, _progress_bar(progress, description, total=sum(sizes)) as bar:
            bar.start(sum(sizes[i] for i in range(n) if done[i]))
            if client is None and scheduler is None:
                _run_local(func, tasks, todo, finish, interrupts)
            else:
                dist = _import_distributed()
                own = client is None
                if own:
                    client = _connect(dist, scheduler, timeout)
                try:
                    _run_distributed(dist, func, tasks, todo, finish, client, retries, interrupts)
                finally:
                    if own:
                        client.close(timeout=2 * timeout)
            # a Ctrl-C during the last task: the study is complete, but the user asked to stop
            interrupts.check()
    except BaseException as exc:
        if isinstance(exc, StudyInterrupted) or not _is_interrupt(exc):
            raise
        kept = sum(done) if store is not None else 0
        raise StudyInterrupted(kept, n, checkpoint) from exc
    return results


def _run_local(func, tasks, todo, finish, interrupts):
    """Run the ``todo`` tasks one after another in this process, checking for Ctrl-C between them."""
    n = len(tasks)
    for i in todo:
        interrupts.check()
        try:
            result = func(tasks[i])
        except Exception as exc:
            if _is_interrupt(exc):  # a Ctrl-C surfaced as a compiled call's SystemError
                raise KeyboardInterrupt from exc
            raise TaskError(i, n, exc) from exc
        finish(i, result)


def _import_distributed():
    try:
        import distributed
    except ImportError:
        raise MissingExtra(_DASK_HINT) from None
    return distributed


def _run_distributed(distributed, func, tasks, todo, finish, client, retries, interrupts):
    """Submit the ``todo`` tasks to dask and ``finish(i, result)`` each as it completes.

    Results are fetched by ``as_completed(with_results=True)`` on the client's
    event loop, so this thread never waits inside a dask call where a Ctrl-C
    could cancel the client's shared gather (that left the client unusable:
    later ``result()`` calls failed with ``UnboundLocalError``).  This thread
    only polls, and between polls checks for a Ctrl-C.
    """
    # Explicit keys name the task in the dashboard and in errors; the random run id
    # keeps them unique, because dask would hand back an old future with the same key.
    run_id = uuid.uuid4().hex[:12]
    futures = {}
    n = len(tasks)
    completed = None

    def collect(future, result):
        i, _ = futures.pop(future.key)  # dropping our reference lets the cluster free the result
        if future.status == "error":
            _, exc, _ = result  # raise_errors=False: as_completed hands over (type, exception, traceback)
            raise TaskError(i, n, exc) from exc
        if future.status != "finished":  # cancelled elsewhere, or lost with the scheduler
            cause = result if isinstance(result, BaseException) else RuntimeError(future.status)
            raise TaskError(i, n, cause) from cause
        finish(i, result)

    try:
        for i in todo:
            key = f"ringwing-{run_id}-task-{i}"
            futures[key] = (i, client.submit(func, tasks[i], key=key, retries=retries, pure=False))
            interrupts.check()
        # loop=: as_completed otherwise looks for a *default* client, which ours need not be.
        completed = distributed.as_completed(
            [f for _, f in futures.values()], loop=client.loop, with_results=True, raise_errors=False
        )
        while futures:
            interrupts.check()
            batch = completed.next_batch(block=False)
            if not batch:
                time.sleep(_POLL)
            for future, result in batch:
                collect(future, result)
    except BaseException:  # KeyboardInterrupt, a failed task, a lost scheduler...
        # Tasks whose results already arrived are saved too, not recomputed on resume.
        if completed is not None:
            try:
                for future, result in completed.next_batch(block=False):
                    if future.key in futures and future.status == "finished":
                        i, _ = futures.pop(future.key)
                        finish(i, result)
            except Exception:  # best effort: at worst a task is computed again
                pass
        raise
    finally:
        # Stop the rest of the study on the cluster (also after an error or an interrupt).
        if futures:
            client.cancel([f for _, f in futures.values()])


class _Checkpoint:
    """A directory of one ``.npz`` per finished task plus a JSON manifest.

    One small file per task makes every save cheap (a single file would have to
    be rewritten as the study grows) and atomic: it is written under a
    temporary name and renamed with :func:`os.replace`, so a killed process
    leaves either the whole task or none of it, never a torn file.  ``.npz``
    stores the arrays exactly (dtype and shape) without pickle, so loading a
    checkpoint runs no code.
    """

    def __init__(self, path, study_key, n_tasks):
        self.path = Path(path)
        self.n_tasks = n_tasks
        self.path.mkdir(parents=True, exist_ok=True)
        manifest = {
            "format": _FORMAT,
            "version": _FORMAT_VERSION,
            "study_key": str(study_key),
            "n_tasks": n_tasks,
        }
        file = self.path / _MANIFEST
        if file.exists():
            old = json.loads(file.read_text())
            if old.get("format") != _FORMAT or old.get("version") != _FORMAT_VERSION:
                raise ValueError(f"{file} is not a ringwing checkpoint (version {_FORMAT_VERSION})")
            if old["study_key"] != manifest["study_key"]:
                raise ValueError(
                    f"checkpoint {self.path} belongs to another study (study_key {old['study_key']!r},"
                    f" not {manifest['study_key']!r}): use another directory or delete it"
                )
            if old["n_tasks"] != n_tasks:
                raise ValueError(
                    f"checkpoint {self.path} has {old['n_tasks']} tasks, this study {n_tasks}:"
                    " use another directory or delete it"
                )
        elif any(self.path.iterdir()):
            raise ValueError(f"{self.path} is not empty and has no {_MANIFEST}: not a ringwing checkpoint")
        else:
            self._write(file, lambda fh: fh.write(json.dumps(manifest, indent=1).encode()))

    def _file(self, i):
        return self.path / f"task-{i:06d}.npz"

    def finished(self):
        """Indices of the saved tasks."""
        return [i for i in range(self.n_tasks) if self._file(i).exists()]

    def load(self, i):
        try:
            with np.load(self._file(i), allow_pickle=False) as data:
                return {name: data[name] for name in data.files}
        except (OSError, ValueError, EOFError, zipfile.BadZipFile) as exc:
            raise ValueError(f"{self._file(i)} is unreadable ({exc})") from exc

    def save(self, i, result):
        """Save task ``i``; return the result as it will load (a dict of ndarrays, scalars 0-d).

        Returning that form keeps a resumed study's results identical to an uninterrupted one's.
        """
        if not isinstance(result, dict) or not all(isinstance(k, str) for k in result):
            raise TypeError(f"task {i}: a checkpointed result must be a dict with str keys")
        result = {name: np.asarray(value) for name, value in result.items()}

        def write(fh):
            # An .npz is a zip of .npy files; writing it by hand allows any key
            # (np.savez reserves 'file') and refuses object arrays (no pickle).
            with zipfile.ZipFile(fh, "w", zipfile.ZIP_STORED, allowZip64=True) as zf:
                for name, value in result.items():
                    with zf.open(name + ".npy", "w", force_zip64=True) as member:
                        np.lib.format.write_array(member, value, allow_pickle=False)

        self._write(self._file(i), write)
        return result

    def _write(self, target, write):
        """Write ``target`` atomically: a temporary file in the same directory, then ``os.replace``."""
        fd, tmp = tempfile.mkstemp(dir=self.path, prefix=f".{target.name}.", suffix=".tmp")
        try:
            with os.fdopen(fd, "wb") as fh:
                write(fh)
                fh.flush()
                os.fsync(fh.fileno())  # the data is on disk before the rename makes it visible
            os.replace(tmp, target)
        except BaseException:
            os.unlink(tmp)
            raise


class _NoBar:
    """Stands in for the progress bar when none is shown."""

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        return False

    def start(self, completed):
        pass

    def advance(self, flights):
        pass


class _RichBar(_NoBar):
    """Flights done / total, with the rate and ETA of this run (checkpointed flights excluded)."""

    def __init__(self, description, total):
        from rich.console import Console
        from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn

        self.total, self.unit = total, description
        # Own rate and ETA: rich's estimate only looks at the last 30 s, which often holds a
        # single update when one task takes minutes, and then shows no ETA at all.
        self.progress = Progress(
            BarColumn(),
            MofNCompleteColumn(),
            TextColumn("{task.description}", markup=False),
            TextColumn("{task.fields[rate]}", markup=False),
            TextColumn("ETA {task.fields[eta]}"),
            console=Console(stderr=True),
        )

    def __enter__(self):
        self.progress.start()
        return self

    def __exit__(self, *exc):
        self.progress.stop()
        return False

    def start(self, completed):
        self.t0, self.first, self.done = time.monotonic(), completed, completed
        self.task = self.progress.add_task(self.unit, total=self.total, completed=completed, rate="", eta="-")

    def advance(self, flights):
        self.done += flights
        elapsed = time.monotonic() - self.t0
        rate = (self.done - self.first) / elapsed if elapsed > 0 else 0.0
        eta = _format_seconds((self.total - self.done) / rate) if rate > 0 else "-"
        self.progress.update(self.task, completed=self.done, rate=f"{rate:,.0f} {self.unit}/s", eta=eta)


def _format_seconds(seconds):
    minutes, s = divmod(round(seconds), 60)
    h, m = divmod(minutes, 60)
    return f"{h}:{m:02d}:{s:02d}"


def _progress_bar(progress, description, total):
    if callable(getattr(progress, "batch", None)):
        # a study's own bar (one bar however many batches the study flies): it counts our flights
        return progress.batch(description, total)
    if progress is False:
        return _NoBar()
    try:
        import rich  # noqa: F401
    except ImportError:
        if progress:
            raise MissingExtra(_RICH_HINT) from None
        return _NoBar()  # progress=None: the bar is a nicety, not worth failing over
    if progress is None and not (hasattr(sys.stderr, "isatty") and sys.stderr.isatty()):
        return _NoBar()
    return _RichBar(description, total)
