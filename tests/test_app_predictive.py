"""The explorer shows the predictive intervals beside the paper's corridor (issue 19, item 2).

The summary table's distance and time-aloft rows are followed by the predictive 68 % and 95 %
intervals, labelled as predictive, in the corridor's column; they are the library's
(ringwing.experiment.predictive, fitted on the 8 measured flights) to the printed digits, and they
are left out where the fit does not apply (another body, a wind).
"""

from __future__ import annotations

import pytest

import ringwing as rw
from ringwing.app import callbacks as cb
from ringwing.app import compute
from ringwing.app.inputs import default_form, read_form
from ringwing.experiment import predict


@pytest.fixture(scope="module")
def spec():
    spec, messages = read_form(default_form())
    assert not messages
    return spec


def test_the_predictive_rows_follow_the_corridor_and_say_which_is_which(spec):
    header, rows = cb.draw_flight(spec)["summary"]
    assert header == ["quantity", "k-omega-sst@2", "corridor"]
    labels = [r[0] for r in rows]
    at = labels.index("distance [m]")
    assert labels[at + 1 : at + 3] == [
        "  predictive 68 % (8 measured flights)",
        "  predictive 95 % (8 measured flights)",
    ]
    assert labels[labels.index("time aloft [s]") + 1].startswith("  predictive 68 %")
    # the library's numbers: launch 1's values with the form's (the paper's) launch uncertainties
    launch = rw.Launch(speed=15.94, angle_deg=11.77, spin_hz=18.5, height=1.4)
    p = predict(launch, sigmas={"speed": 0.21, "angle": 0.34, "spin": 0.4, "height": 0.01})
    for row, level in ((rows[at + 1], "68"), (rows[at + 2], "95")):
        low, high = (float(v) for v in row[2].split(" to "))
        assert low == pytest.approx(p.interval(level)[0, 0], abs=0.005)  # printed to 0.01 m
        assert high == pytest.approx(p.interval(level)[1, 0], abs=0.005)
    corridor = [float(v) for v in rows[at][2].split(" to ")]
    predictive = [float(v) for v in rows[at + 1][2].split(" to ")]
    assert predictive[0] < corridor[0] and predictive[1] > corridor[1]  # wider: it adds the discrepancy


def test_no_predictive_rows_where_the_fit_does_not_apply(spec):
    windy = {**spec, "wind": {"speed": 3.0, "direction_deg": 180.0}}
    assert compute.prediction(spec) is not None
    assert compute.prediction({**spec, "disc": {"name": "ultrastar"}, "ring": None}) is None
    assert compute.prediction({**spec, "ring": {"name": "xzylo-plain"}}) is None
    assert compute.prediction(windy) is None
