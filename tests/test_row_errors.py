"""Each bad row of a file is named by its file and its line (issue 17, item 5).

Every reader is given one of the files it reads (the shipped ones where there are: the paper's
launches, a default aerodynamic table, a synthetic Tracker project and CSV of launch 1, a real
track of ``tests/data/real``) with one bad cell in the middle; the message names the file and
the line a text editor shows for that cell (1-based, header, comments and blank lines counted),
in Python and through the command line (exit 2, one line on standard error).
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from importlib import resources
from pathlib import Path

import numpy as np
import pytest

from ringwing.cli import main

DATA = Path(str(resources.files("ringwing") / "data"))
AERO = Path(str(resources.files("ringwing") / "aero" / "data"))
REAL = Path(__file__).parent / "data" / "real"
LAUNCHES = ["launches", "--file", "{file}"]
UNDISTORT = ["camera", "undistort", "{file}", "--camera", "{camera}"]


def _tracks(path):
    from ringwing.experiment import read_tracks

    return read_tracks(path)


def _tracks_m(path):
    from ringwing.experiment import read_tracks

    return read_tracks(path, length_unit="m")


def _launches(path):
    from ringwing.experiment import load_launches

    return load_launches(path)


def _aero(path):
    from ringwing.aero.table import AeroTable

    return AeroTable.load(path)


def _observed(path):
    from ringwing.experiment.observed import Observed

    return Observed.read_csv(path)


def _pixels(path):
    from ringwing.experiment.camera.tracks import read_pixel_track

    return read_pixel_track(path)


def _lines(path: Path) -> list[str]:
    return path.read_text(encoding="utf-8").split("\n")


def _spoil(lines: list[str], pick, replace) -> tuple[list[str], int]:
    """``lines`` with the middle one ``pick`` selects changed by ``replace``, and its 1-based number."""
    chosen = [i for i, line in enumerate(lines) if pick(line)]
    assert len(chosen) >= 3, "the file has too few rows to spoil one in the middle"
    index = chosen[len(chosen) // 2]
    changed = list(lines)
    changed[index] = replace(changed[index])
    assert changed[index] != lines[index]
    return changed, index + 1


def _cell(line: str, column: int, text: str, sep: str = ",") -> str:
    cells = line.split(sep)
    cells[column] = text
    return sep.join(cells)


def track_csv(folder):
    """The shipped S7 track CSV (frame,t_s,x_m,y_m), one x_m not a number."""
    lines, number = _spoil(_lines(DATA / "launch1_synthetic_s7.csv"), lambda s: s[:1].isdigit(),
                           lambda s: _cell(s, 2, "abc"))  # fmt: skip
    return lines, number, "s7.csv", ["tracks", "{file}"], "column 'x_m': 'abc'", _tracks


def tracker_table(folder):
    """The S7 track as Tracker exports a table (tab-delimited, seconds and metres), one y not a number."""
    rows = [line.split(",") for line in _lines(DATA / "launch1_synthetic_s7.csv")[1:] if line]
    lines = ["S7_ring", "t\tx\ty"] + ["\t".join(row[1:]) for row in rows]
    lines, number = _spoil(lines, lambda s: s[:1].isdigit(), lambda s: _cell(s, 2, "1.2.3", "\t"))
    return (
        lines,
        number,
        "s7.txt",
        ["tracks", "{file}", "--length-unit", "m"],
        "column 'y': '1.2.3'",
        _tracks_m,
    )


def tracker_project(folder):
    """The shipped GoPro8 project, one mark's image x not a double."""
    lines, number = _spoil(_lines(DATA / "launch1_synthetic_gopro8.trk"), lambda s: '"x" type="double"' in s,
                           lambda s: re.sub(r">[^<]+<", ">7a0<", s))  # fmt: skip
    return lines, number, "gopro8.trk", ["tracks", "{file}"], "'7a0' is not a valid double", _tracks


def launches(folder):
    """The paper's launches (comment lines first), one speed not a number."""
    lines, number = _spoil(_lines(DATA / "launches.csv"), lambda s: ",xzylo-painted," in s,
                           lambda s: _cell(s, 3, "fast"))  # fmt: skip
    return lines, number, "launches.csv", LAUNCHES, "column 'speed_m_s': 'fast'", _launches


def launch_out_of_range(folder):
    """The paper's launches, one angle outside (-90, 90) deg: refused as it is read, named by its column."""
    lines, number = _spoil(_lines(DATA / "launches.csv"), lambda s: ",xzylo-painted," in s,
                           lambda s: _cell(s, 5, "123"))  # fmt: skip
    return lines, number, "angle.csv", LAUNCHES, "column 'angle_deg': 123", _launches


