"""Each choice a track reader asks for has a flag or comma option that its message names (issue 17, item 5).

The readers (:func:`ringwing.experiment.read_tracks`) raise :class:`ringwing.errors.InputError`
with remedy tokens; Python reads the keyword (``pass length_unit='m', 'cm' or 'mm'``),
``ringwing tracks`` its flag (``--length-unit m, cm or mm``) and ``compare`` / ``figures
--observed`` the comma option after the file (``ring.txt,length_unit=m|cm|mm``).  Each case
runs the command on a file that asks for the choice (exit 2, one line naming the command's
flag, not the keyword), then again with the choice made (exit 0).  The files are the shipped
ones (the synthetic launch 1 Tracker projects and CSV of ``ringwing/data``, the hand-written
project of ``tests/data``) or made from them by one edit.
"""

from __future__ import annotations

import zipfile
from dataclasses import dataclass
from importlib import resources
from pathlib import Path

import numpy as np
import pytest

from ringwing.cli import main
from ringwing.errors import InputError
from ringwing.experiment import read_tracks

DATA = resources.files("ringwing") / "data"
GOPRO_TRK = Path(str(DATA / "launch1_synthetic_gopro8.trk"))
S7_TRK = Path(str(DATA / "launch1_synthetic_s7.trk"))
S7_CSV = Path(str(DATA / "launch1_synthetic_s7.csv"))
HANDMADE = Path(__file__).parent / "data" / "experiment_handmade.trk"


def _s7_rows() -> list[list[str]]:
    """The shipped S7 track's rows (frame, t_s, x_m, y_m) as text, header first."""
    return [line.split(",") for line in S7_CSV.read_text(encoding="utf-8").splitlines()]


def _csv(folder: Path, name: str, header: list[str], columns=(0, 1, 2, 3), extra=None) -> Path:
    rows = _s7_rows()[1:]
    lines = [",".join(header + ([extra] if extra else []))]
    lines += [",".join([row[c] for c in columns] + (["0"] if extra else [])) for row in rows]
    path = folder / name
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")
    return path


def _tracker_table(folder: Path, name: str = "s7.txt", delimiter: str = "\t") -> Path:
    """The S7 track as Tracker exports a data table: track name, column line, rows (in m)."""
    rows = _s7_rows()[1:]
    lines = ["S7_ring", delimiter.join(["t", "x", "y"])]
    lines += [delimiter.join([row[1], row[2], row[3]]) for row in rows]
    path = folder / name
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")
    return path


def _without_unit(folder: Path) -> Path:
    """The hand-written project without its ``length_unit`` (as older Tracker versions wrote it)."""
    text = HANDMADE.read_text(encoding="utf-8")
    unit = '<property name="length_unit" type="string">cm</property>'
    assert unit in text
    path = folder / "no_unit.trk"
    path.write_text(text.replace(unit, ""), encoding="utf-8")
    return path


def _two_projects(folder: Path) -> Path:
    path = folder / "two.trz"
    with zipfile.ZipFile(path, "w") as archive:
        archive.write(GOPRO_TRK, "gopro8.trk")
        archive.write(S7_TRK, "s7.trk")
    return path


@dataclass(frozen=True)
class Case:
    """A file that asks for a choice, and that choice in each interface's words."""

    name: str
    make: object  # folder -> path
    field: str
    api: dict  # keywords that trigger the error in Python (besides the file)
    api_words: str  # what Python's message says
    flags: list  # ringwing tracks: the flags that trigger it
    flag_words: str  # what ringwing tracks says
    fix: list  # ringwing tracks: the flags that make the choice
    option: str  # compare: the comma options that trigger it ("" for none)
    option_words: str  # what compare says ({file}: the file as typed)
    option_fix: str  # compare: the comma options that make the choice
    keyword: str  # the API's spelling, which the command line must not show


