"""Camera commands of ``ringwing`` (issue 15, ``ringwing.experiment.camera``; docs/cameras.md).

``camera calibrate`` finds a chessboard in images or videos and calibrates the camera
(``calibrateCamera``), ``camera stereo`` calibrates a camera pair from simultaneous views
(``stereoCalibrate``), ``camera undistort`` maps a pixel track through a calibration and
``triangulate`` turns two cameras' tracks into 3-D points with their uncertainties, finding the
time offset between the cameras from the tracks.  Calibrations are OpenCV FileStorage files.
Outputs are checked before any work and written whole; bad input is one line and exit code 2.
"""

from __future__ import annotations

import json
import math
from dataclasses import replace

from ._outputs import CSV_FORMATS, check_file, note_replaced
from ._parser import UsageError, number

DESCRIPTIONS = {
    "camera calibrate": "a camera's intrinsics and lens distortion from a chessboard in images or a video",
    "camera stereo": "two cameras' relative pose from simultaneous chessboard images (stereo calibration)",
    "camera undistort": "a pixel track (track-video CSV, Tracker .trk) through a camera's calibration",
    "triangulate": "two cameras' tracks to 3-D points with covariances; their time offset found from them",
}
#: Suffixes of OpenCV FileStorage files.
STORAGE_FORMATS = (".yaml", ".yml", ".xml", ".json")


def _board_flags(parser) -> None:
    parser.add_argument(
        "--board",
        required=True,
        metavar="COLSxROWS",
        help="inner corners of the chessboard, as OpenCV's findChessboardCorners counts them "
        "(a board of 10x7 squares: 9x6)",
    )
    parser.add_argument(
        "--square", required=True, type=number("m"), metavar="M", help="side of one square, m"
    )


def build(sub) -> None:
    """Add ``camera`` (calibrate, stereo, undistort) and ``triangulate`` to ``sub``."""
    group = sub.add_parser(
        "camera", description="camera commands: calibrate, stereo, undistort (docs/cameras.md)."
    )
    inner = group.add_subparsers(
        dest="camera_command", metavar="SUBCOMMAND", parser_class=type(group), title="subcommands"
    )
    cal = inner.add_parser(
        "calibrate",
        description=DESCRIPTIONS["camera calibrate"]
        + ": calibrateCamera with sub-pixel corners; each view's reprojection error.",
    )
    cal.add_argument(
        "inputs",
        nargs="+",
        metavar="IMAGE_OR_VIDEO",
        help="images of the board, or videos of it moving (frames sampled evenly)",
    )
    _board_flags(cal)
    cal.add_argument(
        "--out",
        metavar="CAM.yaml",
        help="write the calibration as an OpenCV FileStorage file (.yaml, .yml, .xml, .json; an "
        "existing file is replaced, and named on stderr)",
    )
    cal.add_argument(
        "--json",
        action="store_true",
        help="print rms_px, camera_matrix, distortion, image_size, views_used, views_rejected",
    )

    st = inner.add_parser(
        "stereo",
        description=DESCRIPTIONS["camera stereo"] + ": stereoCalibrate with each "
        "camera calibrated on its own views first.",
    )
    st.add_argument("--left", nargs="+", required=True, metavar="IMAGE", help="the left camera's images")
    st.add_argument(
        "--right",
        nargs="+",
        required=True,
        metavar="IMAGE",
        help="the right camera's images, taken at the same moments, in the same order",
    )
    _board_flags(st)
    st.add_argument(
        "--out",
        metavar="STEREO.yaml",
        help="write M1 D1 M2 D2 R T E F as an OpenCV FileStorage file (an existing file is replaced)",
    )
    st.add_argument(
        "--json",
        action="store_true",
        help="print rms_px, rotation, translation_m, baseline_m, left and right",
    )

    un = inner.add_parser(
        "undistort", description=DESCRIPTIONS["camera undistort"] + " (undistortPoints, P=K)."
    )
    un.add_argument("track", metavar="TRACK", help="a ringwing track-video CSV or a Tracker .trk/.trz")
    un.add_argument("--camera", required=True, metavar="CAM.yaml", help="the camera's calibration")
    un.add_argument("--track-name", metavar="NAME", help="the Tracker track (a project with several)")
    un.add_argument(
        "--trk-name", metavar="NAME", help="the project (.trk entry) of a .trz that holds several"
    )
    un.add_argument(
        "--csv", metavar="OUT.csv", help="write frame,t_s,x_px,y_px (undistorted; replaced if it exists)"
    )
    un.add_argument("--json", action="store_true", help="print frame, t_s, x_px, y_px as one JSON object")

    tri = sub.add_parser(
        "triangulate",
        description=DESCRIPTIONS["triangulate"] + ": triangulatePoints in the "
        "left camera's frame (x right, y down, z along its view, m).",
    )
    tri.add_argument(
        "track_a",
        metavar="TRACK_A",
        help="the left camera's track (track-video CSV or Tracker .trk/.trz), optionally followed by "
        ",track=NAME (the Tracker track of a project with several) and ,trk=NAME (the project of a .trz "
        "holding several)",
    )
    tri.add_argument("track_b", metavar="TRACK_B", help="the right camera's track (as TRACK_A)")
    tri.add_argument("--stereo", required=True, metavar="STEREO.yaml", help="the pair's calibration")
    tri.add_argument(
        "--time-offset",
        type=number("s"),
        metavar="S",
        help="TRACK_B's clock minus TRACK_A's, s (default: found from the tracks to a fraction of a frame)",
    )
    tri.add_argument(
        "--sigma-px",
        type=number("px"),
        metavar="PX",
        help="one-sigma uncertainty of each pixel coordinate (default: each camera's reprojection "
        "error from the stereo file, else 0.5 px)",
    )
    tri.add_argument(
        "--world-points",
        metavar="POINTS.csv",
        help="known points (the launcher, floor marks): x_m,y_m,z_m in the world frame and x_px,y_px where "
        "the left camera sees them; the output is then in that frame (solvePnP)",
    )
    tri.add_argument(
        "--t0",
        type=number("s"),
        default=0.0,
        metavar="S",
        help="the launch's time on TRACK_A's clock: t_s is then time since launch (default: 0)",
    )
    tri.add_argument(
        "--csv",
        metavar="OUT.csv",
        help="write frame,t_s,x_m,y_m,z_m,sigma_m, sigma_x_m,sigma_y_m,sigma_z_m (ringwing compare reads "
        "them), the covariance and the residual (replaced if it exists)",
    )
    tri.add_argument(
        "--json",
        action="store_true",
        help="print frame, t_s, x_m, y_m, z_m, sigma_m, time_offset_s as one JSON object",
    )


