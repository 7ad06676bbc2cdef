"""Benchmark of one flight: speed, accuracy, import and CLI start-up.

Run:  python benchmarks/flight.py   (in the environment where ringwing is installed;
``pip install frispy==2.0.2`` there to get the comparison with FrisPy).

Prints, for the paper's launch 1 (painted X-Zylo, 15.94 m/s, 11.77 deg,
18.5 Hz, k-omega-SST, default rk45):
* the in-process median wall time of one ``ringwing.simulate`` call;
* the time of its along-flight validity checks (issue 19; part of that call) and their share
  (issue 16: validity checks under 20 % of a flight's cost);
* the landing error against an rtol = 1e-10 reference;
* the import time of ``ringwing`` (fresh interpreter, minus a bare interpreter);
* the wall time of a warm ``ringwing simulate --json`` process;
* FrisPy 2.0.2's median time for its 20 m/s throw
  ``Disc(vx=20, theta=-10 deg, dgamma=75)`` with a ground event, measured in the
  same run, and the ratio.
Targets (issue "ringwing core"): <= 1 ms per flight with the landing within 1 cm,
import < 0.5 s, CLI simulate < 1.5 s.
"""

from __future__ import annotations

import math
import statistics
import subprocess
import sys
import time

from _frispy import frispy_throw  # benchmarks/_frispy.py, beside this script

TARGET_FLIGHT_S = 1e-3
TARGET_LANDING_M = 0.01
TARGET_IMPORT_S = 0.5
TARGET_CLI_S = 1.5


def median_time(func, repeats: int, inner: int = 1) -> float:
    """Median over ``repeats`` of the mean time of ``inner`` calls, s."""
    samples = []
    for _ in range(repeats):
        start = time.perf_counter()
        for _ in range(inner):
            func()
        samples.append((time.perf_counter() - start) / inner)
    return statistics.median(samples)


def process_time(args: list[str], repeats: int = 7) -> float:
    """Median wall time of a fresh process, s."""
    samples = []
    for _ in range(repeats):
        start = time.perf_counter()
        subprocess.run(args, check=True, capture_output=True)
        samples.append(time.perf_counter() - start)
    return statistics.median(samples)


def frispy_throw_time(repeats: int) -> float | None:
    """Median time of FrisPy's throw, s (None without frispy)."""
    throw = frispy_throw()
    if throw is None:
        return None
    throw()  # warm-up
    return median_time(throw, repeats)


def along_flight_times(nominal, ring) -> tuple[float, float, int]:
    """Median time of the along-flight validity checks (issue 19), s: of launch 1 (nothing leaves the
    data) and of a 6 m/s launch at 30 deg, which slows to 4.3 m/s (one warning, built and filtered)."""
    import warnings

    import ringwing as rw
    from ringwing.validity import FlightValidityWarning, check_along_flight

    with warnings.catch_warnings():
        warnings.simplefilter("ignore", FlightValidityWarning)
        slow = rw.simulate(ring, rw.Launch(speed=6.0, angle_deg=30.0, spin_hz=20.0, height=1.40))

        def check(f):
            return lambda: check_along_flight(f.t, f.diagnostics, f.params, f.kernel, f.aero, landed=True)

        times = [median_time(check(f), repeats=15, inner=200) for f in (nominal, slow)]
    return times[0], times[1], len(slow.t)


def main() -> None:
    import ringwing as rw

    launch = rw.Launch(speed=15.94, angle_deg=11.77, spin_hz=18.5, height=1.40)
    ring = rw.Ring.preset("xzylo-painted")

    def flight():
        return rw.simulate(ring, launch, aero="k-omega-sst")

    first = time.perf_counter()
    nominal = flight()  # compiles or loads the cached machine code
    first = time.perf_counter() - first
    per_flight = median_time(flight, repeats=15, inner=20)
    per_summary = median_time(lambda: flight().summary(), repeats=15, inner=20) - per_flight
    along, along_leaving, leaving_steps = along_flight_times(nominal, ring)
    reference = rw.simulate(ring, launch, aero="k-omega-sst", rtol=1e-10, max_step=0.01)
    s, r = nominal.summary(), reference.summary()
    landing_error = math.hypot(s["landing_x_m"] - r["landing_x_m"], s["landing_y_m"] - r["landing_y_m"])

    bare = process_time([sys.executable, "-c", "pass"])
    with_import = process_time([sys.executable, "-c", "import ringwing"])
    import_time = with_import - bare
    cli = [sys.executable, "-m", "ringwing", "simulate", "--json"]
    subprocess.run(cli, check=True, capture_output=True)  # warm the caches
    cli_time = process_time(cli)

    frispy = frispy_throw_time(repeats=15)

    print("ringwing flight benchmark (launch 1, painted X-Zylo, k-omega-sst, rk45)")
    print(f"  first call (compile or cache load)   {first:8.3f} s")
    print(
        f"  median time per flight               {per_flight * 1e3:8.3f} ms   "
        f"(target <= {TARGET_FLIGHT_S * 1e3:.0f} ms: {'met' if per_flight <= TARGET_FLIGHT_S else 'MISSED'})"
    )
    print(f"  steps per flight                     {s['steps']:8d}")
    print(f"  Flight.summary() on top of a flight  {per_summary * 1e3:8.3f} ms")
    share = along / per_flight
    print(
        f"  along-flight validity checks         {along * 1e3:8.3f} ms   ({100 * share:.1f} % of a flight, "
        f"which includes them; target < 20 %: {'met' if share < 0.2 else 'MISSED'})"
    )
    print(
        f"    the same, 6 m/s launch that warns  {along_leaving * 1e3:8.3f} ms   ({leaving_steps} steps, "
        "one warning built and filtered)"
    )
    landing_met = "met" if landing_error <= TARGET_LANDING_M else "MISSED"
    print(
        f"  landing error vs rtol 1e-10          {landing_error * 1e3:8.3f} mm   "
        f"(target <= {TARGET_LANDING_M * 1e3:.0f} mm: {landing_met})"
    )
    print(f"  distance / time aloft                {s['distance_m']:8.3f} m / {s['time_aloft_s']:.3f} s")
    print(
        f"  import ringwing                      {import_time:8.3f} s    "
        f"(target < {TARGET_IMPORT_S} s: {'met' if import_time < TARGET_IMPORT_S else 'MISSED'}; "
        f"bare interpreter {bare:.3f} s)"
    )
    print(
        f"  ringwing simulate --json (process)   {cli_time:8.3f} s    "
        f"(target < {TARGET_CLI_S} s: {'met' if cli_time < TARGET_CLI_S else 'MISSED'})"
    )
    if frispy is None:
        print("  FrisPy 2.0.2                         not installed (pip install frispy==2.0.2)")
    else:
        print(f"  FrisPy 2.0.2 throw (same run)        {frispy * 1e3:8.3f} ms")
        print(f"  ratio FrisPy / ringwing              {frispy / per_flight:8.1f} x")


if __name__ == "__main__":
    main()
