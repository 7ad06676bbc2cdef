"""Outputs of the command line and of the study files (issue 7, 'Outputs checked before any work, and
never lost'): paths checked before the first flight, existing files kept or replaced by rule, writes
that never leave half a file, and study CSV files that plain pandas reads."""

import json
from pathlib import Path

import pandas as pd
import pytest

from ringwing._io import atomic_path
from ringwing.analysis.io import load_table, rerun_command, save_table, sidecar_path
from ringwing.cli import main
from tests._places import make_places

MC = ["montecarlo", "-n", "20", "--seed", "3", "--only", "speed"]
OUTPUT_FLAGS = ("--save", "--checkpoint", "--plot", "--csv", "--out")


@pytest.fixture
def no_flights(monkeypatch):
    """Any flight, single or in a batch, fails the test: what is checked must be checked before."""
    import ringwing.analysis.execution as execution
    import ringwing.flight as flight

    def flew(*args, **kwargs):
        raise AssertionError("a flight was flown before the outputs were checked")

    monkeypatch.setattr(execution, "run_tasks", flew)
    monkeypatch.setattr(flight, "simulate", flew)


@pytest.fixture
def places(tmp_path):
    return make_places(tmp_path)


def _existing(path):
    path.write_text("old,contents\n1,2\n")
    return path


@pytest.mark.parametrize(
    ("args", "fragment"),
    [
        ([*MC, "--save", "{missing}/x.parquet"], "does not exist"),
        ([*MC, "--save", "{afile}/x.csv"], "is a file, not a folder"),
        ([*MC, "--save", "{folder}"], "is a folder"),
        ([*MC, "--save", "{folder}/x.txt"], "allowed: .parquet, .csv"),
        ([*MC, "--save", "{folder}/x"], "has no suffix"),
        ([*MC, "--save", "{existing_csv}"], "--overwrite"),
        ([*MC, "--checkpoint", "{afile}"], "is a file, not a folder"),
        ([*MC, "--checkpoint", "{afile}/sub"], "cannot be made"),
        (["simulate", "--plot", "{folder}"], "is a folder"),
        (["simulate", "--plot", "{folder}/noext"], "has no suffix; allowed: .png, "),
        (["simulate", "--plot", "{folder}/x.docx"], ".pdf"),
        (["simulate", "--plot", "{missing}/x.png"], "does not exist"),
        (["simulate", "--csv", "{missing}/x.csv"], "does not exist"),
        (["simulate", "--csv", "{folder}/x.txt"], "allowed: .csv"),
        (["simulate", "--csv", "{folder}"], "is a folder"),
        (["demo", "--out", "{afile}"], "is a file, not a folder"),
        (["demo", "--out", "{afile}/sub"], "cannot be made"),
    ],
)
def test_outputs_are_checked_before_the_first_flight(args, fragment, places, no_flights, capsys):
    """Issue 7: `montecarlo -n 200000 --save /nonexistent/dir/x.parquet` failed after 22 s of flying and
    the results were lost; `--plot DIR` wrote DIR.png, `--plot noext` wrote noext.png. Every output path
    is checked before the first flight, in one line naming the flag and the path."""
    argv = [a.format(**places) for a in args]
    assert main(argv) == 2
    (line,) = capsys.readouterr().err.strip().splitlines()
    flag = next(a for a in argv if a in OUTPUT_FLAGS)
    assert line.startswith(f"ringwing: error: {flag}: ") and fragment in line, line
    assert Path(places["afile"]).read_text() == "keep me"


def test_plot_formats_are_matplotlib_s(capsys, tmp_path):
    """The formats --plot lists are the ones matplotlib saves."""
    from matplotlib.backend_bases import FigureCanvasBase

    assert main(["simulate", "--plot", str(tmp_path / "noext")]) == 2
    line = capsys.readouterr().err
    assert all(f".{suffix}" in line for suffix in FigureCanvasBase.get_supported_filetypes())


def test_study_save_refuses_an_existing_file_unless_overwrite(tmp_path, capsys):
    """Issue 7: a study's --save (minutes or hours of flights) refuses an existing file; --overwrite
    replaces it."""
    path = _existing(tmp_path / "mc.csv")
    assert main([*MC, "--save", str(path)]) == 2
    assert "--overwrite" in capsys.readouterr().err and path.read_text() == "old,contents\n1,2\n"
    assert main([*MC, "--save", str(path), "--overwrite", "--json"]) == 0
    capsys.readouterr()
    table, study = load_table(path)
    assert len(table) == 20 and study["kind"] == "montecarlo" and "--overwrite" in study["argv"]
    assert "--overwrite" not in rerun_command(path) and "--save" not in rerun_command(path)


