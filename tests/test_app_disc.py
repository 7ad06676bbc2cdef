"""The explorer flies a disc (issue 18, item 2: "Discs run through the same ... explorer").

The body choice offers FrisPy's Ultrastar (``ringwing simulate --disc ultrastar``) beside the
ring's presets.  With it, every flight the explorer computes (the nominal flight, its corridor,
the launch-angle study with its parabolas) is the library's flight of :meth:`ringwing.Disc.ultrastar`
with its own model: compared here with the library called directly, with the same inputs, to
the last bit where the explorer makes the same call.  The ring's controls (its fields, the aero
model and table, the paper's ring and CFD uncertainties) change nothing for a disc: they are
greyed out and not read, so a wrong ring field blocks no disc flight.
"""

import base64
import json
from pathlib import Path

import numpy as np
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import ringwing as rw
from ringwing.analysis import corridor
from ringwing.app import callbacks as cb
from ringwing.app import compute
from ringwing.app.fields import RING_FIELDS
from ringwing.app.inputs import (
    DISC_FILE,
    DISC_FILE_ONLY,
    RING_ONLY,
    UPLOADED_TABLE,
    default_form,
    read_form,
)

#: A disc file in shotshaper's format, written for the reader's tests (its header says how).
PLATE = Path(__file__).parent / "data" / "discs" / "shotshaper_format.yaml"
LAUNCH1 = rw.Launch(speed=15.94, angle_deg=11.77, spin_hz=18.5, height=1.4)
#: The launch uncertainties of the form's defaults (the paper's for launch 1), m/s, deg, Hz, m.
LAUNCH_SIGMAS = {"speed": 0.21, "angle": 0.34, "spin": 0.4, "height": 0.01}
#: The launch-angle study's angles compared with single flights, deg.
STUDY_CHECKS = (0.0, 10.0, 30.0)


def disc_form(**changes) -> dict:
    return {**default_form(), "preset": "ultrastar", **changes}


def explored(**changes):
    stored, messages = cb.apply_inputs(disc_form(**changes))
    assert messages == {}, messages
    return stored, compute.explore(stored)


def test_the_ultrastar_flies_as_simulate_flies_it():
    spec, exploration = explored()
    assert spec["disc"] == {"name": "ultrastar"} and spec["ring"] is None and spec["aero"] is None
    alone = rw.simulate(rw.Disc.ultrastar(), LAUNCH1)
    flight = exploration.flight
    assert flight.summary()["distance_m"] == alone.summary()["distance_m"]  # the same bits
    assert (flight.data["x_m"].to_numpy() == alone.data["x_m"].to_numpy()).all()
    assert exploration.summary["aero"] == rw.Disc.ultrastar().aero.name  # its own model: Hummel's
    # not a ring's flight: launch 1 of the X-Zylo lands at 41.0 m, the frisbee at 23.4 m
    ring = compute.explore(cb.apply_inputs(default_form())[0]).flight
    assert abs(flight.summary()["distance_m"] - ring.summary()["distance_m"]) > 10.0


def test_the_corridor_is_the_disc_s_with_the_launch_uncertainties_only():
    """The paper's terms (ticked by default) are the X-Zylo's ring and CFD's: a disc leaves them out."""
    spec, exploration = explored(paper_terms=True)
    assert spec["uncertainties"] == LAUNCH_SIGMAS
    disc = rw.Disc.ultrastar()
    alone = corridor(
        disc, LAUNCH1, disc.aero, rw.Environment(), uncertainties=LAUNCH_SIGMAS, output_dt=compute.OUTPUT_DT,
        progress=False,
    )  # fmt: skip
    assert exploration.corridor.summary["distance_m"] == alone.summary["distance_m"]
    low, high = exploration.corridor.summary["distance_m"][1:]
    assert low < exploration.summary["distance_m"] < high