CASES = [
    Case(
        name="table without unit",
        make=_tracker_table,
        field="length_unit",
        api={},
        api_words="pass length_unit='m', 'cm' or 'mm'",
        flags=[],
        flag_words="pass --length-unit m, cm or mm",
        fix=["--length-unit", "m"],
        option="",
        option_words="pass {file},length_unit=m|cm|mm",
        option_fix=",length_unit=m",
        keyword="length_unit='",
    ),
    Case(
        name=".trk without unit",
        make=_without_unit,
        field="length_unit",
        api={},
        api_words="pass length_unit='m', 'cm' or 'mm'",
        flags=[],
        flag_words="pass --length-unit m, cm or mm",
        fix=["--length-unit", "cm"],
        option="",
        option_words="pass {file},length_unit=m|cm|mm",
        option_fix=",length_unit=cm",
        keyword="length_unit='",
    ),
    Case(
        name="unit contradicting the .trk",
        make=lambda folder: HANDMADE,
        field="length_unit",
        api={"length_unit": "m"},
        api_words="length_unit: the file says its lengths are in 'cm', not 'm'; leave the unit out or give "
        "length_unit='cm'",
        flags=["--length-unit", "m"],
        flag_words="--length-unit: the file says its lengths are in 'cm', not 'm'; leave the unit out or "
        "give --length-unit cm",
        fix=["--length-unit", "cm"],
        option=",length_unit=m",
        option_words=",length_unit=m: the file says its lengths are in 'cm', not 'm'; leave the unit out or "
        "give {file},length_unit=cm",
        option_fix=",length_unit=cm",
        keyword="length_unit='",
    ),
    Case(
        name="bare t column",
        make=lambda f: _csv(f, "bare_t.csv", ["frame", "t", "x_m", "y_m"]),
        field="time_unit",
        api={},
        api_words="pass time_unit='s', 'ms' or 'frames'",
        flags=[],
        flag_words="pass --time-unit s, ms or frames",
        fix=["--time-unit", "s"],
        option="",
        option_words="pass {file},time_unit=s|ms|frames",
        option_fix=",time_unit=s",
        keyword="time_unit='",
    ),
    Case(
        name="bare x and y columns",
        make=lambda f: _csv(f, "bare_x.csv", ["frame", "t_s", "x", "y"]),
        field="length_unit",
        api={},
        api_words="pass length_unit='m', 'cm' or 'mm'",
        flags=[],
        flag_words="pass --length-unit m, cm or mm",
        fix=["--length-unit", "m"],
        option="",
        option_words="pass {file},length_unit=m|cm|mm",
        option_fix=",length_unit=m",
        keyword="length_unit='",
    ),
    Case(
        name="times in frames",
        make=lambda f: _csv(f, "frames.csv", ["frame", "x_m", "y_m"], (0, 2, 3)),
        field="frame_rate_hz",
        api={"time_unit": "frames"},
        api_words="pass frame_rate_hz=HZ",
        flags=["--time-unit", "frames"],
        flag_words="pass --frame-rate HZ",
        fix=["--time-unit", "frames", "--frame-rate", "30"],
        option=",time_unit=frames",
        option_words="pass {file},time_unit=frames,frame_rate=HZ",
        option_fix=",time_unit=frames,frame_rate=30",
        keyword="frame_rate_hz=",
    ),
    Case(
        name="no time column",
        make=lambda f: _csv(f, "no_time.csv", ["frame", "x_m", "y_m"], (0, 2, 3)),
        field="time_unit",
        api={},
        api_words="or pass time_unit='frames' and frame_rate_hz=HZ",
        flags=[],
        flag_words="or pass --time-unit frames and --frame-rate HZ",
        fix=["--time-unit", "frames", "--frame-rate", "30"],
        option="",
        option_words="or pass {file},time_unit=frames and {file},frame_rate=HZ",
        option_fix=",time_unit=frames,frame_rate=30",
        keyword="time_unit='",
    ),
    Case(
        name="a frame rate for seconds",
        make=lambda f: S7_CSV,
        field="frame_rate_hz",
        api={"frame_rate_hz": 30.0},
        api_words="frame_rate_hz: column 't_s' is in 's', not in frames: a frame rate changes nothing",
        flags=["--frame-rate", "30"],
        flag_words="--frame-rate: column 't_s' is in 's', not in frames",
        fix=[],
        option=",frame_rate=30",
        option_words=",frame_rate=30: column 't_s' is in 's', not in frames",
        option_fix="",
        keyword="frame_rate_hz:",
    ),
    Case(
        name="several projects in a .trz",
        make=_two_projects,
        field="trk",
        api={},
        api_words="choose one with trk='gopro8.trk' or 's7.trk'",
        flags=[],
        flag_words="choose one with --trk-name gopro8.trk or s7.trk",
        fix=["--trk-name", "s7.trk"],
        option="",
        option_words="choose one with {file},trk=gopro8.trk|s7.trk",
        option_fix=",trk=s7.trk",
        keyword="trk='",
    ),
    Case(
        name="a project not in the .trz",
        make=_two_projects,
        field="trk",
        api={"trk": "s9.trk"},
        api_words="trk: 's9.trk' is not in the zip",
        flags=["--trk-name", "s9.trk"],
        flag_words="--trk-name: 's9.trk' is not in the zip",
        fix=["--trk-name", "gopro8.trk"],
        option=",trk=s9.trk",
        option_words=",trk=s9.trk: 's9.trk' is not in the zip",
        option_fix=",trk=gopro8.trk",
        keyword=": trk: ",
    ),
    Case(
        name="a time unit for a .trk",
        make=lambda f: GOPRO_TRK,
        field="time_unit",
        api={"time_unit": "s"},
        api_words="time_unit: does not apply to a Tracker project (.trk)",
        flags=["--time-unit", "s"],
        flag_words="--time-unit: does not apply to a Tracker project (.trk)",
        fix=[],
        option=",time_unit=s",
        option_words=",time_unit=s: does not apply to a Tracker project (.trk)",
        option_fix="",
        keyword=": time_unit: ",
    ),
    Case(
        name="extra column",
        make=lambda f: _csv(f, "extra.csv", ["frame", "t_s", "x_m", "y_m"], extra="vx_m_s"),
        field="extra_columns",
        api={},
        api_words="pass extra_columns='ignore' to skip it",
        flags=[],
        flag_words="pass --extra-columns ignore to skip it",
        fix=["--extra-columns", "ignore"],
        option="",
        option_words="pass {file},extra_columns=ignore to skip it",
        option_fix=",extra_columns=ignore",
        keyword="extra_columns='",
    ),
    Case(
        name="custom delimiter",
        make=lambda f: _tracker_table(f, "bar.txt", "|"),
        field="delimiter",
        api={"length_unit": "m"},
        api_words="pass delimiter='CHAR' if the file has another",
        flags=["--length-unit", "m"],
        flag_words="pass --delimiter CHAR if the file has another",
        fix=["--length-unit", "m", "--delimiter", "|"],
        option=",length_unit=m",
        option_words="a delimiter of its own: {file},length_unit=m,delimiter=CHAR",
        option_fix=",length_unit=m,delimiter=|",
        keyword="delimiter='",
    ),
]


