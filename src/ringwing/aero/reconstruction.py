"""Version 2 of the reconstructed X-Zylo CFD tables, and the family of tables around it.

The paper's CL, CD and COP curves (fig:results) are only drawn, not listed.
The shipped tables (``k-omega-sst@2``, the default, and ``transition-sst@2``)
are rebuilt here from the numbers and statements of the paper's CFD section
and results discussion; nothing is tuned to the measured distances and
times.  Run::

    python -m ringwing.aero.reconstruction

to rewrite ``data/xzylo_k_omega_sst_v2.csv``, ``data/xzylo_transition_sst_v2.csv``
and their spline coefficients.  Version 1 (:mod:`.reconstruction_v1`) stays
loadable as ``k-omega-sst@1``; docs/aero.md says what changed and why.

The statements are not enough to fix one table: the curves' shape between
and beyond the published points is free within limits.  The free shape
parameters (:data:`SHAPE_PARAMETERS`) and their admissible ranges define a
*family* of tables that all satisfy every constraint below; the shipped
table is its nominal member, and :func:`family` builds any members, many at
once, for the uncertainty studies.

Design (k-omega-SST); every number is a module constant with its source
-------------------------------------------------------------------------
* **Lift, attached flow.** The slope is exactly Weissinger's
  (eq:liftWeissinger, 4.454 /rad) from :data:`ALPHA_SOFT` = 2 deg up to the
  separation onset.  Below 2 deg it rises smoothly (smoothstep) from a lower
  value ``a0``, solved so that CL(5 deg) is the mesh-M2 value 0.3702
  (tab:MeshStudy).  This is how "the difference in lift slope of [...]
  Weissinger and the CFD simulation is less than 1 %" squares with CL(5 deg)
  lying 4.8 % below Weissinger's straight line ``4.454 a``: the lift curve is
  Weissinger's line shifted by 0.24 deg, the lift lost below 2 deg, where the
  flow at Re = 6e4 is not fully turbulent (the laminar solution fits
  Latoine's data up to 2 deg, and the two turbulence models differ by more
  than 3 % in lift only below 2 deg, sec:CFD_results).
* **Drag, attached flow.** ``CD0 + (CD(5 deg) - CD0) (a / 5 deg)**n``, the
  drag "approximately rising quadratically for higher AoA" (section 'Human
  Induced Launch') through the M2 value at 5 deg; ``n`` = 2 nominally.
  ``CD0`` follows from Tarr's viscous drag being 42 % of it
  (sec:CFD_results).  Its rise is 6.0 % above eq:dragPIVKO with
  Weissinger's CL (0.04498 against 0.04244 at 5 deg) at every angle below
  the separation, and departs from it above.
* **Separation** starts at ``sep_onset`` (10 deg nominal: "for AoA smaller
  than 10 deg this effect is small", fig:pathlines; the AoA run-away of
  launch 1 "sets in after an AoA of approximately 10 deg is exceeded",
  fig:allResultPlots o) and is complete ``sep_width`` later.  In between,
  the slopes dCL/da and dCD/da blend (smoothstep) from the attached branch
  into a separated branch whose pressure force is normal to the ring axis
  (a thin wall carries no axial pressure force): ``CN = CN90 sin a + R cos
  a`` plus the axial friction ``CD0 cos a``, ``CL = cos a (CN - CD0 sin a)``,
  ``CD = sin a CN + CD0 cos^2 a``.  ``R`` (the lift the separated flow keeps)
  is solved so that CL(90 deg) = 0, the symmetry of a ring at 90 deg.  This
  gives the "biplane-like" second, smaller lift slope.  ``CN90`` (the
  post-stall level) is not in the paper: 1.2 nominal, Hoerner's flat plate
  of aspect ratio about 2 (d/l = 1.78).  The blend integrals are evaluated by
  Gauss-Legendre quadrature at every node, vectorised over members.
* **COP**: ``c(a) = 1/2 - (1/2 - c0) exp(-(a/a_c)**p)`` (fraction of the
  chord), ``c0`` and ``a_c`` solved so that c(5 deg) is the M2 value 22.24 %
  and the COP passes the painted ring's COM (13.0 mm) at 6.5 deg (discussion
  of fig:allResultPlots b); it then passes the plain ring's COM (12.2 mm)
  near 5.2 deg, earlier, as section 'Sideways Drift' says, and tends to half
  chord at 90 deg.  ``p`` = 2 nominally.  The text also says the COP "moves
  upstream" with AoA, which its own numbers contradict (COP(5 deg) = 12.12 mm
  lies ahead of the 13.0 mm COM it passes at 6.5 deg); the numbers are
  followed.

Transition SST
--------------
The same design with: a lift that exceeds k-omega-SST's by exactly 3 % at
2 deg and less above (sec:CFD_results: "the error for the lift force only
exceeds 3 % for AoA smaller than 2 deg"; Transition SST computed the larger
lift slope in the Latoine validation), so ``a0`` is higher; separation
0.4 deg later ("both turbulence models differ in the prediction of the flow
separation, however not significantly"); drag ``CD_K - (CD0_K - CD0_T)
exp(-(a/a_h)**2)`` with ``CD0_T`` from Tarr's viscous drag being 56 % of it
(25 % below k-omega-SST at 0 deg, as sec:CFD_validation says) and ``a_h``
solved from Hirata et al.'s point: 41 % below k-omega-SST and 27 % below
Transition SST at 2 deg means ``CD_T(2)/CD_K(2) = 0.59/0.73``; the drag
difference is then below 10 % above 4 deg; COP 1 % behind k-omega-SST at
small angles, converging at large ones (< 4 % above 1 deg).

Spin corrections (both): factors ``1 + delta (w / (2 pi 50 Hz))**2`` with
delta 1 % (CL), 6 % (CD) and 0.5 % (COP), held above 63 Hz, unchanged from
version 1 (the paper publishes no numbers of its Sliding Mesh fit at 5 deg).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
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

#: Version of the tables this module builds (table names carry it: ``k-omega-sst@2``).
VERSION = 2

# -- fixed design constants ---------------------------------------------------------------------
#: Weissinger's lift slope (1/rad), eq:liftWeissinger: 4.454.
A_WEISSINGER = weissinger_slope(LAMBDA)
#: Above this angle the lift slope is Weissinger's (see the module docstring).
ALPHA_SOFT = math.radians(2.0)
#: Lift lost below ALPHA_SOFT: Weissinger's line minus CL(5 deg) (0.01849).
LIFT_DEFICIT_K = A_WEISSINGER * ALPHA_M2 - CL_M2
#: Lift slope at 0 deg (1/rad): the smoothstep ramp loses (a_W - a0) ALPHA_SOFT / 2.
A0_K = A_WEISSINGER - 2.0 * LIFT_DEFICIT_K / ALPHA_SOFT
#: Transition SST: lift 3 % above k-omega-SST at 2 deg (sec:CFD_results).
TRANSITION_LIFT_EXCESS_2DEG = 0.03
#: COMs (m behind the leading edge): painted ring (section 'Preparatory
#: Measurements': 13.0 mm) and plain ring (12.2 mm; the box prints 1.22 mm).
COM_PAINTED, COM_PLAIN = 0.0130, 0.0122
#: AoA at which the COP passes the painted ring's COM (fig:allResultPlots b).
ALPHA_FLIP_PAINTED = math.radians(6.5)
#: COP fraction at 90 deg (symmetric crossflow on the chord).
COP_90 = 0.5
#: Transition SST separates slightly later (sec:CFD_results, see the module docstring).
TRANSITION_SEP_DELAY_DEG = 0.4
#: Relative COP offset of Transition SST at small angles (the paper bounds
#: the difference by 4 % above 1 deg; 1 % keeps the torque flip of both
#: models near 6.5 deg, fig:allResultPlots b).
TRANSITION_COP_OFFSET = 0.01
#: Spin corrections, factor 1 + DELTA (w / SPIN_REF)**2 at every AoA (unchanged from version 1).
SPIN_REF = 2 * math.pi * 50.0
SPIN_DELTA_CL, SPIN_DELTA_CD, SPIN_DELTA_COP = 0.01, 0.06, 0.005
#: The spin corrections are held constant above the fastest launch of the paper
#: (launch 4, 63 +- 3 Hz, tab:LaunchComparisonStats).
SPIN_CORRECTION_MAX_HZ = 63.0
#: Gauss-Legendre points of the separation-blend integrals (exact to < 1e-12 here).
_GAUSS_POINTS = 24
#: Members evaluated at once (bounds the (members, nodes, points) work arrays to ~4 MB).
_MEMBER_CHUNK = 128

#: AoA grid (deg): 0.5 deg steps to 20 deg, then coarser to 90 deg (69 nodes).
GRID_DEG = np.concatenate(
    (
        np.arange(0.0, 20.0, 0.5),
        np.arange(20.0, 30.0, 1.0),
        np.arange(30.0, 50.0, 2.0),
        np.arange(50.0, 90.1, 5.0),
    )
)
DATA_DIR = Path(__file__).with_name("data")
MODELS = ("k-omega-sst", "transition-sst")
FILES = {
    f"k-omega-sst@{VERSION}": "xzylo_k_omega_sst_v2.csv",
    f"transition-sst@{VERSION}": "xzylo_transition_sst_v2.csv",
}


@dataclass(frozen=True)
class ShapeParameter:
    """A free shape parameter of the reconstruction, with its admissible range.

    Attributes
    ----------
    name : str
        Name, with the unit where it has one (``sep_onset_deg``).
    nominal, low, high : float
        The shipped table's value and the admissible range ``[low, high]``.
    unit : str
    description : str
        What it is and where the range comes from.
    """

    name: str
    nominal: float
    low: float
    high: float
    unit: str
    description: str

    def check(self, values) -> np.ndarray:
        """``values`` as a float array; a ValueError naming the first one outside ``[low, high]``."""
        values = np.asarray(values, dtype=np.float64)
        bad = ~np.isfinite(values) | (values < self.low) | (values > self.high)
        if np.any(bad):
            first = float(np.ravel(values)[np.argmax(np.ravel(bad))])
            raise ValueError(
                f"{self.name}: {first!r} {self.unit} is outside the admissible range "
                f"[{self.low:g}, {self.high:g}] {self.unit} of the reconstruction"
            )
        return values


#: The free shape parameters; every member of the family meets every constraint of the module docstring.
#: Each range is symmetric about the nominal value, so that a corridor's +-half range reaches both ends.
SHAPE_PARAMETERS = {
    p.name: p
    for p in (
        ShapeParameter(
            "sep_onset_deg",
            10.0,
            9.0,
            11.0,
            "deg",
            "AoA where separation begins to change the slopes (k-omega-SST; Transition SST 0.4 deg "
            "later): 'small below about 10 deg' (fig:pathlines), run-away 'after approximately "
            "10 deg' (fig:allResultPlots o); +-1 deg",
        ),
        ShapeParameter(
            "sep_width_deg",
            6.0,
            4.0,
            8.0,
            "deg",
            "AoA span from the onset to complete separation (sharpness); not in the paper: the "
            "nominal 6 deg puts launch 1's second drop nearest the paper's 'about 2.8 s' "
            "(fig:allResultPlots e); 4 to 8 deg move it by about +-0.15 s",
        ),
        ShapeParameter(
            "drag_exponent",
            2.0,
            1.9,
            2.1,
            "1",
            "exponent n of the attached drag rise (a / 5 deg)**n: 'approximately rising quadratically' "
            "(section 'Human Induced Launch'); 1.9 to 2.1 changes CD(10 deg) by -5.7 % to +6.1 %",
        ),
        ShapeParameter(
            "cn90",
            1.2,
            1.0,
            1.4,
            "1",
            "post-stall level: normal-force coefficient on d*l at 90 deg; not in the paper "
            "(Hoerner's flat plates of aspect ratio 1 to 5 span about 1.1 to 1.3); +-0.2",
        ),
        ShapeParameter(
            "cop_exponent",
            2.0,
            1.5,
            2.5,
            "1",
            "exponent p of the COP law 1/2 - (1/2 - c0) exp(-(a/a_c)**p) (the COP form), which always "
            "passes 22.24 % at 5 deg and 13.0 mm at 6.5 deg; 1.5 to 2.5 move the COP at 0 deg from "
            "10.1 to 11.1 mm (10.75 nominal) and at 15 deg from 18.3 to 21.4 mm (19.7 nominal)",
        ),
        ShapeParameter(
            "reynolds_share",
            0.0,
            -1.0,
            1.0,
            "1",
            "Reynolds-number dependence of the viscous drag (sec:OpenIssues i: CFD at 17.15 m/s, flights "
            "at 6 to 16 m/s): the share |s| of the zero-lift drag CD0 that follows Blasius' laminar flat "
            "plate, CD0 |s| sqrt(Re_table / Re) (ringwing.aero.solver.viscous: its laminar and "
            "transitional laws coincide below Re 5e5, the whole flight); 0 is the paper's Re-independent "
            "table, |s| = 1 all of CD0 (Blasius on both wall sides gives 0.0334 at the table's Re, 84 % of "
            "k-omega-SST's CD0 and 112 % of Transition SST's). The sign carries no physics: the range is "
            "symmetric so that a corridor's +-delta pair reaches both the nominal and the laminar end "
            "(both signs are the same member)",
        ),
        ShapeParameter(
            "spin_scale",
            1.0,
            0.0,
            2.0,
            "1",
            "the spin corrections, made at 5 deg only (sec:CFD_Rotation; sec:OpenIssues i: 'a different "
            "behavior could be present for other AoA'), times this factor at every AoA: 0 none, 2 twice. "
            "An AoA law proper needs a kernel term (the core's spin factor is a function of the spin "
            "only), so this bounds it; a round bound of our own, not in the paper",
        ),
    )
}
#: Shape parameters that do not change the curves (CL, CD, COP at the table's Reynolds number and
#: without spin): they act on the member's kernel (ringwing.aero.family.TableFamily).
KERNEL_PARAMETERS = ("reynolds_share", "spin_scale")


def nominal_shape() -> dict[str, float]:
    """The shape parameters of the shipped (nominal) tables."""
    return {name: p.nominal for name, p in SHAPE_PARAMETERS.items()}


# -- building blocks (vectorised: members along axis 0, angles along the last axis) ------------
# the smoothstep and the separated branch live in ringwing.aero.separation (shared with the solver's tables)
_smoothstep = separation.smoothstep
_smoothstep_integral = separation.smoothstep_integral


def cl_attached(a, a0=A0_K):
    """Attached-flow lift: slope ``a0`` at 0 rising to Weissinger's at :data:`ALPHA_SOFT`."""
    return a0 * a + (A_WEISSINGER - a0) * ALPHA_SOFT * _smoothstep_integral(a / ALPHA_SOFT)


