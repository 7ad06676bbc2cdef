"""The flags of the study commands of ``ringwing`` (the parser; the commands are in :mod:`.studies`).

Every study takes the flight flags of ``simulate`` (:func:`._options.add_flight_options`), the study
flags (:func:`add_study_options`: uncertainties, running and output) and its own.  The help of
``--param`` and ``--uncertainty`` lists the names a study may vary; it is made only when shown.
"""

from __future__ import annotations

import argparse

from ._options import add_flight_options
from ._parser import AppendNamed, lazy_help, number, random_seed, whole

#: The corridor's trajectory step without --output-dt (the default of analysis.corridor, which
#: the command line does not import to build its parser; tests/test_cli_flags_no_effect.py checks it).
CORRIDOR_OUTPUT_DT_S = 0.01

#: One line per command, for ``ringwing --help`` and the command's own help.
DESCRIPTIONS = {
    "corridor": "the paper's uncertainty corridor around one launch (each uncertainty at +-delta)",
    "montecarlo": "Monte Carlo flights around one launch: statistics and the landing ellipse",
    "sweep": "one parameter over a range (two on a grid), each point with its uncertainty band",
    "optimize": "the value of one parameter that maximises distance or time aloft, with its uncertainty",
    "sensitivity": "Sobol indices of distance, time aloft and drift for every uncertain parameter",
}


def _uncertainty(text: str):
    """An argparse type: ``NAME=DELTA`` with a finite number."""
    name, sep, value = text.partition("=")
    if not sep or not name.strip():
        raise argparse.ArgumentTypeError(f"{text!r} is not NAME=VALUE (for example speed=0.21)")
    try:
        return name.strip(), number()(value)
    except argparse.ArgumentTypeError as exc:
        raise argparse.ArgumentTypeError(f"{text!r}: {exc}") from None


def _parameter_names() -> str:
    from ..aero.geometry_family import GEOMETRY_PARAMETERS
    from ..analysis.parameters import PARAMETERS

    flight = ", ".join(
        f"{name} ({'a factor' if p.unit == 'x' else p.unit})" for name, p in PARAMETERS.items()
    )
    geometry = ", ".join(
        f"{name} ({unit or 'a fraction'})" for name, (_, _, unit, _) in GEOMETRY_PARAMETERS.items()
    )
    return f"{flight}; with --aero solver also the ring geometry: {geometry}"


def _uncertainty_help() -> str:
    from ..aero.reconstruction import KERNEL_PARAMETERS, SHAPE_PARAMETERS
    from ..analysis.parameters import paper_uncertainties
    from ..analysis.uncertainty import OPEN_ISSUES_TERM, TABLE_TERM
    from ._messages import plain

    defaults = ", ".join(f"{k}={plain(v)}" for k, v in paper_uncertainties("k-omega-sst").items())
    return (
        "one uncertainty: one sigma (the half width with --distribution uniform), in the unit of the "
        f"parameter (relative for the factors cl, cd, cop and shear: 0.01 = 1 %%); repeatable. NAME is "
        f"one of {_parameter_names()}, or {TABLE_TERM}=F: F (0 to 1) of the half range of every shape "
        "parameter of the shipped tables' family "
        f"({', '.join(n for n in SHAPE_PARAMETERS if n not in KERNEL_PARAMETERS)}), or "
        f"{OPEN_ISSUES_TERM}=F: the same for its open-issue dimensions ({', '.join(KERNEL_PARAMETERS)}: "
        "the Reynolds number and the spin corrections; each may also be named on its own). A family "
        "parameter (a shape parameter, or with --aero solver the geometry) "
        f"is always drawn uniformly: DELTA is its half width. Default: the paper's, {defaults}"
    ).replace("%%", "%")


def add_study_options(parser: argparse.ArgumentParser) -> None:
    """Flags shared by the study commands."""
    group = parser.add_argument_group("study")
    action = group.add_argument(
        "--uncertainty", action=AppendNamed, type=_uncertainty, default=[], metavar="NAME=DELTA"
    )
    lazy_help(action, _uncertainty_help)
    group.add_argument(
        "--only", action="append", default=[], metavar="NAME",
        help="keep only these uncertainties (repeatable; names as for --uncertainty)",
    )  # fmt: skip
    group.add_argument(
        "--body", choices=("scaled", "fixed"), default=None,
        help="with --aero solver, when the study varies the geometry (diameter, chord, te_amplitude): "
        "scaled (default) makes the body follow it, same material and wall (mass in proportion to the "
        "shell volume, centre of mass at the same fraction of the chord, inertia, wetted area and length "
        "of the new ring); fixed keeps the body of --ring (docs/solver.md)",
    )  # fmt: skip
    out = parser.add_argument_group("running and output")
    out.add_argument(
        "--scheduler", metavar="tcp://HOST:PORT",
        help='run on this dask distributed scheduler (pip install "ringwing[dask]"); default: this machine',
    )  # fmt: skip
    out.add_argument(
        "--checkpoint", metavar="DIR",
        help="keep finished chunks in this folder (made if missing); rerun the same command to resume",
    )  # fmt: skip
    out.add_argument(
        "--chunk-size", type=whole, default=2000, metavar="N", help="flights per task (default: 2000)"
    )
    out.add_argument(
        "--progress", action=argparse.BooleanOptionalAction, default=None,
        help="one progress bar on standard error (default: when standard error is a terminal)",
    )  # fmt: skip
    out.add_argument(
        "--save", metavar="FILE",
        help="write the result table with the study definition: FILE.parquet (definition in its metadata; "
        'pip install "ringwing[parquet]") or FILE.csv (definition in FILE.csv.ringwing.json)',
    )  # fmt: skip
    out.add_argument(
        "--overwrite", action="store_true", help="let --save replace an existing file (default: refuse)"
    )
    out.add_argument("--json", action="store_true", help="print one JSON object instead of the table")


