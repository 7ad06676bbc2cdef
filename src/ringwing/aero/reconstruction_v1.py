"""Version 1 of the reconstructed X-Zylo tables (``k-omega-sst@1``, ``transition-sst@1``).

Superseded by :mod:`ringwing.aero.reconstruction` (version 2, the default);
kept unchanged so that the version-1 files stay reproducible and studies
saved with them rerun to the same numbers.  What version 2 changes and why
is in docs/aero.md.

Reconstruction of the paper's X-Zylo CFD tables from its published numbers.

The paper's CL, CD and COP curves (fig:results) are only drawn, not listed.
The two shipped tables (k-omega-SST, the default, and Transition SST) are
rebuilt here from the numbers the text does publish and the theory it cites;
nothing is tuned to the measured flights.  Run::

    python -m ringwing.aero.reconstruction_v1

to rewrite ``data/xzylo_k_omega_sst_v1.csv`` and ``data/xzylo_transition_sst_v1.csv``.

Design (k-omega-SST), every parameter a constant below
-------------------------------------------------------
* Lift, attached flow: exactly Weissinger's slope (eq:liftWeissinger) up to
  :data:`ALPHA_LINEAR`; above it the slope falls smoothly (smoothstep) to a
  second value ``a1`` reached at 5 deg, ``a1`` solved so that CL(5 deg) is the
  M2 value of tab:MeshStudy.
* Drag, attached flow: ``CD0 + lam/2 * CL_W**2`` (eq:dragPIVKO as printed,
  on d*l, with Weissinger's CL: the paper says it matches the CFD induced
  drag below 5 deg) plus a profile-drag rise ``K_P * t**3`` starting at
  :data:`ALPHA_LINEAR` (``t`` = 1 at 5 deg), ``K_P`` solved so that CD(5 deg)
  is the M2 value.  ``CD0`` follows from Tarr's viscous drag being 42 % of it
  (section 'Results').
* Separation from :data:`ALPHA_SEP` (about 8 deg), complete at
  :data:`ALPHA_FULL_SEP`: the slopes dCL/dalpha and dCD/dalpha blend
  smoothly from the attached branch into a separated branch with the
  pressure force normal to the ring axis (a thin ring wall carries no axial
  pressure force): ``CN = CN90 sin(a) + R cos(a)`` and an axial friction
  ``CD0 cos(a)``, so ``CL = cos(a) (CN - CD0 sin(a))`` and ``CD = sin(a) CN +
  CD0 cos(a)**2``.  ``R`` (the lift kept from the attached flow) is solved so
  that CL(90 deg) = 0, the symmetry of a ring at 90 deg.  This gives the
  "biplane-like" second, smaller lift slope and the steep drag rise.
* COP: ``c(a) = 1/2 - (1/2 - c0) exp(-(a/a_c)**2)`` (fraction of the chord),
  ``c0`` and ``a_c`` solved so that c(5 deg) is the M2 value and the COP
  passes the painted ring's COM (13.0 mm) at 6.5 deg (discussion of
  fig:allResultPlots b); it then passes the plain ring's COM (12.2 mm) near
  5.2 deg (section 'Sideways Drift') and tends to half chord at 90 deg.

Transition SST
--------------
Same lift design with the separation 0.4 deg later ("both turbulence models
differ in the prediction of the flow separation, however not
significantly"); drag ``CD_K - (CD0_K - CD0_T) exp(-(a/a_h)**2)`` with
``CD0_T`` from Tarr's viscous drag being 56 % of it, and ``a_h`` solved from
Hirata et al.'s point: 41 % below k-omega-SST and 27 % below Transition SST
at 2 deg means ``CD_T(2)/CD_K(2) = 0.59/0.73``; COP 1 % behind that of
k-omega-SST at small angles, converging at large ones.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from . import separation
from .analytic import weissinger_slope
from .paper_numbers import (  # noqa: F401  (re-exported: the tests and the family read them here)
    ALPHA_HIRATA,
    ALPHA_M2,
    CD0_K,
    CD0_T,
    CD_M2,
    CD_TARR_VISCOUS,
    CHORD,
    CL_M2,
    COP_M2,
    DIAMETER,
    HIRATA_CD_RATIO,
    LAMBDA,
    NU_REF,
    REFERENCE_AREA,
    REYNOLDS,
    REYNOLDS_PAPER_BOX,
    TARR_SHARE_K,
    TARR_SHARE_T,
    V_REF,
)
from .table import AeroTable

# -- design parameters ----------------------------------------------------------------------
#: Weissinger's lift slope (1/rad), eq:liftWeissinger: 4.454.
A_WEISSINGER = weissinger_slope(LAMBDA)
#: Below this angle CL follows eq:liftWeissinger exactly ("difference in lift
#: slope ... less than 1 %", section 'Results'), and CD follows eq:dragPIVKO.
ALPHA_LINEAR = math.radians(2.0)
#: The softening of the lift slope is complete at the M2 angle, so that the
#: one published lift value fixes it.
ALPHA_SOFT_END = ALPHA_M2
#: Onset of flow separation, "from about 8 deg" (discussion of
#: fig:allResultPlots o: "after an AoA of approximately 10 deg ... flow
#: separation"; fig:pathlines: small below 10 deg).
ALPHA_SEP = math.radians(8.0)
#: Large separation reached (fig:pathlines: the bubble grows outwards above 10 deg).
ALPHA_FULL_SEP = math.radians(14.0)
#: Normal-force coefficient at 90 deg on d*l (the projected area there).  Not
#: in the paper: Hoerner's flat-plate value for a rectangle of aspect ratio
#: about 2 (d/l = 1.78), CN ~ 1.2.
CN_90 = 1.2
#: Transition SST separates slightly later (section 'Results', see module docstring).
TRANSITION_SEP_DELAY = math.radians(0.4)
#: Relative COP offset of Transition SST at small angles (the paper bounds
#: the difference by 4 % above 1 deg; 1 % keeps the torque flip of both
#: models near 6.5 deg, fig:allResultPlots b).
TRANSITION_COP_OFFSET = 0.01
#: COMs (m behind the leading edge): painted ring (section 'Preparatory
#: Measurements': 13.0 mm) and plain ring (12.2 mm; the box prints 1.22 mm).
COM_PAINTED, COM_PLAIN = 0.0130, 0.0122
#: AoA at which the COP passes the painted ring's COM (fig:allResultPlots b).
ALPHA_FLIP_PAINTED = math.radians(6.5)
#: COP fraction at 90 deg (symmetric crossflow on the chord).
COP_90 = 0.5
#: Spin corrections at 5 deg, factor 1 + DELTA (w / W_REF)**2, AoA independent
#: (section 'Influence of the Model's Rotation' computes only 5 deg and
#: publishes no numbers; launches spin at up to 63 Hz, tab:LaunchComparisonStats).
#: The quadratic shape follows the lengthening of the air's path over the
#: chord, sqrt(1 + (w r / v)**2) - 1 ~ (w r / v)**2 / 2, and keeps the
#: correction independent of the spin direction.
SPIN_REF = 2 * math.pi * 50.0
SPIN_DELTA_CL, SPIN_DELTA_CD, SPIN_DELTA_COP = 0.01, 0.06, 0.005

#: AoA grid (deg): 0.5 deg steps to 20 deg, then coarser to 90 deg.
GRID_DEG = np.concatenate(
    (
        np.arange(0.0, 20.0, 0.5),
        np.arange(20.0, 30.0, 1.0),
        np.arange(30.0, 50.0, 2.0),
        np.arange(50.0, 90.1, 5.0),
    )
)
DATA_DIR = Path(__file__).with_name("data")
#: Version of the tables this module builds (table names carry it: ``k-omega-sst@1``).
VERSION = 1
FILES = {
    f"k-omega-sst@{VERSION}": "xzylo_k_omega_sst_v1.csv",
    f"transition-sst@{VERSION}": "xzylo_transition_sst_v1.csv",
}


# -- building blocks ------------------------------------------------------------------------
# the same smoothstep as version 2 (ringwing.aero.separation)
_smoothstep = separation.smoothstep
_smoothstep_integral = separation.smoothstep_integral


_DELTA_SOFT = ALPHA_SOFT_END - ALPHA_LINEAR
#: Second attached-flow lift slope (1/rad), from CL(5 deg) = CL_M2.
A_SOFT = A_WEISSINGER - (A_WEISSINGER * ALPHA_M2 - CL_M2) / (_DELTA_SOFT * 0.5)
#: Induced drag of eq:dragPIVKO (as printed) with Weissinger's CL at 5 deg: 0.0425.
CD_INDUCED_M2 = LAMBDA / 2 * (A_WEISSINGER * ALPHA_M2) ** 2
#: Profile-drag rise at 5 deg, from CD(5 deg) = CD_M2.
K_PROFILE = CD_M2 - CD0_K - CD_INDUCED_M2


def cl_attached(a):
    """Attached-flow lift (see the module docstring)."""
    a = np.asarray(a, dtype=np.float64)
    t = (a - ALPHA_LINEAR) / _DELTA_SOFT
    return A_WEISSINGER * a - (A_WEISSINGER - A_SOFT) * _DELTA_SOFT * _smoothstep_integral(t)


def _cl_attached_slope(a):
    return A_WEISSINGER - (A_WEISSINGER - A_SOFT) * _smoothstep((a - ALPHA_LINEAR) / _DELTA_SOFT)


def cd_attached(a, cd0=CD0_K):
    """Attached-flow drag: CD0 + eq:dragPIVKO (as printed, Weissinger CL) + profile rise."""
    a = np.asarray(a, dtype=np.float64)
    t = np.maximum((a - ALPHA_LINEAR) / _DELTA_SOFT, 0.0)
    return cd0 + LAMBDA / 2 * (A_WEISSINGER * a) ** 2 + K_PROFILE * t**3


def _cd_attached_slope(a):
    t = max((a - ALPHA_LINEAR) / _DELTA_SOFT, 0.0)
    return LAMBDA * A_WEISSINGER**2 * a + 3.0 * K_PROFILE * t * t / _DELTA_SOFT


class _Separated:
    """Lift and drag with the separation blend for one pair of separation angles."""

    def __init__(self, alpha_sep: float, alpha_full: float, cd0: float = CD0_K):
        from scipy.integrate import quad

        self.sep, self.full, self.cd0 = alpha_sep, alpha_full, cd0
        self._quad = quad
        # CL(90 deg) = 0 fixes R (the lift branch is linear in R).
        i0 = self._blend_integral(self._cl_slope_r0, self.full)
        i1 = self._blend_integral(lambda a: 0.0, self.full, sep_part=lambda a: -math.sin(2 * a))
        c0 = float(cl_attached(self.sep)) + i0 - self._cl_sep(self.full, 0.0)
        c1 = i1 - self._cl_sep(self.full, 1.0) + self._cl_sep(self.full, 0.0)
        self.R = -c0 / c1

    def _w(self, a):
        return 1.0 - float(_smoothstep((a - self.sep) / (self.full - self.sep)))

    def _blend_integral(self, sep_slope, upper, sep_part=None, att_slope=_cl_attached_slope):
        if sep_part is not None:  # integral of (1 - w) * sep_part only
            f = lambda a: (1.0 - self._w(a)) * sep_part(a)  # noqa: E731
        else:
            f = lambda a: self._w(a) * att_slope(a) + (1.0 - self._w(a)) * sep_slope(a)  # noqa: E731
        value, _ = self._quad(f, self.sep, upper, epsabs=1e-14, epsrel=1e-13, limit=200)
        return value

    def _cl_slope_r0(self, a):
        return (CN_90 - self.cd0) * math.cos(2 * a)

    def _cl_sep(self, a, r):
        return math.cos(a) * (CN_90 * math.sin(a) + r * math.cos(a) - self.cd0 * math.sin(a))

    def _cd_sep(self, a):
        return math.sin(a) * (CN_90 * math.sin(a) + self.R * math.cos(a)) + self.cd0 * math.cos(a) ** 2

    def _cl_slope(self, a):
        return (CN_90 - self.cd0) * math.cos(2 * a) - self.R * math.sin(2 * a)

    def _cd_slope(self, a):
        return (CN_90 - self.cd0) * math.sin(2 * a) + self.R * math.cos(2 * a)

    def cl(self, a: float) -> float:
        if a <= self.sep:
            return float(cl_attached(a))
        value = float(cl_attached(self.sep)) + self._blend_integral(self._cl_slope, min(a, self.full))
        if a > self.full:
            value += self._cl_sep(a, self.R) - self._cl_sep(self.full, self.R)
        return value

    def cd(self, a: float) -> float:
        if a <= self.sep:
            return float(cd_attached(a, self.cd0))
        value = float(cd_attached(self.sep, self.cd0)) + self._blend_integral(
            self._cd_slope, min(a, self.full), att_slope=_cd_attached_slope
        )
        if a > self.full:
            value += self._cd_sep(a) - self._cd_sep(self.full)
        return value


def _solve_cop():
    """``c0`` and ``a_c`` of the COP law from c(5 deg) = COP_M2 and c(6.5 deg) = COM_PAINTED / l."""
    r1 = COP_90 - COP_M2
    r2 = COP_90 - COM_PAINTED / CHORD
    a_c = math.sqrt((ALPHA_FLIP_PAINTED**2 - ALPHA_M2**2) / math.log(r1 / r2))
    c0 = COP_90 - r1 * math.exp((ALPHA_M2 / a_c) ** 2)
    return c0, a_c


COP_0, ALPHA_COP = _solve_cop()


def cop_fraction_k(a):
    """k-omega-SST COP (fraction of the chord behind the leading edge)."""
    a = np.asarray(a, dtype=np.float64)
    return COP_90 - (COP_90 - COP_0) * np.exp(-((a / ALPHA_COP) ** 2))


def cop_fraction_t(a):
    """Transition SST COP: :data:`TRANSITION_COP_OFFSET` behind k-omega-SST at small angles."""
    a = np.asarray(a, dtype=np.float64)
    return cop_fraction_k(a) * (1.0 + TRANSITION_COP_OFFSET * np.exp(-((a / ALPHA_COP) ** 2)))


def _solve_transition_drag_width() -> float:
    """Width ``a_h`` of the Gaussian CD0 difference from Hirata's CD ratio at 2 deg."""
    cd_k2 = float(cd_attached(ALPHA_HIRATA, CD0_K))
    h2 = (1.0 - HIRATA_CD_RATIO) * cd_k2 / (CD0_K - CD0_T)
    return ALPHA_HIRATA / math.sqrt(-math.log(h2))


