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
from ..core.launch_check import N_DEPARTURES
from ..core.members import StackedKernel, check_members, check_stacked, single
from ..core.rigid import gyroscopic_part
from ..errors import InputError
from ..flight import resolve_aero, resolve_ring
from ..launch import Environment, Launch
from ..scenario import DYNAMICS, check_rigid_steps, study_arguments
from ..validity import check_batch, flight_limits, warn_departures

# The result and the budget live in modules of their own; their names stay importable from here,
# where studies and tests have found them.
from .batch_result import (
    ALL_CODES,
    ALOFT,
    CONVERTED_COLUMNS,
    GRID_COLUMNS,
    REFUSED,
    SUMMARY_COLUMNS,
    TOUCHDOWN_COLUMNS,
    BatchResult,
)
from .budget import (
    BYTES_PER_FLIGHT,
    BYTES_PER_MEMBER,
    BYTES_PER_MEMBER_BUILT,
    BYTES_PER_SAMPLE,
    DEFAULT_CHUNK,
    FLIGHTS_PER_SECOND,
    MEMBERS_PER_SECOND,
    SAMPLES_PER_SECOND,
    available_memory,
    check_solving,
    estimate,
)
from .budget import check_fits as _refuse_beyond
from .parameters import BODY_COLUMNS, BODY_RULES, PARAMETERS, batch_inputs, member_routing, value_arrays
from .sampling import MAX_GRID_POINTS, sampling, time_offsets

#: Most flights one call flies (their summaries alone take 192 bytes each).
MAX_FLIGHTS = 5_000_000
#: Values ``invalid`` takes: refuse the batch, or give NaN for the refused flights.
INVALID_CHOICES = ("raise", "nan")


def part_of(batch_kwargs: dict, name: str) -> dict:
    """``batch_kwargs`` for one of several ``simulate_many`` calls of a study.

    Each call gets its own checkpoint sub-folder ``<checkpoint>/<name>``, so
    that a study made of several batches resumes every one of them.
    """
    from pathlib import Path

    if batch_kwargs.get("checkpoint") is None:
        return dict(batch_kwargs)
    return {**batch_kwargs, "checkpoint": Path(batch_kwargs["checkpoint"]) / name}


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
    summaries = np.empty((n, cs.N_SUMMARY))
    grid = np.empty((n, t_grid.shape[1], len(task["codes"])))
    # a task of an older checkpointed study has no limits: its flights are not followed
    limits = np.ascontiguousarray(task.get("flight_limits", np.empty(0)), dtype=float)
    departed = np.full((n, N_DEPARTURES), np.nan)
    try:
        fly_batch(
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
            summaries,
            grid,
            limits,
            departed,
        )
    finally:
        numba.set_num_threads(threads)
    # the digest travels with the result: the parent, which never builds every member, learns
    # from it what was flown (it is saved with a checkpointed chunk too)
    return {
        "summaries": summaries,
        "grid": grid,
        "departures": departed,
        "members_digest": np.array(_members_digest(stacked, members)),
    }