def aero_table(folder):
    """The shipped k-omega-SST table, one CL not a number."""
    lines, number = _spoil(_lines(AERO / "xzylo_k_omega_sst_v2.csv"), lambda s: s[:1].isdigit(),
                           lambda s: _cell(s, 1, "n/a"))  # fmt: skip
    return (
        lines,
        number,
        "table.csv",
        ["simulate", "--aero-table", "{file}"],
        "column 'cl': non-numeric",
        _aero,
    )


def launch_frame_csv(folder):
    """Launch-frame columns (t_s,x_m,y_m,z_m) with a blank line, one z_m not a number."""
    rows = [line.split(",") for line in _lines(DATA / "launch1_synthetic_s7_truth.csv")[1:] if line]
    header = _lines(DATA / "launch1_synthetic_s7_truth.csv")[0].split(",")
    keep = [header.index(c) for c in ("t_s", "x_m", "y_m", "z_m")]
    lines = ["t_s,x_m,y_m,z_m"] + [",".join(row[k] for k in keep) for row in rows]
    lines.insert(len(lines) // 3, "")  # pandas skips it; an editor counts it
    lines, number = _spoil(lines, lambda s: s[:1].isdigit(), lambda s: _cell(s, 3, "up"))
    return (
        lines,
        number,
        "flight.csv",
        ["compare", "{file}", "--no-corridor"],
        "column 'z_m': 'up'",
        _observed,
    )


def pixel_track(folder):
    """A real ball track (tests/data/real/toss15.csv) with a blank line, one y_px not a number."""
    lines = _lines(REAL / "toss15.csv")
    lines.insert(3, "")
    lines, number = _spoil(lines, lambda s: s[:1].isdigit(), lambda s: _cell(s, 3, "?"))
    return lines, number, "toss15.csv", UNDISTORT, "column 'y_px': '?'", _pixels


def pixel_track_time(folder):
    """The real ball track, one time going back: the measured rows' times must increase."""
    lines = _lines(REAL / "toss15.csv")
    lines, number = _spoil(lines, lambda s: s[:1].isdigit(), lambda s: _cell(s, 1, "0.0001"))
    return lines, number, "back.csv", UNDISTORT, "column 't_s': 0.0001 s does not increase", _pixels


@dataclass(frozen=True)
class Spoiled:
    """A file with one bad row: where it is, the commands that read it and what they must say."""

    path: Path
    line: int
    argv: list
    words: str
    read: object  # the Python reader


CASES = [
    track_csv,
    tracker_table,
    tracker_project,
    launches,
    launch_out_of_range,
    aero_table,
    launch_frame_csv,
    pixel_track,
    pixel_track_time,
]


def _camera(folder: Path) -> Path:
    from ringwing.experiment.camera.intrinsics import CameraModel
    from ringwing.experiment.camera.storage import write_camera

    k = np.array([[800.0, 0, 320], [0, 800.0, 240], [0, 0, 1]])
    return write_camera(folder / "cam.yaml", CameraModel(k, np.zeros(5), (640, 480)))


def _make(case, folder: Path) -> Spoiled:
    lines, number, name, argv, words, read = case(folder)
    path = folder / name
    path.write_text("\n".join(lines), encoding="utf-8")
    camera = str(_camera(folder)) if "{camera}" in argv else ""
    return Spoiled(path, number, [a.format(file=path, camera=camera) for a in argv], words, read)


def _names_line(message: str, spoiled: Spoiled) -> None:
    """The message names the file and the line (``FILE: line N``, ``FILE:N:`` or XML's ``(line N)``)."""
    assert str(spoiled.path) in message, message
    n = spoiled.line
    assert re.search(rf"(line {n}\b|:{n}:)", message), f"line {n} not in: {message}"
    assert spoiled.words in message, message


@pytest.mark.parametrize("case", CASES, ids=[c.__name__ for c in CASES])
def test_python_names_the_file_and_the_line(case, tmp_path):
    spoiled = _make(case, tmp_path)
    with pytest.raises(ValueError) as caught:
        spoiled.read(spoiled.path)
    _names_line(str(caught.value), spoiled)


@pytest.mark.parametrize("case", CASES, ids=[c.__name__ for c in CASES])
def test_the_command_line_names_the_file_and_the_line(case, tmp_path, capsys):
    spoiled = _make(case, tmp_path)
    assert main(spoiled.argv) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith("ringwing: error: ") and "\n" not in err and "Traceback" not in err, err
    _names_line(err, spoiled)


def test_lines_are_counted_as_an_editor_counts_them(tmp_path):
    """CRLF and lone CR end a line; a form feed inside a line does not (str.splitlines would break there)."""
    from ringwing.experiment import read_csv_track

    path = tmp_path / "feeds.csv"
    path.write_bytes(b"frame,t_s,x_m,y_m\r\n0,0.0,1.0\x0c,2.0\r1,0.1,2.0,3.0\r\n2,0.2,x,4.0\r\n")
    with pytest.raises(ValueError, match=r"feeds\.csv: line 4: column 'x_m': 'x'"):
        read_csv_track(path)
