"""The experiment side: measured launches, tracked footage, corrections, errors and launch values.

Reading observations (:mod:`.tracker`, :mod:`.tables`): Tracker's ``.trk`` projects and ``.trz``
zips as Tracker shows them, its exported tables and plain CSV tracks, all as :class:`Track`.
Placing them (:mod:`.observation`): :class:`Camera` (presets of the paper's cameras with the
tab:ErrorRatesR rates), :class:`Calibration`, :class:`Observation`.  Corrections
(:mod:`.corrections`), the synthetic camera (:mod:`.camera_model`), the error model
(:mod:`.error_model`), derivatives (:mod:`.derivatives`), launch values (:mod:`.launch_values`)
and their combination (:mod:`.combine`).  Theory against experiment (:mod:`.compare`,
:mod:`.flips`, :mod:`.compare_launches`), fits of the model to observed throws (:mod:`.throws`,
:mod:`.fit`, :mod:`.trajectory_fit`) and the calibration on the paper's launch tables
(:mod:`.calibration`, not imported here: ``python -m ringwing.experiment.calibration`` runs it), and
the predictive distribution of a launch with its cross-validation (:func:`predict`,
:func:`cross_validate`; :mod:`.predictive`, :mod:`.crossval`).
See docs/experiment.md.

Only numpy and the standard library load with this package; pandas and scipy load on use.
"""

from typing import TYPE_CHECKING

from .camera_model import Footage, film
from .combine import Combined, combine
from .compare import Comparison, compare
from .compare_launches import compare_launches
from .corrections import (
    CoupledCorrection,
    close_up_depth_offset,
    close_up_velocity_factor,
    correct_observation,
    coupled_correction,
    intercept_correction,
    intercept_projection,
    side_switch_offset,
)
from .derivatives import savgol_derivative
from .error_model import observation_uncertainty, position_uncertainty
from .fit import FitParameter, FitResult
from .flips import observed_torque_flips
from .launch_values import LaunchValue, first_frames_value, launch_values, rotation_frequency
from .launches import MeasuredLaunch, load_launches
from .observation import Calibration, Camera, ErrorRates, Observation, camera_presets
from .observed import OBSERVED_COLUMNS, Observed
from .tables import read_csv_track, read_tracker_table, read_tracks, write_track_csv
from .throws import Channel, Throw, channels_from_observation, channels_from_table, synthetic_throw
from .track import Track
from .tracker import CoordSystem, TrackerProject, read_trk, read_trz, write_trk
from .trajectory_fit import TrajectoryFit, fit_throws

#: Loaded on first use (they import :mod:`.calibration`, which ``python -m`` runs as a script).
_LAZY = {"predict": "predict_launch", "Prediction": "predictive", "cross_validate": "crossval"}

if TYPE_CHECKING:  # the lazy names as static tools (type checkers, the API reference) see them
    from .crossval import cross_validate as cross_validate
    from .predict_launch import predict as predict
    from .predictive import Prediction as Prediction


def __getattr__(name):
    if name in _LAZY:
        from importlib import import_module

        return getattr(import_module(f".{_LAZY[name]}", __name__), name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


__all__ = [
    "OBSERVED_COLUMNS",
    "Calibration",
    "Camera",
    "Channel",
    "Combined",
    "Comparison",
    "CoordSystem",
    "CoupledCorrection",
    "ErrorRates",
    "FitParameter",
    "FitResult",
    "Footage",
    "LaunchValue",
    "MeasuredLaunch",
    "Observation",
    "Observed",
    "Prediction",
    "Throw",
    "Track",
    "TrackerProject",
    "TrajectoryFit",
    "camera_presets",
    "channels_from_observation",
    "channels_from_table",
    "close_up_depth_offset",
    "close_up_velocity_factor",
    "combine",
    "compare",
    "compare_launches",
    "correct_observation",
    "coupled_correction",
    "cross_validate",
    "film",
    "first_frames_value",
    "fit_throws",
    "intercept_correction",
    "intercept_projection",
    "launch_values",
    "load_launches",
    "observation_uncertainty",
    "observed_torque_flips",
    "position_uncertainty",
    "predict",
    "read_csv_track",
    "read_tracker_table",
    "read_tracks",
    "read_trk",
    "read_trz",
    "rotation_frequency",
    "savgol_derivative",
    "side_switch_offset",
    "synthetic_throw",
    "write_track_csv",
    "write_trk",
]
