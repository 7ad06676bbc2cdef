"""``ringwing figures``: the paper's figure set in one command, its outputs checked before any flight.

One full run writes all eight figures with the shipped synthetic observation (the other tests ask
for single cheap figures); bad input is refused in one line with exit code 2, before any flight.
"""

import time
from importlib import resources

import pytest

from ringwing.cli import build_parser, main
from ringwing.cli.figures import FIGURES, MONTE_CARLO_N, SOBOL_N_BASE, read_observed
from tests._places import make_places

DATA = resources.files("ringwing").joinpath("data")
GOPRO = str(DATA / "launch1_synthetic_gopro8.trk")
S7 = str(DATA / "launch1_synthetic_s7.csv")
TRUTH = str(DATA / "launch1_synthetic_gopro8_truth.csv")
PDF_MAGIC = b"%PDF-"


@pytest.fixture
def places(tmp_path):
    return make_places(tmp_path)


def _fly_never(monkeypatch):
    """Make every flight an error: a refusal must come before the first one."""

    def refuse(*args, **kwargs):
        raise AssertionError("flew before refusing")

    import ringwing.analysis.batch as batch
    import ringwing.flight as flight

    monkeypatch.setattr(flight, "simulate", refuse)
    monkeypatch.setattr(batch, "simulate_many", refuse)
    for name in ("sweeps", "uncertainty", "optimum", "sensitivity"):
        monkeypatch.setattr(f"ringwing.analysis.{name}.simulate_many", refuse)


def test_all_figures_in_one_command(tmp_path, capsys, monkeypatch):
    """Every figure of the set, as PDF, with observed data from a Tracker project and a track CSV.

    Each figure is checked as it is saved: a legend, and no text anywhere that carries a label of
    the paper's source ("fig:..."): the file name and docs/figures.md cite the paper instead.
    """
    from matplotlib.text import Text

    import ringwing.plotting.figures as figures

    seen = {}
    save = figures.save_figure

    def checked(fig, path, **kwargs):
        seen[path.stem] = fig
        texts = [t.get_text() for t in fig.findobj(Text)]
        assert not [t for t in texts if "fig:" in t], path.stem
        assert fig.legends or any(ax.get_legend() for ax in fig.axes), path.stem
        return save(fig, path, **kwargs)

    monkeypatch.setattr(figures, "save_figure", checked)
    out = tmp_path / "figs"
    start = time.monotonic()
    code = main(
        ["figures", "--out", str(out), "--format", "pdf",
         "--observed", f"{GOPRO},t0=0.5,camera=GoPro8", f"{S7},plane=yz,t0=0.8,sign=-1,camera=S7"]
    )  # fmt: skip
    elapsed = time.monotonic() - start
    captured = capsys.readouterr()
    assert code == 0, captured.err
    lines = captured.out.strip().splitlines()
    assert lines == [str(out / f"{name}.pdf") for name in FIGURES]  # one line per file, in order
    for name in FIGURES:
        assert (out / f"{name}.pdf").read_bytes()[:5] == PDF_MAGIC
    assert list(seen) == list(FIGURES)
    # the observed tracks are on the panels that have their columns: the GoPro8's x on a, the S7's y on c
    panels = seen["all-results"].axes
    assert any(c.get_label() == "observed (GoPro8)" for c in panels[0].containers)
    assert any(c.get_label() == "observed (S7)" for c in panels[2].containers)
    assert "replaced" not in captured.err
    assert elapsed < 60, f"{elapsed:.1f} s"


def test_only_and_formats_and_replacing(tmp_path, capsys):
    out = tmp_path / "deep" / "figs"  # made if missing
    assert main(["figures", "--out", str(out), "--only", "aero-coefficients", "--format", "svg"]) == 0
    assert capsys.readouterr().out.strip() == str(out / "aero-coefficients.svg")
    assert b"<svg" in (out / "aero-coefficients.svg").read_bytes()
    assert main(["figures", "--out", str(out), "--only", "aero-coefficients", "aero-coefficients"]) == 0
    captured = capsys.readouterr()
    assert captured.out.strip() == str(out / "aero-coefficients.png") and captured.err == ""
    assert main(["figures", "--out", str(out), "--only", "aero-coefficients"]) == 0
    captured = capsys.readouterr()
    assert captured.err.strip() == f"ringwing: replaced {out / 'aero-coefficients.png'}"


def test_the_command_is_listed_with_its_defaults():
    parser = build_parser()
    overview = parser.format_help()
    assert "figures" in overview and "the paper's figure set" in overview
    help_text = parser._subparsers._group_actions[0].choices["figures"].format_help()
    for name in FIGURES:
        assert name in help_text
    assert "--observed" in help_text and "t0=S" in help_text and "png" in help_text
    assert (MONTE_CARLO_N, SOBOL_N_BASE) == (2_000, 64)


