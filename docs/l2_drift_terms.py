"""How large would the ring's missing terms have to be to explain L2's drift? (docs/studies.md)

The paper (section 'Influence of the Launch Angle', fig:AoAComparison_xy) observes that in the
medium flat launch L2 "the ring drifts less significantly into the positive y-direction compared
to the simulated trajectory"; it prints no number for the drift (the figure is not in its
source). So this script asks what the terms must be to take a given share of L2's simulated
final drift away:

* the value of each term alone (the others 0) that halves L2's simulated drift at touchdown, and
  that cancels it (brentq on the drift; no solution inside the term's range is said so);
* first-order and total Sobol indices of the drift over L2's own launch uncertainties
  (tab:LaunchComparisonStats: angle +-0.4 deg, speed +-0.3 m/s, spin +-3 Hz; one sigma) and the
  three terms at sigma 0.2 (Magnus), 0.5 mm and 0.5 mm (the COP offsets).

Run ``python docs/l2_drift_terms.py`` (about 15 s on two cores).  No measured number saw a
choice here: the sigmas of the terms are round values of our own, and L2's values are the paper's.
"""

from __future__ import annotations

import warnings

from scipy.optimize import brentq

import ringwing as rw
from ringwing import analysis

#: L2 of tab:LaunchComparisonStats, the painted ring released at 1.40 m.
L2 = rw.Launch(speed=15.4, angle_deg=10.3, spin_hz=42.0, height=1.4)
RING = rw.Ring.preset("xzylo-painted")
#: Each term's field and the interval searched (the Magnus coefficient's range; the COP offsets
#: up to 5 mm, a tenth of the ring's radius).
TERMS = {"magnus_coef": (-10.0, 10.0), "cop_offset": (-0.005, 0.005), "cop_offset_side": (-0.005, 0.005)}
L2_UNCERTAINTY = {"angle": 0.4, "speed": 0.3, "spin": 3.0}
TERM_SIGMA = {"magnus": 0.2, "cop_offset": 0.5e-3, "cop_offset_side": 0.5e-3}


def drift(field: str, value: float) -> float:
    return rw.simulate(RING.with_changes(**{field: value}), L2).summary()["drift_m"]


def term_values() -> None:
    nominal = drift("magnus_coef", 0.0)
    print(f"L2 (k-omega-sst@2): simulated drift at touchdown {nominal:+.3f} m (positive: to the left, +y)")
    for field, (low, high) in TERMS.items():
        for share, label in ((0.5, "halves"), (1.0, "cancels")):
            target = (1.0 - share) * nominal

            def gap(value, field=field, target=target):
                return drift(field, value) - target

            lo_gap, hi_gap = gap(low), gap(high)
            if lo_gap * hi_gap > 0:
                drifts = f"drift {lo_gap + target:+.3f} to {hi_gap + target:+.3f} m"
                print(f"  {field:16s} {label} it: no value in [{low:g}, {high:g}] ({drifts})")
                continue
            # a root between 0 and the end at which the drift has crossed the target (positive first)
            side = (0.0, high) if gap(0.0) * hi_gap <= 0 else (low, 0.0)
            value = brentq(gap, *side, xtol=1e-9 if field != "magnus_coef" else 1e-6)
            unit = " m" if field != "magnus_coef" else ""
            print(f"  {field:16s} {label} it at {value:+.4g}{unit}")


def sobol() -> None:
    uncertainties = {**L2_UNCERTAINTY, **TERM_SIGMA}
    result = analysis.sobol_indices(
        RING, L2, uncertainties=uncertainties, n_base=512, seed=1, outputs=("drift_m",)
    )
    table = result.indices
    print("\nSobol indices of L2's drift (first order S1, total ST), n_base 512, seed 1:")
    print(table.round(3).to_string(index=False))


if __name__ == "__main__":
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        term_values()
        sobol()
