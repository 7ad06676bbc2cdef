"""Spinning axisymmetric bodies: the ring wing and its presets.

The flight core does not know what a ring is: it flies any axisymmetric
spinning body described by a :class:`Body` (mass, spin inertia, centre of
mass, the radius and area on which the wall shear acts).  :class:`Ring`
is the thin hollow cylinder of the paper and produces its :class:`Body`.

Lengths are metres and masses kilograms inside; the presets are written in
the paper's units (mm, g) and converted once here.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, fields, replace

from . import _validation as check
from ._validation import show
from .errors import InputError
from .parameters import MAGNUS_LIMIT, RANGES

MM = 1e-3
GRAM = 1e-3


def shell_spin_inertia(mass, outer_radius, inner_radius):
    """Spin inertia of a uniform hollow cylinder, ``m (r_i^2 + r_a^2) / 2`` (section 'Basic Mechanics').

    Scalars or numpy arrays (one value per flight of a batch), SI units.
    """
    return 0.5 * mass * (inner_radius**2 + outer_radius**2)


def shell_transverse_inertia(mass, outer_radius, inner_radius, chord):
    """Inertia of a uniform hollow cylinder about a diameter through its centre, kg m^2.

    ``m ((r_a^2 + r_i^2)/4 + l^2/12)``: a thick-walled tube, the difference of two uniform solid
    cylinders, each ``m (3 r^2 + l^2)/12`` about such a diameter.  Scalars or numpy arrays.
    """
    return mass * ((outer_radius**2 + inner_radius**2) / 4.0 + chord**2 / 12.0)


def shell_wetted_area(outer_radius, inner_radius, chord):
    """Inner plus outer surface of a hollow cylinder, ``2 pi (r_a + r_i) l``, m^2 (scalars or arrays)."""
    return 2 * math.pi * (outer_radius + inner_radius) * chord


def check_terms(body, radius: float) -> None:
    """Check (and store as floats) the missing terms of a Body or Ring: finite, and within range."""
    coef = check.finite("magnus_coef", body.magnus_coef)
    if abs(coef) > MAGNUS_LIMIT:
        raise InputError(
            "magnus_coef", f"{show(coef)} is outside [-{MAGNUS_LIMIT:g}, {MAGNUS_LIMIT:g}]",
            value=coef, allowed=f"[-{MAGNUS_LIMIT:g}, {MAGNUS_LIMIT:g}]",
        )  # fmt: skip
    object.__setattr__(body, "magnus_coef", coef)
    for name in ("cop_offset", "cop_offset_side"):
        offset = check.finite(name, getattr(body, name))
        if abs(offset) > radius:
            raise cop_off_body(name, offset, radius)
        object.__setattr__(body, name, offset)


def cop_off_body(name: str, offset: float, radius: float) -> InputError:
    """The error of a centre of pressure ``offset`` (m) off the axis of a body of ``radius`` (m)."""
    return InputError(
        name,
        f"{show(offset)} m puts the centre of pressure off the body, more than the radius "
        f"{show(radius)} m from the axis",
        value=offset,
        allowed=f"[-{show(radius)}, {show(radius)}] m",
    )


@dataclass(frozen=True)
class Body:
    """What the flight core needs to know about a spinning axisymmetric body.

    Attributes
    ----------
    mass : float
        kg.
    spin_inertia : float
        Moment of inertia about the symmetry axis, kg m^2.
    com_from_nose : float
        Centre of mass behind the tip (the leading-edge point on the axis), m.
    length : float
        Axial length of the body, m; the centre of mass lies within it.
    spin_radius : float
        Radius at which the wall shear of the spin decay acts, m.
    wetted_area : float
        Area on which the wall shear acts, m^2.
    reference_area : float
        Area of the body's own aerodynamic reference, m^2 (informative: the
        forces use the aerodynamic model's reference area).
    magnus_coef, cop_offset, cop_offset_side : float
        The ring's missing terms (sec:OpenIssues, item v; :mod:`ringwing.core.dynamics`), 0 by
        default: the coefficient ``C_M`` of a Magnus side force ``rho S C_M r_a (omega x v)/2``
        (in [-10, 10]), and the centre of pressure's offset from the axis along the lift
        direction and normal to the plane of the axis and the airspeed, m (at most the spin
        radius, off the body beyond).
    rim_radius : float
        A flying disc's rim radius, m: it touches down at its lowest rim point, and its centre
        of mass is its centre (``com_from_nose = 0``); 0 (the default) for a ring, which
        touches down at its tip.
    spin_damping : float
        Spin damping ``k`` of a disc, m s: a torque ``q S k omega`` against the spin on top of
        the wall shear (Hummel's ``-C_Nr`` times the diameter); 0 by default.
    disc_damping : tuple of 3 floats
        A disc's roll damping, pitch damping and roll torque from the spin, m s (Hummel's
        coefficients times the diameter; :mod:`ringwing.core.dynamics`); zeros by default.
    transverse_inertia : float, optional
        Moment of inertia about a diameter through the centre of mass, kg m^2: the full rigid
        body (``dynamics="rigid"``, :mod:`ringwing.core.rigid`) needs it, the gyroscopic model
        never uses it.  None (the default) for a body that does not say.
    """

    mass: float
    spin_inertia: float
    com_from_nose: float
    length: float
    spin_radius: float
    wetted_area: float
    reference_area: float
    magnus_coef: float = 0.0
    cop_offset: float = 0.0
    cop_offset_side: float = 0.0
    rim_radius: float = 0.0
    spin_damping: float = 0.0
    disc_damping: tuple = (0.0, 0.0, 0.0)
    transverse_inertia: float | None = None

    def __post_init__(self):
        for name in ("mass", "spin_inertia", "length", "spin_radius", "wetted_area", "reference_area"):
            object.__setattr__(self, name, check.positive(name, getattr(self, name)))
        check_terms(self, self.spin_radius)
        for name in ("rim_radius", "spin_damping"):
            object.__setattr__(self, name, check.non_negative(name, getattr(self, name)))
        damping = tuple(check.finite(f"disc_damping[{i}]", v) for i, v in enumerate(self.disc_damping))
        if len(damping) != 3:
            raise InputError("disc_damping", f"{len(damping)} values; 3 are needed (roll, pitch, spin roll)")
        object.__setattr__(self, "disc_damping", damping)
        if self.transverse_inertia is not None:
            inertia = check.positive("transverse_inertia", self.transverse_inertia, " kg m^2")
            object.__setattr__(self, "transverse_inertia", inertia)
        object.__setattr__(self, "com_from_nose", check.finite("com_from_nose", self.com_from_nose))
        if self.rim_radius > 0.0:  # a disc, centred on its COM: no tip ahead of it
            if self.com_from_nose != 0.0:
                raise InputError(
                    "com_from_nose", f"{show(self.com_from_nose)} m is not allowed for a disc (a body with a "
                    "rim); its centre of mass is its centre, 0", value=self.com_from_nose, allowed="0 m",
                )  # fmt: skip
        elif not 0.0 < self.com_from_nose < self.length:
            raise ValueError(
                f"com_from_nose: {show(self.com_from_nose)} m is outside the body; "
                f"it must lie in (0, {show(self.length)}) m behind the tip"
            )


@dataclass(frozen=True)
class Ring:
    """A thin ring wing (hollow cylinder) with an optional wavy trailing edge.

    Parameters
    ----------
    outer_diameter : float
        m.
    thickness : float
        Wall thickness at the leading edge, m; the inner radius is the outer
        radius minus this (the paper's ``r_i``).
    chord_mean, chord_min, chord_max : float
        Axial length (chord) of the ring, m: the mean and the extremes of
        the sinusoidal trailing edge.
    mass : float
        kg.
    com_from_leading_edge : float
        Centre of mass behind the leading edge, m; must lie on the chord.
    trailing_edge_waves : int
        Number of full sine waves of the trailing edge (0 for a straight edge).
    trailing_edge_amplitude : float, optional
        Half the peak-to-peak axial extent of the trailing edge wave, m;
        default ``(chord_max - chord_min) / 2``.
    thickness_trailing_edge : float, optional
        Wall thickness at the trailing edge, m (informative).
    magnus_coef, cop_offset, cop_offset_side : float
        The missing terms of :class:`Body`, 0 by default: the Magnus coefficient (dimensionless)
        and the centre of pressure's two offsets, m.
    name : str
        A label.

    Notes
    -----
    Spin inertia of the hollow cylinder, ``I = m (r_i^2 + r_a^2) / 2``
    (section 'Basic Mechanics'), assuming uniform mass distribution as the
    paper does; the reference area ``S = d l_mean`` (eq:liftRibnerPIVKO) and
    the wetted area (inner plus outer surface) ``2 pi (r_a + r_i) l_mean``.
    The transverse inertia, about a diameter through the middle of the chord, is that of the
    same uniform shell, ``I_t = m ((r_a^2 + r_i^2)/4 + l_mean^2/12)``
    (:func:`shell_transverse_inertia`): only the full rigid body
    (``dynamics="rigid"``) uses it, and the paper gives none.  The real X-Zylo is heavier at its
    leading edge (its COM lies ahead of mid-chord), which a uniform shell ignores; the rigid
    body's departure from the gyroscopic model depends on ``I_t`` through the nutation's
    frequency ``I omega / I_t`` (docs/physics.md).

    Examples
    --------
    >>> import ringwing as rw
    >>> ring = rw.Ring.preset("xzylo-painted")
    >>> ring.outer_diameter, round(ring.mass * 1e3, 2), round(ring.com_from_leading_edge * 1e3, 1)  # m, g, mm
    (0.097, 23.97, 13.0)
    """

    outer_diameter: float
    thickness: float
    chord_mean: float
    chord_min: float
    chord_max: float
    mass: float
    com_from_leading_edge: float
    trailing_edge_waves: int = 0
    trailing_edge_amplitude: float | None = None
    thickness_trailing_edge: float | None = None
    magnus_coef: float = 0.0
    cop_offset: float = 0.0
    cop_offset_side: float = 0.0
    name: str = field(default="ring", compare=False)

    def __post_init__(self):
        # store plain floats so that numpy scalars or ints behave like the documented floats
        for name in ("outer_diameter", "thickness", "chord_mean", "chord_min", "chord_max", "mass"):
            object.__setattr__(
                self, name, check.positive(name, getattr(self, name), " m" if name != "mass" else " kg")
            )
        # the one range of each quantity, as aero solve and the studies have it (docs/validity.md)
        RANGES["diameter"].check(self.outer_diameter, "outer_diameter")
        RANGES["chord"].check(self.chord_mean, "chord_mean")
        com = check.finite("com_from_leading_edge", self.com_from_leading_edge)
        object.__setattr__(self, "com_from_leading_edge", com)
        if self.thickness >= self.outer_diameter / 2:
            raise ValueError(
                f"thickness: {show(self.thickness)} m is not allowed; it must be below the outer radius "
                f"{show(self.outer_diameter / 2)} m"
            )
        if not self.chord_min <= self.chord_mean <= self.chord_max:
            raise ValueError(
                f"chord_mean: {show(self.chord_mean)} m must lie between chord_min {show(self.chord_min)} m "
                f"and chord_max {show(self.chord_max)} m"
            )
        if not 0.0 < com < self.chord_max:
            raise ValueError(
                f"com_from_leading_edge: {show(com)} m is outside the chord; it must lie in "
                f"(0, {show(self.chord_max)}) m behind the leading edge"
            )
        waves = self.trailing_edge_waves
        if not isinstance(waves, int) or isinstance(waves, bool) or waves < 0:
            raise ValueError(f"trailing_edge_waves: {waves!r} is not allowed; it must be a whole number >= 0")
        RANGES["te_waves"].check(waves, "trailing_edge_waves")
        if self.trailing_edge_amplitude is None:
            amplitude = (self.chord_max - self.chord_min) / 2
        else:
            amplitude = check.non_negative("trailing_edge_amplitude", self.trailing_edge_amplitude, " m")
        object.__setattr__(self, "trailing_edge_amplitude", amplitude)
        height = RANGES["te_amplitude"]  # crest to trough: twice the ring's (half) amplitude
        if waves and not height.contains(2.0 * amplitude):
            raise InputError(
                "trailing_edge_amplitude",
                f"{show(amplitude)} m, a crest-to-trough height of {show(2.0 * amplitude)} m, is outside "
                f"{height.allowed} of height, {height.why} (docs/validity.md)",
                value=amplitude,
                allowed=f"[{height.low / 2:g}, {height.high / 2:g}] m",
            )
        if self.thickness_trailing_edge is not None:
            thin = check.positive("thickness_trailing_edge", self.thickness_trailing_edge, " m")
            object.__setattr__(self, "thickness_trailing_edge", thin)
        check_terms(self, self.outer_radius)

    # --- derived geometry ---------------------------------------------------
    @property
    def outer_radius(self) -> float:
        """r_a, m."""
        return self.outer_diameter / 2

    @property
    def inner_radius(self) -> float:
        """r_i = r_a - thickness at the leading edge, m."""
        return self.outer_radius - self.thickness

    @property
    def aspect_ratio(self) -> float:
        """lambda = l_mean / d (the paper's definition, eq:liftRibnerPIVKO)."""
        return self.chord_mean / self.outer_diameter

    @property
    def reference_area(self) -> float:
        """S = d * l_mean, m^2."""
        return self.outer_diameter * self.chord_mean

    @property
    def wetted_area(self) -> float:
        """Inner plus outer surface, 2 pi (r_a + r_i) l_mean, m^2."""
        return shell_wetted_area(self.outer_radius, self.inner_radius, self.chord_mean)

    @property
    def spin_inertia(self) -> float:
        """I = m (r_i^2 + r_a^2) / 2, kg m^2."""
        return shell_spin_inertia(self.mass, self.outer_radius, self.inner_radius)

    @property
    def transverse_inertia(self) -> float:
        """I_t = m ((r_a^2 + r_i^2)/4 + l_mean^2/12), kg m^2 (the class notes)."""
        return shell_transverse_inertia(self.mass, self.outer_radius, self.inner_radius, self.chord_mean)

    def body(self) -> Body:
        """The :class:`Body` the flight core flies."""
        return Body(
            mass=self.mass,
            spin_inertia=self.spin_inertia,
            com_from_nose=self.com_from_leading_edge,
            length=self.chord_max,
            spin_radius=self.outer_radius,
            wetted_area=self.wetted_area,
            reference_area=self.reference_area,
            magnus_coef=self.magnus_coef,
            cop_offset=self.cop_offset,
            cop_offset_side=self.cop_offset_side,
            transverse_inertia=self.transverse_inertia,
        )

    def with_changes(self, **changes) -> Ring:
        """A copy with some fields replaced (validated again); an unknown field is a ValueError."""
        check.field_names("Ring", changes, [f.name for f in fields(self)])
        return replace(self, **changes)

    # --- presets --------------------------------------------------------------
    @classmethod
    def preset(cls, name: str) -> Ring:
        """A ring from the paper, by name: ``"xzylo"`` or ``"xzylo-painted"``."""
        check.choice("ring", name, tuple(PRESETS))
        return PRESETS[name]

    @staticmethod
    def preset_names() -> tuple[str, ...]:
        """Names accepted by :meth:`preset`."""
        return tuple(PRESETS)


#: The X-Zylo of the paper ('Relevant Data' box and section 'Preparatory
#: Measurements'): 22.73 +- 0.16 g, COM 12.2 +- 0.1 mm behind the leading
#: edge (the box prints "1.22 +- 0.01 mm", a unit slip for cm: the text gives
#: 12.2 mm), d = 97.0 mm, chord 48.0-61.0 mm (mean 54.5 mm), 1 mm thick at the
#: leading edge and 0.25 mm at the trailing edge, 5 trailing-edge waves.  The
#: caption of fig:GeometryXZylo calls the wave "amplitude 13 mm", which is the
#: peak-to-peak extent 61.0 - 48.0 mm; the amplitude here is half of it.
XZYLO = Ring(
    outer_diameter=97.0 * MM,
    thickness=1.0 * MM,
    chord_mean=54.5 * MM,
    chord_min=48.0 * MM,
    chord_max=61.0 * MM,
    mass=22.73 * GRAM,
    com_from_leading_edge=12.2 * MM,
    trailing_edge_waves=5,
    trailing_edge_amplitude=6.5 * MM,
    thickness_trailing_edge=0.25 * MM,
    name="xzylo",
)

#: The painted X-Zylo used in all the paper's launches (section 'Preparatory
#: Measurements'): +1.24 g of paint, COM moved from 12.2 to 13.0 mm.  The
#: paper writes the added mass as "10.5 %"; 1.24 g of 22.73 g is 5.5 %.
XZYLO_PAINTED = replace(
    XZYLO, mass=(22.73 + 1.24) * GRAM, com_from_leading_edge=13.0 * MM, name="xzylo-painted"
)

PRESETS = {"xzylo": XZYLO, "xzylo-painted": XZYLO_PAINTED}

#: One-sigma uncertainties of the presets as the paper states them (SI).
PRESET_UNCERTAINTY = {
    "xzylo": {"mass": 0.16 * GRAM, "com_from_leading_edge": 0.1 * MM},
    "xzylo-painted": {"mass": 0.16 * GRAM, "com_from_leading_edge": 0.1 * MM},
}
