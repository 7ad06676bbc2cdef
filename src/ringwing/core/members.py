"""Stacked member kernels: a family of aerodynamic tables in one set of arrays.

An aerodynamic model can come as a *family* of member tables (an uncertainty
band of a CFD model, a Reynolds-number series...) that share their
angle-of-attack breakpoints.  A :class:`StackedKernel` holds ``K`` members
as the arrays of :class:`~ringwing.core.aerokernel.AeroKernel` with one more
leading axis; the batch loop (:func:`ringwing.core.batch.fly_batch`) takes it
with a member index per flight and flies each flight with its member's
slices, through the same compiled right-hand side as a single flight.  One
kernel is the case ``K = 1`` (:func:`single`).

Memory: a member costs ``(3 * 4 * m + 12 + 5) * 8`` bytes for ``m`` pieces,
about 13 KB for the shipped tables (136 pieces); the breakpoints are stored once.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from . import aerokernel as ak
from .aerokernel import AeroKernel

# The fields of AeroKernel, in its order: the batch loop unpacks both the same way, and a
# member's slices, taken field by field, make its AeroKernel.
_StackedFields = NamedTuple("_StackedFields", [(name, np.ndarray) for name in AeroKernel._fields])
# the moment curve is optional, as in AeroKernel: a family of rings gives none (check_stacked fills it)
_StackedFields.__new__.__defaults__ = (None,)


class StackedKernel(_StackedFields):
    """``K`` aerodynamic kernels on shared breakpoints, for the compiled batch loop.

    Build one with :func:`stack_kernels` or :func:`single`; a family's own
    arrays are checked by :func:`check_stacked`.  The fields are those of
    :class:`~ringwing.core.aerokernel.AeroKernel`, with a leading member
    axis on all but ``breaks``.

    Attributes
    ----------
    breaks : ndarray, shape (m + 1,)
        Angle-of-attack breakpoints (rad) shared by every member.
    cl_coef, cd_coef, cop_coef : ndarray, shape (K, 4, m)
        Member ``k``'s piecewise cubic coefficients at ``[k]``
        (:class:`~ringwing.core.aerokernel.AeroKernel` layout).
    spin_poly : ndarray, shape (K, 3, 4)
        Member spin corrections.
    scalars : ndarray, shape (K, 5)
        Member scalars (:data:`~ringwing.core.aerokernel.N_SCALARS`).
    cm_coef : ndarray, shape (K, 4, m) or (K, 4, 1), optional
        Member moment curves (:data:`~ringwing.core.aerokernel.NO_MOMENT` for each when not
        given: a family of rings has none).
    """

    __slots__ = ()

    @property
    def n_members(self) -> int:
        """Number of members ``K``."""
        return int(self.scalars.shape[0])

    @property
    def member_nbytes(self) -> int:
        """Bytes one member adds (its coefficients, spin corrections and scalars)."""
        return sum(a[0].nbytes for a in self[1:]) if self.n_members else 0

    def member(self, k: int) -> AeroKernel:
        """Member ``k`` as an :class:`~ringwing.core.aerokernel.AeroKernel` (views, no copy).

        Raises
        ------
        ValueError
            If ``k`` is not a member index in ``[0, K)``.
        """
        whole = isinstance(k, int | np.integer) and not isinstance(k, bool)
        if not (whole and 0 <= k < self.n_members):
            raise ValueError(f"member: {k!r} is not a member index; allowed: 0 to {self.n_members - 1}")
        index = int(k)
        return AeroKernel(self.breaks, *(a[index] for a in self[1:]))


def single(kernel: AeroKernel) -> StackedKernel:
    """One kernel as a stack of one member (``K = 1``), sharing its arrays."""
    return check_stacked(StackedKernel(kernel.breaks, *(np.asarray(a)[None] for a in kernel[1:])))


def stack_kernels(kernels) -> StackedKernel:
    """Stack kernels that share their breakpoints.

    Parameters
    ----------
    kernels : sequence of AeroKernel
        At least one; all with the same ``breaks``.

    Returns
    -------
    StackedKernel
        Member ``k`` is ``kernels[k]``.

    Raises
    ------
    ValueError
        For an empty list, or naming the first member whose breakpoints
        differ from member 0's (their number or the first differing angle).
    """
    kernels = list(kernels)
    if not kernels:
        raise ValueError("kernels: an empty list; at least one AeroKernel is required")
    breaks = np.asarray(kernels[0].breaks, dtype=np.float64)
    for k, kernel in enumerate(kernels[1:], start=1):
        other = np.asarray(kernel.breaks, dtype=np.float64)
        if other.shape != breaks.shape:
            raise ValueError(
                f"kernels[{k}].breaks: {other.size} breakpoints, but kernels[0] has {breaks.size}; "
                "stacked members must share their breakpoints"
            )
        differ = np.flatnonzero(other != breaks)
        if differ.size:
            i = int(differ[0])
            raise ValueError(
                f"kernels[{k}].breaks[{i}]: {float(other[i])!r} rad differs from kernels[0]'s "
                f"{float(breaks[i])!r} rad; stacked members must share their breakpoints"
            )
    fields = zip(*(kernel[1:] for kernel in kernels), strict=True)
    return check_stacked(StackedKernel(breaks, *(np.stack(field) for field in fields)))


def check_stacked(stacked, n_members: int | None = None) -> StackedKernel:
    """Check a stack of members (from :func:`stack_kernels` or a model's family).

    The checks are those :func:`~ringwing.core.aerokernel.make_kernel` makes
    of one kernel, for all members at once.  The arrays come back as
    C-contiguous float64, the layout of a single kernel, so that the compiled
    core serves single flights and batches with the same specialisation.

    Parameters
    ----------
    stacked : StackedKernel or 6-tuple of arrays
        The arrays.
    n_members : int, optional
        The number of members the caller asked for.

    Returns
    -------
    StackedKernel

    Raises
    ------
    ValueError
        Naming the array (and member) that is wrong and what is required.
    """
    n_fields = len(StackedKernel._fields)
    if len(stacked) not in (n_fields - 1, n_fields):
        raise ValueError(f"stacked: {len(stacked)} arrays; a StackedKernel has {n_fields}, the last optional")
    stacked = StackedKernel(*stacked)
    k_given = np.shape(stacked.scalars)[0] if np.ndim(stacked.scalars) == 2 else 0
    if stacked.cm_coef is None:  # no moment curves: each member without one
        stacked = stacked._replace(cm_coef=np.zeros((k_given, *ak.NO_MOMENT.shape)))
    arrays = [np.ascontiguousarray(a, dtype=np.float64) for a in stacked]
    breaks, scalars = arrays[0], arrays[StackedKernel._fields.index("scalars")]
    if breaks.ndim != 1 or breaks.size < 2 or not np.all(np.isfinite(breaks)) or np.any(np.diff(breaks) <= 0):
        raise ValueError("breaks: need at least two finite, strictly increasing angles of attack")
    if breaks[0] > 0.0:
        raise ValueError(f"breaks: start at {float(breaks[0])!r} rad; they must start at or below 0")
    k = scalars.shape[0] if scalars.ndim == 2 else -1
    pieces = breaks.size - 1
    shapes = {
        "cl_coef": (k, 4, pieces),
        "cd_coef": (k, 4, pieces),
        "cop_coef": (k, 4, pieces),
        "spin_poly": (k, 3, 4),
        "scalars": (k, ak.N_SCALARS),
        "cm_coef": (k, 4, pieces if np.shape(stacked.cm_coef)[-1] == pieces else 1),
    }
    for (name, shape), array in zip(shapes.items(), arrays[1:], strict=True):
        if array.shape != shape or k < 0:
            raise ValueError(f"{name}: shape {array.shape}; the stacked members need (K, ...) = {shape}")
        # spin_max may be inf (no limit); everything else must be finite
        values = array[:, : ak.SPIN_MAX] if name == "scalars" else array
        if not np.all(np.isfinite(values)):
            member = int(np.argmax(~np.isfinite(values).reshape(k, -1).all(axis=1)))
            raise ValueError(f"{name}[{member}]: values must be finite")
    if n_members is not None and k != n_members:
        raise ValueError(f"stacked: {k} members, but {n_members} were asked for")
    bounds = (
        (ak.REFERENCE_AREA, "reference area", scalars[:, ak.REFERENCE_AREA] > 0, "> 0 m^2"),
        (ak.CD_VISCOUS, "viscous drag coefficient", scalars[:, ak.CD_VISCOUS] >= 0, ">= 0"),
        (ak.SHEAR, "wall-shear coefficient", scalars[:, ak.SHEAR] >= 0, ">= 0"),
        (
            ak.AOA_MAX,
            "aoa_max",
            (scalars[:, ak.AOA_MAX] > 0) & (scalars[:, ak.AOA_MAX] <= breaks[-1]),
            f"in (0, {breaks[-1]!r}] rad",
        ),
        (ak.SPIN_MAX, "spin_max", scalars[:, ak.SPIN_MAX] > 0, "> 0 rad/s (inf for no limit)"),
    )
    for index, label, good, allowed in bounds:
        if not good.all():
            member = int(np.argmin(good))
            value = float(scalars[member, index])
            raise ValueError(
                f"scalars[{member}, {index}]: {label} {value!r} is not allowed; it must be {allowed}"
            )
    return StackedKernel(*arrays)


def check_members(members, n_members: int, n_flights: int) -> np.ndarray:
    """The member index of every flight as int64, checked against ``K`` members.

    The compiled loop does not check array bounds, so an index outside
    ``[0, K)`` would read another member's memory: it is refused here.
    """
    index = np.asarray(members)
    if index.shape != (n_flights,) or (index.size and not np.issubdtype(index.dtype, np.integer)):
        raise ValueError(f"members: need {n_flights} whole-number member indices, got shape {index.shape}")
    index = np.ascontiguousarray(index, dtype=np.int64)
    outside = (index < 0) | (index >= n_members)
    if outside.any():
        raise ValueError(
            f"members: index {int(index[np.argmax(outside)])} is not a member; allowed: 0 to {n_members - 1}"
        )
    return index