def _one_line(capsys) -> str:
    err = capsys.readouterr().err.strip()
    assert err and "\n" not in err and "Traceback" not in err, err
    return err


@pytest.mark.parametrize("case", CASES, ids=[c.name for c in CASES])
def test_python_names_the_keyword(case, tmp_path):
    path = case.make(tmp_path)
    with pytest.raises(InputError) as caught:
        read_tracks(path, **case.api)
    assert caught.value.field == case.field
    assert case.api_words in str(caught.value), str(caught.value)
    assert str(caught.value).startswith(str(path))


@pytest.mark.parametrize("case", CASES, ids=[c.name for c in CASES])
def test_tracks_names_its_flag_and_the_flag_works(case, tmp_path, capsys):
    path = case.make(tmp_path)
    assert main(["tracks", str(path), *case.flags]) == 2
    err = _one_line(capsys)
    assert case.flag_words in err and case.keyword not in err, err
    assert main(["tracks", str(path), *case.fix, "--json"]) == 0, capsys.readouterr().err
    assert '"tracks"' in capsys.readouterr().out


@pytest.mark.parametrize("case", CASES, ids=[c.name for c in CASES])
def test_compare_names_the_comma_option_and_the_option_works(case, tmp_path, capsys):
    path = case.make(tmp_path)
    entry = f"{path}{case.option}"
    assert main(["compare", entry, "--no-corridor"]) == 2
    err = _one_line(capsys)
    expected = case.option_words.format(file=path)
    assert expected in err and case.keyword not in err.replace(f"{path},", ""), err
    for flag in case.flags:  # the flags of ringwing tracks are not compare's words
        assert not flag.startswith("--") or flag not in err, err
    assert main(["compare", f"{path}{case.option_fix}", "--no-corridor", "--json"]) == 0, (
        capsys.readouterr().err
    )
    assert '"observed"' in capsys.readouterr().out


def test_figures_names_the_comma_option_after_its_file(tmp_path, capsys):
    table = _tracker_table(tmp_path)
    assert main(["figures", "--out", str(tmp_path / "figs"), "--observed", f"{table},plane=xz"]) == 2
    err = _one_line(capsys)
    assert f"pass {table},plane=xz,length_unit=m|cm|mm" in err and "length_unit='" not in err, err
    assert not (tmp_path / "figs").exists() or not any((tmp_path / "figs").iterdir())


