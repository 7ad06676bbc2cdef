"""The 3-D trajectory with its corridor.

Launch 1 in three dimensions with the corridors of both turbulence models (fig:TrajGUI's view).
"""

import matplotlib.pyplot as plt

import ringwing as rw
from ringwing import analysis

launch = rw.Launch(speed=15.94, angle_deg=11.77, spin_hz=18.5, height=1.4)
corridors = {
    model: analysis.corridor("xzylo-painted", launch, model) for model in ("k-omega-sst", "transition-sst")
}
rw.plotting.plot_trajectory_3d(corridors)
plt.show()
