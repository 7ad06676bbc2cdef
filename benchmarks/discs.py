"""Benchmark of a disc flight against a ring flight (issue 18: "a disc flight costs no more").

Run:  python benchmarks/discs.py

Prints the median time of one flight with its summary (a resolved :class:`ringwing.Scenario`,
so the compiled flight alone) of
* the paper's launch 1 (painted X-Zylo, k-omega-SST, rk45): the reference;
* FrisPy's default disc with Hummel's model (14 m/s, 5 deg, 10 Hz, 5 deg angle of attack);
* the same disc with Hummel's rate terms;
* a shotshaper-format table disc (tests/data/discs/shotshaper_format.yaml), a 24 m/s drive;
with their steps and the ratio of each to the ring's, all measured in this process.
"""

from __future__ import annotations

import warnings
from pathlib import Path

from _timing import per_flight  # benchmarks/_timing.py, beside this script


def main() -> None:
    import ringwing as rw
    from ringwing.aero.disc import DiscAero

    table = Path(__file__).resolve().parents[1] / "tests" / "data" / "discs" / "shotshaper_format.yaml"
    ultrastar = rw.Disc.ultrastar()
    frisbee = rw.Launch(speed=14.0, angle_deg=5.0, spin_hz=10.0, height=1.0, aoa_deg=5.0)
    drive = rw.Launch.from_shotshaper(
        speed=24.7, omega=138.0, pitch=15.5, roll_angle=21.8, position=(0, 0, 1.5)
    )
    cases = {
        "ring: launch 1, X-Zylo": ("xzylo-painted", rw.Launch(speed=15.94, angle_deg=11.77, spin_hz=18.5)),
        "disc: Ultrastar, Hummel": (ultrastar, frisbee),
        "disc: Hummel with rate terms": (
            ultrastar.with_changes(aero=DiscAero.hummel(ultrastar.diameter, rate_terms=True)),
            frisbee,
        ),
        "disc: shotshaper-format table, drive": (rw.Disc.from_shotshaper(table), drive),
    }
    print("ringwing disc benchmark (flight and summary, rk45; the ring is the reference)")
    reference = None
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        for label, (body, launch) in cases.items():
            scenario = rw.Scenario.resolve(body, launch)
            seconds = per_flight(scenario)
            reference = reference or seconds
            steps = len(rw.simulate(scenario).t) - 1
            print(
                f"  {label:38s} {seconds * 1e3:7.3f} ms  {steps:4d} steps  "
                f"x{seconds / reference:5.2f} the ring"
            )


if __name__ == "__main__":
    main()
