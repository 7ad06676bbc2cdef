"""Tracker's exported tables and plain CSV tracks (issue 8, 'Reading observations').

Tracker's export (ExportDataDialog, TrackerIO.getData): the track name (spaces -> '_'), then the
column names, then rows; tab by default; unformatted numbers as 0.000000000E0 in the locale's
decimal separator; empty cells for undefined values.
"""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from ringwing.experiment.tables import read_csv_track, read_tracker_table, read_tracks, write_track_csv

TAB = "\t"


def _write(tmp_path, name, lines):
    path = tmp_path / name
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")
    return path


def test_single_track_export_in_cm(tmp_path):
    path = _write(tmp_path, "mass_A.txt", [
        "mass_A",
        TAB.join(["t", "x", "y", "v_{x}", "frame"]),
        TAB.join(["0.000000000E0", "1.000000000E0", "2.500000000E1", "", "3"]),
        TAB.join(["3.333333333E-2", "1.500000000E1", "2.600000000E1", "4.5E2", "5"]),
        TAB.join(["6.666666667E-2", "3.000000000E1", "2.650000000E1", "", "7"]),
    ])
    (track,) = read_tracker_table(path, length_unit="cm")
    assert track.name == "mass_A"
    np.testing.assert_allclose(track.data["x_m"], [0.01, 0.15, 0.30])
    np.testing.assert_allclose(track.data["y_m"], [0.25, 0.26, 0.265])
    np.testing.assert_allclose(track.data["t_s"], [0.0, 1 / 30, 2 / 30], atol=1e-9)
    assert track.data["frame"].tolist() == [3, 5, 7]
    assert track.provenance["ignored_columns"] == ["v_{x}"]


def test_decimal_comma_and_two_tracks_side_by_side(tmp_path):
    path = _write(tmp_path, "two.txt", [
        TAB.join(["ring", "", "", "stick", "", ""]),
        TAB.join(["t", "x", "y", "t", "x", "y"]),
        TAB.join(["0,0", "1,0E-1", "2,0E-1", "0,0", "5,0", "6,0"]),
        TAB.join(["0,5", "2,0E-1", "3,0E-1", "", "", ""]),
    ])
    ring, stick = read_tracker_table(path, length_unit="m", decimal=",")
    assert (ring.name, stick.name) == ("ring", "stick")
    np.testing.assert_allclose(ring.data["x_m"], [0.1, 0.2])
    assert len(stick.data) == 1 and stick.provenance["lines_without_this_track"] == 1
    assert ring.data["frame"].isna().all()  # no frame column: frames unknown, not invented


def test_semicolon_delimiter_is_detected(tmp_path):
    path = _write(tmp_path, "semi.txt", ["ball", "t;x;y", "0.0;1.0;2.0", "0.1;1.5;2.5"])
    (track,) = read_tracker_table(path, length_unit="mm")
    np.testing.assert_allclose(track.data["y_m"], [0.002, 0.0025])


def test_table_errors_name_file_line_and_column(tmp_path):
    rows = [TAB.join(["0.0", "1.0", "2.0"]), TAB.join(["0.1", "1.5", "2.5"])]
    good = ["ball", TAB.join(["t", "x", "y"]), *rows]
    path = _write(tmp_path, "ball.txt", good)
    with pytest.raises(ValueError, match="do not record the length unit; pass length_unit="):
        read_tracker_table(path)
    unknown = _write(tmp_path, "unknown.txt", ["ball", TAB.join(["t", "x", "y", "speed"]), "0\t1\t2\t3"])
    with pytest.raises(ValueError, match=r"unknown\.txt: line 2, column 4: 'speed' is not a Tracker"):
        read_tracker_table(unknown, length_unit="m", delimiter=TAB)
    bad = _write(tmp_path, "bad.txt", [*good[:3], TAB.join(["0.1", "abc", "2.5"])])
    with pytest.raises(ValueError, match=r"bad\.txt: line 4: column 'x': 'abc' is not a finite number"):
        read_tracker_table(bad, length_unit="m")
    missing = _write(tmp_path, "missing.txt", [*good[:3], TAB.join(["0.1", "1.5", ""])])
    with pytest.raises(ValueError, match=r"line 4: column 'y': an empty cell is not a finite number"):
        read_tracker_table(missing, length_unit="m")
    dup = _write(tmp_path, "dup.txt", [*good[:3], TAB.join(["0.0", "1.5", "2.5"])])
    duplicated = r"line 4: column 't_s': time 0\.0 s is duplicated \(the row at line 3"
    with pytest.raises(ValueError, match=duplicated):
        read_tracker_table(dup, length_unit="m")
    (kept,) = read_tracker_table(dup, length_unit="m", drop_invalid=True)
    assert kept.dropped_rows == 1 and kept.provenance["dropped_reasons"] == {"duplicated time": 1}


def test_csv_with_unit_suffixes(tmp_path):
    path = _write(tmp_path, "cam.csv", ["frame,t_ms,x_cm,y_mm", "10,0,100,2000", "11,20,150,2100"])
    track = read_csv_track(path)
    assert track.name == "cam"
    np.testing.assert_allclose(track.data["t_s"], [0.0, 0.02])
    np.testing.assert_allclose(track.data["x_m"], [1.0, 1.5])
    np.testing.assert_allclose(track.data["y_m"], [2.0, 2.1])
    assert track.data["frame"].tolist() == [10, 11]


