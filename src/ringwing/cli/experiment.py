"""Experiment commands of ``ringwing`` (issue 8): tracks, combine, compare, calibrate.

``tracks`` prints a tracked file's points as Tracker shows them; ``combine`` merges one launch
value measured by several cameras; ``compare`` lays observed flights (or, without files, the
paper's launch tables) beside the model; ``calibrate`` fits the default table's lift and drag
scales on the launch-angle series and validates them on the reproducibility series.  Inputs and
outputs are checked before any flight; bad input is one line and exit code 2.
"""

from __future__ import annotations

import json
import math
import sys
from pathlib import Path

from .._io import json_text
from . import predict
from ._parser import UsageError

DESCRIPTIONS = {
    "tracks": "print the tracks of a Tracker .trk/.trz, a Tracker table or a track CSV",
    "combine": "combine one launch value measured by several cameras (VALUE,STAT,SYS each)",
    "compare": "observed flights against the model: RMSE, deviations, corridors, landing, torque flips",
    "calibrate": "fit lift and drag scales on L1-L4, validate on launches 1-4 "
    "(--cross-validate: leave one out)",
    "predict": predict.DESCRIPTION,
}
#: Flight flags that ``compare`` without files would ignore: it flies the measured launches with
#: their own values and ring, at the default integration settings.
TABLE_IGNORED = (
    "--ring", "--speed", "--angle", "--spin", "--height", "--aoa", "--heading", "--spin-direction",
    "--method", "--dt", "--rtol", "--max-step", "--t-max", "--roll", "--disc", "--disc-mass", "--magnus",
    "--cop-offset", "--cop-offset-side", "--wind", "--wind-direction", "--wind-profile", "--wind-height",
    "--roughness", "--wind-exponent", "--gusts", "--gust-length", "--gust-seed", "--dynamics", "--aoa-rate",
)  # fmt: skip


def build(sub) -> None:
    """Add the experiment subcommands to ``sub`` (an argparse subparsers object)."""
    from ._options import add_flight_options
    from .figures import OBSERVED_OPTIONS_HELP

    tracks = sub.add_parser("tracks", description=DESCRIPTIONS["tracks"] + " (world coordinates, s and m).")
    tracks.add_argument("file", metavar="FILE", help="a .trk, .trz, Tracker table (text) or track CSV")
    tracks.add_argument("--track", metavar="NAME", help="only this track (default: every track)")
    tracks.add_argument(
        "--length-unit",
        choices=("m", "cm", "mm"),
        help="the length unit of a file that does not record it (Tracker tables, old .trk files, bare CSV "
        "columns); a unit contradicting the file is an error",
    )
    add_reader_options(tracks)
    tracks.add_argument(
        "--json", action="store_true", help='print {"tracks": [{name, frame, t_s, x_m, y_m}]}'
    )
    tracks.add_argument(
        "--csv",
        metavar="OUT",
        help="write the track as frame,t_s,x_m,y_m (one track: choose it with --track; an existing file is "
        "replaced, and named on stderr)",
    )

    combine = sub.add_parser(
        "combine",
        description=DESCRIPTIONS["combine"] + ": the inverse-variance weighted mean with sigma = stat + sys "
        "(the paper's rule, docs/experiment.md). A negative value needs -- before the values.",
    )
    combine.add_argument(
        "values",
        nargs="+",
        metavar="VALUE,STAT,SYS",
        help="a camera's value, statistical and systematic uncertainty, e.g. 16.15,0.03,0.30",
    )
    combine.add_argument(
        "--quadrature",
        action="store_true",
        help="add each camera's stat and sys in quadrature instead of linearly (not the paper's rule)",
    )
    combine.add_argument("--json", action="store_true", help="print value, uncertainty and weights as JSON")

    compare = sub.add_parser(
        "compare",
        description=DESCRIPTIONS["compare"] + ". Without files: every launch of the paper's tables, distance "
        "and time aloft against their measurements (only --aero or --aero-table apply then).",
    )
    compare.add_argument(
        "observed",
        nargs="*",
        metavar="OBS_FILE",
        help="observed data: a Tracker .trk/.trz, a Tracker table or a track CSV, each optionally followed "
        f"by {OBSERVED_OPTIONS_HELP} (as for ringwing figures --observed); or a CSV of launch-frame "
        "columns t_s,x_m,y_m,z_m with sigma_x_m...",
    )
    compare.add_argument(
        "--corridor",
        action=argparse_boolean(),
        default=True,
        help="also fly the paper's corridor for the fractions inside it and inside the joint margin "
        "(default: on; --no-corridor skips it)",
    )
    compare.add_argument("--json", action="store_true", help="print the metrics as one JSON object")
    add_flight_options(compare)

    calibrate = sub.add_parser(
        "calibrate",
        description=DESCRIPTIONS["calibrate"]
        + " (tab:AoAComparisonStats for the fit, tab:LaunchComparisonStats "
        "without launch 5 = L3 for the validation); the shipped result flies as "
        "--aero k-omega-sst@2-calibrated.",
    )
    calibrate.add_argument("--json", action="store_true", help="print the calibration as one JSON object")
    calibrate.add_argument(
        "--cross-validate", action="store_true",
        help="instead: leave-one-launch-out cross-validation over the 8 flights, every choice (which scales, "
        "effective and discrepancy sigmas) made again in each fold; predictive coverage (docs/experiment.md)",
    )  # fmt: skip
    predict.add_base_model(calibrate)
    predict.build(sub)


