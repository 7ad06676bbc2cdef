"""The compiled form of an aerodynamic model that the flight core evaluates.

Every :class:`ringwing.aero.AeroModel` (tables, analytic ring-wing theories) is
turned into one :class:`AeroKernel` before a flight: piecewise cubic polynomials
over the angle of attack for the lift coefficient, the drag coefficient and the
centre of pressure, a polynomial spin correction, a viscous drag term that
scales with ``sqrt(nu / v)`` (Tarr's eq:dragTarr) and the coefficient of a
wall-shear law for the spin decay (eq:RotDecreaseEquation).

The layout is plain arrays so that the numba-compiled core can take it as a
tuple; nothing here imports pandas, plotting or I/O.

Conventions (SI throughout)
---------------------------
* ``breaks`` are angles of attack in radians, strictly increasing, and must
  cover ``[0, aoa_max]`` where ``aoa_max = scalars[AOA_MAX]``.  Outside the
  breaks the end polynomials are *not* used: the core stops the flight with
  the termination code for "angle of attack outside the model".
* ``*_coef`` follow :class:`scipy.interpolate.PPoly`: shape ``(4, m)`` for
  ``m = len(breaks) - 1`` pieces, ``c[k, i]`` multiplies
  ``(alpha - breaks[i]) ** (3 - k)``.  Lower-degree pieces pad with zeros.
* ``cop_coef`` gives the centre of pressure as a distance in metres behind
  the leading edge, on the body axis.
* ``spin_poly`` has shape ``(3, 4)``: rows are the multiplicative corrections
  of CL, CD and COP, ``factor = c0 + c1*w + c2*w**2 + c3*w**3`` with ``w`` the
  spin rate in rad/s (section 'Influence of the Model's Rotation': cubic for
  CL and CD, quadratic for the COP).  No correction is ``[1, 0, 0, 0]``.
* ``scalars`` is ``[reference_area_m2, cd_viscous_coef, shear_coef,
  aoa_max_rad, spin_max_rad_s]``:
  - the drag coefficient used in flight is ``(cd(alpha) + cd_viscous_coef *
    sqrt(nu / v)) * spin factor``: the spin correction multiplies the whole
    drag coefficient, as :meth:`ringwing.aero.AeroModel.cd` does;
  - the mean wall shear stress is ``tau_w = shear_coef * rho * sqrt(nu) *
    U**1.5`` with ``U`` the resultant surface speed ``sqrt((omega r_a)^2 +
    v^2)``; a laminar flat plate of length ``L`` has ``shear_coef = 0.664 /
    sqrt(L)`` (Blasius mean skin friction ``1.328 / sqrt(Re_L)``);
  - the spin corrections are evaluated at ``min(omega, spin_max)``: a fitted
    polynomial is not extrapolated beyond the spin rates it was made for.
* ``cm_coef`` is a pitching moment about the centre of mass, as a length: the moment
  coefficient times the reference length, in metres, in the layout of the other curves, so that
  the moment is ``q S cm(alpha)`` (N m) about the pitch axis ``v_hat x e_hat`` (``e_hat`` the
  lift direction of eq:liftDirection): positive pitches the nose up, away from the velocity.
  The ring's torque is the COP-COM offset of eq:TorqueChange, so a ring's kernel has no moment
  curve: :data:`NO_MOMENT`, a ``(4, 1)`` array of zeros whose one column does not match the
  pieces, which the core recognises and skips (:func:`has_moment`).  The extension point of the
  bodies that carry a pitching moment of their own (a flying disc's ``CM``).
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

#: Index of the reference area (m^2) in :attr:`AeroKernel.scalars`.
REFERENCE_AREA = 0
#: Index of the coefficient of ``sqrt(nu / v)`` added to the drag coefficient.
CD_VISCOUS = 1
#: Index of the wall-shear coefficient (``tau_w = c * rho * sqrt(nu) * U**1.5``).
SHEAR = 2
#: Index of the largest angle of attack (rad) the model covers.
AOA_MAX = 3
#: Index of the spin rate (rad/s) above which the spin corrections stay constant.
SPIN_MAX = 4
N_SCALARS = 5

#: Rows of :attr:`AeroKernel.spin_poly`.
SPIN_CL, SPIN_CD, SPIN_COP = 0, 1, 2

NO_SPIN_CORRECTION = np.array([[1.0, 0.0, 0.0, 0.0]] * 3)
#: The moment curve of a kernel without one (every ring's): see the module docstring.
#: (Writeable, like every kernel array, so that single flights and the batch loop share one
#: compiled type; never written.)
NO_MOMENT = np.zeros((4, 1))


class AeroKernel(NamedTuple):
    """Arrays describing one aerodynamic model for the compiled core.

    Attributes
    ----------
    breaks : ndarray, shape (m + 1,)
        Angle-of-attack breakpoints in radians, strictly increasing.
    cl_coef, cd_coef, cop_coef : ndarray, shape (4, m)
        Piecewise cubic coefficients (scipy ``PPoly`` convention) of the lift
        coefficient, the drag coefficient and the centre of pressure (m
        behind the leading edge).
    spin_poly : ndarray, shape (3, 4)
        Multiplicative spin corrections of CL, CD and COP as cubic
        polynomials in the spin rate (rad/s).
    scalars : ndarray, shape (5,)
        ``[reference_area_m2, cd_viscous_coef, shear_coef, aoa_max_rad,
        spin_max_rad_s]``.
    cm_coef : ndarray, shape (4, m), or (4, 1) without a moment
        Pitching moment about the centre of mass as a length, m (the module docstring);
        default :data:`NO_MOMENT`.
    """

    breaks: np.ndarray
    cl_coef: np.ndarray
    cd_coef: np.ndarray
    cop_coef: np.ndarray
    spin_poly: np.ndarray
    scalars: np.ndarray
    cm_coef: np.ndarray = NO_MOMENT


def make_kernel(
    breaks,
    cl_coef,
    cd_coef,
    cop_coef,
    *,
    reference_area: float,
    cd_viscous_coef: float = 0.0,
    shear_coef: float = 0.0,
    aoa_max: float | None = None,
    spin_poly=None,
    spin_max: float = math.inf,
    cm_coef=None,
    copy: bool = True,
) -> AeroKernel:
    """Build and check an :class:`AeroKernel` from its parts.

    Parameters
    ----------
    breaks : array_like, shape (m + 1,)
        Angle-of-attack breakpoints (rad), strictly increasing.
    cl_coef, cd_coef, cop_coef : array_like, shape (k, m) with k <= 4
        Piecewise polynomial coefficients, highest power first; fewer than
        four rows are padded with leading zeros.
    reference_area : float
        Area (m^2) on which CL and CD are defined.
    cd_viscous_coef : float, optional
        Coefficient of ``sqrt(nu / v)`` added to CD.
    shear_coef : float, optional
        Wall-shear coefficient, see the module docstring.
    aoa_max : float, optional
        Largest angle of attack (rad) the model is valid for; default the
        last breakpoint.
    spin_poly : array_like, shape (3, 4), optional
        Spin corrections; default none.
    spin_max : float, optional
        Spin rate (rad/s) above which the corrections are held constant;
        default no limit.
    cm_coef : array_like, shape (k, m) with k <= 4, optional
        Pitching moment about the centre of mass as a length (CM times the reference length,
        m), in the layout of the other curves; default none (:data:`NO_MOMENT`).
    copy : bool, optional
        Copy ``breaks`` and 4-row coefficient arrays (default), so that the
        kernel owns its arrays; ``False`` keeps float64 C-contiguous arrays
        as given, for a caller that made them for this kernel (the mirror of
        a 1,000,000-piece table is 192 MB).

    Returns
    -------
    AeroKernel
    """
    # the kernel owns its arrays (a copy each, made once): the caller's may change later
    breaks = np.array(breaks, dtype=np.float64, order="C", copy=copy or None)
    if breaks.ndim != 1 or breaks.size < 2 or np.any(np.diff(breaks) <= 0):
        raise ValueError("breaks: need at least two strictly increasing angles of attack")
    if not np.all(np.isfinite(breaks)):
        raise ValueError("breaks: angles of attack must be finite")
    pieces = breaks.size - 1
    coefs = []
    curves = [("cl_coef", cl_coef), ("cd_coef", cd_coef), ("cop_coef", cop_coef)]
    if cm_coef is not None:
        curves.append(("cm_coef", cm_coef))
    for name, coef in curves:
        coef = np.atleast_2d(np.asarray(coef, dtype=np.float64))
        if coef.ndim != 2 or coef.shape[1] != pieces or coef.shape[0] > 4:
            raise ValueError(f"{name}: shape {coef.shape} does not match (<=4, {pieces})")
        if not np.isfinite(coef).all():
            raise ValueError(f"{name}: coefficients must be finite")
        if coef.shape[0] == 4:
            padded = np.array(coef, order="C", copy=copy or None)  # no zero-filled array to fill again
        else:
            padded = np.zeros((4, pieces))
            padded[4 - coef.shape[0] :] = coef
        coefs.append(padded)
    if spin_poly is None:
        spin_poly = NO_SPIN_CORRECTION
    spin_poly = np.ascontiguousarray(spin_poly, dtype=np.float64)
    if spin_poly.shape != (3, 4) or not np.all(np.isfinite(spin_poly)):
        raise ValueError(f"spin_poly: need a finite (3, 4) array, got shape {spin_poly.shape}")
    aoa_max = float(breaks[-1]) if aoa_max is None else float(aoa_max)
    if not (breaks[0] <= 0.0 and aoa_max <= breaks[-1] and aoa_max > 0.0):
        raise ValueError(
            f"aoa_max: {aoa_max!r} rad must lie in (0, {breaks[-1]!r}] and breaks must start at or below 0"
        )
    for name, value in (
        ("reference_area", reference_area),
        ("cd_viscous_coef", cd_viscous_coef),
        ("shear_coef", shear_coef),
    ):
        if not np.isfinite(value) or value < 0 or (name == "reference_area" and value == 0):
            raise ValueError(
                f"{name}: {value!r} must be finite and {'> 0' if name == 'reference_area' else '>= 0'}"
            )
    if math.isnan(spin_max) or spin_max <= 0:
        raise ValueError(f"spin_max: {spin_max!r} rad/s must be > 0 (inf for no limit)")
    scalars = np.array([reference_area, cd_viscous_coef, shear_coef, aoa_max, spin_max], dtype=np.float64)
    moment = coefs[3] if cm_coef is not None else NO_MOMENT
    return AeroKernel(breaks, coefs[0], coefs[1], coefs[2], spin_poly, scalars, moment)


def has_moment(kernel) -> bool:
    """True when the kernel carries a moment curve of its own (not :data:`NO_MOMENT`)."""
    return kernel.cm_coef.shape[-1] == kernel.breaks.size - 1 and kernel.cm_coef is not NO_MOMENT


def gravity_only_kernel() -> AeroKernel:
    """A valid kernel for flights without aerodynamics (the reference parabola; its values are unused)."""
    zero = np.zeros((1, 1))
    return make_kernel([0.0, math.pi], zero, zero, zero, reference_area=1.0)


def kernel_options(kernel: AeroKernel) -> dict:
    """The keyword arguments of :func:`make_kernel` that rebuild ``kernel``'s scalars and spin corrections."""
    scalars = kernel.scalars
    return {
        "reference_area": float(scalars[REFERENCE_AREA]),
        "cd_viscous_coef": float(scalars[CD_VISCOUS]),
        "shear_coef": float(scalars[SHEAR]),
        "aoa_max": float(scalars[AOA_MAX]),
        "spin_poly": kernel.spin_poly,
        "spin_max": float(scalars[SPIN_MAX]),
        "cm_coef": kernel.cm_coef if has_moment(kernel) else None,
    }


