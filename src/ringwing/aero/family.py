"""The family of reconstructed X-Zylo tables: many members at once, for uncertainty studies.

The shipped version-2 tables are one member (the nominal one) of a family of
tables that all satisfy the paper's statements
(:mod:`ringwing.aero.reconstruction`, :data:`~ringwing.aero.reconstruction.SHAPE_PARAMETERS`).
A :class:`TableFamily` builds members from values of the shape parameters
and hands them to the batch engine as stacked kernels: one not-a-knot
cubic spline over data of shape (nodes, members) and a closed-form mirror
past 90 deg, no loop over members or angles in Python.  A member's kernel is
the kernel of the :class:`~ringwing.aero.table.AeroTable` made of its data
(tested to round-off).
"""

from __future__ import annotations

import math

import numpy as np

from . import reconstruction as rec
from . import reconstruction_v3 as rec_v3
from .base import blasius_shear_coef

#: Table versions that have a family: version -> the module that builds its members.
VERSIONS = {rec.VERSION: rec, rec_v3.VERSION: rec_v3}


class TableFamily:
    """Members of the reconstruction family of one turbulence model.

    Parameters
    ----------
    model : {"k-omega-sst", "transition-sst"}
        Turbulence model of the version-2 reconstruction.
    reference_area, reference_length : float, optional
        Geometry the members are flown on (m^2, m); default the X-Zylo's
        ``d l`` and mean chord (a ring of other size rescales the
        non-dimensional members, as :meth:`AeroModel.for_geometry` does).
    version : {2, 3}, optional
        Table version (:data:`VERSIONS`): 2 (default, :mod:`.reconstruction`)
        or 3 (:mod:`.reconstruction_v3`, the smooth separated branch); both
        have the same shape parameters.
    """

    def __init__(
        self,
        model: str,
        reference_area: float = rec.REFERENCE_AREA,
        reference_length=rec.CHORD,
        version: int = rec.VERSION,
    ):
        if model not in rec.MODELS:
            raise ValueError(f"model: {model!r} has no table family; allowed: {', '.join(rec.MODELS)}")
        if version not in VERSIONS:
            allowed = ", ".join(map(str, VERSIONS))
            raise ValueError(f"version: {version!r} has no table family; allowed: {allowed}")
        self.model = model
        self.reference_area = float(reference_area)
        self.reference_length = float(reference_length)
        self._version = int(version)
        self._builder = VERSIONS[self._version]

    @property
    def name(self) -> str:
        """Name of the nominal table (``k-omega-sst@2``)."""
        return f"{self.model}@{self._version}"

    @property
    def version(self) -> int:
        """Table version of the family."""
        return self._version

    @property
    def open_issue_parameters(self) -> tuple:
        """The dimensions of the paper's open issue i (Reynolds number, spin corrections).

        A study's ``open_issues`` term varies them, its ``table`` term the others
        (:data:`ringwing.analysis.uncertainty.OPEN_ISSUES_TERM`).
        """
        return rec.KERNEL_PARAMETERS

    @property
    def parameters(self) -> dict:
        """Shape parameter name -> :class:`~ringwing.aero.reconstruction.ShapeParameter`."""
        return dict(rec.SHAPE_PARAMETERS)

    def __repr__(self) -> str:
        return (
            f"TableFamily({self.model!r}, reference_area={self.reference_area!r}, "
            f"reference_length={self.reference_length!r}, version={self._version!r})"
        )

    def for_geometry(self, reference_area: float, reference_length: float) -> TableFamily:
        """The same family on another reference area and length."""
        return TableFamily(self.model, reference_area, reference_length, self._version)

    def nominal(self) -> dict[str, float]:
        """Shape parameters of the nominal member (the shipped table)."""
        return rec.nominal_shape()

    def extreme_members(self) -> list[dict[str, float]]:
        """The nominal member, then each shape parameter at its low and at its high end (1 + 2p members)."""
        members = [self.nominal()]
        for name, p in self.parameters.items():
            for value in (p.low, p.high):
                members.append({**self.nominal(), name: value})
        return members

    def table(self, shape: dict | None = None):
        """One member as an :class:`~ringwing.aero.table.AeroTable` (on this family's geometry)."""
        from .table import AeroTable

        grid = np.deg2rad(rec.GRID_DEG)
        cl, cd, cop = self._builder.curves(self.model, grid, shape)
        if cl.shape[0] != 1:
            raise ValueError("shape: table() builds one member; use stacked_kernels() for many")
        options = self._builder.table_options(self.model)
        if shape:
            options["name"] = f"{self.name}[{', '.join(f'{k}={v:g}' for k, v in sorted(shape.items()))}]"
        values = {name: (shape or {}).get(name, p.nominal) for name, p in self.parameters.items()}
        options["spin_poly"] = rec.spin_poly([values["spin_scale"]])[0]
        options["laminar_drag"] = float(rec.laminar_drag(cd[0, 0], values["reynolds_share"]))
        table = AeroTable(grid, cl[0], cd[0], cop[0], **options)
        return table.for_geometry(self.reference_area, self.reference_length)

    def member_coefficients(self, values: dict):
        """Kernel arrays of members (see :meth:`stacked_kernels`), as a tuple of arrays."""
        from scipy.interpolate import CubicSpline

        from ringwing.core.aerokernel import CD_VISCOUS, N_SCALARS, mirror_coefficients

        grid = np.deg2rad(rec.GRID_DEG)
        curves = self._builder.curves(self.model, grid, values)
        k = curves[0].shape[0]
        members = rec._member_values(values)  # checked, broadcast to K (the kernel parameters too)
        laminar = rec.laminar_drag(curves[1][:, 0], members["reynolds_share"])  # (K,)
        # one spline over (nodes, members): the same not-a-knot spline AeroTable makes of each member;
        # each member's pieces to 90 deg and their mirror images beyond are written straight into the
        # kernel's C-contiguous arrays (no concatenated copies of 10,000-member stacks)
        m = grid.size - 1
        arrays = []
        for curve, sign, offset, scale in (
            (curves[0], -1.0, 0.0, None),
            (curves[1], 1.0, 0.0, None),
            (curves[2], -1.0, self.reference_length, self.reference_length),  # COP fraction -> metres
        ):
            pieces = np.moveaxis(CubicSpline(grid, curve.T, bc_type="not-a-knot", axis=0).c, -1, 0)
            out = np.empty((k, 4, 2 * m))
            if scale is None:
                out[..., :m] = pieces
            else:
                np.multiply(pieces, scale, out=out[..., :m])
            if sign > 0:  # the drag: its laminar part goes to the kernel's sqrt(nu / v) term
                out[:, 3, :m] -= laminar[:, None]
            mirror_coefficients(grid, out[..., :m], sign, offset, out=out[..., m:])
            arrays.append(out)
        cl, cd, cop = arrays
        breaks = np.concatenate([grid, math.pi - grid[-2::-1]])
        scalars = np.empty((k, N_SCALARS))
        scalars[:] = [
            self.reference_area,
            0.0,
            blasius_shear_coef(self.reference_length),
            math.pi,
            2 * math.pi * rec.SPIN_CORRECTION_MAX_HZ,
        ]
        # AeroTable.cd_viscous_coef of each member: a sqrt(Re_table / l)
        scalars[:, CD_VISCOUS] = laminar * math.sqrt(rec.REYNOLDS / self.reference_length)
        spin = rec.spin_poly(members["spin_scale"])
        return breaks, cl, cd, cop, spin, scalars

    def stacked_kernels(self, values: dict):
        """Stacked kernels of the members given by ``values``.

        Parameters
        ----------
        values : dict
            Shape parameter name -> array of K values (or a scalar); missing
            names take their nominal value.  Values outside a parameter's
            admissible range raise a ValueError naming it.

        Returns
        -------
        ringwing.core.members.StackedKernel
            Shared breakpoints over 0 to 180 deg (mirrored past 90 deg as
            :func:`~ringwing.core.aerokernel.mirror_beyond_90` does) and
            member arrays of shape (K, 4, m), (K, 3, 4) and (K, 5).
        """
        from ringwing.core.members import StackedKernel

        return StackedKernel(*self.member_coefficients(values))