def add_reader_options(parser) -> None:
    """The track readers' choices besides ``--length-unit`` (:func:`ringwing.experiment.read_tracks`)."""
    from ._parser import number

    parser.add_argument(
        "--time-unit", choices=("s", "ms", "frames"),
        help="the time unit of a track CSV's bare t column or a Tracker table's t (Tracker writes s); "
        "frames: times from the frame column (or t counted in frames), with --frame-rate",
    )  # fmt: skip
    parser.add_argument(
        "--frame-rate", type=number("Hz"), metavar="HZ",
        help="frames per second of times in frames (--time-unit frames, or a t_frames column)",
    )  # fmt: skip
    parser.add_argument(
        "--trk-name", metavar="NAME", help="the project (.trk entry) to read from a .trz that holds several"
    )
    parser.add_argument(
        "--delimiter", metavar="CHAR",
        help="the cell delimiter of a Tracker table or track CSV: tab, comma, semicolon, space, whitespace "
        "(runs of spaces and tabs) or one character (default: found from the column line)",
    )  # fmt: skip
    parser.add_argument(
        "--extra-columns", choices=("error", "ignore"),
        help="a track CSV's columns other than frame, t, x and y: an error (default) or skipped",
    )  # fmt: skip


def reader_options(args) -> dict:
    """The keywords of :func:`~ringwing.experiment.read_tracks` that ``ringwing tracks`` was given."""
    from ..experiment.tables import DELIMITER_NAMES

    options = {
        "length_unit": args.length_unit, "time_unit": args.time_unit, "frame_rate_hz": args.frame_rate,
        "trk": args.trk_name, "extra_columns": args.extra_columns,
    }  # fmt: skip
    if args.frame_rate is not None and not args.frame_rate > 0:
        raise UsageError(
            f"--frame-rate: {args.frame_rate:g} Hz is not allowed; a frame rate > 0 Hz is required"
        )
    if args.delimiter is not None:
        delimiter = DELIMITER_NAMES.get(args.delimiter, args.delimiter)
        if len(delimiter) != 1 and delimiter not in DELIMITER_NAMES.values():
            raise UsageError(
                f"--delimiter: {plain_text(args.delimiter)} is not allowed; give tab, comma, semicolon, "
                "space, whitespace or one character"
            )
        options["delimiter"] = delimiter
    return {key: value for key, value in options.items() if value is not None}


def plain_text(text: str) -> str:
    """``text`` quoted, cut to 60 characters."""
    return repr(text if len(text) <= 60 else text[:60] + "...")


def argparse_boolean():
    import argparse

    return argparse.BooleanOptionalAction