def mirror_coefficients(breaks, coef, sign=1.0, offset=0.0, out=None) -> np.ndarray:
    """Pieces of ``offset + sign * f(pi - alpha)`` for a piecewise cubic ``f``, in closed form.

    ``f`` has its pieces on ``breaks``; the result has its pieces on the
    reflected breaks ``pi - breaks[::-1]``, i.e. over ``[pi - breaks[-1],
    pi - breaks[0]]`` in increasing order (the last piece of ``f`` comes
    first).  Piece ``i`` of ``f`` is ``P(s) = c0 s^3 + c1 s^2 + c2 s + c3``
    with ``s = alpha - breaks[i]`` in ``[0, h]``, ``h = breaks[i+1] -
    breaks[i]``; the reflected piece in its own local variable ``u`` in
    ``[0, h]`` is ``Q(u) = P(h - u)``.  Expanding ``(h - u)^k`` with the
    binomial coefficients gives, highest power first,

    ``Q = [-c0, 3 h c0 + c1, -(3 h^2 c0 + 2 h c1 + c2), h^3 c0 + h^2 c1 + h c2 + c3]``

    (the Taylor coefficients of ``P`` at ``h`` with alternating signs), which
    is evaluated for all pieces at once.

    Parameters
    ----------
    breaks : array_like, shape (m + 1,)
        Breakpoints of ``f``, strictly increasing (the ones of
        :class:`AeroKernel`, in radians).
    coef : array_like, shape (..., 4, m)
        Cubic coefficients of ``f`` in the :class:`scipy.interpolate.PPoly`
        convention (``coef[..., k, i]`` multiplies ``s ** (3 - k)``).  Leading
        axes are a batch of functions on the same breaks, e.g. the ``(K, 4,
        m)`` stack of a family of tables, mirrored in one call.
    sign : float or array_like, optional
        Factor of the reflected function: ``-1`` for the lift coefficient and
        the centre of pressure, ``1`` for the drag coefficient.  An array
        broadcasts against the batch shape ``coef.shape[:-2]``.
    offset : float or array_like, optional
        Constant added to the reflected function: the reference length ``l``
        for the centre of pressure (``l - COP``), else ``0``.  Broadcasts
        like ``sign``.
    out : ndarray, optional
        Where to write the result (shape ``batch + (4, m)``), e.g. the second
        half of a kernel's coefficient array: no temporary of that size.

    Returns
    -------
    ndarray, shape (batch + (4, m))
        Coefficients of ``offset + sign * f(pi - alpha)`` on ``pi -
        breaks[::-1]``, same convention, C-contiguous.

    Raises
    ------
    ValueError
        If ``breaks`` is not one-dimensional or ``coef`` does not have the
        shape ``(..., 4, len(breaks) - 1)``.

    Notes
    -----
    This replaces a loop over pieces composing ``numpy.poly1d`` objects,
    about 0.2 s per thousand pieces and coefficient array against about 2 ms
    for 20,000 pieces of CL, CD and COP together here (benchmarks/kernel.py);
    the results agree to round-off (tests/test_aerokernel_mirror.py keeps
    that loop as the reference).
    """
    breaks = np.asarray(breaks, dtype=np.float64)
    coef = np.asarray(coef, dtype=np.float64)
    if breaks.ndim != 1 or coef.ndim < 2 or coef.shape[-2:] != (4, breaks.size - 1):
        raise ValueError(
            f"mirror_coefficients: coef of shape {coef.shape} does not match (..., 4, {breaks.size - 1})"
            f" for breaks of shape {breaks.shape}"
        )
    # reverse the pieces first: the arithmetic below then writes the output in its final order
    h = np.diff(breaks)[::-1]
    c0, c1, c2, c3 = (coef[..., k, ::-1] for k in range(4))
    sign = np.asarray(sign, dtype=np.float64)[..., np.newaxis]
    offset = np.asarray(offset, dtype=np.float64)[..., np.newaxis]
    shape = np.broadcast_shapes(coef.shape[:-2], sign.shape[:-1], offset.shape[:-1]) + coef.shape[-2:]
    if out is None:
        out = np.empty(shape)
    elif out.shape != shape:
        raise ValueError(f"mirror_coefficients: out of shape {out.shape}; {shape} is required")
    q0, q1, q2, q3 = (out[..., k, :] for k in range(4))
    # The binomial sums in Horner form, each row computed in place (a table of 1,000,000
    # pieces: no temporaries of 32 MB).  d0 is P(h) with the operations, in the order, of
    # core.dynamics.piece_value, so at the reflection point the mirrored function starts from the
    # very value the flight core computes for f there.
    three_h = 3.0 * h
    # d2 = 3 h c0 + c1
    np.multiply(three_h, c0, out=q1)
    q1 += c1
    # d1 = (3 h c0 + 2 c1) h + c2
    np.multiply(2.0, c1, out=q2)
    q2 += three_h * c0
    q2 *= h
    q2 += c2
    # d0 = ((c0 h + c1) h + c2) h + c3
    np.multiply(c0, h, out=q3)
    q3 += c1
    q3 *= h
    q3 += c2
    q3 *= h
    q3 += c3
    np.multiply(-sign, c0, out=q0)
    q1 *= sign
    q2 *= -sign
    q3 *= sign
    q3 += offset
    return out


