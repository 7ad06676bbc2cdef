"""A disc's second model in the explorer (issue 18, item 2: discs run through the same explorer).

For a disc the second-model choice offers the disc models there are: Hummel's linear model for
the disc's diameter (``DiscAero.hummel(diameter)``), the same with its rate terms
(``rate_terms=True``) and the model of the uploaded shotshaper disc file
(``DiscAero.from_shotshaper``).  The second flight is the disc with that model,
``rw.simulate(disc.with_changes(aero=model), launch)``, compared here to the last bit, in the
spec's air and with its integrator and flight model too.
"""

import base64
from pathlib import Path

import pytest

import ringwing as rw
from ringwing.aero.disc import DiscAero
from ringwing.app import callbacks as cb
from ringwing.app import compute
from ringwing.app.inputs import DISC_FILE, NO_COMPARISON, default_form, model_options
from ringwing.app.models import DISC_COMPARISONS, DISC_FILE_MODEL, RATE_TERMS_NAME

#: A disc file in shotshaper's format, written for the reader's tests (its header says how).
PLATE = Path(__file__).parent / "data" / "discs" / "shotshaper_format.yaml"
LAUNCH1 = rw.Launch(speed=15.94, angle_deg=11.77, spin_hz=18.5, height=1.4)
ULTRASTAR = rw.Disc.ultrastar()


def disc_form(**changes) -> dict:
    return {**default_form(), "preset": "ultrastar", **changes}


def _uploaded(path: Path = PLATE, name: str = "plate.yaml") -> dict:
    contents = "data:application/x-yaml;base64," + base64.b64encode(path.read_bytes()).decode()
    stored, message = cb.upload_disc(name, contents)
    assert stored is not cb.KEEP, message
    return stored


def _same_flight(flight, alone) -> None:
    assert flight.summary()["distance_m"] == alone.summary()["distance_m"]  # the same bits
    for column in ("x_m", "y_m", "z_m", "aoa_deg", "spin_hz"):
        assert (flight.data[column].to_numpy() == alone.data[column].to_numpy()).all(), column


@pytest.mark.parametrize(
    ("name", "model"),
    [
        ("disc:hummel", DiscAero.hummel(ULTRASTAR.diameter)),
        ("disc:hummel-rate-terms", DiscAero.hummel(ULTRASTAR.diameter, rate_terms=True)),
        (DISC_FILE_MODEL, DiscAero.from_shotshaper(PLATE)),
    ],
)
def test_each_second_model_flies_as_the_disc_with_that_model(name, model):
    spec, messages = cb.apply_inputs(disc_form())
    assert messages == {}
    flight, _, notices = compute.compare(spec, name, _uploaded())
    _same_flight(flight, rw.simulate(ULTRASTAR.with_changes(aero=model), LAUNCH1))
    assert notices == ()


def test_the_rate_terms_are_a_model_of_their_own_in_the_summary():
    """With its rate terms Hummel's model damps the axis' rates: launch 1 stalls, 9.8 m against 23.4 m."""
    spec, _ = cb.apply_inputs(disc_form())
    header, rows = cb.draw_flight(spec, "disc:hummel-rate-terms")["summary"]
    assert header == ["quantity", "hummel-2003", "corridor", RATE_TERMS_NAME]
    distance = rows[0]
    assert distance[0].startswith("distance") and float(distance[3]) < float(distance[1]) - 5.0
    names = [s["name"] for s in cb.draw(spec, "x_m", "z_m", "disc:hummel-rate-terms")["figure"]["data"]]
    assert RATE_TERMS_NAME in names