# -- tracks --------------------------------------------------------------------------------------


def _input_file(text: str, flag: str) -> Path:
    path = Path(text)
    if not path.exists():
        raise UsageError(f"{flag}: {text!r} does not exist")
    if path.is_dir():
        raise UsageError(f"{flag}: {text!r} is a folder; give a file")
    return path


def cmd_tracks(args) -> int:
    from .._io import atomic_path
    from ..experiment.tables import read_tracks, write_track_csv
    from ._outputs import CSV_FORMATS, check_file, note_replaced

    path = _input_file(args.file, "FILE")
    out = check_file(args.csv, "--csv", CSV_FORMATS, replace=True) if args.csv is not None else None
    from ..errors import InputError
    from ._messages import reader_flag_words

    options = reader_options(args)
    try:
        tracks = read_tracks(path, **options)
    except UnicodeDecodeError:
        raise UsageError(f"FILE: {args.file!r} is not a UTF-8 text file, .trk or .trz") from None
    except InputError as exc:  # a choice of the reader, named by the flag that makes it
        raise UsageError(reader_flag_words(exc)) from None
    if args.track is not None:
        chosen = [t for t in tracks if t.name == args.track]
        if not chosen:
            names = ", ".join(repr(t.name) for t in tracks) or "none"
            raise UsageError(f"--track: {args.track!r} is not a track of {args.file!r}; its tracks: {names}")
        tracks = chosen
    if out is not None:
        if len(tracks) != 1:
            names = ", ".join(repr(t.name) for t in tracks)
            raise UsageError(
                f"--csv: {args.file!r} holds {len(tracks)} tracks ({names}); choose one with --track"
            )
        replaced = [out] if out.exists() else []
        with atomic_path(out) as tmp:
            write_track_csv(tracks[0], tmp)
        note_replaced(replaced)
    if args.json:
        print(json.dumps({"tracks": [t.to_dict() for t in tracks]}, allow_nan=False))
        return 0
    for i, track in enumerate(tracks):
        data = track.data
        if i:
            print()
        span = f"{data['t_s'].iloc[0]:.4f} to {data['t_s'].iloc[-1]:.4f} s" if len(data) else "no points"
        print(f"track {track.name!r}: {len(data)} points, {span} ({track.provenance.get('format', 'file')})")
        print(f"{'frame':>7s} {'t [s]':>10s} {'x [m]':>11s} {'y [m]':>11s}")
        points = track.to_dict()  # frames as Python ints, None where the file has none
        for frame, t, x, y in zip(points["frame"], points["t_s"], points["x_m"], points["y_m"], strict=True):
            print(f"{'' if frame is None else frame:>7} {t:10.5f} {x:11.5f} {y:11.5f}")
    return 0


# -- combine ---------------------------------------------------------------------------------------


def _triple(text: str) -> tuple[float, float, float]:
    parts = text.split(",")
    try:
        values = tuple(float(p) for p in parts)
    except ValueError:
        values = ()
    if len(parts) != 3 or len(values) != 3 or not all(math.isfinite(v) for v in values):
        raise UsageError(f"combine: {text!r} is not VALUE,STAT,SYS (three numbers, e.g. 16.15,0.03,0.30)")
    if values[1] < 0 or values[2] < 0:
        raise UsageError(f"combine: {text!r}: the uncertainties STAT and SYS must be >= 0")
    return values


def _rounded(value: float, uncertainty: float) -> str:
    """``value +- uncertainty`` to the uncertainty's two significant digits (15.94 +- 0.21)."""
    if not uncertainty > 0:
        return f"{value:g} +- {uncertainty:g}"
    decimals = max(0, 1 - math.floor(math.log10(uncertainty)))
    if decimals > 10 or abs(value) >= 1e12:  # 1e-200 would print 200 decimals: a mantissa and exponent
        return f"{value:.6g} +- {uncertainty:.2g}"
    return f"{value:.{decimals}f} +- {uncertainty:.{decimals}f}"


