"""``simulate_many``: the batch engine under every study.

N launches of one ring model and one aerodynamic model, any mix of launch,
ring, air and aerodynamic-scale parameters (:mod:`.parameters`), flown by the
compiled parallel loop :func:`ringwing.core.batch.fly_batch` in chunks
(:func:`.execution.run_tasks`: locally, or on a dask cluster, with
checkpoints and a progress bar).  There is no Python loop over flights.

When the aerodynamic model offers a family of member tables, the values of
the family's parameters pick each flight's member
(:func:`.parameters.member_routing`).  Each chunk carries only the parameter
values of its own members and has the family build them where it runs
(:func:`task_kernels`), so a Monte Carlo over 10,000 members never holds them
all in one process.

For fitting (:mod:`ringwing.experiment.fit`) a batch samples each flight on
its own time grid, or on a common grid shifted by each flight's release time
(``time_offset``), marks the samples that lie inside each flight
(:attr:`BatchResult.aloft`), and with ``invalid="nan"`` gives NaN for a
flight whose values leave the domain instead of refusing the whole batch (an
optimizer's trial point must not end the fit).
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
import math

import numpy as np

from .. import _validation as check
from .._inputs import DEFAULT_MAX_STEPS, DEFAULT_T_MAX, integration_settings, study_values
from .._version import __version__
from ..core import layout as lay
from ..core import summary as cs
from ..core.members import StackedKernel, check_members, check_stacked, single
from ..errors import InputError
from ..flight import resolve_aero, resolve_ring
from ..launch import Environment, Launch
from ..validity import check_batch
from .parameters import BODY_COLUMNS, BODY_RULES, PARAMETERS, batch_inputs, member_routing, value_arrays

#: Flights per task (a chunk flown in one compiled call; one dask task each).
DEFAULT_CHUNK = 2000
#: Most flights one call flies (their summaries alone take 192 bytes each).
MAX_FLIGHTS = 5_000_000
#: Most samples of a common time grid.
MAX_GRID_POINTS = 1_000_000
#: Status of a flight that ``invalid="nan"`` refused (not flown): below every termination code
#: of :mod:`ringwing.core.layout`.
REFUSED = -1
#: Values ``invalid`` takes: refuse the batch, or give NaN for the refused flights.
INVALID_CHOICES = ("raise", "nan")
#: Summary columns that describe the touchdown: missing (NaN) for a flight that did not land.
TOUCHDOWN_COLUMNS = (
    "time_aloft_s",
    "landing_x_m",
    "landing_y_m",
    "landing_speed_m_s",
    "landing_spin_hz",
    "landing_aoa_deg",
)


def part_of(batch_kwargs: dict, name: str) -> dict:
    """``batch_kwargs`` for one of several ``simulate_many`` calls of a study.

    Each call gets its own checkpoint sub-folder ``<checkpoint>/<name>``, so
    that a study made of several batches resumes every one of them.
    """
    from pathlib import Path

    if batch_kwargs.get("checkpoint") is None:
        return dict(batch_kwargs)
    return {**batch_kwargs, "checkpoint": Path(batch_kwargs["checkpoint"]) / name}


#: Summary columns of a batch table: name -> index in the compiled summary.
SUMMARY_COLUMNS = {
    "distance_m": cs.S_DISTANCE,
    "time_aloft_s": cs.S_END_T,
    "drift_m": cs.S_DRIFT,  # signed: positive to the left of the launch line
    "max_drift_left_m": cs.S_MAX_DRIFT_LEFT,
    "max_drift_right_m": cs.S_MAX_DRIFT_RIGHT,
    "max_abs_drift_m": cs.S_MAX_ABS_DRIFT,
    "max_height_m": cs.S_MAX_HEIGHT,
    "landing_x_m": cs.S_END_X,
    "landing_y_m": cs.S_END_Y,
    "end_z_m": cs.S_END_Z,
    "landing_speed_m_s": cs.S_END_SPEED,
    "torque_flips": cs.S_FLIPS,
    "first_flip_t_s": cs.S_FLIP_T,
    "first_flip_x_m": cs.S_FLIP_X,
    "first_drop_end_s": cs.S_FIRST_PHASE_END,
    "second_drop_start_s": cs.S_SECOND_DROP,
    "steps": cs.S_STEPS,
}
#: Summary columns converted at the edge (rad -> deg, rad/s -> Hz).
CONVERTED_COLUMNS = {
    "landing_spin_hz": (cs.S_END_SPIN, 1 / (2 * math.pi)),
    "landing_aoa_deg": (cs.S_END_AOA, 180 / math.pi),
    "first_flip_aoa_deg": (cs.S_FLIP_AOA, 180 / math.pi),
    "equilibrium_aoa_deg": (cs.S_EQUILIBRIUM_AOA, 180 / math.pi),
}

#: Codes of every state component and diagnostic, for full trajectories.
ALL_CODES = np.arange(lay.N_STATE + lay.N_DIAG, dtype=np.int64)
#: Flight-table columns that one sampled code gives directly: name -> (code, factor).
GRID_COLUMNS = {
    "x_m": (lay.X, 1.0),
    "y_m": (lay.Y, 1.0),
    "z_m": (lay.Z, 1.0),
    "vx_m_s": (lay.VX, 1.0),
    "vy_m_s": (lay.VY, 1.0),
    "vz_m_s": (lay.VZ, 1.0),
    "speed_m_s": (lay.N_STATE + lay.D_SPEED, 1.0),
    "aoa_deg": (lay.N_STATE + lay.D_AOA, 180 / math.pi),
    "spin_hz": (lay.N_STATE + lay.D_OMEGA, 1 / (2 * math.pi)),
    "cop_m": (lay.N_STATE + lay.D_COP, 1.0),
    "arm_m": (lay.N_STATE + lay.D_ARM, 1.0),
    "lift_n": (lay.N_STATE + lay.D_LIFT, 1.0),
    "drag_n": (lay.N_STATE + lay.D_DRAG, 1.0),
    "tip_z_m": (lay.N_STATE + lay.D_TIP_Z, 1.0),
    "axis_x": (lay.N_STATE + lay.D_AXIS_X, 1.0),
    "axis_y": (lay.N_STATE + lay.D_AXIS_Y, 1.0),
    "axis_z": (lay.N_STATE + lay.D_AXIS_Z, 1.0),
}
#: Name of the aloft mask among the ``trajectories`` of :func:`simulate_many` (code
#: :data:`ringwing.core.batch.GRID_ALOFT`): 1.0 inside the flight, 0.0 where a value is frozen.
ALOFT = "aloft"


def task_kernels(task: dict) -> StackedKernel:
    """The member kernels of one task: the study's own, or its family's members for this chunk.

    A task of a study over a family holds ``family`` and ``member_values``
    (each family parameter -> one value per member of the chunk) instead of
    the kernels, so the members are built where the task runs.
    """
    if "family" not in task:
        return task["kernel"]
    values = task["member_values"]
    count = len(next(iter(values.values())))
    return check_stacked(task["family"].stacked_kernels(values), n_members=count)


def _members_digest(stacked: StackedKernel, members: np.ndarray) -> str:
    """Identifies what each flight of a task flew: its member kernels and the member of each flight."""
    return _digest(*stacked, members)


def fly_task(task: dict) -> dict:
    """Fly one chunk (top-level so that dask workers can import it)."""
    import numba

    from ..core.batch import fly_batch

    stacked = task_kernels(task)
    n = task["y0s"].shape[0]
    members = check_members(task["members"], stacked.n_members, n)
    # a common grid is one row; a task of an older checkpointed study may hold it as 1-D
    t_grid = np.ascontiguousarray(np.atleast_2d(np.asarray(task["t_grid"], dtype=float)))
    # no more threads than flights: a fit flies one to a dozen flights per call, and waking an
    # idle thread on a machine whose other cores are busy cost up to 6 ms of a 0.1 ms batch
    threads = numba.get_num_threads()
    numba.set_num_threads(max(1, min(threads, n)))
    try:
        summaries, grid = fly_batch(
            int(task["method"]),
            task["y0s"],
            task["params"],
            task["headings"],
            stacked,
            members,
            float(task["dt"]),
            float(task["rtol"]),
            float(task["max_step"]),
            float(task["t_max"]),
            int(task["max_steps"]),
            t_grid,
            task["codes"],
        )
    finally:
        numba.set_num_threads(threads)
    # the digest travels with the result: the parent, which never builds every member, learns
    # from it what was flown (it is saved with a checkpointed chunk too)
    return {
        "summaries": summaries,
        "grid": grid,
        "members_digest": np.array(_members_digest(stacked, members)),
    }


def _digest(*arrays, text: str = "") -> str:
    sha = hashlib.sha256(text.encode())
    for a in arrays:
        a = np.ascontiguousarray(a)
        sha.update(str(a.dtype).encode() + str(a.shape).encode())
        sha.update(a.data)  # the buffer itself: no copy of 13 KB per member kernel
    return sha.hexdigest()


@dataclasses.dataclass
class BatchResult:
    """Flights of :func:`simulate_many`.

    Attributes
    ----------
    values : dict
        The varied parameters (name -> array of length n, units of
        :data:`.parameters.PARAMETERS`).
    summaries : ndarray, shape (n, N_SUMMARY)
        The compiled summaries (:mod:`ringwing.core.summary`).
    t_grid : ndarray, shape (m,) or (n, m)
        Sampling times as given (s): one grid common to all flights, or one
        row per flight; empty if no trajectories were asked for.  Flight
        ``i`` was sampled at ``t_grid - time_offset[i]`` s after its release
        (:attr:`times`).
    grid : ndarray, shape (n, m, k)
        Sampled quantities: ``grid_codes`` (state components, then
        diagnostics); before its release a flight keeps its release values,
        after its end (touchdown) its last values (:attr:`aloft` tells them
        apart); NaN for a refused flight.
    study : dict
        The definition of the batch (for saving and re-running).
    time_offset : ndarray, shape (n,), optional
        Each flight's release time on the clock of ``t_grid`` (s); zeros by default.
    refused : dict
        Flight index -> why it was not flown (``invalid="nan"`` only): its
        summary and samples are NaN and its status :data:`REFUSED`.
    """

    values: dict
    summaries: np.ndarray
    t_grid: np.ndarray
    grid: np.ndarray
    grid_codes: np.ndarray
    study: dict
    #: the aero-family parameters among ``values`` (name -> Parameter), for their table columns
    aero_parameters: dict = dataclasses.field(default_factory=dict)
    time_offset: np.ndarray | None = None
    refused: dict = dataclasses.field(default_factory=dict)
    #: the body each flight flew when it follows a geometry the aerodynamic family varies
    #: (:data:`.parameters.BODY_COLUMNS` -> array of length n; NaN for a refused flight), else empty
    body: dict = dataclasses.field(default_factory=dict)

    @property
    def n(self) -> int:
        """Number of flights."""
        return self.summaries.shape[0]

    @property
    def landed(self) -> np.ndarray:
        """True where the flight ended on the ground."""
        return self.summaries[:, cs.S_STATUS] == lay.LANDED

    @property
    def flown(self) -> np.ndarray:
        """True where the flight was flown (False where ``invalid="nan"`` refused it)."""
        return self.summaries[:, cs.S_STATUS] != REFUSED

    @property
    def times(self) -> np.ndarray:
        """Sampling times of each flight since its release, s, shape ``(n, m)``."""
        offset = np.zeros(self.n) if self.time_offset is None else np.asarray(self.time_offset, float)
        grid = np.asarray(self.t_grid, float)
        return np.broadcast_to(grid, (self.n, grid.shape[-1])) - offset[:, None]

    @property
    def aloft(self) -> np.ndarray:
        """True where a sample lies inside its flight, shape ``(n, m)``.

        From the release to the flight's end (its touchdown, or where it
        stopped in the air); False before the release, after the end (where
        the grid holds frozen values) and for a refused flight.  The same
        mask the compiled sampler gives for the code
        :data:`ringwing.core.batch.GRID_ALOFT` (``trajectories=[..., "aloft"]``).
        """
        from ..core.batch import GRID_ALOFT

        where = np.flatnonzero(self.grid_codes == GRID_ALOFT)
        if where.size:
            return self.grid[:, :, where[0]] == 1.0
        times = self.times
        end = self.summaries[:, cs.S_END_T]
        with np.errstate(invalid="ignore"):  # NaN end of a refused flight: not aloft
            return (times >= 0.0) & (times <= end[:, None])

    def column(self, name: str) -> np.ndarray:
        """One summary column (see :data:`SUMMARY_COLUMNS`) as an array."""
        if name in SUMMARY_COLUMNS:
            values = self.summaries[:, SUMMARY_COLUMNS[name]].copy()
        elif name in CONVERTED_COLUMNS:
            index, factor = CONVERTED_COLUMNS[name]
            values = self.summaries[:, index] * factor
        else:
            values = None
        if values is not None:
            if name in TOUCHDOWN_COLUMNS:
                values[~self.landed] = np.nan  # a flight stopped in the air has no touchdown
            return values
        raise ValueError(f"column: {name!r} is not a summary column; allowed: {', '.join(self.columns())}")

    @staticmethod
    def columns() -> list[str]:
        """Names of the summary columns."""
        return [*SUMMARY_COLUMNS, *CONVERTED_COLUMNS]

    def table(self):
        """One row per flight: the varied parameters, the body flown, then the summary (pandas DataFrame).

        The body's columns (:data:`.parameters.BODY_COLUMNS`) are there when
        it follows a geometry the aerodynamic family varies (:attr:`body`).

        Touchdown quantities of a flight that did not land are NaN (missing),
        and ``termination`` says why; ``first_flip_*`` and the phase times
        are NaN where the flight has no such event.
        """
        import pandas as pd

        known = {**PARAMETERS, **self.aero_parameters}
        columns = {known[name].column: np.asarray(v) for name, v in self.values.items()}
        columns.update({name: np.asarray(v) for name, v in self.body.items()})
        for name in self.columns():
            columns[name] = self.column(name)
        status = self.summaries[:, cs.S_STATUS].astype(int)
        columns["termination"] = [lay.TERMINATION.get(s, "refused") for s in status]
        rise = self.summaries[:, cs.S_FIRST_PHASE_RISE]
        columns["first_phase"] = np.where(np.isnan(rise), None, np.where(rise > 0, "rise", "drop"))
        return pd.DataFrame(columns)

    def trajectories(self, columns=None):
        """Long table of the sampled trajectories: one row per flight and time.

        Parameters
        ----------
        columns : list of str, optional
            Columns of :data:`ringwing.results.COLUMNS` (default all that the
            sampled codes give).

        Returns
        -------
        pandas.DataFrame
            ``flight``, ``aloft`` (:attr:`aloft`: False before the release and
            once landed) and the columns; ``t_s`` is each flight's time since release.
        """
        import pandas as pd

        if self.grid.shape[1] == 0:
            raise ValueError("trajectories: none were sampled; pass trajectories=True to simulate_many")
        frames = []
        aloft = self.aloft
        for i, table in enumerate(self.flight_tables()):
            table.insert(0, "aloft", aloft[i])
            table.insert(0, "flight", i)
            frames.append(table if columns is None else table[["flight", "aloft", "t_s", *columns]])
        return pd.concat(frames, ignore_index=True)

    def sampled(self, column: str) -> np.ndarray:
        """One quantity of :data:`GRID_COLUMNS` on the grid, shape ``(n, m)``, in the column's unit."""
        if column not in GRID_COLUMNS:
            raise ValueError(f"column: {column!r} cannot be sampled; allowed: {', '.join(GRID_COLUMNS)}")
        code, factor = GRID_COLUMNS[column]
        where = np.flatnonzero(self.grid_codes == code)
        if where.size == 0:
            raise ValueError(f"column: {column!r} was not sampled in this batch")
        return self.grid[:, :, where[0]] * factor

    def flight_tables(self) -> list:
        """The flight table (:func:`ringwing.results.flight_table`) of every flight on the grid."""
        from ..results import flight_table

        if not np.array_equal(self.grid_codes, ALL_CODES):
            raise ValueError("flight_tables: needs every quantity sampled (trajectories=True)")
        states = self.grid[:, :, : lay.N_STATE]
        diag = self.grid[:, :, lay.N_STATE :]
        times = self.times
        return [flight_table(times[i], states[i], diag[i]) for i in range(self.n)]


