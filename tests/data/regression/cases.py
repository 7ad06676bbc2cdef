"""The cases of the regression fingerprints (make.py records them, tests/test_regression.py checks).

Only the public API of ringwing 0.2.0 is used, so that the same cases fly on any commit.
"""

from __future__ import annotations

import numpy as np

LAUNCH1 = {"speed": 15.94, "angle_deg": 11.77, "spin_hz": 18.5, "height": 1.4}

#: name -> (ring, launch keywords, simulate keywords)
FLIGHTS = {
    "launch1-k-omega-sst-rk45": ("xzylo-painted", LAUNCH1, {"aero": "k-omega-sst"}),
    "launch1-transition-sst-rk45": ("xzylo-painted", LAUNCH1, {"aero": "transition-sst"}),
    "launch1-k-omega-sst@1": ("xzylo-painted", LAUNCH1, {"aero": "k-omega-sst@1"}),
    "launch1-euler": ("xzylo-painted", LAUNCH1, {"method": "euler", "dt": 1e-3}),
    "launch1-ab2": ("xzylo-painted", LAUNCH1, {"method": "ab2", "dt": 1e-3}),
    "launch1-ab3": ("xzylo-painted", LAUNCH1, {"method": "ab3", "dt": 1e-3}),
    "launch1-rk4": ("xzylo-painted", LAUNCH1, {"method": "rk4", "dt": 2e-3}),
    "launch1-parabola": ("xzylo-painted", LAUNCH1, {"aero": "none"}),
    "launch1-scaled": (
        "xzylo-painted",
        LAUNCH1,
        {"scales": {"cl": 1.05, "cd": 0.97, "cop": 1.02, "shear": 1.1}},
    ),
    "hirata-human-throw": (
        "xzylo",
        {"speed": 16.0, "angle_deg": -10.0, "spin_hz": 30.0, "aoa_deg": 21.0},
        {},
    ),
    "heading-ccw": ("xzylo", {**LAUNCH1, "heading_deg": 30.0, "spin_direction": "ccw"}, {"rtol": 1e-9}),
    "weissinger": ("xzylo", LAUNCH1, {"aero": "weissinger"}),
}

STUDIES = ("montecarlo-table", "corridor-transition", "sweep-angle")


def fly(name: str):
    import ringwing as rw

    ring, launch, options = FLIGHTS[name]
    return rw.simulate(rw.Ring.preset(ring), rw.Launch(**launch), **options)


def study(name: str) -> dict:
    """A study's result columns (name -> array)."""
    import ringwing as rw
    from ringwing.analysis import corridor, monte_carlo, sweep
    from ringwing.analysis.parameters import paper_uncertainties

    ring, launch = rw.Ring.preset("xzylo-painted"), rw.Launch(**LAUNCH1)
    if name == "montecarlo-table":
        u = {**paper_uncertainties("k-omega-sst"), "table": 1.0}
        result = monte_carlo(ring, launch, "k-omega-sst", n=200, seed=7, uncertainties=u)
        return _floats(result.samples)
    if name == "corridor-transition":
        result = corridor(ring, launch, "transition-sst", uncertainties=paper_uncertainties("transition-sst"))
        return {
            **_floats(result.nominal, "nominal"),
            **_floats(result.upper, "upper"),
            **_floats(result.lower, "lower"),
        }
    if name == "sweep-angle":
        result = sweep(
            ring, launch, "k-omega-sst", param="angle", values=np.arange(2.0, 20.0, 1.5), band="corridor"
        )
        return _floats(result.table)
    raise KeyError(name)


def _floats(table, prefix: str = "") -> dict:
    """The float columns of a DataFrame, by (prefixed) name."""
    return {
        f"{prefix}{k}": table[k].to_numpy(dtype=float) for k in table.columns if table[k].dtype.kind == "f"
    }
