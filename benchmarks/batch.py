"""Benchmark of the batch engine: 10,000 Monte Carlo flights of launch 1.

Run:  python benchmarks/batch.py   (``pip install frispy==2.0.2`` in the same
environment for the comparison with looping over FrisPy throws).

Prints
* flights per second of ``simulate_many`` for 10,000 draws of the paper's
  launch-1 uncertainties (second run, after compilation), on all cores;
* the largest landing difference between the batch and single ``simulate``
  calls of the same draws (the same compiled code: round-off), and between
  the batch (default rtol) and rtol = 1e-10 single-flight references, for
  200 of the draws;
* FrisPy 2.0.2's throws per second in a Python loop, and the ratio.
Target (issue "Uncertainty corridors ..."): >= 5,000 flights/s with every
landing within 1 cm of the single-flight reference.
"""

from __future__ import annotations

import math
import os
import statistics
import time

from _frispy import frispy_throw  # benchmarks/_frispy.py, beside this script

N_FLIGHTS = 10_000
N_CHECKED = 200
TARGET_RATE = 5000.0
TARGET_LANDING_M = 0.01


def frispy_rate(throws: int = 30) -> float | None:
    """FrisPy throws per second in a Python loop (None without frispy)."""
    throw = frispy_throw()
    if throw is None:
        return None
    throw()  # warm-up
    start = time.perf_counter()
    for _ in range(throws):
        throw()
    return throws / (time.perf_counter() - start)


def main() -> None:
    import numba

    import ringwing as rw
    from ringwing.analysis.parameters import nominal_values, paper_uncertainties
    from ringwing.analysis.uncertainty import draw

    ring = rw.Ring.preset("xzylo-painted")
    launch = rw.Launch(speed=15.94, angle_deg=11.77, spin_hz=18.5, height=1.40)
    env = rw.Environment()
    values = draw(nominal_values(ring, launch, env), paper_uncertainties("k-omega-sst"), N_FLIGHTS, seed=1)

    start = time.perf_counter()
    rw.analysis.simulate_many(ring, launch, values={k: v[:50] for k, v in values.items()}, progress=False)
    compile_s = time.perf_counter() - start
    rates = []
    for _ in range(3):
        start = time.perf_counter()
        batch = rw.analysis.simulate_many(ring, launch, values=values, progress=False)
        rates.append(N_FLIGHTS / (time.perf_counter() - start))
    rate = statistics.median(rates)

    same = 0.0
    reference = 0.0
    for i in range(0, N_FLIGHTS, N_FLIGHTS // N_CHECKED):
        body = ring.with_changes(
            mass=values["mass"][i], com_from_leading_edge=values["com"][i], thickness=values["thickness"][i]
        )
        shot = launch.with_changes(
            speed=values["speed"][i],
            angle_deg=values["angle"][i],
            spin_hz=values["spin"][i],
            height=values["height"][i],
        )
        air = rw.Environment(gravity=values["gravity"][i])
        scales = {k: values[k][i] for k in ("cl", "cd", "cop", "shear")}
        single = rw.simulate(body, shot, env=air, scales=scales).summary()
        exact = rw.simulate(body, shot, env=air, scales=scales, rtol=1e-10, max_step=0.01).summary()
        bx, by = batch.column("landing_x_m")[i], batch.column("landing_y_m")[i]
        same = max(same, math.hypot(bx - single["landing_x_m"], by - single["landing_y_m"]))
        reference = max(reference, math.hypot(bx - exact["landing_x_m"], by - exact["landing_y_m"]))

    frispy = frispy_rate()
    print(f"ringwing batch benchmark: {N_FLIGHTS} Monte Carlo flights of launch 1 (paper's uncertainties)")
    threads = f"numba threads: {numba.get_num_threads()}, layer: {numba.threading_layer()}"
    print(f"  cores: {os.cpu_count()}, {threads}")
    print(f"  first call (compile or cache load)        {compile_s:8.2f} s")
    met = "met" if rate >= TARGET_RATE else "MISSED"
    print(f"  flights per second (median of 3)          {rate:8.0f}    (target >= {TARGET_RATE:.0f}: {met})")
    print(f"  landed                                    {int(batch.landed.sum()):8d} of {N_FLIGHTS}")
    print(f"  landing: batch vs single simulate()       {same * 1e3:8.4f} mm  (max over {N_CHECKED} draws)")
    met = "met" if reference <= TARGET_LANDING_M else "MISSED"
    print(
        f"  landing: batch vs rtol 1e-10 reference    {reference * 1e3:8.4f} mm  "
        f"(target <= {TARGET_LANDING_M * 1e3:.0f} mm: {met})"
    )
    if frispy is None:
        print("  FrisPy 2.0.2                              not installed (pip install frispy==2.0.2)")
    else:
        print(f"  FrisPy 2.0.2 throws per second (loop)     {frispy:8.1f}")
        print(f"  ratio ringwing batch / FrisPy loop        {rate / frispy:8.0f} x")


if __name__ == "__main__":
    main()
