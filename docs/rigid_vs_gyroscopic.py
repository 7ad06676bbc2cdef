"""Where the full rigid body and the paper's gyroscopic model agree, and where they part (issue 18, item 3).

Run:  python docs/rigid_vs_gyroscopic.py

Prints, for each throw, the landing of both models (distance, drift, time aloft), the gap
between the landings and the largest angle between the angular momentum and the axis in the
rigid flight, beside the steady precession's ``I_t |M| / |L|^2`` (docs/physics.md, 'The full
rigid body'):
* the paper's launch 1 (painted X-Zylo, k-omega-SST) at 0.5, 1, 2 and 4 times its 18.5 Hz;
* launch 1 thrown by hand with a wobble of 100, 300 and 1000 deg/s (rigid only);
* FrisPy's default Ultrastar throw (14 m/s, 10 deg, 5 deg angle of attack) at 2 to 20 Hz.
No measured number enters: these are model-to-model comparisons.
"""

from __future__ import annotations

import math
import warnings

import numpy as np


def _landing(flight) -> tuple:
    s = flight.summary()
    if flight.termination != "landed":
        return flight.termination, None, None, s.get("time_aloft_s")
    return "landed", s["distance_m"], s["drift_m"], s["time_aloft_s"]


def _steady_angle_deg(flight, transverse_inertia) -> float:
    from ringwing.core import layout as lay

    torque = flight.diagnostics[:, lay.D_TORQUE]
    momentum = np.linalg.norm(flight.states[:, lay.LX : lay.LZ + 1], axis=1)
    return math.degrees(float(np.nanmax(transverse_inertia * torque / momentum**2)))


def _row(label, gyro, rigid, transverse_inertia) -> str:
    g, r = _landing(gyro) if gyro is not None else None, _landing(rigid)

    def where(result):
        if result is None:
            return f"{'-':>24s}"
        end, distance, drift, _ = result
        return f"{end:>24s}" if distance is None else f"{distance:9.3f} m {drift:8.3f} m   "

    gap = ""
    if g is not None and g[1] is not None and r[1] is not None:
        gap = f"{math.hypot(r[1] - g[1], r[2] - g[2]) * 100:8.2f} cm"
    nutation = f"{rigid.nutation_deg.max():7.3f} deg ({_steady_angle_deg(rigid, transverse_inertia):6.3f})"
    return f"{label:34s} {where(g)} {where(r)} {gap:>11s}  {nutation}"


def main() -> None:
    import ringwing as rw

    warnings.simplefilter("ignore")  # 74 Hz is beyond the spin corrections' data: both models alike
    ring = rw.Ring.preset("xzylo-painted")
    disc = rw.Disc.ultrastar()
    launch1 = rw.Launch(speed=15.94, angle_deg=11.77, spin_hz=18.5)
    print(f"{'throw':34s} {'gyroscopic: distance, drift':>24s} {'rigid: distance, drift':>24s} "
          f"{'gap':>11s}  max angle(L, axis) (I_t|M|/|L|^2)")  # fmt: skip
    for factor in (0.5, 1.0, 2.0, 4.0):
        launch = launch1.with_changes(spin_hz=18.5 * factor)
        print(_row(
            f"launch 1 at {launch.spin_hz:g} Hz", rw.simulate(ring, launch),
            rw.simulate(ring, launch, dynamics="rigid"), ring.transverse_inertia,
        ))  # fmt: skip
    for rate in (100.0, 300.0, 1000.0):
        launch = launch1.with_changes(aoa_rate_deg_s=rate)
        print(_row(
            f"launch 1, wobble {rate:g} deg/s", rw.simulate(ring, launch1),
            rw.simulate(ring, launch, dynamics="rigid"), ring.transverse_inertia,
        ))  # fmt: skip
    for spin in (2.0, 3.0, 5.0, 10.0, 20.0):
        launch = rw.Launch(speed=14.0, angle_deg=10.0, spin_hz=spin, height=1.5, aoa_deg=5.0)
        print(_row(
            f"Ultrastar at {spin:g} Hz", rw.simulate(disc, launch),
            rw.simulate(disc, launch, dynamics="rigid"), disc.transverse_inertia,
        ))  # fmt: skip


if __name__ == "__main__":
    main()