def _digest(*arrays, text: str = "") -> str:
    sha = hashlib.sha256(text.encode())
    for a in arrays:
        a = np.ascontiguousarray(a)
        sha.update(str(a.dtype).encode() + str(a.shape).encode())
        sha.update(a.data)  # the buffer itself: no copy of 13 KB per member kernel
    return sha.hexdigest()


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
    dynamics: str = "gyroscopic",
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
    dynamics : {"gyroscopic", "rigid"}
        The flight model, as for :func:`ringwing.simulate`; ``"rigid"`` also flies a varied
        wobble (``values={"aoa_rate": ...}``, deg/s).

    Returns
    -------
    BatchResult

    Examples
    --------
    >>> import ringwing as rw
    >>> from ringwing import analysis
    >>> launch = rw.Launch(speed=15.94, angle_deg=11.77, spin_hz=18.5, height=1.4)
    >>> batch = analysis.simulate_many("xzylo-painted", launch, values={"angle": [5.0, 10.0, 15.0]})
    >>> batch.n, batch.column("distance_m").round(1).tolist()  # flights, m
    (3, [45.5, 43.3, 37.1])
    """
    options = {"dt": dt, "rtol": rtol, "max_step": max_step, "t_max": None, "max_steps": None}
    if t_max != DEFAULT_T_MAX:
        options["t_max"] = t_max
    if max_steps != DEFAULT_MAX_STEPS:
        options["max_steps"] = max_steps
    options["dynamics"] = dynamics
    ring, launch, aero, env, method, options = study_arguments(ring, launch, aero, env, method, options)
    dynamics = options["dynamics"]
    dt, rtol, max_step = options["dt"], options["rtol"], options["max_step"]
    t_max = DEFAULT_T_MAX if options["t_max"] is None else options["t_max"]
    max_steps = DEFAULT_MAX_STEPS if options["max_steps"] is None else options["max_steps"]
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
    check.choice("dynamics", dynamics, DYNAMICS)
    values = study_values(values)
    sizes = [np.size(v) for v in values.values()]
    if sizes and max(sizes) > MAX_FLIGHTS:
        raise ValueError(f"values: {max(sizes)} flights in one call; at most {MAX_FLIGHTS}")
    if not (isinstance(output_dt, int | float) and math.isfinite(output_dt) and output_dt > 0):
        raise ValueError(f"output_dt: {output_dt!r} must be a finite number > 0 s")
    # a family that solves its members (the solver's geometries) says what that costs, first
    _check_solving(
        model, values, built_twice=checkpoint is not None, local=client is None and scheduler is None
    )
    if invalid == "nan":
        refused = _refusals(ring_obj or nominal_body, launch, env, model, settings, values, rule, dynamics)
        if refused:
            return _without_refused(
                refused, values, t_grid, time_offset,
                dict(ring=ring, launch=launch, aero=aero, env=env, method=method, trajectories=trajectories,
                     output_dt=output_dt, dt=dt, rtol=rtol, max_step=max_step, t_max=t_max,
                     max_steps=max_steps, chunk_size=chunk_size, client=client, scheduler=scheduler,
                     checkpoint=checkpoint, progress=progress, body=body, dynamics=dynamics),
            )  # fmt: skip
    aero_values, family_parameters, n, geometry, (y0s, params, headings, flown) = _flight_inputs(
        ring_obj or nominal_body, launch, env, model, values, rule, dynamics=dynamics
    )
    # refusals and ValidityWarnings before any flight (docs/validity.md), of the launch as the
    # gyroscopic model has it (a rigid body's wobble aside)
    launches = gyroscopic_part(y0s)
    gyroscopic = dynamics == "gyroscopic"
    check_batch(
        launches, params, model, settings, body_length=flown["length"], values=values, gyroscopic=gyroscopic
    )  # fmt: skip
    if dynamics == "rigid":
        check_rigid_steps(settings, y0s, params)
    grid_t, codes = sampling(trajectories, output_dt, t_grid, t_max, n)
    offsets = time_offsets(time_offset, n)
    # the rows the compiled sampler takes: one common row, or each flight's own times since release
    if grid_t.ndim == 2 or np.any(offsets != 0.0):
        grid_rows = np.ascontiguousarray(np.broadcast_to(grid_t, (n, grid_t.shape[-1])) - offsets[:, None])
    else:
        grid_rows = grid_t.reshape(1, -1)
    task_settings = {**settings, "method": lay.METHODS[method]}
    # the along-flight checks' limits: every flight is followed as simulate() follows one
    nominal_kernel = gravity_only_kernel() if model is None else model.kernel()
    limits = flight_limits(model, nominal_kernel, gyroscopic=gyroscopic)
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
    _refuse_beyond(need, f"{n} flights{sampled}", available_memory())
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
            "flight_limits": limits,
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
        # only for the rigid body, so that gyroscopic studies keep their checkpoint keys
        **({"dynamics": dynamics} if dynamics != "gyroscopic" else {}),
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
    # (a chunk checkpointed before the along-flight checks has none: its flights were not followed)
    unfollowed = [np.full((len(r["summaries"]), N_DEPARTURES), np.nan) for r in results]
    departed = np.concatenate(
        [np.asarray(r.get("departures", none)) for r, none in zip(results, unfollowed, strict=True)]
        or [np.empty((0, N_DEPARTURES))]
    )
    # where flights left the model's data after their launch: one warning per quantity
    left_data = warn_departures(departed, model, values, stacklevel=2) if model is not None else {}
    shown = {name: np.broadcast_to(np.asarray(v, float), (n,)).copy() for name, v in values.items()}
    shown_family = {name: family_parameters[name] for name in aero_values}
    return BatchResult(
        shown, summaries, grid_t, grid, codes, study, shown_family, offsets,
        body=_body_table(flown, geometry), left_data=left_data,
    )  # fmt: skip


def _check_solving(model, values: dict, *, built_twice: bool, local: bool) -> None:
    """:func:`.budget.check_solving` of the members a family must solve, before any other work."""
    family = getattr(model, "family", None)
    if not callable(getattr(family, "work", None)):
        return
    try:
        _, aero_values, family_parameters, n = value_arrays(values, model)
    except ValueError:  # a value outside its domain: refused (or, invalid="nan", left unflown) below
        return
    if aero_values:
        members, _ = member_routing(aero_values, family_parameters, n)
        check_solving(family.work(members, built_twice=built_twice), local=local)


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


def _flight_inputs(ring, launch, env, model, values, rule, n=None, dynamics="gyroscopic"):
    """Split ``values`` and make the batch's arrays, the body following the family's geometry.

    Returns ``(aero_values, family_parameters, n, geometry, batch_inputs(...))``;
    ``geometry`` is None unless the family varies the ring's geometry.
    """
    flight, aero_values, family_parameters, n = value_arrays(values, model, n=n)
    geometry = model.family.body_geometry(aero_values) if aero_values and _has_geometry(model) else None
    arrays = batch_inputs(
        ring, launch, env, flight, aero_on=model is not None, n=n, geometry=geometry, body=rule,
        dynamics=dynamics,
    )  # fmt: skip
    return aero_values, family_parameters, n, geometry, arrays


def _body_table(flown: dict, geometry) -> dict:
    """The result table's body columns (:data:`BODY_COLUMNS`) when the body follows a geometry."""
    if geometry is None:
        return {}
    return {column: np.array(flown[key], dtype=float) for column, key in BODY_COLUMNS.items()}


