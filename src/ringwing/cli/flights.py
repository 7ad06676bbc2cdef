"""Flight commands of ``ringwing``: simulate, demo, launches, models.

``simulate`` flies one launch, ``demo`` the paper's launch 1 with both
turbulence models, ``launches`` the paper's measured launches, and
``models`` lists what can be flown.  Every input and output path is
checked before the first flight; the files of a flight are written whole or
not at all, and an existing file that is replaced is named on standard
error.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

from .._io import json_text
from ._notice import compile_notice
from ._options import (
    LAUNCH1,
    LAUNCH1_MEASURED,
    add_flight_options,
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
from ._outputs import CSV_FORMATS, check_file, check_folder, figure_suffixes, note_replaced
from ._parser import UsageError

TURBULENCE_MODELS = ("k-omega-sst", "transition-sst")
DEFAULT_DEMO_FOLDER = "ringwing-demo"
#: One line per command, for ``ringwing --help`` and the command's own help.
DESCRIPTIONS = {
    "simulate": "fly one launch and print its summary (distance, time aloft, drift, torque flips, phases)",
    "demo": "the paper's launch 1 with both turbulence models, beside the measured flight, with a figure",
    "launches": "the paper's measured launches, measured beside simulated",
    "models": "list the ring presets and the aerodynamic models",
}


def build(sub) -> None:
    """Add the flight subcommands to ``sub`` (an argparse subparsers object)."""
    sim = sub.add_parser("simulate", description=DESCRIPTIONS["simulate"] + ".")
    add_flight_options(sim)
    out = sim.add_argument_group("output")
    out.add_argument("--json", action="store_true", help="print the summary as one JSON object")
    out.add_argument(
        "--csv", metavar="FILE",
        help="write the trajectory table, FILE.csv (an existing file is replaced, and named on stderr)",
    )  # fmt: skip
    out.add_argument(
        "--plot", metavar="FILE",
        help="write the xz, xy and AoA plots; the suffix gives the format (.png, .pdf, .svg, ...; "
        "an existing file is replaced, and named on stderr)",
    )  # fmt: skip

    demo = sub.add_parser("demo", description=DESCRIPTIONS["demo"] + ".")
    demo.add_argument(
        "--out", default=DEFAULT_DEMO_FOLDER, metavar="DIR",
        help=f"folder of the CSV files and the figure, made if missing (default: ./{DEFAULT_DEMO_FOLDER})",
    )  # fmt: skip
    demo.add_argument(
        "--disc", action="store_true",
        help="a frisbee instead: FrisPy's Ultrastar with Hummel's model, a right-handed backhand at "
        "14 m/s, in still air and in a 3 m/s crosswind from the left (docs/discs.md)",
    )  # fmt: skip

    launches = sub.add_parser("launches", description=DESCRIPTIONS["launches"] + ".")
    launches.add_argument(
        "--aero", default="k-omega-sst", metavar="MODEL",
        help="aerodynamic model, as for simulate --aero (default: k-omega-sst)",
    )  # fmt: skip
    launches.add_argument(
        "--file", metavar="FILE",
        help="a launches CSV in the shipped format (default: the paper's, ringwing/data/launches.csv)",
    )  # fmt: skip
    launches.add_argument("--json", action="store_true", help="print the table as JSON")

    sub.add_parser("models", description=DESCRIPTIONS["models"] + ".")


def _format_summary(summary: dict) -> str:
    run = f"{summary['method']}, {summary['steps']} steps, {summary['termination']}"
    lines = [f"aerodynamics     {summary['aero']}  ({run})"]
    if summary["termination"] == "landed":
        lines += [
            f"distance         {summary['distance_m']:8.3f} m",
            f"time aloft       {summary['time_aloft_s']:8.3f} s",
            f"max height       {summary['max_height_m']:8.3f} m",
            f"drift at landing {summary['drift_m']:8.3f} m   (positive = left, negative = right)",
            f"largest drift    {summary['max_drift_left_m']:8.3f} m left, "
            f"{summary['max_drift_right_m']:.3f} m right",
            f"landing point    x = {summary['landing_x_m']:.3f} m, y = {summary['landing_y_m']:.3f} m",
            f"landing spin     {summary['landing_spin_hz']:8.2f} Hz",
        ]
    else:
        lines.append(
            f"did not land     stopped at t = {summary['end_t_s']:.3f} s, x = {summary['end_x_m']:.2f} m, "
            f"z = {summary['end_z_m']:.2f} m"
        )
    phases = summary["phases"]
    if phases["equilibrium_start_s"] is not None:
        end = phases["second_drop_start_s"]
        lines.append(
            f"phases           first {phases['first_phase']} until {phases['first_drop_end_s']:.3f} s, "
            f"equilibrium AoA {phases['equilibrium_aoa_deg']:.2f} deg"
            + (f", second drop from {end:.3f} s" if end is not None else ", no second drop")
        )
    for flip in summary["torque_flips"]:
        where = f"x = {flip['x_m']:.2f} m, AoA {flip['aoa_deg']:.2f} deg"
        lines.append(f"torque flip      t = {flip['t_s']:.3f} s at {where}")
    return "\n".join(lines)


def _write_csv(flight, path: Path) -> None:
    from .._io import atomic_path

    with atomic_path(path) as tmp:
        flight.to_csv(tmp)


def cmd_simulate(args) -> int:
    from ..flight import simulate

    check_flight_flags(args)
    csv = check_file(args.csv, "--csv", CSV_FORMATS, replace=True) if args.csv is not None else None
    plot = check_file(args.plot, "--plot", figure_suffixes(), replace=True) if args.plot is not None else None
    aero = aero_from(args)
    ring, _ = check_model(args.ring, aero)
    ring = disc_from(args) or ring_with_terms(args, ring)
    check_integration(args)
    launch = launch_from(args)
    env = env_from(args)
    with compile_notice():
        flight = simulate(ring, launch, aero=aero, env=env, method=args.method, **integration(args))
        summary = flight.summary()
    replaced = [p for p in (csv, plot) if p is not None and p.exists()]
    if csv is not None:
        _write_csv(flight, csv)
    if plot is not None:
        from ..plotting import plot_trajectories

        plot_trajectories(flight, plot)
    note_replaced(replaced)
    print(json.dumps(summary, allow_nan=False) if args.json else _format_summary(summary))
    if not flight.landed:
        print(
            f"ringwing: the flight did not land ({flight.termination} at t = {flight.t[-1]:.3f} s)",
            file=sys.stderr,
        )
        return 1
    return 0


#: The frisbee of ``demo --disc``: a flat right-handed backhand (docs/discs.md's example).
DISC_DEMO = {"speed": 14.0, "angle_deg": 5.0, "spin_hz": 10.0, "height": 1.0, "aoa_deg": 5.0}
#: Its crosswind, m/s, from the thrower's left (blowing towards -y, direction -90 deg).
DISC_DEMO_WIND = 3.0


def _demo_files(out, names: list[str]) -> tuple[list, list]:
    """The demo's file set in ``out``, checked before any flight; and those that exist."""
    files = [out / name for name in names]
    if out.exists():  # before any flight: no file of the set is a folder or unwritable
        for path in files:
            check_file(str(path), "--out", (path.suffix,), replace=True)
    return files, [p for p in files if p.exists()]


