"""The explorer's flight model choice (issue 18, item 3: ``dynamics="rigid"`` beside the paper's).

The form's *dynamics* flies ``rw.simulate(..., dynamics="rigid")`` for the flight, its corridor,
the second model and the launch-angle study; the launch's *wobble at release* is
:attr:`ringwing.Launch.aoa_rate_deg_s` (deg/s), read with the rigid body and greyed out with the
gyroscopic model while it is 0.  Every result is compared with the library called directly with
the same inputs, to the last bit; a wobble the library refuses (with the gyroscopic model, or
faster than the spin) is its own message beside the wobble field, not an exception.
"""

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import ringwing as rw
from ringwing.analysis import corridor
from ringwing.app import callbacks as cb
from ringwing.app import compute
from ringwing.app.inputs import default_form, read_form

LAUNCH1 = rw.Launch(speed=15.94, angle_deg=11.77, spin_hz=18.5, height=1.4)
#: A hand throw's wobble for the tests, deg/s: well inside the spin's 6660 deg/s at 18.5 Hz.
WOBBLE = 200.0
RING = rw.Ring.preset("xzylo-painted")


def form(**changes) -> dict:
    return {**default_form(), **changes}


def explored(**changes):
    stored, messages = cb.apply_inputs(form(**changes))
    assert messages == {}, messages
    return stored, compute.explore(stored)


def _library_refusal(launch, **keywords) -> str:
    with pytest.raises(ValueError) as refused:
        rw.simulate(RING, launch, **keywords)
    return str(refused.value)


def test_the_rigid_body_flies_as_simulate_flies_it():
    spec, exploration = explored(dynamics="rigid", paper_terms=False)
    assert spec["dynamics"] == "rigid" and "aoa_rate_deg_s" in spec["launch"]
    alone = rw.simulate(RING, LAUNCH1, dynamics="rigid")
    assert exploration.flight.dynamics == "rigid"
    assert exploration.summary["distance_m"] == alone.summary()["distance_m"]  # the same bits
    assert (exploration.flight.data["x_m"].to_numpy() == alone.data["x_m"].to_numpy()).all()
    # the default stays the paper's model, and its spec the one stored before the choice existed
    gyroscopic, _ = cb.apply_inputs(default_form())
    assert gyroscopic["dynamics"] == "gyroscopic" and "aoa_rate_deg_s" not in gyroscopic["launch"]
    assert compute.explore(gyroscopic).flight.dynamics == "gyroscopic"


def test_a_wobble_at_release_changes_the_rigid_flight():
    spec, exploration = explored(dynamics="rigid", aoa_rate=str(WOBBLE), paper_terms=False)
    assert spec["launch"]["aoa_rate_deg_s"] == WOBBLE
    wobbling = LAUNCH1.with_changes(aoa_rate_deg_s=WOBBLE)
    alone = rw.simulate(RING, wobbling, dynamics="rigid")
    assert exploration.summary["distance_m"] == alone.summary()["distance_m"]
    assert (exploration.flight.data["aoa_deg"].to_numpy() == alone.data["aoa_deg"].to_numpy()).all()
    steady = explored(dynamics="rigid", paper_terms=False)[1]
    assert exploration.summary["distance_m"] != steady.summary["distance_m"]  # 40.68 m against 41.00 m


def test_the_corridor_flies_the_rigid_body_with_the_wobble():
    spec, exploration = explored(dynamics="rigid", aoa_rate=str(WOBBLE))
    model = compute.model_for(spec["aero"], RING)[0]
    alone = corridor(
        "xzylo-painted", LAUNCH1.with_changes(aoa_rate_deg_s=WOBBLE), model, rw.Environment(),
        uncertainties=spec["uncertainties"], output_dt=compute.OUTPUT_DT, progress=False, dynamics="rigid",
    )  # fmt: skip
    assert exploration.corridor.summary["distance_m"] == alone.summary["distance_m"]
    low, high = exploration.corridor.summary["distance_m"][1:]
    assert low < exploration.summary["distance_m"] < high


def test_the_second_model_flies_with_the_same_dynamics():
    spec, _ = explored(dynamics="rigid", aoa_rate=str(WOBBLE), paper_terms=False)
    _, summary, _ = compute.compare(spec, "weissinger")
    alone = rw.simulate(
        RING, LAUNCH1.with_changes(aoa_rate_deg_s=WOBBLE), aero="weissinger", dynamics="rigid"
    )
    assert summary["distance_m"] == alone.summary()["distance_m"]


def test_a_wobble_with_the_gyroscopic_model_is_the_library_s_message_on_its_field():
    rigid, _ = explored(dynamics="rigid", aoa_rate=str(WOBBLE))
    kept, messages = cb.apply_inputs(form(aoa_rate=str(WOBBLE)), last=rigid)
    words = _library_refusal(LAUNCH1.with_changes(aoa_rate_deg_s=WOBBLE))
    assert "needs dynamics='rigid'" in words
    assert kept is cb.KEEP and messages == {"aoa_rate": words}  # its words, beside the wobble field
    # the plots keep the last flight that could be flown, and the page draws it without an error
    assert cb.draw(rigid, "x_m", "z_m")["figure"] is not cb.KEEP
    # set back to 0, the gyroscopic flight flies
    spec, messages = cb.apply_inputs(form(aoa_rate="0"), last=rigid)
    assert messages == {} and spec["dynamics"] == "gyroscopic"


