"""A drift map over spin and launch angle.

Where launch 1's ring lands sideways (positive: to the thrower's left) for every spin from 10 to
60 Hz and every launch angle from 4 to 20 deg: 1,071 flights of one batch.
"""

import matplotlib.pyplot as plt
import numpy as np

import ringwing as rw
from ringwing import analysis

spins = np.linspace(10.0, 60.0, 51)
angles = np.linspace(4.0, 20.0, 21)
spin_grid, angle_grid = np.meshgrid(spins, angles)
launch = rw.Launch(speed=15.94, angle_deg=11.77, spin_hz=18.5, height=1.4)
batch = analysis.simulate_many(
    "xzylo-painted", launch, values={"spin": spin_grid.ravel(), "angle": angle_grid.ravel()}
)
drift = batch.column("drift_m").reshape(angle_grid.shape)
print(f"{batch.n} flights; drift from {drift.min():.2f} to {drift.max():.2f} m")

fig, ax = plt.subplots(figsize=(7, 4.5))
limit = np.abs(drift).max()
mesh = ax.pcolormesh(spins, angles, drift, cmap="RdBu", vmin=-limit, vmax=limit, shading="auto")
ax.contour(spins, angles, drift, levels=[0.0], colors="k", linewidths=0.8)
fig.colorbar(mesh, label="drift at landing [m] (+ left)")
ax.set_xlabel("spin [Hz]")
ax.set_ylabel("launch angle [deg]")
ax.set_title("Sideways drift of the painted X-Zylo at 15.94 m/s")
fig.tight_layout()
plt.show()
