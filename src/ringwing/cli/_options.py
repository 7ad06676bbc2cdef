"""The flight flags every flying command shares (``simulate`` and the studies), and their checks.

Units on the command line: m/s, degrees, Hz, metres, seconds.  Every flag's
help names its unit and its default; the defaults of the launch are the
paper's launch 1.  A flag that would be ignored is an error
(:func:`check_flight_flags`), so that nothing typed is silently dropped.
"""

from __future__ import annotations

import argparse

from ._parser import UsageError, number

#: Paper's launch 1 (section 'Detailed Results for a single Launch'), the
#: default of every flying command and the subject of ``demo``.
LAUNCH1 = {"speed": 15.94, "angle": 11.77, "spin": 18.5, "height": 1.40}
LAUNCH1_MEASURED = {"distance_m": 38.9, "time_aloft_s": 4.33}
DEFAULT_RING = "xzylo-painted"
DEFAULT_AERO = "k-omega-sst"
#: The adaptive method first: it is the default.
ADAPTIVE_METHOD = "rk45"
FIXED_STEP_METHODS = ("euler", "ab2", "ab3", "rk4")
METHODS = (ADAPTIVE_METHOD, *FIXED_STEP_METHODS)


def add_flight_options(parser: argparse.ArgumentParser) -> None:
    """The flags of one flight: ring, model, launch and integration (``simulate`` and the studies)."""
    from .._inputs import DEFAULT_DT, DEFAULT_MAX_STEP, DEFAULT_RTOL, DEFAULT_T_MAX
    from ..aero.registry import CURRENT
    from ..bodies import Ring
    from ..launch import DEFAULT_SPIN_DIRECTION

    ring = parser.add_argument_group("ring and aerodynamics")
    ring.add_argument(
        "--ring", default=DEFAULT_RING, metavar="NAME",
        help=f"ring preset: {', '.join(Ring.preset_names())} (default: {DEFAULT_RING})",
    )  # fmt: skip
    ring.add_argument(
        "--aero", default=None, metavar="MODEL",
        help=f"aerodynamic model: {_model_names()}, or none (the parabola, no aerodynamics); "
        f"default: {DEFAULT_AERO} (its current table, {CURRENT[DEFAULT_AERO]})",
    )  # fmt: skip
    ring.add_argument(
        "--aero-table", metavar="FILE",
        help="fly your own aerodynamic table (CSV, format in docs/aero.md) instead of --aero",
    )  # fmt: skip
    ring.add_argument(
        "--extrapolate", choices=("error", "clamp"), default=None,
        help="only with --aero-table (or a --disc FILE): a table not covering 0-90 deg (a disc's -90 "
        "to 90) is an error (error, the default) or extended with its end values (clamp)",
    )  # fmt: skip
    terms = parser.add_argument_group("the ring's missing terms (sec:OpenIssues v; default 0, off)")
    terms.add_argument(
        "--magnus", type=number(), default=None, metavar="C",
        help="Magnus side-force coefficient C_M, -10 to 10: force rho S C_M r_a (omega x v)/2 "
        "(docs/physics.md)",
    )  # fmt: skip
    terms.add_argument(
        "--cop-offset", type=number("m"), default=None, metavar="M",
        help="centre of pressure off the axis along the lift direction, m (at most the ring's radius)",
    )  # fmt: skip
    terms.add_argument(
        "--cop-offset-side", type=number("m"), default=None, metavar="M",
        help="centre of pressure off the axis, normal to the plane of axis and airspeed, m",
    )  # fmt: skip
    ring.add_argument(
        "--disc", metavar="NAME|FILE", default=None,
        help="fly a flying disc instead of the ring: ultrastar (FrisPy's frisbee, Hummel's model), a "
        "shotshaper disc file (.yaml) or a ringwing disc table (.csv); it flies its own model unless --aero "
        "says otherwise (docs/discs.md)",
    )  # fmt: skip
    ring.add_argument(
        "--disc-mass", type=number("kg"), default=None, metavar="KG",
        help="the mass of a --disc FILE (shotshaper's files give none; default: 0.175, or a .csv table's "
        "mass_kg)",
    )  # fmt: skip
    launch = parser.add_argument_group("launch (default: the paper's launch 1)")
    launch.add_argument(
        "--speed", type=number("m/s"), default=LAUNCH1["speed"], metavar="M/S",
        help=f"launch speed, m/s (default: {LAUNCH1['speed']:g})",
    )  # fmt: skip
    launch.add_argument(
        "--angle", type=number("degrees"), default=LAUNCH1["angle"], metavar="DEG",
        help=f"launch angle above the horizontal, degrees, -90 to 90 (default: {LAUNCH1['angle']:g})",
    )  # fmt: skip
    launch.add_argument(
        "--spin", type=number("Hz"), default=LAUNCH1["spin"], metavar="HZ",
        help=f"spin rate, Hz (default: {LAUNCH1['spin']:g})",
    )  # fmt: skip
    launch.add_argument(
        "--height", type=number("m"), default=LAUNCH1["height"], metavar="M",
        help=f"height of the ring's tip at release, m (default: {LAUNCH1['height']:g})",
    )  # fmt: skip
    launch.add_argument(
        "--aoa", type=number("degrees"), default=0.0, metavar="DEG",
        help="initial angle of attack, degrees, -90 to 90 (default: 0)",
    )  # fmt: skip
    launch.add_argument(
        "--heading", type=number("degrees"), default=0.0, metavar="DEG",
        help="launch heading from the x axis, degrees, -180 to 180 (default: 0)",
    )  # fmt: skip
    launch.add_argument(
        "--roll", type=number("degrees"), default=0.0, metavar="DEG",
        help="roll about the velocity at release, degrees, -90 to 90, right-handed about the flight "
        "direction (a disc's right edge down; default: 0)",
    )  # fmt: skip
    launch.add_argument(
        "--aoa-rate", type=number("deg/s"), default=0.0, metavar="DEG/S",
        help="pitch rate of the axis at release, deg/s, at most the spin's: a hand throw's wobble; "
        "needs --dynamics rigid (default: 0)",
    )  # fmt: skip
    launch.add_argument(
        "--spin-direction", default=None, choices=("cw", "ccw"),
        help=f"spin direction as seen from behind (default: {DEFAULT_SPIN_DIRECTION})",
    )  # fmt: skip
    add_wind_options(parser)
    run = parser.add_argument_group("integration")
    run.add_argument(
        "--method", default=ADAPTIVE_METHOD, choices=METHODS,
        help=f"integrator: {ADAPTIVE_METHOD} (adaptive, the default) or a fixed-step method "
        f"({', '.join(FIXED_STEP_METHODS)})",
    )  # fmt: skip
    run.add_argument(
        "--dt", type=number("s"), default=None, metavar="S",
        help=f"time step of the fixed-step methods, s (default: {DEFAULT_DT:g}); not with {ADAPTIVE_METHOD}",
    )  # fmt: skip
    run.add_argument(
        "--rtol", type=number(), default=None, metavar="R",
        help=f"relative tolerance of {ADAPTIVE_METHOD}, between 1e-14 and 1 (default: {DEFAULT_RTOL:g}); "
        "not with the fixed-step methods",
    )  # fmt: skip
    run.add_argument(
        "--max-step", type=number("s"), default=None, metavar="S",
        help=f"largest {ADAPTIVE_METHOD} step, s (default: {DEFAULT_MAX_STEP:g}); "
        "not with the fixed-step methods",
    )  # fmt: skip
    run.add_argument(
        "--t-max", type=number("s"), default=None, metavar="S",
        help=f"stop a flight still in the air after this time, s (default: {DEFAULT_T_MAX:g})",
    )  # fmt: skip
    run.add_argument(
        "--dynamics", default="gyroscopic", choices=("gyroscopic", "rigid"),
        help="flight model: gyroscopic (the paper's, the angular momentum on the axis; the default) "
        "or rigid (the full rigid body: orientation quaternion, Euler's equations; docs/physics.md)",
    )  # fmt: skip


