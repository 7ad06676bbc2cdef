"""Benchmark: every reader of a user's file is linear in its input (issue 17, item 1).

Run:  python benchmarks/readers.py [--sizes 1,10,45]

For each format it writes files of about the given sizes in MB (a valid file of that format, grown
by more of its rows or marks), reads each once in this process and prints the seconds per MB and
the ratio of the largest file's time per MB to the smallest's: a linear reader keeps the ratio
near 1 (within 2 by the issue's measure); a quadratic one grows it with the size (a megabyte of
blank lines in a .trk took 47 s before, 10 MB would have taken more than an hour).

The sizes stay below each format's size limit (docs/validity.md: 50 MB for .trk and track
tables, 1 MB for launches files, 100 MB for aero tables): a launches file is measured at 1/50 of
each size (0.9 MB for 45 MB).  Nothing here is a test; tests check only what the readers answer.
"""

from __future__ import annotations

import argparse
import io
import tempfile
import time
import zipfile
from pathlib import Path

import numpy as np

from ringwing.aero import AeroTable
from ringwing.experiment import (
    CoordSystem,
    load_launches,
    read_csv_track,
    read_tracker_table,
    read_trk,
    read_trz,
    write_trk,
)

MB = 1_000_000


def _trk_marks(path: Path, size: int) -> Path:
    frames = max(2, size // 330)  # Tracker's layout: about 330 bytes per mark as write_trk writes it
    f = np.arange(frames)
    return write_trk(
        path,
        {"ring": (f, 100.0 + 0.001 * f, 500.0 - 0.001 * f)},
        coords=CoordSystem.fixed((100.0, 500.0), 0.0, 200.0),
        delta_t_ms=1000 / 60,
        stepcount=frames,
    )


def _trk_blank(path: Path, size: int) -> Path:
    _trk_marks(path, 2000)
    text = path.read_text()
    head, rest = text.split("\n", 2)[:2], text.split("\n", 2)[2]
    path.write_text("\n".join(head) + "\n" + "\n" * size + rest)
    return path


def _trz(path: Path, size: int) -> Path:
    member = _trk_marks(path.with_suffix(".trk"), size).read_bytes()
    with zipfile.ZipFile(path, "w", zipfile.ZIP_DEFLATED) as archive:
        archive.writestr("p.trk", member)
    return path


def _table(path: Path, size: int) -> Path:
    rows = size // 50  # 48 bytes a row: three 0.000000000E0 numbers and their delimiters
    t = np.arange(rows) / 60
    lines = ["mass_A", "t\tx\ty"] + [
        f"{a:.9E}\t{b:.9E}\t{c:.9E}" for a, b, c in zip(t, t * 3, t * 2, strict=True)
    ]
    path.write_text("\n".join(lines) + "\n")
    return path


def _csv(path: Path, size: int) -> Path:
    rows = size // 60  # at most about 60 bytes a row
    t = np.arange(rows) / 60
    buffer = io.StringIO()
    buffer.write("frame,t_s,x_m,y_m\n")
    for i, a in enumerate(t.tolist()):
        buffer.write(f"{i},{a!r},{a * 3!r},{a * 2!r}\n")
    path.write_text(buffer.getvalue())
    return path


def _launches(path: Path, size: int) -> Path:
    shipped = load_launches()[0]
    header = (
        "id,aliases,ring,speed_m_s,speed_sigma_m_s,angle_deg,angle_sigma_deg,spin_hz,spin_sigma_hz,height_m,"
        "height_sigma_m,distance_m,distance_sigma_m,time_aloft_s,time_aloft_sigma_s,source"
    )
    values = "15.94,0.21,11.77,0.34,18.5,0.4,1.40,0.01,38.9,0.2,4.33,0.07"
    row = f",,{shipped.ring},{values},tab:LaunchComparisonStats"
    n = max(1, size // (len(row) + 8))
    path.write_text(header + "\n" + "\n".join(f"l{i}{row}" for i in range(n)) + "\n")
    return path


def _aero(path: Path, size: int) -> Path:
    rows = max(8, size // 60)
    aoa = np.linspace(0.0, np.pi / 2, rows)
    AeroTable(
        aoa,
        2 * np.sin(aoa),
        0.05 + np.sin(aoa) ** 2,
        0.01 + 0.001 * aoa,
        name="bench",
        reference_area=5.3e-3,
        reference_length=0.0545,
    ).save(path)
    return path


FORMATS = {
    ".trk (marks)": (_trk_marks, read_trk, ".trk", 1.0),
    ".trk (blank lines)": (_trk_blank, read_trk, ".trk", 1.0),
    ".trz (inflated size)": (_trz, read_trz, ".trz", 1.0),
    "Tracker table": (_table, lambda p: read_tracker_table(p, length_unit="m"), ".txt", 1.0),
    "CSV track": (_csv, read_csv_track, ".csv", 1.0),
    "aero table": (_aero, AeroTable.load, ".csv", 1.0),
    "launches file": (_launches, load_launches, ".csv", 1 / 50),  # its limit is 1 MB: 1/50 of the size
}


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", default="1,10,45", help="file sizes in MB (below the 50 MB limits)")
    sizes = [float(s) for s in parser.parse_args(argv).sizes.split(",")]
    print(f"{'format':22s}" + "".join(f"{f'{s:g} MB':>12s}" for s in sizes) + f"{'ratio':>8s}   (s per MB)")
    with tempfile.TemporaryDirectory() as folder:
        for name, (make, read, suffix, scale) in FORMATS.items():
            read(make(Path(folder) / f"warm{suffix}", 20_000))  # imports and first calls outside the timing
            per_mb = []
            for size in sizes:
                path = make(Path(folder) / f"bench{suffix}", int(size * scale * MB))
                megabytes = (
                    path.stat().st_size
                    if suffix != ".trz"
                    else zipfile.ZipFile(path).getinfo("p.trk").file_size
                ) / MB
                start = time.perf_counter()
                read(path)
                per_mb.append((time.perf_counter() - start) / megabytes)
            cells = "".join(f"{v:12.3f}" for v in per_mb)
            print(f"{name:22s}{cells}{per_mb[-1] / per_mb[0]:8.2f}", flush=True)


if __name__ == "__main__":
    main()
