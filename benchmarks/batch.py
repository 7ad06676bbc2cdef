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
* FrisPy 2.0.2's throws per second in a Python loop, and the ratio;
* member kernels: 10,000 flights of launch 1 with K = 1, 64 and 10,000
  members of a fake aero family (drag factors, one ``stacked_kernels`` call
  per chunk, as a real family), flights per second, time, the ratio against
  K = 1 in the same process, the time the family spent building members and
  the bytes per member.
Target (issue "Uncertainty corridors ..."): >= 5,000 flights/s with every
landing within 1 cm of the single-flight reference.
"""

from __future__ import annotations

import math
import os
import statistics
import time

import numpy as np

from _frispy import frispy_throw  # benchmarks/_frispy.py, beside this script

N_FLIGHTS = 10_000
N_CHECKED = 200
TARGET_RATE = 5000.0
TARGET_LANDING_M = 0.01
#: Members of the aero family compared (flights of launch 1 go round-robin over them).
MEMBER_COUNTS = (1, 64, 10_000)


class DragFamily:
    """A fake aero family: member ``k`` is one kernel with ``cd_coef`` times ``cd_factor[k]``.

    As cheap to build as a family can be, so that the figures show the engine's
    cost of members (routing, checking, digests, per-flight slices); it
    records the time and the largest number of members of its calls.
    """

    def __init__(self, kernel):
        from ringwing.analysis.parameters import FamilyParameter

        self.kernel = kernel
        self.parameters = {"cd_factor": FamilyParameter(1.0, 0.9, 1.1, "x", "drag coefficient factor")}
        self.build_s = 0.0
        self.largest = 0

    def stacked_kernels(self, values):
        from ringwing.core.members import single

        start = time.perf_counter()
        factor = np.asarray(values["cd_factor"], float)
        one = single(self.kernel)
        k = factor.size
        stacked = one._replace(
            cl_coef=np.repeat(one.cl_coef, k, axis=0),
            cd_coef=one.cd_coef * factor[:, None, None],
            cop_coef=np.repeat(one.cop_coef, k, axis=0),
            spin_poly=np.repeat(one.spin_poly, k, axis=0),
            scalars=np.repeat(one.scalars, k, axis=0),
            cm_coef=np.repeat(one.cm_coef, k, axis=0),  # the moment curve of every member (none)
        )
        self.build_s += time.perf_counter() - start
        self.largest = max(self.largest, k)
        return stacked


def member_rates(ring, launch) -> list[dict]:
    """Flights per second of N_FLIGHTS flights of ``launch`` over K members, for K in MEMBER_COUNTS."""
    import ringwing as rw
    from ringwing.flight import KernelModel

    kernel = rw.aero.get_model("k-omega-sst").kernel()
    rows = []
    for k in MEMBER_COUNTS:
        family = DragFamily(kernel)
        model = KernelModel(kernel, "k-omega-sst-drag-family", family=family)
        factors = np.linspace(0.99, 1.01, k) if k > 1 else np.ones(1)
        values = {"cd_factor": factors[np.arange(N_FLIGHTS) % k]}
        times = []
        for _ in range(3):
            family.build_s = 0.0
            start = time.perf_counter()
            batch = rw.analysis.simulate_many(ring, launch, model, values=values, progress=False)
            times.append(time.perf_counter() - start)
        assert batch.study["members"]["n"] == k
        elapsed = statistics.median(times)
        member_bytes = family.stacked_kernels({"cd_factor": np.ones(1)}).member_nbytes
        rows.append(
            {"k": k, "time_s": elapsed, "rate": N_FLIGHTS / elapsed, "build_s": family.build_s,
             "largest": family.largest, "member_bytes": member_bytes}
        )  # fmt: skip
    return rows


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

    members = member_rates(ring, launch)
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
    print(f"member kernels: {N_FLIGHTS} flights of launch 1, K members of a fake drag family (median of 3)")
    print("        K   time [s]  flights/s  vs K=1   building [s]  largest build  bytes/member")
    base = members[0]["rate"]
    for row in members:
        print(
            f"  {row['k']:7d}   {row['time_s']:8.2f}   {row['rate']:8.0f}   {row['rate'] / base:5.2f}"
            f"   {row['build_s']:12.3f}   {row['largest']:12d}   {row['member_bytes']:11d}"
        )


if __name__ == "__main__":
    main()