def _cl_attached_slope(a, a0):
    return a0 + (A_WEISSINGER - a0) * _smoothstep(a / ALPHA_SOFT)


def cd_attached(a, n=2.0, cd0=CD0_K):
    """Attached-flow drag ``CD0 + (CD(5 deg) - CD0) (a / 5 deg)**n`` (k-omega-SST's rise)."""
    return cd0 + (CD_M2 - CD0_K) * (np.asarray(a) / ALPHA_M2) ** n


def _cd_attached_slope(a, n):
    return n * (CD_M2 - CD0_K) * np.maximum(a, 0.0) ** (n - 1.0) / ALPHA_M2**n


def _lift_drag(a, onset, width, n, cn90, a0, cd0, branch="cos"):
    """CL and CD of one turbulence model for members (K, 1) at angles ``a`` (J,); also R (K, 1).

    The attached curves above, continued by :func:`ringwing.aero.separation.lift_drag`.
    """
    lift = separation.Curve(lambda x: cl_attached(x, a0), lambda x: _cl_attached_slope(x, a0))
    drag = separation.Curve(lambda x: cd_attached(x, n, cd0), lambda x: _cd_attached_slope(x, n[..., None]))
    return separation.lift_drag(
        a,
        onset,
        width,
        cl_attached=lift,
        cd_attached=drag,
        cn90=cn90,
        cd0=cd0,
        gauss_points=_GAUSS_POINTS,
        branch=branch,
    )


