"""``ringwing predict`` and ``ringwing calibrate --cross-validate`` (issue 19).

``predict`` prints the 68 % and 95 % predictive intervals of a launch's distance and time aloft
(:func:`ringwing.experiment.predict`): a measured launch by name, predicted as held out, or launch
values given by flags.  ``calibrate --cross-validate`` prints the leave-one-launch-out
cross-validation (:func:`ringwing.experiment.cross_validate`).  Bad input is one line, exit 2.
"""

from __future__ import annotations

import json

from ._parser import UsageError

DESCRIPTION = "the 68 % and 95 % predictive intervals of a launch's distance and time aloft"
#: Launch flags -> (Launch field, unit); --height has the launcher's 1.40 m as default.
SIGMA_UNITS = {"speed": "m/s", "angle": "deg", "spin": "Hz", "height": "m"}
LAUNCH_FLAGS = {"speed": ("speed", "m/s"), "angle": ("angle_deg", "deg"), "spin": ("spin_hz", "Hz")}


def build(sub) -> None:
    """Add ``predict`` to ``sub``."""
    from ._parser import number

    p = sub.add_parser(
        "predict",
        description=DESCRIPTION
        + " (docs/experiment.md, 'Predictive intervals'). A measured launch (NAME) is "
        "predicted from a calibration on the other measured launches; launch values (--speed, --angle, "
        "--spin) from one on all of them.",
    )
    p.add_argument(
        "launch", nargs="?", metavar="NAME", help="a measured launch: launch1-launch5, L1-L4 (L3 = launch5)"
    )
    for flag, (_, unit) in LAUNCH_FLAGS.items():
        p.add_argument(
            f"--{flag}",
            type=number(unit),
            metavar=unit.upper().replace("/", "_"),
            help=f"launch {flag} ({unit})",
        )
    p.add_argument("--height", type=number("m"), metavar="M", help="release height (m; default 1.40)")
    for name, unit in SIGMA_UNITS.items():
        p.add_argument(
            f"--{name}-sigma", type=number(unit), metavar="SIGMA",
            help=f"one-sigma uncertainty of the launch {name} ({unit}; default the paper's for launch 1)",
        )  # fmt: skip
    p.add_argument(
        "--train", metavar="NAMES", help="comma-separated training launches (default: every other one)"
    )
    add_base_model(p)
    p.add_argument("--json", action="store_true", help="print the prediction as one JSON object")


def add_base_model(parser) -> None:
    """``--base-model``: the table whose scales the predictive calibration fits."""
    from ._parser import lazy_help

    action = parser.add_argument(
        "--base-model", metavar="NAME", help="the table whose lift and drag scales are fitted"
    )  # the default comes with ringwing.experiment, which a parser does not load
    lazy_help(action, lambda: f"the table whose lift and drag scales are fitted (default {base_model(None)})")


def base_model(name: str | None) -> str:
    """The ``--base-model`` given (a model of the registry), or the predictive calibration's default."""
    from ..aero.registry import available_models
    from ..experiment.predictive import BASE_MODEL

    if name is None:
        return BASE_MODEL
    if name not in available_models():
        raise UsageError(f"--base-model: {name!r} is not allowed; one of {', '.join(available_models())}")
    return name


def _launch(args):
    from ..launch import Launch

    flags = {flag: getattr(args, flag) for flag in (*LAUNCH_FLAGS, "height")}
    sigmas = {name: getattr(args, f"{name}_sigma") for name in ("speed", "angle", "spin", "height")}
    given = [
        f"--{k}"
        for k, v in {**flags, **{f"{k}-sigma": v for k, v in sigmas.items()}}.items()
        if v is not None
    ]
    for name, value in sigmas.items():
        if value is not None and value < 0:
            raise UsageError(f"--{name}-sigma: {value:g} is not allowed; a number >= 0 ({SIGMA_UNITS[name]})")
    if args.launch is not None:
        if given:
            raise UsageError(
                f"{given[0]}: not allowed with a measured launch ({args.launch}); it has its own values"
            )
        return args.launch, None
    missing = [f"--{flag}" for flag in LAUNCH_FLAGS if flags[flag] is None]
    if missing:
        raise UsageError(
            f"launch: {', '.join(missing)} missing; give a measured launch's NAME (launch1, L2, ...) or "
            "--speed, --angle and --spin"
        )
    values = {field: flags[flag] for flag, (field, _) in LAUNCH_FLAGS.items()}
    if flags["height"] is not None:
        values["height"] = flags["height"]
    return Launch(**values), {k: v for k, v in sigmas.items() if v is not None}