ALPHA_TRANSITION_DRAG = _solve_transition_drag_width()


#: The spin corrections are held constant above the fastest launch of the paper
#: (launch 4, 63 +- 3 Hz, tab:LaunchComparisonStats): the polynomial is a
#: documented choice and is not extrapolated past the spins it was chosen for.
SPIN_CORRECTION_MAX_HZ = 63.0


def spin_poly() -> np.ndarray:
    """The (3, 4) spin corrections (rows CL, CD, COP) of both tables."""
    poly = np.zeros((3, 4))
    poly[:, 0] = 1.0
    poly[:, 2] = np.array([SPIN_DELTA_CL, SPIN_DELTA_CD, SPIN_DELTA_COP]) / SPIN_REF**2
    return poly


# -- the tables -----------------------------------------------------------------------------
_COMMON_PROVENANCE = f"""\
Reconstruction, not CFD output: the paper (Theoretical and Experimental Investigation into the flight of an
X-Zylo) draws its CFD curves (fig:results) but lists only the mesh study at 5 deg. Built by
ringwing.aero.reconstruction from published statements only (never tuned to flight distances):
- k-omega-SST at 5 deg, mesh M2 (tab:MeshStudy): CL 0.3702, CD 0.08474, COP 22.24 % of the chord.
- lift slope below 2 deg = Weissinger eq:liftWeissinger (lam = 54.5/97) {A_WEISSINGER:.4f} /rad
  ('Results': < 1 %).
- CD0 from Tarr's viscous drag eq:dragTarr at 17.35 m/s (0.01670) = 42 % (k-omega-SST) / 56 %
  (Transition SST).
- drag rise below 5 deg = eq:dragPIVKO as printed (lam/2 CL_W^2 on d*l): 0.04244 at 5 deg vs CFD 0.04498.
- separation from 8 deg, complete at 14 deg; second (biplane-like) lift slope; normal force CN90 = 1.2
  (assumed, Hoerner flat plate) at 90 deg; CL(90 deg) = 0 by symmetry.
- COP c = 0.5 - (0.5 - c0) exp(-(a/a_c)^2) through 22.24 % at 5 deg and the painted ring's COM 13.0 mm at
  6.5 deg (fig:allResultPlots b); passes the plain ring's COM 12.2 mm near 5.2 deg ('Sideways Drift').
  Conflict: the text says the COP 'moves upstream' with AoA, but COP(5 deg) = 12.12 mm lies ahead of the
  COM it passes at 6.5 deg, so the COP must move downstream; the numbers are followed.
- spin: factors 1 + delta (w / 2 pi 50 Hz)^2 with delta CL 1 %, CD 6 %, COP 0.5 % (assumed; the paper's
  Sliding Mesh fit at 5 deg is not published), applied at every AoA.
- wall shear (spin decay): laminar flat plate (Blasius) on the mean chord; Sliding Mesh values unpublished.
- Reynolds number 17.35*0.0545/1.516e-5 = {REYNOLDS:.4g}; the paper's 'Relevant Data' box prints 7.5e4."""


