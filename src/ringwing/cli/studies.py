"""Study commands of ``ringwing``: corridor, montecarlo, sweep, optimize, sensitivity.

Each takes the flight flags of ``simulate``, prints a readable table (or one
JSON object with ``--json``), and can save its table with the full study
definition (``--save FILE.parquet|FILE.csv``).  Everything, the output paths
included, is checked before the first flight; every study reports the
flights that did not land by the same rule (:mod:`._outcome`).
"""

from __future__ import annotations

import contextlib
import json
import math
from collections import Counter
from pathlib import Path

from ._notice import compile_notice
from ._options import (
    aero_from,
    check_flight_flags,
    check_integration,
    check_model,
    disc_from,
    env_from,
    integration,
    launch_from,
    ring_with_terms,
)
from ._outcome import NoLanding, census, refused_for_landings, report
from ._outputs import check_file, check_folder
from ._parser import UsageError
from ._progress import StudyBar, study_bar
from ._study_flags import CORRIDOR_OUTPUT_DT_S, DESCRIPTIONS, build

#: Largest number of sweep points from --from/--to/--step.
MAX_SWEEP_POINTS = 100_000


def _range(start, stop, step, flag=""):
    import numpy as np

    from ._messages import plain

    if step is None or not step > 0:
        raise UsageError(f"--step{flag}: {plain(step)} is not allowed; it must be a number > 0")
    if stop < start:
        raise UsageError(
            f"--from{flag}/--to{flag}: {plain(start)} to {plain(stop)} is not an increasing range"
        )
    span = (stop - start) / step + 1e-9
    if not math.isfinite(span) or span + 1 > MAX_SWEEP_POINTS:
        count = "too many" if not math.isfinite(span) else str(math.floor(span) + 1)
        raise UsageError(
            f"--step{flag}: {count} points from --from{flag} to --to{flag}; at most {MAX_SWEEP_POINTS}"
        )
    return start + step * np.arange(math.floor(span) + 1)


def _check_outputs(args) -> None:
    from ..analysis.io import FORMATS, sidecar_path

    if args.overwrite and args.save is None:
        raise UsageError("--overwrite: applies to --save FILE only")
    if args.save is not None:
        path = check_file(args.save, "--save", FORMATS, replace=args.overwrite)
        definition = sidecar_path(path)
        if path.suffix.lower() == ".csv" and definition.is_dir():
            raise UsageError(f"--save: {args.save!r}: its definition file {str(definition)!r} is a folder")
        if args.save.lower().endswith(".parquet"):
            try:
                import pyarrow  # noqa: F401
            except ImportError:
                raise UsageError('--save: Parquet needs pyarrow: pip install "ringwing[parquet]"') from None
    if args.checkpoint is not None:
        check_folder(args.checkpoint, "--checkpoint")


def _common(args):
    """Check every flag and output of a study; return (flight, uncertainties, batch keywords)."""
    from ..parameters import default_uncertainties

    check_flight_flags(args)
    _check_outputs(args)
    aero = aero_from(args)
    check_model(args.ring, aero)
    check_integration(args)
    disc = disc_from(args)
    uncertainties = default_uncertainties(
        None if disc is None else disc.body(), aero if isinstance(aero, str) else "k-omega-sst"
    )
    for name, value in args.uncertainty:
        uncertainties[name] = value
    if args.only:
        missing = [n for n in args.only if n not in uncertainties]
        if missing:
            raise UsageError(
                f"--only: {', '.join(missing)} has no uncertainty; known: {', '.join(uncertainties)}"
            )
        for name, value in args.uncertainty:  # a flag that changes nothing is an error
            if name not in args.only:
                raise UsageError(
                    f"--uncertainty: {name}={value:g} is left out by --only {' '.join(args.only)}; "
                    f"add --only {name}, or drop it"
                )
        uncertainties = {n: uncertainties[n] for n in args.only}
    flight = {
        "ring": disc or ring_with_terms(args, args.ring), "launch": launch_from(args),
        # a disc flies its own model unless --aero says otherwise (and the study file names it)
        "aero": disc.aero if disc is not None and args.aero is None and args.aero_table is None else aero,
        "env": env_from(args), "method": args.method,
    }  # fmt: skip
    if args.body is not None and not _is_solver(aero):
        raise UsageError(
            f"--body: {args.body} applies only with --aero solver (a body that follows the ring's geometry)"
        )
    batch = {
        "scheduler": args.scheduler,
        "checkpoint": args.checkpoint,
        "chunk_size": args.chunk_size,
        "progress": study_bar(args.progress),
        **integration(args),
    }
    if args.body is not None:
        batch["body"] = args.body
    return flight, uncertainties, batch


