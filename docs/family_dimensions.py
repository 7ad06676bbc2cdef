"""What the Reynolds-number and spin dimensions of the table family do to the 8 measured launches.

Issue 19, item 3 (docs/aero.md, 'The family's kernel dimensions'):

* ``reynolds_share``: the share of the zero-lift drag CD0 that follows Blasius' laminar flat plate,
  ``CD0 |s| sqrt(Re_table / Re)`` (sec:OpenIssues i: the CFD ran at 17.15 m/s, flights slow to 6
  m/s); 0 is the paper's Reynolds-independent table, 1 all of CD0.
* ``spin_scale``: the spin corrections, made at 5 deg only, times this factor at every AoA (0 to 2).

Each launch of tab:LaunchComparisonStats is flown with the nominal member (the shipped table, bit
for bit) and with each dimension at its ends; the script prints distance and time aloft and their
changes.  Run ``python docs/family_dimensions.py [k-omega-sst|transition-sst]`` (about 10 s).
No measured number saw a choice here; the script only reports.
"""

from __future__ import annotations

import sys
import warnings

import ringwing as rw
from ringwing.aero.family import TableFamily
from ringwing.experiment import load_launches
from ringwing.validity import FlightValidityWarning

#: The members flown: label -> shape values (the rest nominal).
MEMBERS = {
    "nominal": {},
    "Re laminar (s=1)": {"reynolds_share": 1.0},
    "Re half (s=0.5)": {"reynolds_share": 0.5},
    "spin x0": {"spin_scale": 0.0},
    "spin x2": {"spin_scale": 2.0},
}


def rows(model: str = "k-omega-sst") -> list[dict]:
    """Per launch and member: distance (m) and time aloft (s)."""
    family = TableFamily(model)
    tables = {label: family.table(shape) for label, shape in MEMBERS.items()}
    out = []
    for measured in load_launches():
        row = {"launch": "/".join(measured.names)}
        for label, table in tables.items():
            with warnings.catch_warnings():
                warnings.simplefilter("ignore", FlightValidityWarning)  # said by the flights themselves
                summary = rw.simulate(measured.ring, measured.launch(), aero=table).summary()
            row[label] = (summary["distance_m"], summary["time_aloft_s"])
        out.append(row)
    return out


def main(argv=None) -> None:
    args = sys.argv[1:] if argv is None else argv
    model = args[0] if args else "k-omega-sst"
    table = rows(model)
    others = [label for label in MEMBERS if label != "nominal"]
    print(f"{model}@2 family: distance and time aloft change from the nominal member (m, s)")
    print(f"{'launch':12s}{'nominal':>16s}" + "".join(f"{label:>20s}" for label in others))
    for r in table:
        d0, t0 = r["nominal"]
        cells = "".join(f"{r[label][0] - d0:+10.3f}{r[label][1] - t0:+10.3f}" for label in others)
        print(f"{r['launch']:12s}{d0:8.3f}{t0:8.3f}{cells}")


if __name__ == "__main__":
    main()
