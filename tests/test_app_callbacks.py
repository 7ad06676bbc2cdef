"""The explorer's callbacks as plain functions (issue 9, 'The explorer'): no browser, no server.

Each callback takes the page's values (texts as typed, choices, the stores' JSON) and returns
figures, texts and store values; here they are called directly.  Bad input must come back as a
message on its field with the stored spec kept (``KEEP``), never as an exception.
"""

import base64
import io
import math
from pathlib import Path

import numpy as np
import pytest

import ringwing as rw
from ringwing.app import callbacks as cb
from ringwing.app import compute, models, views
from ringwing.app.inputs import UPLOADED_TABLE, default_form, read_form
from ringwing.results import COLUMNS

DATA = Path(rw.__file__).with_name("data")
TRK = DATA / "launch1_synthetic_gopro8.trk"
TABLE = Path(rw.__file__).parent / "aero" / "data" / "xzylo_k_omega_sst_v2.csv"


def upload(path_or_bytes, mime="text/plain") -> str:
    """A file as dcc.Upload sends it."""
    data = path_or_bytes if isinstance(path_or_bytes, bytes) else Path(path_or_bytes).read_bytes()
    return f"data:{mime};base64," + base64.b64encode(data).decode()


def applied(**changes):
    form = {**default_form(), **changes}
    return cb.apply_inputs(form)


@pytest.fixture(scope="module")
def spec():
    stored, messages = applied()
    assert messages == {}
    return stored


def nominal(figure):
    (trace,) = [t for t in figure["data"] if t["name"].endswith("(nominal)")]
    return trace


def test_default_form_flies_launch_1_with_its_corridor(spec):
    shown = {**cb.draw(spec, "x_m", "z_m"), **cb.draw_flight(spec)}
    layout = shown["figure"]["layout"]
    assert layout["xaxis"]["title"]["text"] == "COM position downrange [m]"
    assert layout["yaxis"]["title"]["text"] == "COM height [m]"
    names = [t["name"] for t in shown["figure"]["data"]]
    assert names == ["upper bound", "lower bound", "k-omega-sst@2 (nominal)", "parabola (no aerodynamics)"]
    header, rows = shown["summary"]
    assert header == ["quantity", "k-omega-sst@2", "corridor"]
    distance = dict((r[0], r) for r in rows)["distance [m]"]
    flight = rw.simulate("xzylo-painted", rw.Launch(speed=15.94, angle_deg=11.77, spin_hz=18.5, height=1.4))
    assert float(distance[1]) == pytest.approx(flight.summary()["distance_m"], abs=0.005)
    low, high = (float(v) for v in distance[2].split(" to "))
    assert low < float(distance[1]) < high
    assert any(r[0] == "torque flips" and r[1] == "1" for r in rows)
    assert {"first phase", "equilibrium AoA", "second drop from"} <= {r[0] for r in rows}
    lines = shown["figure_3d"]["data"]
    assert lines[0]["type"] == "scatter3d" and shown["figure_3d"]["layout"]["scene"]["aspectmode"] == "data"


def test_any_pair_of_variables_time_included(spec):
    """Both drop-downs offer every computed variable; over time the corridor is a filled band."""
    assert [o["value"] for o in views.axis_options()] == list(COLUMNS)
    over_time = cb.draw(spec, "t_s", "spin_hz")["figure"]
    assert over_time["data"][0]["fill"] == "toself"
    assert over_time["layout"]["yaxis"]["title"]["text"] == "spin rate omega/2pi [Hz]"
    assert "parabola (no aerodynamics)" not in [t["name"] for t in over_time["data"]]  # no spin in it
    spins = nominal(over_time)["y"]
    assert spins[0] == pytest.approx(18.5) and spins[-1] < 18.5  # the wall shear slows the spin
    for column in COLUMNS:
        figure = cb.draw(spec, "aoa_deg", column)["figure"]
        assert "fig:" not in figure["layout"]["yaxis"]["title"]["text"]
        assert len(nominal(figure)["y"]) == len(nominal(figure)["x"]) > 100