def _run(study, batch: dict, **kwargs):
    """Run a study function: the compile notice, one progress bar, and refusals for want of landings."""
    bar = batch["progress"]
    with compile_notice(), bar if isinstance(bar, StudyBar) else contextlib.nullcontext():
        try:
            return study(**kwargs, **batch)
        except ValueError as exc:
            refusal = refused_for_landings(exc)
            if refusal is None:
                raise
            raise refusal from None


def _is_solver(aero) -> bool:
    from ..aero.registry import SOLVED

    return isinstance(aero, str) and aero.strip().lower() in SOLVED


def _model_notes(aero, batch: dict) -> tuple:
    """The modelling assumptions a study flown with ``aero`` prints (``--aero solver``: the geometry's)."""
    if _is_solver(aero):
        from ..aero.geometry_family import study_notes

        return study_notes(batch.get("body"))
    return ()


def _definition(kind, args, flight, uncertainties, **extra):
    from ..aero.geometry_family import table_source
    from ..aero.registry import versioned_name
    from ..analysis.io import study_definition
    from ..flight import resolve_aero, resolve_ring

    ring_obj, body = resolve_ring(flight["ring"])
    extra.setdefault("aero_source", table_source(resolve_aero(flight["aero"], ring_obj)))
    return study_definition(
        kind,
        argv=list(getattr(args, "argv", [])),
        ring=ring_obj or body,  # its dimensions, not only a preset name
        launch=flight["launch"],
        # the air it was flown in (its wind), so that the file says so
        env=flight["env"] if flight["env"] is not None else _still_air(),
        # the versioned table name, so that the file says which table version it was flown with
        aero=versioned_name(flight["aero"]) if isinstance(flight["aero"], str) else flight["aero"].name,
        method=flight["method"],
        uncertainties=uncertainties,
        **extra,
    )


def _still_air():
    from ..launch import Environment

    return Environment()


def _save(table, path, study) -> None:
    """``--save``: the study file, or, when the disk refuses it, the table kept elsewhere and said where.

    A full disk or a folder without permission names the file asked for; the flights just
    computed are not lost with it: the table goes to the system's temporary folder (with its
    definition beside it) and the message says where.  Only if that fails too are they lost.
    """
    import tempfile

    from ..analysis.io import save_table

    try:
        save_table(table, path, study)
    except OSError as exc:
        why = exc.strerror or str(exc)
        flights = f"the table of {len(table)} rows"
        rescue = Path(tempfile.mkdtemp(prefix="ringwing-rescue-")) / Path(path).with_suffix(".csv").name
        try:
            save_table(table, rescue, study)
        except OSError:
            kept = f"{flights} could not be kept anywhere (--checkpoint DIR keeps finished chunks)"
        else:
            kept = f"{flights} is kept in {rescue} (move it where there is room)"
        raise OSError(exc.errno, f"{why}; {kept}", str(path)) from exc


def _emit(args, payload: dict, text: str, table=None, study=None, code: int = 0, notes=()) -> int:
    """Save the table, print the text (with a ``note:`` line per modelling assumption) or the JSON."""
    if args.save is not None and table is not None:
        _save(table, args.save, study)
    if notes:
        payload = {**payload, "notes": list(notes)}
        text = "\n".join([text, *(f"note: {note}" for note in notes)])
    print(json.dumps(payload, allow_nan=False, default=float) if args.json else text)
    return code


