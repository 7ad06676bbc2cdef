"""The abstract aerodynamic model of a ring wing and the checks shared by all models.

An :class:`AeroModel` answers three questions for the flight core at an angle
of attack ``aoa`` (radians, between the ring axis and the oncoming air): the
lift coefficient, the drag coefficient and the centre of pressure (metres
behind the leading edge, on the ring axis).  All coefficients refer to
:attr:`AeroModel.reference_area`; for every model shipped here that is the
paper's ``S = d*l`` (eq:liftRibnerPIVKO).

Before a flight the model is compiled into a
:class:`ringwing.core.aerokernel.AeroKernel` by :meth:`AeroModel.kernel`; the
kernel and the methods of the model describe the same functions (the tests
check this piece by piece).

Spin corrections
----------------
Section 'Influence of the Model's Rotation' of the paper fits the change of
CL and CD with the spin rate by cubic polynomials and that of the COP by a
quadratic, all at 5 deg.  The kernel stores them as a ``(3, 4)`` array of
multiplicative factors ``f(w) = c0 + c1*w + c2*w**2 + c3*w**3`` (``w`` in
rad/s, rows CL, CD, COP); the methods below apply the same factors.  The
factor multiplies the whole drag coefficient, including the viscous term
``cd_viscous_coef * sqrt(nu / v)``.

Wall shear
----------
The paper integrates the spin decay (eq:RotDecreaseEquation) with a mean
wall shear stress interpolated from Sliding Mesh simulations whose numbers
are not published.  The default used instead is the laminar flat-plate mean
skin friction of Blasius, ``Cf = 1.328 / sqrt(Re_L)``, on the resultant
surface speed ``U`` with ``L`` the model's reference length (the mean chord):
``tau_w = Cf * rho * U**2 / 2 = 0.664 / sqrt(L) * rho * sqrt(nu) * U**1.5``.
"""

from __future__ import annotations

import copy
import math
from abc import ABC, abstractmethod
from typing import NamedTuple

import numpy as np

from ringwing import _validation as check
from ringwing._validation import show
from ringwing.core.aerokernel import (
    NO_SPIN_CORRECTION,
    SPIN_CD,
    SPIN_CL,
    SPIN_COP,
    AeroKernel,
)
from ringwing.errors import InputError


class FamilyParameter(NamedTuple):
    """One parameter of an aerodynamic model's family of member tables.

    The family protocol is described in :mod:`ringwing.analysis.parameters`.
    """

    nominal: float
    low: float  #: allowed values are >= low
    high: float  #: and <= high
    unit: str
    description: str


#: Kinematic viscosity of air at 20 degC (m^2/s), section 'Theoretical
#: Approximations' (printed there with the wrong unit kg/m^2).
NU_AIR = 1.516e-5
#: Density of air at 20 degC (kg/m^3), section 'Theoretical Approximations'.
RHO_AIR = 1.204
#: Largest |CL| at 90 deg for which a model is continued past 90 deg by symmetry.
MIRROR_CL_TOLERANCE = 0.01
#: Blasius laminar flat plate: mean skin friction ``Cf = BLASIUS_CF / sqrt(Re_L)``.
BLASIUS_CF = 1.328


def check_spin_poly(spin_poly) -> np.ndarray:
    """Return a finite ``(3, 4)`` float array of spin corrections (rows CL, CD, COP).

    ``None`` means no correction.  Raises :class:`ValueError` otherwise.
    """
    if spin_poly is None:
        return NO_SPIN_CORRECTION.copy()
    array = np.asarray(spin_poly, dtype=np.float64)
    if array.shape != (3, 4) or not np.all(np.isfinite(array)):
        if array.shape == (3, 4):  # name the element, not the whole array (one line)
            row, column = (int(i) for i in np.argwhere(~np.isfinite(array))[0])
            shown = f"spin_poly[{row}][{column}] = {float(array[row, column])!r}"
        else:
            shown = (
                repr(spin_poly)
                if len(repr(spin_poly)) <= 80 and "\n" not in repr(spin_poly)
                else (f"an array of shape {array.shape}")
            )
        raise ValueError(
            f"spin_poly: {shown} is not allowed; a finite (3, 4) array "
            "(rows CL, CD, COP; columns c0..c3 in rad/s) is required"
        )
    return array


