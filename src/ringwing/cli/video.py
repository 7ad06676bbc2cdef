"""Video commands of ``ringwing``: track-video and spin-rate (issue 10, ``ringwing.experiment.video``).

``track-video`` follows the moving ring through a video and prints or writes its track: image
pixels always, metres with a calibration (a Tracker project's coordinate system, an origin,
scale and angle, or two calibration points and their distance); ``--trk`` writes a Tracker
project that opens with the track on the video, ``--overlay`` the clip with what was tracked
drawn on it.  ``spin-rate`` measures the spin from the passes of the ring's marker line in
slow-motion footage.  Outputs are checked before the first
frame is read and written whole; bad input is one line and exit code 2.
"""

from __future__ import annotations

import argparse
import json
import math
import sys

from ._messages import plain
from ._outputs import CSV_FORMATS, check_file, note_replaced
from ._parser import UsageError, number, whole

DESCRIPTIONS = {
    "track-video": "follow the moving ring through a video: pixels, metres if calibrated, a Tracker project",
    "spin-rate": "the spin from slow-motion footage of the ring's marker line (its passes)",
}
#: Clips at least this long show a progress bar by default (on a terminal).
LONG_CLIP_FRAMES = 300


def numbers(count: int, names: str, unit: str):
    """An argparse type: ``count`` comma-separated finite numbers (``X,Y``), as a tuple."""

    def parse(text: str) -> tuple:
        parts = text.split(",")
        try:
            values = tuple(float(p) for p in parts)
        except ValueError:
            values = ()
        if len(parts) != count or len(values) != count or not all(math.isfinite(v) for v in values):
            raise argparse.ArgumentTypeError(f"{text!r} must be {names} ({count} numbers, {unit}, "
                                             "separated by commas)")
        return values

    return parse


def _range_flags(parser) -> None:
    parser.add_argument("--start-frame", type=whole, default=0, metavar="N",
                        help="first frame to use, counted from 0 (default: 0)")
    parser.add_argument("--end-frame", type=whole, metavar="N", help="last frame to use (default: the last)")
    parser.add_argument("--roi", type=numbers(4, "X,Y,W,H", "pixels"), metavar="X,Y,W,H",
                        help="look only inside this rectangle: left, top, width, height in pixels (default: "
                        "the whole frame)")
    parser.add_argument("--progress", action=argparse.BooleanOptionalAction, default=None,
                        help=f"a progress bar on standard error (default: on a terminal, for clips of "
                        f"{LONG_CLIP_FRAMES} frames or more)")


def build(sub) -> None:
    """Add the video subcommands to ``sub`` (an argparse subparsers object)."""
    tv = sub.add_parser("track-video", description=DESCRIPTIONS["track-video"] + ".")
    tv.add_argument("video", metavar="VIDEO", help="the video file (MP4, MOV, AVI, MKV, ...)")
    _range_flags(tv)
    tv.add_argument("--first", type=numbers(2, "X,Y", "pixels"), metavar="X,Y",
                    help="where the ring is in the first frames, in pixels (default: found on its own)")
    tv.add_argument("--colour", metavar="NAME|R,G,B",
                    help="the ring's paint: red, green, blue, yellow, orange or R,G,B (default: any colour)")
    tv.add_argument("--background", choices=("median", "mog2", "knn"), default="median",
                    help="background model: median of sampled frames, or OpenCV's MOG2/KNN for changing "
                    "light (default: median)")
    cal = tv.add_argument_group("world coordinates (one of)")
    cal.add_argument("--calibration", metavar="FILE.trk",
                     help="a Tracker project (.trk/.trz) whose coordinate system (origin, angle, scale) to "
                     "use, optionally followed by ,length_unit=m|cm|mm (a project that does not record it) "
                     "and ,trk=NAME (the project of a .trz holding several)")
    cal.add_argument("--origin", type=numbers(2, "X,Y", "pixels"), metavar="X,Y",
                     help="image position of the world origin, pixels (with --scale)")
    cal.add_argument("--scale", type=number("pixels per metre"), metavar="PX_PER_M",
                     help="pixels per metre (with --origin)")
    cal.add_argument("--angle", type=number("degrees"), metavar="DEG",
                     help="world x axis, degrees counter-clockwise from the image x axis (with --origin; "
                     "default: 0)")
    cal.add_argument("--points", type=numbers(4, "X1,Y1,X2,Y2", "pixels"), metavar="X1,Y1,X2,Y2",
                     help="two marked calibration points, pixels: the first is the origin, the x axis runs "
                     "towards the second (with --distance)")
    cal.add_argument("--distance", type=number("m"), metavar="M",
                     help="distance between the two --points, m")
    out = tv.add_argument_group("output")
    out.add_argument("--trk", metavar="OUT.trk",
                     help="write a Tracker project with the track on the video (an existing file is "
                     "replaced, and named on stderr)")
    out.add_argument("--csv", metavar="OUT.csv",
                     help="write the track, one row per frame (an existing file is replaced, and named on "
                     "stderr)")
    out.add_argument("--overlay", metavar="OUT.mp4",
                     help="write the clip with the track, each frame's status, the rejected candidates and "
                     "the search window drawn (an existing file is replaced, and named on stderr)")
    out.add_argument("--json", action="store_true",
                     help="print the track as one JSON object: frame, t_s, x_px, y_px, found (+ x_m, y_m)")

    sr = sub.add_parser("spin-rate", description=DESCRIPTIONS["spin-rate"] + ".")
    sr.add_argument("video", metavar="VIDEO", help="the slow-motion video file")
    _range_flags(sr)
    sr.add_argument("--fps", type=number("frames per second"), metavar="F",
                    help="capture frame rate, if the file's is the playback rate (960 for the paper's S9; "
                    "default: the file's)")
    sr.add_argument("--json", action="store_true",
                    help="print spin_hz, uncertainty_hz, pass_frames and the checks as one JSON object")


