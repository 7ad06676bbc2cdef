"""The execution engine: local and dask runs agree, lost workers are survived, checkpoints resume."""

import json
import os
import re
import signal
import subprocess
import sys
import threading
import time
from collections import Counter

import numpy as np
import pytest

from ringwing.analysis.execution import TaskError, run_tasks
from tests._execution_tasks import StudyFailure, fly

N_TASKS = 8


def make_tasks(n=N_TASKS, **extra):
    rng = np.random.default_rng(7)
    return [{"index": i, "x": rng.normal(size=50 + i), **extra} for i in range(n)]


def calls(markers):
    """How many times each task index was flown (marker files survive any process)."""
    return Counter(int(name.split(".")[0]) for name in os.listdir(markers))


def assert_same(results, expected):
    assert len(results) == len(expected)
    for got, want in zip(results, expected, strict=True):
        assert got.keys() == want.keys()
        for name in want:
            np.testing.assert_array_equal(got[name], want[name])
            assert got[name].dtype == want[name].dtype


@pytest.fixture(scope="module")
def expected():
    return [fly(task) for task in make_tasks()]


def test_local_run_in_task_order(tmp_path, expected):
    results = run_tasks(fly, make_tasks(markers=str(tmp_path)), progress=False)
    assert_same(results, expected)
    assert [int(r["index"]) for r in results] == list(range(N_TASKS))
    assert calls(tmp_path) == Counter(range(N_TASKS))


def test_cluster_matches_local_through_client_and_scheduler_address(tmp_path, client, expected):
    markers = tmp_path / "client"
    markers.mkdir()
    # Unequal sleeps make the tasks finish out of order.
    tasks = [dict(t, sleep=0.05 * (t["index"] % 3)) for t in make_tasks(markers=str(markers))]
    results = run_tasks(fly, tasks, client=client, progress=False)
    assert_same(results, expected)
    assert calls(markers) == Counter(range(N_TASKS))  # each task exactly once
    assert client.status == "running"  # a given client is left open

    results = run_tasks(fly, make_tasks(), scheduler=client.scheduler.address, progress=False)
    assert_same(results, expected)


def test_killed_worker_is_survived(tmp_path, client, expected):
    pids = set(client.run(os.getpid).values())
    killed, stop = [], threading.Event()

    def kill_first_busy_worker():
        # Wait until a worker is inside a task, then kill that process (the nanny restarts it).
        deadline = time.monotonic() + 20
        while not (killed or stop.is_set()) and time.monotonic() < deadline:
            for name in os.listdir(tmp_path):
                pid = int(name.split(".")[1])
                if pid in pids:
                    os.kill(pid, signal.SIGKILL)
                    killed.append(pid)
                    break
            time.sleep(0.01)

    killer = threading.Thread(target=kill_first_busy_worker, daemon=True)
    killer.start()
    try:
        results = run_tasks(fly, make_tasks(markers=str(tmp_path), sleep=0.3), client=client, progress=False)
    finally:
        stop.set()
        killer.join()
    assert killed
    assert_same(results, expected)
    ran = calls(tmp_path)
    assert set(ran) == set(range(N_TASKS))
    assert max(ran.values()) >= 2  # the killed worker's task was run again elsewhere


def test_local_interrupt_then_resume_skips_finished_tasks(tmp_path, expected):
    markers, store, flag = tmp_path / "markers", tmp_path / "ckpt", tmp_path / "fail"
    markers.mkdir()
    flag.touch()
    tasks = make_tasks(markers=str(markers), fail_index=3, fail_flag=str(flag), fail_with="interrupt")
    with pytest.raises(KeyboardInterrupt):
        run_tasks(fly, tasks, checkpoint=store, study_key="study-a", progress=False)
    assert sorted(p.name for p in store.glob("task-*.npz")) == [f"task-{i:06d}.npz" for i in range(3)]
    manifest = json.loads((store / "manifest.json").read_text())
    assert manifest["study_key"] == "study-a" and manifest["n_tasks"] == N_TASKS

    flag.unlink()
    results = run_tasks(fly, tasks, checkpoint=store, study_key="study-a", progress=False)
    assert_same(results, expected)
    # Tasks 0-2 were loaded, not flown again; task 3 was interrupted once, then flown.
    assert calls(markers) == Counter({3: 2} | {i: 1 for i in range(N_TASKS) if i != 3})
    assert not list(store.glob("*.tmp"))  # no temporary file left behind


