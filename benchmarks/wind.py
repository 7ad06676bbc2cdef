"""Benchmark of the wind (issue 18): what a wind costs a flight, and that still air costs nothing.

Run:  python benchmarks/wind.py [--reference SRC] [--rounds N]

Prints, for the paper's launch 1 (painted X-Zylo, k-omega-SST, rk45), each through
``ringwing.simulate`` of a resolved :class:`ringwing.Scenario` (the compiled flight and its
summary, without resolving the inputs again):
* the median time per flight in still air, in a uniform 3 m/s headwind, in a logarithmic
  boundary layer and with gusts (16 random Fourier modes), and the ratios against still air
  measured in the same process;
* with ``--reference SRC`` (the ``src`` folder of another checkout, e.g. the commit before the
  wind): still-air flights timed in fresh processes of this checkout and of the reference,
  alternated for ``--rounds`` rounds, and the ratio of the medians and of the fastest samples
  (the fastest is the steadier figure on a loaded machine; target: 1, "0 wind is the same code
  path and the same speed").
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
from pathlib import Path

from _timing import per_flight  # benchmarks/_timing.py, beside this script

#: One still-air timing, printed as two numbers (the child process of --reference; it imports
#: the timing of benchmarks/_timing.py from the folder given as its first argument).
_CHILD = """
import statistics, sys
sys.path.insert(0, sys.argv[1])
import ringwing as rw
from _timing import flight_samples
launch = rw.Launch(speed=15.94, angle_deg=11.77, spin_hz=18.5, height=1.4)
samples = flight_samples(rw.Scenario.resolve("xzylo-painted", launch))
print(statistics.median(samples), min(samples))
"""


def child_time(src: str | None) -> tuple[float, float]:
    env = dict(os.environ)
    if src is not None:
        env["PYTHONPATH"] = src
    here = str(Path(__file__).resolve().parent)
    out = subprocess.run(
        [sys.executable, "-c", _CHILD, here], capture_output=True, text=True, env=env, check=True
    )
    median, fastest = out.stdout.strip().splitlines()[-1].split()
    return float(median), float(fastest)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--reference", metavar="SRC", help="src folder of a checkout to compare with")
    parser.add_argument("--rounds", type=int, default=6, help="alternated rounds with --reference (6)")
    args = parser.parse_args()

    import warnings

    import ringwing as rw

    launch = rw.Launch(speed=15.94, angle_deg=11.77, spin_hz=18.5, height=1.4)
    winds = {
        "still air": rw.Wind(),
        "uniform 3 m/s headwind": rw.Wind.uniform(3.0, 180.0),
        "log profile, 3 m/s at 10 m": rw.Wind.log_profile(3.0, 10.0, 0.03, 180.0),
        "headwind + gusts 0.6 m/s, L 20 m": rw.Wind.uniform(3.0, 180.0).with_gusts(0.6, 20.0, seed=1),
    }
    print("ringwing wind benchmark (launch 1, painted X-Zylo, k-omega-sst, rk45; flight and summary)")
    times = {}
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # the headwind's airspeed is above the tables' Reynolds range
        for label, wind in winds.items():
            scenario = rw.Scenario.resolve("xzylo-painted", launch, env=rw.Environment(wind=wind))
            times[label] = per_flight(scenario)
            steps = len(rw.simulate(scenario).t) - 1
            ratio = times[label] / times["still air"]
            print(f"  {label:34s} {times[label] * 1e3:7.3f} ms  {steps:4d} steps  x{ratio:5.2f} still air")
    if args.reference:
        here = str(Path(__file__).resolve().parents[1] / "src")
        ours, theirs = [], []
        for _ in range(args.rounds):
            ours.append(child_time(here))
            theirs.append(child_time(args.reference))
        for k, what in ((0, "median"), (1, "fastest")):
            a = statistics.median(t[k] for t in ours)
            b = statistics.median(t[k] for t in theirs)
            print(
                f"  still air, {args.rounds} alternated processes ({what} of each): this checkout "
                f"{a * 1e3:.3f} ms, reference {b * 1e3:.3f} ms, ratio {a / b:.3f} (target 1)"
            )


if __name__ == "__main__":
    main()
