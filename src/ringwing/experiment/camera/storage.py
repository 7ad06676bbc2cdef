"""Camera calibrations in OpenCV's own FileStorage files (YAML, or XML/JSON by the file's suffix).

Written with ``cv2.FileStorage`` under the keys OpenCV's samples use, so OpenCV and the tools
that read its files read ours:

* one camera, as ``samples/cpp/calibration.cpp`` writes it: ``image_width``, ``image_height``,
  ``board_width``, ``board_height``, ``square_size``, ``flags``, ``camera_matrix``,
  ``distortion_coefficients``, ``avg_reprojection_error``, ``per_view_reprojection_errors``,
  ``extrinsic_parameters`` (rvec and tvec per view), ``nframes``; ours beside them:
  ``view_names``, ``rejected_views``, ``rejected_reasons``, ``generator``;
* a stereo pair, as ``samples/cpp/stereo_calib.cpp`` writes its ``intrinsics.yml`` (``M1``,
  ``D1``, ``M2``, ``D2``) and ``extrinsics.yml`` (``R``, ``T``), in one file, with
  ``image_width``, ``image_height``, ``rms``, ``E``, ``F`` and the cameras' own reprojection
  errors (and ``image_width_2``, ``image_height_2`` when the right camera's size differs).

Read back from files OpenCV wrote (the shipped ``left_intrinsics.yml`` of its samples), from
ours, and from files whose matrices are plain ``rows``/``cols``/``data`` maps instead of
``!!opencv-matrix`` (ROS's ``camera_calibration`` writes them so).  A file is written whole or not
at all (a temporary file renamed onto it).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ... import _io
from ..video._deps import require
from .board import Board
from .intrinsics import CameraModel

GENERATOR = "ringwing camera calibrate"
#: Largest calibration file read, bytes: a camera with 1,000 views (their poses and errors) takes
#: about 200 kB; OpenCV's parser holds the whole file in memory.
MAX_CAMERA_BYTES = 10_000_000


def _open(path, cv2):
    path = Path(path)
    if not path.exists():
        raise ValueError(f"{path}: no such file")
    if path.is_dir():
        raise ValueError(f"{path}: is a folder, not a calibration file")
    _io.read_limited(path, MAX_CAMERA_BYTES, "a camera calibration file")  # refuses a larger file
    try:
        storage = cv2.FileStorage(str(path), cv2.FILE_STORAGE_READ)
    except (cv2.error, SystemError) as error:  # the binding's constructor wraps a parse error in SystemError
        cause = error.__cause__ or error.__context__ or error
        lines = [line.strip() for line in str(cause).splitlines() if line.strip()]
        reason = lines[-1] if lines else "unreadable"
        raise ValueError(f"{path}: not an OpenCV FileStorage file (YAML, XML or JSON): {reason}") from None
    if not storage.isOpened():
        raise ValueError(f"{path}: not an OpenCV FileStorage file (YAML, XML or JSON)")
    return storage


def _unreadable(path, error) -> ValueError:
    """A ``ValueError`` naming the file for what OpenCV's nodes raised on a damaged file."""
    if isinstance(error, ValueError) and str(error).startswith(str(path)):
        return error  # already ours
    lines = [line.strip() for line in str(error).splitlines() if line.strip()]
    return ValueError(
        f"{path}: not a camera calibration OpenCV can read ({lines[-1] if lines else 'unreadable'})"
    )


def _whole_matrix(node) -> bool:
    """Whether an ``!!opencv-matrix`` node has integer rows and cols, a one-channel type and their data.

    OpenCV's ``FileNode.mat()`` on a matrix without its ``cols`` (or with too little data) writes
    past its buffer and corrupts the heap (opencv-python 5.1, found by tests/test_reader_fuzz.py):
    it is called only on whole matrices.
    """
    rows, cols, dt, data = (node.getNode(k) for k in ("rows", "cols", "dt", "data"))
    if not (rows.isInt() and cols.isInt() and dt.isString() and data.isSeq()):
        return False
    n_rows, n_cols = int(rows.real()), int(cols.real())
    return (
        dt.string() in ("u", "c", "w", "s", "i", "f", "d")
        and 0 < n_rows * n_cols == data.size()
        and (0 < n_rows <= 10_000 and 0 < n_cols <= 10_000)
    )


