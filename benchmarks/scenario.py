"""simulate() before and after the Scenario (issue 16): one flight's Python overhead, measured in one run.

Run:  python benchmarks/scenario.py [BASE_SRC]

BASE_SRC is the ``src`` folder of a checkout of the commit to compare with (for instance a
``git worktree add --detach /tmp/base e7f837d`` and ``/tmp/base/src``); without it only this
checkout is measured.  Each tree is measured in its own fresh process (the same interpreter),
the two alternated three times, so that machine load falls on both alike.  Printed per tree,
median of the runs' medians:

* ``simulate(ring, launch, aero="k-omega-sst")`` of launch 1, the same launch every call;
* the same with a different launch each call (300 speeds), so no launch-level cache helps;
* the compiled flight alone (``core.integrators.integrate``) with rk45, rk4 (dt 2 ms) and euler
  (dt 1 ms): the integrator loop before and after it became one loop over tableaux;
* for this checkout, ``simulate(scenario)`` of one resolved Scenario, and the validity checks'
  share of a compiled flight.

Target (issue 16): simulate() of launch 1 <= 0.25 ms median; validity checks < 20 % of a flight.
"""

from __future__ import annotations

import json
import os
import statistics
import subprocess
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
TARGET_MS = 0.25

PROBE = r"""
import json, statistics, time, warnings
import ringwing as rw
warnings.simplefilter("ignore")
ring = rw.Ring.preset("xzylo-painted")
launch = rw.Launch(speed=15.94, angle_deg=11.77, spin_hz=18.5, height=1.4)
rw.simulate(ring, launch, aero="k-omega-sst")

def median_ms(call, n=400):
    samples = []
    for i in range(n):
        t = time.perf_counter(); call(i); samples.append(time.perf_counter() - t)
    return statistics.median(samples) * 1e3

launches = [launch.with_changes(speed=14.0 + 0.01 * i) for i in range(400)]
out = {
    "same_launch_ms": median_ms(lambda i: rw.simulate(ring, launch, aero="k-omega-sst")),
    "varied_launch_ms": median_ms(lambda i: rw.simulate(ring, launches[i], aero="k-omega-sst")),
}
# the compiled flight alone (the integrator loop), from a flight's own inputs: any commit has them
from ringwing.core import layout as lay
from ringwing.core.integrators import integrate
f = rw.simulate(ring, launch, aero="k-omega-sst")
for name, dt in (("rk45", 1e-3), ("rk4", 2e-3), ("euler", 1e-3)):
    args = (lay.METHODS[name], f.states[0], f.params, f.kernel, dt, 1e-6, 0.05, 120.0, 10**6)
    integrate(*args)
    out[f"integrate_{name}_ms"] = median_ms(lambda i: integrate(*args), n=200)
try:
    from ringwing.scenario import Scenario
except ImportError:
    Scenario = None
if Scenario is not None:
    from ringwing import validity
    from ringwing.core import layout as lay
    from ringwing.core.integrators import integrate
    s = Scenario.resolve(ring, launch, "k-omega-sst")
    rw.simulate(s)
    out["scenario_ms"] = median_ms(lambda i: rw.simulate(s))
    st = s.settings
    args = (lay.METHODS[st["method"]], s.y0, s.params, s.kernel,
            st["dt"], st["rtol"], st["max_step"], st["t_max"], st["max_steps"])
    out["compiled_flight_ms"] = median_ms(lambda i: integrate(*args))
    scenarios = [s.with_launch(l) for l in launches]
    for x in scenarios:  # the inputs computed before timing: only the checks are timed
        x.y0, x.params, x.kernel
    def checks(i):
        x = scenarios[i]
        validity.check_flights(x.y0, x.params, x.kernel, x.aero, x.settings, body_length=x.body.length)
    out["validity_checks_ms"] = median_ms(checks)
print(json.dumps(out))
"""


def measure(src: Path | None) -> dict:
    env = dict(os.environ)
    if src is not None:
        env["PYTHONPATH"] = str(src)
    done = subprocess.run([sys.executable, "-c", PROBE], env=env, capture_output=True, text=True, check=True)
    return json.loads(done.stdout.strip().splitlines()[-1])


def main() -> None:
    base = Path(sys.argv[1]).resolve() if len(sys.argv) > 1 else None
    here = HERE.parent / "src"
    trees = {"this checkout": here, **({"base": base} if base else {})}
    runs: dict[str, list[dict]] = {name: [] for name in trees}
    for _ in range(3):
        for name, src in trees.items():
            runs[name].append(measure(src))
    for name, results in runs.items():
        keys = results[0].keys()
        figures = {k: statistics.median(r[k] for r in results) for k in keys}
        print(f"{name} ({trees[name]}):")
        for k, v in figures.items():
            print(f"  {k:22s} {v:8.3f}")
        if "validity_checks_ms" in figures:
            share = figures["validity_checks_ms"] / figures["compiled_flight_ms"]
            print(f"  validity checks / compiled flight: {share:.0%} (target < 20 %)")
        met = "met" if figures["same_launch_ms"] <= TARGET_MS else "missed"
        ms = figures["same_launch_ms"]
        print(f"  simulate() of launch 1: {ms:.3f} ms, target <= {TARGET_MS} ms: {met}")
    if base:
        a, b = (statistics.median(r["same_launch_ms"] for r in runs[n]) for n in ("base", "this checkout"))
        print(f"speed-up of simulate() of launch 1: {a / b:.2f}x")


if __name__ == "__main__":
    main()
