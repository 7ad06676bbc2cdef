"""Issue 17's battery: bad inputs of the commands added since the first battery (tests/test_cli_battery.py).

Hostile and damaged files (entity bombs, zip bombs, bad CRCs, uncalibrated projects, frames given
twice, numbers a float cannot hold, launches with repeated ids) through ``tracks``, ``compare``,
``launches`` and the video commands; ``combine`` with sigmas tiny, zero, negative, NaN and values
beyond a float; flags given twice with two values in every command.  A command line is refused with
exit 2 and one line ``ringwing: error: ...`` naming what is wrong, no traceback and nothing on
standard output; an API call raises a ``ValueError`` naming the file (or the field).  The counts are
checked below: at least 300 command lines and 150 API calls (the issue's figure).
"""

from __future__ import annotations

import math
import time
import zipfile
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from ringwing.cli import main
from ringwing.experiment import (
    CoordSystem,
    load_launches,
    read_csv_track,
    read_tracker_table,
    read_tracks,
    read_trk,
    read_trz,
    write_trk,
)
from ringwing.experiment.combine import combine
from ringwing.experiment.error_model import position_uncertainty
from ringwing.experiment.observation import ErrorRates

from .test_evidence import HEADER, ROW
from .test_hostile_files import BILLION_LAUGHS

HANDMADE = Path(__file__).parent / "data" / "experiment_handmade.trk"


def _good_trk(path: Path) -> Path:
    frames = np.arange(5)
    return write_trk(
        path,
        {"ring": (frames, 100.0 + 40 * frames, 500.0 - 10 * frames)},
        coords=CoordSystem.fixed((100.0, 500.0), 0.0, 200.0),
        delta_t_ms=1000 / 60,
        stepcount=5,
    )


def _zip(path: Path, members: dict, compression=zipfile.ZIP_DEFLATED) -> Path:
    with zipfile.ZipFile(path, "w", compression) as archive:
        for name, data in members.items():
            archive.writestr(name, data)
    return path


def _uncalibrated(text: str) -> str:
    start = text.index('<property name="coords" type="object">')
    end = text.index('<property name="', text.index("</object>\n    </property>", start) + 5)
    return text[:start] + text[end:]