def add_wind_options(parser: argparse.ArgumentParser) -> None:
    """The wind flags (:class:`ringwing.Wind`; docs/physics.md, 'Wind'); still air without them."""
    from ..core.gusts import GUST_MODES
    from ..wind import OPEN_TERRAIN_EXPONENT, OPEN_TERRAIN_ROUGHNESS, PROFILES, STANDARD_HEIGHT

    wind = parser.add_argument_group("wind (default: still air, the paper's gym)")
    wind.add_argument(
        "--wind", type=number("m/s"), default=None, metavar="M/S",
        help="mean wind speed, m/s (at --wind-height for a profile); needs --wind-direction",
    )  # fmt: skip
    wind.add_argument(
        "--wind-direction", type=number("degrees"), default=None, metavar="DEG",
        help="direction the wind blows towards, degrees counter-clockwise from the x axis seen from "
        "above, -360 to 360: 180 is a headwind of a launch with heading 0, -90 blows to its right",
    )  # fmt: skip
    wind.add_argument(
        "--wind-profile", choices=PROFILES, default=None,
        help="how the wind changes with height: uniform (the default), log (a boundary layer over "
        "ground of --roughness) or power (--wind-exponent)",
    )  # fmt: skip
    wind.add_argument(
        "--wind-height", type=number("m"), default=None, metavar="M",
        help=f"height at which --wind is given, m, for --wind-profile log or power (default: "
        f"{STANDARD_HEIGHT:g}, the standard anemometer's)",
    )  # fmt: skip
    wind.add_argument(
        "--roughness", type=number("m"), default=None, metavar="M",
        help=f"roughness length of --wind-profile log, m (default: {OPEN_TERRAIN_ROUGHNESS:g}, open grass)",
    )  # fmt: skip
    wind.add_argument(
        "--wind-exponent", type=number(), default=None, metavar="A",
        help=f"exponent of --wind-profile power, 0 to 1 (default: 1/7 = {OPEN_TERRAIN_EXPONENT:.4f})",
    )  # fmt: skip
    wind.add_argument(
        "--gusts", type=number("m/s"), default=None, metavar="M/S",
        help="gusts: standard deviation of each horizontal component, m/s (the vertical one is half); "
        "needs --gust-length",
    )  # fmt: skip
    wind.add_argument(
        "--gust-length", type=number("m"), default=None, metavar="M",
        help="length scale of the gusts' correlation exp(-distance/L), m",
    )  # fmt: skip
    wind.add_argument(
        "--gust-seed", type=int, default=None, metavar="N",
        help=f"seed of the gust field (default: 0; {GUST_MODES} random Fourier modes); a Monte Carlo "
        "gives each flight the next seed",
    )  # fmt: skip