def test_a_disc_in_a_crosswind_flies_in_that_environment():
    spec, exploration = explored(wind_speed="3", wind_direction="-90", paper_terms=False)
    env = rw.Environment(wind=rw.Wind.uniform(3.0, direction_deg=-90.0))
    assert compute.environment(spec) == env
    alone = rw.simulate(rw.Disc.ultrastar(), LAUNCH1, env=env)
    assert exploration.summary["distance_m"] == alone.summary()["distance_m"]
    assert exploration.summary["drift_m"] != explored()[1].summary["drift_m"]


def test_a_fixed_step_method_flies_the_disc_as_simulate():
    _, exploration = explored(method="rk4", dt="0.002", paper_terms=False)
    alone = rw.simulate(rw.Disc.ultrastar(), LAUNCH1, method="rk4", dt=0.002)
    assert exploration.summary["distance_m"] == alone.summary()["distance_m"]


def test_the_launch_angle_study_flies_the_disc_and_its_parabolas():
    spec, _ = explored(paper_terms=False, speed_pm="0", angle_pm="0", spin_pm="0", height_pm="0")
    study = compute.study(spec)
    disc = rw.Disc.ultrastar()
    for angle in STUDY_CHECKS:
        row = study.table[study.table["angle_deg"] == angle]
        launch = rw.Launch(speed=15.94, angle_deg=angle, spin_hz=18.5, height=1.4)
        assert row["distance_m"].item() == rw.simulate(disc, launch).summary()["distance_m"]
        parabola = rw.simulate(disc, launch, aero="none").summary()["distance_m"]
        assert row["parabola_distance_m"].item() == parabola
    figure, text = cb.run_study(spec)
    assert text.startswith("best launch angle") and figure["data"]
    assert 0.0 < study.optimum.best < 45.0


def test_the_ring_s_controls_are_not_read_for_a_disc():
    """A wrong ring field, or the uploaded-table choice with no table, blocks a ring, not a disc."""
    wrong = {"thickness": "abc", "mass": "-5", "aero": UPLOADED_TABLE}
    _, ring_messages = read_form({**default_form(), **wrong})
    assert {"thickness", "mass", "aero"} <= set(ring_messages)
    spec, messages = read_form(disc_form(**wrong))
    assert messages == {} and spec == read_form(disc_form())[0]


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(texts=st.lists(st.text(max_size=8), min_size=len(RING_FIELDS), max_size=len(RING_FIELDS)))
def test_any_ring_text_leaves_the_disc_s_spec_alone(texts):
    changes = {f.name: text for f, text in zip(RING_FIELDS, texts, strict=True)}
    assert read_form(disc_form(**changes)) == read_form(disc_form())


def test_the_page_greys_out_what_the_body_does_not_have():
    """A disc greys the ring's controls out; the file's upload and mass apply to a disc file only."""
    ring, file = len(RING_ONLY), len(DISC_FILE_ONLY)
    assert (*RING_ONLY, *DISC_FILE_ONLY) == cb.BODY_DEPENDENT
    assert cb.body_controls("ultrastar") == (True,) * ring + (True,) * file
    assert cb.body_controls(DISC_FILE) == (True,) * ring + (False,) * file
    for preset in ("xzylo", "xzylo-painted", "custom", None):
        assert cb.body_controls(preset) == (False,) * ring + (True,) * file
    for preset in ("ultrastar", DISC_FILE):
        assert cb.preset_fields(preset) is cb.KEEP  # the ring's texts stay for the way back


def test_a_second_model_is_a_notice_for_a_disc_not_a_crash():
    spec, exploration = explored()
    shown = cb.draw(spec, "x_m", "z_m", compare_name="weissinger")
    assert shown["figure"] is not cb.KEEP
    assert any("weissinger is a ring's model" in n and "no second model" in n for n in shown["notices"])
    header, _ = cb.draw_flight(spec, "weissinger")["summary"]
    assert header[1] == exploration.summary["aero"] and "weissinger" not in header


def test_bad_launch_values_of_a_disc_get_their_messages():
    for changes, field, words in [
        ({"speed": "-1"}, "speed", "-1 m/s is not allowed"),
        ({"angle": "steep"}, "angle", "'steep' is not a number"),
        ({"spin": ""}, "spin", "enter a number"),
        ({"roll": "100"}, "roll", "100 deg is not allowed"),
    ]:
        stored, messages = cb.apply_inputs(disc_form(**changes))
        assert stored is cb.KEEP and words in messages[field], (changes, messages)