def _fmt(value, digits=3):
    return "-" if value is None or (isinstance(value, float) and math.isnan(value)) else f"{value:.{digits}f}"


def cmd_corridor(args) -> int:
    from ..analysis.uncertainty import corridor

    flight, uncertainties, batch = _common(args)
    if args.output_dt is not None and args.save is None and args.output_dt > 0:
        # the summary comes from the flights' own landings; only the saved trajectories are sampled
        # (a step <= 0 is refused as such by the corridor, first)
        raise UsageError("--output-dt: applies to the trajectories of --save FILE only")
    output_dt = CORRIDOR_OUTPUT_DT_S if args.output_dt is None else args.output_dt
    result = _run(corridor, batch, **flight, uncertainties=uncertainties, output_dt=output_dt)
    code = report(*census(result.batch))
    lines = [f"uncertainty corridor (paper's appendix method), {len(uncertainties)} uncertain parameters"]
    lines.append(f"{'output':16s}{'nominal':>10s}{'lower':>10s}{'upper':>10s}")
    for name, (value, lo, hi) in result.summary.items():
        lines.append(f"{name:16s}{value:10.3f}{lo:10.3f}{hi:10.3f}")
    table = result.nominal.copy()
    for column in result.nominal.columns:
        if column != "t_s":
            table[f"{column}_lo"] = result.lower[column]
            table[f"{column}_hi"] = result.upper[column]
    study = _definition("corridor", args, flight, uncertainties, output_dt=output_dt)
    notes = _model_notes(flight["aero"], batch)
    return _emit(args, result.to_dict(), "\n".join(lines), table, study, code, notes)


def cmd_montecarlo(args) -> int:
    from ..analysis.uncertainty import draws_for_percentile, monte_carlo

    flight, uncertainties, batch = _common(args)
    result = _run(
        monte_carlo, batch, **flight, n=args.n, seed=args.seed, uncertainties=uncertainties,
        distribution=args.distribution,
    )  # fmt: skip
    code = report(*census(result.batch))
    lines = [f"Monte Carlo: {result.n} flights, seed {result.seed}, {args.distribution} draws"]
    lines.append(f"{'output':16s}{'mean':>10s}{'std':>9s}{'p05':>10s}{'p95':>10s}  mean 95 % CI")
    for name, s in result.stats.items():
        ci = f"[{s['mean_ci'][0]:.3f}, {s['mean_ci'][1]:.3f}]"
        p05, p95 = (f"{v:10.3f}" if v is not None else f"{'-':>10s}" for v in (s["p05"], s["p95"]))
        lines.append(f"{name:16s}{s['mean']:10.3f}{s['std']:9.3f}{p05}{p95}  {ci}")
    if result.stats and next(iter(result.stats.values()))["p05"] is None:
        lines.append(f"p05 and p95 need at least {draws_for_percentile(0.05)} landed flights (the 5 % tails)")
    e = result.ellipse
    axes = (
        f"semi-axes {e['semi_major_m']:.2f} x {e['semi_minor_m']:.2f} m at {e['angle_deg']:.1f} deg"
        if e["semi_major_m"] is not None
        else f"no semi-axes: a {e['confidence']:.0%} region needs at least {e['draws_needed']} landed flights"
    )
    lines.append(
        f"landing ellipse ({e['confidence']:.0%}): centre ({e['center_x_m']:.2f}, {e['center_y_m']:.2f}) m, "
        + axes
    )
    study = _definition(
        "montecarlo", args, flight, uncertainties, n=args.n, seed=args.seed, distribution=args.distribution
    )
    notes = _model_notes(flight["aero"], batch)
    return _emit(args, result.to_dict(), "\n".join(lines), result.samples, study, code, notes)


def _family_parameters(args) -> dict:
    """The parameters of the family of --aero's model (``--aero solver``: the geometry), or none."""
    from ..analysis.parameters import aero_parameters

    check_flight_flags(args)
    _, model = check_model(args.ring, aero_from(args))
    return aero_parameters(model)


