"""Observed throws for a fit: coordinates over time with their one-sigma errors.

A :class:`Throw` is one flight as observed: one :class:`Channel` per observed coordinate (the x and
z of a camera filming the xz-plane, the y of one filming the yz-plane...) and the launch values a
fit starts from.  A channel is either

* as a camera saw it (:func:`channels_from_observation`: the raw plane data of an
  :class:`~ringwing.experiment.Observation`): the fit projects the model's 3-D position through
  that camera onto its plane of measurement (eq:x_correction's pinhole geometry, the one
  :func:`~ringwing.experiment.camera_model.film` films with), so one camera suffices and no
  correction is needed; its sigma is eq:ErrorPosition without the drift term, which is the
  uncertainty of a depth correction that the projection makes exactly (given the camera's
  position and distance); or
* triangulated by two cameras (:class:`PointChannel`: 3-D points with a full covariance each,
  :mod:`ringwing.experiment.camera`), compared with the model in 3-D; or
* corrected into the launch frame (:func:`channels_from_table`: a coupled correction, or any
  table of ``t_s``, ``x_m``... with ``sigma_x_m``...), compared with the model directly.

:func:`synthetic_throw` makes the synthetic observations of the tests and benchmarks: simulate,
film, and add Gaussian noise of the error model's sigma.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .observation import Camera, Observation

AXES = ("x", "y", "z")
#: Smallest one-sigma uncertainty of an observed coordinate, m (see :class:`Channel`).
MIN_SIGMA_M = 1e-9
#: Largest observed coordinate, m: 1000 km from the launch.
MAX_VALUE_M = 1e6


@dataclass(frozen=True)
class Channel:
    """One observed coordinate of a throw.

    Attributes
    ----------
    axis : {"x", "y", "z"}
        The launch-frame axis (for a camera channel: an axis of its plane).
    t_s : ndarray
        Times since launch on the observation's clock (a fitted ``t0`` shifts the model), s,
        non-decreasing.
    value_m, sigma_m : ndarray
        Observed coordinate and its one-sigma uncertainty (> 0), m.
    camera : Camera, optional
        The camera whose plane the values lie in as seen (uncorrected); None for launch-frame values.
    label : str
    """

    axis: str
    t_s: np.ndarray
    value_m: np.ndarray
    sigma_m: np.ndarray
    camera: Camera | None = None
    label: str = ""

    def __post_init__(self):
        where = f"channel {self.label or self.axis!r}"
        if self.axis not in AXES:
            raise ValueError(f"{where}: axis {self.axis!r} is not allowed; choose x, y or z")
        arrays = {}
        for name in ("t_s", "value_m", "sigma_m"):
            try:
                arrays[name] = np.array(getattr(self, name), dtype=float).reshape(-1)
            except (TypeError, ValueError):
                raise ValueError(f"{where}: {name} must be numbers") from None
        t = arrays["t_s"]
        if arrays["sigma_m"].size == 1:  # one sigma for every value
            arrays["sigma_m"] = np.full(t.shape, arrays["sigma_m"][0])
        if t.size == 0 or arrays["value_m"].size != t.size or arrays["sigma_m"].size != t.size:
            raise ValueError(f"{where}: t_s, value_m and sigma_m must have the same, non-zero length")
        for name, a in arrays.items():
            if not np.all(np.isfinite(a)):
                i = int(np.argmax(~np.isfinite(a)))
                raise ValueError(f"{where}: {name}[{i}] is {float(a[i])!r}; finite numbers are required")
        if np.any(arrays["sigma_m"] <= 0):
            raise ValueError(f"{where}: sigma_m must be > 0 m (a weight is 1/sigma^2)")
        # the fit's residuals are (model - value) / sigma: a sigma of 1e-300 m or a value of 1e308 m
        # overflows them to infinity; no camera measures below a nanometre, no ring flies 1000 km
        tiny = arrays["sigma_m"] < MIN_SIGMA_M
        if np.any(tiny):
            i = int(np.argmax(tiny))
            sigma = float(arrays["sigma_m"][i])
            raise ValueError(f"{where}: sigma_m[{i}] is {sigma!r} m; it must be >= {MIN_SIGMA_M:g} m "
                             "(a nanometre: below it the weighted residuals overflow)")
        huge = np.abs(arrays["value_m"]) > MAX_VALUE_M
        if np.any(huge):
            i = int(np.argmax(huge))
            value = float(arrays["value_m"][i])
            raise ValueError(f"{where}: value_m[{i}] is {value!r} m; a ring's position lies within "
                             f"{MAX_VALUE_M:g} m of the launch")
        if np.any(np.diff(t) < 0):
            raise ValueError(f"{where}: t_s must not decrease")
        if self.camera is not None:
            if not isinstance(self.camera, Camera):
                raise ValueError(f"{where}: camera must be a Camera")
            if self.axis not in self.camera.axes:
                raise ValueError(
                    f"{where}: axis {self.axis!r} is not in the {self.camera.plane}-plane of "
                    f"{self.camera.name!r}"
                )
            self.camera.foot_m(self.axis)  # needs position and distance: said now, not in the fit
        for name, a in arrays.items():
            object.__setattr__(self, name, a)


@dataclass(frozen=True)
class PointChannel:
    """Observed 3-D points with a full covariance each (two cameras triangulated), launch frame.

    The fit weighs a point's residual r = model - observed by its covariance: the whitened residual
    ``L^-1 r`` with ``Sigma = L L^T`` (Cholesky), whose squared norm is the point's chi^2
    ``r^T Sigma^-1 r``.  For the problem's bookkeeping each point stands three times in ``t_s``
    (one whitened component each), ``value_m`` holds ``L^-1 observed`` and ``sigma_m`` ones (so a
    fit's ``overlay`` lists the whitened components for such a channel, axis ``"xyz"``).

    Attributes
    ----------
    times_s : ndarray (n,)
        Times since launch on the observation's clock, s, non-decreasing.
    points_m : ndarray (n, 3)
        x, y, z in the launch frame, m.
    covariance_m2 : ndarray (n, 3, 3)
        Symmetric positive definite.
    label : str
    """

    times_s: np.ndarray
    points_m: np.ndarray
    covariance_m2: np.ndarray
    label: str = "points"
    axis: str = "xyz"
    camera: object = None
    whitening: np.ndarray = field(init=False, repr=False, compare=False)

    def __post_init__(self):
        where = f"channel {self.label!r}"
        t = np.array(self.times_s, dtype=float).reshape(-1)
        points = np.array(self.points_m, dtype=float)
        cov = np.array(self.covariance_m2, dtype=float)
        if t.size == 0 or points.shape != (t.size, 3) or cov.shape != (t.size, 3, 3):
            raise ValueError(f"{where}: times (n,), points (n, 3) and covariances (n, 3, 3) are required, "
                             f"got {t.shape}, {points.shape}, {cov.shape}")
        if not (np.all(np.isfinite(t)) and np.all(np.isfinite(points)) and np.all(np.isfinite(cov))):
            raise ValueError(f"{where}: times, points and covariances must be finite")
        if np.any(np.diff(t) < 0):
            raise ValueError(f"{where}: times_s must not decrease")
        try:
            chol = np.linalg.cholesky(cov)
        except np.linalg.LinAlgError:
            raise ValueError(f"{where}: every covariance must be symmetric positive definite") from None
        object.__setattr__(self, "times_s", t)
        object.__setattr__(self, "points_m", points)
        object.__setattr__(self, "covariance_m2", cov)
        object.__setattr__(self, "whitening", np.linalg.inv(chol))

    @property
    def t_s(self) -> np.ndarray:
        """Each point's time three times (one per whitened component)."""
        return np.repeat(self.times_s, 3)

    @property
    def value_m(self) -> np.ndarray:
        """The whitened observations ``L^-1 p``, flattened (3n,)."""
        return self.whiten(self.points_m)

    @property
    def sigma_m(self) -> np.ndarray:
        """Ones: the whitened values have unit variance."""
        return np.ones(3 * self.times_s.size)

    def whiten(self, points) -> np.ndarray:
        """``L^-1 p`` of each point, flattened (3n,)."""
        return np.einsum("nij,nj->ni", self.whitening, np.asarray(points, dtype=float)).reshape(-1)

    def table(self):
        """``t_s``, ``x_m``, ``y_m``, ``z_m`` and ``sigma_x_m``... (the covariance's diagonal): what
        :func:`~ringwing.experiment.compare.compare` takes (axis by axis, with marginal sigmas)."""
        import pandas as pd

        sigma = np.sqrt(np.diagonal(self.covariance_m2, axis1=1, axis2=2))
        columns = {"t_s": self.times_s}
        for k, axis in enumerate(AXES):
            columns[f"{axis}_m"] = self.points_m[:, k]
        for k, axis in enumerate(AXES):
            columns[f"sigma_{axis}_m"] = sigma[:, k]
        return pd.DataFrame(columns)


@dataclass(frozen=True)
class Throw:
    """One observed flight: its channels and the launch a fit starts from (and holds fixed parts of).

    Attributes
    ----------
    channels : tuple of Channel
    launch : ringwing.Launch
        Start values of the launch parameters, and the values of those not fitted.
    name : str
        Qualifies this throw's own parameters in a fit of several throws (``"<name>.speed"``).
    """

    channels: tuple
    launch: object
    name: str = "throw"

    def __post_init__(self):
        from ..launch import Launch

        channels = tuple(self.channels)
        if not channels or not all(isinstance(c, Channel | PointChannel) for c in channels):
            raise ValueError(
                f"throw {self.name!r}: channels must be a non-empty list of Channel or PointChannel"
            )
        if not isinstance(self.launch, Launch):
            raise ValueError(f"throw {self.name!r}: launch must be a Launch")
        if not isinstance(self.name, str) or not self.name or "." in self.name:
            raise ValueError(f"throw: name {self.name!r} is not allowed; a non-empty name without '.'")
        object.__setattr__(self, "channels", channels)

    @property
    def times(self) -> np.ndarray:
        """Every channel's times, sorted, without repeats."""
        return np.unique(np.concatenate([c.t_s for c in self.channels]))

    @property
    def n_data(self) -> int:
        """Observed values over all channels."""
        return sum(c.t_s.size for c in self.channels)


def _error_model_sigma(values, camera: Camera, axis: str, **options) -> np.ndarray:
    """eq:ErrorPosition for uncorrected plane data of ``camera``: no drift term (see the module)."""
    from .error_model import position_uncertainty

    return position_uncertainty(values, camera.foot_m(axis), camera.rate(axis), **options)["total"]


def channels_from_observation(observation: Observation, *, sigma=None, **error_options) -> list[Channel]:
    """The two plane coordinates of one camera, as seen, for a fit that projects the model.

    Parameters
    ----------
    observation : Observation
        With the camera's position and distance.
    sigma : float, array or dict, optional
        The uncertainty (m): one for both axes, or ``{axis: values}``; default eq:ErrorPosition
        with the camera's rates, without the drift term (module docstring).
    error_options
        Passed to :func:`~ringwing.experiment.error_model.position_uncertainty`
        (``tracking_m``, ``combine``...).
    """
    if not isinstance(observation, Observation):
        raise ValueError(f"observation: an Observation is required, got {type(observation).__name__}")
    plane = observation.plane_data()
    camera = observation.camera
    channels = []
    for axis in camera.axes:
        values = plane[f"{axis}_m"].to_numpy(dtype=float)
        if sigma is None:
            s = _error_model_sigma(values, camera, axis, **error_options)
        else:
            s = sigma.get(axis) if isinstance(sigma, dict) else sigma
            if s is None:
                raise ValueError(f"sigma: no uncertainty given for the {axis} coordinate of {camera.name!r}")
        channels.append(
            Channel(axis, plane["t_s"].to_numpy(dtype=float), values, s, camera, f"{camera.name} {axis}")
        )
    return channels


def channels_from_table(table, *, axes=None, sigma=None, label: str = "observed") -> list[Channel]:
    """Launch-frame coordinates (corrected) with their uncertainties, one channel per axis.

    Parameters
    ----------
    table : DataFrame or object with ``.data``
        ``t_s`` and ``x_m``/``y_m``/``z_m`` with ``sigma_x_m``... (rows with a missing value of an
        axis are left out of that axis's channel).
    axes : list of str, optional
        Default every axis the table has.
    sigma : float, optional
        The uncertainty (m) for an axis without a ``sigma_`` column; without either, a
        ValueError names the column.
    """
    from .observed import observed_table

    table = observed_table(table)
    axes = [a for a in AXES if f"{a}_m" in table.columns] if axes is None else list(axes)
    if not axes:
        raise ValueError(f"table: none of x_m, y_m, z_m in its columns {list(table.columns)}")
    channels = []
    for axis in axes:
        column = f"{axis}_m"
        if column not in table.columns:
            raise ValueError(f"axes: {axis!r} is not in the table (columns {list(table.columns)})")
        if f"sigma_{column}" in table.columns:
            s = table[f"sigma_{column}"].to_numpy(dtype=float)
        elif sigma is not None:
            s = np.full(len(table), float(sigma))
        else:
            raise ValueError(
                f"table: no 'sigma_{column}' column; a fit weighs each value by its uncertainty (give sigma=)"
            )
        values = table[column].to_numpy(dtype=float)
        keep = np.isfinite(values) & np.isfinite(s)
        channels.append(
            Channel(
                axis, table["t_s"].to_numpy(dtype=float)[keep], values[keep], s[keep], None, f"{label} {axis}"
            )
        )
    return channels


def project(channel, x, y, z) -> np.ndarray:
    """The model's coordinate as the channel sees it: through its camera, as is, or whitened (3-D points).

    A model position at or behind the camera (a trial point that swerves that far) has no image:
    NaN, which the fit treats as a refused trial point.
    """
    from .corrections import intercept_projection

    if isinstance(channel, PointChannel):  # each point's x, y, z stand three times (see PointChannel)
        model = np.stack([np.asarray(x)[::3], np.asarray(y)[::3], np.asarray(z)[::3]], axis=1)
        return channel.whiten(model)
    position = {"x": x, "y": y, "z": z}
    if channel.camera is None:
        return position[channel.axis]
    camera = channel.camera
    depth = camera.depth_offset_m(position[camera.normal_axis])
    visible = camera.distance_m + depth > 0
    if not np.all(visible):
        depth = np.where(visible, depth, 0.0)
    seen = intercept_projection(position[channel.axis], camera.foot_m(channel.axis), depth, camera.distance_m)
    return np.where(visible, seen, np.nan)


def synthetic_throw(
    launch,
    cameras,
    *,
    ring="xzylo-painted",
    aero="k-omega-sst",
    seed=None,
    name="throw",
    start=None,
    t_end_s=None,
    **error_options,
):
    """A simulated flight filmed by cameras and noised with the error model: a test observation.

    Parameters
    ----------
    launch : ringwing.Launch
        The true launch.
    cameras : list of (Camera, Calibration, time_offset_s)
        Each with its position and distance.
    ring, aero
        The true flight's ring and model.
    seed : int, optional
        Of the noise (``None``: no noise, exact projections).
    name : str
        Of the throw.
    start : ringwing.Launch, optional
        The launch the throw carries as its start values (default ``launch``).
    t_end_s : float, optional
        Film until then (default the whole flight).

    Returns
    -------
    (Throw, Flight)
        The observation, with eq:ErrorPosition sigmas (no drift term) and Gaussian noise of those
        sigmas added independently to each value, and the true flight.
    """
    from ..flight import simulate
    from .camera_model import film
    from .observation import Calibration

    flight = simulate(ring, launch, aero=aero)
    table = flight.resample(0.001)
    rng = None if seed is None else np.random.default_rng(seed)
    channels = []
    for entry in cameras:
        camera, calibration, offset = (*entry, 0.0)[:3] if len(entry) < 3 else entry
        footage = film(
            table, camera, calibration=calibration or Calibration(), time_offset_s=offset, t_end_s=t_end_s
        )
        for channel in channels_from_observation(footage.observation, **error_options):
            value = channel.value_m
            if rng is not None:
                value = value + rng.normal(0.0, channel.sigma_m)
            channels.append(Channel(channel.axis, channel.t_s, value, channel.sigma_m, camera, channel.label))
    return Throw(tuple(channels), start or launch, name), flight