def _sweep_axis(parser, suffix: str) -> None:
    second = bool(suffix)
    which = "a second parameter, on a grid with the first" if second else "the parameter to sweep"
    action = parser.add_argument(f"--param{suffix}", required=not second, metavar="NAME")
    lazy_help(action, lambda: f"{which}: {_parameter_names()}")
    unit = f"in the unit of --param{suffix}"
    parser.add_argument(
        f"--from{suffix}", dest=f"start{suffix}", type=number(), required=not second, metavar="X",
        help=f"first value, {unit}",
    )  # fmt: skip
    parser.add_argument(
        f"--to{suffix}", dest=f"stop{suffix}", type=number(), required=not second, metavar="X",
        help=f"last value (included when the steps reach it), {unit}",
    )  # fmt: skip
    parser.add_argument(
        f"--step{suffix}", type=number(), required=not second, metavar="X", help=f"step > 0, {unit}"
    )


def _optimize_bounds_help() -> str:
    from ..analysis.optimum import DEFAULT_BOUNDS

    defaults = ", ".join(f"{name} {low:g} to {high:g}" for name, (low, high) in DEFAULT_BOUNDS.items())
    return f"search interval, in the unit of --param (default: {defaults}; other parameters nominal +-50 %)"


def build(sub) -> None:
    """Add the study subcommands to ``sub`` (an argparse subparsers object)."""

    def command(name):
        parser = sub.add_parser(name, description=DESCRIPTIONS[name] + ".")
        add_flight_options(parser)
        add_study_options(parser)
        return parser.add_argument_group(name)

    cor = command("corridor")
    cor.add_argument(
        "--output-dt", type=number("s"), default=None, metavar="S",
        help=f"time step of the trajectories in the --save table, s (default: {CORRIDOR_OUTPUT_DT_S})",
    )  # fmt: skip

    mc = command("montecarlo")
    mc.add_argument("-n", type=whole, default=1000, metavar="N", help="number of flights (default: 1000)")
    mc.add_argument("--seed", type=random_seed, default=0, metavar="N", help="random seed, >= 0 (default: 0)")
    mc.add_argument(
        "--distribution", choices=("normal", "uniform"), default="normal",
        help="of every uncertain parameter (default: normal)",
    )  # fmt: skip

    sw = command("sweep")
    _sweep_axis(sw, "")
    _sweep_axis(sw, "2")
    sw.add_argument(
        "--band", choices=("corridor", "montecarlo", "none"), default="corridor",
        help="uncertainty band at each point (default: corridor)",
    )  # fmt: skip
    sw.add_argument(
        "-n", type=whole, default=None, metavar="N",
        help="with --band montecarlo: draws per point (default: 200; at least 18 for the 16-84 %% band)",
    )  # fmt: skip
    sw.add_argument(
        "--seed", type=random_seed, default=None, metavar="N",
        help="with --band montecarlo: random seed (default: 0)",
    )  # fmt: skip

    opt = command("optimize")
    action = opt.add_argument("--param", default="angle", metavar="NAME")
    lazy_help(action, lambda: f"the parameter to optimise (default: angle): {_parameter_names()}")
    lazy_help(opt.add_argument("--from", dest="start", type=number(), metavar="X"), _optimize_bounds_help)
    lazy_help(opt.add_argument("--to", dest="stop", type=number(), metavar="X"), _optimize_bounds_help)
    opt.add_argument(
        "--objective", choices=("distance", "time_aloft"), default="distance",
        help="what to maximise (default: distance)",
    )  # fmt: skip
    opt.add_argument(
        "--fraction", type=number(), default=0.9, metavar="F",
        help="operating interval: where the objective is at least F of its maximum, 0 < F < 1 (default: 0.9)",
    )  # fmt: skip

    sen = command("sensitivity")
    sen.add_argument(
        "--n-base", type=whole, default=256, metavar="N",
        help="base sample size, a power of two >= 16; flies N x (uncertain parameters + 2) flights "
        "(default: 256)",
    )  # fmt: skip
    sen.add_argument(
        "--seed", type=random_seed, default=0, metavar="N", help="scrambling seed, >= 0 (default: 0)"
    )
    sen.add_argument(
        "--distribution", choices=("normal", "uniform"), default="normal",
        help="of every uncertain parameter (default: normal)",
    )  # fmt: skip


__all__ = ["DESCRIPTIONS", "add_study_options", "build"]
