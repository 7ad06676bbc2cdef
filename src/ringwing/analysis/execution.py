"""Run the tasks of a large study locally or on a dask cluster, with checkpoints.

A study (Monte Carlo, sweep, Sobol) is split by the caller into *tasks*, each a
picklable chunk of thousands of flights, and flown by a top-level, importable
function ``func(task) -> dict of numpy arrays``.  :func:`run_tasks` runs them:

* locally, one after another in this process (each task already uses every core
  through numba's ``prange``, so running tasks side by side would only compete);
* on a dask cluster (``scheduler="tcp://host:port"`` or ``client=``), one dask
  task per study task, surviving lost workers;

and, given ``checkpoint=``, saves each finished task so that an interrupted study
resumes where it stopped.  See ``docs/execution.md``.

Neither dask nor rich is imported until they are needed: ``import
ringwing.analysis.execution`` stays light, and both remain optional.
"""

from __future__ import annotations

import json
import os
import sys
import tempfile
import time
import uuid
import zipfile
from pathlib import Path

import numpy as np

__all__ = ["TaskError", "run_tasks"]

_DASK_HINT = 'install dask to run on a cluster: pip install "ringwing[dask]"'
_RICH_HINT = 'install rich to show progress: pip install "rich>=13" (a dependency of ringwing)'

#: Checkpoint layout: ``<dir>/manifest.json`` and ``<dir>/task-000042.npz``.
_MANIFEST = "manifest.json"
_FORMAT = "ringwing-checkpoint"
_FORMAT_VERSION = 1


class TaskError(RuntimeError):
    """A task failed permanently (after its retries); ``index`` is its position in ``tasks``."""

    def __init__(self, index, n_tasks, cause):
        self.index = index
        super().__init__(f"task {index} of {n_tasks} failed: {type(cause).__name__}: {cause}")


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
        Scheduler address (``"tcp://host:port"``): a client is connected for
        this call and closed at the end.  Neither ``client`` nor ``scheduler``:
        run sequentially in this process.
    checkpoint : str or path-like, optional
        Directory where each finished task is saved; calling again with the same
        directory and ``study_key`` loads finished tasks instead of running them.
    study_key : str
        Identifies the study (derived by the caller from its full definition);
        resuming a checkpoint written under another key raises ``ValueError``.
    progress : bool or None
        Rich progress bar on stderr.  ``None``: only if stderr is a terminal
        (and rich is installed); ``False``: never.
    task_sizes : sequence of int, optional
        Flights in each task, for the progress bar (default 1 per task).
    retries : int
        Cluster only: times dask re-runs a task whose function raised.  Tasks
        lost with a dying worker are rescheduled by dask itself, up to
        ``distributed.scheduler.allowed-failures`` times.  Local runs never retry.
    description : str
        Unit shown by the progress bar.

    Returns
    -------
    list
        ``[func(task) for task in tasks]``, whatever the order in which they finished.

    Raises
    ------
    TaskError
        A task failed permanently; finished tasks are already checkpointed.
    ValueError
        Bad arguments, or a checkpoint from another study (key or task count).
    RuntimeError
        A cluster, or ``progress=True``, was requested without dask/rich installed.
    KeyboardInterrupt
        Re-raised after saving every finished task.
    """
    tasks = list(tasks)
    n = len(tasks)
    if client is not None and scheduler is not None:
        raise ValueError("give either client= or scheduler=, not both")
    sizes = [1] * n if task_sizes is None else [int(s) for s in task_sizes]
    if len(sizes) != n:
        raise ValueError(f"task_sizes has {len(sizes)} entries for {n} tasks")

    store = _Checkpoint(checkpoint, study_key, n) if checkpoint is not None else None
    results = [None] * n
    done = [False] * n
    if store is not None:
        for i in store.finished():
            results[i], done[i] = store.load(i), True
    todo = [i for i in range(n) if not done[i]]

    with _progress_bar(progress, description, total=sum(sizes)) as bar:
        bar.start(sum(sizes[i] for i in range(n) if done[i]))

        def finish(i, result):
            # Save before counting the task as done: whatever is reported is on disk.
            if store is not None:
                result = store.save(i, result)
            results[i], done[i] = result, True
            bar.advance(sizes[i])

        if client is None and scheduler is None:
            for i in todo:
                try:
                    result = func(tasks[i])
                except Exception as exc:  # KeyboardInterrupt passes through untouched
                    raise TaskError(i, n, exc) from exc
                finish(i, result)
        else:
            _run_distributed(func, tasks, todo, finish, client, scheduler, retries)
    return results


def _run_distributed(func, tasks, todo, finish, client, scheduler, retries):
    """Submit the ``todo`` tasks to dask and ``finish(i, result)`` each as it completes."""
    try:
        import distributed
    except ImportError:
        raise RuntimeError(_DASK_HINT) from None

    own_client = client is None
    if own_client:
        # Not the default client: a call to run_tasks must not redirect the caller's own dask code.
        client = distributed.Client(scheduler, set_as_default=False)
    # Explicit keys name the task in the dashboard and in errors; the random run id
    # keeps them unique, because dask would hand back an old future with the same key.
    run_id = uuid.uuid4().hex[:12]
    futures = {}
    try:
        for i in todo:
            key = f"ringwing-{run_id}-task-{i}"
            futures[key] = (i, client.submit(func, tasks[i], key=key, retries=retries, pure=False))
        n = len(tasks)
        # loop=: as_completed otherwise looks for a *default* client, which ours need not be.
        for future in distributed.as_completed([f for _, f in futures.values()], loop=client.loop):
            i, _ = futures[future.key]
            try:
                result = future.result()
            except Exception as exc:  # includes KilledWorker: its workers died > allowed-failures times
                raise TaskError(i, n, exc) from exc
            finish(i, result)
            # Drop our reference so the cluster can free the result's memory.
            del futures[future.key]
    except BaseException:  # KeyboardInterrupt, a failed task, a lost scheduler...
        # Tasks that finished meanwhile are saved too, not recomputed on resume.
        for key, (i, future) in list(futures.items()):
            if future.status == "finished":
                try:
                    finish(i, future.result(timeout=10))
                except Exception:  # best effort: at worst the task is computed again
                    break
                del futures[key]
        raise
    finally:
        # Stop the rest of the study on the cluster (also after an error or an interrupt).
        if futures:
            client.cancel([f for _, f in futures.values()])
        if own_client:
            client.close()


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
        except (OSError, ValueError, zipfile.BadZipFile) as exc:
            raise ValueError(
                f"{self._file(i)} is unreadable ({exc}): delete it to recompute the task"
            ) from exc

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
    if progress is False:
        return _NoBar()
    try:
        import rich  # noqa: F401
    except ImportError:
        if progress:
            raise RuntimeError(_RICH_HINT) from None
        return _NoBar()  # progress=None: the bar is a nicety, not worth failing over
    if progress is None and not (hasattr(sys.stderr, "isatty") and sys.stderr.isatty()):
        return _NoBar()
    return _RichBar(description, total)