def mirror_beyond_90(kernel: AeroKernel, reference_length: float) -> AeroKernel:
    """Extend a kernel that covers 0 to 90 deg to 180 deg by front-back symmetry.

    A straight thin ring flying tail first at ``alpha > 90 deg`` meets the air
    as the same ring, nose first, at ``pi - alpha`` with its axis reversed.
    Reversing the axis reverses the Gram-Schmidt lift direction of
    eq:liftDirection and measures the COP from the other edge, so

    ``CL(alpha) = -CL(pi - alpha)``, ``CD(alpha) = CD(pi - alpha)``,
    ``COP(alpha) = l - COP(pi - alpha)``.

    This is an approximation for the X-Zylo, whose leading and trailing edges
    differ (thick weighted front, wavy trailing edge); it matters only for
    steep launches, where the ring passes 90 deg near the apex.  The paper's
    tables stop at 90 deg and do not say how its simulation continued.

    Parameters
    ----------
    kernel : AeroKernel
        Covering exactly ``[0, pi/2]`` (its last breakpoint and ``aoa_max``
        at 90 deg).
    reference_length : float
        Length ``l`` from which the COP is mirrored, m (the mean chord).

    Returns
    -------
    AeroKernel
        Covering ``[0, pi]``.
    """
    half = math.pi / 2
    if abs(kernel.breaks[-1] - half) > 1e-12 or abs(kernel.scalars[AOA_MAX] - half) > 1e-12:
        raise ValueError("mirror_beyond_90: the kernel must end exactly at 90 deg")
    if has_moment(kernel):
        raise ValueError("mirror_beyond_90: a moment curve is not mirrored; give the curves up to 180 deg")
    breaks, cl, cd, cop = mirrored_pieces(
        kernel.breaks, kernel.cl_coef, kernel.cd_coef, kernel.cop_coef, reference_length
    )
    options = {**kernel_options(kernel), "aoa_max": math.pi}
    return make_kernel(breaks, cl, cd, cop, **options, copy=False)