def test_cluster_failure_names_the_task_and_resume_completes(tmp_path, client, expected):
    markers, store, flag = tmp_path / "markers", tmp_path / "ckpt", tmp_path / "fail"
    markers.mkdir()
    flag.touch()
    tasks = make_tasks(markers=str(markers), fail_index=5, fail_flag=str(flag), fail_with="error")
    with pytest.raises(TaskError, match=r"task 5 of 8 failed: StudyFailure") as info:
        run_tasks(fly, tasks, client=client, checkpoint=store, study_key="b", retries=1, progress=False)
    assert info.value.index == 5 and isinstance(info.value.__cause__, StudyFailure)
    assert calls(markers)[5] == 2  # retries=1: dask ran it twice
    saved = {int(p.stem.split("-")[1]) for p in store.glob("task-*.npz")}
    before = calls(markers)

    flag.unlink()
    results = run_tasks(fly, tasks, client=client, checkpoint=store, study_key="b", progress=False)
    assert_same(results, expected)
    after = calls(markers)
    assert all(after[i] == before[i] for i in saved)  # checkpointed tasks were not recomputed
    assert set(after) == set(range(N_TASKS))


def test_cluster_keyboard_interrupt_saves_finished_tasks(tmp_path, client, expected):
    markers, store = tmp_path / "markers", tmp_path / "ckpt"
    markers.mkdir()
    tasks = make_tasks(markers=str(markers), sleep=0.4)

    running = threading.Event()

    def interrupt_after_a_few_tasks():
        # Ctrl-C while the study runs: 8 tasks of 0.4 s on 2 workers take 1.6 s, we strike once the
        # first result is saved (~0.4 s; a task merely finished on a worker may not have reached us
        # yet).  Never after run_tasks returned: that KeyboardInterrupt would stop the test session.
        deadline = time.monotonic() + 20
        while running.is_set() and time.monotonic() < deadline:
            if any(store.glob("task-*.npz")):
                os.kill(os.getpid(), signal.SIGINT)
                return
            time.sleep(0.01)

    interrupter = threading.Thread(target=interrupt_after_a_few_tasks, daemon=True)
    running.set()
    interrupter.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            run_tasks(fly, tasks, client=client, checkpoint=store, study_key="c", progress=False)
    finally:
        running.clear()
        interrupter.join()
    saved = {int(p.stem.split("-")[1]) for p in store.glob("task-*.npz")}
    assert 1 <= len(saved) < N_TASKS
    before = calls(markers)

    results = run_tasks(fly, tasks, client=client, checkpoint=store, study_key="c", progress=False)
    assert_same(results, expected)
    after = calls(markers)
    assert all(after[i] == before[i] for i in saved)


def test_checkpoint_of_another_study_is_rejected(tmp_path, expected):
    run_tasks(fly, make_tasks(), checkpoint=tmp_path / "ckpt", study_key="k1", progress=False)
    with pytest.raises(ValueError, match="another study"):
        run_tasks(fly, make_tasks(), checkpoint=tmp_path / "ckpt", study_key="k2", progress=False)
    with pytest.raises(ValueError, match="has 8 tasks, this study 5"):
        run_tasks(fly, make_tasks(5), checkpoint=tmp_path / "ckpt", study_key="k1", progress=False)
    (tmp_path / "other").mkdir()
    (tmp_path / "other" / "notes.txt").write_text("mine")
    with pytest.raises(ValueError, match="not a ringwing checkpoint"):
        run_tasks(fly, make_tasks(), checkpoint=tmp_path / "other", study_key="k1", progress=False)


