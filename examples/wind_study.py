"""Distance in head- and tailwind.

Launch 1's distance against the wind along the throw, from a 2 m/s headwind to a 2 m/s
tailwind (a stronger headwind takes the air speed past the 18 m/s the tables were made for):
a uniform wind, and a logarithmic profile over open ground (roughness 0.03 m) with that speed
at 10 m. Launch values stay against the ground.
"""

import matplotlib.pyplot as plt
import numpy as np

import ringwing as rw

launch = rw.Launch(speed=15.94, angle_deg=11.77, spin_hz=18.5, height=1.4)
along = np.linspace(-2.0, 2.0, 21)  # m/s, positive: blowing downrange (a tailwind)


def distance(wind) -> float:
    return rw.simulate("xzylo-painted", launch, env=rw.Environment(wind=wind)).summary()["distance_m"]


def direction(speed: float) -> float:
    return 0.0 if speed >= 0 else 180.0


uniform = [distance(rw.Wind.uniform(abs(v), direction_deg=direction(v))) for v in along]
profile = [
    distance(
        rw.Wind.log_profile(abs(v), reference_height=10.0, roughness_length=0.03, direction_deg=direction(v))
    )
    for v in along
]
print(f"still air {uniform[10]:.1f} m; 2 m/s headwind {uniform[0]:.1f} m; 2 m/s tailwind {uniform[-1]:.1f} m")

fig, ax = plt.subplots(figsize=(7, 4))
ax.plot(along, uniform, "o-", label="uniform wind")
ax.plot(along, profile, "s-", label="log profile, speed at 10 m")
ax.set_xlabel("wind along the throw [m/s] (- headwind, + tailwind)")
ax.set_ylabel("distance [m]")
ax.set_title("Launch 1 in wind")
ax.legend()
fig.tight_layout()
plt.show()
