"""Aerodynamics commands of ``ringwing``: the ``aero`` group, ``aero solve`` (issue 11, part B).

``ringwing aero solve --diameter D --chord L [--te-waves K --te-amplitude H] [--camber C]
[--speed V] [--out TABLE.csv] [--json]`` solves a ring's vortex lattice
(:func:`ringwing.aero.solve_ring`), prints its small-angle figures and writes the flyable table
(0-90 deg, docs/solver.md) that ``ringwing simulate --aero-table TABLE.csv`` flies.  The output
path is checked before the solve and written atomically; bad input is one line, exit code 2.
"""

from __future__ import annotations

import argparse
import json

from ..errors import InputError
from ._outputs import CSV_FORMATS, check_file, note_replaced
from ._parser import UsageError, number, whole

DESCRIPTIONS = {
    "aero solve": "a ring's aerodynamics from its geometry (vortex lattice): figures and a flyable table",
}
#: solve_ring's argument -> its flag, for the messages of a refused geometry.
FLAGS = {
    "diameter": "--diameter",
    "chord": "--chord",
    "te_waves": "--te-waves",
    "te_amplitude": "--te-amplitude",
    "camber": "--camber",
    "camber_position": "--camber-position",
    "speed": "--speed",
    "friction": "--friction",
    "panels": "--panels",
}
#: What every solve assumes, printed as notes (``notes`` in --json).
NOTES = (
    "thin wall (thickness ignored), non-spinning ring, potential flow with a rigid wake along the axis",
    "skin friction of a flat plate at the Reynolds number of --speed, the same at every angle and speed",
    "above 10 deg the table is a model: separated branch and COP from the X-Zylo v2 tables' assumptions",
)


def _panels(text: str) -> tuple[int, int]:
    parts = text.split(",")
    try:
        values = tuple(whole(p) for p in parts)
    except argparse.ArgumentTypeError:
        values = ()
    if len(parts) != 2 or len(values) != 2:
        raise argparse.ArgumentTypeError(f"{text!r} must be N_CIRC,N_CHORD (two whole numbers)")
    return values


def build(sub) -> None:
    """Add the ``aero`` group and its ``solve`` subcommand to ``sub`` (an argparse subparsers object)."""
    from ..aero.solver import CORRELATIONS

    group = sub.add_parser("aero", description="aerodynamics commands: " + DESCRIPTIONS["aero solve"] + ".")
    inner = group.add_subparsers(dest="aero_command", metavar="SUBCOMMAND", parser_class=type(group),
                                 title="subcommands")  # fmt: skip
    solve = inner.add_parser("solve", description=DESCRIPTIONS["aero solve"] + " (docs/solver.md).")
    geometry = solve.add_argument_group("geometry")
    geometry.add_argument(
        "--diameter",
        type=number("m"),
        required=True,
        metavar="M",
        help="ring diameter d, m (the X-Zylo: 0.097)",
    )
    geometry.add_argument(
        "--chord", type=number("m"), required=True, metavar="M", help="mean chord l, m (the X-Zylo: 0.0545)"
    )
    geometry.add_argument(
        "--te-waves",
        type=whole,
        default=0,
        metavar="K",
        help="sinusoidal trailing-edge waves (the X-Zylo: 5; default: 0, a straight edge)",
    )
    geometry.add_argument(
        "--te-amplitude",
        type=number("m"),
        default=0.0,
        metavar="M",
        help="crest-to-trough height of the waves, m (the X-Zylo: 0.013; default: 0)",
    )
    geometry.add_argument(
        "--camber",
        type=number(),
        default=0.0,
        metavar="C",
        help="maximum camber, fraction of the chord, + outwards (default: 0)",
    )
    geometry.add_argument(
        "--camber-position",
        type=number(),
        default=None,
        metavar="P",
        help="chord position of the maximum camber, 0 < P < 1 (with --camber; default: 0.5)",
    )
    flow = solve.add_argument_group("flow and mesh")
    flow.add_argument(
        "--speed",
        type=number("m/s"),
        default=17.35,
        metavar="M/S",
        help="airspeed of the skin friction's Reynolds number, m/s (default: 17.35, the paper's CFD inflow)",
    )
    flow.add_argument(
        "--friction",
        choices=CORRELATIONS,
        default="laminar",
        help="skin-friction correlation (default: laminar)",
    )
    flow.add_argument(
        "--panels",
        type=_panels,
        default=None,
        metavar="N_CIRC,N_CHORD",
        help="lattice panels around and along the chord (default: 80,8; more chordwise "
        "panels for long rings)",
    )
    out = solve.add_argument_group("output")
    out.add_argument(
        "--out",
        metavar="TABLE.csv",
        help="write the table (0-90 deg) for simulate --aero-table (an existing file is "
        "replaced, and named on stderr)",
    )
    out.add_argument("--json", action="store_true", help="print the figures as one JSON object")


