"""Errors carry their structure (ringwing.errors); the command line words them and tells a bug from bad input.

Issue 16, item 4: a ValueError subclass with the field, the value and what is allowed, formatted
by each interface in its own words (no rewriting of the text); an internal fault is reported as
a bug with exit code 3 and a traceback on request, never as bad input.
"""

from __future__ import annotations

import pickle

import pytest

import ringwing as rw
from ringwing.cli import main
from ringwing.errors import FieldWarning, InputError


def test_an_input_error_is_a_value_error_with_its_structure():
    with pytest.raises(InputError) as caught:
        rw.Launch(speed=-1.0, angle_deg=10.0, spin_hz=20.0)
    error = caught.value
    assert isinstance(error, ValueError)
    assert error.field == "speed" and error.value == -1.0 and "> 0" in error.allowed
    assert str(error) == error.words() and str(error).startswith("speed: -1.0 m/s is not allowed")
    assert error.words("--speed").startswith("--speed: -1.0 m/s")


def test_an_input_error_survives_pickling_with_its_structure():
    error = InputError("dt", "0.5 s is too long", value=0.5, allowed="<= 0.1 s", where="flight 3 of 9: ")
    back = pickle.loads(pickle.dumps(error))
    assert (back.field, back.detail, back.value, back.allowed, back.where) == (
        "dt", "0.5 s is too long", 0.5, "<= 0.1 s", "flight 3 of 9: ",
    )  # fmt: skip
    assert str(back) == "flight 3 of 9: dt: 0.5 s is too long"


def test_validity_refusals_and_warnings_name_their_field():
    launch = rw.Launch(speed=150.0, angle_deg=10.0, spin_hz=20.0)
    with pytest.raises(InputError) as caught:
        rw.simulate(launch=launch)
    assert caught.value.field == "speed"
    with pytest.warns(rw.validity.ValidityWarning) as record:
        rw.simulate(launch=launch.with_changes(speed=4.0))
    assert isinstance(record[0].message, FieldWarning) and record[0].message.field == "speed"


def test_the_command_line_names_the_flag_from_the_structure(capsys):
    assert main(["simulate", "--speed", "150"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("ringwing: error: --speed: 150 m/s is Mach 0.437")


def test_an_internal_fault_is_a_bug_report_with_exit_code_3(monkeypatch, capsys):
    import ringwing.cli as cli

    def broken(args):
        return {}["missing"]  # a KeyError: a fault of ringwing, not of the input

    monkeypatch.setitem(cli.COMMANDS, "models", broken)
    monkeypatch.delenv("RINGWING_TRACEBACK", raising=False)
    assert main(["models"]) == 3
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "internal error (a bug in ringwing" in err[0] and "KeyError" in err[0]
    assert "RINGWING_TRACEBACK=1" in err[0]
    monkeypatch.setenv("RINGWING_TRACEBACK", "1")
    assert main(["models"]) == 3
    err = capsys.readouterr().err
    assert "Traceback (most recent call last)" in err
    assert err.strip().splitlines()[-1].startswith("ringwing: internal")


def test_a_runtime_error_of_ringwing_itself_is_not_bad_input(monkeypatch, capsys):
    import ringwing.cli as cli

    def broken(args):
        raise RuntimeError("an invariant broke")

    monkeypatch.setitem(cli.COMMANDS, "models", broken)
    assert main(["models"]) == 3
    assert "internal error" in capsys.readouterr().err


def test_an_opencv_failure_on_the_input_is_bad_input_not_a_bug(monkeypatch, capsys):
    cv2 = pytest.importorskip("cv2")
    import ringwing.cli as cli

    def degenerate(args):
        raise cv2.error("OpenCV(4.8.0) calib3d.cpp:1: error: (-215:Assertion failed) nimages > 0")

    monkeypatch.setitem(cli.COMMANDS, "models", degenerate)
    assert main(["models"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert err == [
        "ringwing: error: OpenCV: OpenCV(4.8.0) calib3d.cpp:1: error: (-215:Assertion failed) nimages > 0"
    ]