def _cop_law(a, p):
    """COP fraction through c(5 deg) = COP_M2 and c(6.5 deg) = COM_PAINTED / CHORD, members (K, 1)."""
    r5 = COP_90 - COP_M2
    r65 = COP_90 - COM_PAINTED / CHORD
    a_c = ((ALPHA_FLIP_PAINTED**p - ALPHA_M2**p) / math.log(r5 / r65)) ** (1.0 / p)
    c0 = COP_90 - r5 * np.exp((ALPHA_M2 / a_c) ** p)
    return COP_90 - (COP_90 - c0) * np.exp(-((a[None, :] / a_c) ** p)), a_c


def _transition_a0() -> float:
    """Transition SST's lift slope at 0 deg: 3 % more lift than k-omega-SST at 2 deg."""
    cl_k2 = float(cl_attached(ALPHA_SOFT))
    # cl_attached(2 deg, a0) = (a0 + A_W) ALPHA_SOFT / 2 (the smoothstep integral is 1/2 at 1)
    return 2.0 * cl_k2 * (1.0 + TRANSITION_LIFT_EXCESS_2DEG) / ALPHA_SOFT - A_WEISSINGER


A0_T = _transition_a0()


def curves(model: str, aoa, shape: dict | None = None, branch: str = "cos"):
    """CL, CD and COP fraction of family members at the angles ``aoa``.

    Parameters
    ----------
    model : {"k-omega-sst", "transition-sst"}
    aoa : array_like, shape (J,)
        Angles of attack, rad, increasing, ending at pi/2 (the lift's
        CL(90 deg) = 0 condition is applied at the last angle).
    shape : dict, optional
        Shape parameter name -> value or array of K values (missing names
        take their nominal value; see :data:`SHAPE_PARAMETERS`).
    branch : {"cos", "cos2"}
        Separated branch: version 2's ``R cos a`` (default) or version 3's
        smooth ``R cos**2 a`` (:mod:`ringwing.aero.separation`).

    Returns
    -------
    cl, cd, cop_fraction : ndarray, shape (K, J)
    """
    if model not in MODELS:
        raise ValueError(f"model: {model!r} is not allowed; one of {', '.join(MODELS)}")
    a = np.asarray(aoa, dtype=np.float64)
    if a.ndim != 1 or abs(a[-1] - math.pi / 2) > 1e-12:
        raise ValueError("aoa: a 1-D grid ending at pi/2 is required")
    values = _member_values(shape)
    k = next(iter(values.values())).size
    out = np.empty((3, k, a.size))
    for start in range(0, k, _MEMBER_CHUNK):
        part = slice(start, min(k, start + _MEMBER_CHUNK))
        out[:, part] = _curves_chunk(model, a, {name: v[part, None] for name, v in values.items()}, branch)
    return out[0], out[1], out[2]


