"""What a batch of flights will cost, before it starts: memory and time, and the refusal of one too large.

:func:`estimate` counts the bytes and seconds of a batch from the measured costs below;
:func:`check_fits` refuses a batch whose estimate exceeds the memory :func:`available_memory`
finds, saying how many such flights would fit.
"""

from __future__ import annotations

import numpy as np

# the memory a batch may take is the machine's (ringwing._system); its name stays importable here
from .._system import available_memory
from .._system import format_bytes as _gib
from .._system import format_duration as _format_duration

#: Flights per task (a chunk flown in one compiled call; one dask task each).
DEFAULT_CHUNK = 2000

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


_ASK = object()


def check_fits(need: dict, what: str, available=_ASK) -> None:
    """Refuse a batch whose :func:`estimate` exceeds the available memory, saying what would fit.

    Parameters
    ----------
    need : dict
        :func:`estimate` of the batch.
    what : str
        The batch in words (``"200000 flights with 12001 samples of 30 quantities"``).
    available : int or None, optional
        Bytes available (None: unknown, nothing refused); default :func:`available_memory`.

    Raises
    ------
    ValueError
        The estimate exceeds :func:`available_memory` (a study refused before
        it takes the memory, instead of a ``MemoryError`` or the system's
        out-of-memory killer hours later).
    """
    available = available_memory() if available is _ASK else available
    if available is None or need["bytes"] <= available:
        return
    fit = max(0, (available - need["bytes_fixed"]) // need["bytes_per_flight"])
    raise ValueError(
        f"memory: {what} need about {_gib(need['bytes'])} and "
        f"{_format_duration(need['seconds'])}, but {_gib(available)} are available; at most {fit} "
        "such flights fit (fly fewer, split the study, or sample fewer trajectory points)"
    )


def check_solving(need: dict, *, local: bool = True, cap: float | None = None) -> None:
    """Refuse a study whose aerodynamic family would solve for longer than the cap; announce a long one.

    Parameters
    ----------
    need : dict
        The family's ``work(member_values)`` (:meth:`ringwing.aero.geometry_family.SolverFamily.work`):
        ``solves``, ``seconds``, ``bytes``, ``mesh``.
    local : bool
        The members are built in this process (no cluster): only then is the time capped (a
        cluster's workers solve their chunks' members side by side).
    cap : float, optional
        Longest solving started, s; default :data:`ringwing.aero.solver.cost.MAX_SOLVE_SECONDS`.

    Raises
    ------
    InputError
        On ``values``: the estimate and how to reduce the work.  Below the cap, solving longer
        than :data:`~ringwing.aero.solver.cost.NOTICE_SECONDS` is announced with a
        :class:`~ringwing.aero.solver.cost.LongRunNotice` before it starts.
    """
    import warnings

    from ..aero.solver.cost import MAX_SOLVE_SECONDS, NOTICE_SECONDS, LongRunNotice
    from ..errors import InputError

    cap = MAX_SOLVE_SECONDS if cap is None else cap
    n_circ, n_chord = need["mesh"]
    what = (
        f"solving {need['solves']} geometries, one vortex lattice each ({n_circ}x{n_chord} panels for "
        f"the nominal ring), takes about {_format_duration(need['seconds'])} and {_gib(need['bytes'])}"
    )
    if local and need["seconds"] > cap:
        raise InputError(
            "values",
            f"{what} on this machine, more than the {_format_duration(cap)} a study may solve for; "
            "vary fewer geometries (fewer steps or points of a sweep, fewer draws, a narrower range) "
            "or run the study on a cluster",
            value=need["solves"],
        )
    if need["seconds"] > NOTICE_SECONDS:
        warnings.warn(LongRunNotice(f"{what} before the flights"), stacklevel=3)