def _demo_written(out, replaced: list, files: list) -> None:
    """The demo's last lines: the files it replaced (on stderr) and the ones it wrote."""
    if replaced:
        print(f"ringwing: replaced {len(replaced)} existing files in {out}", file=sys.stderr)
    print(f"wrote {', '.join(str(f) for f in files[:-1])} and {files[-1]}")


def _demo_disc(out) -> int:
    from .._io import written_together
    from ..disc import Disc
    from ..flight import simulate
    from ..launch import Environment, Launch
    from ..plotting import plot_trajectories
    from ..wind import Wind

    (still_csv, windy_csv, png), replaced = _demo_files(
        out, ["disc_still.csv", "disc_crosswind.csv", "disc.png"]
    )
    disc, launch = Disc.ultrastar(), Launch(**DISC_DEMO)
    print(
        "ringwing demo --disc: FrisPy's Ultrastar (175 g, Hummel's model), a right-handed backhand at "
        f"{DISC_DEMO['speed']:g} m/s, {DISC_DEMO['angle_deg']:g} deg, {DISC_DEMO['spin_hz']:g} Hz, "
        f"{DISC_DEMO['aoa_deg']:g} deg angle of attack"
    )
    print(f"{'':26s}{'distance [m]':>14s}{'time aloft [s]':>16s}{'drift [m]':>11s}")
    crosswind = Environment(wind=Wind.uniform(DISC_DEMO_WIND, direction_deg=-90.0))
    flights = {}
    with compile_notice(), written_together():
        for label, env, path in (
            ("still air", None, still_csv),
            (f"{DISC_DEMO_WIND:g} m/s crosswind", crosswind, windy_csv),
        ):
            flight = simulate(disc, launch, env=env)
            summary = flight.summary()
            flights[label] = flight
            out.mkdir(parents=True, exist_ok=True)
            _write_csv(flight, path)
            print(
                f"{label:26s}{summary['distance_m']:14.2f}{summary['time_aloft_s']:16.2f}{summary['drift_m']:11.2f}"
            )
        plot_trajectories(flights, png, title="A frisbee throw in still air and in a crosswind from the left")
    _demo_written(out, replaced, [still_csv, windy_csv, png])
    return 0


