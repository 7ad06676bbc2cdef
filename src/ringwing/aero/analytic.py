"""Analytic ring-wing theories cited by the paper (section 'Theoretical Approximations').

All coefficients here are on ``S = d*l`` (outer diameter times mean chord),
the paper's reference area, unless a function says otherwise; ``lam = l/d``
is the paper's aspect ratio (chord over diameter; some literature uses the
reciprocal).  Angles are in radians.

Induced drag conventions (eq:dragPIVKO)
---------------------------------------
The paper prints ``CD = lam/2 * CL**2`` with ``S = d*l``.  Lifting-line
theory for an ideal ring of diameter ``d`` gives ``D_i = L**2 / (2 pi q
d**2)``, i.e. ``CD = CL**2 * lam / (2 pi)`` on ``d*l``; the printed form is
exact when *both* coefficients are on ``S' = pi*d*l``.  The printed form is
pi times larger on ``d*l``.  Functions take ``convention="as-printed"``
(default, because it is what reproduces the paper's statement that
eq:dragPIVKO with Weissinger's CL matches the CFD drag rise below 5 deg) or
``convention="lifting-line"``.

Tarr (eq:liftTarr, eq:dragTarr)
-------------------------------
Dividing eq:dragTarr by ``rho v**2 / 2 * d*l`` gives an induced part ``CD =
8 pi lam alpha**2`` and a viscous part ``CD = 2 pi (S_upper + S_lower)
sqrt(nu / (v l))`` (``mu / rho = nu``).  The paper prints the unit of
``nu`` as kg/m^2; it is m^2/s.
"""

from __future__ import annotations

import math

import numpy as np

from .. import _validation as check
from ..errors import InputError
from .base import NU_AIR, AeroModel

#: Tarr's velocity gradients on the upper and lower surface (eq:dragTarr),
#: computed by Tarr at 1.32 deg and 15 m/s.
TARR_S_UPPER = 0.3172
TARR_S_LOWER = 0.3466
#: Zero-lift drag of the thin-wing theories: none (they give induced drag only).
CD0_DEFAULT = 0.0
#: Centre of pressure of thin-aerofoil theory: the quarter chord.
COP_FRACTION_DEFAULT = 0.25
CONVENTIONS = ("as-printed", "lifting-line")
#: Reference areas of the literature in units of ``d*l`` (section 'Theoretical
#: Approximations': S = d l, S' = pi d l, S'' = 2 d l).
REFERENCE_AREAS = {"dl": 1.0, "pi_dl": math.pi, "2dl": 2.0}


def aspect_ratio(diameter, chord) -> float:
    """The paper's aspect ratio ``lam = l / d`` (chord over diameter)."""
    return check.positive("chord", chord) / check.positive("diameter", diameter)


def convert_coefficient(value, from_area: str = "dl", to_area: str = "pi_dl"):
    """Convert a force coefficient between reference areas.

    The force ``C * S`` is the same, so ``C_to = C_from * S_from / S_to``.

    Parameters
    ----------
    value : float or array_like
        Coefficient on ``from_area``.
    from_area, to_area : {"dl", "pi_dl", "2dl"}
        ``d*l`` (the paper's S), ``pi*d*l`` (S') or ``2*d*l`` (S'').
    """
    for field, key in (("from_area", from_area), ("to_area", to_area)):
        if key not in REFERENCE_AREAS:
            raise ValueError(f"{field}: {key!r} is not allowed; one of {tuple(REFERENCE_AREAS)} is required")
    return np.asarray(value, dtype=np.float64) * (REFERENCE_AREAS[from_area] / REFERENCE_AREAS[to_area])


def _check_lam(lam) -> float:
    return check.positive("lam", lam)


def _check_convention(convention: str) -> float:
    """Factor ``k`` of ``CD = k * CL**2`` on d*l for ``lam = 1`` (multiplied by lam)."""
    if convention == "as-printed":
        return 0.5
    if convention == "lifting-line":
        return 0.5 / math.pi
    raise ValueError(f"convention: {convention!r} is not allowed; one of {CONVENTIONS} is required")