def _board(args):
    from ..experiment.camera import Board

    if not args.square > 0:
        raise UsageError(f"--square: {args.square:g} m is not allowed; the side of a square is > 0 m")
    try:
        return Board.parse(args.board, args.square)
    except ValueError:
        raise UsageError(
            f"--board: {args.board!r} is not COLSxROWS (inner corners, e.g. 9x6, each >= 2)"
        ) from None


def _opencv_errors(function, *args, **kwargs):
    """Call ``function``; an OpenCV failure becomes one line (cv2.error is not a ValueError)."""
    import cv2

    try:
        return function(*args, **kwargs)
    except cv2.error as error:
        lines = [line for line in str(error).splitlines() if line.strip()]
        raise ValueError(f"OpenCV: {lines[-1].strip() if lines else 'failed'}") from None


def _out(args, flag="--out"):
    value = getattr(args, flag.lstrip("-"))
    return check_file(value, flag, STORAGE_FORMATS, replace=True) if value is not None else None


def _summary(model, label="camera") -> list[str]:
    k = model.camera_matrix
    lines = [
        f"{label}: {model.image_size[0]}x{model.image_size[1]} px, RMS reprojection error "
        f"{model.rms_px:.3f} px over {len(model.views)} views",
        f"  fx {k[0, 0]:.2f} px, fy {k[1, 1]:.2f} px, cx {k[0, 2]:.2f} px, cy {k[1, 2]:.2f} px",
        "  distortion k1 k2 p1 p2 k3: " + " ".join(f"{v:+.5f}" for v in model.distortion),
    ]
    lines += [f"  {name}: {rms:.3f} px" for name, rms in model.views]
    lines += [f"  rejected {name}: {reason}" for name, reason in model.rejected]
    return lines