def cmd_demo(args) -> int:
    from .._io import written_together
    from ..flight import simulate
    from ..launch import Launch
    from ..plotting import plot_trajectories

    out = check_folder(args.out, "--out")
    if args.disc:
        return _demo_disc(out)
    launch = Launch(
        speed=LAUNCH1["speed"], angle_deg=LAUNCH1["angle"], spin_hz=LAUNCH1["spin"], height=LAUNCH1["height"]
    )
    print("ringwing demo: the paper's launch 1, painted X-Zylo, 15.94 m/s, 11.77 deg, 18.5 Hz, tip at 1.40 m")
    print(f"{'':16s}{'distance [m]':>14s}{'time aloft [s]':>16s}{'drift [m]':>11s}{'torque flips':>14s}")
    print(f"{'measured':16s}{LAUNCH1_MEASURED['distance_m']:14.2f}{LAUNCH1_MEASURED['time_aloft_s']:16.2f}")
    (*files, png), replaced = _demo_files(
        out, [*(f"launch1_{m}.csv" for m in TURBULENCE_MODELS), "launch1.png"]
    )
    flights = {}
    # the demo's files as one set: all written, or none (an interrupt or a full disk keeps the old)
    with compile_notice(), written_together():
        for model, path in zip(TURBULENCE_MODELS, files, strict=True):
            flight = simulate("xzylo-painted", launch, aero=model)
            summary = flight.summary()
            flights[model] = flight
            out.mkdir(parents=True, exist_ok=True)
            _write_csv(flight, path)
            print(
                f"{model:16s}{summary['distance_m']:14.2f}{summary['time_aloft_s']:16.2f}"
                f"{summary['drift_m']:11.2f}{len(summary['torque_flips']):14d}"
            )
        plot_trajectories(
            flights, png, measured=LAUNCH1_MEASURED, title="Launch 1 of the paper, both turbulence models"
        )
    _demo_written(out, replaced, [*files, png])
    return 0


def launches_table(aero: str = "k-omega-sst", path=None) -> list[dict]:
    """Each measured launch flown with ``aero``: measured vs simulated distance and time aloft."""
    from ..experiment import load_launches
    from ..flight import simulate

    rows = []
    measured_launches = load_launches(path)
    with compile_notice():
        for measured in measured_launches:
            summary = simulate(measured.ring, measured.launch(), aero=aero).summary()
            rows.append(
                {
                    "launch": "/".join(measured.names),
                    "speed_m_s": measured.speed_m_s,
                    "angle_deg": measured.angle_deg,
                    "spin_hz": measured.spin_hz,
                    "distance_measured_m": measured.distance_m,
                    "distance_simulated_m": summary["distance_m"],
                    "distance_error_pct": 100
                    * (summary["distance_m"] - measured.distance_m)
                    / measured.distance_m,
                    "time_measured_s": measured.time_aloft_s,
                    "time_simulated_s": summary["time_aloft_s"],
                    "time_error_pct": 100
                    * (summary["time_aloft_s"] - measured.time_aloft_s)
                    / measured.time_aloft_s,
                }
            )
    return rows


def cmd_launches(args) -> int:
    from ..aero.registry import versioned_name

    if args.file is not None and not Path(args.file).is_file():
        what = "is a folder" if Path(args.file).is_dir() else "does not exist"
        raise UsageError(f"--file: {args.file!r} {what}; give a launches CSV file")
    check_model("xzylo-painted", args.aero)  # the launches' ring: a bad model name fails before any flight
    rows = launches_table(args.aero, args.file)
    if args.json:
        print(json_text(rows))
        return 0
    print(
        f"measured launches of the paper flown with {versioned_name(args.aero)} "
        "(painted ring, tip released at 1.40 m)"
    )
    header = (
        f"{'launch':12s}{'v [m/s]':>8s}{'angle':>7s}{'spin':>6s}"
        f"{'dist meas':>11s}{'dist sim':>10s}{'err %':>8s}{'t meas':>8s}{'t sim':>7s}{'err %':>8s}"
    )
    print(header)
    for r in rows:
        print(
            f"{r['launch']:12s}{r['speed_m_s']:8.2f}{r['angle_deg']:7.2f}{r['spin_hz']:6.1f}"
            f"{r['distance_measured_m']:11.1f}{r['distance_simulated_m']:10.2f}{r['distance_error_pct']:8.1f}"
            f"{r['time_measured_s']:8.2f}{r['time_simulated_s']:7.2f}{r['time_error_pct']:8.1f}"
        )
    return 0


def cmd_models(args) -> int:
    from ..aero import available_models
    from ..aero.registry import SOLVED
    from ..bodies import Ring

    print("ring presets:        " + ", ".join(Ring.preset_names()))
    print("aerodynamic models:  " + ", ".join(available_models()) + ", none")
    solved = ", ".join(SOLVED)
    print(f"solved for the ring: {solved} (its geometry solved by the vortex lattice; docs/solver.md)")
    return 0


COMMANDS = {"simulate": cmd_simulate, "demo": cmd_demo, "launches": cmd_launches, "models": cmd_models}

__all__ = ["COMMANDS", "DESCRIPTIONS", "build", "launches_table"]