def test_checkpoint_keeps_arrays_exactly(tmp_path):
    result = {"file": np.arange(3, dtype=np.int16), "m": np.eye(2, dtype=np.float32), "s": np.float64(2.5)}
    run_tasks(lambda t: result, [0], checkpoint=tmp_path, progress=False)
    (loaded,) = run_tasks(lambda t: pytest.fail("must be loaded"), [0], checkpoint=tmp_path, progress=False)
    assert_same([loaded], [{k: np.asarray(v) for k, v in result.items()}])
    assert isinstance(loaded["s"], np.ndarray) and loaded["s"].shape == ()
    # issue 17: a damaged chunk is computed again, with a warning naming it (it was an error)
    (tmp_path / "task-000000.npz").write_bytes(b"torn")
    with pytest.warns(UserWarning, match=r"task-000000\.npz is unreadable .*computed again"):
        (again,) = run_tasks(lambda t: result, [0], checkpoint=tmp_path, progress=False)
    assert_same([again], [{k: np.asarray(v) for k, v in result.items()}])
    (reloaded,) = run_tasks(lambda t: pytest.fail("must be loaded"), [0], checkpoint=tmp_path, progress=False)
    assert_same([reloaded], [again])  # saved whole this time
    with pytest.raises(ValueError, match="allow_pickle"):
        run_tasks(lambda t: {"o": np.array([None])}, [0], checkpoint=tmp_path / "obj", progress=False)


def test_progress_bar_only_when_asked(capsys):
    tasks = make_tasks(3)
    run_tasks(fly, tasks, progress=False)
    run_tasks(fly, tasks, progress=None)  # stderr is captured, not a terminal: no bar
    assert capsys.readouterr() == ("", "")
    run_tasks(fly, tasks, progress=True, task_sizes=[1000, 2000, 3000], description="flights")
    out, err = capsys.readouterr()
    assert out == ""
    assert "6000/6000" in err and "flights" in err and "/s" in err and "ETA" in err


def test_bad_arguments():
    with pytest.raises(ValueError, match="not both"):
        run_tasks(fly, [], client=object(), scheduler="tcp://127.0.0.1:1")
    with pytest.raises(ValueError, match="task_sizes has 1 entries for 2 tasks"):
        run_tasks(fly, make_tasks(2), task_sizes=[5])


def test_missing_dask_or_rich_says_what_to_install(monkeypatch):
    monkeypatch.setitem(sys.modules, "distributed", None)  # makes `import distributed` fail
    with pytest.raises(RuntimeError, match=r'pip install "ringwing\[dask\]"'):
        run_tasks(fly, make_tasks(2), scheduler="tcp://127.0.0.1:8786", progress=False)
    monkeypatch.setitem(sys.modules, "rich", None)
    with pytest.raises(RuntimeError, match=r'pip install "rich>=13"'):
        run_tasks(fly, make_tasks(2), progress=True)
    assert run_tasks(fly, make_tasks(1), progress=None)  # no rich, no terminal: runs quietly


def test_import_is_light():
    heavy = "('dask', 'distributed', 'rich')"
    code = f"import sys, ringwing.analysis.execution; print([m for m in {heavy} if m in sys.modules])"
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert result.stdout.strip() == "[]"


# Large inputs: caps and estimates before a study starts (issue 7, "sensitivity --n-base ...")


@pytest.mark.parametrize("n_base", [2**30, 2**22])
def test_sobol_n_base_is_capped_before_sampling(n_base, monkeypatch, launch1):
    """Issue 7: ``--n-base 1073741824`` gave a MemoryError traceback (192 GiB), ``4194304`` ran on.

    Refused at once, naming the flights it would fly and the largest n_base allowed.
    """
    pytest.importorskip("SALib")
    from SALib.sample import sobol as sobol_sample

    from ringwing.analysis import sensitivity

    monkeypatch.setattr(sobol_sample, "sample", lambda *a, **k: pytest.fail("sampled"))
    t0 = time.monotonic()
    with pytest.raises(ValueError, match=rf"n_base: {n_base} is not allowed; with \d+ uncertain") as info:
        sensitivity.sobol_indices("xzylo-painted", launch1, n_base=n_base)
    said = re.search(
        r"with (\d+) uncertain parameters the study flies n_base x (\d+) = (\d+) flights,"
        r" at most 5000000: n_base at most (\d+)$",
        str(info.value),
    )
    k, factor, flights, largest = map(int, said.groups())
    assert factor == k + 2 and flights == n_base * factor
    assert largest * factor <= 5_000_000 < 2 * largest * factor and largest & (largest - 1) == 0
    assert time.monotonic() - t0 < 5