@pytest.mark.parametrize(
    ("changes", "field", "words"),
    [
        ({"speed": ""}, "speed", "enter a number"),
        ({"angle": "twelve"}, "angle", "'twelve' is not a number"),
        ({"mass": "-24"}, "mass", "-24 g is not allowed"),
        ({"spin_pm": "-1"}, "spin_pm", "must be >= 0"),
        ({"waves": "2.5"}, "waves", "whole number"),
        ({"speed": "nan"}, "speed", "finite"),
        ({"angle": "90"}, "angle", "< 90 deg"),
        ({"thickness": "60"}, "thickness", "below the outer radius"),  # the library's own check
        ({"com": "70"}, "com", "outside the chord"),
        ({"speed": "400"}, "speed", "Mach"),  # refused by the flight's validity check
        ({"method": "rk4", "dt": "10"}, "dt", "stab"),
        ({"method": "euler", "dt": "x"}, "dt", "not a number"),
        ({"rtol": "2"}, "rtol", "< 1"),
        ({"height": "0.005"}, "height_pm", "leaves the allowed range"),  # 0.005 - 0.01 m is underground
        ({"aero": UPLOADED_TABLE}, "aero", "upload a table first"),
    ],
)
def test_bad_input_is_a_message_next_to_its_field_and_keeps_the_spec(changes, field, words):
    stored, messages = applied(**changes)
    assert stored is cb.KEEP
    assert field in messages, messages
    assert words in messages[field]


def test_the_step_field_that_does_not_apply_is_ignored_and_disabled():
    assert cb.step_fields("rk45") == (True, False)
    assert cb.step_fields("euler") == (False, True)
    stored, messages = applied(dt="garbage")  # rk45 takes rtol: the dt field is not read
    assert messages == {} and "dt" not in stored
    stored, messages = applied(method="rk4", dt="0.002", rtol="garbage", paper_terms=False, speed_pm="0.2")
    assert (
        messages == {}
        and stored["dt"] == 0.002
        and stored["uncertainties"] == {"speed": 0.2, "angle": 0.34, "spin": 0.4, "height": 0.01}
    )


def test_presets_fill_the_ring_fields_and_custom_rings_fly():
    texts = cb.preset_fields("xzylo")
    assert texts["mass"] == "22.73" and texts["com"] == "12.2" and texts["diameter"] == "97"
    assert cb.preset_fields("custom") is cb.KEEP
    stored, _ = applied(preset="xzylo", **texts)
    assert stored["ring"] == {"name": "xzylo"}
    stored, messages = applied(diameter="110", mass="30")
    assert messages == {} and stored["ring"]["name"] == "custom"
    assert stored["ring"]["outer_diameter"] == pytest.approx(0.110)
    assert any("aspect ratio" in n for n in compute.explore(stored).notices)  # the table's fit warns


def test_models_are_resolved_once_per_geometry():
    """The memo of the geometry fit: the same model object (and so its kernel) for every ring of the
    same diameter and chord, whatever the mass; another for another diameter."""
    ring = rw.Ring.preset("xzylo-painted").with_changes(outer_diameter=0.105)
    heavier = ring.with_changes(mass=0.03)
    first, _ = models.model_for({"name": "k-omega-sst"}, ring)
    assert models.model_for({"name": "k-omega-sst"}, heavier)[0] is first
    assert first.kernel() is first.kernel()
    other, _ = models.model_for({"name": "k-omega-sst"}, ring.with_changes(outer_diameter=0.106))
    assert other is not first and other.reference_area == pytest.approx(0.106 * ring.chord_mean)


def test_second_model_and_parabola(spec):
    shown = cb.draw(spec, "x_m", "z_m", compare_name="transition-sst", parabola=False)
    names = [t["name"] for t in shown["figure"]["data"]]
    assert "transition-sst@2" in names and "parabola (no aerodynamics)" not in names
    header, rows = cb.draw_flight(spec, "transition-sst")["summary"]
    assert header[-1] == "transition-sst@2" and all(len(r) == 4 for r in rows)
    analytic = cb.draw(spec, "x_m", "z_m", compare_name="weissinger")
    assert "weissinger" in [t["name"] for t in analytic["figure"]["data"]]


def test_uploaded_table_flies_and_bad_tables_are_refused_with_their_reason(tmp_path):
    table, message = cb.upload_table("mine.csv", upload(TABLE))
    assert table is not cb.KEEP and "0 to 90 deg" in message
    stored, messages = cb.apply_inputs({**default_form(), "aero": UPLOADED_TABLE}, table)
    assert messages == {} and compute.explore(stored).summary["aero"] == "mine.csv (k-omega-sst@2)"

    kept, message = cb.upload_table("broken.csv", upload(b"a,b\n1,2\n"))
    assert kept is cb.KEEP and message.startswith("broken.csv") and "ringwing-upload" not in message
    lines = TABLE.read_text().splitlines()
    header = [line for line in lines if line.startswith("#")]
    rows = [line for line in lines if not line.startswith("#")]
    head, data = rows[0], [r for r in rows[1:] if float(r.split(",")[0]) <= 30.0]
    partial = "\n".join([*header, head, *data]).encode()
    kept, message = cb.upload_table("partial.csv", upload(partial))
    assert kept is cb.KEEP and message.startswith("partial.csv: ") and "covers 0 to 30 deg" in message
    assert "tick 'extend a table that does not cover 0-90 deg (clamp)'" in message
    clamped, message = cb.upload_table("partial.csv", upload(partial), clamp=True)
    assert clamped is not cb.KEEP and clamped["clamp"] is True
    assert cb.upload_table("x.txt", upload(b"1"))[1].startswith("x.txt: not a file this field reads")
    assert "not valid base64" in cb.upload_table("x.csv", "data:text/csv;base64,%%%")[1]