#: The profiles whose wind is given at a reference height.
PROFILED = ("log", "power")
#: Wind flags that only mean something with another: flag -> (attribute, what it needs, check).
_WIND_NEEDS = {
    "--wind-height": ("wind_height", "--wind-profile log or power", lambda a: a.wind_profile in PROFILED),
    "--roughness": ("roughness", "--wind-profile log", lambda a: a.wind_profile == "log"),
    "--wind-exponent": ("wind_exponent", "--wind-profile power", lambda a: a.wind_profile == "power"),
    "--wind-profile": ("wind_profile", "--wind M/S", lambda a: a.wind is not None),
    "--gust-length": ("gust_length", "--gusts M/S", lambda a: a.gusts is not None),
    "--gust-seed": ("gust_seed", "--gusts M/S", lambda a: a.gusts is not None),
}


def env_from(args):
    """The :class:`~ringwing.Environment` of the wind flags, or None for still air (the default).

    Raises
    ------
    UsageError
        A wind flag that would change nothing (``--roughness`` without ``--wind-profile log``...),
        ``--wind`` without ``--wind-direction`` (or the reverse), ``--gusts`` without
        ``--gust-length``, or a value the :class:`~ringwing.Wind` refuses (named by its flag).
    """
    for flag, (attribute, needs, given) in _WIND_NEEDS.items():
        if getattr(args, attribute, None) is not None and not given(args):
            raise UsageError(f"{flag}: applies only with {needs}; give it, or drop {flag}")
    if (args.wind is None) != (args.wind_direction is None):
        given, missing = ("--wind", "--wind-direction DEG") if args.wind is not None else (
            "--wind-direction", "--wind M/S")  # fmt: skip
        raise UsageError(
            f"{given}: needs {missing} too (the direction is where the wind blows towards, degrees "
            "counter-clockwise from the x axis seen from above: 180 is a headwind)"
        )
    if args.gusts is not None and args.gust_length is None:
        raise UsageError("--gusts: needs --gust-length M, the length scale of the gusts' correlation")
    if args.wind is None and args.gusts is None:
        return None
    from ..errors import InputError
    from ..launch import Environment
    from ..wind import Gusts, Wind

    flags = {
        "speed": "--wind", "direction_deg": "--wind-direction", "reference_height": "--wind-height",
        "roughness_length": "--roughness", "exponent": "--wind-exponent", "intensity": "--gusts",
        "length_scale": "--gust-length", "seed": "--gust-seed",
    }  # fmt: skip
    mean = {
        "speed": args.wind if args.wind is not None else 0.0,
        "direction_deg": args.wind_direction if args.wind_direction is not None else 0.0,
        "profile": args.wind_profile or "uniform",
        **({"reference_height": args.wind_height} if args.wind_height is not None else {}),
        **({"roughness_length": args.roughness} if args.roughness is not None else {}),
        **({"exponent": args.wind_exponent} if args.wind_exponent is not None else {}),
    }
    try:
        gusts = None
        if args.gusts is not None:
            gusts = Gusts(args.gusts, args.gust_length, 0 if args.gust_seed is None else args.gust_seed)
        return Environment(wind=Wind(**mean, gusts=gusts))
    except InputError as exc:
        raise UsageError(exc.words(flags.get(exc.field))) from None