def ribner_pivko_slope(lam) -> float:
    """Lift slope (1/rad) of eq:liftRibnerPIVKO on d*l: ``pi**2 / (1 + pi lam / 2)``."""
    return math.pi**2 / (1.0 + math.pi * _check_lam(lam) / 2.0)


def cl_ribner_pivko(alpha, lam):
    """Lift coefficient of Ribner and Pivko, eq:liftRibnerPIVKO, on ``S = d*l``.

    ``CL = pi**2 alpha / (1 + pi lam / 2)``; the paper's first printed form
    ``(2d/(pi l)) / (1 + 2d/(pi l)) * pi**2 alpha`` is the same expression.
    """
    return ribner_pivko_slope(lam) * np.asarray(alpha, dtype=np.float64)


def cd_pivko(cl, lam, convention: str = "as-printed"):
    """Induced drag coefficient of Pivko, eq:dragPIVKO, on ``S = d*l``.

    Parameters
    ----------
    cl : float or array_like
        Lift coefficient on ``d*l``.
    lam : float
        Aspect ratio ``l / d``.
    convention : {"as-printed", "lifting-line"}
        ``"as-printed"``: ``CD = lam/2 * CL**2`` as eq:dragPIVKO prints it on
        ``d*l``; ``"lifting-line"``: ``CD = lam/(2 pi) * CL**2``, the ideal
        ring of lifting-line theory (equal to the printed form on ``pi*d*l``).
    """
    return _check_convention(convention) * _check_lam(lam) * np.asarray(cl, dtype=np.float64) ** 2


def weissinger_slope(lam) -> float:
    """Lift slope (1/rad) of eq:liftWeissinger on d*l.

    ``pi**2 / (1 + pi lam / 2 + lam arctan(1.2 lam))``; 4.454 /rad for the
    X-Zylo (lam = 54.5/97: denominator 2.2159).
    """
    lam = _check_lam(lam)
    return math.pi**2 / (1.0 + math.pi * lam / 2.0 + lam * math.atan(1.2 * lam))


def cl_weissinger(alpha, lam):
    """Lift coefficient of Weissinger, eq:liftWeissinger, on ``S = d*l`` (valid for lam < 5)."""
    return weissinger_slope(lam) * np.asarray(alpha, dtype=np.float64)


def cd_weissinger(alpha, lam, convention: str = "as-printed"):
    """Induced drag of Weissinger's ring: eq:dragPIVKO applied to eq:liftWeissinger.

    ``CD = lam/2 * CL_W**2`` ("as-printed") or ``lam/(2 pi) * CL_W**2``
    ("lifting-line"), on ``d*l``.
    """
    return cd_pivko(cl_weissinger(alpha, lam), lam, convention)


def cl_tarr(alpha):
    """Lift coefficient of Tarr, eq:liftTarr, on ``S = d*l``: ``4 pi alpha``."""
    return 4.0 * math.pi * np.asarray(alpha, dtype=np.float64)


def cd_tarr_induced(alpha, lam):
    """Induced drag of Tarr, eq:dragTarr, on ``d*l``.

    ``4 pi rho v^2 l^2 a^2 / (rho v^2/2 d l) = 8 pi lam a^2``.
    """
    return 8.0 * math.pi * _check_lam(lam) * np.asarray(alpha, dtype=np.float64) ** 2


def tarr_viscous_coef(chord, s_upper=TARR_S_UPPER, s_lower=TARR_S_LOWER) -> float:
    """Coefficient ``k`` of Tarr's viscous drag ``CD = k sqrt(nu / v)`` on d*l (eq:dragTarr).

    ``k = 2 pi (S_upper + S_lower) / sqrt(l)``; this is the kernel's
    ``cd_viscous_coef``.
    """
    s_upper = check.non_negative("s_upper", s_upper)
    s_lower = check.non_negative("s_lower", s_lower)
    return 2.0 * math.pi * (s_upper + s_lower) / math.sqrt(check.positive("chord", chord))


