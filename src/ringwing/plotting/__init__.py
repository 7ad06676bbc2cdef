"""Figures of finished flights (matplotlib, imported lazily). Nothing here simulates."""

from .figures import plot_all_results, plot_trajectories

__all__ = ["plot_all_results", "plot_trajectories"]
