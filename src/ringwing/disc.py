"""A flying disc (frisbee, disc-golf disc): the body, its own aerodynamic model, shotshaper's files.

The gyroscopic model of the paper (section 'Basic Mechanics': the angular momentum on the
symmetry axis, precession from the aerodynamic torque) holds for any fast spinner, so a disc
flies through the same core as a ring (docs/discs.md):

* its axis is its upper normal, and its angle of attack is the angle between its plane and the
  airspeed (:mod:`ringwing.aero.disc`);
* its torque is its own pitching moment ``q S d CM`` (the kernel's moment curve), not a COP
  offset along the axis;
* it touches down at the lowest point of its rim;
* its spin decays by the model's spin damping (Hummel's), or else by the laminar wall shear on
  both faces at two thirds of the radius (the centroid of the torque of a uniform shear on a
  disc face, ``int r dA / int dA = 2R/3``).

``rw.simulate(disc, launch)`` flies the disc's own model unless ``aero=`` names another.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from pathlib import Path

import numpy as np

from . import _validation as check
from ._validation import show
from .bodies import Body
from .errors import InputError

#: FrisPy 2.0.2's default disc, a Discraft Ultrastar: 175 g, I_zz 0.002352 and I_xx 0.001219 kg m^2,
#: 0.058556 m^2 face area (``frispy.disc.Disc``); its rim is 32 mm deep (Discraft's 175 g Ultra-Star).
ULTRASTAR = {"mass": 0.175, "spin_inertia": 0.002352, "transverse_inertia": 0.001219, "rim_depth": 0.032}


@dataclass(frozen=True)
class Disc:
    """A flying disc.

    Parameters
    ----------
    diameter : float
        Outer diameter, m (0.05 to 1).
    mass : float
        kg.
    spin_inertia : float
        About the symmetry axis, kg m^2; at most ``m R^2`` (all the mass on the rim).
    transverse_inertia : float
        About a diameter, kg m^2; not above ``spin_inertia`` (a flat body has ``I_xy <= I_z``:
        ``I_x + I_y >= I_z`` with equality for a lamina, and ``I_x <= I_z`` while it is
        thinner than it is wide).  The gyroscopic model does not use it; shotshaper's roll rate
        and the rigid body do.
    rim_depth : float
        Axial depth of the rim, m (the body's length).
    aero : DiscAero, optional
        Its aerodynamic model; default Hummel's linear model on this diameter
        (:meth:`ringwing.aero.disc.DiscAero.hummel`).
    name : str
        A label.

    Examples
    --------
    >>> import ringwing as rw
    >>> disc = rw.Disc.ultrastar()
    >>> disc.mass, round(disc.diameter, 4)  # kg, m
    (0.175, 0.273)
    >>> launch = rw.Launch(speed=14.0, angle_deg=5.0, spin_hz=10.0, height=1.0, aoa_deg=5.0)
    >>> flight = rw.simulate(disc, launch)
    >>> flight.landed
    True
    """

    diameter: float
    mass: float
    spin_inertia: float
    transverse_inertia: float
    rim_depth: float = ULTRASTAR["rim_depth"]
    aero: object = None
    name: str = field(default="disc", compare=False)

    def __post_init__(self):
        from .aero.disc import DiscAero

        for name, unit in (
            ("diameter", " m"),
            ("mass", " kg"),
            ("spin_inertia", " kg m^2"),
            ("transverse_inertia", " kg m^2"),
            ("rim_depth", " m"),
        ):
            object.__setattr__(self, name, check.positive(name, getattr(self, name), unit))
        if not 0.05 <= self.diameter <= 1.0:
            raise InputError(
                "diameter",
                f"{show(self.diameter)} m is outside [0.05, 1] m, the discs ringwing's models hold for",
                value=self.diameter,
                allowed="[0.05, 1] m",
            )
        rim = self.mass * (self.diameter / 2) ** 2
        if self.spin_inertia > rim * (1 + 1e-12):
            raise InputError(
                "spin_inertia",
                f"{show(self.spin_inertia)} kg m^2 is above m R^2 = {show(rim)} kg m^2, the most "
                "a disc of this mass and diameter can have (all of it on the rim)",
                value=self.spin_inertia,
                allowed=f"(0, {show(rim)}] kg m^2",
            )
        if self.transverse_inertia > self.spin_inertia:
            raise InputError(
                "transverse_inertia",
                f"{show(self.transverse_inertia)} kg m^2 is above the spin inertia "
                f"{show(self.spin_inertia)} kg m^2, which a flat disc cannot have",
                value=self.transverse_inertia,
                allowed=f"(0, {show(self.spin_inertia)}] kg m^2",
            )
        if self.aero is None:
            object.__setattr__(self, "aero", DiscAero.hummel(self.diameter))
        elif not isinstance(self.aero, DiscAero):
            raise InputError("aero", f"{show(self.aero)} is not a disc model (ringwing.aero.disc.DiscAero)")

    @property
    def radius(self) -> float:
        """m."""
        return self.diameter / 2.0

    @property
    def area(self) -> float:
        """Planform area ``pi d^2 / 4``, m^2."""
        return math.pi * self.diameter**2 / 4.0

    def body(self) -> Body:
        """The :class:`~ringwing.Body` the core flies (the module docstring)."""
        return Body(
            mass=self.mass,
            spin_inertia=self.spin_inertia,
            com_from_nose=0.0,
            length=self.rim_depth,
            spin_radius=2.0 * self.radius / 3.0,
            wetted_area=2.0 * self.area,
            reference_area=self.area,
            rim_radius=self.radius,
            spin_damping=self.aero.spin_damping,
            disc_damping=self.aero.disc_damping,
            transverse_inertia=self.transverse_inertia,
        )

    def with_changes(self, **changes) -> Disc:
        """A copy with some fields replaced (validated again)."""
        check.field_names(
            "Disc",
            changes,
            ["diameter", "mass", "spin_inertia", "transverse_inertia", "rim_depth", "aero", "name"],
        )
        return replace(self, **changes)

    @classmethod
    def ultrastar(cls) -> Disc:
        """FrisPy's default disc (:data:`ULTRASTAR`) with Hummel's model: the default frisbee."""
        from .aero.disc import ULTRASTAR_DIAMETER

        return cls(
            ULTRASTAR_DIAMETER,
            ULTRASTAR["mass"],
            ULTRASTAR["spin_inertia"],
            ULTRASTAR["transverse_inertia"],
            name="ultrastar",
        )

    @classmethod
    def from_shotshaper(
        cls, path, mass: float = 0.175, rim_depth: float = 0.02, extrapolate: str = "error"
    ) -> Disc:
        """A disc from a shotshaper disc file, as ``shotshaper.projectile.DiscGolfDisc(name, mass)`` makes it.

        shotshaper keeps the inertias per unit mass (``J_xy``, ``J_z``, m^2) and multiplies them
        by ``mass``; its tables are interpolated linearly
        (:meth:`~ringwing.aero.disc.DiscAero.from_shotshaper`).
        Its files give no rim depth: ``rim_depth`` (default 20 mm, a disc-golf driver's).
        ``extrapolate="clamp"`` takes a file whose angles stop short of +-90 deg.
        """
        from .aero.disc import DiscAero, read_shotshaper

        data = read_shotshaper(path)
        mass = check.positive("mass", mass, " kg")
        return cls(
            float(data["diameter"]),
            mass,
            mass * float(data["J_z"]),
            mass * float(data["J_xy"]),
            rim_depth,
            DiscAero.from_shotshaper(path, extrapolate),
            name=Path(path).stem,
        )

    @classmethod
    def from_csv(cls, path, mass: float | None = None, extrapolate: str = "error", **inertias) -> Disc:
        """A disc from ringwing's own disc table (:mod:`ringwing.aero.disc_table`).

        The body's numbers come from the file's header (``mass_kg``, ``spin_inertia_kg_m2``,
        ``transverse_inertia_kg_m2``, ``rim_depth_m``, 20 mm if absent), ``mass`` and
        ``inertias`` (``spin_inertia=``, ``transverse_inertia=``, ``rim_depth=``) given here
        taking their place; a number that neither gives is an error naming it.
        """
        from .aero.disc import DiscAero
        from .aero.disc_table import read_disc_table

        header = read_disc_table(path)["header"]
        unknown = sorted(set(inertias) - {"spin_inertia", "transverse_inertia", "rim_depth"})
        if unknown:
            raise InputError(
                unknown[0],
                "is not a Disc.from_csv keyword; allowed: spin_inertia, transverse_inertia, rim_depth",
            )
        given = {"mass": mass, **inertias}
        keys = {
            "mass": "mass_kg",
            "spin_inertia": "spin_inertia_kg_m2",
            "transverse_inertia": "transverse_inertia_kg_m2",
        }
        values = {}
        for field_name, key in keys.items():
            value = given.get(field_name)
            if value is None:
                value = header.get(key)
            if value is None:
                raise InputError(
                    field_name, f"is not in {Path(path).name} (# {key}: ...) and was not given",
                    value=None, allowed="> 0",
                )  # fmt: skip
            values[field_name] = value
        rim_depth = given.get("rim_depth")
        if rim_depth is None:
            rim_depth = header.get("rim_depth_m", 0.02)
        return cls(
            float(header["diameter_m"]), values["mass"], values["spin_inertia"], values["transverse_inertia"],
            rim_depth, DiscAero.from_csv(path, extrapolate), name=header["name"],
        )  # fmt: skip


def shotshaper_state(speed, pitch, yaw, roll_angle, nose_angle) -> tuple[np.ndarray, np.ndarray]:
    """The velocity (m/s) and upper normal of shotshaper's ``DiscGolfDisc.initialize_shot``.

    Its formulas (shotshaper/projectile.py, transforms.py): ``U (cos p cos y, -cos p sin y, sin
    p)``; the attitude ``a = (phi, theta, 0) + T_12(phi, theta, 0) (0, p, 0)``, ``T_12`` its
    Earth-to-body matrix (z up); the normal is the body's z axis in Earth axes, the last row of
    ``T_12(a)``.  Angles in degrees, as shotshaper takes them.
    """
    p, y, phi, theta = (math.radians(float(v)) for v in (pitch, yaw, roll_angle, nose_angle))
    velocity = float(speed) * np.array([math.cos(p) * math.cos(y), -math.cos(p) * math.sin(y), math.sin(p)])
    attitude = np.array([phi, theta, 0.0]) + _t12(phi, theta, 0.0) @ np.array([0.0, p, 0.0])
    return velocity, _t12(*attitude)[2].copy()


def _t12(phi, theta, psi) -> np.ndarray:
    """shotshaper's ``T_12`` (Earth to body axes, z up)."""
    c, s = math.cos, math.sin
    return np.array(
        [
            [
                c(theta) * c(psi),
                s(phi) * s(theta) * c(psi) - c(phi) * s(psi),
                c(phi) * s(theta) * c(psi) + s(phi) * s(psi),
            ],
            [
                c(theta) * s(psi),
                s(phi) * s(theta) * s(psi) + c(phi) * c(psi),
                c(phi) * s(theta) * s(psi) - s(phi) * c(psi),
            ],
            [-s(theta), s(phi) * c(theta), c(phi) * c(theta)],
        ]
    )


__all__ = ["ULTRASTAR", "Disc", "shotshaper_state"]