def test_observed_files_are_read_as_the_readers_read_them():
    gopro, truth = read_observed([f"{GOPRO},t0=0.5,camera=GoPro8", TRUTH])
    assert gopro.label == "observed (GoPro8)" and gopro.has("x_m", "z_m", "vx_m_s")
    assert gopro.values("t_s")[0] == pytest.approx(0.0, abs=1e-12)
    assert truth.label == "launch1_synthetic_gopro8_truth" and truth.has("x_m", "y_m", "z_m")
    (s7,) = read_observed([f"{S7},plane=yz,t0=0.8,sign=-1"])
    assert s7.has("y_m", "z_m") and not s7.has("x_m")
    assert s7.values("y_m").max() > 1.5  # the late swerve to the left, +y with sign=-1


#: (arguments, a fragment of the one line); paths in braces from tests/_places.py.
BAD = [
    (["--format", "jpg"], "--format: 'jpg' is not allowed"),
    (["--only", "nope"], "--only: 'nope' is not allowed"),
    (["--only"], "--only: expected at least one argument"),
    (["--out", "{afile}"], "is a file, not a folder"),
    (["--out", "{afile}/sub"], "cannot be made"),
    (["--out", ""], "--out"),
    (["--observed"], "--observed: expected at least one argument"),
    (["--observed", "{missing}/x.trk"], "does not exist"),
    (["--observed", "{folder}"], "is a folder"),
    (["--observed", "{bin}"], "is not a UTF-8 text file"),
    (["--observed", "{notable}"], "is neither a Tracker .trk/.trz"),
    (["--observed", "{empty}"], "is neither a Tracker .trk/.trz"),
    (["--observed", GOPRO + ",plane=zz"], "plane='zz' is not allowed"),
    (["--observed", GOPRO + ",t0=abc"], "t0: 'abc' is not a number"),
    (["--observed", GOPRO + ",t0=nan"], "t0: 'nan' is not allowed"),
    (["--observed", GOPRO + ",sign=2"], "sign='2' is not allowed"),
    (["--observed", GOPRO + ",camera=Nope"], "camera='Nope' is not a camera preset"),
    (["--observed", GOPRO + ",camera=S7,plane=xz"], "films the yz-plane"),
    (["--observed", GOPRO + ",t0"], "is not KEY=VALUE"),
    (["--observed", TRUTH + ",t0=1"], "t0 applies to tracks only"),
    (
        ["--observed", GOPRO, "--only", "sobol"],
        "--observed: applies to trajectory-3d, all-results, drift only",
    ),
]


@pytest.mark.parametrize(("args", "fragment"), BAD, ids=[" ".join(a)[-60:] for a, _ in BAD])
def test_bad_input_is_one_line_and_exit_2_before_any_flight(
    args, fragment, places, tmp_path, capsys, monkeypatch
):
    _fly_never(monkeypatch)
    # a case that names its own --out gives it once (a flag given twice is an error of its own)
    default = [] if "--out" in args else ["--out", str(tmp_path / "out")]
    argv = ["figures", *default, *[a.format(**places) for a in args]]
    code = main(argv)
    captured = capsys.readouterr()
    lines = captured.err.strip().splitlines()
    assert code == 2, captured.err
    assert len(lines) == 1 and lines[0].startswith("ringwing: error: "), captured.err
    assert fragment.format(**places) in lines[0], lines[0]
    assert captured.out == "" and "Traceback" not in captured.err
    assert not (tmp_path / "out").exists()


def test_a_figure_name_taken_by_a_folder_is_refused(tmp_path, capsys, monkeypatch):
    _fly_never(monkeypatch)
    (tmp_path / "all-results.png").mkdir()
    assert main(["figures", "--out", str(tmp_path)]) == 2
    (line,) = capsys.readouterr().err.strip().splitlines()
    assert "all-results.png" in line and "is a folder" in line


def test_a_malformed_tracker_project_names_the_file(tmp_path, capsys, monkeypatch):
    _fly_never(monkeypatch)
    bad = tmp_path / "bad.trk"
    bad.write_text("<?xml version='1.0'?><object class='nothing'>")
    assert main(["figures", "--out", str(tmp_path / "o"), "--observed", str(bad)]) == 2
    (line,) = capsys.readouterr().err.strip().splitlines()
    assert str(bad) in line


def test_without_salib_the_sobol_figure_is_skipped_or_refused(tmp_path, capsys, monkeypatch):
    """Without the sensitivity extra: every other figure and a one-line note; --only sobol is an error."""
    import matplotlib.pyplot as plt

    import ringwing.cli.figures as command

    monkeypatch.setattr(command, "sensitivity_available", lambda: False)
    drawn = []

    def fake(name):
        def make(results, observed):
            drawn.append(name)
            return plt.figure()

        return make

    monkeypatch.setattr(command, "MAKERS", {name: fake(name) for name in FIGURES})
    assert main(["figures", "--out", str(tmp_path)]) == 0
    captured = capsys.readouterr()
    assert drawn == [name for name in FIGURES if name != "sobol"]
    assert len(captured.out.strip().splitlines()) == len(FIGURES) - 1
    assert (
        captured.err.strip()
        == 'ringwing: skipping sobol: it needs SALib: pip install "ringwing[sensitivity]"'
    )
    assert main(["figures", "--out", str(tmp_path), "--only", "sobol"]) == 2
    (line,) = capsys.readouterr().err.strip().splitlines()
    assert line.startswith("ringwing: error: --only sobol:") and "ringwing[sensitivity]" in line
