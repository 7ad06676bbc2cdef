"""Figures of finished flights and studies (matplotlib, imported lazily). Nothing here simulates.

The paper's figure set, each a function that takes results and returns a
:class:`matplotlib.figure.Figure` (docs/figures.md lists them beside the
paper's figures; ``ringwing figures`` writes them all for launch 1):

* :func:`plot_trajectory_3d`: the 3-D trajectory with its corridor (fig:TrajGUI);
* :func:`plot_all_results`: the fifteen panels a-o (fig:allResultPlots);
* :func:`plot_aero_coefficients`: CL, CD and COP against the angle of attack (fig:results);
* :func:`plot_launch_angle_study`: distance against launch angle (fig:LaunchAngle_ParameterAnalysis);
* :func:`plot_initial_aoa_study`: a family of initial angles of attack (fig:HumanInducedLaunch);
* :func:`plot_drift`: sideways drift and torque flips (fig:AoAComparison_xy, fig:ComparisonColorDrift);
* :func:`plot_monte_carlo`: the landing scatter with its ellipse;
* :func:`plot_sensitivity`: the Sobol indices.

Observed data enter as :class:`Observed` (launch-frame columns with their
uncertainties, made from :mod:`ringwing.experiment` output).
"""

from ..experiment.observed import OBSERVED_COLUMNS, Observed
from .aero import plot_aero_coefficients
from .figures import figure_formats, plot_trajectories, save_figure
from .panels import ALL_RESULT_PANELS, plot_all_results
from .studies import (
    plot_corridor,
    plot_initial_aoa_study,
    plot_launch_angle_study,
    plot_monte_carlo,
    plot_sensitivity,
)
from .trajectory import plot_drift, plot_trajectory_3d

__all__ = [
    "ALL_RESULT_PANELS",
    "OBSERVED_COLUMNS",
    "Observed",
    "figure_formats",
    "plot_aero_coefficients",
    "plot_all_results",
    "plot_corridor",
    "plot_drift",
    "plot_initial_aoa_study",
    "plot_launch_angle_study",
    "plot_monte_carlo",
    "plot_sensitivity",
    "plot_trajectories",
    "plot_trajectory_3d",
    "save_figure",
]