class _Bar:
    """A progress callback ``(done, total)`` drawing one bar of frames on standard error."""

    def __init__(self, enabled):
        self.enabled, self.study, self.batch, self.done = enabled, None, None, 0

    def __call__(self, done: int, total: int) -> None:
        if self.batch is None:
            show = self.enabled or (self.enabled is None and total >= LONG_CLIP_FRAMES
                                    and hasattr(sys.stderr, "isatty") and sys.stderr.isatty())
            if not show:
                self.batch = False
                return
            from ._progress import StudyBar

            self.study = StudyBar(unit="frames")
            self.batch = self.study.batch("frames", total)
            self.batch.start(0)
        if self.batch:
            self.batch.advance(done - self.done)
            self.done = done

    def close(self) -> None:
        if self.study is not None:
            self.study.__exit__(None, None, None)


#: Comma options of ``--calibration FILE,KEY=VALUE``: the project reader's choices.
CALIBRATION_KEYS = ("length_unit", "trk")


def _calibration_project(text: str):
    """``--calibration FILE[,length_unit=U][,trk=NAME]``: the project's coordinate system, in metres."""
    from pathlib import Path

    from ..errors import InputError
    from ..experiment.units import LENGTH_UNITS
    from ..experiment.video import calibration
    from ._messages import file_option_words
    from .figures import entry_without

    name, options = text, {}
    if not Path(text).exists() and "," in text:
        name, *items = text.split(",")
        for item in items:
            key, sep, value = (part.strip() for part in item.partition("="))
            if not sep or key not in CALIBRATION_KEYS:
                raise UsageError(f"--calibration: {item[:60]!r} in {text[:200]!r} is not KEY=VALUE with KEY "
                                 f"one of {', '.join(CALIBRATION_KEYS)}")
            options[key] = value
        if options.get("length_unit", "m") not in LENGTH_UNITS:
            unit, allowed = options["length_unit"][:60], ", ".join(LENGTH_UNITS)
            raise UsageError(f"--calibration: length_unit={unit!r} is not allowed; choose {allowed}")
    try:
        return calibration.from_trk(name, **options)
    except InputError as exc:  # a choice of the reader, named by the comma option after the file
        words = file_option_words(exc, lambda key: entry_without(text, key))
        raise UsageError(f"--calibration: {words}") from None


def _calibration(args):
    from ..experiment.video import calibration

    given = [name for name, value in (("--calibration", args.calibration), ("--origin", args.origin),
                                      ("--points", args.points)) if value is not None]
    if len(given) > 1:
        raise UsageError(f"{' and '.join(given)}: give one calibration, not several")
    if args.origin is None and (args.scale is not None or args.angle is not None):
        raise UsageError("--scale/--angle: they need --origin X,Y")
    if args.points is None and args.distance is not None:
        raise UsageError("--distance: it needs --points X1,Y1,X2,Y2")
    if args.calibration is not None:
        return _calibration_project(args.calibration)
    if args.origin is not None:
        if args.scale is None:
            raise UsageError("--origin: it needs --scale PX_PER_M")
        return calibration.fixed(args.origin, args.scale, args.angle or 0.0)
    if args.points is not None:
        if args.distance is None:
            raise UsageError("--points: it needs --distance M")
        return calibration.from_points(args.points[:2], args.points[2:], args.distance)
    return None


def _colour(text):
    if text is None:
        return None
    if "," in text:
        return numbers(3, "R,G,B", "0-255")(text)
    return text


def _words(exc: Exception) -> str:
    # API names in the messages -> the flags the user typed
    text = str(exc)
    for api, flag in (("start_frame", "--start-frame"), ("end_frame", "--end-frame"), ("roi:", "--roi:"),
                      ("first:", "--first:"), ("colour:", "--colour:"), ("frame_rate_hz", "--fps")):
        text = text.replace(api, flag)
    return text