def _matrix(storage, key: str, path, cv2, *, required: bool = True):
    node = storage.getNode(key)
    if node.empty() or node.isNone():
        if required:
            raise ValueError(f"{path}: no {key!r} in the file (keys: {', '.join(storage.root().keys())})")
        return None
    value = None
    if node.isMap() and not node.getNode("dt").empty():  # !!opencv-matrix: rows, cols, dt, data
        if not _whole_matrix(node):
            raise ValueError(f"{path}: {key!r} is not a whole matrix (rows, cols, dt and rows x cols data)")
        try:
            value = node.mat()
        except cv2.error:
            value = None
    elif node.isMap():  # rows/cols/data without the !!opencv-matrix tag (ROS)
        rows, cols, data = (node.getNode(k) for k in ("rows", "cols", "data"))
        if not (rows.empty() or cols.empty() or data.empty()) and data.isSeq():
            values = [data.at(i).real() for i in range(data.size())]
            shape = (int(rows.real()), int(cols.real()))
            if len(values) == shape[0] * shape[1]:
                value = np.array(values, dtype=float).reshape(shape)
    elif node.isSeq():
        value = np.array([node.at(i).real() for i in range(node.size())], dtype=float)
    if value is None:
        raise ValueError(f"{path}: {key!r} is not a matrix")
    return np.asarray(value, dtype=float)


def _number(storage, key: str):
    node = storage.getNode(key)
    return None if node.empty() or node.isNone() else float(node.real())


def _strings(storage, key: str) -> list[str]:
    node = storage.getNode(key)
    if node.empty() or not node.isSeq():
        return []
    return [node.at(i).string() for i in range(node.size())]


def _image_size(storage, path, *, required: bool):
    width, height = _number(storage, "image_width"), _number(storage, "image_height")
    if width is None or height is None:
        if required:
            raise ValueError(
                f"{path}: no image_width and image_height: the file does not say which image size "
                "it calibrates"
            )
        return None
    return (int(width), int(height))


def read_camera(path) -> CameraModel:
    """A camera calibration from a FileStorage file (module docstring).

    Raises
    ------
    ValueError
        Not a FileStorage file, no ``camera_matrix`` / ``distortion_coefficients`` / image size, or
        values that are not a camera.
    """
    cv2 = require("cv2")
    storage = _open(path, cv2)
    try:
        k = _matrix(storage, "camera_matrix", path, cv2)
        d = _matrix(storage, "distortion_coefficients", path, cv2)
        size = _image_size(storage, path, required=True)
        per_view = _matrix(storage, "per_view_reprojection_errors", path, cv2, required=False)
        names = _strings(storage, "view_names")
        rejected = list(
            zip(_strings(storage, "rejected_views"), _strings(storage, "rejected_reasons"), strict=False)
        )
        board = None
        width, height, square = (
            _number(storage, k_) for k_ in ("board_width", "board_height", "square_size")
        )
        if width and height and square:
            board = Board(int(width), int(height), square)
        extra = {"flags": _number(storage, "flags"), "generator": storage.getNode("generator").string()}
        rms = _number(storage, "avg_reprojection_error")
    except (cv2.error, ValueError, OverflowError, TypeError) as error:
        raise _unreadable(path, error) from None
    finally:
        storage.release()
    views = ()
    if per_view is not None:
        errors = per_view.reshape(-1)
        names = names if len(names) == errors.size else [f"view {i + 1}" for i in range(errors.size)]
        views = tuple(zip(names, (float(e) for e in errors), strict=True))
    try:
        return CameraModel(k, d, size, rms, views, tuple(rejected), board, extra)
    except ValueError as error:
        raise ValueError(f"{path}: {error}") from None


def _atomic(path):
    from ..._io import atomic_path

    return atomic_path(path)