def mirrored_pieces(breaks, cl_coef, cd_coef, cop_coef, reference_length: float):
    """Breaks over ``[0, pi]`` and ``(4, 2m)`` coefficients: pieces over ``[0, pi/2]``, then their mirror.

    The arrays of :func:`mirror_beyond_90` (see there for the symmetry), made
    new and written once each into their final place: for a table of
    1,000,000 pieces they are 192 MB, and every further copy or temporary
    costs about 0.1 s (benchmarks/kernel.py).  ``breaks`` must end at
    ``pi/2``; the coefficients may have fewer than four rows (padded with
    leading zeros, as :func:`make_kernel` pads them).
    """
    breaks = np.asarray(breaks, dtype=np.float64)
    pieces = breaks.size - 1
    whole_breaks = np.concatenate([breaks, math.pi - breaks[-2::-1]])
    arrays = []
    # CL and COP change sign (lift direction and COP edge reverse with the axis), CD does not
    for coef, sign, offset in ((cl_coef, -1.0, 0.0), (cd_coef, 1.0, 0.0), (cop_coef, -1.0, reference_length)):
        coef = np.atleast_2d(np.asarray(coef, dtype=np.float64))
        if coef.ndim != 2 or coef.shape[1] != pieces or coef.shape[0] > 4:
            raise ValueError(
                f"mirrored_pieces: coefficients of shape {coef.shape} do not match (<=4, {pieces})"
            )
        whole = np.empty((4, 2 * pieces))
        whole[: 4 - coef.shape[0], :pieces] = 0.0
        whole[4 - coef.shape[0] :, :pieces] = coef
        mirror_coefficients(breaks, whole[:, :pieces], sign, offset, out=whole[:, pieces:])
        arrays.append(whole)
    return whole_breaks, arrays[0], arrays[1], arrays[2]
