"""The paper's figure set (ringwing.plotting): what each figure shows, checked on its artists, not its pixels.

The results are real and small: the corridors of launch 1 for both turbulence models (25 flights
each), one flight, and the shipped synthetic observation of launch 1 as the experiment readers
give it.  Every figure is checked for its curves (by count and data), its labels (units, mathtext),
its legend, the scale note of trajectory views, and that no title carries a label of the paper's
source ("fig:...").
"""

import subprocess
import sys
from importlib import resources

import matplotlib

matplotlib.use("Agg")

import numpy as np
import pandas as pd
import pytest
from matplotlib.collections import PolyCollection
from matplotlib.container import ErrorbarContainer

import ringwing as rw
from ringwing import experiment as ex
from ringwing import plotting
from ringwing.aero import get_model
from ringwing.analysis.uncertainty import corridor
from ringwing.plotting import Observed
from ringwing.plotting.labels import column_label, model_name, nice_factor
from ringwing.plotting.panels import ALL_RESULT_PANELS, PARABOLA_COLUMNS

from .conftest import LAUNCH1
from .test_plotting import _close_figures  # noqa: F401 - the fixture closing every figure after a test

DATA = resources.files("ringwing").joinpath("data")
UNIT = r"\[[^\]]+\]$"


@pytest.fixture(scope="module")
def corridors():
    launch = rw.Launch(**LAUNCH1)
    return {
        m: corridor("xzylo-painted", launch, m, output_dt=0.01) for m in ("k-omega-sst", "transition-sst")
    }


@pytest.fixture(scope="module")
def flight():
    return rw.simulate("xzylo-painted", rw.Launch(**LAUNCH1))


@pytest.fixture(scope="module")
def gopro():
    """The synthetic GoPro8 track as `ringwing figures --observed FILE,t0=0.5,camera=GoPro8` reads it."""
    (track,) = ex.read_tracks(DATA / "launch1_synthetic_gopro8.trk")
    return Observed.from_track(track, time_offset_s=0.5, camera="GoPro8")


@pytest.fixture(scope="module")
def truth():
    """The synthetic flight's true positions, a launch-frame table with error bars of 2 cm."""
    table = pd.read_csv(DATA / "launch1_synthetic_gopro8_truth.csv")
    for axis in "xyz":
        table[f"sigma_{axis}_m"] = 0.02
    return Observed.from_table(table, label="truth")


def titles(fig):
    texts = [t.get_text() for t in fig.texts]
    for ax in fig.axes:
        texts += [ax.get_title(loc=loc) for loc in ("left", "center", "right")]
    return texts


def figure_legend_texts(fig):
    return [t.get_text() for legend in fig.legends for t in legend.get_texts()]


def legend_texts(ax):
    legend = ax.get_legend()
    return [] if legend is None else [t.get_text() for t in legend.get_texts()]


def by_gid(ax, gid):
    return [
        a
        for a in [*ax.lines, *ax.collections, *ax.containers]
        if getattr(a, "get_gid", lambda: None)() == gid
    ]


def assert_readable(fig):
    """No internal label of the paper's source in any title, and units on every labelled axis."""
    for text in titles(fig):
        assert "fig:" not in text and "eq:" not in text, text
    for ax in fig.axes:
        for label in (ax.get_xlabel(), ax.get_ylabel()):
            assert "fig:" not in label and "omega/2pi" not in label and "^2" not in label.replace("$^2$", "")


# --- fig:allResultPlots --------------------------------------------------------------------