def _member_values(shape: dict | None) -> dict[str, np.ndarray]:
    shape = dict(shape or {})
    unknown = sorted(set(shape) - set(SHAPE_PARAMETERS))
    if unknown:
        raise ValueError(
            f"shape: unknown parameter(s) {', '.join(unknown)}; allowed: {', '.join(SHAPE_PARAMETERS)}"
        )
    arrays = {
        name: np.atleast_1d(p.check(shape.get(name, p.nominal))).astype(np.float64)
        for name, p in SHAPE_PARAMETERS.items()
    }
    k = max(v.size for v in arrays.values())
    for name, v in arrays.items():
        if v.ndim != 1 or v.size not in (1, k):
            raise ValueError(f"{name}: {v.size} values given, but other shape parameters have {k}")
    return {name: np.broadcast_to(v, (k,)).copy() for name, v in arrays.items()}


def _curves_chunk(model, a, v, branch="cos"):
    onset = np.radians(v["sep_onset_deg"])
    width = np.radians(v["sep_width_deg"])
    n, cn90 = v["drag_exponent"], v["cn90"]
    cop_k, a_c = _cop_law(a, v["cop_exponent"])
    if model == "k-omega-sst":
        cl, cd, _ = _lift_drag(a, onset, width, n, cn90, A0_K, CD0_K, branch)
        return cl, cd, cop_k
    delay = math.radians(TRANSITION_SEP_DELAY_DEG)
    cl, cd_k, _ = _lift_drag(a, onset + delay, width, n, cn90, A0_T, CD0_K, branch)
    # the Gaussian drag difference, its width from Hirata's ratio at 2 deg (depends on n)
    cd_k2 = cd_attached(ALPHA_HIRATA, n)
    share = (1.0 - HIRATA_CD_RATIO) * cd_k2 / (CD0_K - CD0_T)
    a_h = ALPHA_HIRATA / np.sqrt(-np.log(share))
    cd = cd_k - (CD0_K - CD0_T) * np.exp(-((a[None, :] / a_h) ** 2))
    cop = cop_k * (1.0 + TRANSITION_COP_OFFSET * np.exp(-((a[None, :] / a_c) ** v["cop_exponent"])))
    return cl, cd, cop