def test_uploaded_observations_with_error_bars(spec):
    observed, messages = cb.upload_observations(TRK.name, upload(TRK), "GoPro8", "0.5", "from the file")
    assert "261 points" in messages["observations"] and observed["plane"] == "xz"
    (track,) = observed["tracks"]
    assert track["t_s"][0] == pytest.approx(0.0, abs=1e-9)  # the launch at 0.5 s on the track's clock
    assert min(track["sigma_x_m"]) >= 0.01 and max(track["sigma_x_m"]) > 0.01  # 1 cm plus the scale term
    figure = cb.draw(spec, "x_m", "z_m", observations=observed)["figure"]
    points = next(t for t in figure["data"] if t["name"] == "observed: GoPro8 ring")
    assert points["mode"] == "markers" and len(points["error_x"]["array"]) == 261
    # the synthetic track was filmed from the same flight: it lies on the nominal curve
    curve = nominal(figure)
    assert np.interp(points["x"][100], curve["x"], curve["y"]) == pytest.approx(points["y"][100], abs=0.1)
    over_time = cb.draw(spec, "t_s", "z_m", observations=observed)["figure"]
    assert "error_x" not in next(t for t in over_time["data"] if t["name"].startswith("observed"))
    for filename, data, words in [
        ("bad.trk", b"garbage<xml", "malformed XML"),
        ("bad.trz", b"PK\x03\x04junk", "not a zip file"),
        ("bin.csv", b"\xff\xfe\x00bin", "not a UTF-8 text file"),  # the reader's words since issue 17
        ("table.csv", b"a,b\n1,2\n", "length unit"),
        ("movie.mp4", b"x", "not a file this field reads"),
    ]:
        kept, messages = cb.upload_observations(filename, upload(data), "GoPro8", "0", "from the file")
        assert kept is cb.KEEP and words in messages["observations"], messages
        assert "ringwing-upload" not in messages["observations"]  # the upload's name, not the temporary file
    assert cb.upload_observations(TRK.name, upload(TRK), "GoPro8", "soon", "m")[1] == {
        "obs_offset": "'soon' is not a number"
    }


def test_downloads_csv_and_png(spec):
    import pandas as pd

    csv = cb.download_csv(spec)
    assert csv["filename"].endswith(".csv") and csv["base64"] is False
    table = pd.read_csv(io.StringIO(csv["content"]))
    assert list(table.columns[:4]) == ["t_s", "x_m", "x_m_lo", "x_m_hi"]
    assert set(COLUMNS) <= set(table.columns)
    assert table["t_s"].iloc[0] == 0.0 and table["t_s"].diff().iloc[1] == pytest.approx(0.01)
    assert (table["x_m_lo"] <= table["x_m"] + 1e-12).all() and (table["x_m"] <= table["x_m_hi"] + 1e-12).all()
    png = cb.download_png(spec, "t_s", "aoa_deg", compare_name="transition-sst")
    data = base64.b64decode(png["content"])
    assert (
        png["base64"] is True
        and data[:8] == b"\x89PNG\r\n\x1a\n"
        and png["filename"] == "ringwing-aoa_deg-t_s.png"
    )
    assert cb.download_csv(None) is cb.KEEP and cb.download_png(None, "t_s", "x_m") is cb.KEEP


def test_study_tab_sweeps_the_launch_angle_and_finds_the_optimum(spec):
    figure, text = cb.run_study(spec)
    names = [t["name"] for t in figure["data"]]
    assert names[:3] == ["corridor", "distance (nominal)", "parabola (no aerodynamics)"]
    assert names[3].startswith("optimum")
    best = float(text.split("best launch angle ")[1].split(" deg")[0])
    assert 4.0 < best < 9.0  # docs/studies.md: about 6 deg for these launches, the paper 6.5 +- 0.2
    distance = nominal({"data": [dict(t, name=t["name"] + " (nominal)") for t in figure["data"][1:2]]})
    assert max(distance["y"]) == pytest.approx(float(text.split(" for ")[1].split(" m")[0]), rel=0.02)
    assert cb.run_study(None)[0] is cb.KEEP


