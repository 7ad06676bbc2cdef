"""Benchmark of the full rigid body against the gyroscopic model (issue 18: "at most 3x").

Run:  python benchmarks/rigid.py

Prints the median time of one flight with its summary (a resolved :class:`ringwing.Scenario`, so
the compiled flight alone), its steps, and the ratio of the rigid body's time to the gyroscopic
model's for the same launch, all measured in this process:
* the paper's launch 1 (painted X-Zylo, k-omega-SST, rk45);
* launch 1 thrown by hand with a 300 deg/s wobble (rigid only; the ratio is to launch 1's
  gyroscopic flight);
* FrisPy's default disc throw with Hummel's model (Ultrastar, 14 m/s, 5 deg, 10 Hz);
* launch 1 with the rigid body at ``rtol = 1e-5`` (its landing then lies 0.06 mm from the
  rtol = 1e-11 landing, where the default's lies 0.003 mm away: docs/physics.md, 'Cost'), against
  the gyroscopic model at its default.
"""

from __future__ import annotations

import warnings

from _timing import per_flight  # benchmarks/_timing.py, beside this script


def main() -> None:
    import ringwing as rw

    launch1 = rw.Launch(speed=15.94, angle_deg=11.77, spin_hz=18.5)
    frisbee = rw.Launch(speed=14.0, angle_deg=5.0, spin_hz=10.0, height=1.0, aoa_deg=5.0)
    cases = {
        "launch 1, X-Zylo": ("xzylo-painted", launch1, launch1, {}),
        "launch 1 with a 300 deg/s wobble": (
            "xzylo-painted", launch1, launch1.with_changes(aoa_rate_deg_s=300.0), {}
        ),
        "disc: Ultrastar, Hummel": (rw.Disc.ultrastar(), frisbee, frisbee, {}),
        "launch 1, rigid at rtol 1e-5": ("xzylo-painted", launch1, launch1, {"rtol": 1e-5}),
    }  # fmt: skip
    print(f"{'case':36s} {'gyroscopic':>12s} {'rigid':>12s} {'steps':>11s} {'ratio':>6s}")
    worst = 0.0
    for name, (body, gyro_launch, rigid_launch, rigid_options) in cases.items():
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            gyro = rw.Scenario.resolve(body, gyro_launch)
            rigid = rw.Scenario.resolve(body, rigid_launch, dynamics="rigid", **rigid_options)
            steps = (len(rw.simulate(gyro).t), len(rw.simulate(rigid).t))
            # alternate the two, so that a change of the machine's load falls on both
            times = {"gyro": [], "rigid": []}
            for _ in range(3):
                times["gyro"].append(per_flight(gyro, repeats=5))
                times["rigid"].append(per_flight(rigid, repeats=5))
        t_gyro, t_rigid = min(times["gyro"]), min(times["rigid"])
        ratio = t_rigid / t_gyro
        worst = max(worst, ratio)
        times_ms = f"{t_gyro * 1e3:9.3f} ms {t_rigid * 1e3:9.3f} ms"
        print(f"{name:36s} {times_ms} {steps[0]:5d}/{steps[1]:<5d} {ratio:6.2f}")
    print(f"largest ratio rigid / gyroscopic: {worst:.2f} (target <= 3)")


if __name__ == "__main__":
    main()