def spin_poly(scale=None) -> np.ndarray:
    """The (3, 4) spin corrections (rows CL, CD, COP) of both tables; ``scale`` (K,) gives (K, 3, 4).

    ``scale`` is the family's ``spin_scale``: the corrections' ``w**2`` terms times it (1 leaves
    them bit for bit).
    """
    poly = np.zeros((3, 4))
    poly[:, 0] = 1.0
    poly[:, 2] = np.array([SPIN_DELTA_CL, SPIN_DELTA_CD, SPIN_DELTA_COP]) / SPIN_REF**2
    if scale is None:
        return poly
    members = np.broadcast_to(poly, (np.size(scale), 3, 4)).copy()
    members[:, :, 2] *= np.reshape(np.asarray(scale, dtype=np.float64), (-1, 1))
    return members


def laminar_drag(cd0, share) -> np.ndarray:
    """The laminar (Reynolds-dependent) part of the drag: ``|share| CD0`` (see ``reynolds_share``)."""
    return np.abs(np.asarray(share, dtype=np.float64)) * np.asarray(cd0, dtype=np.float64)


# -- the tables -----------------------------------------------------------------------------
def _provenance(model: str) -> str:
    # the curves' parameters (the kernel's, KERNEL_PARAMETERS, came later and change no number here)
    nominal = ", ".join(f"{k} {v:g}" for k, v in nominal_shape().items() if k not in KERNEL_PARAMETERS)
    text = f"""\
Reconstruction, version {VERSION}, not CFD output: the paper (Theoretical and Experimental Investigation
into the flight of an X-Zylo) draws its CFD curves (fig:results) but lists only the mesh study at 5 deg.
Built by ringwing.aero.reconstruction from published statements only (never tuned to flight distances).
- k-omega-SST at 5 deg, mesh M2 (tab:MeshStudy): CL 0.3702, CD 0.08474, COP 22.24 % of the chord.
- lift slope = Weissinger eq:liftWeissinger {A_WEISSINGER:.4f} /rad from 2 deg to the separation onset; below
  2 deg it rises from {A0_K:.4f} /rad (k-omega-SST) so that CL(5 deg) = 0.3702 (Weissinger's line shifted by
  {math.degrees(LIFT_DEFICIT_K / A_WEISSINGER):.3f} deg).
- CD = CD0 + (0.08474 - CD0) (a/5 deg)^n below separation ('approximately rising quadratically'); CD0 from
  Tarr's viscous drag eq:dragTarr at 17.35 m/s (0.01670) = 42 % (k-omega-SST) / 56 % (Transition SST).
- separation from the onset over the width: slopes blend into a normal-force branch CN = CN90 sin a + R cos a
  (+ axial friction CD0 cos a); R from CL(90 deg) = 0; second (biplane-like) lift slope.
- COP c = 0.5 - (0.5 - c0) exp(-(a/a_c)^p) through 22.24 % at 5 deg and the painted ring's COM 13.0 mm at
  6.5 deg (fig:allResultPlots b); passes the plain ring's COM 12.2 mm earlier ('Sideways Drift').
  Conflict: the text says the COP 'moves upstream' with AoA, but COP(5 deg) = 12.12 mm lies ahead of the
  COM it passes at 6.5 deg, so the COP must move downstream; the numbers are followed.
- free shape parameters (the family, ringwing.aero.reconstruction.SHAPE_PARAMETERS), this table: {nominal}.
- spin: factors 1 + delta (w / 2 pi 50 Hz)^2 with delta CL 1 %, CD 6 %, COP 0.5 % (assumed; the paper's
  Sliding Mesh fit at 5 deg is not published), applied at every AoA, held above 63 Hz.
- wall shear (spin decay): laminar flat plate (Blasius) on the mean chord; Sliding Mesh values unpublished.
- Reynolds number 17.35*0.0545/1.516e-5 = {REYNOLDS:.4g}; the paper's 'Relevant Data' box prints 7.5e4."""
    if model == "transition-sst":
        text += (
            "\n- Transition SST: lift 3 % above k-omega-SST at 2 deg (a0 = "
            f"{A0_T:.4f} /rad), less above; separation 0.4 deg later;"
            "\n  CD = CD_K - (CD0_K - CD0_T) exp(-(a/a_h)^2), a_h from Hirata et al. at 2 deg (41 % below"
            "\n  k-omega-SST, 27 % below Transition SST: CD_T/CD_K = 0.59/0.73); COP 1 % behind k-omega-SST"
            "\n  at small AoA (paper: < 4 % above 1 deg)."
        )
    return text


