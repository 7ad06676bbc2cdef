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
* shotshaper itself (imported from ``DIR``), with the same values and its wind;
* with ``--frispy``, FrisPy 2.0.2 (importable, e.g. on ``PYTHONPATH``) and ringwing beside it with
  the same inputs: FrisPy's one model, Hummel's linear coefficients
  (:meth:`ringwing.aero.DiscAero.hummel`), on the dd2's diameter and inertias, from the same
  velocity, disc normal and spin, in still air (FrisPy has no wind, and cannot fly a table);
and the errors of each against the measured end.  No number here saw a choice of ringwing's:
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


def throw_launch(values):
    """The Launch of shotshaper's launch values (its example's yaw as the heading, below)."""
    import ringwing as rw

    pitch, roll, nose, speed, omega, yaw, _ = values
    launch = rw.Launch.from_shotshaper(
        speed=speed, omega=omega, pitch=pitch, roll_angle=roll, nose_angle=nose,
        position=(0, 0, RELEASE_HEIGHT),
    )  # fmt: skip
    # shotshaper flies at yaw 0 and turns the track by the yaw afterwards (positive to the left
    # in its rotz): the same as a heading of yaw here; its wind blows along x in the turned frame
    return launch.with_changes(heading_deg=yaw)


def ringwing_landing(disc, values, wind_speed: float):
    import ringwing as rw

    launch = throw_launch(values)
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


def hummel_disc(disc):
    """The dd2's diameter, mass and inertias with Hummel's model: what FrisPy can be given."""
    from ringwing.aero.disc import DiscAero

    return disc.with_changes(aero=DiscAero.hummel(disc.diameter), name="dd2-hummel")


def frispy_landing(disc, values):
    """FrisPy's landing (disc centre at z = 0) from the launch's velocity, normal and spin, or a reason."""
    try:
        from frispy.disc import Disc as FrisPyDisc
    except ImportError as exc:
        return f"not run ({exc})"
    launch = throw_launch(values)
    velocity, normal = launch.velocity(), launch.axis(disc=True)
    # FrisPy's disc normal is the last row of its rotation matrix, (sin th, -sin ph cos th, cos ph cos th)
    theta = math.asin(max(-1.0, min(1.0, float(normal[0]))))
    phi = math.atan2(-float(normal[1]), float(normal[2]))
    omega = values[4]  # > 0: clockwise from above (a right-handed backhand), about -normal

    def ground(t, y):
        return y[2]

    ground.terminal = True
    ground.direction = -1
    frisbee = FrisPyDisc(
        x=0.0, y=0.0, z=RELEASE_HEIGHT, vx=float(velocity[0]), vy=float(velocity[1]), vz=float(velocity[2]),
        phi=phi, theta=theta, dgamma=-omega, area=math.pi * disc.diameter**2 / 4,
        I_xx=disc.transverse_inertia, I_zz=disc.spin_inertia, mass=disc.mass, air_density=1.204,
    )  # fmt: skip
    result = frisbee.compute_trajectory(flight_time=20.0, events=[ground], rtol=1e-8, atol=1e-10)[1]
    if not result.t_events[0].size:
        return "not run (no touchdown in 20 s)"
    return np.array(result.y_events[0][0][:2])


def ringwing_hummel_landing(disc, values):
    import ringwing as rw

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        flight = rw.simulate(disc, throw_launch(values))
    if flight.termination != "landed":
        return f"{flight.termination} at ({flight.states[-1, 0]:.1f}, {flight.states[-1, 1]:.1f}) m"
    summary = flight.summary()
    return np.array([summary["landing_x_m"], summary["landing_y_m"]])


def _shown(label: str, landing, end) -> str:
    if isinstance(landing, str):
        return f"{label} {landing}"
    return f"{label} ({landing[0]:6.1f}, {landing[1]:6.1f}) m, error {np.hypot(*(landing - end)):5.1f} m"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--shotshaper", required=True, type=Path, help="a checkout of shotshaper")
    parser.add_argument("--frispy", action="store_true", help="also FrisPy and ringwing with Hummel's model")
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
        if args.frispy:
            hummel = hummel_disc(disc)
            print(
                "  Hummel's model, still air: "
                + _shown("ringwing", ringwing_hummel_landing(hummel, values), end)
                + "; "
                + _shown("FrisPy", frispy_landing(hummel, values), end)
            )


if __name__ == "__main__":
    main()
