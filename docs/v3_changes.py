"""What the version-3 tables change for the 8 measured launches (issue 19, item 3; docs/aero.md).

Version 3 (``k-omega-sst@3``, ``transition-sst@3``; :mod:`ringwing.aero.reconstruction_v3`)
differs from version 2 only above the separation onset (10 deg): the separated branch's kept lift
``R cos a`` became ``R cos**2 a``, so that the table mirrored past 90 deg is smooth there.  This
script flies the paper's 8 measured launches (tab:LaunchComparisonStats, ``ringwing launches``)
with both versions of both turbulence models and prints distance and time aloft, so that the lead
can decide whether version 3 becomes the default.  No measured number saw the change: the script
only reports.

Run ``python docs/v3_changes.py`` (a few seconds after the first compilation).
"""

from __future__ import annotations

import ringwing as rw
from ringwing.experiment import load_launches

VERSIONS = ("k-omega-sst@2", "k-omega-sst@3", "transition-sst@2", "transition-sst@3")


def rows(models=VERSIONS) -> list[dict]:
    """Per launch: measured and simulated distance (m) and time aloft (s) for each model."""
    out = []
    for measured in load_launches():
        row = {
            "launch": "/".join(measured.names),
            "distance_measured_m": measured.distance_m,
            "time_measured_s": measured.time_aloft_s,
        }
        for model in models:
            summary = rw.simulate(measured.ring, measured.launch(), aero=model).summary()
            row[f"{model} distance_m"] = summary["distance_m"]
            row[f"{model} time_s"] = summary["time_aloft_s"]
        out.append(row)
    return out


def main() -> None:
    table = rows()
    for base in ("k-omega-sst", "transition-sst"):
        old, new = f"{base}@2", f"{base}@3"
        print(f"{base}: version 2 against version 3 (measured in brackets)")
        print(
            f"{'launch':12s}{'dist v2':>9s}{'dist v3':>9s}{'diff m':>8s}"
            f"{'t v2':>7s}{'t v3':>7s}{'diff s':>8s}"
        )
        for r in table:
            d2, d3 = r[f"{old} distance_m"], r[f"{new} distance_m"]
            t2, t3 = r[f"{old} time_s"], r[f"{new} time_s"]
            print(
                f"{r['launch']:12s}{d2:9.3f}{d3:9.3f}{d3 - d2:8.3f}{t2:7.3f}{t3:7.3f}{t3 - t2:8.3f}"
                f"   ({r['distance_measured_m']:.1f} m, {r['time_measured_s']:.2f} s)"
            )


if __name__ == "__main__":
    main()