def _make_files(folder: Path) -> dict[str, Path]:
    """Every bad file of the battery, by a name that says what is wrong with it."""
    good = _good_trk(folder / "good.trk").read_text()
    files = {}

    def text(name, content):
        files[name] = folder / name
        files[name].write_text(content, encoding="utf-8")

    def raw(name, content):
        files[name] = folder / name
        files[name].write_bytes(content)

    raw("laughs.trk", BILLION_LAUGHS)
    raw(
        "xxe.trk",
        b'<?xml version="1.0"?>\n<!DOCTYPE r [<!ENTITY x SYSTEM "file:///etc/passwd">]>\n<object '
        b'class="org.opensourcephysics.cabrillo.tracker.TrackerPanel"><property name="d" type="string">&x;'
        b"</property></object>\n",
    )
    raw("deep.trk", b"<a>" * 5000 + b"</a>" * 5000)
    start = good.index('<property name="[2]" type="object">')
    end = good.index("</property>", good.index("</object>", start)) + len("</property>")
    text("twice.trk", good[:end] + "\n" + good[start:end] + good[end:])
    text("hugeindex.trk", good.replace('name="[4]"', 'name="[99999999999]"'))
    text("nocoords.trk", _uncalibrated(HANDMADE.read_text()))
    raw("binary.trk", b"\x89PNG\r\n\x1a\n\x00\xff" * 50)
    raw("empty.trk", b"")
    text("truncated.trk", good[: len(good) // 2])
    text("encoding.trk", good.replace('encoding="UTF-8"', 'encoding="U-1e308"'))
    text(
        "infinite.trk",
        good.replace(
            '<property name="x" type="double">140.0</property>',
            '<property name="x" type="double">1e999</property>',
        ),
    )
    text("notpanel.trk", good.replace("cabrillo.tracker.TrackerPanel", "cabrillo.tracker.Other", 1))
    raw("bomb.trz", _zip(folder / "b.zip", {"p.trk": b"\0" * 60_000_000}).read_bytes())
    raw("ratio.trz", _zip(folder / "r.zip", {"p.trk": b" " * 3_000_000}).read_bytes())
    stored = bytearray(_zip(folder / "c.zip", {"p.trk": good.encode()}, zipfile.ZIP_STORED).read_bytes())
    stored[stored.index(b"TrackerPanel")] ^= 0x20
    raw("crc.trz", bytes(stored))
    raw("cut.trz", _zip(folder / "t.zip", {"p.trk": good.encode()}).read_bytes()[:-30])
    raw("notzip.trz", b"PK\x03\x04 this is not a zip")
    raw("nottrk.trz", _zip(folder / "n.zip", {"video.mp4": b"\0" * 100}).read_bytes())
    raw(
        "nocoords.trz",
        _zip(folder / "u.zip", {"p.trk": _uncalibrated(HANDMADE.read_text()).encode()}).read_bytes(),
    )
    raw(
        "twoprojects.trz",
        _zip(folder / "2.zip", {"a.trk": good.encode(), "b.trk": good.encode()}).read_bytes(),
    )
    head = "frame,t_s,x_m,y_m\n"
    text("twice.csv", head + "0,0.0,0.1,1.4\n1,0.1,0.2,1.5\n1,0.2,0.3,1.6\n")
    text("hugeframe.csv", head + "0,0.0,0.1,1.4\n999999999999999999999999,0.1,0.2,1.5\n")
    text("nanframe.csv", head + "0,0.0,0.1,1.4\n1.5,0.1,0.2,1.5\n")
    text("nan.csv", head + "0,nan,0.1,1.4\n1,0.1,0.2,1.5\n")
    text("inf.csv", head + "0,0.0,inf,1.4\n1,0.1,0.2,1.5\n")
    text("overflow.csv", head + "0,0.0,1e999,1.4\n1,0.1,0.2,1.5\n")
    text("decreasing.csv", head + "0,0.2,0.1,1.4\n1,0.1,0.2,1.5\n")
    raw("binary.csv", b"\xd4\xff\x00\x89PNG\r\n" * 40)
    text("empty.csv", "")
    text("unicode.csv", "fr\u00e4me,t_\u00df,x_m,y_m\n0,0,0,0\n")
    text("noxy.csv", "frame,t_s\n0,0.0\n1,0.1\n")
    text("words.csv", head + "0,zero,0.1,1.4\n")
    text("infframe.txt", "mass_A\nt\tx\ty\tframe\n0.0\t1.0\t2.0\tinf\n0.1\t1.1\t2.1\t4\n")
    text("oneline.txt", "mass_A\n")
    text("dup.launches.csv", "\n".join([HEADER, f"a,,{ROW}", f"a,,{ROW}"]) + "\n")
    text("alias.launches.csv", "\n".join([HEADER, f"a,b,{ROW}", f"c,b,{ROW}"]) + "\n")
    text("header.launches.csv", HEADER + "\n")
    text("nansigma.launches.csv", "\n".join([HEADER, f"a,,{ROW}".replace(",0.21,", ",nan,")]) + "\n")
    text("negsigma.launches.csv", "\n".join([HEADER, f"a,,{ROW}".replace(",0.21,", ",-1,")]) + "\n")
    text("noid.launches.csv", "\n".join([HEADER, f",,{ROW}"]) + "\n")
    raw("binary.launches.csv", b"\xd4\xff\x00\x89PNG" * 10)
    return files


TRACK_FILES = [
    "laughs.trk",
    "xxe.trk",
    "deep.trk",
    "twice.trk",
    "hugeindex.trk",
    "nocoords.trk",
    "binary.trk",
    "empty.trk",
    "truncated.trk",
    "encoding.trk",
    "infinite.trk",
    "notpanel.trk",
    "bomb.trz",
    "ratio.trz",
    "crc.trz",
    "cut.trz",
    "notzip.trz",
    "nottrk.trz",
    "nocoords.trz",
    "twoprojects.trz",
    "twice.csv",
    "hugeframe.csv",
    "nanframe.csv",
    "nan.csv",
    "inf.csv",
    "overflow.csv",
    "decreasing.csv",
    "binary.csv",
    "empty.csv",
    "unicode.csv",
    "noxy.csv",
    "words.csv",
    "infframe.txt",
    "oneline.txt",
]
LAUNCH_FILES = [
    "dup.launches.csv",
    "alias.launches.csv",
    "header.launches.csv",
    "nansigma.launches.csv",
    "negsigma.launches.csv",
    "noid.launches.csv",
    "binary.launches.csv",
]


@pytest.fixture(scope="module")
def files(tmp_path_factory):
    return _make_files(tmp_path_factory.mktemp("battery"))


# -- command lines ------------------------------------------------------------------------------------

FILE_COMMANDS = [
    ["tracks", "{file}"],
    ["tracks", "{file}", "--json"],
    ["tracks", "{file}", "--length-unit", "m"],
    ["compare", "{file}", "--no-corridor"],
    ["compare", "{file}", "--json", "--no-corridor"],
]
LINES = [(command, name) for name in TRACK_FILES for command in FILE_COMMANDS]
LINES += [
    (command, name)
    for name in LAUNCH_FILES
    for command in (["launches", "--file", "{file}"], ["launches", "--file", "{file}", "--json"])
]
COMBINE = [
    ["1,nan,0", "2,1,0"],
    ["1,0,nan", "2,1,0"],
    ["nan,1,0", "2,1,0"],
    ["1,inf,0", "2,1,0"],
    ["inf,1,0", "2,1,0"],
    ["1,-1,0", "2,1,0"],
    ["1,0,-1", "2,1,0"],
    ["1,-5e-324,0", "2,1,0"],
    ["1,0,0", "2,1,0"],
    ["1,0,0"],
    ["1,1.7e308,1.7e308"],
    ["1,1e999,0"],
    ["1e999,1,0"],
    ["1,1"],
    ["1,1,1,1"],
    ["a,b,c"],
    [""],
    [","],
    ["1,,0"],
    ["1;1;0"],
    ["--quadrature", "1,0,0"],
    ["--quadrature", "1,nan,1"],
    ["0x10,1,0"],
    ["1,1,0", "x"],
    ["1,1e-400,0"],
    ["--json", "1,nan,0"],
    ["--json", "1,0,0"],
    ["--json", "1,1.7e308,1.7e308"],
    ["--", "-1,-1,0"],
    ["1e308,-1,0"],
]
LINES += [(["combine", *args], None) for args in COMBINE]
TWICE = [
    ["simulate", "--speed", "10", "--speed", "12"],
    ["simulate", "--angle", "10", "--angle", "12"],
    ["simulate", "--spin", "10", "--spin", "12"],
    ["simulate", "--height", "1", "--height", "2"],
    ["simulate", "--aoa", "1", "--aoa", "2"],
    ["simulate", "--heading", "1", "--heading", "2"],
    ["simulate", "--method", "rk4", "--method", "euler"],
    ["simulate", "--ring", "xzylo", "--ring", "xzylo-painted"],
    ["simulate", "--aero", "tarr", "--aero", "weissinger"],
    ["simulate", "--rtol", "1e-6", "--rtol", "1e-7"],
    ["simulate", "--t-max", "10", "--t-max", "20"],
    ["simulate", "--spin-direction", "cw", "--spin-direction", "ccw"],
    ["aero", "solve", "--diameter", "0.097", "--diameter", "0.1", "--chord", "0.05"],
    ["aero", "solve", "--diameter", "0.097", "--chord", "0.05", "--chord", "0.06"],
    ["tracks", "x.trk", "--track", "a", "--track", "b"],
    ["tracks", "x.trk", "--length-unit", "m", "--length-unit", "cm"],
    ["compare", "--speed", "10", "--speed", "12"],
    ["compare", "--aero", "tarr", "--aero", "weissinger"],
    ["spin-rate", "x.mp4", "--fps", "960", "--fps", "480"],
    ["spin-rate", "x.mp4", "--roi", "1,1,9,9", "--roi", "2,2,9,9"],
    ["spin-rate", "x.mp4", "--start-frame", "1", "--start-frame", "2"],
    ["track-video", "x.mp4", "--roi", "1,1,9,9", "--roi", "2,2,9,9"],
    ["track-video", "x.mp4", "--background", "median", "--background", "knn"],
    ["track-video", "x.mp4", "--scale", "100", "--scale", "200"],
    ["launches", "--aero", "tarr", "--aero", "weissinger"],
]
for study in (
    ["corridor"],
    ["montecarlo"],
    ["sweep", "--param", "angle", "--from", "5", "--to", "6", "--step", "1"],
    ["optimize", "--param", "angle"],
    ["sensitivity"],
):
    TWICE += [
        [*study, "--speed", "10", "--speed", "12"],
        [*study, "--angle", "10", "--angle", "12"],
        [*study, "--method", "rk4", "--method", "euler"],
        [*study, "--aero", "tarr", "--aero", "weissinger"],
        [*study, "--uncertainty", "speed=0.1", "--uncertainty", "speed=0.2"],
        [*study, "--uncertainty", "table=0.5", "--uncertainty", "table=1"],
        [*study, "--chunk-size", "10", "--chunk-size", "20"],
        [*study, "--save", "a.csv", "--save", "b.csv"],
        [*study, "--ring", "xzylo", "--ring", "xzylo-painted"],
        [*study, "--spin", "10", "--spin", "12"],
    ]
TWICE += [
    ["montecarlo", "-n", "5", "-n", "6"],
    ["montecarlo", "--seed", "1", "--seed", "2"],
    ["sweep", "--param", "angle", "--param", "speed", "--from", "5", "--to", "6", "--step", "1"],
    ["sensitivity", "--n-base", "16", "--n-base", "32"],
]
LINES += [(args, "twice") for args in TWICE]
VIDEOS = ["binary.csv", "empty.csv", "laughs.trk", "bomb.trz"]
LINES += [([command, "{file}"], name) for command in ("spin-rate", "track-video") for name in VIDEOS]


def _line_id(line):
    args, name = line
    return " ".join(a.replace("{file}", name or "") for a in args)[:100]


def test_the_battery_counts():
    """The issue's figure: at least 300 command lines and 150 API calls."""
    assert len(LINES) >= 300, len(LINES)
    assert len(CALLS) >= 150, len(CALLS)


@pytest.mark.parametrize("line", LINES, ids=[_line_id(line) for line in LINES])
def test_a_bad_command_line_is_one_line_and_exit_2(line, files, capsys):
    args, name = line
    argv = [a.replace("{file}", str(files[name])) if name in files else a for a in args]
    start = time.monotonic()
    code = main(argv)
    elapsed = time.monotonic() - start
    captured = capsys.readouterr()
    lines = captured.err.strip().splitlines()
    assert code == 2, (code, captured.err, captured.out[:200])
    assert len(lines) == 1 and lines[0].startswith("ringwing: error: "), captured.err
    assert "Traceback" not in captured.err and "np.float" not in lines[0]
    assert captured.out == ""
    if name in files:  # a file's error names it
        assert files[name].name in lines[0] or "twice" in lines[0] or "--" in lines[0], lines[0]
    if name == "twice":
        assert "given twice" in lines[0], lines[0]
    assert elapsed < 10.0, f"{elapsed:.1f} s"


# -- API calls -------------------------------------------------------------------------------------------

READERS = {
    "read_tracks": (read_tracks, TRACK_FILES),
    "read_tracks(length_unit='m')": (lambda p: read_tracks(p, length_unit="m"), TRACK_FILES),
    "read_trk": (read_trk, [n for n in TRACK_FILES if n.endswith(".trk")]),
    "read_trz": (read_trz, [n for n in TRACK_FILES if n.endswith(".trz")]),
    "read_csv_track": (
        lambda p: read_csv_track(p, length_unit="m", time_unit="s"),
        [n for n in TRACK_FILES if n.endswith(".csv")],
    ),
    "read_tracker_table": (
        lambda p: read_tracker_table(p, length_unit="m"),
        [n for n in TRACK_FILES if n.endswith(".txt")],
    ),
    "load_launches": (load_launches, LAUNCH_FILES),
    "read_pixel_track": (lambda p: _pixel_track(p), [n for n in TRACK_FILES if not n.startswith("nocoords")]),
}


def _pixel_track(path):
    pytest.importorskip("cv2")
    from ringwing.experiment.camera.tracks import read_pixel_track

    return read_pixel_track(path)


CALLS = [(reader, name) for reader, (_, names) in READERS.items() for name in names]
FIELD_CALLS = [
    (lambda: combine([(1.0, math.nan, 0.0), (2.0, 1.0, 0.0)]), "stat nan"),
    (lambda: combine([(1.0, 0.0, 0.0)]), "zero uncertainty"),
    (lambda: combine([(1.0, -1.0, 0.0)]), ">= 0"),
    (lambda: combine([(1.0, 1.7e308, 1.7e308)]), "overflows"),
    (lambda: combine([]), "no values"),
    (lambda: combine([(1.0, 1.0)]), "expected (value, stat, sys)"),
    (lambda: combine([("1", 1.0, 0.0)]), "not a finite number"),
    (lambda: combine([(True, 1.0, 0.0)]), "not a finite number"),
    (lambda: combine([(1.0, 1.0, 0.0)], sys_combination="cubic"), "sys_combination"),
    (lambda: position_uncertainty([math.nan], 0.0, ErrorRates(0, 0, 0)), "coordinate: nan"),
    (lambda: position_uncertainty([1.0], 0.0, ErrorRates(0, 0, 0), tracking_m=-1.0), "tracking_m: -1.0"),
    (lambda: position_uncertainty([1.0], math.inf, ErrorRates(0, 0, 0)), "camera_coordinate: inf"),
    (lambda: position_uncertainty([1.0], 0.0, ErrorRates(0, 0, 0), distance_m=0.0), "distance_m: 0.0"),
    (
        lambda: position_uncertainty([1.0], 0.0, ErrorRates(0, 0, 0), depth_fraction=math.nan),
        "depth_fraction",
    ),
    (lambda: ErrorRates(math.nan, 0, 0), "ErrorRates.distortion: nan"),
    (lambda: ErrorRates(0, -1e-300, 0), "ErrorRates.scale"),
]
CALLS += [("field", i) for i in range(len(FIELD_CALLS))]


def _call_id(call):
    reader, name = call
    return f"{reader} {name}"


@pytest.mark.parametrize("call", CALLS, ids=[_call_id(c) for c in CALLS])
def test_a_bad_api_call_is_a_value_error_naming_its_file_or_field(call, files):
    reader, name = call
    start = time.monotonic()
    if reader == "field":
        function, fragment = FIELD_CALLS[name]
        with pytest.raises(ValueError, match=fragment.replace("(", r"\(").replace(")", r"\)")) as error:
            function()
    else:
        read = READERS[reader][0]
        try:
            result = read(files[name])
        except ValueError as exc:
            error = exc
        else:
            pytest.fail(f"{reader}({name}) answered {result!r}")
        message = str(error)
        assert files[name].name in message, message
        assert "\n" not in message.strip()
    assert time.monotonic() - start < 10.0


def test_a_frame_outside_the_api_is_pandas_free_of_surprises(files):
    """What the CSV readers keep of a good row beside a bad one, with drop_invalid: counted, not lost."""
    track = read_csv_track(files["twice.csv"], drop_invalid=True)
    assert isinstance(track.data, pd.DataFrame) and track.dropped_rows == 1