def _refusals(ring, launch, env, model, settings, values, rule, dynamics="gyroscopic") -> dict:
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
            *_, (y0s, params, _, flown) = _flight_inputs(
                ring, launch, env, model, subset, rule, len(rows), dynamics
            )
            with warnings.catch_warnings():
                warnings.simplefilter("ignore", ValidityWarning)  # the flown flights warn once, later
                check_batch(
                    gyroscopic_part(y0s), params, model, settings, body_length=flown["length"], values=subset,
                    gyroscopic=dynamics == "gyroscopic",
                )  # fmt: skip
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
    grid_t, codes = sampling(kwargs["trajectories"], kwargs["output_dt"], t_grid, kwargs["t_max"], n)
    offsets = time_offsets(time_offset, n)
    summaries = np.full((n, cs.N_SUMMARY), np.nan)
    summaries[:, cs.S_STATUS] = REFUSED
    grid = np.full((n, grid_t.shape[-1], codes.size), np.nan)
    study = {"kind": "simulate_many", "ringwing_version": __version__}
    family, body, left_data = {}, {}, {}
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
        for quantity, kept in flown.left_data.items():
            left_data[quantity] = np.full(n, np.nan)
            left_data[quantity][keep] = kept
    study["refused"] = len(refused)
    shown = {name: np.broadcast_to(np.asarray(v, float), (n,)).copy() for name, v in values.items()}
    return BatchResult(
        shown, summaries, grid_t, grid, codes, study, family, offsets, dict(refused), body, left_data
    )  # fmt: skip


__all__ = [
    "ALL_CODES",
    "ALOFT",
    "BYTES_PER_FLIGHT",
    "BYTES_PER_MEMBER",
    "BYTES_PER_MEMBER_BUILT",
    "BYTES_PER_SAMPLE",
    "CONVERTED_COLUMNS",
    "DEFAULT_CHUNK",
    "FLIGHTS_PER_SECOND",
    "GRID_COLUMNS",
    "INVALID_CHOICES",
    "MAX_FLIGHTS",
    "MAX_GRID_POINTS",
    "MEMBERS_PER_SECOND",
    "REFUSED",
    "SAMPLES_PER_SECOND",
    "SUMMARY_COLUMNS",
    "TOUCHDOWN_COLUMNS",
    "BatchResult",
    "available_memory",
    "estimate",
    "fly_task",
    "part_of",
    "simulate_many",
    "task_kernels",
]