def test_all_results_has_the_papers_fifteen_panels(corridors, flight, gopro):
    fig = plotting.plot_all_results(
        corridors, parabola=flight.parabola(), observed=gopro, measured={"distance_m": 38.9}
    )
    assert len(fig.axes) == 15
    assert [ax.get_title(loc="left") for ax in fig.axes] == list("abcdefghijklmno")
    assert_readable(fig)
    for ax, panel in zip(fig.axes, ALL_RESULT_PANELS, strict=True):
        assert ax.get_xlabel() == column_label(panel.x) and ax.get_ylabel() == column_label(panel.y)
        assert "[" in ax.get_ylabel(), ax.get_ylabel()  # every quantity of a-o has a unit
        nominal = by_gid(ax, "nominal")
        assert [line.get_label() for line in nominal] == [r"k-$\omega$-SST", "Transition SST"]
        # the corridor of each model: a band over time and along x, a band of y at the nominal z in c
        bands = [c for c in by_gid(ax, "corridor") if isinstance(c, PolyCollection)]
        assert len(bands) == 2, panel.letter
        parabola = by_gid(ax, "parabola")
        assert len(parabola) == (1 if panel.y in PARABOLA_COLUMNS and panel.x != "y_m" else 0), panel.letter
        observed = [
            c for c in ax.containers if isinstance(c, ErrorbarContainer) and c.get_label() == gopro.label
        ]
        assert len(observed) == (1 if gopro.has(panel.x, panel.y) else 0), panel.letter
    a, b, c = fig.axes[:3]
    assert "z stretched" in a.get_title(loc="right") and "y stretched" in b.get_title(loc="right")
    assert "equal scales" in c.get_title(loc="right") or "stretched" in c.get_title(loc="right")
    assert a.get_aspect() == pytest.approx(nice_factor(a.get_aspect()))
    # data: the nominal curves are the corridors' nominal flights
    o = fig.axes[14]
    np.testing.assert_allclose(
        by_gid(o, "nominal")[0].get_ydata(), corridors["k-omega-sst"].nominal["aoa_deg"]
    )
    # the close-up panels show the first 0.2 s only
    for letter in "ghik":
        ax = fig.axes["abcdefghijklmno".index(letter)]
        assert ax.get_xlim() == (0.0, 0.2) and ax.get_title(loc="right") == "first 0.2 s"
        assert max(line.get_xdata().max() for line in by_gid(ax, "nominal")) <= 0.2 + 1e-9
    # the parabola's acceleration is gravity
    n = fig.axes[13]
    np.testing.assert_allclose(by_gid(n, "parabola")[0].get_ydata(), 9.81, rtol=1e-6)
    # one legend names every curve of every panel
    assert len(fig.legends) == 1
    names = figure_legend_texts(fig)
    expected = [r"k-$\omega$-SST", r"k-$\omega$-SST, uncertainty", "Transition SST, uncertainty", "parabola"]
    assert {*expected, gopro.label, "torque flip", "measured landing"} <= set(names)


def test_all_results_of_a_flight_takes_its_parabola_and_has_no_band(flight):
    fig = plotting.plot_all_results(flight, early_s=0.3)
    a = fig.axes[0]
    assert [line.get_label() for line in by_gid(a, "nominal")] == [r"k-$\omega$-SST"]
    assert not by_gid(a, "corridor") and len(by_gid(a, "parabola")) == 1
    np.testing.assert_allclose(by_gid(a, "parabola")[0].get_xdata(), flight.parabola()["x_m"])
    assert fig.axes[6].get_xlim() == (0.0, 0.3)
    with pytest.raises(ValueError, match="early_s"):
        plotting.plot_all_results(flight, early_s=0)
    with pytest.raises(ValueError, match="neither a Flight"):
        plotting.plot_all_results([object()])
    with pytest.raises(ValueError, match="not an Observed"):
        plotting.plot_all_results(flight, observed=[pd.DataFrame({"t_s": [0.0]})])


# --- fig:TrajGUI ---------------------------------------------------------------------------


