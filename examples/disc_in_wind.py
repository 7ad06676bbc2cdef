"""A disc thrown in wind.

An Ultrastar frisbee (Hummel's model) thrown at 14 m/s in still air, into a 4 m/s headwind, with
a 4 m/s tailwind and across a 4 m/s wind from the right: the ground tracks and heights.
"""

import matplotlib.pyplot as plt

import ringwing as rw

disc = rw.Disc.ultrastar()
launch = rw.Launch(speed=14.0, angle_deg=5.0, spin_hz=10.0, height=1.0, aoa_deg=5.0, roll_deg=-10.0)
winds = {
    "still air": None,
    "4 m/s headwind": rw.Wind.uniform(4.0, direction_deg=180.0),
    "4 m/s tailwind": rw.Wind.uniform(4.0, direction_deg=0.0),
    "4 m/s from the right": rw.Wind.uniform(4.0, direction_deg=90.0),
}
fig, (side, top) = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
for label, wind in winds.items():
    flight = rw.simulate(disc, launch, env=rw.Environment(wind=wind) if wind else None)
    data = flight.data
    summary = flight.summary()
    print(f"{label:22s} distance {summary['distance_m']:5.1f} m, drift {summary['drift_m']:+5.1f} m")
    side.plot(data["x_m"], data["z_m"], label=label)
    top.plot(data["x_m"], data["y_m"])
side.set_ylabel("height z [m]")
side.legend()
top.set_ylabel("drift y [m] (+ left)")
top.set_xlabel("downrange x [m]")
side.set_title("Ultrastar, 14 m/s, 5 deg, 10 Hz")
fig.tight_layout()
plt.show()
