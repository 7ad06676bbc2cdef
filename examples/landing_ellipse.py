"""The Monte Carlo landing ellipse.

2,000 throws of the paper's launch 1 with the paper's uncertainties drawn from normal
distributions; the landing points and their 95 % ellipse.
"""

import matplotlib.pyplot as plt

import ringwing as rw
from ringwing import analysis

launch = rw.Launch(speed=15.94, angle_deg=11.77, spin_hz=18.5, height=1.4)
mc = analysis.monte_carlo("xzylo-painted", launch, n=2000, seed=1)
print(f"distance {mc.stats['distance_m']['mean']:.2f} m, sd {mc.stats['distance_m']['std']:.2f} m")
rw.plotting.plot_monte_carlo(mc)
plt.show()
