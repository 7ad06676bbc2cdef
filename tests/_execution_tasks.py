"""Task function for tests/test_execution.py, in a module of its own so that dask workers import it.

LocalCluster workers are spawned processes that inherit the parent's ``sys.path``
(pytest puts the repository root on it), so ``tests._execution_tasks`` is
importable there, exactly as a study's own module must be on a real cluster.
"""

import os
import time
import uuid
from pathlib import Path

import numpy as np


class StudyFailure(RuntimeError):
    """The deliberate failure of a task."""


def fly(task):
    """A cheap stand-in for flying a chunk of flights, with side effects that the tests observe.

    ``task`` keys: ``index`` and ``x`` (an array); optional ``markers`` (a
    directory: every call leaves a file ``<index>.<pid>.<random>`` there, to count
    calls across processes), ``sleep`` (s), and ``fail_index``/``fail_flag``/
    ``fail_with`` ("interrupt" or "error"): the task ``fail_index`` raises while
    the file ``fail_flag`` exists (delete it to "fix" the study and resume).
    """
    if task.get("markers"):
        Path(task["markers"], f"{task['index']}.{os.getpid()}.{uuid.uuid4().hex}").touch()
    time.sleep(task.get("sleep", 0.0))
    if task["index"] == task.get("fail_index") and os.path.exists(task["fail_flag"]):
        if task["fail_with"] == "interrupt":
            raise KeyboardInterrupt
        raise StudyFailure(f"task {task['index']} failed on purpose")
    x = task["x"]
    return {"sum_sq": np.array(x @ x), "cumsum": np.cumsum(x), "index": np.array(task["index"])}