def test_a_corridor_whose_flights_do_not_land_leaves_the_nominal_flight(monkeypatch):
    import ringwing.analysis
    from ringwing.analysis.outcome import FlightsDidNotLand

    def refused(*args, **kwargs):
        batch = ringwing.analysis.simulate_many(
            "xzylo-painted", rw.Launch(speed=16, angle_deg=10, spin_hz=20)
        )
        raise FlightsDidNotLand("uncertainties: the flight with speed +delta did not land", batch)

    monkeypatch.setattr(ringwing.analysis, "corridor", refused)
    stored, messages = applied(speed="15.123")  # a spec of its own: nothing from the memo
    assert messages == {}
    exploration = compute.explore(stored)
    assert exploration.corridor is None and any(n.startswith("no corridor: ") for n in exploration.notices)
    shown = cb.draw(stored, "x_m", "z_m")
    assert shown["figure"]["data"][0]["name"] == "k-omega-sst@2 (nominal)"
    assert any("speed +delta did not land" in n for n in shown["notices"])
    _, rows = cb.draw_flight(stored)["summary"]
    assert rows[0][2] == ""  # no corridor column values
    assert "x_m_lo" not in cb.download_csv(stored)["content"].splitlines()[0]


def test_nothing_stored_yet_keeps_every_output():
    shown = {**cb.draw(None, "x_m", "z_m"), **cb.draw_flight(None)}
    assert len(shown) == 4 and all(value is cb.KEEP for value in shown.values())


def test_specs_are_plain_json_and_memoized(spec):
    import json

    assert json.loads(json.dumps(spec)) == spec
    assert compute.explore(spec) is compute.explore(json.loads(json.dumps(spec)))
    again, _ = read_form(default_form())
    assert compute.canonical(again) == compute.canonical(spec)
    assert math.isclose(spec["launch"]["speed"], 15.94)


def test_the_solver_flies_the_ring_on_the_page():
    """The model 'solver' (docs/solver.md) is the vortex-lattice table of the ring in the form: launch 1
    with the painted X-Zylo flies as `ringwing simulate --aero solver` does (to 1 micrometre), a ring
    with other trailing-edge waves gets its own table, and a second model can be the solver."""
    from ringwing.app.inputs import model_names, model_options

    assert "solver" in model_names() and any(o["value"] == "solver" for o in model_options())
    stored, messages = applied(aero="solver")
    assert messages == {}
    launch = rw.Launch(speed=15.94, angle_deg=11.77, spin_hz=18.5, height=1.4)
    alone = rw.simulate("xzylo-painted", launch, aero="solver").summary()
    shown = compute.explore(stored)
    assert shown.summary["distance_m"] == pytest.approx(alone["distance_m"], abs=1e-6)
    painted = rw.Ring.preset("xzylo-painted")
    wavy, _ = models.model_for({"name": "solver"}, painted)
    straight, _ = models.model_for({"name": "solver"}, painted.with_changes(trailing_edge_waves=0))
    assert straight is not wavy and straight.data_digest() != wavy.data_digest()
    header, _ = cb.draw_flight(stored, "k-omega-sst")["summary"]
    assert header[-1] == "k-omega-sst@2"
    stored, messages = applied(aero="solverx")
    assert "is not a model" in messages["aero"] and "solver" in messages["aero"]


def test_a_bad_value_blocks_only_its_own_field(spec):
    """Issue 17, 'The explorer': a bad angle flies with its last good value, the new speed is flown."""
    faster, messages = cb.apply_inputs({**default_form(), "angle": "steep", "speed": "17"}, last=spec)
    assert messages == {"angle": "'steep' is not a number"}
    assert faster["launch"]["speed"] == 17.0 and faster["launch"]["angle_deg"] == spec["launch"]["angle_deg"]
    assert faster[cb.FLOWN_FORM]["angle"] == spec[cb.FLOWN_FORM]["angle"]
    # without a last good value for it, the field still blocks the form
    assert cb.apply_inputs({**default_form(), "angle": "steep"})[0] is cb.KEEP
    # a value the library refuses (a wall thicker than the radius) falls back the same way
    thick, messages = cb.apply_inputs({**default_form(), "thickness": "60", "speed": "17"}, last=spec)
    assert "thickness" in messages and thick["launch"]["speed"] == 17.0
