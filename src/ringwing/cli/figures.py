"""``ringwing figures``: the paper's figure set for its launch 1, in one command.

Each figure of :data:`FIGURES` is drawn by a function of
:mod:`ringwing.plotting` from results flown here (the plotting functions
never fly); what several figures share (the corridors of both turbulence
models) is flown once.  The paper's launch 1 (15.94 m/s, 11.77 deg,
18.5 Hz, tip at 1.40 m, painted ring) with the paper's uncertainties; the
studies of fig:LaunchAngle_ParameterAnalysis and fig:HumanInducedLaunch
with their own launches (:mod:`ringwing.analysis.sweeps`).  Monte Carlo
flies :data:`MONTE_CARLO_N` flights and Sobol :data:`SOBOL_N_BASE` base
samples, enough for the figures in a few seconds (``ringwing montecarlo``
and ``ringwing sensitivity`` fly more).

Outputs are checked before the first flight (:mod:`._outputs`); each file
is written whole or not at all, and one line per file names it on standard
output.  ``--observed`` files are read before the first flight too.
"""

from __future__ import annotations

import sys
from dataclasses import dataclass
from pathlib import Path

from ._notice import compile_notice
from ._options import LAUNCH1, LAUNCH1_MEASURED
from ._outputs import check_file, check_folder, note_replaced
from ._parser import UsageError

DEFAULT_FOLDER = "ringwing-figures"
FORMATS = ("png", "pdf", "svg")
#: Monte Carlo flights and Sobol base samples of the figures (seconds, not minutes).
MONTE_CARLO_N = 2_000
MONTE_CARLO_SEED = 1
SOBOL_N_BASE = 64
SOBOL_SEED = 0
#: Time step of the corridors' common grid, s: fine enough for the first 0.2 s of the close-up panels.
CORRIDOR_DT = 0.002
TURBULENCE_MODELS = ("k-omega-sst", "transition-sst")
THEORIES = ("ribner-pivko", "weissinger", "tarr")
#: Comma options that go to the track readers (:func:`ringwing.experiment.read_tracks`), by the
#: readers' keyword (the field an error names); a delimiter is named (tab, comma, semicolon,
#: space, whitespace) or one character.  ``ringwing._messages.READER_OPTIONS`` spells them back.
READER_KEYS = {
    "length_unit": "length_unit",
    "time_unit": "time_unit",
    "frame_rate": "frame_rate_hz",
    "trk": "trk",
    "delimiter": "delimiter",
    "extra_columns": "extra_columns",
}
#: Keys of an ``--observed FILE,KEY=VALUE,...`` entry: where the track lies in the launch frame,
#: then the readers' choices.
OBSERVED_KEYS = ("plane", "t0", "sign", "camera", *READER_KEYS)
#: How the help of ``figures --observed`` and ``compare`` names the comma options.
OBSERVED_OPTIONS_HELP = (
    ",plane=xz|yz ,t0=S (the launch on the track's clock) ,sign=-1 (image x along the negative plane "
    "axis) ,camera=NAME (a camera preset of the paper, for its error rates); and for the file's reader: "
    ",length_unit=m|cm|mm (a file that does not record it: Tracker tables, bare x/y columns) "
    ",time_unit=s|ms|frames ,frame_rate=HZ (times in frames) ,trk=NAME (the project of a .trz holding "
    "several) ,delimiter=NAME|CHAR ,extra_columns=ignore"
)

DESCRIPTIONS = {"figures": "the paper's figure set for its launch 1, written to a folder"}


@dataclass(frozen=True)
class FigureSpec:
    """One figure of the set: its file stem, the paper's figure, and what it shows."""

    name: str
    paper: str
    text: str
    observed: bool = False


#: The figure set in the order it is written; ``name`` is the file stem and the ``--only`` name.
FIGURES = {
    spec.name: spec
    for spec in (
        FigureSpec(
            "trajectory-3d", "fig:TrajGUI", "3-D trajectory, both turbulence models with corridors", True
        ),
        FigureSpec("all-results", "fig:allResultPlots", "the fifteen panels a-o", True),
        FigureSpec("aero-coefficients", "fig:results", "CL, CD and COP against the angle of attack"),
        FigureSpec("launch-angle", "fig:LaunchAngle_ParameterAnalysis", "distance against launch angle"),
        FigureSpec("initial-aoa", "fig:HumanInducedLaunch", "trajectories for initial angles of attack"),
        FigureSpec(
            "drift", "fig:AoAComparison_xy, fig:ComparisonColorDrift", "sideways drift, torque flips", True
        ),
        FigureSpec("monte-carlo", "", "Monte Carlo landing points with their ellipse"),
        FigureSpec("sobol", "", "Sobol indices of distance, time aloft and drift"),
    )
}