#: What one flight costs :func:`simulate_many`, for :func:`estimate` (measured with tracemalloc
#: and on this project's 2-core machine, 2026-12-14).  Memory: the inputs (initial state,
#: parameters, heading, member: 200 B), the summary held twice (the chunks' results, then the
#: concatenated array: 2 x 176 B), a dozen varied values and the table a study makes of it; a
#: batch of 200,000 flights peaked at 585 B a flight, a Monte Carlo with its samples table at
#: 1,118 B, so 1,500 B leaves room.
BYTES_PER_FLIGHT = 1_500
#: Each sampled value of a trajectory grid: float64, held twice (chunks, then the whole grid).
BYTES_PER_SAMPLE = 16
#: A member of a family of tables: its values in the parent (64 B) and, for the members of one
#: chunk at a time, the member kernel while it is built (13,192 B kept, 23,427 B at the peak of
#: building 2,000 members: 32,000 B leaves room).
BYTES_PER_MEMBER = 64
BYTES_PER_MEMBER_BUILT = 32_000
#: Time: conservative rates, so that the estimate is an upper bound on a machine like this one.
#: 9,549 flights/s were measured for launch 1 on both cores (README), 4,300/s with the machine
#: busy with other work, and flights at steep angles take more steps: 2,000/s.  Trajectory
#: samples: 3e7/s measured, 1e7/s taken.  Members: 4,000 built per second measured, 1,000/s taken
#: (a checkpointed study builds them twice, for its key and for the chunks).
FLIGHTS_PER_SECOND = 2_000
SAMPLES_PER_SECOND = 1e7
MEMBERS_PER_SECOND = 1_000


