"""The fifteen panels of a flight.

Every quantity of fig:allResultPlots (a-o) for launch 1 with both turbulence models: position,
speed, angles, spin, forces, torques and the centre of pressure against time.
"""

import matplotlib.pyplot as plt

import ringwing as rw

launch = rw.Launch(speed=15.94, angle_deg=11.77, spin_hz=18.5, height=1.4)
flights = {
    model: rw.simulate("xzylo-painted", launch, aero=model) for model in ("k-omega-sst", "transition-sst")
}
rw.plotting.plot_all_results(flights, parabola=flights["k-omega-sst"].parabola())
plt.show()