def _model_names() -> str:
    from ..aero import available_models
    from ..aero.registry import SOLVED

    solved = ", ".join(SOLVED)
    solved += " (the --ring's geometry solved by the vortex lattice, docs/solver.md)"
    return f"{', '.join(available_models())}, {solved}"


def check_flight_flags(args) -> None:
    """Refuse flags the chosen method or model would ignore, naming the option that applies.

    Raises
    ------
    UsageError
        ``--dt`` with rk45, ``--rtol``/``--max-step`` with a fixed-step
        method, ``--extrapolate`` without ``--aero-table``, ``--aero`` with
        ``--aero-table``.
    """
    fixed = ", ".join(FIXED_STEP_METHODS)
    if args.method == ADAPTIVE_METHOD and args.dt is not None:
        raise UsageError(
            f"--dt: applies to the fixed-step methods (--method {fixed}); "
            f"{ADAPTIVE_METHOD} chooses its own steps: use --rtol or --max-step"
        )
    if args.method != ADAPTIVE_METHOD:
        for flag, value in (("--rtol", args.rtol), ("--max-step", args.max_step)):
            if value is not None:
                raise UsageError(
                    f"{flag}: applies to --method {ADAPTIVE_METHOD} only; "
                    f"--method {args.method} takes a fixed step: use --dt"
                )
    if args.aero_table is not None and args.aero is not None:
        raise UsageError("--aero and --aero-table: give one of them")
    disc = getattr(args, "disc", None)
    disc_file = disc is not None and disc.strip().lower() != "ultrastar"
    if args.extrapolate is not None and args.aero_table is None and not disc_file:
        raise UsageError(
            "--extrapolate: applies to --aero-table FILE only (the shipped models cover 0-90 deg)"
        )


def aero_from(args):
    """The aerodynamic model of ``--aero`` (a name) or ``--aero-table`` (a loaded table).

    A table is loaded and checked here, before any flight: a file that is
    not UTF-8 text, or a table not covering the 0-90 deg a flight needs
    without ``--extrapolate clamp``, is a :class:`UsageError` naming the file.
    """
    if args.aero_table is None:
        return DEFAULT_AERO if args.aero is None else args.aero
    from pathlib import Path

    from ..aero import load_table

    path = Path(args.aero_table)
    if not path.is_file():
        what = "is a folder" if path.is_dir() else "does not exist"
        raise UsageError(f"--aero-table: {args.aero_table!r} {what}; give a CSV table file")
    try:
        table = load_table(path, extrapolate=args.extrapolate or "error")
    except UnicodeDecodeError:
        raise UsageError(
            f"--aero-table: {args.aero_table!r} is not a UTF-8 text file; give a CSV table (docs/aero.md)"
        ) from None
    if not getattr(table, "covers_flight_range", True) and table.extrapolate != "clamp":
        degrees = table.aoa_deg
        raise UsageError(
            f"--aero-table: {args.aero_table!r} covers {degrees[0]:g} to {degrees[-1]:g} deg, but a flight "
            "needs 0 to 90 deg; extend the table or give --extrapolate clamp (constant extension)"
        )
    return table


def check_model(ring_name: str, aero):
    """Resolve ring and model as a flight would, so that a bad name fails before any flight.

    Parameters
    ----------
    ring_name : str
        ``--ring``.
    aero : str or AeroModel
        What :func:`aero_from` gave.

    Returns
    -------
    (ring, model)
        What :func:`ringwing.simulate` accepts for them.
    """
    from ..flight import resolve_aero, resolve_ring

    ring, body = resolve_ring(ring_name)
    try:
        model = resolve_aero(aero, ring)
    except UnicodeDecodeError:
        raise UsageError(
            f"--aero: {aero!r} is not a UTF-8 text file; give a model name or a CSV table"
        ) from None
    except ValueError as exc:
        text = str(exc)
        if text.startswith("name:"):  # the registry names its argument, the user typed --aero
            text = "--aero:" + text[len("name:") :]
        raise UsageError(text) from None
    return ring or body, model