def estimate(n_flights, n_grid_points=0, n_codes=0, n_members=1, *, chunk_size=DEFAULT_CHUNK) -> dict:
    """Memory and time a batch of flights will take, before it starts.

    Parameters
    ----------
    n_flights : int
        Flights of the batch.
    n_grid_points, n_codes : int
        Samples of the common time grid and quantities sampled on it (0 without
        trajectories).
    n_members : int
        Member tables of an aerodynamic family the flights fly (1 without one).
    chunk_size : int
        Flights per task: the members of one chunk are built at a time.

    Returns
    -------
    dict
        ``bytes``: the peak memory :func:`simulate_many` needs in this process
        (from :data:`BYTES_PER_FLIGHT`, :data:`BYTES_PER_SAMPLE`,
        :data:`BYTES_PER_MEMBER` and :data:`BYTES_PER_MEMBER_BUILT`; what the
        caller then does with the result comes on top), ``seconds``: an upper
        bound on the time on a 2-core machine (:data:`FLIGHTS_PER_SECOND`,
        :data:`SAMPLES_PER_SECOND`, :data:`MEMBERS_PER_SECOND`; a cluster or
        more cores go faster); ``bytes_per_flight`` and ``bytes_fixed`` (the
        members), from which follows how many flights would fit.
    """
    counts = {"n_flights": n_flights, "n_grid_points": n_grid_points, "n_codes": n_codes,
              "n_members": n_members, "chunk_size": chunk_size}  # fmt: skip
    for name, value in counts.items():
        if isinstance(value, bool) or not isinstance(value, int | np.integer) or value < 0:
            raise ValueError(f"{name}: {value!r} is not allowed; it must be a whole number >= 0")
    # Python ints: no overflow however absurd the request (that is when the estimate matters)
    n, m, k, members = int(n_flights), int(n_grid_points), int(n_codes), int(n_members)
    per_flight = BYTES_PER_FLIGHT + m * k * BYTES_PER_SAMPLE
    member_bytes = members * BYTES_PER_MEMBER + min(members, int(chunk_size)) * BYTES_PER_MEMBER_BUILT
    seconds = n / FLIGHTS_PER_SECOND + n * m * k / SAMPLES_PER_SECOND
    if members > 1:  # a single model's kernel is built once, in no time
        seconds += members / MEMBERS_PER_SECOND
    return {
        "bytes": n * per_flight + member_bytes,
        "seconds": seconds,
        "bytes_per_flight": per_flight,
        "bytes_fixed": member_bytes,
    }