def test_trajectory_3d(corridors, truth, tmp_path):
    path = tmp_path / "t.svg"
    fig = plotting.plot_trajectory_3d(corridors, path, observed=[truth])
    assert path.read_bytes().lstrip()[:5] in (b"<?xml", b"<svg ")
    (ax,) = fig.axes
    assert ax.name == "3d"
    assert (
        len(by_gid(ax, "nominal")) == 2
        and len(by_gid(ax, "corridor")) == 4
        and len(by_gid(ax, "observed")) == 1
    )
    z = by_gid(ax, "nominal")[0].get_data_3d()[2]
    np.testing.assert_allclose(z, corridors["k-omega-sst"].nominal["z_m"])
    assert "[m]" in ax.get_xlabel() and "[m]" in ax.get_ylabel() and "[m]" in ax.get_zlabel()
    (note,) = [t.get_text() for t in ax.texts if t.get_gid() == "scale-note"]
    assert note.startswith("x to scale; y stretched") and "z stretched" in note
    # the box is the data's extent times the stated factors
    factors = [float(part.split("\u00d7")[1]) for part in note.split("; ")[1].split(", ")]
    box = ax.get_box_aspect()
    spans = [np.ptp(np.concatenate([line.get_data_3d()[k] for line in ax.get_lines()])) for k in range(3)]
    assert box[1] / box[0] == pytest.approx(factors[0] * spans[1] / spans[0], rel=1e-6)
    assert box[2] / box[0] == pytest.approx(factors[1] * spans[2] / spans[0], rel=1e-6)
    assert set(legend_texts(ax)) >= {r"k-$\omega$-SST", "Transition SST", "truth"}
    assert_readable(fig)


# --- fig:AoAComparison_xy, fig:ComparisonColorDrift ----------------------------------------


def test_drift_marks_the_flips_and_their_range(corridors, flight, truth):
    fig = plotting.plot_drift({"k-omega-sst": corridors["k-omega-sst"], "one flight": flight}, observed=truth)
    (ax,) = fig.axes
    flips = by_gid(ax, "flip")
    assert len(flips) == 1 + len(flight.summary()["torque_flips"])
    first = corridors["k-omega-sst"].batch.table()
    assert flips[0].get_xdata()[0] == pytest.approx(first["first_flip_x_m"][0])
    assert flips[1].get_xdata()[0] == pytest.approx(flight.summary()["torque_flips"][0]["x_m"])
    # the corridor's flip range: its runs' first flips combined by the corridor's rule (appendix 'Error
    # Approximation for the Simulation'): per parameter the larger same-signed deviation of its +delta
    # and -delta runs, added in quadrature above and below the nominal
    (bar,) = [c for c in ax.containers if c.get_label().startswith("torque flip, range")]
    segment = bar.lines[2][0].get_segments()[0]
    lo, hi = sorted(segment[:, 0])
    runs = first["first_flip_x_m"].to_numpy()
    plus, minus = runs[1::2] - runs[0], runs[2::2] - runs[0]
    above = np.maximum(0, np.maximum(plus, minus))
    below = np.maximum(0, np.maximum(-plus, -minus))
    assert hi == pytest.approx(runs[0] + np.sqrt(np.sum(above**2)))
    assert lo == pytest.approx(runs[0] - np.sqrt(np.sum(below**2)))
    assert hi - lo > 4.0  # the paper's "huge uncertainties": the COP's 5 % moves the flip by metres
    assert "y stretched" in ax.get_title(loc="right")
    texts = [t.get_text() for t in ax.texts]
    assert "COP ahead of COM" in texts and "COP behind COM" in texts  # launch 1 starts with the COP ahead
    names = figure_legend_texts(fig)
    assert r"k-$\omega$-SST" in names and "one flight" in names and "truth" in names
    assert "torque flip (COP passes COM)" in names and names[-1].startswith("torque flip, range")
    assert ax.get_ylabel() == column_label("y_m") and ax.get_xlabel() == column_label("x_m")
    assert_readable(fig)


# --- fig:results ---------------------------------------------------------------------------


