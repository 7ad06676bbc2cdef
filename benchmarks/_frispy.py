"""The FrisPy 2.0.2 reference throw the benchmarks compare with (not a ringwing dependency)."""

from __future__ import annotations

import math


def frispy_throw():
    """A function that computes FrisPy's 20 m/s throw with a ground event, or None without frispy.

    ``Disc(vx=20, theta=-10 deg, dgamma=75)``, integrated until the disc reaches z = 0.
    """
    try:
        from frispy.disc import Disc
    except ImportError:
        return None

    def ground(t, y):
        return y[2]

    ground.terminal = True
    ground.direction = -1

    def throw():
        Disc(vx=20.0, theta=math.radians(-10.0), dgamma=75.0).compute_trajectory(
            flight_time=10.0, events=[ground]
        )

    return throw