def build(sub) -> None:
    """Add ``figures`` to ``sub`` (an argparse subparsers object)."""
    parser = sub.add_parser(
        "figures",
        description=f"{DESCRIPTIONS['figures']}: one file per figure, named as --only names it "
        f"(docs/figures.md gives each one's figure in the paper). Monte Carlo flies {MONTE_CARLO_N:,} "
        f"flights and Sobol {SOBOL_N_BASE} base samples, so that the set takes seconds; ringwing "
        "montecarlo and ringwing sensitivity fly more.",
    )
    parser.add_argument(
        "--out", default=DEFAULT_FOLDER, metavar="DIR",
        help=f"folder of the figures, made if missing; existing figures are replaced, and named on stderr "
        f"(default: ./{DEFAULT_FOLDER})",
    )  # fmt: skip
    parser.add_argument(
        "--format", default="png", choices=FORMATS, help="file format of every figure (default: png)"
    )
    parser.add_argument(
        "--only", nargs="+", action="extend", choices=list(FIGURES), metavar="NAME",
        help=f"write only these figures: {', '.join(FIGURES)} (default: all)",
    )  # fmt: skip
    parser.add_argument(
        "--observed", nargs="+", action="extend", metavar="FILE",
        help="observed data drawn with error bars on trajectory-3d, all-results and drift: a Tracker "
        ".trk/.trz, a Tracker table or a track CSV (frame,t_s,x_m,y_m), each optionally followed by "
        f"{OBSERVED_OPTIONS_HELP}; or a CSV of launch-frame columns t_s,x_m,y_m,z_m with sigma_x_m... "
        "(see docs/figures.md)",
    )  # fmt: skip


# -- --observed --------------------------------------------------------------------------------


def _observed_entry(text: str):
    """``FILE`` or ``FILE,KEY=VALUE,...`` -> (path, options); a file named with a comma is taken whole."""
    from ._parser import number

    if not text or not text.strip():
        raise UsageError(f"--observed: {text!r} is not a file name")
    if Path(text).exists() or "," not in text:
        return Path(text), {}
    name, _, rest = text.partition(",")
    options = {}
    for item in rest.split(","):
        key, sep, value = item.partition("=")
        key = key.strip()
        if not sep or key not in OBSERVED_KEYS:
            raise UsageError(
                f"--observed: {item!r} in {text!r} is not KEY=VALUE with KEY one of "
                f"{', '.join(OBSERVED_KEYS)}"
            )
        options[key] = value.strip()
    if "plane" in options and options["plane"] not in ("xz", "yz"):
        raise UsageError(f"--observed: plane={options['plane']!r} is not allowed; choose xz or yz")
    if "t0" in options:
        try:
            options["t0"] = number("s")(options["t0"])
        except Exception as exc:  # argparse.ArgumentTypeError: the number type's own words
            raise UsageError(f"--observed: t0: {exc}") from None
    if "sign" in options:
        if options["sign"] not in ("1", "+1", "-1"):
            raise UsageError(f"--observed: sign={options['sign']!r} is not allowed; choose 1 or -1")
        options["sign"] = int(options["sign"])
    _check_reader_options(options)
    if "camera" in options:
        from ..experiment.observation import camera_presets

        presets = camera_presets()
        if options["camera"] not in presets:
            raise UsageError(
                f"--observed: camera={options['camera']!r} is not a camera preset; choose one of "
                f"{', '.join(presets)}"
            )
        if "plane" in options and options["plane"] != presets[options["camera"]].plane:
            raise UsageError(
                f"--observed: camera={options['camera']} films the {presets[options['camera']].plane}-plane, "
                f"not plane={options['plane']}"
            )
    return Path(name), options


def entry_without(text: str, key: str) -> str:
    """An ``--observed`` entry as typed, without its option ``key`` (to spell a remedy that sets it)."""
    if Path(text).exists() or "," not in text:
        return text
    name, *items = text.split(",")
    return ",".join([name, *(item for item in items if item.partition("=")[0].strip() != key)])


