"""The explorer's wind controls (issue 18, item 1, 'Interfaces ... and explorer controls').

The form's wind becomes the spec's plain ``wind`` entry, and every flight the explorer computes
(the nominal flight, its corridor, the second model, the launch-angle study) flies in its
:class:`ringwing.Environment`: compared here with the library called directly, with the same
inputs, to the last bit where the explorer makes the same call.  Still air flies as before the
wind.  A value the :class:`ringwing.Wind` refuses comes back on the field that holds it; a field
that would change nothing (the roughness of a uniform wind) is greyed out and not read.
"""

import json
import math

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import ringwing as rw
from ringwing.analysis import corridor
from ringwing.app import callbacks as cb
from ringwing.app import compute
from ringwing.app.fields import NUMBER_FIELDS
from ringwing.app.inputs import default_form, read_form, wind_of

LAUNCH1 = rw.Launch(speed=15.94, angle_deg=11.77, spin_hz=18.5, height=1.4)
#: A 3 m/s headwind puts launch 1's airspeed (18.9 m/s) above the tables' Reynolds range: the
#: library warns (docs/validity.md), the explorer shows it as a notice.
pytestmark = pytest.mark.filterwarnings("ignore::ringwing.validity.ValidityWarning")


def form(**changes) -> dict:
    return {**default_form(), **changes}


def read(**changes):
    return read_form(form(**changes))


def explored(**changes):
    stored, messages = cb.apply_inputs(form(**changes))
    assert messages == {}, messages
    return stored, compute.explore(stored)


def test_still_air_is_the_default_and_flies_as_without_a_wind():
    spec, messages = read()
    assert messages == {} and spec["wind"] is None
    assert compute.environment(spec) == rw.Environment()
    flight = compute.explore(spec).flight
    alone = rw.simulate("xzylo-painted", LAUNCH1)
    assert flight.summary()["distance_m"] == alone.summary()["distance_m"]  # the same bits
    assert (flight.data["x_m"].to_numpy() == alone.data["x_m"].to_numpy()).all()
    # a spec stored before the wind (no "wind" entry) flies the same air
    old = {k: v for k, v in spec.items() if k != "wind"}
    assert compute.environment(old) == rw.Environment()


def test_a_3_m_s_headwind_flies_as_simulate_in_that_environment():
    spec, exploration = explored(wind_speed="3", paper_terms=False)
    assert spec["wind"] == {"speed": 3.0, "direction_deg": 180.0, "profile": "uniform", "gusts": None}
    assert json.loads(json.dumps(spec)) == spec  # plain JSON
    env = rw.Environment(wind=rw.Wind.uniform(3, 180))
    alone = rw.simulate("xzylo-painted", LAUNCH1, env=env).summary()
    assert exploration.summary["distance_m"] == alone["distance_m"]
    assert exploration.summary["time_aloft_s"] == alone["time_aloft_s"]
    still = rw.simulate("xzylo-painted", LAUNCH1).summary()["distance_m"]
    assert alone["distance_m"] < still - 1.0  # into the wind: 39.55 m against 41.00 m
    assert any("against the air" in n for n in exploration.notices)  # the library's warning, shown


def test_a_log_profile_with_gusts_flies_as_the_library_builds_it():
    spec, exploration = explored(
        wind_speed="4", wind_direction="90", wind_profile="log", wind_height="8", roughness="0.1",
        gust_intensity="0.6", gust_length="15", gust_seed="7", paper_terms=False,
    )  # fmt: skip
    assert spec["wind"] == {
        "speed": 4.0, "direction_deg": 90.0, "profile": "log", "reference_height": 8.0,
        "roughness_length": 0.1, "gusts": {"intensity": 0.6, "length_scale": 15.0, "seed": 7},
    }  # fmt: skip
    wind = rw.Wind.log_profile(4, 8, 0.1, direction_deg=90).with_gusts(0.6, 15, seed=7)
    assert wind_of(spec["wind"]) == wind
    alone = rw.simulate("xzylo-painted", LAUNCH1, env=rw.Environment(wind=wind)).summary()
    assert exploration.summary["distance_m"] == alone["distance_m"]
    assert exploration.summary["drift_m"] == alone["drift_m"]
    calm = rw.simulate("xzylo-painted", LAUNCH1).summary()["drift_m"]
    assert alone["drift_m"] > calm + 0.5  # a wind towards +y (the left) carries the ring left