def cmd_combine(args) -> int:
    from ..experiment.combine import combine

    triples = [_triple(text) for text in args.values]
    rule = "quadrature" if args.quadrature else "linear"
    result = combine(triples, sys_combination=rule)
    sigmas = [math.hypot(s, y) if args.quadrature else s + y for _, s, y in triples]
    how = "sqrt(stat^2 + sys^2)" if args.quadrature else "stat + sys"
    if args.json:
        inputs = [
            {"value": v, "stat": s, "sys": y, "sigma": sigma, "weight": w}
            for (v, s, y), sigma, w in zip(triples, sigmas, result.weights, strict=True)
        ]
        print(
            json_text(
                {
                    "value": result.value,
                    "uncertainty": result.uncertainty,
                    "weights": list(result.weights),
                    "inputs": inputs,
                    "rule": f"inverse-variance weights, sigma = {how}",
                }
            )
        )
        return 0
    print(
        f"combined  {_rounded(result.value, result.uncertainty)}   "
        f"({result.value:.6g} +- {result.uncertainty:.4g}; inverse-variance weighted mean, sigma = {how})"
    )
    print(f"{'input':>5s} {'value':>10s} {'stat':>8s} {'sys':>8s} {'sigma':>8s} {'weight':>7s}")
    for i, ((v, s, y), sigma, w) in enumerate(zip(triples, sigmas, result.weights, strict=True), start=1):
        print(f"{i:5d} {v:10.4g} {s:8.3g} {y:8.3g} {sigma:8.3g} {w:7.3f}")
    return 0


# -- compare ---------------------------------------------------------------------------------------


def _typed(argv, flags) -> list[str]:
    """The flags of ``flags`` that the user typed (``--speed 16`` or ``--speed=16``)."""
    typed = []
    for item in argv or ():
        name = item.split("=", 1)[0]
        if name in flags and name not in typed:
            typed.append(name)
    return typed


def _percent(value) -> str:
    return "-" if value is None else f"{100 * value:.0f} %"


def _print_comparison(label: str, result, n_points: int, t_span) -> None:
    print(f"{label}: {n_points} samples, {t_span[0]:.3f} to {t_span[1]:.3f} s")
    print(
        f"  {'quantity':20s}{'n':>5s}{'RMSE':>10s}{'max dev':>10s}{'at [s]':>8s}{'chi2/n':>9s}"
        f"{'in 1 sigma':>11s}{'in corridor':>12s}{'in joint':>10s}"
    )
    for name, m in result.metrics.items():
        if m["n"] == 0:
            print(f"  {name:20s}{0:5d}  (no sample inside the simulated flight)")
            continue
        chi2 = "-" if m["chi2_per_point"] is None else f"{m['chi2_per_point']:.3g}"
        print(
            f"  {name:20s}{m['n']:5d}{m['rmse']:10.4g}{m['max_deviation']:+10.3g}"
            f"{m['t_max_deviation_s']:8.3f}"
            f"{chi2:>9s}{_percent(m['fraction_within_sigma']):>11s}{_percent(m['fraction_in_corridor']):>12s}"
            f"{_percent(m['fraction_in_joint_margin']):>10s}"
        )
    landing = result.landing
    if landing:
        parts = [f"time aloft {landing['time_aloft_error_s']:+.3f} s"]
        for axis in ("x", "y"):
            if landing[f"landing_{axis}_error_m"] is not None:
                parts.append(f"{axis} {landing[f'landing_{axis}_error_m']:+.2f} m")
        print("  landing (simulated - observed, observed = last sample): " + ", ".join(parts))
    for flip in result.observed_flips:
        where = f", x = {flip['x_m']:.1f} m" if "x_m" in flip else ""
        print(
            f"  observed torque flip (lateral acceleration changes sign): t = {flip['t_s']:.2f} s "
            f"[{flip['t_low_s']:.2f}, {flip['t_high_s']:.2f}]{where}"
        )
    for note in result.notes:
        print(f"  note: {note}")


