"""The launch-angle study.

Distance against launch angle for both turbulence models, each point with the paper's corridor,
and the optimum launch angle of the k-omega-SST model with its operating interval
(fig:LaunchAngle_ParameterAnalysis; the paper finds 6.5 +- 0.2 deg).
"""

import matplotlib.pyplot as plt

import ringwing as rw
from ringwing import analysis

studies = {model: analysis.launch_angle_study(model) for model in ("k-omega-sst", "transition-sst")}
# the study's own launch (the paper's fig:LaunchAngle_ParameterAnalysis): 16 m/s, 30 Hz
launch = rw.Launch(speed=16.0, angle_deg=10.0, spin_hz=30.0, height=1.4)
best = analysis.optimize("xzylo-painted", launch, param="angle", bounds=(0.0, 30.0))
print(f"optimum launch angle {best.to_dict()['best']:.1f} deg")
rw.plotting.plot_launch_angle_study(studies, optimum=best)
plt.show()
