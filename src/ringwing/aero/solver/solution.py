"""The solved ring: coefficients at any angle, the small-angle figures, and the flyable table."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from .forces import TrigQuadratic
from .geometry import RingGeometry

#: Angle (rad) at which the small-angle limits are evaluated (the coefficients are exact closed
#: forms in the angle, so the limit is reached to ~1e-8 relative).
SMALL_ANGLE = 1e-4


@dataclass(frozen=True)
class PotentialSolution:
    """The speed-independent part: the vortex lattice solved for one geometry and mesh.

    Attributes
    ----------
    geometry : RingGeometry
    panels : tuple of int
        ``(n_circ, n_chord)``.
    sectors : int
        Identical sectors used by the solver (1: none).
    circulations : ndarray, shape (N, 2)
        Panel circulations per unit speed (m) for the free streams along x and z.
    force, moment : TrigQuadratic
        Kutta-Joukowski force and moment about the leading edge on the axis,
        per ``rho V**2`` (m^2, m^3), as closed forms in the angle.
    induced : TrigQuadratic
        Trefftz-plane induced drag per ``rho V**2`` (m^2).
    seconds : float
        Wall time of the solve.
    method : str
        ``"sectors"`` (Fourier modes over the sectors), ``"mirror"`` (the
        mirror alone) or ``"dense"`` (every row, one LU): see :mod:`.lattice`.
    """

    geometry: RingGeometry
    panels: tuple
    sectors: int
    circulations: np.ndarray = field(repr=False)
    force: TrigQuadratic = field(repr=False)
    moment: TrigQuadratic = field(repr=False)
    induced: TrigQuadratic = field(repr=False)
    seconds: float
    method: str = "dense"


@dataclass(frozen=True)
class RingSolution:
    """Aerodynamics of a non-spinning thin ring: vortex lattice plus flat-plate skin friction.

    Coefficients are on ``S = d l`` (:attr:`reference_area`), lengths on the
    mean chord ``l`` (:attr:`reference_length`); angles in radians.

    Attributes
    ----------
    potential : PotentialSolution
    speed : float
        Airspeed of the viscous part (m/s); the potential flow does not depend on it.
    nu : float
        Kinematic viscosity (m^2/s).
    friction : str
        Skin-friction correlation (:data:`ringwing.aero.solver.viscous.CORRELATIONS`).
    cd0 : float
        Skin-friction drag coefficient (dimensionless) on ``d l`` at zero angle of attack.
    """

    potential: PotentialSolution
    speed: float
    nu: float
    friction: str
    cd0: float

    # -- geometry and mesh ----------------------------------------------------------------
    @property
    def geometry(self) -> RingGeometry:
        return self.potential.geometry

    @property
    def panels(self) -> tuple:
        """``(n_circ, n_chord)``."""
        return self.potential.panels

    @property
    def seconds(self) -> float:
        """Wall time of the potential-flow solve (s)."""
        return self.potential.seconds

    @property
    def reference_area(self) -> float:
        """``S = d l`` (m^2)."""
        return self.geometry.reference_area

    @property
    def reference_length(self) -> float:
        """Mean chord ``l`` (m)."""
        return self.geometry.chord

    @property
    def reynolds_number(self) -> float:
        """``V l / nu`` on the mean chord."""
        return self.speed * self.geometry.chord / self.nu

    # -- coefficients at any angle (closed forms) ---------------------------------------------
    def _scale(self) -> float:
        return 2.0 / self.reference_area  # F / (rho V^2) -> coefficient on S

    def cl(self, aoa):
        """Potential-flow lift coefficient (Kutta-Joukowski on the bound vortices)."""
        a = np.asarray(aoa, dtype=np.float64)
        f = self.potential.force(a)
        return self._scale() * (f[..., 2] * np.cos(a) - f[..., 0] * np.sin(a))

    def cl_slope(self, aoa):
        """``dCL/da`` of :meth:`cl` (1/rad), exact."""
        a = np.asarray(aoa, dtype=np.float64)
        f, df = self.potential.force(a), self.potential.force.derivative(a)
        c, s = np.cos(a), np.sin(a)
        return self._scale() * (df[..., 2] * c - f[..., 2] * s - df[..., 0] * s - f[..., 0] * c)

    def cd_induced(self, aoa):
        """Induced drag coefficient in the Trefftz plane."""
        return self._scale() * self.potential.induced(np.asarray(aoa, dtype=np.float64))

    def cd_induced_slope(self, aoa):
        """``dCDi/da`` of :meth:`cd_induced`."""
        return self._scale() * self.potential.induced.derivative(np.asarray(aoa, dtype=np.float64))

    def cd_near_field(self, aoa):
        """Induced drag from the Kutta-Joukowski forces on the bound vortices (checks the Trefftz value)."""
        a = np.asarray(aoa, dtype=np.float64)
        f = self.potential.force(a)
        return self._scale() * (f[..., 0] * np.cos(a) + f[..., 2] * np.sin(a))

    def cd(self, aoa):
        """Attached-flow drag: skin friction plus Trefftz induced drag."""
        return self.cd0 + self.cd_induced(aoa)

    def cm(self, aoa):
        """Pitching moment about the leading edge on the axis, on ``S l`` (positive nose up)."""
        a = np.asarray(aoa, dtype=np.float64)
        return self._scale() * self.potential.moment(a)[..., 1] / self.reference_length

    def cop_fraction(self, aoa):
        """Centre of pressure on the axis behind the leading edge, fraction of the mean chord.

        The point of the axis about which the pitching moment of the normal
        force vanishes: ``x_cp = -M_y / F_z`` (body axes).  At zero angle it
        is the limit (evaluated at :data:`SMALL_ANGLE`).
        """
        a = np.maximum(np.asarray(aoa, dtype=np.float64), SMALL_ANGLE)
        m, f = self.potential.moment(a), self.potential.force(a)
        return -m[..., 1] / f[..., 2] / self.reference_length

    # -- the small-angle figures ------------------------------------------------------------------
    @property
    def cl_alpha_per_rad(self) -> float:
        """Lift-curve slope at zero angle on ``d l`` (1/rad)."""
        return float(self.cl_slope(0.0))

    @property
    def cdi_over_cl2(self) -> float:
        """``CDi / CL**2`` at small angles on ``d l`` (lift-dependent part; ideal ring ``lam / (2 pi)``)."""
        h = SMALL_ANGLE
        return float((self.cd_induced(h) - self.cd_induced(0.0)) / self.cl(h) ** 2)

    @property
    def span_efficiency(self) -> float:
        """``e`` of ``CDi = CL**2 / (pi e AR)`` with ``AR = d**2 / (d l) = 1 / lam``: 2 for the ideal ring."""
        return self.geometry.aspect_ratio / (math.pi * self.cdi_over_cl2)

    @property
    def cop_over_chord(self) -> float:
        """Centre of pressure at small angles, fraction of the mean chord behind the leading edge."""
        return float(self.cop_fraction(SMALL_ANGLE))

    def summary(self) -> dict:
        """The figures of ``ringwing aero solve`` as a plain dict."""
        return {
            "cl_alpha_per_rad": self.cl_alpha_per_rad,
            "cdi_over_cl2": self.cdi_over_cl2,
            "span_efficiency": self.span_efficiency,
            "cop_over_chord": self.cop_over_chord,
            "cd0": self.cd0,
            "reynolds_number": self.reynolds_number,
            "reference_area_m2": self.reference_area,
            "reference_length_m": self.reference_length,
            "panels": list(self.panels),
            "seconds": self.seconds,
        }

    # -- the table ------------------------------------------------------------------------------
    def table(self, *, separation_model: bool = True, name: str | None = None, **separation_options):
        """A flyable :class:`~ringwing.aero.table.AeroTable` over 0 to 90 deg.

        See :func:`~ringwing.aero.solver.table.build_table`.
        """
        from .table import build_table

        return build_table(self, separation_model=separation_model, name=name, **separation_options)
