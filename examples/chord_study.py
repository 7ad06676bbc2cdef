"""A geometry study with the ring solver.

Distance and time aloft of launch 1 against the ring's chord, 30 to 90 mm, each geometry's
lift, drag and centre of pressure solved by the vortex-lattice solver (``aero="solver"``) and
the body (mass, inertia, centre of mass) scaled with it; each point with the paper's corridor.
"""

import matplotlib.pyplot as plt
import numpy as np

import ringwing as rw
from ringwing import analysis

launch = rw.Launch(speed=15.94, angle_deg=11.77, spin_hz=18.5, height=1.4)
chords = np.linspace(0.03, 0.09, 13)
study = analysis.sweep("xzylo-painted", launch, aero="solver", param="chord", values=chords, body="scaled")
table = study.table
print(table[["chord", "distance_m", "time_aloft_s"]].round(3).to_string(index=False))

fig, ax = plt.subplots(figsize=(7, 4))
ax.plot(table["chord"] * 1e3, table["distance_m"], "o-", label="nominal")
ax.fill_between(
    table["chord"] * 1e3, table["distance_lo_m"], table["distance_hi_m"], alpha=0.25, label="corridor"
)
ax.set_xlabel("chord [mm]")
ax.set_ylabel("distance [m]")
ax.set_title("Launch 1 with rings of other chords (vortex-lattice solver)")
ax.legend()
fig.tight_layout()
plt.show()