@pytest.mark.parametrize(
    ("entry", "message"),
    [
        (",length_unit=in", "--observed: length_unit='in' is not allowed; choose m, cm, mm"),
        (",time_unit=min", "--observed: time_unit='min' is not allowed; choose s, ms, frames"),
        (",frame_rate=0", "--observed: frame_rate=0 is not allowed; a frame rate > 0 Hz is required"),
        (",frame_rate=fast", "--observed: frame_rate: 'fast' is not a number (Hz)"),
        (",delimiter=pipe", "--observed: delimiter='pipe' is not allowed; choose tab, comma"),
        (",trk=", "--observed: trk= names no project"),
    ],
)
def test_bad_comma_options_are_refused_before_reading(entry, message, capsys):
    assert main(["compare", f"{S7_CSV}{entry}"]) == 2
    assert message in _one_line(capsys)


@pytest.mark.parametrize(
    ("flags", "message"),
    [
        (["--frame-rate", "0"], "--frame-rate: 0 Hz is not allowed; a frame rate > 0 Hz is required"),
        (["--delimiter", "pipe"], "--delimiter: 'pipe' is not allowed; give tab, comma, semicolon"),
        (
            ["--trk-name", "a.trk"],
            "--trk-name: does not apply to a track CSV; it is for a Tracker zip (.trz)",
        ),
    ],
)
def test_bad_reader_flags_name_the_flag(flags, message, capsys):
    assert main(["tracks", str(S7_CSV), *flags]) == 2
    assert message in _one_line(capsys)


def test_an_unknown_keyword_is_a_type_error_in_python():
    with pytest.raises(TypeError, match="unexpected keyword argument 'colour'"):
        read_tracks(S7_CSV, colour="red")


def test_camera_undistort_chooses_the_project_of_a_trz(tmp_path, capsys):
    from ringwing.experiment.tracker import CoordSystem, write_trk

    from .test_row_errors import _camera

    camera = str(_camera(tmp_path))
    coords = CoordSystem.fixed((320.0, 240.0), 0.0, 500.0)
    archive = tmp_path / "pair.trz"
    with zipfile.ZipFile(archive, "w") as zipped:
        for name, x0 in (("left.trk", 100.0), ("right.trk", 200.0)):
            marks = {"ball": ([0, 1, 2], [x0, x0 + 10, x0 + 20], [50.0, 60.0, 70.0])}
            project = write_trk(tmp_path / name, marks, coords=coords, delta_t_ms=1000 / 30, stepcount=3,
                                width=640, height=480)  # fmt: skip
            zipped.write(project, name)
    assert main(["camera", "undistort", str(archive), "--camera", camera]) == 2
    err = _one_line(capsys)
    assert "choose one with --trk-name left.trk or right.trk" in err and "trk='" not in err, err
    assert (
        main(["camera", "undistort", str(archive), "--camera", camera, "--trk-name", "right.trk", "--json"])
        == 0
    )
    assert '"x_px"' in capsys.readouterr().out
    assert (
        main(["camera", "undistort", str(tmp_path / "left.trk"), "--camera", camera, "--trk-name", "x"]) == 2
    )
    assert "--trk-name: applies to a .trz" in _one_line(capsys)


def test_remedy_tokens_are_spelled_by_each_interface():
    from ringwing.errors import spell

    assert spell("pass {remedy:length_unit=m|cm}") == "pass length_unit='m' or 'cm'"
    assert spell("pass {remedy:frame_rate_hz}") == "pass frame_rate_hz=HZ"
    assert spell("{remedy:clamp}") == "extrapolate='clamp'"
    assert (
        spell("{remedy:length_unit=cm}", {"length_unit": lambda v: f"--length-unit {v[0]}"})
        == "--length-unit cm"
    )
    assert spell("{remedy:unknown=a|b} {braces}") == "{remedy:unknown=a|b} {braces}"  # left as it is


def test_an_unnamed_input_error_keeps_its_field_and_survives_pickling():
    import pickle

    error = InputError("length_unit", "no unit; pass {remedy:length_unit=m}", where="a.txt: ", named=False)
    assert str(error) == "a.txt: no unit; pass length_unit='m'" and error.field == "length_unit"
    assert error.words("--length-unit") == "a.txt: no unit; pass length_unit='m'"  # the remedy names it
    back = pickle.loads(pickle.dumps(error))
    assert (back.field, back.named, str(back)) == ("length_unit", False, str(error))


def test_known_points_name_the_line_of_a_bad_cell(tmp_path):
    """``read_world_points`` (triangulate --world-points): blank lines counted as an editor counts them."""
    from ringwing.experiment.camera.tracks import read_world_points

    path = tmp_path / "marks.csv"
    rows = ["x_m,y_m,z_m,x_px,y_px", "0,0,0,10,20", "", "10,0,0,30,20", "20,0,0,50,oops", "30,0,0,70,20"]
    path.write_text("\n".join(rows) + "\n", encoding="utf-8")
    with pytest.raises(ValueError, match=r"marks\.csv: line 5, column 'y_px': 'oops' is not a finite number"):
        read_world_points(path)