def disc_from(args):
    """The :class:`~ringwing.Disc` of ``--disc`` (and ``--disc-mass``), or None without ``--disc``."""
    if args.disc is None:
        if args.disc_mass is not None:
            raise UsageError("--disc-mass: applies only with --disc FILE; give it, or drop --disc-mass")
        return None
    terms = [flag for flag in ("magnus", "cop_offset", "cop_offset_side") if getattr(args, flag) is not None]
    if terms:
        flag = "--" + terms[0].replace("_", "-")
        raise UsageError(f"{flag}: applies to a ring; a --disc has its own model")
    from pathlib import Path

    from ..disc import Disc
    from ..errors import InputError

    if args.disc.strip().lower() == "ultrastar":
        if args.disc_mass is not None:
            raise UsageError("--disc-mass: applies to a --disc FILE; the ultrastar is 175 g")
        return Disc.ultrastar()
    path = Path(args.disc)
    if not path.is_file():
        raise UsageError(
            f"--disc: {args.disc!r} is neither ultrastar nor a file; give ultrastar, a shotshaper .yaml or "
            "a ringwing disc table .csv"
        )
    try:
        if path.suffix.lower() == ".csv":  # ringwing's own disc table (docs/discs.md)
            return Disc.from_csv(path, mass=args.disc_mass, extrapolate=args.extrapolate or "error")
        mass = 0.175 if args.disc_mass is None else args.disc_mass
        return Disc.from_shotshaper(path, mass=mass, extrapolate=args.extrapolate or "error")
    except InputError as exc:
        raise UsageError(exc.words("--disc-mass" if exc.field == "mass" else "--disc")) from None


#: The missing-term flags -> the Ring field each sets.
_TERM_FLAGS = {"magnus": "magnus_coef", "cop_offset": "cop_offset", "cop_offset_side": "cop_offset_side"}


def ring_with_terms(args, ring):
    """``ring`` (a name or a Ring) with the terms of ``--magnus``, ``--cop-offset``, ``--cop-offset-side``.

    Without those flags ``ring`` itself (a preset's name stays a name, as studies record it).
    """
    given = {flag: getattr(args, flag) for flag in _TERM_FLAGS}
    changes = {_TERM_FLAGS[flag]: value for flag, value in given.items() if value is not None}
    if not changes:
        return ring
    from ..bodies import Ring
    from ..errors import InputError

    ring = Ring.preset(ring) if isinstance(ring, str) else ring
    if not isinstance(ring, Ring):
        raise UsageError("--magnus, --cop-offset: apply to a ring (--ring)")
    try:
        return ring.with_changes(**changes)
    except InputError as exc:
        flag = {field: "--" + flag.replace("_", "-") for flag, field in _TERM_FLAGS.items()}.get(exc.field)
        raise UsageError(exc.words(flag)) from None


def integration(args) -> dict:
    """Integration settings of the flight flags (only the given ones: the API fills the defaults)."""
    settings = {"dt": args.dt, "rtol": args.rtol, "max_step": args.max_step}
    if args.t_max is not None:
        settings["t_max"] = args.t_max
    if args.dynamics != "gyroscopic":  # (the gyroscopic model's calls stay as they were)
        settings["dynamics"] = args.dynamics
    return settings


def check_integration(args) -> None:
    """Check the integration settings as a flight would, before any flight."""
    from .._inputs import integration_settings

    settings = integration(args)
    settings.pop("dynamics", None)  # not an integration setting: checked with the launch
    integration_settings(args.method, **settings)


def launch_from(args):
    """The :class:`~ringwing.Launch` of the launch flags."""
    from ..launch import DEFAULT_SPIN_DIRECTION, Launch

    return Launch(
        speed=args.speed,
        angle_deg=args.angle,
        spin_hz=args.spin,
        height=args.height,
        aoa_deg=args.aoa,
        heading_deg=args.heading,
        spin_direction=args.spin_direction or DEFAULT_SPIN_DIRECTION,
        roll_deg=args.roll,
        aoa_rate_deg_s=args.aoa_rate,
    )


__all__ = [
    "LAUNCH1",
    "LAUNCH1_MEASURED",
    "add_flight_options",
    "aero_from",
    "check_flight_flags",
    "check_integration",
    "check_model",
    "disc_from",
    "env_from",
    "integration",
    "launch_from",
    "ring_with_terms",
]
