"""One tracked point: frames, times and two world coordinates, with where they came from.

Every reader (Tracker ``.trk``/``.trz`` projects, Tracker's exported tables,
plain CSV) ends in :func:`build_track`, which checks the rows the same way:
a missing or non-numeric cell, a time that does not increase, or a frame number
that is not one or is given twice, is an error naming the file, the line (or the
Tracker element) and the column.  With
``drop_invalid=True`` such rows are dropped instead and counted in
``Track.provenance["dropped_rows"]``: nothing disappears unreported.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

#: Columns of :attr:`Track.data`, in order.
COLUMNS = ("frame", "t_s", "x_m", "y_m")
#: Largest frame number of a track: a billion frames are 190 days at 60 frames per second.
MAX_FRAME = 1_000_000_000


@dataclass(frozen=True)
class Track:
    """One tracked point in the world coordinates of its calibration.

    Attributes
    ----------
    name : str
        The track's name (Tracker's track name, or the one given for a CSV).
    data : pandas.DataFrame
        Columns ``frame`` (video frame number, nullable integer: a CSV
        without frames has ``<NA>``), ``t_s`` (s), ``x_m`` and ``y_m`` (m,
        x to the right and y up as Tracker shows them), one row per
        marked point in time order.
    source : str
        The file read.
    provenance : dict
        What the reader knew: format, units converted from, clip and
        coordinate settings, ``dropped_rows`` and their reasons.
    """

    name: str
    data: object
    source: str
    provenance: dict = field(default_factory=dict)

    @property
    def dropped_rows(self) -> int:
        """How many rows ``drop_invalid=True`` dropped (0 when nothing was dropped)."""
        return int(self.provenance.get("dropped_rows", 0))

    def to_dict(self) -> dict:
        """``{"name", "frame", "t_s", "x_m", "y_m"}`` with plain lists (``None`` for unknown frames)."""
        import pandas as pd

        frames = [None if pd.isna(f) else int(f) for f in self.data["frame"]]
        return {
            "name": self.name,
            "frame": frames,
            "t_s": [float(v) for v in self.data["t_s"]],
            "x_m": [float(v) for v in self.data["x_m"]],
            "y_m": [float(v) for v in self.data["y_m"]],
        }


def build_track(
    name: str,
    columns: dict,
    *,
    source: str,
    locations: list[str],
    problems: dict | None = None,
    drop_invalid: bool = False,
    provenance: dict | None = None,
    column_names: dict | None = None,
) -> Track:
    """Check parsed rows and make a :class:`Track`.

    Parameters
    ----------
    name : str
        Track name.
    columns : dict
        ``frame`` (floats, NaN for unknown), ``t_s``, ``x_m``, ``y_m``: equal-length arrays in SI units.
    source : str
        File named in the errors.
    locations : list of str
        Where each row is in the file (``"line 7"``, ``"framedata [12]"``), named in the errors.
    problems : dict, optional
        ``{(row, column): text}`` of cells the parser could not read (missing, non-numeric), so the
        error says what was there rather than just "NaN".
    drop_invalid : bool
        Drop bad rows (and count them) instead of raising.
    provenance : dict, optional
        Recorded with the track; the row counts are added to it.
    column_names : dict, optional
        The file's name of each column (``{"x_m": "x_cm"}``), for the errors; default the column.

    Raises
    ------
    ValueError
        For the first bad cell or the first time that does not increase, naming file, row and column.
    """
    import pandas as pd

    problems = dict(problems or {})
    n = len(locations)
    arrays = {c: np.asarray(columns[c], dtype=float) for c in COLUMNS}
    for column, values in arrays.items():
        if values.shape != (n,):
            raise ValueError(f"{source}: column {column!r} has {values.size} values for {n} rows")
    keep = np.ones(n, dtype=bool)
    reasons: dict[str, int] = {}

    def reject(row: int, message: str, reason: str):
        if not drop_invalid:
            raise ValueError(f"{source}: {locations[row]}: {message}")
        keep[row] = False
        reasons[reason] = reasons.get(reason, 0) + 1

    last = None  # the last kept row: times must increase from row to row, in file order
    seen_frames: dict[int, int] = {}
    for row in range(n):
        bad = next((c for c in ("t_s", "x_m", "y_m") if not np.isfinite(arrays[c][row])), None)
        if bad is not None:
            text = problems.get((row, bad), f"{float(arrays[bad][row])!r}")
            shown = (column_names or {}).get(bad, bad)
            reject(row, f"column {shown!r}: {text} is not a finite number", "missing or non-numeric")
            continue
        frame = float(arrays["frame"][row])
        if not math.isnan(frame):
            if not (0 <= frame <= MAX_FRAME and frame == int(frame)):
                reject(
                    row,
                    f"column 'frame': {frame!r} is not a frame number (an integer 0 to {MAX_FRAME:,})",
                    "bad frame number",
                )
                continue
            if int(frame) in seen_frames:
                # a frame marked twice: two positions for one instant, of which neither is the mark
                reject(
                    row,
                    f"column 'frame': frame {int(frame)} is given twice (also at "
                    f"{locations[seen_frames[int(frame)]]}); each frame may have one mark",
                    "duplicated frame",
                )
                continue
        t = float(arrays["t_s"][row])
        if last is not None and not t > arrays["t_s"][last]:
            before = float(arrays["t_s"][last])
            kind = "duplicated" if t == before else "decreasing"
            reject(
                row,
                f"column 't_s': time {t!r} s is {kind} (the row at {locations[last]} has {before!r} s); "
                "times must increase",
                f"{kind} time",
            )
            continue
        last = row
        if not math.isnan(frame):
            seen_frames[int(frame)] = row
    data = pd.DataFrame(
        {
            "frame": pd.array(
                [pd.NA if not np.isfinite(f) else int(f) for f in arrays["frame"][keep]], dtype="Int64"
            ),
            "t_s": arrays["t_s"][keep],
            "x_m": arrays["x_m"][keep],
            "y_m": arrays["y_m"][keep],
        }
    )
    record = dict(provenance or {})
    record.update(
        source=source,
        track=name,
        rows_read=n,
        dropped_rows=int(n - keep.sum()),
        dropped_reasons=reasons,
    )
    return Track(name=name, data=data, source=source, provenance=record)
