"""The wind over the ground: a mean wind with its height profile, and gusts.

A :class:`Wind` goes into an :class:`~ringwing.Environment` (``Environment(wind=...)``); every
flight and study of that environment flies in it.  The physics (the profiles' formulas, the
gust field) is in :mod:`ringwing.core.wind`; docs/physics.md, 'Wind', has the conventions:

* ``direction_deg`` is the direction the wind blows **towards**, in degrees counter-clockwise
  from the x axis seen from above (x downrange of a launch with heading 0, y to the left): a
  headwind of such a launch has ``direction_deg=180``, a wind from the thrower's left
  ``direction_deg=-90``.  (Meteorology names the direction a wind comes *from*, clockwise from
  north: this is not that.)
* Launch values (speed, angle, heading, angle of attack) are against the **ground**, as a camera
  or a launcher sees them; the airspeed is the ground velocity minus the wind.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from . import _validation as check
from ._validation import show
from .core import gusts as core_gusts
from .core import layout as lay
from .errors import InputError
from .parameters import MACH_LIMIT, SPEED_OF_SOUND

#: Height of the standard anemometer, m (WMO, *Guide to Instruments and Methods of Observation*,
#: 2018, vol. I, sec. 5.1.2): the default reference height of a profile.
STANDARD_HEIGHT = 10.0
#: Roughness length of open flat terrain with grass, m (WMO 2018, vol. I, annex 5.B, Davenport
#: class 4 "open": 0.03 m): the default of the logarithmic profile.
OPEN_TERRAIN_ROUGHNESS = 0.03
#: Hellmann exponent of the power law over open ground (the "one-seventh law"; Stull 1988,
#: sec. 9.7.5).
OPEN_TERRAIN_EXPONENT = 1.0 / 7.0
#: Fastest wind a flight may meet, m/s: the airspeed limit of the incompressible model
#: (:data:`ringwing.parameters.MACH_LIMIT`).
MAX_WIND = MACH_LIMIT * SPEED_OF_SOUND
PROFILES = tuple(lay.WIND_PROFILES)
#: Largest number of gust modes (the cost of a flight grows with it).
MAX_GUST_MODES = 256


def _speed(name: str, value) -> float:
    value = check.non_negative(name, value, " m/s")
    if value > MAX_WIND:
        raise InputError(
            name,
            f"{show(value)} m/s is above Mach {MACH_LIMIT:g} ({MAX_WIND:.0f} m/s), where the model "
            "is no longer incompressible (docs/validity.md)",
            value=value,
            allowed=f"[0, {MAX_WIND:.0f}] m/s",
        )
    return value


@dataclass(frozen=True)
class Gusts:
    """Gusts: a frozen random field with an exponential correlation (:mod:`ringwing.core.wind`).

    Parameters
    ----------
    intensity : float
        Standard deviation of each horizontal component, m/s (>= 0; the turbulence intensity
        times the mean wind: 10 to 20 % over open ground).
    length_scale : float
        Length ``L`` of the correlation ``exp(-|s| / L)``, m (> 0; tens of metres near the
        ground).
    seed : int
        Seed of the field (>= 0): the same seed, the same gusts, in a single flight and in a batch.
    vertical_intensity : float, optional
        Standard deviation of the vertical component, m/s; default half of ``intensity`` (near
        the ground the vertical one is about half the horizontal ones; Stull 1988, sec. 4.3).
    modes : int
        Random Fourier modes (1 to 256; default 16).
    min_wavelength : float
        Shortest wavelength of the field, m (> 0; default 0.5).
    """

    intensity: float
    length_scale: float
    seed: int = 0
    vertical_intensity: float | None = None
    modes: int = core_gusts.GUST_MODES
    min_wavelength: float = core_gusts.MIN_WAVELENGTH

    def __post_init__(self):
        object.__setattr__(self, "intensity", _speed("intensity", self.intensity))
        vertical = self.intensity / 2.0 if self.vertical_intensity is None else self.vertical_intensity
        object.__setattr__(self, "vertical_intensity", _speed("vertical_intensity", vertical))
        object.__setattr__(self, "length_scale", check.positive("length_scale", self.length_scale, " m"))
        object.__setattr__(
            self, "min_wavelength", check.positive("min_wavelength", self.min_wavelength, " m")
        )
        for name, high in (("seed", 2**63 - 1), ("modes", MAX_GUST_MODES)):
            value = getattr(self, name)
            low = 0 if name == "seed" else 1
            if (
                isinstance(value, bool)
                or not isinstance(value, (int, np.integer))
                or not low <= value <= high
            ):
                raise InputError(
                    name, f"{show(value)} is not allowed; an integer in [{low}, {high}] is required",
                    value=value, allowed=f"[{low}, {high}]",
                )  # fmt: skip
            object.__setattr__(self, name, int(value))

    @property
    def sigma(self) -> tuple[float, float, float]:
        """Standard deviations along x, y and z, m/s."""
        return (self.intensity, self.intensity, self.vertical_intensity)

    def modes_array(self, seed: int | None = None, intensity: float | None = None) -> np.ndarray:
        """The modes as the entries after a parameter row (:func:`ringwing.core.gusts.gust_modes`)."""
        gusts = self if seed is None and intensity is None else replace(
            self, seed=self.seed if seed is None else seed,
            intensity=self.intensity if intensity is None else intensity,
            vertical_intensity=None if intensity is not None else self.vertical_intensity,
        )  # fmt: skip
        return core_gusts.gust_modes(
            gusts.sigma, gusts.length_scale, gusts.seed, gusts.modes, gusts.min_wavelength
        )


@dataclass(frozen=True)
class Wind:
    """The mean wind, its profile over height, and optional gusts.

    Parameters
    ----------
    speed : float
        Horizontal wind speed at ``reference_height`` (everywhere for ``"uniform"``), m/s (>= 0,
        below Mach 0.3).
    direction_deg : float
        Direction the wind blows towards, degrees counter-clockwise from the x axis seen from
        above, in [-360, 360] (module docstring).
    profile : {"uniform", "log", "power"}
        How the speed varies with height (:mod:`ringwing.core.wind`).
    reference_height : float
        Height of ``speed`` for the profiles, m (> 0; > ``roughness_length`` for ``"log"``;
        default 10 m, the standard anemometer's).
    roughness_length : float
        ``z0`` of the logarithmic profile, m (> 0; default 0.03 m, open grassland).
    exponent : float
        ``alpha`` of the power law, in [0, 1] (default 1/7).
    vertical : float
        Uniform vertical wind, m/s (an updraft > 0); default 0.
    gusts : Gusts, optional
        Gusts on top of the mean wind.

    Examples
    --------
    >>> import ringwing as rw
    >>> wind = rw.Wind.log_profile(speed=3.0, reference_height=10.0, roughness_length=0.03,
    ...                            direction_deg=180.0)
    >>> round(float(wind.at(1.4)[0]), 3)  # m/s along x at 1.4 m: a headwind, weaker near the ground
    -1.985
    """

    speed: float = 0.0
    direction_deg: float = 0.0
    profile: str = "uniform"
    reference_height: float = STANDARD_HEIGHT
    roughness_length: float = OPEN_TERRAIN_ROUGHNESS
    exponent: float = OPEN_TERRAIN_EXPONENT
    vertical: float = 0.0
    gusts: Gusts | None = None

    def __post_init__(self):
        object.__setattr__(self, "speed", _speed("speed", self.speed))
        direction = check.finite("direction_deg", self.direction_deg)
        if not -360.0 <= direction <= 360.0:
            raise InputError(
                "direction_deg", f"{show(direction)} deg is outside [-360, 360] deg",
                value=direction, allowed="[-360, 360] deg",
            )  # fmt: skip
        object.__setattr__(self, "direction_deg", direction)
        check.choice("profile", self.profile, PROFILES)
        height = check.positive("reference_height", self.reference_height, " m")
        roughness = check.positive("roughness_length", self.roughness_length, " m")
        if self.profile == "log" and not height > roughness:
            raise InputError(
                "reference_height",
                f"{show(height)} m is not above the roughness length {show(roughness)} m; the "
                "logarithmic profile is zero at and below the roughness length",
                value=height, allowed=f"> {show(roughness)} m",
            )  # fmt: skip
        exponent = check.finite("exponent", self.exponent)
        if not 0.0 <= exponent <= 1.0:
            raise InputError(
                "exponent", f"{show(exponent)} is outside [0, 1] (1/7 over open ground)",
                value=exponent, allowed="[0, 1]",
            )  # fmt: skip
        vertical = check.finite("vertical", self.vertical)
        _speed("vertical", abs(vertical))
        if self.gusts is not None and not isinstance(self.gusts, Gusts):
            raise InputError("gusts", f"{show(self.gusts)} is not a Gusts", value=self.gusts, allowed="Gusts")
        for name, value in (
            ("reference_height", height), ("roughness_length", roughness), ("exponent", exponent),
            ("vertical", vertical),
        ):  # fmt: skip
            object.__setattr__(self, name, value)

    @classmethod
    def uniform(cls, speed: float, direction_deg: float = 0.0, *, vertical: float = 0.0) -> Wind:
        """The same wind at every height."""
        return cls(speed, direction_deg, "uniform", vertical=vertical)

    @classmethod
    def log_profile(
        cls,
        speed: float,
        reference_height: float = STANDARD_HEIGHT,
        roughness_length: float = OPEN_TERRAIN_ROUGHNESS,
        direction_deg: float = 0.0,
    ) -> Wind:
        """A logarithmic boundary layer: ``speed`` at ``reference_height``, roughness ``roughness_length``."""
        return cls(speed, direction_deg, "log", reference_height, roughness_length)

    @classmethod
    def power_law(
        cls,
        speed: float,
        reference_height: float = STANDARD_HEIGHT,
        exponent: float = OPEN_TERRAIN_EXPONENT,
        direction_deg: float = 0.0,
    ) -> Wind:
        """A power-law profile ``speed (z / reference_height)**exponent``."""
        return cls(speed, direction_deg, "power", reference_height, exponent=exponent)

    def with_gusts(self, intensity: float, length_scale: float, seed: int = 0, **options) -> Wind:
        """This wind with :class:`Gusts` (options: ``vertical_intensity``, ``modes``, ``min_wavelength``)."""
        return replace(self, gusts=Gusts(intensity, length_scale, seed, **options))

    @property
    def velocity(self) -> np.ndarray:
        """The mean wind at the reference height (everywhere for ``"uniform"``), m/s, shape (3,)."""
        return np.array([*wind_components(self.speed, self.direction_deg), self.vertical])

    def at(self, height) -> np.ndarray:
        """The mean wind (no gusts) at ``height`` (m, scalar or array), m/s, shape (..., 3)."""
        from .core.wind import profile_factor  # the core's formula, not a copy (loads numba)

        z = np.asarray(height, dtype=float)
        row = np.zeros(lay.N_PARAMS)
        row[[lay.WIND_PROFILE, lay.WIND_REF_HEIGHT, lay.WIND_ROUGHNESS, lay.WIND_EXPONENT]] = (
            lay.WIND_PROFILES[self.profile], self.reference_height, self.roughness_length, self.exponent,
        )  # fmt: skip
        factor = np.vectorize(lambda h: profile_factor.py_func(float(h), row))(z)
        out = np.empty((*z.shape, 3))
        out[..., 0] = self.velocity[0] * factor
        out[..., 1] = self.velocity[1] * factor
        out[..., 2] = self.vertical
        return out

    @property
    def still(self) -> bool:
        """True for still air: no mean wind and no gusts."""
        return (
            self.speed == 0.0 and self.vertical == 0.0 and (self.gusts is None or self.gusts.intensity == 0.0)
        )


def wind_components(speed, direction_deg):
    """x and y components (m/s) of a horizontal wind of ``speed`` blowing towards ``direction_deg``."""
    direction = np.radians(direction_deg)
    return np.asarray(speed) * np.cos(direction), np.asarray(speed) * np.sin(direction)


STILL_AIR = Wind()

__all__ = [
    "MAX_WIND",
    "OPEN_TERRAIN_EXPONENT",
    "OPEN_TERRAIN_ROUGHNESS",
    "PROFILES",
    "STANDARD_HEIGHT",
    "STILL_AIR",
    "Gusts",
    "Wind",
    "wind_components",
]