def test_aero_coefficients_beside_the_theories():
    ring = rw.Ring.preset("xzylo-painted")
    tables = [get_model("k-omega-sst"), get_model("transition-sst")]
    theories = [get_model(name, ring) for name in ("ribner-pivko", "weissinger", "tarr")]
    fig = plotting.plot_aero_coefficients(
        tables, theories, com={"COM, painted ring": ring.com_from_leading_edge}
    )
    ax_cl, ax_cd, ax_cop = fig.axes
    for ax in fig.axes:
        assert ax.get_xlabel() == r"angle of attack $\alpha$ [°]" and ax.get_xlim() == (0.0, 45.0)
        assert len(by_gid(ax, "table")) == 2
        assert len([c for c in by_gid(ax, "family-range")]) == 2  # both tables have a family
    assert [len(by_gid(ax, "theory")) for ax in fig.axes] == [3, 3, 0]  # the theories give no COP
    assert [len(by_gid(ax, "hirata")) for ax in fig.axes] == [2, 2, 0]
    # the curves are the models' own numbers
    k = by_gid(ax_cl, "table")[0]
    aoa = np.radians(k.get_xdata())
    np.testing.assert_allclose(k.get_ydata(), tables[0].cl(aoa))
    np.testing.assert_allclose(
        by_gid(ax_cop, "table")[0].get_ydata(), tables[0].cop(aoa) / tables[0].reference_length
    )
    tarr = by_gid(ax_cl, "theory")[2]
    assert tarr.get_xdata().max() <= 15.0 and tarr.get_label() == "Tarr"
    np.testing.assert_allclose(tarr.get_ydata(), 4 * np.pi * np.radians(tarr.get_xdata()))
    hirata = by_gid(ax_cd, "hirata")[0]
    assert hirata.get_xdata()[0] == 2.0
    assert hirata.get_ydata()[0] == pytest.approx((1 - 0.41) * float(tables[0].cd(np.radians(2.0))))
    # the family range holds the nominal table
    band = by_gid(ax_cl, "family-range")[0].get_paths()[0].vertices
    assert band[:, 1].min() <= k.get_ydata().min() + 1e-12 and band[:, 1].max() >= k.get_ydata().max() - 1e-12
    (com,) = by_gid(ax_cop, "com")
    assert com.get_ydata()[0] == pytest.approx(ring.com_from_leading_edge / tables[0].reference_length)
    names = figure_legend_texts(fig)
    assert {r"k-$\omega$-SST", "Ribner/Pivko", "Weissinger", "Tarr", r"k-$\omega$-SST, family range"} <= set(
        names
    )
    assert_readable(fig)
    with pytest.raises(ValueError, match="aoa_max_deg"):
        plotting.plot_aero_coefficients(tables, aoa_max_deg=100)
    fig = plotting.plot_aero_coefficients(get_model("weissinger", ring), band=False, hirata=False)
    assert [len(by_gid(ax, "table")) for ax in fig.axes] == [1, 1, 1]


# --- labels --------------------------------------------------------------------------------


def test_labels_carry_symbols_and_units():
    assert column_label("spin_hz") == r"spin rate $\omega/2\pi$ [Hz]"
    assert column_label("acceleration_m_s2") == r"acceleration $|\vec{a}|$ [m/s$^2$]"
    assert column_label("torque_n_m").endswith(r"[N$\,$m]") and "eq:" not in column_label("torque_n_m")
    assert column_label("axis_x") == "ring axis, x component"
    assert (
        model_name("k-omega-sst@2") == r"k-$\omega$-SST" and model_name("transition-sst") == "Transition SST"
    )
    assert model_name("tables/my_ring.csv") == "my_ring" and model_name("anything") == "anything"
    assert [nice_factor(v) for v in (0.3, 1.0, 2.9, 7.3, 1e9)] == [1, 1, 2, 6, 500]


# --- Observed ------------------------------------------------------------------------------


