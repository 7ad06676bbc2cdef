"""Sobol sensitivity indices.

Which uncertain input drives the distance, the time aloft and the drift of launch 1: first-order
and total Sobol indices (SALib's Saltelli sampling, 64 base samples; ``pip install
'ringwing[sensitivity]'``).
"""

import matplotlib.pyplot as plt

import ringwing as rw
from ringwing import analysis

launch = rw.Launch(speed=15.94, angle_deg=11.77, spin_hz=18.5, height=1.4)
result = analysis.sobol_indices("xzylo-painted", launch, n_base=64, seed=0)
for output in ("distance_m", "time_aloft_s", "drift_m"):
    print(f"{output}: most sensitive to {result.most_sensitive(output)}")
rw.plotting.plot_sensitivity(result)
plt.show()