def test_hummel_s_model_for_an_uploaded_disc_takes_that_disc_s_diameter():
    stored = _uploaded()
    spec, messages = cb.apply_inputs(disc_form(preset=DISC_FILE, disc_mass="0.2"), disc_file=stored)
    assert messages == {}, messages
    disc = rw.Disc.from_shotshaper(PLATE, mass=0.2)
    assert disc.diameter != ULTRASTAR.diameter  # 211 mm against 274 mm
    flight, summary, _ = compute.compare(spec, "disc:hummel", stored)
    _same_flight(flight, rw.simulate(disc.with_changes(aero=DiscAero.hummel(disc.diameter)), LAUNCH1))
    assert summary["aero"] == "hummel-2003" != compute.explore(spec).summary["aero"]


def test_the_second_model_flies_in_the_spec_s_air_integrator_and_dynamics():
    changes = {
        "wind_speed": "3",
        "wind_direction": "-90",
        "method": "rk4",
        "dt": "0.002",
        "dynamics": "rigid",
    }
    spec, messages = cb.apply_inputs(disc_form(aoa_rate="300", **changes))
    assert messages == {}, messages
    flight, _, _ = compute.compare(spec, "disc:hummel-rate-terms")
    model = DiscAero.hummel(ULTRASTAR.diameter, rate_terms=True)
    alone = rw.simulate(
        ULTRASTAR.with_changes(aero=model), LAUNCH1.with_changes(aoa_rate_deg_s=300.0),
        env=rw.Environment(wind=rw.Wind.uniform(3.0, direction_deg=-90.0)), method="rk4", dt=0.002,
        dynamics="rigid",
    )  # fmt: skip
    _same_flight(flight, alone)


def test_the_file_s_model_without_a_file_is_a_notice():
    spec, _ = cb.apply_inputs(disc_form())
    shown = cb.draw(spec, "x_m", "z_m", DISC_FILE_MODEL)
    assert shown["figure"] is not cb.KEEP
    label = DISC_COMPARISONS[DISC_FILE_MODEL]
    assert f"second model {label}: upload a shotshaper disc file first (under Body)" in shown["notices"]
    header, _ = cb.draw_flight(spec, DISC_FILE_MODEL)["summary"]
    assert len(header) == 3  # no second column


def test_the_drop_down_offers_the_body_s_models():
    for preset in ("ultrastar", DISC_FILE):
        options, value = cb.compare_choices(preset, "weissinger")
        assert [o["value"] for o in options] == [NO_COMPARISON, *DISC_COMPARISONS]
        assert value == NO_COMPARISON  # a ring's model is not offered for a disc
        assert cb.compare_choices(preset, "disc:hummel")[1] == "disc:hummel"
    for preset in ("xzylo", "xzylo-painted", "custom", None):
        options, value = cb.compare_choices(preset, "disc:hummel")
        assert options[1:] == model_options() and value == NO_COMPARISON
        assert cb.compare_choices(preset, "weissinger")[1] == "weissinger"


def test_a_disc_s_model_with_a_ring_is_a_notice():
    spec, _ = cb.apply_inputs(default_form())
    notices = cb.draw(spec, "x_m", "z_m", "disc:hummel")["notices"]
    assert any("is a disc's model; choose no second model or a ring's" in n for n in notices)


def test_the_png_download_draws_the_disc_s_second_model():
    spec, _ = cb.apply_inputs(disc_form())
    png = cb.download_png(spec, "x_m", "z_m", DISC_FILE_MODEL, disc_file=_uploaded())
    assert base64.b64decode(png["content"])[:8] == b"\x89PNG\r\n\x1a\n"


def test_second_models_are_memoized_by_the_file_they_fly():
    spec, _ = cb.apply_inputs(disc_form())
    stored = _uploaded()
    first = compute.compare(spec, DISC_FILE_MODEL, stored)
    assert compute.compare(spec, DISC_FILE_MODEL, dict(stored)) is first
    other = {**stored, "text": stored["text"].replace("diameter: 0.211", "diameter: 0.25")}
    assert "diameter: 0.25" in other["text"]
    assert compute.compare(spec, DISC_FILE_MODEL, other)[1]["distance_m"] != first[1]["distance_m"]