def test_csv_units_are_never_guessed(tmp_path):
    bare = _write(tmp_path, "bare.csv", ["t,x,y", "0,1,2", "1,2,3"])
    with pytest.raises(ValueError, match="column 't' has no time unit; pass time_unit="):
        read_csv_track(bare)
    with pytest.raises(ValueError, match="column 'x' has no length unit; pass length_unit="):
        read_csv_track(bare, time_unit="s")
    track = read_csv_track(bare, time_unit="ms", length_unit="cm")
    np.testing.assert_allclose(track.data["t_s"], [0.0, 0.001])
    suffix = _write(tmp_path, "suffix.csv", ["t_s,x_cm,y_cm", "0,1,2"])
    refused = "length_unit: column 'x_cm' is in 'cm', not 'm'; leave the unit out or give length_unit='cm'"
    with pytest.raises(ValueError, match=refused):
        read_csv_track(suffix, length_unit="m")


def test_csv_times_from_frames_need_a_frame_rate(tmp_path):
    path = _write(tmp_path, "frames.csv", ["frame,x_m,y_m", "0,0,0", "2,1,1", "3,2,2"])
    with pytest.raises(ValueError, match="no time column"):
        read_csv_track(path)
    with pytest.raises(ValueError, match=r"frames\.csv: column 'frame': times in frames need the frame rate"):
        read_csv_track(path, time_unit="frames")
    track = read_csv_track(path, time_unit="frames", frame_rate_hz=60)
    np.testing.assert_allclose(track.data["t_s"], [0.0, 2 / 60, 3 / 60])


def test_csv_unknown_and_bad_cells(tmp_path):
    extra = _write(tmp_path, "extra.csv", ["t_s,x_m,y_m,vx_m_s", "0,1,2,3", "1,2,3,4"])
    with pytest.raises(ValueError, match=r"extra\.csv: line 1, column 4: 'vx_m_s' is not a track column"):
        read_csv_track(extra)
    assert read_csv_track(extra, extra_columns="ignore").provenance["ignored_columns"] == ["vx_m_s"]
    bad = _write(tmp_path, "bad.csv", ["t_s,x_m,y_m", "0,1,2", "1,2,3", "0.5,2,3", "2,,3", "3,3,x"])
    with pytest.raises(ValueError, match=r"bad\.csv: line 4: column 't_s': time 0\.5 s is decreasing"):
        read_csv_track(bad)
    track = read_csv_track(bad, drop_invalid=True)
    assert track.dropped_rows == 3
    assert track.provenance["dropped_reasons"] == {"missing or non-numeric": 2, "decreasing time": 1}
    short = _write(tmp_path, "short.csv", ["t_s,x_m,y_m", "0,1"])
    with pytest.raises(ValueError, match=r"short\.csv: line 2: 2 cells for 3 columns"):
        read_csv_track(short)


def test_read_tracks_dispatches(tmp_path):
    csv = _write(tmp_path, "plain.csv", ["frame,t_s,x_m,y_m", "0,0,0,0", "1,0.1,1,1"])
    table = _write(tmp_path, "export.txt", ["ring", "t\tx\ty", "0\t0\t0", "0.1\t1\t1"])
    assert [t.name for t in read_tracks(csv)] == ["plain"]
    assert [t.name for t in read_tracks(table, length_unit="m")] == ["ring"]


@settings(max_examples=40, deadline=None)
@given(st.lists(st.tuples(st.floats(-1e3, 1e3), st.floats(-1e3, 1e3)), min_size=1, max_size=30),
       st.floats(1e-3, 10.0))
def test_csv_write_read_round_trip(tmp_path_factory, points, step):
    from ringwing.experiment.track import build_track

    n = len(points)
    t = np.arange(n) * step
    columns = {"frame": np.arange(n, dtype=float), "t_s": t, "x_m": [p[0] for p in points],
               "y_m": [p[1] for p in points]}
    track = build_track("p", columns, source="mem", locations=[str(i) for i in range(n)])
    path = write_track_csv(track, tmp_path_factory.mktemp("rt") / "p.csv")
    back = read_csv_track(path)
    for column in ("t_s", "x_m", "y_m"):
        np.testing.assert_array_equal(back.data[column], track.data[column])
    assert back.data["frame"].tolist() == list(range(n))


@settings(max_examples=40, deadline=None)
@given(st.integers(2, 20), st.data())
def test_a_bad_cell_is_reported_at_its_line(tmp_path_factory, n, data):
    row = data.draw(st.integers(0, n - 1))
    column = data.draw(st.sampled_from(["t_s", "x_m", "y_m"]))
    junk = data.draw(st.sampled_from(["", "nan?", "1,2", "--", "inf", "NaN"]))
    lines = ["t_s,x_m,y_m"] + [f"{i},{i},{i}" for i in range(n)]
    cells = lines[row + 1].split(",")
    cells[["t_s", "x_m", "y_m"].index(column)] = junk
    lines[row + 1] = ",".join(cells) if junk != "1,2" else lines[row + 1].replace(f"{row},", "1;2,", 1)
    path = tmp_path_factory.mktemp("bad") / "bad.csv"
    path.write_text("\n".join(lines) + "\n")
    with pytest.raises(ValueError, match=rf"bad\.csv: line {row + 2}"):
        read_csv_track(path)
    assert read_csv_track(path, drop_invalid=True).dropped_rows >= 1