def test_single_flight_files_are_replaced_and_named(tmp_path, capsys):
    """Issue 7: --csv and --plot of one flight (seconds of work) may replace a file, and say so."""
    csv, png = _existing(tmp_path / "f.csv"), _existing(tmp_path / "f.png")
    assert main(["simulate", "--csv", str(csv), "--plot", str(png)]) == 0
    (line,) = capsys.readouterr().err.strip().splitlines()
    assert line.startswith("ringwing: replaced ") and str(csv) in line and str(png) in line
    assert csv.read_text().startswith("t_s,") and png.read_bytes()[:4] == b"\x89PNG"
    fresh = tmp_path / "new.csv"
    assert main(["simulate", "--csv", str(fresh)]) == 0
    assert capsys.readouterr().err == ""  # nothing replaced, nothing said


def _leftovers(folder):
    return sorted(p.name for p in folder.iterdir() if p.name.startswith("."))


def _half_then_fail(path, *args, **kwargs):
    """A writer that dies after writing part of its file."""
    with open(path, "w") as handle:
        handle.write("t_s,x_m\n0.0,")
    raise RuntimeError("the writer died midway")


@pytest.mark.parametrize("suffix", [".csv", ".parquet"])
def test_a_writer_dying_midway_leaves_the_original(suffix, tmp_path, monkeypatch):
    """Issue 7: every output goes through a temporary file renamed over the target, so a crash never
    leaves half a file: the original is untouched and no temporary file is left."""
    import pyarrow.parquet as pq

    table = pd.DataFrame({"distance_m": [37.9, 38.1]})
    path = save_table(table, tmp_path / f"study{suffix}", {"kind": "montecarlo", "n": 2})
    before = path.read_bytes()
    if suffix == ".csv":
        monkeypatch.setattr(pd.DataFrame, "to_csv", lambda self, target, **kw: _half_then_fail(target))
    else:
        monkeypatch.setattr(pq, "write_table", lambda arrow, target, **kw: _half_then_fail(target))
    with pytest.raises(RuntimeError, match="midway"):
        save_table(pd.DataFrame({"distance_m": [1.0, 2.0, 3.0]}), path, {"kind": "montecarlo", "n": 3})
    assert path.read_bytes() == before and _leftovers(tmp_path) == []
    if suffix == ".csv":  # the definition was rewritten whole, the table kept: the old table reads
        assert pd.read_csv(path)["distance_m"].tolist() == [37.9, 38.1]


def test_simulate_csv_and_plot_writers_dying_midway_leave_the_originals(tmp_path, monkeypatch, capsys):
    """The files of `simulate --csv/--plot` are written the same way: the command fails in one line and
    the files that were there are as they were.  A writer that raises a RuntimeError is a fault, not bad
    input: exit code 3 since issue 16 ('an internal fault ... never bad input'; it was 2)."""
    import matplotlib.figure

    import ringwing.flight as flight_module

    csv, png = _existing(tmp_path / "f.csv"), _existing(tmp_path / "f.png")
    monkeypatch.setattr(flight_module.Flight, "to_csv", lambda self, target, dt=None: _half_then_fail(target))
    assert main(["simulate", "--csv", str(csv)]) == 3
    assert "midway" in capsys.readouterr().err
    monkeypatch.setattr(
        matplotlib.figure.Figure, "savefig", lambda self, target, **kw: _half_then_fail(target)
    )
    assert main(["simulate", "--plot", str(png)]) == 3
    assert "midway" in capsys.readouterr().err
    assert csv.read_text() == png.read_text() == "old,contents\n1,2\n" and _leftovers(tmp_path) == []


def test_atomic_path_renames_only_a_complete_file(tmp_path):
    target = tmp_path / "x.csv"
    with atomic_path(target) as tmp:
        assert tmp.parent == tmp_path and tmp.suffix == ".csv" and not target.exists()
        tmp.write_text("a\n")
    assert target.read_text() == "a\n" and _leftovers(tmp_path) == []
    with pytest.raises(KeyboardInterrupt), atomic_path(target) as tmp:
        tmp.write_text("b")
        raise KeyboardInterrupt
    assert target.read_text() == "a\n" and _leftovers(tmp_path) == []


# -- study files readable by plain pandas -------------------------------------------------------


