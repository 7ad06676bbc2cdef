"""The uncertainty corridor of one launch.

The paper's corridor around launch 1: every uncertain input moved by its uncertainty in turn,
the bounding box of the 25 flights, over height, sideways drift, angle of attack and speed.
"""

import matplotlib.pyplot as plt

import ringwing as rw
from ringwing import analysis

launch = rw.Launch(speed=15.94, angle_deg=11.77, spin_hz=18.5, height=1.4)
band = analysis.corridor("xzylo-painted", launch)
nominal, lower, upper = band.summary["distance_m"]
print(f"distance {nominal:.1f} m, corridor {lower:.1f} to {upper:.1f} m")
rw.plotting.plot_corridor(band, measured={"distance_m": 38.9, "time_aloft_s": 4.33})
plt.show()
