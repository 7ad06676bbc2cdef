"""The calibration target: a chessboard counted as OpenCV counts it, and its corners in one image.

``findChessboardCorners`` (OpenCV, calib3d) takes the *inner* corners of the board, columns by
rows (a board of 10 x 7 squares has 9 x 6 inner corners), and returns them row by row, each row
along the columns.  The board's own points (:meth:`Board.object_points`) follow that order, in
metres on the plane z = 0, as OpenCV's ``calibration.cpp`` sample builds them
(``calcChessboardCorners``: ``(j*squareSize, i*squareSize, 0)`` for row ``i``, column ``j``).
The corners are refined with ``cornerSubPix`` with ``winSize`` 11 (half the side: a 23 x 23 px window),
the sample's default.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass

import numpy as np

#: ``findChessboardCorners`` flags of OpenCV's calibration sample (adaptive threshold, normalised
#: image, a quick check that rejects images without a board before the full search).
FIND_FLAGS_NAMES = ("CALIB_CB_ADAPTIVE_THRESH", "CALIB_CB_NORMALIZE_IMAGE", "CALIB_CB_FAST_CHECK")
#: ``cornerSubPix``: ``winSize`` (half the window's side, px), and its stop criteria (30 iterations or a
#: 0.0001 px move), as OpenCV's calibration sample.
SUBPIX_HALF_WINDOW_PX = 11
SUBPIX_ITERATIONS = 30
SUBPIX_EPS_PX = 1e-4
_SIZE = re.compile(r"^\s*(\d+)\s*[xX]\s*(\d+)\s*$")


@dataclass(frozen=True)
class Board:
    """A chessboard: inner corners per row (``columns``) and per column (``rows``), square side.

    Raises
    ------
    ValueError
        Fewer than 2 inner corners either way, or a square side that is not a finite number > 0.
    """

    columns: int
    rows: int
    square_m: float

    def __post_init__(self):
        for name in ("columns", "rows"):
            value = getattr(self, name)
            if isinstance(value, bool) or not isinstance(value, int) or value < 2:
                raise ValueError(
                    f"board: {name} {value!r} is not allowed; a whole number of inner corners >= 2"
                )
        if (
            isinstance(self.square_m, bool)
            or not isinstance(self.square_m, (int, float))
            or not math.isfinite(self.square_m)
            or self.square_m <= 0
        ):
            raise ValueError(f"board: square {self.square_m!r} m is not allowed; a finite side > 0 m")

    @classmethod
    def parse(cls, text: str, square_m: float) -> Board:
        """A board from ``"COLSxROWS"`` (inner corners, as ``findChessboardCorners`` counts them)."""
        match = _SIZE.match(str(text))
        if match is None:
            raise ValueError(f"board: {text!r} is not COLSxROWS (inner corners, e.g. 9x6)")
        return cls(int(match.group(1)), int(match.group(2)), float(square_m))

    @property
    def size(self) -> tuple[int, int]:
        """``(columns, rows)``: OpenCV's ``patternSize``."""
        return (self.columns, self.rows)

    @property
    def label(self) -> str:
        return f"{self.columns}x{self.rows}"

    def object_points(self) -> np.ndarray:
        """The inner corners on the board, (columns*rows, 3) in metres, in OpenCV's order."""
        j, i = np.meshgrid(np.arange(self.columns), np.arange(self.rows))
        points = np.zeros((self.columns * self.rows, 3))
        points[:, 0] = j.ravel() * self.square_m
        points[:, 1] = i.ravel() * self.square_m
        return points


def find_corners(gray: np.ndarray, board: Board) -> np.ndarray | None:
    """The board's inner corners in one 8-bit grey image, sub-pixel, (n, 2) px; None if not found.

    Parameters
    ----------
    gray : numpy.ndarray
        (height, width) ``uint8``: a grey image or a video frame's luma, in 8-bit levels.
    board : Board
    """
    from ..video._deps import require

    cv2 = require("cv2")
    gray = np.ascontiguousarray(gray, dtype=np.uint8)
    flags = 0
    for name in FIND_FLAGS_NAMES:
        flags |= getattr(cv2, name)
    found, corners = cv2.findChessboardCorners(gray, board.size, flags=flags)
    if not found or corners is None:
        return None
    half = SUBPIX_HALF_WINDOW_PX
    criteria = (cv2.TERM_CRITERIA_EPS + cv2.TERM_CRITERIA_COUNT, SUBPIX_ITERATIONS, SUBPIX_EPS_PX)
    corners = cv2.cornerSubPix(
        gray, corners.reshape(-1, 1, 2).astype(np.float32), (half, half), (-1, -1), criteria
    )
    return np.asarray(corners, dtype=float).reshape(-1, 2)


def other_board_size(gray: np.ndarray, board: Board) -> tuple[int, int] | None:
    """The inner-corner size of a chessboard seen where ``board`` is not found, or None.

    OpenCV's sector-based detector (``findChessboardCornersSBWithMeta`` with ``CALIB_CB_LARGER``,
    from a 3x3 pattern up) reports the size of whatever board it finds; it is (larger, smaller),
    since a board seen turned swaps the two.  A size within the given board's may be a part of it
    (a board half out of the image); a larger one is another board.
    """
    from ..video._deps import require

    cv2 = require("cv2")
    gray = np.ascontiguousarray(gray, dtype=np.uint8)
    found, _, meta = cv2.findChessboardCornersSBWithMeta(gray, (3, 3), cv2.CALIB_CB_LARGER)
    if not found or meta is None or meta.ndim != 2:
        return None
    size = tuple(sorted((int(meta.shape[0]), int(meta.shape[1])), reverse=True))
    return None if size == tuple(sorted(board.size, reverse=True)) else size


def fits_inside(size: tuple[int, int], board: Board) -> bool:
    """Whether a board of ``size`` inner corners can be a part of ``board`` (either way round)."""
    larger, smaller = sorted(board.size, reverse=True)
    return size[0] <= larger and size[1] <= smaller