def test_study_csv_reads_with_plain_pandas(tmp_path, capsys):
    """Issue 7: a saved study CSV started with `# ringwing_study: {...}`, so `pandas.read_csv(path)` gave
    45 junk columns. The CSV is now the plain table; the definition is in the sidecar
    `<name>.csv.ringwing.json`, and load_table returns both."""
    path = tmp_path / "mc.csv"
    assert main([*MC, "--json", "--save", str(path)]) == 0
    capsys.readouterr()
    plain = pd.read_csv(path)
    assert len(plain) == 20 and {"speed_m_s", "distance_m", "termination"} <= set(plain.columns)
    sidecar = sidecar_path(path)
    assert sidecar.name == "mc.csv.ringwing.json"
    definition = json.loads(sidecar.read_text())
    table, study = load_table(path)
    pd.testing.assert_frame_equal(table, plain)
    assert study == definition and study["kind"] == "montecarlo" and study["seed"] == 3


def test_study_parquet_keeps_the_definition_in_its_metadata(tmp_path, capsys):
    path = tmp_path / "mc.parquet"
    assert main([*MC, "--json", "--save", str(path)]) == 0
    capsys.readouterr()
    table, study = load_table(path)
    assert len(table) == 20 and study["n"] == 20 and not sidecar_path(path).exists()
    pd.testing.assert_frame_equal(pd.read_parquet(path), table)


def test_load_table_reads_the_first_line_format_of_ringwing_0_1_0(tmp_path, capsys):
    """Files of ringwing 0.1.0 (and 0.2.0) carry the definition as a first comment line: still read,
    and still rerun."""
    new = tmp_path / "new.csv"
    assert main([*MC, "--json", "--save", str(new)]) == 0
    first = json.loads(capsys.readouterr().out)
    table, study = load_table(new)
    old = tmp_path / "written_by_0.1.0.csv"
    with old.open("w", encoding="utf-8", newline="") as handle:  # the way 0.1.0 wrote it
        handle.write(f"# ringwing_study: {json.dumps(study, sort_keys=True)}\n")
        table.to_csv(handle, index=False, float_format="%.12g")
    again_table, again_study = load_table(old)
    pd.testing.assert_frame_equal(again_table, table)
    assert again_study == study and not sidecar_path(old).exists()
    assert main(rerun_command(old)) == 0
    assert json.loads(capsys.readouterr().out) == first


def test_load_table_names_what_is_missing(tmp_path):
    plain = tmp_path / "plain.csv"
    plain.write_text("a,b\n1,2\n")
    with pytest.raises(ValueError, match=r"plain\.csv\.ringwing\.json is missing"):
        load_table(plain)
    binary = tmp_path / "binary.csv"
    binary.write_bytes(b"\xd4\xff\x00" * 10)
    with pytest.raises(ValueError, match="is not a UTF-8 text file"):
        load_table(binary)


def test_an_unwritable_folder_is_refused_before_any_flight(tmp_path, monkeypatch, no_flights, capsys):
    """The folder of an output must be writable (checked with os.access: the tests may run as root,
    for whom permissions do not refuse anything)."""
    import ringwing.cli._outputs as outputs

    real = outputs.os.access
    monkeypatch.setattr(
        outputs.os, "access", lambda path, mode: False if str(path) == str(tmp_path) else real(path, mode)
    )
    for args in ([*MC, "--save", str(tmp_path / "x.csv")], [*MC, "--checkpoint", str(tmp_path / "ck")]):
        assert main(args) == 2
        (line,) = capsys.readouterr().err.strip().splitlines()
        assert "not writable" in line and str(tmp_path) in line


def test_figures_take_their_format_from_the_suffix(tmp_path):
    """plot_trajectories writes the format of its file's suffix; a file without a known suffix is an
    error that lists the formats (it was written as PNG under another name)."""
    import matplotlib.pyplot as plt

    import ringwing as rw
    from ringwing.plotting import figure_formats, plot_trajectories

    flight = rw.simulate("xzylo-painted", rw.Launch(speed=15.94, angle_deg=11.77, spin_hz=18.5, height=1.4))
    plot_trajectories(flight, tmp_path / "f.pdf")
    plot_trajectories(flight, tmp_path / "f.SVG")
    assert (tmp_path / "f.pdf").read_bytes()[:5] == b"%PDF-" and b"<svg" in (tmp_path / "f.SVG").read_bytes()
    with pytest.raises(ValueError, match=r"has no suffix; allowed: .*\.png"):
        plot_trajectories(flight, tmp_path / "noext")
    assert not (tmp_path / "noext").exists() and not (tmp_path / "noext.png").exists()
    assert {"png", "pdf", "svg"} <= set(figure_formats())
    plt.close("all")