def cmd_track_video(args) -> int:
    from ..experiment.video import track, write_video_trk
    from ..experiment.video.calibration import is_fixed

    trk = check_file(args.trk, "--trk", (".trk",), replace=True) if args.trk is not None else None
    csv = check_file(args.csv, "--csv", CSV_FORMATS, replace=True) if args.csv is not None else None
    overlay = (check_file(args.overlay, "--overlay", (".mp4",), replace=True) if args.overlay is not None
               else None)
    try:
        coords = _calibration(args)
        if trk is not None and coords is not None and not is_fixed(coords):
            raise UsageError(f"--trk: the calibration {args.calibration} has key frames; a project written "
                             "here holds one fixed coordinate system")
        bar = _Bar(args.progress)
        try:
            result = track(args.video, start_frame=args.start_frame, end_frame=args.end_frame,
                           roi=args.roi, first=args.first, colour=_colour(args.colour),
                           background=args.background, progress=bar)
        finally:
            bar.close()
    except ValueError as exc:
        raise UsageError(_words(exc)) from None
    replaced = [p for p in (trk, csv, overlay) if p is not None and p.exists()]
    if trk is not None:
        write_video_trk(trk, result, coords=coords)
    if csv is not None:
        from .._io import atomic_path

        with atomic_path(csv) as tmp:
            result.data(coords).to_csv(tmp, index=False, float_format="%.6f")
    if overlay is not None:
        from ..experiment.video.overlay import write_overlay

        write_overlay(overlay, result)
    note_replaced(replaced)
    if result.ambiguous:
        print(f"ringwing: warning: two paths were equally plausible; the track took the one with the larger "
              f"detections (the other: frames {_frames(result.settings['rival_frames'])}); give --first X,Y "
              "or --colour to choose", file=sys.stderr)
    if args.json:
        print(json.dumps(result.to_dict(coords), allow_nan=False))
    else:
        print(_summary(result, coords))
    return 0


def _frames(frames) -> str:
    return f"{frames[0]} to {frames[-1]}" if frames else "none"


def _summary(result, coords) -> str:
    import numpy as np

    counts = result.counts()
    info = result.video
    lines = [f"{info.path}: {info.width}x{info.height}, {plain(round(info.frame_rate_hz, 3))} fps, "
             f"frames {result.settings['start_frame']} to {result.settings['end_frame']}",
             f"found {counts['found']}, bridged {counts['bridged']} (estimated), missing {counts['missing']}"]
    notes = (("the camera moves (frames aligned on the first sampled)", "camera_moves"),
             ("the exposure changes (corrected)", "exposure_changes"))
    camera = [what for what, key in notes if result.settings.get(key)]
    if camera:
        lines.append("; ".join(camera))
    found = result.found
    if found.any():
        first, last = result.frame[found][[0, -1]]
        lines.append(f"found from frame {first} to {last}; median confidence "
                     f"{float(np.median(result.confidence[found])):.2f}")
    if coords is not None:
        x_m, y_m = result.world(coords)
        index = np.flatnonzero(found)
        if index.size:
            a, b = index[0], index[-1]
            lines.append(f"world: ({x_m[a]:.3f}, {y_m[a]:.3f}) m at frame {result.frame[a]} to "
                         f"({x_m[b]:.3f}, {y_m[b]:.3f}) m at frame {result.frame[b]}")
    return "\n".join(lines)


def cmd_spin_rate(args) -> int:
    from ..experiment.video import spin_rate

    bar = _Bar(args.progress)
    try:
        result = spin_rate(args.video, roi=args.roi, frame_rate_hz=args.fps, start_frame=args.start_frame,
                           end_frame=args.end_frame, progress=bar)
    except ValueError as exc:
        raise UsageError(_words(exc)) from None
    finally:
        bar.close()
    if args.json:
        print(json.dumps(result.to_dict(), allow_nan=False))
        return 0
    passes = ", ".join(f"{f:.1f}" for f in result.pass_frames)
    print(f"spin {result.spin_hz:.3f} +- {result.uncertainty_hz:.3f} Hz at {plain(result.frame_rate_hz)} fps "
          f"(frames {result.start_frame} to {result.end_frame}, brightness of the {result.signal_source})")
    print(f"passes: {len(result.pass_frames)} at frames {passes}")
    print(f"checks: from the passes {result.passes_hz:.3f} +- {result.passes_uncertainty_hz:.3f} Hz, "
          f"spectral peak {result.spectral_hz:.3f} Hz")
    return 0


COMMANDS = {"track-video": cmd_track_video, "spin-rate": cmd_spin_rate}

__all__ = ["COMMANDS", "DESCRIPTIONS", "build"]