def _solve(args):
    from ..aero import solve_ring

    if args.camber_position is not None and args.camber == 0.0:
        # a flag that changes nothing is an error, as elsewhere
        raise UsageError("--camber-position: applies only with --camber (the mean line of a cambered wall)")
    if args.camber_position is None:
        args.camber_position = 0.5
    try:
        return solve_ring(
            args.diameter, args.chord, te_waves=args.te_waves, te_amplitude=args.te_amplitude,
            camber=args.camber, camber_position=args.camber_position, speed=args.speed,
            friction=args.friction, panels=args.panels,
        )  # fmt: skip
    except InputError as exc:  # the solver's field, named by its flag
        raise UsageError(exc.words(FLAGS.get(exc.field))) from None


def cmd_solve(args) -> int:
    """``ringwing aero solve``."""
    from .._io import atomic_path

    path = check_file(args.out, "--out", CSV_FORMATS, replace=True) if args.out is not None else None
    existed = path is not None and path.exists()
    solution = _solve(args)
    table = solution.table()
    if path is not None:
        with atomic_path(path) as tmp:
            table.save(tmp)
        note_replaced([path] if existed else [])
        # the digest of the table as written (10 digits): the one a study flying the file records
        from ..aero.table import AeroTable

        digest = AeroTable.load(path).data_digest()
    else:
        digest = table.data_digest()
    figures = solution.summary()
    if args.json:
        payload = {
            **figures,
            "geometry": {
                "diameter_m": args.diameter,
                "chord_m": args.chord,
                "te_waves": args.te_waves,
                "te_amplitude_m": args.te_amplitude,
                "camber": args.camber,
                "camber_position": args.camber_position,
            },
            "friction": args.friction,
            "speed_m_s": args.speed,
            "table": None if path is None else str(path),
            "table_digest": digest,
            "notes": list(NOTES),
        }
        print(json.dumps(payload, allow_nan=False, default=float))
        return 0
    n_circ, n_chord = figures["panels"]
    lines = [
        f"ring d = {args.diameter:g} m, mean chord l = {args.chord:g} m "
        f"(l/d = {args.chord / args.diameter:.4g}), "
        f"{args.te_waves} trailing-edge waves of {args.te_amplitude:g} m, camber {args.camber:g}",
        f"cl_alpha_per_rad  {figures['cl_alpha_per_rad']:.4f}   lift-curve slope at small AoA, on d*l",
        f"cdi_over_cl2      {figures['cdi_over_cl2']:.5f}  induced drag / CL^2 (span efficiency "
        f"{figures['span_efficiency']:.4f})",
        f"cop_over_chord    {figures['cop_over_chord']:.4f}   centre of pressure behind the leading edge, "
        "fraction of l",
        f"cd0               {figures['cd0']:.5f}  skin friction ({args.friction}, Re = "
        f"{figures['reynolds_number']:.4g})",
        f"panels            {n_circ} x {n_chord}",
        f"seconds           {figures['seconds']:.4f}",
    ]
    if path is not None:
        lines.append(f"table: {path} (fly it: ringwing simulate --aero-table {path})")
    lines += [f"note: {note}" for note in NOTES]
    print("\n".join(lines))
    return 0


def cmd_aero(args) -> int:
    """``ringwing aero SUBCOMMAND``."""
    if getattr(args, "aero_command", None) is None:
        raise UsageError("aero: choose a subcommand: solve (ringwing aero solve --help)")
    return {"solve": cmd_solve}[args.aero_command](args)


COMMANDS = {"aero": cmd_aero}

__all__ = ["COMMANDS", "DESCRIPTIONS", "NOTES", "build"]