def available_memory() -> int | None:
    """Bytes of memory this machine can still give without swapping, or None if unknown.

    psutil's figure where psutil is installed (it comes with dask; it is not a
    dependency of ringwing), else Linux's ``MemAvailable``, else the free pages
    of ``os.sysconf`` (which leaves out the page cache, so it errs low).
    """
    try:
        import psutil
    except ImportError:
        pass
    else:
        return int(psutil.virtual_memory().available)
    try:
        with open("/proc/meminfo") as fh:
            for line in fh:
                if line.startswith("MemAvailable:"):
                    return int(line.split()[1]) * 1024
    except (OSError, ValueError, IndexError):
        pass
    import os

    try:
        return os.sysconf("SC_AVPHYS_PAGES") * os.sysconf("SC_PAGE_SIZE")
    except (AttributeError, ValueError, OSError):
        return None


def _gib(n_bytes) -> str:
    return f"{n_bytes / 2**30:.1f} GiB" if n_bytes >= 2**30 else f"{n_bytes / 2**20:.0f} MiB"


def check_fits(need: dict, what: str) -> None:
    """Refuse a batch whose :func:`estimate` exceeds the available memory, saying what would fit.

    Parameters
    ----------
    need : dict
        :func:`estimate` of the batch.
    what : str
        The batch in words (``"200000 flights with 12001 samples of 30 quantities"``).

    Raises
    ------
    ValueError
        The estimate exceeds :func:`available_memory` (a study refused before
        it takes the memory, instead of a ``MemoryError`` or the system's
        out-of-memory killer hours later).
    """
    available = available_memory()
    if available is None or need["bytes"] <= available:
        return
    fit = max(0, (available - need["bytes_fixed"]) // need["bytes_per_flight"])
    raise ValueError(
        f"memory: {what} need about {_gib(need['bytes'])} and "
        f"{_format_duration(need['seconds'])}, but {_gib(available)} are available; at most {fit} "
        "such flights fit (fly fewer, split the study, or sample fewer trajectory points)"
    )


def _format_duration(seconds) -> str:
    if seconds < 120:
        return f"{seconds:.0f} s"
    if seconds < 7200:
        return f"{seconds / 60:.0f} min"
    return f"{seconds / 3600:.1f} h"


def _aero_source(model):
    from ..aero.geometry_family import table_source

    return table_source(model)


def simulate_many(
    ring="xzylo-painted",
    launch: Launch | None = None,
    aero="k-omega-sst",
    env: Environment | None = None,
    method: str = "rk45",
    *,
    values: dict | None = None,
    trajectories=False,
    output_dt: float = 0.01,
    t_grid=None,
    time_offset=None,
    invalid: str = "raise",
    dt: float | None = None,
    rtol: float | None = None,
    max_step: float | None = None,
    t_max: float = DEFAULT_T_MAX,
    max_steps: int = DEFAULT_MAX_STEPS,
    chunk_size: int = DEFAULT_CHUNK,
    client=None,
    scheduler: str | None = None,
    checkpoint=None,
    progress: bool | None = None,
    body: str | None = None,
) -> BatchResult:
    """Fly many launches in one call.

    Parameters
    ----------
    ring, launch, aero, env, method
        The nominal flight, as for :func:`ringwing.simulate` (one
        aerodynamic model for all flights).
    values : dict, optional
        Parameter name -> array of length n (or scalar), in the units of
        :data:`ringwing.analysis.parameters.PARAMETERS`; e.g.
        ``{"angle": np.linspace(0, 30, 61), "cop": 1.05}``.  When the
        aerodynamic model offers a family of member tables, also the
        family's parameters (:func:`~ringwing.analysis.parameters.aero_parameters`):
        each distinct combination of their values is flown with one member.
    trajectories : bool or list of str
        Also sample every quantity of every flight on the time grid
        (``True``), or only the listed columns of :data:`GRID_COLUMNS` and
        :data:`ALOFT` (the aloft mask, also :attr:`BatchResult.aloft`).
    output_dt : float
        Step of that grid, s (from 0 to the longest flight's end is not
        known in advance, so the grid runs to ``t_max`` unless ``t_grid``
        is given; use ``t_grid`` for long ``t_max``).
    t_grid : array_like, optional
        Explicit sampling times, s, non-decreasing: one grid of shape (m,)
        common to all flights, or one row per flight, shape (n, m) (the
        observation times of several throws; pad a shorter row with its last
        time).
    time_offset : float or array_like, optional
        Each flight's release time on the clock of ``t_grid``, s (scalar or
        length n; default 0): flight ``i`` is sampled ``t_grid - time_offset[i]``
        after its release, e.g. a release-time offset fitted to footage.
    invalid : {"raise", "nan"}
        What a flight whose values leave the domain does: refuse the whole
        batch with a ValueError (default), or stay unflown with NaN summary
        and samples, status :data:`REFUSED` and the reason in
        :attr:`BatchResult.refused` (an optimizer's trial point).  Errors of
        the call itself (an unknown parameter, arrays of unequal length, a
        bad setting) are raised either way.
    dt, rtol, max_step, t_max, max_steps
        Integration settings, as for :func:`ringwing.simulate`.
    chunk_size : int
        Flights per task.
    client, scheduler : optional
        A ``distributed.Client`` or a scheduler address ``"tcp://host:port"``
        to run the chunks on a dask cluster (``pip install "ringwing[dask]"``).
    checkpoint : path, optional
        Directory in which finished chunks are saved; calling again with
        the same arguments resumes (:func:`.execution.run_tasks`).
    progress : bool, optional
        Show a progress bar (default: when standard error is a terminal).
    body : {"scaled", "fixed"}, optional
        How the body of a flight follows the ring geometry of its member when
        the family varies the geometry (``aero="solver"``;
        :data:`~ringwing.analysis.parameters.BODY_RULES`): ``"scaled"``
        (default) the same material and wall, ``"fixed"`` the ring's own
        body.  An error for a model whose family has no geometry.

    Returns
    -------
    BatchResult
    """
    from ..core.aerokernel import gravity_only_kernel
    from .execution import check_scheduler_address, run_tasks

    if launch is None:
        raise ValueError("launch: a Launch is required")
    if scheduler is not None:
        check_scheduler_address(scheduler)  # a mistyped address costs nothing, not a batch's setup
    env = Environment() if env is None else env
    settings = integration_settings(
        method, dt=dt, rtol=rtol, max_step=max_step, t_max=t_max, max_steps=max_steps
    )
    if isinstance(chunk_size, bool) or not isinstance(chunk_size, int) or chunk_size < 1:
        raise InputError("chunk_size", f"{chunk_size!r} must be a whole number >= 1")
    if invalid not in INVALID_CHOICES:
        raise ValueError(f"invalid: {invalid!r} is not allowed; choose one of {', '.join(INVALID_CHOICES)}")
    ring_obj, nominal_body = resolve_ring(ring)
    model = resolve_aero(aero, ring_obj)
    rule = _body_rule(body, model)
    values = study_values(values)
    sizes = [np.size(v) for v in values.values()]
    if sizes and max(sizes) > MAX_FLIGHTS:
        raise ValueError(f"values: {max(sizes)} flights in one call; at most {MAX_FLIGHTS}")
    if not (isinstance(output_dt, int | float) and math.isfinite(output_dt) and output_dt > 0):
        raise ValueError(f"output_dt: {output_dt!r} must be a finite number > 0 s")
    if invalid == "nan":
        refused = _refusals(ring_obj or nominal_body, launch, env, model, settings, values, rule)
        if refused:
            return _without_refused(
                refused, values, t_grid, time_offset,
                dict(ring=ring, launch=launch, aero=aero, env=env, method=method, trajectories=trajectories,
                     output_dt=output_dt, dt=dt, rtol=rtol, max_step=max_step, t_max=t_max,
                     max_steps=max_steps, chunk_size=chunk_size, client=client, scheduler=scheduler,
                     checkpoint=checkpoint, progress=progress, body=body),
            )  # fmt: skip
    aero_values, family_parameters, n, geometry, (y0s, params, headings, flown) = _flight_inputs(
        ring_obj or nominal_body, launch, env, model, values, rule
    )
    # refusals and ValidityWarnings before any flight (docs/validity.md)
    check_batch(y0s, params, model, settings, body_length=flown["length"], values=values)
    grid_t, codes = _sampling(trajectories, output_dt, t_grid, t_max, n)
    offsets = _time_offsets(time_offset, n)
    # the rows the compiled sampler takes: one common row, or each flight's own times since release
    if grid_t.ndim == 2 or np.any(offsets != 0.0):
        grid_rows = np.ascontiguousarray(np.broadcast_to(grid_t, (n, grid_t.shape[-1])) - offsets[:, None])
    else:
        grid_rows = grid_t.reshape(1, -1)
    task_settings = {**settings, "method": lay.METHODS[method]}
    if aero_values:
        family = model.family
        member_values, member_index = member_routing(aero_values, family_parameters, n)
        n_members = next(iter(member_values.values())).size
    else:
        # no family parameter varies: every flight flies the model's own kernel, the stack of one
        shared = single(gravity_only_kernel() if model is None else model.kernel())
        family, member_index, n_members = None, np.zeros(n, dtype=np.int64), 1
    # memory (and time) before any flight: a batch that cannot fit is refused now, not after hours
    m = grid_t.shape[-1]
    sampled = f" with {m} samples of {codes.size} quantities" if m * codes.size else ""
    need = estimate(n, grid_t.shape[-1], codes.size, n_members, chunk_size=chunk_size)
    check_fits(need, f"{n} flights{sampled}")
    tasks = []
    for start in range(0, n, chunk_size):
        part = slice(start, min(n, start + chunk_size))
        task = {
            **task_settings,
            "y0s": y0s[part],
            "params": params[part],
            "headings": headings[part],
            "t_grid": grid_rows if grid_rows.shape[0] == 1 else grid_rows[part],
            "codes": codes,
        }
        if family is None:
            task.update(kernel=shared, members=member_index[part])
        else:
            # only this chunk's members, renumbered from 0; the task builds them (task_kernels)
            ids, local = np.unique(member_index[part], return_inverse=True)
            task.update(
                family=family,
                member_values={name: v[ids] for name, v in member_values.items()},
                members=local.reshape(-1).astype(np.int64),
            )
        tasks.append(task)
    study = {
        "kind": "simulate_many",
        "ringwing_version": __version__,
        "ring": dataclasses.asdict(ring_obj or nominal_body),
        "launch": dataclasses.asdict(launch),
        "env": dataclasses.asdict(env),
        "aero": "none" if model is None else model.name,
        # the table's digest and, for a solver table, its solve_ring inputs (regenerate_table)
        "aero_source": _aero_source(model),
        "method": method,
        "settings": {k: v for k, v in settings.items() if k != "method"},
        # only for a family of geometries, so that other studies keep their checkpoint keys
        **({"body": rule} if _has_geometry(model) else {}),
        # the values themselves are in the result table and in the digest below
        "values": {
            k: {"n": int(np.size(v)), "min": float(np.min(v)), "max": float(np.max(v))}
            for k, v in values.items()
        },
        "members": {
            "n": int(n_members),
            "family_parameters": sorted(aero_values),
            # digest of every task's member kernels and member indices; filled in below
            "digest": None,
        },
        "trajectories": trajectories if isinstance(trajectories, bool) else list(trajectories),
        "chunk_size": chunk_size,  # the task layout: a checkpoint is only valid for the same chunks
    }
    key = expected = ""
    if checkpoint is not None:
        # The key must name the members before any task has flown, so each chunk's members are
        # built here too, one chunk at a time (never all of them at once).
        expected = _digest(text="\n".join(_members_digest(task_kernels(t), t["members"]) for t in tasks))
        study["members"]["digest"] = expected
        key = _digest(
            y0s,
            params,
            headings,
            member_index,
            grid_t if grid_rows.shape[0] == 1 else grid_rows,  # a common grid keys as before
            codes,
            text=json.dumps(study, sort_keys=True, default=str),
        )
    results = run_tasks(
        fly_task,
        tasks,
        client=client,
        scheduler=scheduler,
        checkpoint=checkpoint,
        study_key=key,
        progress=progress,
        task_sizes=[t["y0s"].shape[0] for t in tasks],
    )
    study["members"]["digest"] = _digest(text="\n".join(str(r["members_digest"]) for r in results))
    if expected and study["members"]["digest"] != expected:
        raise InputError(
            "aero",
            f"the family of {study['aero']!r} built other members in the tasks than for the "
            "checkpoint key; stacked_kernels must give the same members for the same values",
        )
    summaries = (
        np.concatenate([np.asarray(r["summaries"]) for r in results])
        if results
        else np.empty((0, cs.N_SUMMARY))
    )
    grid = (
        np.concatenate([np.asarray(r["grid"]) for r in results]) if results else np.empty((0, m, codes.size))
    )
    shown = {name: np.broadcast_to(np.asarray(v, float), (n,)).copy() for name, v in values.items()}
    shown_family = {name: family_parameters[name] for name in aero_values}
    return BatchResult(
        shown, summaries, grid_t, grid, codes, study, shown_family, offsets, body=_body_table(flown, geometry)
    )


def _has_geometry(model) -> bool:
    """True when the model's family varies the ring's geometry (the family protocol's ``body_geometry``)."""
    return callable(getattr(getattr(model, "family", None), "body_geometry", None))


def _body_rule(body, model) -> str:
    """The rule of :data:`BODY_RULES` a batch flies by (``body`` for a model without geometry: an error)."""
    if body is None:
        return BODY_RULES[0]
    check.choice("body", body, BODY_RULES)
    if not _has_geometry(model):
        name = "none" if model is None else getattr(model, "name", model)
        raise ValueError(
            f"body: {body!r} applies only to an aero model whose family varies the ring's geometry "
            f"(aero='solver'); the model {name!r} has none"
        )
    return body


def _flight_inputs(ring, launch, env, model, values, rule, n=None):
    """Split ``values`` and make the batch's arrays, the body following the family's geometry.

    Returns ``(aero_values, family_parameters, n, geometry, batch_inputs(...))``;
    ``geometry`` is None unless the family varies the ring's geometry.
    """
    flight, aero_values, family_parameters, n = value_arrays(values, model, n=n)
    geometry = model.family.body_geometry(aero_values) if aero_values and _has_geometry(model) else None
    arrays = batch_inputs(
        ring, launch, env, flight, aero_on=model is not None, n=n, geometry=geometry, body=rule
    )
    return aero_values, family_parameters, n, geometry, arrays


def _body_table(flown: dict, geometry) -> dict:
    """The result table's body columns (:data:`BODY_COLUMNS`) when the body follows a geometry."""
    if geometry is None:
        return {}
    return {column: np.array(flown[key], dtype=float) for column, key in BODY_COLUMNS.items()}


def _sampling(trajectories, output_dt, t_grid, t_max, n):
    """The sampling times as given (1-D common or 2-D per flight) and the codes to sample."""
    from ..core.batch import GRID_ALOFT

    if trajectories is False:
        return np.empty(0), np.empty(0, dtype=np.int64)
    if t_grid is None and t_max / output_dt > MAX_GRID_POINTS:
        raise ValueError(
            f"output_dt: {output_dt!r} s over t_max {t_max!r} s makes more than {MAX_GRID_POINTS} samples"
        )
    if t_grid is None:
        grid_t = np.arange(0.0, t_max + 0.5 * output_dt, output_dt)
    else:
        try:
            grid_t = np.array(t_grid, dtype=float)
        except (TypeError, ValueError):
            raise ValueError("t_grid: the sampling times must be numbers (s)") from None
    if trajectories is True:
        codes = ALL_CODES
    else:
        known = (*GRID_COLUMNS, ALOFT)
        unknown = [c for c in trajectories if c not in known]
        if unknown:
            raise ValueError(f"trajectories: cannot sample {unknown}; allowed: {', '.join(known)}")
        codes = np.array(
            sorted({GRID_ALOFT if c == ALOFT else GRID_COLUMNS[c][0] for c in trajectories}), dtype=np.int64
        )
    if grid_t.ndim not in (1, 2) or (grid_t.ndim == 2 and grid_t.shape[0] != n):
        raise ValueError(
            f"t_grid: shape {grid_t.shape} is not allowed; one grid (m,) or one row per flight ({n}, m)"
        )
    if grid_t.shape[-1] > MAX_GRID_POINTS or not np.all(np.isfinite(grid_t)):
        raise ValueError(f"t_grid: {grid_t.shape[-1]} samples; at most {MAX_GRID_POINTS} finite times")
    if np.any(np.diff(grid_t, axis=-1) < 0):
        row, j = np.argwhere(np.diff(np.atleast_2d(grid_t), axis=-1) < 0)[0]
        where = f"t_grid[{row}]" if grid_t.ndim == 2 else "t_grid"
        rows = grid_t.reshape(-1, grid_t.shape[-1])
        later, earlier = float(rows[row, j + 1]), float(rows[row, j])
        raise ValueError(f"{where}: {later!r} s after {earlier!r} s; the times must not decrease")
    return grid_t, codes


def _time_offsets(time_offset, n) -> np.ndarray:
    """Each flight's release time on the grid's clock, as an array of length n."""
    if time_offset is None:
        return np.zeros(n)
    try:
        offsets = np.array(time_offset, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(f"time_offset: {time_offset!r} is not a number or an array of numbers (s)") from None
    if offsets.ndim > 1 or offsets.size not in (1, n) or not np.all(np.isfinite(offsets)):
        raise ValueError(
            f"time_offset: {offsets.size} values; one finite number or one per flight ({n}) is required (s)"
        )
    return np.broadcast_to(offsets.reshape(-1), (n,)).copy()


def _refusals(ring, launch, env, model, settings, values, rule) -> dict:
    """Flight index -> the refusal of that flight, for ``invalid="nan"`` (empty if every flight is valid).

    First each value outside its parameter's domain (taking the parameter's nominal value in its
    place for the further checks), then the checks that need the whole flight (the body's own
    limits and :func:`ringwing.validity.check_batch`), located by halving the flights: one
    vectorised check when every flight is valid, ``O(k log n)`` of them for ``k`` refused flights.
    An error of the call itself (an unknown name, arrays of unequal length) is raised.
    """
    import warnings

    from ..validity import ValidityWarning
    from .parameters import aero_parameters, nominal_values

    known = {**PARAMETERS, **aero_parameters(model)}
    n = max((np.size(v) for v in values.values()), default=1)
    nominal = nominal_values(ring, launch, env)
    refused, clean = {}, {}
    for name, v in values.items():
        array = np.atleast_1d(np.array(v, dtype=float))
        if name not in known or array.size not in (1, n):
            clean[name] = v  # value_arrays below names the mistake
            continue
        array = np.broadcast_to(array, (n,)).copy()
        parameter = known[name]
        try:
            parameter.check(array)
        except ValueError:
            for i in range(n):
                try:
                    parameter.check(array[i])
                except ValueError as exc:
                    refused.setdefault(i, str(exc))
                    array[i] = parameter.nominal if parameter.kind == "aero" else nominal.get(name, array[i])
        clean[name] = array
    value_arrays(clean, model)  # what is left wrong is the call's own mistake: raised

    def first_refusal(rows):
        subset = {k: (v[rows] if np.size(v) == n and np.ndim(v) else v) for k, v in clean.items()}
        try:
            *_, (y0s, params, _, flown) = _flight_inputs(ring, launch, env, model, subset, rule, len(rows))
            with warnings.catch_warnings():
                warnings.simplefilter("ignore", ValidityWarning)  # the flown flights warn once, later
                check_batch(y0s, params, model, settings, body_length=flown["length"], values=subset)
        except ValueError as exc:
            return str(exc)
        return None

    def search(rows):
        message = first_refusal(rows)
        if message is None:
            return
        if len(rows) == 1:
            refused.setdefault(int(rows[0]), message)
            return
        search(rows[: len(rows) // 2])
        search(rows[len(rows) // 2 :])

    search(np.array([i for i in range(n) if i not in refused], dtype=np.int64))
    return dict(sorted(refused.items()))


def _without_refused(refused: dict, values: dict, t_grid, time_offset, kwargs: dict) -> BatchResult:
    """The batch with the refused flights unflown (NaN, :data:`REFUSED`), the others flown as usual."""
    n = max((np.size(v) for v in values.values()), default=1)
    keep = np.array([i for i in range(n) if i not in refused], dtype=np.int64)
    grid_t, codes = _sampling(kwargs["trajectories"], kwargs["output_dt"], t_grid, kwargs["t_max"], n)
    offsets = _time_offsets(time_offset, n)
    summaries = np.full((n, cs.N_SUMMARY), np.nan)
    summaries[:, cs.S_STATUS] = REFUSED
    grid = np.full((n, grid_t.shape[-1], codes.size), np.nan)
    study = {"kind": "simulate_many", "ringwing_version": __version__}
    family, body = {}, {}
    if keep.size:
        subset = {k: np.asarray(v)[keep] if np.size(v) == n and np.ndim(v) else v for k, v in values.items()}
        rows = None if t_grid is None else (grid_t[keep] if grid_t.ndim == 2 else grid_t)
        flown = simulate_many(
            **kwargs, values=subset, t_grid=rows, time_offset=offsets[keep], invalid="raise"
        )
        summaries[keep] = flown.summaries
        grid[keep] = flown.grid
        study, family = dict(flown.study), flown.aero_parameters
        for column, kept in flown.body.items():
            body[column] = np.full(n, np.nan)
            body[column][keep] = kept
    study["refused"] = len(refused)
    shown = {name: np.broadcast_to(np.asarray(v, float), (n,)).copy() for name, v in values.items()}
    return BatchResult(shown, summaries, grid_t, grid, codes, study, family, offsets, dict(refused), body)