# -- whitespace-delimited exports (issue 15, item 6) --------------------------------------------------
#: The issue's row: tabs and a space mixed, as numpy.loadtxt reads it (delimiter=None).
MIXED_ROWS = ["0.400\t-0.128\t0.09238 0.0", "0.433\t-0.101 0.10417\t0.0", "0.467 -0.075\t0.11512\t1.5E-3"]


def test_a_tracker_table_mixing_tabs_and_spaces_is_read_as_numpy_loadtxt_reads_it(tmp_path):
    path = _write(tmp_path, "mixed.txt", ["ball", TAB.join(["t", "x", "y", "v_{x}"]), *MIXED_ROWS])
    (track,) = read_tracker_table(path, length_unit="m")
    expected = np.loadtxt(path, skiprows=2)  # the tool that published such files reads them so
    # rows stay exact: the same doubles as numpy's parser, not merely close
    np.testing.assert_array_equal(track.data["t_s"], expected[:, 0])
    np.testing.assert_array_equal(track.data["x_m"], expected[:, 1])
    np.testing.assert_array_equal(track.data["y_m"], expected[:, 2])
    assert track.provenance["rows_split_on_whitespace"] == 3
    assert track.provenance["ignored_columns"] == ["v_{x}"]
    # units are still never guessed
    with pytest.raises(ValueError, match="do not record the length unit"):
        read_tracker_table(path)
    (in_cm,) = read_tracks(path, length_unit="cm")
    np.testing.assert_array_equal(in_cm.data["x_m"], expected[:, 1] * 0.01)


def test_a_whitespace_column_line_and_a_whitespace_plain_csv(tmp_path):
    table = _write(tmp_path, "loose.txt", ["ball", "t  x\ty", "0.0 1.0\t2.0", "0.1\t 1.5  2.5"])
    (track,) = read_tracker_table(table, length_unit="mm")
    np.testing.assert_array_equal(track.data["y_m"], np.loadtxt(table, skiprows=2)[:, 2] * 0.001)
    plain = _write(tmp_path, "plain.txt", ["frame t_s\tx_m  y_m", "3 0.05\t0.1 0.2", "4\t0.1 0.15\t0.25"])
    (csv_track,) = read_tracks(plain)
    np.testing.assert_array_equal(csv_track.data["x_m"], np.loadtxt(plain, skiprows=1)[:, 2])
    assert csv_track.data["frame"].tolist() == [3, 4]
    bare = _write(tmp_path, "bare.txt", ["t x y", "0 1 2"])
    with pytest.raises(ValueError, match="column 't' has no time unit"):
        read_tracks(bare)


def test_a_row_that_fits_neither_split_is_an_error_at_its_line(tmp_path):
    # an empty cell (two tabs) and a space inside a cell: a whitespace split would shift the values
    path = _write(tmp_path, "shift.txt", ["ball", TAB.join(["t", "x", "y", "frame"]), "0.0\t1.0\t2.0\t0",
                                          "0.1\t\t2.5 1"])
    message = r"shift\.txt: line 4: 3 cells for 4 columns \(split on the delimiter and on runs of white"
    with pytest.raises(ValueError, match=message):
        read_tracker_table(path, length_unit="m")
    inner = _write(tmp_path, "inner.txt", ["ball", TAB.join(["t", "x", "y", "frame"]), "0.1\t1 .5\t2.5\t1"])
    with pytest.raises(ValueError, match=r"inner\.txt: line 3: column 'x': '1 \.5' is not a finite number"):
        read_tracker_table(inner, length_unit="m")


@settings(max_examples=40, deadline=None)
@given(st.lists(st.tuples(st.floats(-1e3, 1e3), st.floats(-1e3, 1e3)), min_size=1, max_size=20),
       st.lists(st.sampled_from(["\t", " ", "  ", "\t ", " \t"]), min_size=60, max_size=60))
def test_any_mix_of_tabs_and_spaces_reads_as_numpy_loadtxt(tmp_path_factory, points, separators):
    seps = iter(separators)
    rows = [f"{0.1 * i!r}{next(seps)}{x!r}{next(seps)}{y!r}" for i, (x, y) in enumerate(points)]
    path = tmp_path_factory.mktemp("ws") / "ws.txt"
    path.write_text("\n".join(["ring", "t\tx\ty", *rows]) + "\n")
    (track,) = read_tracker_table(path, length_unit="m")
    expected = np.loadtxt(path, skiprows=2, ndmin=2)
    for i, column in enumerate(("t_s", "x_m", "y_m")):
        np.testing.assert_array_equal(track.data[column], expected[:, i])