def cd_tarr_viscous(speed, chord, nu=NU_AIR, s_upper=TARR_S_UPPER, s_lower=TARR_S_LOWER):
    """Viscous drag of Tarr, eq:dragTarr, on d*l: ``2 pi (S_u + S_l) sqrt(nu / (v l))``.

    0.01670 for the X-Zylo (l = 54.5 mm) at 17.35 m/s and nu = 1.516e-5 m^2/s.
    """
    v = np.asarray(speed, dtype=np.float64)
    if not np.all(np.isfinite(v)) or np.any(v <= 0):
        raise InputError("speed", f"{speed!r} is not allowed; finite speeds > 0 m/s are required")
    return tarr_viscous_coef(chord, s_upper, s_lower) * np.sqrt(check.positive("nu", nu) / v)


# -- Hirata et al. ------------------------------------------------------------------------
#: Hirata et al.'s single published point, as the paper reports it relative to
#: its CFD (section 'Results'): at 2 deg their lift is 40 % lower than both
#: SST models and their drag 41 % lower than k-omega-SST and 27 % lower than
#: Transition SST.  Their model (l = 60 mm, d = 100 mm) was scaled by the
#: paper to the X-Zylo's dimensions; the raw values are not given.
HIRATA = {
    "aoa_deg": 2.0,
    "cl_lower_than_cfd": {"k-omega-sst": 0.40, "transition-sst": 0.40},
    "cd_lower_than_cfd": {"k-omega-sst": 0.41, "transition-sst": 0.27},
    "model_chord_m": 0.060,
    "model_diameter_m": 0.100,
    "source": "Hirata et al. (HirataXZylo), as compared in section 'Results' (sec:CFD_results)",
}


def hirata_implied(table, turbulence_model: str | None = None) -> dict:
    """Hirata et al.'s CL and CD at 2 deg implied by a CFD table.

    Assumption: the paper's "difference of x %" is relative to its CFD value,
    with Hirata lower, i.e. ``C_Hirata = (1 - x) * C_CFD``.

    Parameters
    ----------
    table : AeroModel
        A table of one of the paper's turbulence models.
    turbulence_model : {"k-omega-sst", "transition-sst"}, optional
        Which percentages to use; default ``table.name`` without its version
        (``k-omega-sst@2`` -> ``k-omega-sst``).
    """
    key = turbulence_model or str(getattr(table, "name", "")).split("@", 1)[0]
    if key not in HIRATA["cd_lower_than_cfd"]:
        allowed = tuple(HIRATA["cd_lower_than_cfd"])
        raise ValueError(f"turbulence_model: {key!r} is not allowed; one of {allowed} is required")
    alpha = math.radians(HIRATA["aoa_deg"])
    return {
        "aoa_deg": HIRATA["aoa_deg"],
        "cl": (1.0 - HIRATA["cl_lower_than_cfd"][key]) * float(table.cl(alpha)),
        "cd": (1.0 - HIRATA["cd_lower_than_cfd"][key]) * float(table.cd(alpha)),
    }