def cmd_calibrate(args) -> int:
    from ..experiment.camera import calibrate
    from ..experiment.camera.sources import read_all
    from ..experiment.camera.storage import write_camera

    out = _out(args)
    board = _board(args)
    views = _opencv_errors(read_all, args.inputs, board)
    model = _opencv_errors(calibrate, views, board)
    replaced = [out] if out is not None and out.exists() else []
    if out is not None:
        write_camera(out, model)
        note_replaced(replaced)
    if args.json:
        print(json.dumps(model.to_dict(), allow_nan=False))
    else:
        print("\n".join(_summary(model)))
    return 0


def cmd_stereo(args) -> int:
    from ..experiment.camera import stereo_calibrate
    from ..experiment.camera.sources import read_views
    from ..experiment.camera.storage import write_stereo

    out = _out(args)
    board = _board(args)
    if len(args.left) != len(args.right):
        raise UsageError(
            f"--left/--right: {len(args.left)} left and {len(args.right)} right images are not pairs; "
            "give the simultaneous images of both cameras in the same order"
        )
    left = [v for path in args.left for v in _opencv_errors(read_views, path, board, videos=False)]
    right = [v for path in args.right for v in _opencv_errors(read_views, path, board, videos=False)]
    stereo = _opencv_errors(stereo_calibrate, left, right, board)
    replaced = [out] if out is not None and out.exists() else []
    if out is not None:
        write_stereo(out, stereo)
        note_replaced(replaced)
    if args.json:
        print(json.dumps(stereo.to_dict(), allow_nan=False))
        return 0
    t = stereo.translation_m
    print(
        f"stereo: RMS reprojection error {stereo.rms_px:.3f} px over {len(stereo.pairs)} pairs; baseline "
        f"{stereo.baseline_m:.4f} m, T = ({t[0]:+.4f}, {t[1]:+.4f}, {t[2]:+.4f}) m"
    )
    for name, reason in stereo.rejected:
        print(f"  rejected {name}: {reason}")
    print("\n".join(_summary(stereo.left, "left") + _summary(stereo.right, "right")))
    return 0


def _csv_rows(path, header, rows) -> None:
    from .._io import atomic_path

    with atomic_path(path) as tmp:
        lines = [",".join(header)] + [
            ",".join(repr(float(v)) if not isinstance(v, int) else str(v) for v in row) for row in rows
        ]
        tmp.write_text("\n".join(lines) + "\n", encoding="utf-8")


def cmd_undistort(args) -> int:
    from ..experiment.camera.storage import read_camera
    from ..experiment.camera.tracks import read_pixel_track, undistort

    out = check_file(args.csv, "--csv", CSV_FORMATS, replace=True) if args.csv is not None else None
    model = _opencv_errors(read_camera, args.camera)
    from ..errors import InputError
    from ._messages import reader_flag_words

    if args.trk_name is not None and not args.track.lower().endswith((".trz", ".zip")):
        raise UsageError(f"--trk-name: applies to a .trz (a zip of Tracker projects), not {args.track!r}")
    try:
        track = undistort(read_pixel_track(args.track, track=args.track_name, trk=args.trk_name), model)
    except InputError as exc:  # a choice of the reader (the .trz's project), named by its flag
        raise UsageError(reader_flag_words(exc)) from None
    if out is not None:
        replaced = [out] if out.exists() else []
        _csv_rows(
            out,
            ("frame", "t_s", "x_px", "y_px"),
            zip((int(f) for f in track.frame), track.t_s, track.x_px, track.y_px, strict=True),
        )
        note_replaced(replaced)
    result = {
        "frame": [int(f) for f in track.frame],
        "t_s": [float(v) for v in track.t_s],
        "x_px": [float(v) for v in track.x_px],
        "y_px": [float(v) for v in track.y_px],
    }
    if args.json:
        print(json.dumps(result, allow_nan=False))
    else:
        print(
            f"{track.source}: {len(track.t_s)} positions undistorted with {args.camera} "
            f"({model.image_size[0]}x{model.image_size[1]} px)"
        )
    return 0


#: Comma options of a triangulated track, ``TRACK,track=NAME,trk=NAME``: the Tracker track and the
#: project of a ``.trz`` holding several.
TRACK_KEYS = ("track", "trk")