def _check_params(args, flags) -> None:
    """Refuse a ``--param`` that is neither a flight parameter nor one of --aero's family (the geometry)."""
    from ..analysis.parameters import PARAMETERS

    for flag, name in flags:
        if name is not None and name not in PARAMETERS:
            family = _family_parameters(args)
            if name not in family:
                aero = aero_from(args)
                shown = aero if isinstance(aero, str) else getattr(aero, "name", "the table")
                extra = f"; with --aero {shown}: {', '.join(family)}" if family else ""
                hint = (
                    ""
                    if _is_solver(aero)
                    else " (--aero solver adds the geometry: diameter, chord, te_amplitude, camber)"
                )
                raise UsageError(
                    f"{flag}: {name!r} is not a parameter; allowed: {', '.join(PARAMETERS)}{extra}{hint}"
                )


def _sweep_flags(args):
    """The sweep's values; refuses flags its band would ignore."""
    _check_params(args, (("--param", args.param), ("--param2", args.param2)))
    if args.band != "montecarlo":
        for flag, value in (("-n", args.n), ("--seed", args.seed)):
            if value is not None:
                raise UsageError(
                    f"{flag}: applies to --band montecarlo only (this sweep: --band {args.band})"
                )
    if args.band == "none" and (args.uncertainty or args.only):
        raise UsageError(
            "--uncertainty/--only: --band none flies no uncertainty; give --band corridor or montecarlo"
        )
    values = _range(args.start, args.stop, args.step)
    second = {"--from2": args.start2, "--to2": args.stop2, "--step2": args.step2}
    if args.param2 is None:
        if any(value is not None for value in second.values()):
            raise UsageError("--from2/--to2/--step2: given without --param2")
        return values, None
    missing = [flag for flag, value in second.items() if value is None]
    if missing:
        raise UsageError(f"--param2: needs {', '.join(missing)} as well")
    if args.param2 == args.param:
        raise UsageError(f"--param2: {args.param2!r} is already --param; sweep two different parameters")
    return values, _range(args.start2, args.stop2, args.step2, "2")


def cmd_sweep(args) -> int:
    from ..analysis.sweeps import sweep

    values, values2 = _sweep_flags(args)
    flight, uncertainties, batch = _common(args)
    n = 200 if args.n is None else args.n
    seed = 0 if args.seed is None else args.seed
    result = _run(
        sweep, batch, **flight, param=args.param, values=values, param2=args.param2, values2=values2,
        band=args.band, uncertainties=uncertainties, n=n, seed=seed,
    )  # fmt: skip
    code = report(*census(result.batch))
    table = result.table
    lines = [
        f"sweep of {args.param}" + (f" and {args.param2}" if args.param2 else "") + f", band: {args.band}"
    ]
    first = table.columns[0]
    # the body flown, when it follows a swept geometry (--aero solver, --body scaled)
    body = "body_mass_kg" in table and args.body != "fixed"
    header = f"{first:>12s}" + (f"{'mass g':>8s}{'com mm':>8s}" if body else "")
    lines.append(f"{header}{'distance':>10s}{'lower':>9s}{'upper':>9s}{'time':>8s}{'drift':>8s}")
    for _, row in table.iterrows():
        distance = f"{_fmt(row['distance_m'], 2):>10s}{_fmt(row['distance_lo_m'], 2):>9s}"
        distance += f"{_fmt(row['distance_hi_m'], 2):>9s}"
        shown = f"{row[first]:12.4f}" if result.family else f"{row[first]:12.3f}"
        if body:
            shown += f"{_fmt(row['body_mass_kg'] * 1e3, 2):>8s}{_fmt(row['body_com_m'] * 1e3, 2):>8s}"
        lines.append(f"{shown}{distance}{_fmt(row['time_aloft_s'], 2):>8s}{_fmt(row['drift_m'], 2):>8s}")
    payload = {"param": args.param, "param2": args.param2, "band": args.band, "points": result.points()}
    study = _definition(
        "sweep", args, flight, uncertainties, param=args.param, values=values, param2=args.param2,
        values2=values2, band=args.band, n=n, seed=seed,
    )  # fmt: skip
    return _emit(args, payload, "\n".join(lines), table, study, code, _model_notes(flight["aero"], batch))