# -- models -------------------------------------------------------------------------------
class RingWingTheory(AeroModel):
    """Base of the analytic models: linear CL, quadratic CD, constant COP.

    Parameters
    ----------
    diameter : float
        Outer diameter ``d`` (m).
    chord : float
        Mean chord ``l`` (m); reference length.
    cd0 : float, optional
        Zero-lift drag coefficient added to the induced drag (default 0:
        the theories give induced drag only).
    cop_fraction : float, optional
        Centre of pressure as a fraction of the chord behind the leading edge
        (default 0.25, the quarter chord of thin-aerofoil theory; the
        theories do not give one).
    spin_poly : array_like, shape (3, 4), optional
        Spin corrections (default none): polynomial coefficients in the spin rate (rad/s)
        of a dimensionless factor, as for :class:`~ringwing.aero.table.AeroTable`.
    aoa_max : float, optional
        Largest angle (rad) the kernel covers (default pi/2; the theories are
        small-angle results, this only lets a flight run).
    """

    label = ""

    def __init__(
        self,
        diameter,
        chord,
        *,
        cd0=CD0_DEFAULT,
        cop_fraction=COP_FRACTION_DEFAULT,
        spin_poly=None,
        aoa_max=math.pi / 2,
        name: str | None = None,
    ):
        self.diameter = check.positive("diameter", diameter)
        self.chord = check.positive("chord", chord)
        self.lam = self.chord / self.diameter
        self.cd0 = check.non_negative("cd0", cd0)
        self.cop_fraction = check.non_negative("cop_fraction", cop_fraction)
        if self.cop_fraction > 1.0:
            raise ValueError(f"cop_fraction: {cop_fraction!r} is not allowed; 0 to 1 is required")
        super().__init__(
            name or self.label, self.diameter * self.chord, self.chord, spin_poly=spin_poly, aoa_max=aoa_max
        )

    @classmethod
    def from_ring(cls, ring, **kwargs):
        """Build the model from an object with ``outer_diameter`` and ``chord_mean`` (m)."""
        return cls(ring.outer_diameter, ring.chord_mean, **kwargs)

    # CL = slope * alpha ; CD = cd0 + k2 * alpha**2 (both exact polynomials).
    @property
    def lift_slope(self) -> float:
        """dCL/dalpha (1/rad) on d*l."""
        raise NotImplementedError

    @property
    def drag_k2(self) -> float:
        """Coefficient of ``alpha**2`` in CD."""
        raise NotImplementedError

    def _cl(self, aoa):
        return self.lift_slope * aoa

    def _cd(self, aoa):
        return self.cd0 + self.drag_k2 * aoa**2

    def _cop_m(self, aoa):
        return np.full_like(aoa, self.cop_fraction * self.chord, dtype=np.float64)

    def _pieces(self):
        # One exact polynomial piece over [0, aoa_max] (PPoly: highest power first).
        breaks = np.array([0.0, self.aoa_max])
        cl = np.array([[0.0], [0.0], [self.lift_slope], [0.0]])
        cd = np.array([[0.0], [self.drag_k2], [0.0], [self.cd0]])
        cop = np.array([[0.0], [0.0], [0.0], [self.cop_fraction * self.chord]])
        return breaks, cl, cd, cop


class RibnerPivko(RingWingTheory):
    """eq:liftRibnerPIVKO with the induced drag eq:dragPIVKO (``convention`` as in :func:`cd_pivko`)."""

    label = "ribner-pivko"

    def __init__(self, diameter, chord, *, convention: str = "as-printed", **kwargs):
        self._k = _check_convention(convention)
        self.convention = convention
        super().__init__(diameter, chord, **kwargs)

    @property
    def lift_slope(self) -> float:
        return ribner_pivko_slope(self.lam)

    @property
    def drag_k2(self) -> float:
        return self._k * self.lam * self.lift_slope**2


class Weissinger(RibnerPivko):
    """eq:liftWeissinger with ``CD = lam/2 CL**2`` (eq:dragPIVKO, ``convention`` as in :func:`cd_pivko`)."""

    label = "weissinger"

    @property
    def lift_slope(self) -> float:
        return weissinger_slope(self.lam)


class Tarr(RingWingTheory):
    """Tarr's eq:liftTarr and eq:dragTarr, with the viscous drag as the kernel's ``sqrt(nu/v)`` term.

    ``cd(aoa)`` without ``speed`` is the induced part only (plus ``cd0``).
    """

    label = "tarr"

    def __init__(self, diameter, chord, *, s_upper=TARR_S_UPPER, s_lower=TARR_S_LOWER, **kwargs):
        self.s_upper = check.non_negative("s_upper", s_upper)
        self.s_lower = check.non_negative("s_lower", s_lower)
        super().__init__(diameter, chord, **kwargs)

    @property
    def lift_slope(self) -> float:
        return 4.0 * math.pi

    @property
    def drag_k2(self) -> float:
        return 8.0 * math.pi * self.lam

    @property
    def cd_viscous_coef(self) -> float:
        return tarr_viscous_coef(self.chord, self.s_upper, self.s_lower)