def table_metadata() -> dict:
    """Header entries of the version-2 files beyond the required keys."""
    return {
        "generator": "python -m ringwing.aero.reconstruction",
        "table_version": str(VERSION),
        "diameter_m": f"{DIAMETER:.10g}",
        "kinematic_viscosity_m2_s": f"{NU_REF:.10g}",
        "reynolds_number_paper_box": f"{REYNOLDS_PAPER_BOX:.10g}",
        "spin_correction_max_hz": f"{SPIN_CORRECTION_MAX_HZ:.10g}",
    }


def table_options(model: str) -> dict:
    """Keyword arguments of :class:`~ringwing.aero.table.AeroTable` for ``model``'s version-2 table."""
    return dict(
        name=f"{model}@{VERSION}",
        turbulence_model={"k-omega-sst": "k-omega-SST", "transition-sst": "Transition SST"}[model],
        provenance=_provenance(model),
        reference_area=REFERENCE_AREA,
        reference_length=CHORD,
        reynolds_number=REYNOLDS,
        reference_velocity=V_REF,
        spin_poly=spin_poly(),
        metadata=table_metadata(),
    )


def build_tables(shape: dict | None = None) -> dict:
    """The two version-2 tables (one member of the family: nominal by default), keyed by versioned name."""
    return tables_of(curves, table_options, shape)


def tables_of(curves_of, options_of, shape: dict | None = None) -> dict:
    """One member's table of each model from ``curves_of(model, grid, shape)`` and ``options_of(model)``."""
    from .table import AeroTable

    grid = np.deg2rad(GRID_DEG)
    tables = {}
    for model in MODELS:
        cl, cd, cop = curves_of(model, grid, shape)
        if cl.shape[0] != 1:
            raise ValueError("shape: build_tables builds one member; use the family for many")
        options = options_of(model)
        tables[options["name"]] = AeroTable(grid, cl[0], cd[0], cop[0], **options)
    return tables


def write_tables(directory=DATA_DIR) -> list[Path]:
    """Write the version-2 tables as CSV files into ``directory``; return the paths."""
    from .table import write_table_files

    return write_table_files(build_tables(), FILES, directory)


def main(argv=None) -> int:
    """``python -m ringwing.aero.reconstruction --out DIR``: rebuild the tables into DIR."""
    from .table import rebuild_main

    return rebuild_main(write_tables, "the version-2 X-Zylo tables", argv)


if __name__ == "__main__":  # pragma: no cover
    raise SystemExit(main())