def write_camera(path, model: CameraModel) -> Path:
    """Write a camera calibration as OpenCV's calibration sample does (module docstring)."""
    cv2 = require("cv2")
    path = Path(path)
    with _atomic(path) as tmp:
        storage = cv2.FileStorage(str(tmp), cv2.FILE_STORAGE_WRITE)
        try:
            storage.write("nframes", len(model.views))
            storage.write("image_width", int(model.image_size[0]))
            storage.write("image_height", int(model.image_size[1]))
            if model.board is not None:
                storage.write("board_width", model.board.columns)
                storage.write("board_height", model.board.rows)
                storage.write("square_size", float(model.board.square_m))
            storage.write("flags", int(model.extra.get("flags") or 0))
            storage.write("camera_matrix", model.camera_matrix)
            storage.write("distortion_coefficients", model.distortion.reshape(-1, 1))
            if model.rms_px is not None:
                storage.write("avg_reprojection_error", float(model.rms_px))
            if model.views:
                storage.write(
                    "per_view_reprojection_errors", np.array([e for _, e in model.views]).reshape(-1, 1)
                )
            if model.extra.get("extrinsic_parameters") is not None:
                storage.write(
                    "extrinsic_parameters", np.asarray(model.extra["extrinsic_parameters"], dtype=float)
                )
            _write_strings(storage, cv2, "view_names", [name for name, _ in model.views])
            _write_strings(storage, cv2, "rejected_views", [name for name, _ in model.rejected])
            _write_strings(storage, cv2, "rejected_reasons", [reason for _, reason in model.rejected])
            storage.write("generator", GENERATOR)
        finally:
            storage.release()
    return path


def _write_strings(storage, cv2, key: str, values) -> None:
    storage.startWriteStruct(key, cv2.FileNode_SEQ)
    for value in values:
        storage.write("", str(value))
    storage.endWriteStruct()


def write_stereo(path, stereo) -> Path:
    """Write a stereo calibration (:class:`~.stereo.StereoModel`): M1 D1 M2 D2 R T E F and the sizes."""
    cv2 = require("cv2")
    path = Path(path)
    with _atomic(path) as tmp:
        storage = cv2.FileStorage(str(tmp), cv2.FILE_STORAGE_WRITE)
        try:
            storage.write("image_width", int(stereo.left.image_size[0]))
            storage.write("image_height", int(stereo.left.image_size[1]))
            if stereo.right.image_size != stereo.left.image_size:  # two different cameras
                storage.write("image_width_2", int(stereo.right.image_size[0]))
                storage.write("image_height_2", int(stereo.right.image_size[1]))
            for key, model in (("1", stereo.left), ("2", stereo.right)):
                storage.write(f"M{key}", model.camera_matrix)
                storage.write(f"D{key}", model.distortion.reshape(1, -1))
                if model.rms_px is not None:
                    storage.write(f"rms{key}", float(model.rms_px))
            storage.write("R", stereo.rotation)
            storage.write("T", stereo.translation_m.reshape(3, 1))
            storage.write("E", stereo.essential)
            storage.write("F", stereo.fundamental)
            storage.write("rms", float(stereo.rms_px))
            _write_strings(storage, cv2, "pair_names", [name for name, _ in stereo.pairs])
            _write_strings(storage, cv2, "rejected_pairs", [name for name, _ in stereo.rejected])
            _write_strings(storage, cv2, "rejected_reasons", [reason for _, reason in stereo.rejected])
            storage.write("generator", "ringwing camera stereo")
        finally:
            storage.release()
    return path


def read_stereo(path):
    """A stereo calibration from a FileStorage file with M1 D1 M2 D2 R T (and the image size)."""
    from .stereo import StereoModel

    cv2 = require("cv2")
    storage = _open(path, cv2)
    try:
        matrices = {key: _matrix(storage, key, path, cv2) for key in ("M1", "D1", "M2", "D2", "R", "T")}
        size = _image_size(storage, path, required=True)
        width_2, height_2 = _number(storage, "image_width_2"), _number(storage, "image_height_2")
        size_2 = size if width_2 is None or height_2 is None else (int(width_2), int(height_2))
        rms = _number(storage, "rms")
        cams = [_number(storage, "rms1"), _number(storage, "rms2")]
    except (cv2.error, ValueError, OverflowError, TypeError) as error:
        raise _unreadable(path, error) from None
    finally:
        storage.release()
    try:
        left = CameraModel(matrices["M1"], matrices["D1"], size, cams[0])
        right = CameraModel(matrices["M2"], matrices["D2"], size_2, cams[1])
        return StereoModel(left, right, matrices["R"], matrices["T"].reshape(-1), rms)
    except ValueError as error:
        raise ValueError(f"{path}: {error}") from None