def cmd_optimize(args) -> int:
    import numpy as np

    from ..analysis.optimum import optimize

    _check_params(args, (("--param", args.param),))
    bounds = None
    if args.start is not None or args.stop is not None:
        if args.start is None or args.stop is None:
            raise UsageError("--from/--to: give both bounds or neither")
        bounds = (args.start, args.stop)
    flight, uncertainties, batch = _common(args)
    objective = "distance_m" if args.objective == "distance" else "time_aloft_s"
    result = _run(
        optimize, batch, **flight, param=args.param, bounds=bounds, objective=objective,
        uncertainties=uncertainties, fraction=args.fraction,
    )  # fmt: skip
    grid = result.curve[objective].to_numpy()
    # the optimum's search marks a grid flight that did not land with -inf; their reasons are not kept
    landed = int(np.isfinite(grid).sum())
    code = report(grid.size, landed, Counter(), unit="flights of the search grid")
    if not math.isfinite(result.value):
        raise NoLanding("the flight at the optimum did not land; the study has no result")
    unit = "m" if objective == "distance_m" else "s"
    digits = 5 if result.unit == "m" else 3  # a geometry in metres: to 0.01 mm
    text = (
        f"best {args.param}: {result.best:.{digits}f} (from {result.best_lo:.{digits}f} to "
        f"{result.best_hi:.{digits}f}) "
        f"giving {objective} = {result.value:.3f} {unit}\n"
        f"operating interval ({result.fraction:.0%} of the maximum): "
        f"{result.interval[0]:.{digits - 1}f} to {result.interval[1]:.{digits - 1}f} {result.unit}"
    )
    if result.at_bound:
        text += "\nwarning: the maximum lies at a search bound; widen --from/--to"
    study = _definition(
        "optimize", args, flight, uncertainties, param=args.param, bounds=bounds, objective=objective,
        fraction=args.fraction,
    )  # fmt: skip
    return _emit(args, result.to_dict(), text, result.curve, study, code, _model_notes(flight["aero"], batch))


def cmd_sensitivity(args) -> int:
    from ..analysis.sensitivity import sobol_indices

    flight, uncertainties, batch = _common(args)
    result = _run(
        sobol_indices, batch, **flight, uncertainties=uncertainties, n_base=args.n_base, seed=args.seed,
        distribution=args.distribution,
    )  # fmt: skip
    lines = [f"Sobol indices, {result.n_flights} flights (seed {result.seed})"]
    lines.append(f"{'output':14s}{'parameter':>11s}{'S1':>8s}{'ST':>8s}{'ST conf':>9s}")
    for _, row in result.indices.iterrows():
        lines.append(
            f"{row['output']:14s}{row['parameter']:>11s}{row['S1']:8.3f}{row['ST']:8.3f}{row['ST_conf']:9.3f}"
        )
    for output, name in result.to_dict()["most_sensitive"].items():
        lines.append(f"most sensitive for {output}: {name}")
    study = _definition(
        "sensitivity", args, flight, uncertainties, n_base=args.n_base, seed=args.seed,
        distribution=args.distribution,
    )  # fmt: skip
    notes = _model_notes(flight["aero"], batch)
    return _emit(args, result.to_dict(), "\n".join(lines), result.indices, study, notes=notes)


COMMANDS = {
    "corridor": cmd_corridor,
    "montecarlo": cmd_montecarlo,
    "sweep": cmd_sweep,
    "optimize": cmd_optimize,
    "sensitivity": cmd_sensitivity,
}

__all__ = ["COMMANDS", "DESCRIPTIONS", "build"]
