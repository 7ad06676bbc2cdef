"""Launch conditions and the surrounding air.

Coordinates (fig:coordinate-system): ``x`` downrange along the launch
heading, ``z`` up, ``y`` to the thrower's left, right-handed.  "Swerving to
the right" is therefore motion towards negative ``y``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields, replace

import numpy as np

from . import _validation as check
from ._validation import show
from .core import layout as lay
from .errors import InputError
from .wind import STILL_AIR, Wind

#: Spin directions, named as the thrower sees the ring from behind.
#: ``"cw"`` (clockwise seen from behind) is right-handed about the flight
#: direction: the angular momentum points forward along the axis.
SPIN_DIRECTIONS = {"cw": 1.0, "ccw": -1.0}

#: Default spin direction.  The paper never states its spin direction; it
#: reports that launch 1 first swerves to the right and later, after the
#: torque flip, to the left (discussion of fig:allResultPlots b).  With the
#: physically signed torque of :mod:`ringwing.core.dynamics` and the COP in
#: front of the COM early in the flight, that is the clockwise spin; the
#: test ``test_default_spin_swerves_right_first`` checks it.
DEFAULT_SPIN_DIRECTION = "cw"


@dataclass(frozen=True)
class Launch:
    """How the ring leaves the hand or the launcher.

    Parameters
    ----------
    speed : float
        Launch speed of the centre of mass, m/s (> 0).
    angle_deg : float
        Launch angle: between the velocity and its projection on the ground,
        degrees, in (-90, 90).
    spin_hz : float
        Spin rate, Hz (> 0: the gyroscopic model needs spin).
    height : float
        Height of the tip (the leading-edge point on the axis) at release,
        m (> 0: above the ground).  The paper uses 1.40 m (section
        'Influence of the Launch Angle').
    aoa_deg : float
        Initial angle of attack, degrees, in (-90, 90): the axis is pitched
        up (positive) or down from the velocity in the vertical plane of the
        launch (section 'Human Induced Launch').  Default 0, the launcher's
        condition (eq:RingAxisInitial).
    heading_deg : float
        Direction of the launch in the ground plane, degrees from the x axis
        towards y (left), in (-180, 180].  Default 0.
    spin_direction : str
        ``"cw"`` or ``"ccw"`` as seen by the thrower from behind; see
        :data:`DEFAULT_SPIN_DIRECTION`.  For a :class:`~ringwing.Disc`, as seen from above
        (``"cw"``: a right-handed backhand or a left-handed forehand).
    roll_deg : float
        Roll of the body about its velocity at release, degrees, in [-90, 90], right-handed
        about the flight direction; default 0.  It turns the axis about the velocity: a ring
        launched with an angle of attack then meets the air in a tilted plane; a disc's right
        edge goes down (with heading 0: anhyzer for a right-handed backhand, hyzer for a
        forehand).
    aoa_rate_deg_s : float
        Rate at which the axis pitches at release, deg/s (positive: away from the velocity, the
        angle of attack growing), about the axis' pitch axis (horizontal and normal to the
        launch plane, rolled with ``roll_deg``): a hand throw's wobble.  Default 0.  Only the
        full rigid body (``dynamics="rigid"``) can start so: the gyroscopic model's axis turns
        with the torque alone.  Its size is at most the spin's, ``360 spin_hz`` deg/s.
    release_x, release_y : float
        Where the release point (a ring's tip, a disc's centre) stands on the ground, m; default
        the origin.  The distance and the drift of the summary are measured from it, along and
        across the heading.

    Notes
    -----
    For a disc (:class:`~ringwing.Disc`) the axis is its upper normal: the velocity direction
    pitched up by ``90 deg + aoa_deg``, so ``aoa_deg`` is the angle between the velocity and
    the disc's plane (positive: the air meets its underside), then rolled by ``roll_deg``.

    Examples
    --------
    >>> import ringwing as rw
    >>> launch = rw.Launch(speed=15.94, angle_deg=11.77, spin_hz=18.5)
    >>> launch.height  # m, the paper's release height by default
    1.4
    >>> round(launch.spin, 2)  # rad/s
    116.24
    >>> launch.with_changes(angle_deg=6.0).angle_deg
    6.0
    """

    speed: float
    angle_deg: float
    spin_hz: float
    height: float = 1.40
    aoa_deg: float = 0.0
    heading_deg: float = 0.0
    spin_direction: str = DEFAULT_SPIN_DIRECTION
    roll_deg: float = 0.0
    aoa_rate_deg_s: float = 0.0
    release_x: float = 0.0
    release_y: float = 0.0

    def __post_init__(self):
        checked = {
            "speed": check.positive("speed", self.speed, " m/s"),
            "angle_deg": check.open_interval("angle_deg", self.angle_deg, -90.0, 90.0, " deg"),
            "spin_hz": check.positive("spin_hz", self.spin_hz, " Hz"),
            "height": check.finite("height", self.height),
            "aoa_deg": check.open_interval("aoa_deg", self.aoa_deg, -90.0, 90.0, " deg"),
            "heading_deg": check.finite("heading_deg", self.heading_deg),
            "roll_deg": check.finite("roll_deg", self.roll_deg),
            "aoa_rate_deg_s": check.finite("aoa_rate_deg_s", self.aoa_rate_deg_s),
            "release_x": check.finite("release_x", self.release_x),
            "release_y": check.finite("release_y", self.release_y),
        }
        spin_deg_s = 360.0 * checked["spin_hz"]
        if abs(checked["aoa_rate_deg_s"]) > spin_deg_s:
            raise InputError(
                "aoa_rate_deg_s", f"{show(self.aoa_rate_deg_s)} deg/s is faster than the spin, "
                f"{show(spin_deg_s)} deg/s; a wobble of at most the spin's rate is allowed",
                value=self.aoa_rate_deg_s, allowed=f"[-{show(spin_deg_s)}, {show(spin_deg_s)}] deg/s",
            )  # fmt: skip
        if not -90.0 <= checked["roll_deg"] <= 90.0:
            raise InputError(
                "roll_deg", f"{show(self.roll_deg)} deg is outside the allowed range [-90, 90] deg",
                value=self.roll_deg, allowed="[-90, 90] deg",
            )  # fmt: skip
        if checked["height"] <= 0.0:
            raise InputError(
                "height",
                f"{show(self.height)} m puts the release on or below the ground; it must be > 0 m"
            )
        if not -180.0 < checked["heading_deg"] <= 180.0:
            raise InputError(
                "heading_deg",
                f"{show(self.heading_deg)} deg is outside the allowed range (-180, 180] deg"
            )
        check.choice("spin_direction", self.spin_direction, tuple(SPIN_DIRECTIONS))
        for name, value in checked.items():  # store plain floats (numpy scalars, ints in)
            object.__setattr__(self, name, value)

    @property
    def angle(self) -> float:
        """Launch angle, rad."""
        return math.radians(self.angle_deg)

    @property
    def aoa(self) -> float:
        """Initial angle of attack, rad."""
        return math.radians(self.aoa_deg)

    @property
    def heading(self) -> float:
        """Heading, rad."""
        return math.radians(self.heading_deg)

    @property
    def spin(self) -> float:
        """Spin rate, rad/s."""
        return 2.0 * math.pi * self.spin_hz

    @property
    def spin_sign(self) -> float:
        """+1 when the angular momentum points forward along the axis."""
        return SPIN_DIRECTIONS[self.spin_direction]

    @property
    def roll(self) -> float:
        """Roll at release, rad."""
        return math.radians(self.roll_deg)

    def velocity(self) -> np.ndarray:
        """Launch velocity vector ``v(t0)`` (section 'Basic Mechanics'), m/s."""
        return launch_vectors(self.speed, self.angle, self.aoa, self.heading)[0]

    def axis(self, disc: bool = False) -> np.ndarray:
        """Unit axis at release: the velocity pitched up by ``aoa`` (a disc: ``90 deg + aoa``), rolled.

        For a ring with ``aoa_deg == 0`` this is eq:RingAxisInitial, ``R_axis = v/|v|``.
        """
        return launch_vectors(self.speed, self.angle, self.aoa, self.heading, self.roll, disc)[1]

    @property
    def aoa_rate(self) -> float:
        """Pitch rate of the axis at release, rad/s."""
        return math.radians(self.aoa_rate_deg_s)

    def initial_state(
        self, com_from_nose: float, spin_inertia: float, disc: bool = False,
        transverse_inertia: float | None = None,
    ) -> np.ndarray:  # fmt: skip
        """State vector at release for a body with the given COM and inertia (see :func:`initial_states`).

        With ``transverse_inertia`` the full rigid body's state (13 entries, with the quaternion
        and the wobble of :attr:`aoa_rate_deg_s`); without it the gyroscopic model's (9).
        """
        sign = disc_spin_sign(self.spin_sign) if disc else self.spin_sign
        state = initial_states(
            self.speed, self.angle, self.spin, self.height, self.aoa, self.heading, sign,
            com_from_nose, spin_inertia, self.roll, disc, (self.release_x, self.release_y),
        )  # fmt: skip
        if transverse_inertia is None:
            return state
        return rigid_states(
            state, self.speed, self.angle, self.aoa, self.heading, self.roll, disc, self.aoa_rate,
            transverse_inertia,
        )  # fmt: skip

    @classmethod
    def from_shotshaper(
        cls, *, speed: float, omega: float, pitch: float, roll_angle: float = 0.0,
        nose_angle: float = 0.0, position=(0.0, 0.0, 1.5), yaw: float = 0.0,
    ) -> Launch:  # fmt: skip
        """The launch of a disc thrown as shotshaper's ``DiscGolfDisc.shoot`` takes it, in its units.

        shotshaper (K. E. Giljarhus et al., https://github.com/kegiljarhus/shotshaper) starts a
        throw from ``speed`` (m/s), ``omega`` (the spin, rad/s; positive as a right-handed
        backhand spins, clockwise seen from above), ``pitch`` (the launch angle, deg), ``yaw``
        (deg, positive to the right), ``roll_angle`` and ``nose_angle`` (its Euler angles phi
        and theta, deg) and ``position`` (m, z up; x and y become :attr:`release_x` and
        :attr:`release_y`).  Its ``initialize_shot`` makes the velocity
        ``U (cos pitch cos yaw, -cos pitch sin yaw, sin pitch)`` and the attitude ``(phi,
        theta, 0) + T_12(phi, theta, 0) (0, pitch, 0)``, whose disc normal in its Earth axes is
        the last row of ``T_12``: ``(-sin theta, sin phi cos theta, cos phi cos theta)``.  This
        Launch has the same velocity, the same normal and the same spin (docs/discs.md gives the
        mapping; tests/test_disc.py checks it on three throws).

        Raises
        ------
        ValueError
            For a ``position`` that is not three finite numbers, or values a Launch refuses.
        """
        from .disc import shotshaper_state

        velocity, normal = shotshaper_state(speed, pitch, yaw, roll_angle, nose_angle)
        try:
            x, y, z = (check.finite(f"position[{i}]", v) for i, v in enumerate(position))
        except (TypeError, ValueError) as error:
            if isinstance(error, InputError):
                raise
            raise InputError(
                "position", f"{show(position)} is not allowed; three numbers (x, y, z) in m are needed",
                value=position, allowed="(x, y, z) m",
            ) from None  # fmt: skip
        return cls.for_disc(velocity, normal, spin=omega, height=z, release=(x, y))

    @classmethod
    def for_disc(cls, velocity, normal, *, spin: float, height: float, release=(0.0, 0.0)) -> Launch:
        """The disc launch of a velocity (m/s), an upper normal and a spin (rad/s, > 0 cw from above).

        ``release`` is the disc centre's ground position ``(x, y)``, m.
        """
        v = np.asarray(velocity, dtype=float)
        n = np.asarray(normal, dtype=float) / np.linalg.norm(normal)
        speed = float(np.linalg.norm(v))
        v_hat = v / speed
        angle = math.atan2(v[2], math.hypot(v[0], v[1]))
        heading = math.atan2(v[1], v[0])
        aoa = math.asin(max(-1.0, min(1.0, -float(n @ v_hat))))
        reference = launch_vectors(speed, angle, aoa, heading, 0.0, True)[1]
        # the roll turns the reference normal about the velocity into the given one
        ref_perp = reference - (reference @ v_hat) * v_hat
        n_perp = n - (n @ v_hat) * v_hat
        roll = math.atan2(float(np.cross(ref_perp, n_perp) @ v_hat), float(ref_perp @ n_perp))
        return cls(
            speed=speed, angle_deg=math.degrees(angle), spin_hz=abs(spin) / (2 * math.pi), height=height,
            aoa_deg=math.degrees(aoa), heading_deg=math.degrees(heading), roll_deg=math.degrees(roll),
            spin_direction="cw" if spin >= 0 else "ccw", release_x=release[0], release_y=release[1],
        )  # fmt: skip

    def with_changes(self, **changes) -> Launch:
        """A copy with some fields replaced (validated again); an unknown field is a ValueError."""
        check.field_names("Launch", changes, [f.name for f in fields(self)])
        return replace(self, **changes)


def launch_vectors(speed, angle, aoa, heading, roll=0.0, disc: bool = False):
    """Launch velocity and unit axis for scalars or arrays (SI, radians).

    ``v(t0) = speed (cos a cos psi, cos a sin psi, sin a)`` (section 'Basic
    Mechanics', with the heading ``psi``); the axis is the velocity direction
    pitched up by the initial angle of attack in the vertical plane (a disc's normal: by
    ``pi/2 + aoa``), then turned about the velocity by ``roll`` (right-handed; Rodrigues).

    Returns
    -------
    velocity, axis : ndarray, shape (..., 3)
    """
    speed, angle, aoa, heading, roll = np.broadcast_arrays(
        *(np.asarray(v, dtype=float) for v in (speed, angle, aoa, heading, roll))
    )
    pitch = angle + aoa + (0.5 * math.pi if disc else 0.0)
    velocity = np.stack(
        [
            speed * np.cos(angle) * np.cos(heading),
            speed * np.cos(angle) * np.sin(heading),
            speed * np.sin(angle),
        ],
        axis=-1,
    )
    axis = np.stack(
        [np.cos(pitch) * np.cos(heading), np.cos(pitch) * np.sin(heading), np.sin(pitch)], axis=-1
    )
    if np.any(roll != 0.0):  # (without a roll, the axis of before to the last bit)
        v_hat = velocity / np.linalg.norm(velocity, axis=-1, keepdims=True)
        c, s = np.cos(roll)[..., None], np.sin(roll)[..., None]
        along = np.sum(v_hat * axis, axis=-1, keepdims=True)
        axis = axis * c + np.cross(v_hat, axis) * s + v_hat * along * (1.0 - c)
    return velocity, axis


def initial_states(
    speed, angle, spin, height, aoa, heading, spin_sign, com_from_nose, spin_inertia, roll=0.0,
    disc: bool = False, release=(0.0, 0.0),
):  # fmt: skip
    """State vectors at release, for scalars or arrays of launches (SI, radians, rad/s).

    The tip starts at ``(x0, y0, height)`` (``release``, default the origin) and the COM lies
    ``com_from_nose``
    behind it on the axis (the equation after eq:RingAxisInitial);
    ``L = sign * I * omega * R_axis``.  A disc (``disc``) has its centre at ``(0, 0, height)``
    (``com_from_nose = 0``) and its normal as the axis; its ``spin_sign`` is the one of
    :func:`disc_spin_sign`.

    Returns
    -------
    ndarray, shape (..., 9)
    """
    velocity, axis = launch_vectors(speed, angle, aoa, heading, roll, disc)
    shape = velocity.shape[:-1]
    state = np.empty((*shape, lay.N_STATE))
    tip = np.zeros((*shape, 3))
    tip[..., 0] = release[0]
    tip[..., 1] = release[1]
    tip[..., 2] = height
    state[..., lay.X : lay.Z + 1] = tip - np.asarray(com_from_nose, dtype=float)[..., None] * axis
    state[..., lay.VX : lay.VZ + 1] = velocity
    momentum = (
        np.asarray(spin_sign, dtype=float)
        * np.asarray(spin_inertia, dtype=float)
        * np.asarray(spin, dtype=float)
    )
    state[..., lay.LX : lay.LZ + 1] = momentum[..., None] * axis
    return state


def pitch_axes(speed, angle, heading, roll=0.0):
    """Unit axes about which a positive :attr:`Launch.aoa_rate_deg_s` turns the axis, (..., 3).

    The horizontal right, ``(sin psi, -cos psi, 0)``, normal to the launch plane (a right-handed
    turn about it lifts the axis out of the velocity, as the initial angle of attack does), turned
    about the velocity by ``roll`` as the axis is (:func:`launch_vectors`).
    """
    speed, angle, heading, roll = np.broadcast_arrays(
        *(np.asarray(v, dtype=float) for v in (speed, angle, heading, roll))
    )
    right = np.stack([np.sin(heading), -np.cos(heading), np.zeros_like(heading)], axis=-1)
    velocity = launch_vectors(speed, angle, 0.0, heading)[0]
    v_hat = velocity / np.linalg.norm(velocity, axis=-1, keepdims=True)
    c, s = np.cos(roll)[..., None], np.sin(roll)[..., None]
    # right is normal to the velocity: Rodrigues' rotation without its component along v
    return right * c + np.cross(v_hat, right) * s


def rigid_states(
    states, speed, angle, aoa, heading, roll, disc, aoa_rate, transverse_inertia
):  # fmt: skip
    """The full rigid body's release states from the gyroscopic model's ones (:func:`initial_states`).

    The orientation is the quaternion that turns the body's third axis into the launch's axis
    (:func:`ringwing.core.rigid.quaternion_to_axis`); the angular momentum is the spin's,
    ``sign I omega n``, plus ``I_t`` times the wobble's angular velocity ``aoa_rate`` (rad/s)
    about :func:`pitch_axes`.

    Returns
    -------
    ndarray, shape (..., 13)
    """
    from .core.rigid import quaternion_to_axis

    states = np.asarray(states, dtype=float)
    _, axis = launch_vectors(speed, angle, aoa, heading, roll, disc)
    out = np.empty((*states.shape[:-1], lay.N_STATE_RIGID))
    out[..., : lay.N_STATE] = states
    wobble = np.asarray(aoa_rate, dtype=float) * np.asarray(transverse_inertia, dtype=float)
    out[..., lay.LX : lay.LZ + 1] += wobble[..., None] * pitch_axes(speed, angle, heading, roll)
    out[..., lay.QW :] = quaternion_to_axis(axis)
    return out


def disc_spin_sign(spin_direction_sign):
    """The core's spin sign of a disc from a Launch's ``spin_sign``: ``"cw"`` from above is ``L`` down."""
    return -np.asarray(spin_direction_sign, dtype=float)


#: Specific gas constant of dry air, J/(kg K).
R_DRY_AIR = 287.05
#: Sutherland's law for air (White, *Viscous Fluid Flow*, 3rd ed., table 1-2).
SUTHERLAND_MU_REF = 1.716e-5
SUTHERLAND_T_REF = 273.15
SUTHERLAND_S = 110.4


@dataclass(frozen=True)
class Environment:
    """The air (its density, viscosity and wind) and gravity.

    Parameters
    ----------
    density : float
        kg/m^3; default 1.204, the paper's value at 20 C.
    dynamic_viscosity : float
        kg/(m s); default 1.825e-5 (paper, 20 C).
    gravity : float
        m/s^2; default 9.81 (paper, +- 0.02).
    wind : Wind, optional
        The wind over the ground (:class:`ringwing.Wind`); default still air, the paper's gym.

    Notes
    -----
    The kinematic viscosity is derived, ``nu = mu / rho``; the defaults give
    1.516e-5 m^2/s, the paper's value (which it prints with the unit
    "kg/m^2"; it is m^2/s).
    """

    density: float = 1.204
    dynamic_viscosity: float = 1.825e-5
    gravity: float = 9.81
    wind: Wind = STILL_AIR

    def __post_init__(self):
        for name, unit in (("density", " kg/m^3"), ("dynamic_viscosity", " kg/(m s)"), ("gravity", " m/s^2")):
            object.__setattr__(self, name, check.positive(name, getattr(self, name), unit))
        if self.wind is None:
            object.__setattr__(self, "wind", STILL_AIR)
        if not isinstance(self.wind, Wind):
            raise InputError(
                "wind", f"{show(self.wind)} is not a Wind, e.g. Wind.uniform(3.0, direction_deg=180)",
                value=self.wind, allowed="Wind",
            )  # fmt: skip

    @property
    def wind_speed(self) -> float:
        """The mean wind's horizontal speed at its reference height, m/s (the registry's ``wind_speed``)."""
        return self.wind.speed

    @property
    def gust_intensity(self) -> float:
        """Standard deviation of the horizontal gusts, m/s; 0 without (the registry's ``gust_intensity``)."""
        return 0.0 if self.wind.gusts is None else self.wind.gusts.intensity

    @property
    def gust_seed(self) -> float:
        """Seed of the gust field; 0 without gusts (the registry's ``gust_seed``)."""
        return 0.0 if self.wind.gusts is None else float(self.wind.gusts.seed)

    @property
    def wind_direction_deg(self) -> float:
        """Where the mean wind blows towards, degrees (the registry's ``wind_direction``)."""
        return self.wind.direction_deg

    @property
    def kinematic_viscosity(self) -> float:
        """nu = mu / rho, m^2/s."""
        return self.dynamic_viscosity / self.density

    @classmethod
    def from_temperature_pressure(
        cls, temperature_c: float = 20.0, pressure_pa: float = 101325.0, gravity: float = 9.81
    ) -> Environment:
        """Dry air as an ideal gas, viscosity by Sutherland's law.

        Parameters
        ----------
        temperature_c : float
            Air temperature, degrees Celsius (> -273.15).
        pressure_pa : float
            Pa (> 0).
        gravity : float
            m/s^2.

        Examples
        --------
        >>> import ringwing as rw
        >>> air = rw.Environment.from_temperature_pressure(20.0, 101325.0)
        >>> round(air.density, 4), round(air.dynamic_viscosity * 1e5, 4)  # kg/m^3, 1e-5 Pa s
        (1.2041, 1.8133)
        """
        temperature_c = check.finite("temperature_c", temperature_c)
        kelvin = temperature_c + 273.15
        if kelvin <= 0.0:
            raise ValueError(
                f"temperature_c: {show(temperature_c)} C is below absolute zero; it must be > -273.15 C"
            )
        pressure_pa = check.positive("pressure_pa", pressure_pa, " Pa")
        density = pressure_pa / (R_DRY_AIR * kelvin)
        mu = (
            SUTHERLAND_MU_REF
            * (kelvin / SUTHERLAND_T_REF) ** 1.5
            * (SUTHERLAND_T_REF + SUTHERLAND_S)
            / (kelvin + SUTHERLAND_S)
        )
        return cls(density=density, dynamic_viscosity=mu, gravity=gravity)