def _pixel_track(text: str, what: str):
    """``TRACK[,track=NAME][,trk=NAME]`` read as a pixel track; a reader's choice named by its option."""
    from pathlib import Path

    from ..errors import InputError
    from ..experiment.camera.tracks import read_pixel_track
    from ._messages import file_option_words
    from .figures import entry_without

    name, options = text, {}
    if not Path(text).exists() and "," in text:
        name, *items = text.split(",")
        for item in items:
            key, sep, value = (part.strip() for part in item.partition("="))
            if not sep or key not in TRACK_KEYS or not value:
                raise UsageError(
                    f"{what}: {item[:60]!r} in {text[:200]!r} is not KEY=VALUE with KEY one of "
                    f"{', '.join(TRACK_KEYS)}"
                )
            options[key] = value
        if "trk" in options and not name.lower().endswith((".trz", ".zip")):
            raise UsageError(f"{what}: trk= applies to a .trz (a zip of Tracker projects), not {name!r}")
    try:
        return read_pixel_track(name, **options)
    except InputError as exc:  # a choice of the reader, named by the comma option after the file
        raise UsageError(f"{what}: {file_option_words(exc, lambda key: entry_without(text, key))}") from None


def cmd_triangulate(args) -> int:
    from ..experiment.camera.storage import read_stereo
    from ..experiment.camera.sync import find_time_offset, triangulate_tracks

    out = check_file(args.csv, "--csv", CSV_FORMATS, replace=True) if args.csv is not None else None
    if args.sigma_px is not None and not args.sigma_px > 0:
        raise UsageError(f"--sigma-px: {args.sigma_px:g} px is not allowed; it must be > 0 px")
    stereo = _opencv_errors(read_stereo, args.stereo)
    a = _pixel_track(args.track_a, "TRACK_A")
    b = _pixel_track(args.track_b, "TRACK_B")
    a.check_calibration(stereo.left, "left")
    b.check_calibration(stereo.right, "right")
    if args.sigma_px is not None:
        sigma = (args.sigma_px, args.sigma_px)
    else:
        sigma = tuple(m.rms_px if m.rms_px else 0.5 for m in (stereo.left, stereo.right))
    found = None
    if args.time_offset is None:
        found = find_time_offset(stereo, a, b, sigma_px=math.sqrt(sigma[0] * sigma[1]))
        offset = found.offset_s
    else:
        offset = args.time_offset
    result = triangulate_tracks(stereo, a, b, offset, sigma)
    pose = None
    if args.world_points is not None:
        from ..experiment.camera import solve_pose
        from ..experiment.camera.tracks import read_world_points

        pose = _opencv_errors(solve_pose, stereo.left, *read_world_points(args.world_points))
        result = result.in_world(pose, args.t0)
    elif args.t0:
        result = replace(result, t_s=result.t_s - args.t0)
    if out is not None:
        replaced = [out] if out.exists() else []
        _csv_rows(out, *result.rows())
        note_replaced(replaced)
    payload = result.to_dict()
    payload["sigma_px"] = list(sigma)
    if pose is not None:
        payload["pose_rms_px"] = pose.rms_px
        payload["left_camera_position_m"] = pose.position_m.tolist()
    if found is not None:
        payload["time_offset_sigma_s"] = None if math.isnan(found.sigma_s) else found.sigma_s
        payload["time_offset_frames"] = found.frames
    if args.json:
        print(json.dumps(payload, allow_nan=False))
        return 0
    how = (
        "given"
        if found is None
        else (
            f"found from the tracks, +- {found.sigma_s * 1e3:.3f} ms ({found.frames:+.3f} of A's frames)"
            if math.isfinite(found.sigma_s)
            else "found from the tracks (not determined: the residual does not curve)"
        )
    )
    print(f"time offset (B - A): {offset:+.6f} s, {how}")
    print(
        f"{len(result.t_s)} points triangulated, median sigma {float(_median(result.sigma_m)) * 1e3:.2f} mm, "
        f"median residual {float(_median(result.residual_px)):.3f} px ({result.coordinates} frame, m)"
    )
    return 0


def _median(values):
    import numpy as np

    return np.median(values)


def cmd_camera(args) -> int:
    """``ringwing camera SUBCOMMAND``."""
    commands = {"calibrate": cmd_calibrate, "stereo": cmd_stereo, "undistort": cmd_undistort}
    if getattr(args, "camera_command", None) is None:
        raise UsageError("camera: choose a subcommand: calibrate, stereo, undistort (ringwing camera --help)")
    return commands[args.camera_command](args)


COMMANDS = {"camera": cmd_camera, "triangulate": cmd_triangulate}

__all__ = ["COMMANDS", "DESCRIPTIONS", "build"]