def test_the_power_law_takes_its_exponent_of_one_seventh_exactly():
    spec, messages = read(wind_speed="3", wind_profile="power")
    assert messages == {} and NUMBER_FIELDS["wind_exponent"].default_text == "1/7"
    assert wind_of(spec["wind"]) == rw.Wind.power_law(3, direction_deg=180)  # exponent 1/7, not 0.142857
    assert read(wind_speed="3", wind_profile="power", wind_exponent="0.2")[0]["wind"]["exponent"] == 0.2


@pytest.mark.parametrize(
    ("changes", "field", "words"),
    [
        ({"wind_profile": "log", "roughness": "0"}, "roughness", "0.0 m is not allowed"),
        ({"wind_profile": "log", "roughness": "-0.1"}, "roughness", "> 0 m"),
        ({"wind_profile": "log", "roughness": "abc"}, "roughness", "'abc' is not a number"),
        ({"wind_profile": "log", "roughness": "20"}, "wind_height", "not above the roughness length 20"),
        ({"wind_profile": "power", "wind_exponent": "1.5"}, "wind_exponent", "outside [0, 1]"),
        ({"wind_profile": "power", "wind_height": "0"}, "wind_height", "> 0 m"),
        ({"wind_profile": "power", "wind_height": "1/0"}, "wind_height", "finite"),
        ({"wind_profile": "storm"}, "wind_profile", "choose one of 'uniform', 'log', 'power'"),
        ({"wind_speed": "-3"}, "wind_speed", "must be >= 0"),
        ({"wind_speed": "200"}, "wind_speed", "<= 102.97 m/s"),  # Mach 0.3, the registry's bound
        ({"wind_direction": "400"}, "wind_direction", "<= 360 deg"),
        ({"wind_direction_pm": "-5"}, "wind_direction_pm", ">= 0 deg"),
        ({"gust_intensity": "1", "gust_length": "0"}, "gust_length", "> 0 m"),
        ({"gust_intensity": "1", "gust_seed": "2.5"}, "gust_seed", "whole number"),
        ({"gust_intensity": "-1"}, "gust_intensity", ">= 0"),
    ],
)
def test_a_bad_wind_value_is_a_message_on_its_field(changes, field, words):
    stored, messages = cb.apply_inputs(form(**{"wind_speed": "3", **changes}))
    assert stored is cb.KEEP and field in messages, messages
    assert words in messages[field], messages[field]
    assert "roughness_length" not in messages[field] and "direction_deg" not in messages[field]


def test_fields_that_change_nothing_are_disabled_and_not_read():
    dependent = dict(zip(cb.WIND_DEPENDENT, cb.wind_fields("0", "log", "0"), strict=True))
    assert all(dependent.values())  # still air: only the speed, its uncertainty and the gusts apply
    enabled = {
        n for n, off in zip(cb.WIND_DEPENDENT, cb.wind_fields("3", "log", "0"), strict=True) if not off
    }
    assert enabled == {"wind_direction", "wind_direction_pm", "wind_profile", "wind_height", "roughness"}
    enabled = {
        n for n, off in zip(cb.WIND_DEPENDENT, cb.wind_fields("3", "power", "1"), strict=True) if not off
    }
    assert enabled == {
        "wind_direction", "wind_direction_pm", "wind_profile", "wind_height", "wind_exponent", "gust_length",
        "gust_seed",
    }  # fmt: skip
    # a speed that does not read leaves its dependants enabled: the speed's message says why
    assert not any(cb.wind_fields("fast", "uniform", "0")[:3])
    # garbage in a field that does not apply is not read, and the spec holds nothing of it
    spec, messages = read(wind_speed="3", roughness="garbage", wind_exponent="9", gust_length="x")
    assert messages == {} and set(spec["wind"]) == {"speed", "direction_deg", "profile", "gusts"}
    spec, messages = read(wind_direction="999", wind_direction_pm="-1", wind_profile="log", roughness="0")
    assert messages == {} and spec["wind"] is None  # no wind speed: direction and profile change nothing
    spec, _ = read(gust_intensity="0.5")  # gusts in otherwise still air
    assert spec["wind"] == {"speed": 0.0, "gusts": {"intensity": 0.5, "length_scale": 20.0, "seed": 0}}