def test_a_disc_spun_too_slowly_ends_with_its_reason_as_a_notice():
    """0.5 Hz: the axis would turn faster than a tenth of the spin (docs/discs.md), no crash."""
    _, exploration = explored(spin="0.5")
    assert exploration.summary["termination"] == "not_gyroscopic"
    assert exploration.corridor is None
    assert any("not_gyroscopic" in n for n in exploration.notices)
    assert np.isfinite(exploration.flight.data["x_m"].to_numpy()).all()


def test_a_disc_after_a_ring_and_back():
    ring, _ = cb.apply_inputs(default_form())
    disc, messages = cb.apply_inputs(disc_form(), last=ring)
    assert messages == {} and disc["disc"] == {"name": "ultrastar"}
    again, messages = cb.apply_inputs(default_form(), last=disc)
    assert messages == {} and compute.canonical(again) == compute.canonical(ring)


def test_disc_specs_are_plain_json_and_memoized():
    spec, _ = explored()
    assert json.loads(json.dumps(spec)) == spec
    assert compute.explore(spec) is compute.explore(json.loads(json.dumps(spec)))


def _upload(name: str, text: str) -> tuple[str, str]:
    return name, "data:application/x-yaml;base64," + base64.b64encode(text.encode()).decode()


def test_an_uploaded_disc_file_flies_as_from_shotshaper_with_the_mass_field():
    stored, message = cb.upload_disc(*_upload("plate.yaml", PLATE.read_text()))
    assert message == "shotshaper:plate: diameter 211 mm"
    spec, messages = cb.apply_inputs(disc_form(preset=DISC_FILE, disc_mass="0.2"), disc_file=stored)
    assert messages == {}, messages
    assert spec["disc"]["mass"] == 0.2 and spec["disc"]["filename"] == "plate.yaml"
    exploration = compute.explore(spec)
    alone = rw.simulate(rw.Disc.from_shotshaper(PLATE, mass=0.2), LAUNCH1)
    assert exploration.summary["distance_m"] == alone.summary()["distance_m"]
    assert exploration.summary["aero"] == "shotshaper:plate"
    heavier = compute.explore(cb.apply_inputs(disc_form(preset=DISC_FILE), disc_file=stored)[0])
    assert heavier.summary["distance_m"] != exploration.summary["distance_m"]  # 0.175 kg, not 0.2


def test_a_disc_file_s_bad_input_is_a_message_on_its_field():
    stored, _ = cb.upload_disc(*_upload("plate.yaml", PLATE.read_text()))
    _, messages = cb.apply_inputs(disc_form(preset=DISC_FILE))
    assert messages == {"preset": "upload a shotshaper disc file first (.yaml, as shotshaper writes it)"}
    for mass, words in [("0", "0 kg is not allowed"), ("heavy", "'heavy' is not a number")]:
        kept, messages = cb.apply_inputs(disc_form(preset=DISC_FILE, disc_mass=mass), disc_file=stored)
        assert kept is cb.KEEP and words in messages["disc_mass"], messages
    # the ultrastar is 175 g: the mass field is not read for it
    assert cb.apply_inputs(disc_form(disc_mass="heavy"))[1] == {}
    short = PLATE.read_text().replace("alpha: [-90", "alpha: [-80", 1)
    for name, text, words in [
        ("short.yaml", short, "short.yaml: the table covers -80 to 90 deg"),
        ("keys.yaml", "diameter: 0.2\n", "keys.yaml: the key(s) J_xy"),
        ("broken.yaml", "[: x", "broken.yaml: not a YAML disc file"),
        ("plate.csv", PLATE.read_text(), "plate.csv: not a file this field reads; give one of .yaml, .yml"),
    ]:
        kept, message = cb.upload_disc(*_upload(name, text))
        assert kept is cb.KEEP and message.startswith(words), message
        assert "ringwing-upload" not in message  # the upload's name, not the temporary file's