def cmd_compare(args) -> int:
    from . import _options as flags
    from ._notice import compile_notice

    flags.check_flight_flags(args)
    aero = flags.aero_from(args)
    ring, _ = flags.check_model(args.ring, aero)
    if not args.observed:
        typed = _typed(getattr(args, "argv", ()), TABLE_IGNORED)
        if typed:
            raise UsageError(
                f"{typed[0]}: applies to compare with observed files; without them every measured "
                "launch is flown with its own values and ring"
            )
        return _compare_tables(args, aero)
    from .figures import read_observed

    observed = read_observed(args.observed)
    flags.check_integration(args)
    launch = flags.launch_from(args)
    env = flags.env_from(args)
    ring = flags.disc_from(args) or flags.ring_with_terms(args, ring)
    from ..experiment.compare import compare
    from ..flight import simulate

    with compile_notice():
        flight = simulate(ring, launch, aero=aero, env=env, method=args.method, **flags.integration(args))
        band = None
        if args.corridor and flight.landed:
            from ..analysis.outcome import FlightsDidNotLand
            from ..analysis.uncertainty import corridor

            try:
                band = corridor(ring, launch, aero, env, method=args.method, **flags.integration(args))
            except FlightsDidNotLand as exc:  # the metrics stand without the corridor's fractions
                print(f"ringwing: no corridor ({exc}); its fractions are left out", file=sys.stderr)
        results = [compare(flight, o, corridor=band) for o in observed]
    if args.json:
        print(json_text({"flight": flight.summary(), "observed": [r.to_dict() for r in results]}))
        return 0 if flight.landed else 1
    s = flight.summary()
    print(
        f"simulated: {launch.speed:g} m/s, {launch.angle_deg:g} deg, {launch.spin_hz:g} Hz, tip at "
        f"{launch.height:g} m, {flight.aero_name} ({s['termination']}"
        + (f", {s['distance_m']:.2f} m in {s['time_aloft_s']:.3f} s" if flight.landed else "")
        + ")"
        + ("; corridor: the paper's uncertainties" if band is not None else "")
    )
    for flip in s["torque_flips"]:
        print(f"simulated torque flip (COP passes COM): t = {flip['t_s']:.2f} s, x = {flip['x_m']:.1f} m")
    for o, r in zip(observed, results, strict=True):
        t = o.data["t_s"]
        _print_comparison(r.label, r, len(t), (float(t.iloc[0]), float(t.iloc[-1])))
    if not flight.landed:
        print(f"ringwing: the flight did not land ({flight.termination})", file=sys.stderr)
        return 1
    return 0


def _compare_tables(args, aero) -> int:
    from ..aero.registry import versioned_name
    from ..experiment.compare_launches import compare_launches
    from ._notice import compile_notice

    with compile_notice():
        result = compare_launches(aero, corridor=args.corridor)
    if args.json:
        print(json.dumps(result, allow_nan=False))
        return 0
    name = versioned_name(aero) if isinstance(aero, str) else aero.name
    print(
        f"the paper's measured launches against {name}"
        + (
            " (corridor: each launch's measured uncertainties and the paper's others)"
            if args.corridor
            else ""
        )
    )
    print(
        f"{'launch':12s}{'dist meas':>10s}{'sim':>8s}{'err %':>7s}{'in corr':>8s}{'in joint':>9s}"
        f"{'t meas':>8s}{'sim':>7s}{'err %':>7s}{'in corr':>8s}{'in joint':>9s}"
    )

    def flag(value):
        return "-" if value is None else ("yes" if value else "no")

    for r in result["launches"]:
        d, t = r["distance_m"], r["time_aloft_s"]
        print(
            f"{r['launch']:12s}{d['measured']:10.1f}{d['simulated']:8.2f}{d['error_pct']:+7.1f}"
            f"{flag(d['inside_corridor']):>8s}{flag(d['inside_joint_margin']):>9s}"
            f"{t['measured']:8.2f}{t['simulated']:7.2f}{t['error_pct']:+7.1f}"
            f"{flag(t['inside_corridor']):>8s}{flag(t['inside_joint_margin']):>9s}"
        )
    d, t = result["summary"]["distance_m"], result["summary"]["time_aloft_s"]
    print(
        f"MAPE: distance {d['mape_pct']:.1f} % (RMSE {d['rmse']:.2f} m), time aloft {t['mape_pct']:.1f} % "
        f"(RMSE {t['rmse']:.3f} s)"
    )
    return 0


