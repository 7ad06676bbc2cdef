"""The experiment side: measured launches (and, later, tracked footage)."""

from .launches import MeasuredLaunch, load_launches

__all__ = ["MeasuredLaunch", "load_launches"]