def _metadata() -> dict:
    return {
        "generator": "python -m ringwing.aero.reconstruction_v1",
        "table_version": str(VERSION),
        "diameter_m": f"{DIAMETER:.10g}",
        "kinematic_viscosity_m2_s": f"{NU_REF:.10g}",
        "reynolds_number_paper_box": f"{REYNOLDS_PAPER_BOX:.10g}",
        "spin_correction_max_hz": f"{SPIN_CORRECTION_MAX_HZ:.10g}",
    }


def build_tables() -> dict[str, AeroTable]:
    """Build the two reconstructed X-Zylo tables, keyed by model name."""
    grid = np.deg2rad(GRID_DEG)
    k = _Separated(ALPHA_SEP, ALPHA_FULL_SEP)
    t = _Separated(ALPHA_SEP + TRANSITION_SEP_DELAY, ALPHA_FULL_SEP + TRANSITION_SEP_DELAY)
    cl_k = np.array([k.cl(a) for a in grid])
    cd_k = np.array([k.cd(a) for a in grid])
    cl_t = np.array([t.cl(a) for a in grid])
    cd_t = np.array([t.cd(a) for a in grid]) - (CD0_K - CD0_T) * np.exp(
        -((grid / ALPHA_TRANSITION_DRAG) ** 2)
    )
    common = dict(
        reference_area=REFERENCE_AREA,
        reference_length=CHORD,
        reynolds_number=REYNOLDS,
        reference_velocity=V_REF,
        spin_poly=spin_poly(),
        metadata=_metadata(),
    )
    extra_t = (
        "\n- Transition SST: separation 0.4 deg later; CD = CD_K - (CD0_K - CD0_T) exp(-(a/a_h)^2)"
        "\n  with a_h from Hirata et al. at 2 deg (41 % below k-omega-SST, 27 % below Transition SST:"
        "\n  CD_T/CD_K = 0.59/0.73);"
        "\n  COP 1 % behind k-omega-SST at small AoA (paper: < 4 % above 1 deg)."
    )
    return {
        f"k-omega-sst@{VERSION}": AeroTable(
            grid,
            cl_k,
            cd_k,
            cop_fraction_k(grid),
            name=f"k-omega-sst@{VERSION}",
            turbulence_model="k-omega-SST",
            provenance=_COMMON_PROVENANCE,
            **common,
        ),
        f"transition-sst@{VERSION}": AeroTable(
            grid,
            cl_t,
            cd_t,
            cop_fraction_t(grid),
            name=f"transition-sst@{VERSION}",
            turbulence_model="Transition SST",
            provenance=_COMMON_PROVENANCE + extra_t,
            **common,
        ),
    }


def write_tables(directory=DATA_DIR) -> list[Path]:
    """Write the reconstructed tables as CSV files into ``directory``; return the paths."""
    from .table import write_table_files

    return write_table_files(build_tables(), FILES, directory)


def main(argv=None) -> int:
    """``python -m ringwing.aero.reconstruction_v1 --out DIR``: rebuild the tables into DIR."""
    from .table import rebuild_main

    return rebuild_main(write_tables, "the version-1 X-Zylo tables", argv)


if __name__ == "__main__":  # pragma: no cover
    raise SystemExit(main())