def cmd_predict(args) -> int:
    from ..experiment.predict_launch import predict
    from ..experiment.predictive import LEVELS, TERMS
    from ._notice import compile_notice

    launch, sigmas = _launch(args)
    train = None
    if args.train is not None:
        train = [name.strip() for name in args.train.split(",") if name.strip()]
        if not train:
            raise UsageError(
                f"--train: {args.train!r} names no launch; give comma-separated names, e.g. L1,L2"
            )
    with compile_notice():
        p = predict(
            launch, sigmas=sigmas if sigmas else None, train=train, base_model=base_model(args.base_model)
        )
    intervals = {level: p.interval(level) for level in LEVELS}
    quantities = (("distance_m", "m", 2), ("time_aloft_s", "s", 3))
    if args.json:
        out = {
            "launch": p.launch,
            "base_model": base_model(args.base_model),
            "train": list(p.train),
            "scales": p.scales,
        }
        for i, (name, _, _) in enumerate(quantities):
            out[name] = {
                "mean": float(p.mean[i]),
                "sigma": float(p.sigma[i]),
                "sigma_terms": {t: float(p.variances[t][i] ** 0.5) for t in TERMS},
                **{f"interval_{lv}": [float(iv[0, i]), float(iv[1, i])] for lv, iv in intervals.items()},
                "measured": None if p.measured is None else float(p.measured[i]),
            }
        print(json.dumps(out, allow_nan=False))
        return 0
    fitted = ", ".join(f"{k} = {v:.3f}" for k, v in p.scales.items()) or "none (AICc chose the table as is)"
    print(
        f"prediction of {p.launch} with {base_model(args.base_model)}; trained on {', '.join(p.train)}; "
        f"scales fitted: {fitted}"
    )
    print(f"{'':14s}{'mean':>9s}{'sigma':>8s}{'68 % interval':>20s}{'95 % interval':>20s}{'measured':>10s}")
    for i, (name, _, digits) in enumerate(quantities):
        lo68, hi68 = intervals["68"][:, i]
        lo95, hi95 = intervals["95"][:, i]
        meas = "" if p.measured is None else f"{p.measured[i]:.{digits}f}"
        in68, in95 = f"{lo68:.{digits}f} - {hi68:.{digits}f}", f"{lo95:.{digits}f} - {hi95:.{digits}f}"
        print(f"{name:14s}{p.mean[i]:9.{digits}f}{p.sigma[i]:8.{digits}f}{in68:>20s}{in95:>20s}{meas:>10s}")
    terms = "; ".join(
        f"{t} {p.variances[t][0] ** 0.5:.2f} m, {p.variances[t][1] ** 0.5:.3f} s" for t in TERMS
    )
    print(f"sigma terms: {terms}")
    if p.measured is None:
        print("the intervals are for the flight itself (no measurement term)")
    return 0


def cmd_cross_validate(args) -> int:
    from ..experiment.crossval import cross_validate
    from ._notice import compile_notice

    with compile_notice():
        result = cross_validate(base_model=base_model(args.base_model))
    if args.json:
        print(json.dumps(result, allow_nan=False))
        return 0
    print(
        f"leave-one-launch-out cross-validation of {result['base_model']} over {len(result['folds'])} "
        "flights "
        f"(launch 5 = L3 is one flight); scales chosen in each fold by AICc from "
        f"{', '.join('+'.join(c) or 'none' for c in result['candidates'])}"
    )
    family = (
        ", ".join(result["table_family"]) or f"none ({result['base_model']} has no family: no table term)"
    )
    print(f"table family in the intervals: {family}")
    header = f"{'held out':10s}{'fitted':>10s}{'dist err %':>12s}{'in 68/95':>10s}"
    header += f"{'time err %':>12s}{'in 68/95':>10s}"
    for title, part in (
        ("calibrated (chosen in each fold)", result),
        ("uncalibrated", result["uncalibrated"]),
    ):
        print(f"{title}:")
        print(header)
        for fold, detail in zip(part["folds"], part["details"], strict=True):
            fitted = "+".join(detail["fitted"]) or "none"
            print(
                f"{fold['held_out']:10s}{fitted:>10s}{fold['distance_err_pct']:+12.1f}"
                f"{_marks(fold, 'distance'):>10s}{fold['time_aloft_err_pct']:+12.1f}"
                f"{_marks(fold, 'time_aloft'):>10s}"
            )
        c68, c95 = part["coverage_68_binomial"], part["coverage_95_binomial"]
        print(
            f"MAPE distance {part['mape_distance_pct']:.2f} %, "
            f"time aloft {part['mape_time_aloft_pct']:.2f} %; "
            f"coverage 68 %: {c68['inside']}/{c68['of']} ({_ci(c68)}), "
            f"95 %: {c95['inside']}/{c95['of']} ({_ci(c95)})"
        )
        unseen = part["unseen"]
        if unseen["launches"]:
            print(
                f"  on the launches no choice saw ({', '.join(unseen['launches'])}): MAPE distance "
                f"{unseen['mape_distance_pct']:.2f} %, time aloft {unseen['mape_time_aloft_pct']:.2f} %; "
                f"inside 68 %: {unseen['inside_68']}/{unseen['of']}, "
                f"95 %: {unseen['inside_95']}/{unseen['of']}"
            )
    print(f"{result['seconds']:.1f} s")
    return 0


def _marks(fold: dict, quantity: str) -> str:
    return "/".join("y" if fold[f"{quantity}_in_{level}"] else "n" for level in ("68", "95"))


def _ci(c: dict) -> str:
    low, high = c["ci95"]
    verdict = "consistent with" if c["consistent"] else "NOT consistent with"
    return f"95 % binomial interval {low:.2f}-{high:.2f}, {verdict} {c['nominal']:.2f}"


COMMANDS = {"predict": cmd_predict}

__all__ = ["COMMANDS", "DESCRIPTION", "add_base_model", "base_model", "build", "cmd_cross_validate"]