def _check_reader_options(options: dict) -> None:
    """The readers' comma options checked and converted (``frame_rate`` a number > 0, a named delimiter)."""
    from ..experiment.tables import DELIMITER_NAMES
    from ..experiment.units import LENGTH_UNITS, TIME_UNITS
    from ._parser import number

    for key, allowed in (("length_unit", LENGTH_UNITS), ("time_unit", TIME_UNITS),
                         ("extra_columns", ("error", "ignore"))):  # fmt: skip
        if key in options and options[key] not in allowed:
            raise UsageError(
                f"--observed: {key}={options[key]!r} is not allowed; choose {', '.join(allowed)}"
            )
    if "frame_rate" in options:
        try:
            options["frame_rate"] = number("Hz")(options["frame_rate"])
        except Exception as exc:  # argparse.ArgumentTypeError: the number type's own words
            raise UsageError(f"--observed: frame_rate: {exc}") from None
        if not options["frame_rate"] > 0:
            raise UsageError(
                f"--observed: frame_rate={options['frame_rate']:g} is not allowed; a frame rate > 0 Hz is "
                "required"
            )
    if "trk" in options and not options["trk"]:
        raise UsageError("--observed: trk= names no project; give the .trk entry of the .trz")
    if "delimiter" in options:
        delimiter = DELIMITER_NAMES.get(options["delimiter"], options["delimiter"])
        if len(delimiter) != 1 and delimiter not in DELIMITER_NAMES.values():
            raise UsageError(
                f"--observed: delimiter={options['delimiter'][:60]!r} is not allowed; choose "
                f"{', '.join(DELIMITER_NAMES)} or one character"
            )
        options["delimiter"] = delimiter


def _header(path: Path) -> list[str] | None:
    """The first line's comma-separated cells, or None for a file that is not UTF-8 text."""
    try:
        with path.open(encoding="utf-8-sig") as handle:
            first = handle.readline()
    except UnicodeDecodeError:
        return None
    return [c.strip() for c in first.rstrip("\r\n").split(",")]


def read_observed(entries) -> list:
    """Every ``--observed`` entry read into :class:`~ringwing.plotting.Observed` (one per track).

    A ``.trk``/``.trz`` is a Tracker project; a CSV whose header has ``z_m``
    or ``sigma_`` columns holds launch-frame columns
    (:meth:`~ringwing.plotting.Observed.read_csv`); a CSV of track columns
    (``frame``, ``t_s``, ``x_m``, ``y_m``: :func:`~ringwing.experiment.read_csv_track`)
    is one camera's track, and so is each track of a Tracker table
    (:func:`~ringwing.experiment.read_tracker_table`, which needs ``,length_unit=``).
    The readers' choices come from the entry's comma options (:data:`READER_KEYS`); a
    reader's error about one of them names the comma option
    (:func:`~ringwing.cli._messages.file_option_words`).

    Raises
    ------
    UsageError
        A missing file, a folder, a file of none of these kinds, bad options.
    ValueError
        A file the readers refuse (naming the file, line and column).
    """
    from ..errors import InputError
    from ..experiment.observed import Observed
    from ..experiment.tables import is_tracker_table, read_tracks, track_file_kind
    from ._messages import file_option_words

    observed = []
    for text in entries or ():
        path, options = _observed_entry(text)
        if not path.exists():
            raise UsageError(f"--observed: {str(path)!r} does not exist")
        if path.is_dir():
            raise UsageError(f"--observed: {str(path)!r} is a folder; give a .trk, .trz or .csv file")
        if path.suffix.lower() not in (".trk", ".trz", ".zip"):
            header = _header(path)
            if header is None:
                raise UsageError(f"--observed: {str(path)!r} is not a UTF-8 text file, .trk or .trz")
            if "z_m" in header or any(c.startswith("sigma_") for c in header):
                if options:
                    verb = "applies" if len(options) == 1 else "apply"
                    raise UsageError(
                        f"--observed: {', '.join(options)} {verb} to tracks only; {str(path)!r} holds "
                        "launch-frame columns"
                    )
                observed.append(Observed.read_csv(path))
                continue
            kind = track_file_kind(path, options.get("delimiter"))  # the readers' own rule
            if kind != "csv" and not is_tracker_table(path, options.get("delimiter")):
                raise UsageError(
                    f"--observed: {str(path)!r} is neither a Tracker .trk/.trz, a Tracker table, a track CSV "
                    "(frame,t_s,x_m,y_m) nor a CSV of launch-frame columns (t_s,x_m,y_m,z_m,...); a table "
                    f"with a delimiter of its own: {entry_without(text, 'delimiter')},delimiter=CHAR"
                )
        reader = {READER_KEYS[key]: value for key, value in options.items() if key in READER_KEYS}
        try:
            tracks = read_tracks(path, **reader)
        except InputError as exc:  # a choice of the reader, named by the entry's comma option
            raise UsageError(
                file_option_words(exc, lambda key, text=text: entry_without(text, key))
            ) from None
        for track in tracks:
            observed.append(
                Observed.from_track(
                    track, plane=options.get("plane", "xz"), time_offset_s=options.get("t0", 0.0),
                    horizontal_sign=options.get("sign", 1), camera=options.get("camera"),
                )
            )  # fmt: skip
    return observed


