"""The explorer words a reader's choices by its own controls (issue 17, item 5).

A track reader asks for a choice with a remedy token (:mod:`ringwing.errors`); Python reads the
keyword (``pass length_unit='m', 'cm' or 'mm'``), and the explorer's upload used to show that
too, a keyword its page has no place for.  Now the length unit names the control beside the
upload, and a choice the page has no control for names the command that converts the file,
which is shown to work.  The files are the shipped synthetic S7 track made into what asks: a
Tracker data table (tab-separated ``t x y``, no unit) and a CSV with a bare ``t`` column.
"""

from __future__ import annotations

import base64
from importlib import resources
from pathlib import Path

import pytest

from ringwing.app.fields import FieldError
from ringwing.app.observations import read_observations
from ringwing.cli import main

S7_CSV = Path(str(resources.files("ringwing") / "data" / "launch1_synthetic_s7.csv"))


def _rows():
    return [line.split(",") for line in S7_CSV.read_text(encoding="utf-8").splitlines()[1:]]


def _upload(text: str) -> str:
    return "data:text/plain;base64," + base64.b64encode(text.encode()).decode()


def test_a_table_without_its_unit_names_the_length_unit_control():
    table = "S7_ring\nt\tx\ty\n" + "".join(f"{r[1]}\t{r[2]}\t{r[3]}\n" for r in _rows())
    with pytest.raises(FieldError) as info:
        read_observations("s7.txt", _upload(table), "S7", 0.0)
    message = str(info.value)
    assert "pass length unit m, cm or mm (beside the upload)" in message, message
    assert "length_unit" not in message and "s7.txt" in message
    read = read_observations("s7.txt", _upload(table), "S7", 0.0, "m")  # the control, as it says
    assert len(read["tracks"][0]["t_s"]) == len(_rows())


def test_a_choice_without_a_control_names_the_command_that_converts_the_file(tmp_path, capsys):
    csv = "frame,t,x_m,y_m\n" + "".join(",".join(r) + "\n" for r in _rows())
    with pytest.raises(FieldError) as info:
        read_observations("bare_t.csv", _upload(csv), "S7", 0.0)
    message = str(info.value)
    assert "pass --time-unit s|ms|frames of ringwing tracks bare_t.csv --csv TRACK.csv" in message, message
    assert "time_unit" not in message and "upload TRACK.csv" in message
    # the command it names, run as it says, gives a file the explorer reads
    source, converted = tmp_path / "bare_t.csv", tmp_path / "TRACK.csv"
    source.write_text(csv, encoding="utf-8")
    assert main(["tracks", str(source), "--time-unit", "s", "--csv", str(converted)]) == 0
    capsys.readouterr()
    read = read_observations("TRACK.csv", _upload(converted.read_text(encoding="utf-8")), "S7", 0.0)
    assert len(read["tracks"][0]["t_s"]) == len(_rows())