def blasius_shear_coef(length: float) -> float:
    """Wall-shear coefficient of a laminar flat plate of length ``length`` (m).

    ``tau_w = coef * rho * sqrt(nu) * U**1.5`` with ``coef = 0.664 / sqrt(L)``
    follows from Blasius' mean skin friction ``Cf = 1.328 / sqrt(U L / nu)``.
    """
    return 0.5 * BLASIUS_CF / math.sqrt(check.positive("length", length))


class AeroModel(ABC):
    """Lift, drag and centre of pressure of a ring wing against the angle of attack.

    Subclasses implement the spin-free coefficients (:meth:`_cl`,
    :meth:`_cd`, :meth:`_cop_m`) and :meth:`_pieces` (the exact piecewise
    cubic form used by :meth:`kernel`).

    Attributes
    ----------
    name : str
        Short identifier of the model.
    reference_area : float
        Area (m^2) on which CL and CD are defined.
    reference_length : float
        Length (m) used for the COP fraction and for the wall-shear law
        (the mean chord for every shipped model).
    spin_poly : ndarray, shape (3, 4)
        Multiplicative spin corrections (see the module docstring): the coefficients of a
        dimensionless factor, a polynomial in the spin rate (rad/s).
    aoa_max : float
        Largest angle of attack (rad) the model covers.
    """

    name: str
    reference_area: float
    reference_length: float
    spin_poly: np.ndarray
    aoa_max: float

    #: What the flight does past 90 deg angle of attack: ``"stop"`` ends it
    #: (``termination = "aoa_out_of_model"``), ``"mirror"`` continues with the
    #: front-back symmetry of a straight ring
    #: (:func:`ringwing.core.aerokernel.mirror_beyond_90`), provided
    #: ``|CL(90 deg)| <= MIRROR_CL_TOLERANCE`` so that the lift does not jump
    #: (a clamped or foreign table with lift at 90 deg stops instead).
    beyond_90 = "stop"
    #: Spin rate (rad/s) above which the spin corrections are held constant:
    #: fitted polynomials are not extrapolated past the data they came from.
    spin_max = math.inf
    #: The family of tables this model is the nominal member of
    #: (:class:`ringwing.aero.family.TableFamily`), or None: studies sample
    #: its members as an uncertainty source.
    family = None

    def __init__(self, name: str, reference_area, reference_length, *, spin_poly=None, aoa_max=math.pi / 2):
        if not isinstance(name, str) or not name.strip():
            raise ValueError(f"name: {name!r} is not allowed; a non-empty string is required")
        self.name = name
        self.reference_area = check.positive("reference_area", reference_area)
        self.reference_length = check.positive("reference_length", reference_length)
        self.spin_poly = check_spin_poly(spin_poly)
        self.aoa_max = check.positive("aoa_max", aoa_max)

    # -- to be provided by subclasses -------------------------------------------------
    @abstractmethod
    def _cl(self, aoa: np.ndarray) -> np.ndarray:
        """Spin-free lift coefficient at checked angles ``aoa`` (rad)."""

    @abstractmethod
    def _cd(self, aoa: np.ndarray) -> np.ndarray:
        """Spin-free drag coefficient without the viscous ``sqrt(nu/v)`` term."""

    @abstractmethod
    def _cop_m(self, aoa: np.ndarray) -> np.ndarray:
        """Spin-free centre of pressure (m behind the leading edge)."""

    @abstractmethod
    def _pieces(self):
        """Return ``(breaks, cl_coef, cd_coef, cop_coef)`` in scipy PPoly form (COP in m)."""

    @property
    def cd_viscous_coef(self) -> float:
        """Coefficient of ``sqrt(nu / v)`` added to CD (0: no speed-dependent drag)."""
        return 0.0

    @property
    def shear_coef(self) -> float:
        """Coefficient of the wall-shear law (Blasius on :attr:`reference_length`)."""
        return blasius_shear_coef(self.reference_length)

    # -- public API -------------------------------------------------------------------
    def _check_aoa(self, aoa) -> np.ndarray:
        """Angles of attack as a float array; reject NaN and angles outside [0, aoa_max]."""
        array = np.asarray(aoa, dtype=np.float64)
        if not np.all(np.isfinite(array)):
            raise ValueError(f"aoa: {show(aoa)} contains NaN or inf; finite angles in radians are required")
        tol = 1e-12
        if np.any(array < -tol) or np.any(array > self.aoa_max + tol):
            raise ValueError(
                f"aoa: {show(aoa)} rad is outside the model {self.name!r}, "
                f"which covers 0 to {show(self.aoa_max)} rad"
            )
        return np.clip(array, 0.0, self.aoa_max)

    def _spin_factor(self, row: int, spin) -> np.ndarray:
        """Multiplicative correction of one row of :attr:`spin_poly` at ``spin`` (rad/s)."""
        w = np.asarray(spin, dtype=np.float64)
        if not np.all(np.isfinite(w)):
            raise ValueError(
                f"spin: {show(spin)} contains NaN or inf; a finite spin rate in rad/s is required"
            )
        w = np.clip(w, -self.spin_max, self.spin_max)
        c = self.spin_poly[row]
        return c[0] + w * (c[1] + w * (c[2] + w * c[3]))

    def cl(self, aoa, spin=0.0):
        """Lift coefficient on :attr:`reference_area`.

        Parameters
        ----------
        aoa : float or array_like
            Angle of attack (rad), within ``[0, aoa_max]``.
        spin : float or array_like, optional
            Spin rate (rad/s) for the multiplicative spin correction.

        Returns
        -------
        ndarray or float
            The lift coefficient (dimensionless).
        """
        a = self._check_aoa(aoa)
        return self._cl(a) * self._spin_factor(SPIN_CL, spin)

    def cd(self, aoa, speed=None, spin=0.0, nu=NU_AIR):
        """Drag coefficient on :attr:`reference_area`.

        Parameters
        ----------
        aoa : float or array_like
            Angle of attack (rad).
        speed : float or array_like, optional
            Airspeed (m/s).  Only used for the viscous term
            ``cd_viscous_coef * sqrt(nu / speed)`` (Tarr's eq:dragTarr);
            ``None`` omits that term.  Tables already contain the viscous
            drag at their reference Reynolds number and ignore ``speed``.
        spin : float or array_like, optional
            Spin rate (rad/s); the factor multiplies the whole CD.
        nu : float, optional
            Kinematic viscosity (m^2/s), only used with ``speed``.

        Returns
        -------
        ndarray or float
            The drag coefficient (dimensionless).
        """
        a = self._check_aoa(aoa)
        value = self._cd(a)
        if speed is not None and self.cd_viscous_coef > 0.0:
            v = np.asarray(speed, dtype=np.float64)
            if not np.all(np.isfinite(v)) or np.any(v <= 0):
                raise InputError("speed", f"{show(speed)} is not allowed; finite speeds > 0 m/s are required")
            value = value + self.cd_viscous_coef * np.sqrt(check.positive("nu", nu) / v)
        return value * self._spin_factor(SPIN_CD, spin)

    def cop(self, aoa, spin=0.0):
        """Centre of pressure in metres behind the leading edge, on the ring axis.

        Parameters
        ----------
        aoa : float or array_like
            Angle of attack (rad).
        spin : float or array_like, optional
            Spin rate (rad/s) for the multiplicative COP correction.
        """
        a = self._check_aoa(aoa)
        return self._cop_m(a) * self._spin_factor(SPIN_COP, spin)

    def wall_shear(self, surface_speed, rho=RHO_AIR, nu=NU_AIR):
        """Mean wall shear stress (Pa) for the spin decay (eq:RotDecreaseEquation).

        Laminar flat-plate mean skin friction (Blasius, ``Cf = 1.328 /
        sqrt(Re_L)``) on the resultant surface speed, with ``L`` the
        :attr:`reference_length`.  It replaces the paper's Sliding Mesh wall
        shear stresses, which are not published.

        Parameters
        ----------
        surface_speed : float or array_like
            Resultant speed of the air over the surface,
            ``sqrt((omega r_a)**2 + v**2)`` (m/s), >= 0.
        rho : float, optional
            Air density (kg/m^3).
        nu : float, optional
            Kinematic viscosity (m^2/s).
        """
        u = np.asarray(surface_speed, dtype=np.float64)
        if not np.all(np.isfinite(u)) or np.any(u < 0):
            raise ValueError(
                f"surface_speed: {show(surface_speed)} is not allowed; finite speeds >= 0 m/s are required"
            )
        rho = check.positive("rho", rho)
        nu = check.positive("nu", nu)
        return self.shear_coef * rho * math.sqrt(nu) * u**1.5

    def evaluate_deg(self, aoa_deg, speed=None, spin=0.0, nu=NU_AIR) -> dict:
        """Evaluate the model at angles given in degrees (a convenience at the edge).

        Returns
        -------
        dict
            ``{"aoa_deg", "cl", "cd", "cop_m", "cop_fraction"}`` as arrays.
        """
        deg = np.atleast_1d(np.asarray(aoa_deg, dtype=np.float64))
        a = np.deg2rad(deg)
        cop = np.atleast_1d(self.cop(a, spin))
        return {
            "aoa_deg": deg,
            "cl": np.atleast_1d(self.cl(a, spin)),
            "cd": np.atleast_1d(self.cd(a, speed, spin, nu)),
            "cop_m": cop,
            "cop_fraction": cop / self.reference_length,
        }

    def kernel(self) -> AeroKernel:
        """Compile the model into the arrays the flight core evaluates.

        Returns
        -------
        AeroKernel
            Piecewise cubic CL, CD and COP (m) over ``[0, aoa_max]`` rad,
            the spin corrections, the viscous drag and wall-shear
            coefficients.
        """
        # a model does not change once built (for_geometry makes a copy), so the
        # kernel is built once per geometry and option set: simulate() asks for it every flight
        key = (self.reference_area, self.reference_length, self.beyond_90, self.spin_max, self.aoa_max)
        cache = self.__dict__.setdefault("_kernel_cache", {})
        if key not in cache:
            cache[key] = self._build_kernel()
        return cache[key]

    def _build_kernel(self) -> AeroKernel:
        from ringwing.core.aerokernel import make_kernel, mirrored_pieces

        breaks, cl_coef, cd_coef, cop_coef = self._pieces()
        options = {
            "reference_area": self.reference_area,
            "cd_viscous_coef": self.cd_viscous_coef,
            "shear_coef": self.shear_coef,
            "aoa_max": self.aoa_max,
            "spin_poly": self.spin_poly,
            "spin_max": self.spin_max,
        }
        # CL at 90 deg from the last piece (no scipy needed)
        cl_90 = float(np.polyval(np.atleast_2d(cl_coef)[:, -1], breaks[-1] - breaks[-2]))
        if (
            self.beyond_90 == "mirror"
            and abs(self.aoa_max - math.pi / 2) < 1e-12
            and abs(cl_90) <= MIRROR_CL_TOLERANCE
        ):
            if abs(breaks[-1] - math.pi / 2) > 1e-12:
                raise ValueError("mirror_beyond_90: the kernel must end exactly at 90 deg")
            # the kernel over 0 to 180 deg made at once (core.aerokernel.mirror_beyond_90's
            # symmetry): no kernel to 90 deg first, copied again (a 1M-row table: 0.2 s less)
            mirrored = mirrored_pieces(breaks, cl_coef, cd_coef, cop_coef, self.reference_length)
            return make_kernel(*mirrored, **{**options, "aoa_max": math.pi}, copy=False)
        return make_kernel(breaks, cl_coef, cd_coef, cop_coef, **options)

    def for_geometry(self, reference_area: float, reference_length: float) -> AeroModel:
        """The same non-dimensional model on another reference area and length.

        Coefficients are non-dimensional and the COP (for tables) and the
        wall-shear length scale with the reference length, so a geometrically
        similar ring of other size flies with the same table (its Reynolds
        number differs; the paper neglects that too, section 'Aerodynamic
        Forces').
        """
        clone = copy.copy(self)
        clone._kernel_cache = {}
        clone.reference_area = check.positive("reference_area", reference_area)
        clone.reference_length = check.positive("reference_length", reference_length)
        if clone.family is not None:
            clone.family = clone.family.for_geometry(clone.reference_area, clone.reference_length)
        return clone

    def __repr__(self) -> str:
        return (
            f"{type(self).__name__}(name={self.name!r}, reference_area={show(self.reference_area)}, "
            f"reference_length={show(self.reference_length)})"
        )
