"""The diagnostics the integrator keeps are those computed again from its states, bit for bit.

``integrators.integrate_diagnosed`` keeps, for each stored state, the diagnostics its derivative
was computed with, so that the batch's summaries need not compute them again (issue 16, the
batch's speed).  They must be exactly :func:`interpolation.diagnostics` of the stored states,
NaN where the model does not reach included, for every method and every way a flight ends.
"""

from __future__ import annotations

import numpy as np
import pytest

import ringwing as rw
from ringwing.core import layout as lay
from ringwing.core.integrators import integrate, integrate_diagnosed
from ringwing.core.interpolation import diagnostics
from ringwing.core.summary import N_SUMMARY, summarize

LAUNCHES = {
    "launch 1": rw.Launch(speed=15.94, angle_deg=11.77, spin_hz=18.5, height=1.4),
    # a steep launch whose AoA runs out of the table (AOA_OUT_OF_MODEL) or lands tail first
    "steep": rw.Launch(speed=8.0, angle_deg=60.0, spin_hz=5.0, height=1.4, aoa_deg=30.0),
    "slow spin": rw.Launch(speed=12.0, angle_deg=5.0, spin_hz=1.0, height=0.5),
}


@pytest.mark.parametrize("method", sorted(lay.METHODS))
@pytest.mark.parametrize("name", [*sorted(LAUNCHES), "stopped in the air"])
def test_kept_diagnostics_are_the_recomputed_ones(method, name):
    step = {} if method == "rk45" else {"dt": 0.002}
    if name == "stopped in the air":  # ends at t_max (MAX_TIME), not by a touchdown
        launch, step = LAUNCHES["launch 1"], {**step, "t_max": 0.7}
    else:
        launch = LAUNCHES[name]
    scenario = rw.Scenario.resolve("xzylo-painted", launch, method=method, **step)
    s = scenario.settings
    args = (lay.METHODS[method], scenario.y0, scenario.params, scenario.kernel, s["dt"], s["rtol"],
            s["max_step"], s["t_max"], s["max_steps"])  # fmt: skip
    t, y, f, d, status = integrate_diagnosed(*args)
    plain = integrate(*args)
    for kept, alone in zip((t, y, f), plain[:3], strict=True):
        assert np.array_equal(kept, alone)  # the same flight
    assert status == plain[3] == (lay.MAX_TIME if name == "stopped in the air" else lay.LANDED)
    again = diagnostics(y, scenario.params, scenario.kernel)
    assert d.shape == again.shape
    assert np.array_equal(d, again, equal_nan=True)  # tolerance zero, NaN where the other has NaN
    via_kept, via_again = np.empty(N_SUMMARY), np.empty(N_SUMMARY)
    summarize(t, y, f, d, status, scenario.params, scenario.kernel, 0.3, via_kept)
    summarize(t, y, f, again, status, scenario.params, scenario.kernel, 0.3, via_again)
    assert np.array_equal(via_kept, via_again, equal_nan=True)
