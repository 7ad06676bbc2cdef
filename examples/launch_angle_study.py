"""The launch-angle study.

Distance against launch angle for the paper's launch 1, with the optimum
(fig:LaunchAngle_ParameterAnalysis).
"""

import matplotlib.pyplot as plt

import ringwing as rw

study = rw.analysis.launch_angle_study()
rw.plotting.plot_launch_angle_study(study)
plt.show()