@pytest.mark.parametrize(
    ("make", "option", "words", "fix"),
    [
        (_without_unit, "", "pass {file},length_unit=m|cm|mm", ",length_unit=cm"),
        (_two_projects, "", "choose one with {file},trk=gopro8.trk|s7.trk", ",trk=s7.trk"),
        (
            lambda folder: HANDMADE,
            ",length_unit=m",
            ",length_unit=m: the file says its lengths are in 'cm'",
            "",
        ),
        (lambda folder: HANDMADE, ",trk=a.trk", ",trk=a.trk: does not apply to a Tracker project (.trk)", ""),
    ],
    ids=["no unit", "several projects", "contradicting unit", "trk for a .trk"],
)
def test_track_video_calibration_takes_the_readers_choices_after_the_file(
    make, option, words, fix, tmp_path, capsys
):
    pytest.importorskip("cv2")
    video = str(Path(__file__).parent / "data" / "real" / "toss15.mp4")
    project = make(tmp_path)
    assert main(["track-video", video, "--calibration", f"{project}{option}", "--json"]) == 2
    err = _one_line(capsys)
    assert f"--calibration: {project}: " in err and words.format(file=project) in err, err
    assert "length_unit='" not in err and "trk='" not in err, err
    assert main(["track-video", video, "--calibration", f"{project}{fix}", "--json"]) == 0, (
        capsys.readouterr().err
    )
    assert '"x_m"' in capsys.readouterr().out


def _pair_of_projects(folder: Path) -> Path:
    """A .trz of two projects (left, right), each one track of six marks in a 640x480 image."""
    from ringwing.experiment.tracker import CoordSystem, write_trk

    coords = CoordSystem.fixed((320.0, 240.0), 0.0, 500.0)
    archive = folder / "pair.trz"
    with zipfile.ZipFile(archive, "w") as zipped:
        for name, x0 in (("left.trk", 300.0), ("right.trk", 280.0)):
            frames = list(range(6))  # triangulation needs at least 5 moments
            marks = {"ball": (frames, [x0 + 10 * f for f in frames], [200.0 + 10 * f for f in frames])}
            project = write_trk(folder / name, marks, coords=coords, delta_t_ms=1000 / 30, stepcount=6,
                                width=640, height=480)  # fmt: skip
            zipped.write(project, name)
    return archive


def test_triangulate_takes_the_readers_choices_after_each_track(tmp_path, capsys):
    pytest.importorskip("cv2")
    from ringwing.experiment.camera import StereoModel
    from ringwing.experiment.camera.storage import write_stereo

    from .test_row_errors import _camera

    camera = _camera(tmp_path)
    from ringwing.experiment.camera.storage import read_camera

    model = read_camera(camera)
    stereo = write_stereo(
        tmp_path / "stereo.yaml", StereoModel(model, model, np.eye(3), np.array([-0.5, 0, 0]), 0.5)
    )
    pair = _pair_of_projects(tmp_path)
    argv = ["triangulate", "--stereo", str(stereo), "--time-offset", "0", "--json"]
    assert main([*argv, str(pair), f"{pair},trk=right.trk"]) == 2
    err = _one_line(capsys)
    assert f"TRACK_A: {pair}: the zip holds several projects" in err, err
    assert f"choose one with {pair},trk=left.trk|right.trk" in err and "trk='" not in err, err
    assert main([*argv, f"{HANDMADE}", f"{pair},trk=right.trk"]) == 2
    err = _one_line(capsys)
    assert f"name one with {HANDMADE},track=ring|stick end" in err and "track='" not in err, err
    assert main([*argv, f"{pair},trk=left.trk", f"{pair},trk=right.trk"]) == 0, capsys.readouterr().err
    assert '"x_m"' in capsys.readouterr().out
    assert main([*argv, f"{HANDMADE},trk=left.trk", str(pair)]) == 2
    assert "TRACK_A: trk= applies to a .trz" in _one_line(capsys)


def test_camera_undistort_names_the_track_of_a_project_with_several(tmp_path, capsys):
    from .test_row_errors import _camera

    camera = str(_camera(tmp_path))
    assert main(["camera", "undistort", str(HANDMADE), "--camera", camera]) == 2
    err = _one_line(capsys)
    assert "name one with --track-name ring or stick end" in err and "track='" not in err, err
