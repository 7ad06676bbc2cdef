"""One launch, every aerodynamic model.

Launch 1 flown with the two CFD table reconstructions, the three analytic ring-wing theories
(Ribner/Pivko, Weissinger, Tarr) and no aerodynamics at all, beside the measured distance.
"""

import matplotlib.pyplot as plt

import ringwing as rw

launch = rw.Launch(speed=15.94, angle_deg=11.77, spin_hz=18.5, height=1.4)
models = ("k-omega-sst", "transition-sst", "ribner-pivko", "weissinger", "tarr")
flights = {model: rw.simulate("xzylo-painted", launch, aero=model) for model in models}
for model, flight in flights.items():
    print(f"{model:15s} {flight.summary()['distance_m']:5.1f} m")
rw.plotting.plot_trajectories(
    flights, measured={"distance_m": 38.9, "time_aloft_s": 4.33}, title="Launch 1, five models"
)
plt.show()