# -- the results the figures draw --------------------------------------------------------------


class Results:
    """The flights and studies of the figure set, each flown once when a figure first needs it."""

    def __init__(self):
        from ..launch import Launch

        self.launch = Launch(
            speed=LAUNCH1["speed"],
            angle_deg=LAUNCH1["angle"],
            spin_hz=LAUNCH1["spin"],
            height=LAUNCH1["height"],
        )
        self._cache = {}

    def _once(self, key, make):
        if key not in self._cache:
            self._cache[key] = make()
        return self._cache[key]

    def corridor(self, model: str, ring: str = "xzylo-painted"):
        from ..analysis.uncertainty import corridor

        return self._once(
            ("corridor", model, ring),
            lambda: corridor(ring, self.launch, model, output_dt=CORRIDOR_DT),
        )

    def corridors(self) -> dict:
        from ..plotting.labels import model_name

        return {model_name(m): self.corridor(m) for m in TURBULENCE_MODELS}

    def flight(self):
        from ..flight import simulate

        return self._once("flight", lambda: simulate("xzylo-painted", self.launch, aero=TURBULENCE_MODELS[0]))


def _trajectory_3d(results, observed):
    from ..plotting import plot_trajectory_3d

    return plot_trajectory_3d(results.corridors(), observed=observed)


def _all_results(results, observed):
    from ..plotting import plot_all_results

    return plot_all_results(
        results.corridors(),
        parabola=results.flight().parabola(),
        observed=observed,
        measured=LAUNCH1_MEASURED,
    )


def _aero(results, observed):
    from ..aero import get_model
    from ..bodies import Ring
    from ..plotting import plot_aero_coefficients
    from ..plotting.labels import model_name

    painted, unaltered = Ring.preset("xzylo-painted"), Ring.preset("xzylo")
    tables = {model_name(m): get_model(m) for m in TURBULENCE_MODELS}
    # the theories for the paper's thin ring wing: the X-Zylo's diameter and mean chord
    theories = {model_name(m): get_model(m, painted) for m in THEORIES}
    com = {
        "COM, painted ring": painted.com_from_leading_edge,
        "COM, unaltered ring": unaltered.com_from_leading_edge,
    }
    return plot_aero_coefficients(tables, theories, com=com)


def _launch_angle(results, observed):
    from ..analysis.optimum import optimize
    from ..analysis.parameters import paper_uncertainties
    from ..analysis.sweeps import LAUNCH_ANGLE_STUDY, LAUNCH_ANGLE_UNCERTAINTY, launch_angle_study
    from ..launch import Launch
    from ..plotting import plot_launch_angle_study
    from ..plotting.labels import model_name

    studies = {model_name(m): launch_angle_study(m) for m in TURBULENCE_MODELS}
    launch = Launch(angle_deg=10.0, spin_hz=LAUNCH_ANGLE_STUDY["spin"], speed=LAUNCH_ANGLE_STUDY["speed"],
                    height=LAUNCH_ANGLE_STUDY["height"])  # fmt: skip
    uncertainties = {**paper_uncertainties(TURBULENCE_MODELS[0]), **LAUNCH_ANGLE_UNCERTAINTY}
    best = optimize("xzylo-painted", launch, TURBULENCE_MODELS[0], param="angle", uncertainties=uncertainties)
    return plot_launch_angle_study(studies, optimum=best)


def _initial_aoa(results, observed):
    from ..analysis.sweeps import initial_aoa_study
    from ..plotting import plot_initial_aoa_study

    return plot_initial_aoa_study(initial_aoa_study())