def test_the_corridor_includes_the_wind_uncertainty_and_flies_in_the_wind():
    spec, exploration = explored(wind_speed="3", wind_speed_pm="0.5", wind_direction_pm="10")
    assert spec["uncertainties"]["wind_speed"] == 0.5 and spec["uncertainties"]["wind_direction"] == 10.0
    env = rw.Environment(wind=rw.Wind.uniform(3, 180))
    model = compute.model_for(spec["aero"], rw.Ring.preset("xzylo-painted"))[0]
    deltas = spec["uncertainties"]
    alone = corridor(
        "xzylo-painted",
        LAUNCH1,
        model,
        env,
        uncertainties=deltas,
        output_dt=compute.OUTPUT_DT,
        progress=False,
    )
    assert exploration.corridor.summary["distance_m"] == alone.summary["distance_m"]
    without = compute.explore({**spec, "uncertainties": {**spec["uncertainties"], "wind_speed": 0.0}})
    _, low, high = exploration.corridor.summary["distance_m"]
    _, low0, high0 = without.corridor.summary["distance_m"]
    assert high - low > high0 - low0 + 0.1  # 0.5 m/s of headwind moves the landing by tenths of a metre
    # a wind speed of 0 +- 0.5 m/s would fly a negative speed: refused on the uncertainty's field
    stored, messages = cb.apply_inputs(form(wind_speed_pm="0.5"))
    assert stored is cb.KEEP and "leaves the allowed range" in messages["wind_speed_pm"]


def test_the_second_model_and_the_study_fly_in_the_wind():
    spec, _ = explored(
        wind_speed="3", paper_terms=False, speed_pm="0", angle_pm="0", spin_pm="0", height_pm="0"
    )
    env = rw.Environment(wind=rw.Wind.uniform(3, 180))
    _, summary, _ = compute.compare(spec, "transition-sst")
    alone = rw.simulate("xzylo-painted", LAUNCH1, aero="transition-sst", env=env).summary()
    assert summary["distance_m"] == pytest.approx(alone["distance_m"], abs=1e-9)
    study = compute.study(spec)
    row = study.table[study.table["angle_deg"] == 12.0].iloc[0]
    at12 = rw.simulate("xzylo-painted", LAUNCH1.with_changes(angle_deg=12.0), env=env).summary()
    assert row["distance_m"] == pytest.approx(at12["distance_m"], abs=1e-6)  # the batch flies as one flight
    calm = compute.study({**spec, "wind": None})
    assert (study.table["distance_m"] != calm.table["distance_m"]).all()


def _typed(value) -> str:
    return value if isinstance(value, str) else repr(value)


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(
    height=st.one_of(st.floats(allow_nan=True, allow_infinity=True), st.text(max_size=6)),
    roughness=st.one_of(st.floats(allow_nan=True, allow_infinity=True), st.text(max_size=6)),
    profile=st.sampled_from(["uniform", "log", "power", "", "gale"]),
)
def test_any_profile_input_gives_a_wind_or_a_message_on_a_wind_field(height, roughness, profile):
    """Property: never an exception, and a spec's wind always builds (the form reads no physics)."""
    spec, messages = read(
        wind_speed="2", wind_profile=profile, wind_height=_typed(height), roughness=_typed(roughness)
    )
    if spec is None:
        assert set(messages) <= {"wind_height", "roughness", "wind_profile"}, messages
    else:
        wind = wind_of(spec["wind"])
        assert wind.speed == 2.0 and math.isfinite(wind.reference_height) and wind.reference_height > 0
        if wind.profile == "log":
            assert wind.reference_height > wind.roughness_length > 0
