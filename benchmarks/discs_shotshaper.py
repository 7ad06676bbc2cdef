"""Measured disc-golf throws against ringwing and shotshaper (issue 18, item 5).

Run:  python benchmarks/discs_shotshaper.py --shotshaper DIR

``DIR`` is a checkout of shotshaper (https://github.com/kegiljarhus/shotshaper, GPL-3.0, so not
shipped here).  Its ``data/throw1``, ``throw6`` and ``throw15`` are Tracker exports of measured
throws of a distance driver (shotshaper's ``dd2`` disc; tab-separated ``t x y v``, with one row
whose cells are separated by a space as well), and its example
``examples/disc_experimental_trajectory_comparison.py`` lists each throw's launch values
(pitch, roll, nose, speed, spin, yaw) and a 4.8 m/s wind along x.

Prints, per throw, the measured end of the track and its horizontal length, and the landing of
* ringwing, flying ``rw.Disc.from_shotshaper(dd2.yaml)`` from ``rw.Launch.from_shotshaper`` with
  the same values, in still air and in the wind (a logarithmic profile through 4.8 m/s at 1.5 m
  over z0 = 0.1 m, shotshaper's ``environment.wind_abl`` numbers; its law is ``ln((z + z0)/z0)``
  where ours is ``ln(z/z0)``);
* shotshaper itself (imported from ``DIR``), with the same values and its wind,
and the errors of both against the measured end.  No number here saw a choice of ringwing's:
the launch values and the disc are shotshaper's, and nothing was fitted (all three throws are
held out).
"""

from __future__ import annotations

import argparse
import math
import sys
import warnings
from pathlib import Path

import numpy as np

#: shotshaper's example: pitch, roll, nose (deg), speed (m/s), spin (rad/s), yaw (deg), wind (m/s).
THROWS = {
    1: (15.5, 21.8, 0.0, 24.7, 138.0, -31.6, 4.8),
    6: (12.3, 14.7, 0.8, 24.2, 128.5, -9.60, 4.8),
    15: (5.20, -0.70, 0.0, 24.5, 147.7, 8.00, 4.8),
}
RELEASE_HEIGHT = 1.5  # m, as in shotshaper's example


def measured(path: Path) -> np.ndarray:
    """The track ``t, x, y, v`` (Tracker's text export: mixed tabs and spaces, read as numpy does)."""
    return np.loadtxt(path, skiprows=2)


def ringwing_landing(disc, values, wind_speed: float):
    import ringwing as rw

    pitch, roll, nose, speed, omega, yaw, _ = values
    launch = rw.Launch.from_shotshaper(
        speed=speed,
        omega=omega,
        pitch=pitch,
        roll_angle=roll,
        nose_angle=nose,
        position=(0, 0, RELEASE_HEIGHT),
    )
    # shotshaper flies at yaw 0 and turns the track by the yaw afterwards (positive to the left
    # in its rotz): the same as a heading of yaw here; its wind blows along x in the turned frame
    launch = launch.with_changes(heading_deg=yaw)
    wind = rw.Wind.log_profile(wind_speed, RELEASE_HEIGHT, 0.1, 0.0) if wind_speed else rw.Wind()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        summary = rw.simulate(disc, launch, env=rw.Environment(wind=wind)).summary()
    return np.array([summary["landing_x_m"], summary["landing_y_m"]])


def shotshaper_landing(directory: Path, values, wind_speed: float):
    sys.path.insert(0, str(directory))
    try:
        import shotshaper.environment as env
        from shotshaper.projectile import DiscGolfDisc
    except ImportError as exc:  # its own dependencies (matplotlib, pyyaml) are ringwing's too
        return f"not run ({exc})"
    finally:
        sys.path.pop(0)
    pitch, roll, nose, speed, omega, yaw, _ = values
    env.Uref = wind_speed
    beta = math.radians(-yaw)  # its example: the wind turned by -yaw, the track by yaw
    env.winddir = np.array([math.cos(beta), math.sin(beta), 0.0])
    shot = DiscGolfDisc("dd2").shoot(
        speed=speed, omega=omega, pitch=pitch, position=np.array((0, 0, RELEASE_HEIGHT)), nose_angle=nose,
        roll_angle=roll,
    )  # fmt: skip
    x, y = shot.position[0, -1], shot.position[1, -1]
    c, s = math.cos(math.radians(yaw)), math.sin(math.radians(yaw))
    return np.array([c * x - s * y, s * x + c * y])


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--shotshaper", required=True, type=Path, help="a checkout of shotshaper")
    args = parser.parse_args()
    import ringwing as rw

    disc = rw.Disc.from_shotshaper(args.shotshaper / "shotshaper" / "discs" / "dd2.yaml", mass=0.175)
    print("measured disc-golf throws (shotshaper's data) against ringwing and shotshaper, dd2, 175 g")
    for throw, values in THROWS.items():
        track = measured(args.shotshaper / "data" / f"throw{throw}")
        end = track[-1, 1:3]
        print(
            f"throw {throw}: measured end ({end[0]:.1f}, {end[1]:.1f}) m, "
            f"{np.hypot(*end):.1f} m from the origin"
        )
        for label, wind in (("still air", 0.0), (f"wind {values[6]:g} m/s", values[6])):
            ours = ringwing_landing(disc, values, wind)
            error = np.hypot(*(ours - end))
            line = f"  ringwing, {label:13s} ({ours[0]:6.1f}, {ours[1]:6.1f}) m, error {error:5.1f} m"
            theirs = shotshaper_landing(args.shotshaper, values, wind)
            if isinstance(theirs, str):
                line += f"; shotshaper {theirs}"
            else:
                error = np.hypot(*(theirs - end))
                line += f"; shotshaper ({theirs[0]:6.1f}, {theirs[1]:6.1f}) m, error {error:5.1f} m"
            print(line)


if __name__ == "__main__":
    main()
