"""The torque flip: the centre of pressure crosses the centre of mass.

Launch 1's centre of pressure (from the leading edge) against time beside the fixed centre of
mass, with the angle of attack: where the two cross, the gyroscopic torque changes sign and the
ring's sideways drift turns from right to left (the paper's torque flip at 6.49 deg).
"""

import matplotlib.pyplot as plt

import ringwing as rw

ring = rw.Ring.preset("xzylo-painted")
launch = rw.Launch(speed=15.94, angle_deg=11.77, spin_hz=18.5, height=1.4)
flight = rw.simulate(ring, launch)
data = flight.data
flip = flight.summary()["torque_flips"][0]
print(f"torque flip at t = {flip['t_s']:.2f} s, angle of attack {flip['aoa_deg']:.2f} deg")

fig, (top, bottom) = plt.subplots(2, 1, sharex=True, figsize=(7, 5.5))
top.plot(data["t_s"], data["cop_m"] * 1e3, label="centre of pressure")
top.axhline(ring.com_from_leading_edge * 1e3, color="k", ls="--", label="centre of mass")
top.set_ylabel("from the leading edge [mm]")
top.legend()
bottom.plot(data["t_s"], data["aoa_deg"], color="C1")
bottom.set_ylabel("angle of attack [deg]")
bottom.set_xlabel("t [s]")
for axes in (top, bottom):
    axes.axvline(flip["t_s"], color="C3", lw=0.8)
top.set_title("Launch 1: the torque flips where the COP passes the COM")
fig.tight_layout()
plt.show()