def _drift(results, observed):
    from ..plotting import plot_drift
    from ..plotting.labels import model_name

    predictions = {f"painted, {model_name(m)}": results.corridor(m) for m in TURBULENCE_MODELS}
    # fig:ComparisonColorDrift: the unaltered ring, its COM further upstream, turns earlier
    predictions[f"unaltered, {model_name(TURBULENCE_MODELS[0])}"] = results.corridor(
        TURBULENCE_MODELS[0], "xzylo"
    )
    return plot_drift(predictions, observed=observed)


def _monte_carlo(results, observed):
    from ..analysis.uncertainty import monte_carlo
    from ..plotting import plot_monte_carlo

    return plot_monte_carlo(
        monte_carlo("xzylo-painted", results.launch, n=MONTE_CARLO_N, seed=MONTE_CARLO_SEED, bands=True)
    )


def _sobol(results, observed):
    from ..analysis.sensitivity import sobol_indices
    from ..plotting import plot_sensitivity

    return plot_sensitivity(
        sobol_indices("xzylo-painted", results.launch, n_base=SOBOL_N_BASE, seed=SOBOL_SEED)
    )


MAKERS = {
    "trajectory-3d": _trajectory_3d,
    "all-results": _all_results,
    "aero-coefficients": _aero,
    "launch-angle": _launch_angle,
    "initial-aoa": _initial_aoa,
    "drift": _drift,
    "monte-carlo": _monte_carlo,
    "sobol": _sobol,
}


def figure_set(names=None, observed=(), results: Results | None = None):
    """Make the figures ``names`` (default all, in :data:`FIGURES` order), one at a time.

    Parameters
    ----------
    names : iterable of str, optional
        Keys of :data:`FIGURES`.
    observed : list of Observed
        Drawn on the figures that take observations.
    results : Results, optional
        Flights already made (shared with an earlier call).

    Yields
    ------
    (str, matplotlib.figure.Figure)
        The name and the figure; the caller saves and closes it.
    """
    results = results or Results()
    wanted = list(FIGURES) if names is None else [n for n in FIGURES if n in set(names)]
    for name in wanted:
        yield name, MAKERS[name](results, list(observed) if FIGURES[name].observed else [])


def sensitivity_available() -> bool:
    """Whether SALib (the ``sensitivity`` extra) can be imported, for the Sobol figure."""
    try:
        import SALib  # noqa: F401
    except ImportError:
        return False
    return True


def cmd_figures(args) -> int:
    out = check_folder(args.out, "--out")
    names = list(FIGURES) if not args.only else [n for n in FIGURES if n in set(args.only)]
    if args.observed and not any(FIGURES[n].observed for n in names):
        takers = ", ".join(n for n, spec in FIGURES.items() if spec.observed)
        raise UsageError(f"--observed: applies to {takers} only (this command writes {', '.join(names)})")
    if "sobol" in names and not sensitivity_available():
        if args.only:
            raise UsageError(
                '--only sobol: the Sobol indices need SALib: pip install "ringwing[sensitivity]"'
            )
        names.remove("sobol")
        print(
            'ringwing: skipping sobol: it needs SALib: pip install "ringwing[sensitivity]"', file=sys.stderr
        )
    paths = {name: out / f"{name}.{args.format}" for name in names}
    if out.exists():
        for path in paths.values():
            check_file(str(path), "--out", (f".{args.format}",), replace=True)
    observed = read_observed(args.observed)
    replaced = [p for p in paths.values() if p.exists()]
    from .._io import written_together
    from ..plotting.figures import pyplot, save_figure

    plt = pyplot()  # the non-interactive backend, before any figure

    # the whole set or none of it (an interrupt or a full disk replaces no figure)
    with compile_notice(), written_together():
        for name, fig in figure_set(names, observed):
            out.mkdir(parents=True, exist_ok=True)
            save_figure(fig, paths[name])
            plt.close(fig)
    for path in paths.values():
        print(path)
    note_replaced(replaced)
    return 0


COMMANDS = {"figures": cmd_figures}

__all__ = [
    "COMMANDS",
    "DESCRIPTIONS",
    "FIGURES",
    "MONTE_CARLO_N",
    "SOBOL_N_BASE",
    "Results",
    "build",
    "figure_set",
    "read_observed",
]