# -- calibrate ---------------------------------------------------------------------------------------


def cmd_calibrate(args) -> int:
    from ..experiment.calibration import BASE_MODEL, CALIBRATED_NAME, DATA_FILE, calibrate
    from ._notice import compile_notice

    if args.cross_validate:
        return predict.cmd_cross_validate(args)
    if args.base_model is not None:
        raise UsageError(
            f"--base-model: {args.base_model!r} is not allowed without --cross-validate; the shipped "
            f"calibration is of {BASE_MODEL}"
        )
    with compile_notice():
        result = calibrate()
    if args.json:
        print(json.dumps(result, allow_nan=False))
        return 0 if result["fit"]["converged"] else 1
    fit = result["fit"]
    fitted = ", ".join(f"{name} = {_rounded(v, s)}" for name, (v, s) in result["fitted"].items())
    print(
        f"calibration of {BASE_MODEL}: {' and '.join(result['fitted'])} scales fitted on "
        f"{', '.join(result['train'])} (tab:AoAComparisonStats; L3 is launch 5)"
    )
    state = "converged" if fit["converged"] else f"NOT CONVERGED ({fit['message']})"
    print(
        f"fitted: {fitted}  (correlation {fit['correlation']:+.2f}; "
        f"chi2 = {fit['chi2']:.1f} for {fit['dof']} dof, "
        f"sigmas widened by the Birge ratio {fit['birge_ratio']:.2f}; {state})"
    )
    print(
        "validation on launches 1-4 of tab:LaunchComparisonStats (launch 5 = L3 is in the fit and left out):"
    )
    print(f"{'launch':10s}{'distance err %':>22s}{'time aloft err %':>24s}")
    print(f"{'':10s}{'before':>11s}{'after':>11s}{'before':>13s}{'after':>11s}")
    for row in result["validation"]:
        print(
            f"{row['launch']:10s}{row['distance_err_pct_before']:+11.1f}{row['distance_err_pct_after']:+11.1f}"
            f"{row['time_err_pct_before']:+13.1f}{row['time_err_pct_after']:+11.1f}"
        )
    print(
        f"{'MAPE':10s}{result['validation_mape_distance_pct_before']:11.1f}"
        f"{result['validation_mape_distance_pct_after']:11.1f}{result['validation_mape_time_pct_before']:13.1f}"
        f"{result['validation_mape_time_pct_after']:11.1f}"
    )
    print(
        f"on the launches no choice saw but the hand pick of the pair "
        f"({', '.join(result['unseen_validation'])}; docs/aero.md, 'What saw which measurement'): "
        f"distance {result['unseen_validation_mape_distance_pct_before']:.1f} -> "
        f"{result['unseen_validation_mape_distance_pct_after']:.1f} %, time aloft "
        f"{result['unseen_validation_mape_time_pct_before']:.1f} -> "
        f"{result['unseen_validation_mape_time_pct_after']:.1f} %"
    )
    print(
        f"training set MAPE: distance {result['train_mape_distance_pct_before']:.1f} -> "
        f"{result['train_mape_distance_pct_after']:.1f} %, time aloft "
        f"{result['train_mape_time_pct_before']:.1f} -> {result['train_mape_time_pct_after']:.1f} %"
    )
    print(f"the shipped calibration flies as --aero {CALIBRATED_NAME} (ringwing/data/{DATA_FILE})")
    return 0 if fit["converged"] else 1


COMMANDS = {
    "tracks": cmd_tracks,
    "combine": cmd_combine,
    "compare": cmd_compare,
    "calibrate": cmd_calibrate,
    **predict.COMMANDS,
}

__all__ = ["COMMANDS", "DESCRIPTIONS", "build"]