def test_a_wobble_faster_than_the_spin_is_the_launch_s_message():
    kept, messages = cb.apply_inputs(form(dynamics="rigid", aoa_rate="10000"))
    with pytest.raises(ValueError) as refused:
        LAUNCH1.with_changes(aoa_rate_deg_s=10000.0)
    assert kept is cb.KEEP and messages == {"aoa_rate": str(refused.value)}
    assert "faster than the spin" in messages["aoa_rate"]


def test_an_integrator_the_rigid_body_cannot_take_is_the_library_s_message_on_it():
    """Euler and AB2 make the nutation grow at every step: refused, and flown with the last good one."""
    rigid, _ = explored(dynamics="rigid")
    for method in ("euler", "ab2"):
        words = _library_refusal(LAUNCH1, method=method, dynamics="rigid")
        assert "nutation" in words
        kept, messages = cb.apply_inputs(form(dynamics="rigid", method=method))
        assert kept is cb.KEEP and messages == {"method": words}
        flown, messages = cb.apply_inputs(form(dynamics="rigid", method=method), last=rigid)
        assert messages == {"method": words} and flown["method"] == "rk45"  # its last good value


def test_bad_wobble_texts_and_choices_get_their_messages():
    for changes, field, words in [
        ({"dynamics": "rigid", "aoa_rate": "wobbly"}, "aoa_rate", "'wobbly' is not a number"),
        ({"dynamics": "rigid", "aoa_rate": ""}, "aoa_rate", "enter a number (deg/s)"),
        ({"aoa_rate": "wobbly"}, "aoa_rate", "'wobbly' is not a number"),  # not 0: read, and refused
        ({"dynamics": "tumbling"}, "dynamics", "'tumbling' is not a flight model; choose one of"),
    ]:
        kept, messages = cb.apply_inputs(form(**changes))
        assert kept is cb.KEEP and words in messages[field], (changes, messages)


def test_the_wobble_field_is_greyed_out_with_the_gyroscopic_model_while_it_is_0():
    assert cb.wobble_field("gyroscopic", "0") and cb.wobble_field(None, "0") and cb.wobble_field(None, "0.0")
    assert not cb.wobble_field("rigid", "0") and not cb.wobble_field("rigid", "200")
    # a wobble the gyroscopic model refuses stays editable beside its message
    assert not cb.wobble_field("gyroscopic", "200") and not cb.wobble_field("gyroscopic", "abc")


# at 30 deg the wobbling ring slows below the table's Reynolds range: the study says so as a
# notice, and the flights called alone here warn of it
@pytest.mark.filterwarnings("ignore::ringwing.validity.FlightValidityWarning")
def test_the_launch_angle_study_flies_the_rigid_body():
    spec, _ = explored(
        dynamics="rigid", aoa_rate=str(WOBBLE), paper_terms=False, speed_pm="0", angle_pm="0", spin_pm="0",
        height_pm="0",
    )  # fmt: skip
    study = compute.study(spec)
    for angle in (0.0, 10.0, 30.0):
        row = study.table[study.table["angle_deg"] == angle]
        launch = LAUNCH1.with_changes(angle_deg=angle, aoa_rate_deg_s=WOBBLE)
        assert row["distance_m"].item() == rw.simulate(RING, launch, dynamics="rigid").summary()["distance_m"]
        parabola = rw.simulate(RING, launch, aero="none", dynamics="rigid").summary()["distance_m"]
        assert row["parabola_distance_m"].item() == parabola
    assert study.optimum is not None and 0.0 < study.optimum.best < 45.0


def test_the_predictive_interval_is_the_gyroscopic_model_s_only():
    """It is fitted on the measured flights with the paper's model: not shown for the rigid body."""
    gyroscopic, _ = cb.apply_inputs(default_form())
    assert compute.prediction(gyroscopic) is not None
    rigid, _ = explored(dynamics="rigid")
    assert compute.prediction(rigid) is None
    _, rows = cb.draw_flight(rigid)["summary"]
    assert not any(row[0].startswith("predictive") for row in rows)


def test_a_disc_flies_the_rigid_body_with_a_wobble():
    _, exploration = explored(preset="ultrastar", dynamics="rigid", aoa_rate="300", paper_terms=False)
    launch = LAUNCH1.with_changes(aoa_rate_deg_s=300.0)
    alone = rw.simulate(rw.Disc.ultrastar(), launch, dynamics="rigid")
    assert exploration.summary["distance_m"] == alone.summary()["distance_m"]
    assert np.isfinite(exploration.flight.data["x_m"].to_numpy()).all()


@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(wobble=st.floats(-1e5, 1e5, allow_nan=False).filter(lambda w: w != 0.0))
def test_any_wobble_with_the_gyroscopic_model_is_refused_on_its_field(wobble):
    """Never a flight with a wobble the model cannot start with, never an exception: a message."""
    spec, messages = read_form(form(aoa_rate=repr(wobble)))
    if abs(wobble) <= 360.0 * LAUNCH1.spin_hz:  # the Launch takes it: the flight's model refuses it
        assert messages == {} and spec["launch"]["aoa_rate_deg_s"] == wobble
    kept, messages = cb.apply_inputs(form(aoa_rate=repr(wobble)))
    assert kept is cb.KEEP and list(messages) == ["aoa_rate"]
    assert "needs dynamics='rigid'" in messages["aoa_rate"] or "faster than the spin" in messages["aoa_rate"]