def test_observed_from_a_camera_track(gopro):
    assert gopro.label == "observed (GoPro8)"
    assert gopro.columns == ("x_m", "z_m", "vx_m_s", "vz_m_s", "speed_m_s", "velocity_angle_deg")
    t = gopro.values("t_s")
    assert t[0] == pytest.approx(0.0, abs=1e-12)  # the launch at 0.5 s on the camera's clock
    truth = pd.read_csv(DATA / "launch1_synthetic_gopro8_truth.csv")
    # uncorrected: the ring flies off the camera's plane of measurement (2 m of swerve at 22 m)
    assert np.max(np.abs(gopro.values("z_m") - truth["z_m"])) < 0.25
    # without the camera's position only its tracking (1 cm) and scale terms remain
    sigma = gopro.sigma("x_m")
    assert sigma.min() >= 0.01 and "scale" in gopro.uncertainty
    assert gopro.sigma("vx_m_s").max() < 1.0  # the camera's terms are correlated from frame to frame
    assert np.median(gopro.values("speed_m_s")[:20]) == pytest.approx(15.94 * np.cos(0.0), rel=0.05)


def test_observed_refuses_bad_tables_and_merges(tmp_path):
    with pytest.raises(ValueError, match="needs a 't_s' column"):
        Observed.from_table({"x_m": [1.0]})
    with pytest.raises(ValueError, match="none of x_m"):
        Observed.from_table({"t_s": [0.0], "q": [1.0]})
    with pytest.raises(ValueError, match="'t_s' must increase"):
        Observed.from_table({"t_s": [0.0, 0.0], "x_m": [1.0, 2.0]})
    with pytest.raises(ValueError, match="negative uncertainty"):
        Observed.from_table({"t_s": [0.0], "x_m": [1.0], "sigma_x_m": [-1.0]})
    with pytest.raises(ValueError, match="not numeric"):
        Observed.from_table({"t_s": [0.0], "x_m": ["far"]})
    bad = tmp_path / "bad.csv"
    bad.write_text("t_s,z_m\n0,1\n0,2\n")
    with pytest.raises(ValueError, match=r"bad\.csv: line 3, column 't_s': 0.0 s does not increase"):
        Observed.read_csv(bad)
    side = Observed.from_table({"t_s": [0.0, 1.0, 2.0], "x_m": [0.0, 10.0, 20.0], "other": [1, 2, 3]})
    assert list(side.data.columns) == ["t_s", "x_m"]  # columns the figures do not draw are dropped
    back = Observed.from_table({"t_s": [0.5, 1.5, 3.0], "y_m": [1.0, 2.0, 3.0], "sigma_y_m": [0.1, 0.1, 0.1]})
    both = side.merge(back, label="both")
    assert both.label == "both" and both.has("x_m", "y_m")
    np.testing.assert_allclose(both.values("y_m"), [np.nan, 1.5, 2.0 + 0.5 / 1.5])
    np.testing.assert_allclose(both.sigma("y_m")[1:], 0.1)


# --- only drawing --------------------------------------------------------------------------


def test_the_figures_never_fly(monkeypatch, corridors, flight, truth):
    def refuse(*args, **kwargs):
        raise AssertionError("a plotting function tried to fly")

    import ringwing.analysis.batch as batch
    import ringwing.flight as flight_module

    monkeypatch.setattr(flight_module, "simulate", refuse)
    monkeypatch.setattr(rw, "simulate", refuse)
    monkeypatch.setattr(batch, "simulate_many", refuse)
    plotting.plot_all_results(corridors, parabola=flight.parabola(), observed=truth)
    plotting.plot_trajectory_3d(corridors, observed=truth)
    plotting.plot_drift(corridors, observed=truth)
    plotting.plot_aero_coefficients(get_model("k-omega-sst"))


def test_importing_plotting_loads_no_matplotlib():
    code = "import sys, ringwing, ringwing.plotting; print('matplotlib' in sys.modules)"
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert result.stdout.strip() == "False"