def test_estimate_of_memory_and_time():
    """Issue 7: memory and time of a batch from its size, before it starts."""
    from ringwing.analysis import batch

    plain = batch.estimate(10_000, 0, 0, 1)
    assert (
        plain["bytes"]
        == 10_000 * batch.BYTES_PER_FLIGHT + batch.BYTES_PER_MEMBER + batch.BYTES_PER_MEMBER_BUILT
    )
    assert plain["seconds"] == pytest.approx(10_000 / batch.FLIGHTS_PER_SECOND)
    # trajectories: every sample of every quantity of every flight, twice (chunks, whole grid)
    grid = batch.estimate(5_000, 12_001, 30, 1)
    assert grid["bytes"] > 5_000 * 12_001 * 30 * 8 * 2 > 28e9
    assert grid["seconds"] > plain["seconds"]
    # a family's members: built one chunk at a time
    members = batch.estimate(10_000, 0, 0, 10_000, chunk_size=2_000)
    assert (
        members["bytes"]
        == plain["bytes"] + 9_999 * batch.BYTES_PER_MEMBER + 1_999 * batch.BYTES_PER_MEMBER_BUILT
    )
    assert members["seconds"] == pytest.approx(plain["seconds"] + 10_000 / batch.MEMBERS_PER_SECOND)
    assert batch.estimate(2**40, 10**6, 30, 1)["bytes"] > 2**40 * 10**6  # Python ints: no overflow
    with pytest.raises(ValueError, match=r"n_grid_points: -1 is not allowed; it must be a whole number >= 0"):
        batch.estimate(10, -1, 0, 1)
    with pytest.raises(ValueError, match=r"n_flights: 1.5 is not allowed"):
        batch.estimate(1.5, 0, 0, 1)


def test_available_memory_with_and_without_psutil(monkeypatch):
    """Issue 7: the available memory is known here, psutil or not (psutil is not a dependency)."""
    from ringwing.analysis import batch

    with_psutil = batch.available_memory()
    monkeypatch.setitem(sys.modules, "psutil", None)
    without = batch.available_memory()
    assert with_psutil > 2**27 and without > 2**27
    assert abs(with_psutil - without) < 0.5 * max(with_psutil, without)  # the same figure, give or take


def test_a_batch_that_would_not_fit_is_refused_before_any_flight(monkeypatch, launch1):
    """Issue 7: refuse a study that would not fit in memory, and say what would.

    5000 flights with full trajectories (12001 samples of 30 quantities) need about
    29 GB: on this machine such a batch was killed by the kernel's OOM killer.
    """
    from ringwing.analysis import batch, execution

    codes = batch.ALL_CODES.size
    need = batch.estimate(5000, 12_001, codes, 1)
    monkeypatch.setattr(batch, "available_memory", lambda: 2**28)  # 256 MiB free
    fit = (2**28 - need["bytes_fixed"]) // need["bytes_per_flight"]
    with monkeypatch.context() as m:
        m.setattr(execution, "run_tasks", lambda *a, **k: pytest.fail("flew"))
        with pytest.raises(ValueError, match=(
            rf"memory: 5000 flights with 12001 samples of {codes} quantities need about "
            rf"{need['bytes'] / 2**30:.1f} GiB and \d+ min, but 256 MiB are available; "
            rf"at most {fit} such flights fit"
        )):  # fmt: skip
            batch.simulate_many("xzylo-painted", launch1, values={"angle": np.linspace(5, 15, 5000)},
                                trajectories=True, t_max=120.0, output_dt=0.01, progress=False)  # fmt: skip
    # what fits flies
    result = batch.simulate_many("xzylo-painted", launch1, values={"angle": np.linspace(5, 15, fit)},
                                 trajectories=True, t_max=120.0, output_dt=0.01, progress=False)  # fmt: skip
    assert result.n == fit and result.grid.shape == (fit, 12_001, codes)
