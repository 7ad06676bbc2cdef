"""Right-hand side of the equations of motion (section 'Basic Mechanics').

One compiled function, :func:`rhs`, evaluates for one state the derivative
of ``(P_COM, v, L)`` and fills a diagnostic vector (angle of attack, forces,
torques...).  Everything else in the core, the integrators, the event
location and the diagnostics along a finished trajectory, calls this one
function, so the physics lives in exactly one place.

Equations (labels of the paper)
-------------------------------
* acceleration ``a = (F_lift + F_drag)/m - g e_z``  (eq:TotalAcc)
* lift along the part of the axis normal to the velocity, found by
  Gram-Schmidt  (eq:liftDirection)
* drag against the velocity, with the *current* speed  (eq:dragDirection;
  the printed ``|v(t0)|`` inside the force magnitude is a typo: lift uses
  ``|v(t_n)|`` and so must drag)
* angle of attack ``alpha = arccos(<R_axis, v> / |v|)``  (eq:angleOfAttack)
* ``L = I omega R_axis``; axis = normalised ``L``
* aerodynamic torque about the COM from the COM-COP offset  (eq:TorqueChange).
  **Sign:** a force ``F`` acting at the COP has the torque
  ``(P_COP - P_COM) x F`` about the COM.  The paper prints
  ``(P_COM - P_COP) x F``, the opposite sign.  Reversing the torque is the
  same as reversing the spin direction (``(M, L) -> (-M, -L)`` leaves the
  axis motion unchanged, and the torque is normal to ``L``), and the paper
  never states its spin direction, so no trajectory of the paper depends on
  the choice; we use the physically correct sign and define the default spin
  direction from the observed drift instead (see :class:`ringwing.Launch`).
* the air velocity: forces, torques and the spin decay see the velocity relative to the air,
  ``v - w(P_COM)`` (the wind of :mod:`ringwing.core.wind` at the centre of mass: a mean wind
  with its height profile, and gusts; zero in still air, the paper's case); the position moves
  with the ground velocity ``v``.
* the ring's missing terms (sec:OpenIssues, item v), zero for every shipped body
  (:class:`ringwing.Body`): a Magnus side force ``rho S C_M r_a (omega x u) / 2`` of the spin
  vector ``omega = L / I`` in the airspeed ``u``, acting at the COM (its size is that of a
  cylinder's Magnus lift ``q S C_M (omega r_a / |u|) sin alpha``: the spin ratio times the
  crossflow's share, the "small Magnus force when drifting sideways" the paper neglects); and a
  COP off the axis, by ``cop_offset`` along the lift direction ``e/|e|`` and ``cop_offset_side``
  along ``R_axis x e/|e|``, whose arm adds ``r_off x F`` to the torque.
* spin decay  (eq:RotDecreaseEquation).  As printed the equation subtracts a
  torque from an angular momentum without a time step and is not
  dimensionally consistent; we integrate
  ``d|L|/dt = -tau_w A_ring r_a (omega r_a) / sqrt((omega r_a)^2 + |v|^2)``,
  i.e. the wall shear stress times the area gives a force, times the radius
  a torque, and the last factor is the paper's share of the surface speed
  that is circumferential.
"""

from __future__ import annotations

import math

from . import aerokernel as ak
from . import layout as lay
from . import rigid
from ._cache import njit
from .wind import wind_velocity


@njit(cache=True)
def piece_index(breaks, x):
    """Index ``i`` of the piece with ``breaks[i] <= x < breaks[i + 1]`` (end pieces outside)."""
    lo = 0
    hi = breaks.shape[0] - 1
    while hi - lo > 1:  # binary search
        mid = (lo + hi) >> 1
        if x >= breaks[mid]:
            lo = mid
        else:
            hi = mid
    return lo


@njit(cache=True)
def piece_value(coef, i, dx):
    """Cubic piece ``i`` of a ``PPoly`` coefficient array at ``dx`` from its left break."""
    return ((coef[0, i] * dx + coef[1, i]) * dx + coef[2, i]) * dx + coef[3, i]


@njit(cache=True)
def spin_factor(spin_poly, row, omega):
    """Multiplicative spin correction ``c0 + c1 w + c2 w^2 + c3 w^3`` (rad/s)."""
    return ((spin_poly[row, 3] * omega + spin_poly[row, 2]) * omega + spin_poly[row, 1]) * omega + spin_poly[
        row, 0
    ]


@njit(cache=True)
def tip_height(y, p):
    """Height of the point that touches down first, m: a ring's tip, or a disc's lowest rim point.

    The tip is the leading-edge point on the axis; a disc (``p[RIM_RADIUS] > 0``) centred on its
    COM has its lowest rim point ``R sqrt(1 - n_z^2)`` below the centre, ``n`` its axis (the
    rigid body's from its quaternion, :mod:`ringwing.core.rigid`).
    """
    if y.shape[0] == lay.N_STATE_RIGID:
        return rigid.tip_height(y[lay.Z], rigid.symmetry_axis(y)[2], p)
    lmag = math.sqrt(y[lay.LX] ** 2 + y[lay.LY] ** 2 + y[lay.LZ] ** 2)
    rim = p[lay.RIM_RADIUS]
    if rim > 0.0:
        nz = y[lay.LZ] / lmag
        return y[lay.Z] - rim * math.sqrt(max(0.0, 1.0 - nz * nz))
    return y[lay.Z] + p[lay.X_COM] * p[lay.SPIN_SIGN] * y[lay.LZ] / lmag


@njit(cache=True, inline="always")
def _magnus_force(p, rho, area, lx, ly, lz, vx, vy, vz):
    """The Magnus side force ``rho S C_M r_a (omega x u) / 2`` of the missing terms, N (zeros without)."""
    magnus = p[lay.MAGNUS_COEF]
    if magnus == 0.0:
        return 0.0, 0.0, 0.0
    k = 0.5 * rho * area * magnus * p[lay.SPIN_RADIUS] / p[lay.SPIN_INERTIA]  # omega = L / I
    return k * (ly * vz - lz * vy), k * (lz * vx - lx * vz), k * (lx * vy - ly * vx)


@njit(cache=True, inline="always")
def _offset_torque(p, mx, my, mz, fx, fy, fz, axx, axy, axz, ex, ey, ez, enorm):
    """The torque with ``r_off x F`` of a COP off the axis (along ``e/|e|`` and ``axis x e/|e|``)."""
    off_lift = p[lay.COP_OFFSET]
    off_side = p[lay.COP_OFFSET_SIDE]
    if (off_lift == 0.0 and off_side == 0.0) or enorm <= 1e-14:
        return mx, my, mz
    ux = ex / enorm
    uy = ey / enorm
    uz = ez / enorm
    off_x = off_lift * ux + off_side * (axy * uz - axz * uy)
    off_y = off_lift * uy + off_side * (axz * ux - axx * uz)
    off_z = off_lift * uz + off_side * (axx * uy - axy * ux)
    return mx + off_y * fz - off_z * fy, my + off_z * fx - off_x * fz, mz + off_x * fy - off_y * fx


@njit(cache=True, inline="always")
def _disc_axes(nx, ny, nz, vx, vy, vz, speed, cos_aoa, sin_aoa):
    """A disc's axes: ``x_d = (v_hat - n cos(theta)) / sin(theta)`` (the airspeed's direction in its
    plane) and ``y_d = n x x_d``, for an axis ``n`` at the angle ``theta`` to the airspeed."""
    xdx = (vx / speed - nx * cos_aoa) / sin_aoa
    xdy = (vy / speed - ny * cos_aoa) / sin_aoa
    xdz = (vz / speed - nz * cos_aoa) / sin_aoa
    return xdx, xdy, xdz, ny * xdz - nz * xdy, nz * xdx - nx * xdz, nx * xdy - ny * xdx


@njit(cache=True, inline="always")
def _rigid_disc_damping(nx, ny, nz, vx, vy, vz, speed, wx, wy, wz, spin, p, kernel):
    """A disc's damping of its axis' rates and its roll from the spin, N m (Hummel 2003, as FrisPy).

    In the disc's axes ``x_d`` (the airspeed's direction in the disc's plane) and ``y_d = n x
    x_d``: ``q S (k_r p + k_s omega_3) x_d + q S k_q q y_d``, with the roll and pitch rates ``p =
    <omega, x_d>`` and ``q = <omega, y_d>`` of the body's own angular velocity (the gyroscopic
    model solves for them from the torque, :func:`_disc_damping`).
    """
    cos_aoa = (nx * vx + ny * vy + nz * vz) / speed
    ex = vx / speed - nx * cos_aoa
    ey = vy / speed - ny * cos_aoa
    ez = vz / speed - nz * cos_aoa
    sin_aoa = math.sqrt(ex * ex + ey * ey + ez * ez)
    if sin_aoa <= 1e-14:  # the air along the axis: no direction in the disc's plane
        return 0.0, 0.0, 0.0
    xdx, xdy, xdz, ydx, ydy, ydz = _disc_axes(nx, ny, nz, vx, vy, vz, speed, cos_aoa, sin_aoa)
    qs = 0.5 * p[lay.RHO] * speed * speed * kernel.scalars[ak.REFERENCE_AREA]
    roll_rate = wx * xdx + wy * xdy + wz * xdz
    pitch_rate = wx * ydx + wy * ydy + wz * ydz
    along_x = qs * (p[lay.ROLL_DAMPING] * roll_rate + p[lay.SPIN_ROLL] * spin)
    along_y = qs * p[lay.PITCH_DAMPING] * pitch_rate
    return along_x * xdx + along_y * ydx, along_x * xdy + along_y * ydy, along_x * xdz + along_y * ydz


@njit(cache=True, inline="always")
def _disc_damping(mx, my, mz, axx, axy, axz, vx, vy, vz, speed, cos_aoa, enorm, qs, omega, lmag, p):
    """The torque with a disc's rate damping and its roll from the spin (Hummel 2003, as FrisPy).

    In the disc's axes (FrisPy's and Hummel's): ``x_d`` the airspeed's direction in the disc's
    plane, ``y_d = n x x_d``, ``n`` the axis.  The damping torques are ``q S k_r p x_d`` and ``q S
    k_q q y_d`` of the axis' roll and pitch rates ``p, q``, and the spin adds ``q S k_s w_z x_d``
    (``w_z`` the spin about ``n``).  Without nutation the axis turns at ``L_hat x M / |L|``, so
    ``p = -s M_y / |L|`` and ``q = s M_x / |L|`` (``L_hat = s n``) depend on the total torque
    ``M`` itself; the linear equations ``M_x = A_x - s a M_y``, ``M_y = A_y + s b M_x`` (``a, b =
    q S k_r / |L|, q S k_q / |L|``) solve in closed form: ``M_x = (A_x - s a A_y) / (1 + a b)``.
    """
    sign = p[lay.SPIN_SIGN]
    # |v_hat - n cos(theta)| = sin(theta) = enorm
    xdx, xdy, xdz, ydx, ydy, ydz = _disc_axes(axx, axy, axz, vx, vy, vz, speed, cos_aoa, enorm)
    a_x = mx * xdx + my * xdy + mz * xdz + qs * p[lay.SPIN_ROLL] * sign * omega
    a_y = mx * ydx + my * ydy + mz * ydz
    a_n = mx * axx + my * axy + mz * axz
    a = qs * p[lay.ROLL_DAMPING] / lmag
    b = qs * p[lay.PITCH_DAMPING] / lmag
    m_x = (a_x - sign * a * a_y) / (1.0 + a * b)
    m_y = a_y + sign * b * m_x
    return (
        m_x * xdx + m_y * ydx + a_n * axx,
        m_x * xdy + m_y * ydy + a_n * axy,
        m_x * xdz + m_y * ydz + a_n * axz,
    )


@njit(cache=True)
def rhs(y, p, kernel, dydt, diag):
    """Derivative of the state and the diagnostics at one state.

    Parameters
    ----------
    y : ndarray, shape (9,) or (13,)
        State ``(P_COM, v, L)`` of the gyroscopic model, or ``(P_COM, v, L, q)`` of the full
        rigid body (:func:`rigid_rhs`), see :mod:`ringwing.core.layout`.
    p : ndarray, shape (N_PARAMS,)
        Per-flight parameters.
    kernel : AeroKernel
        Compiled aerodynamic model.
    dydt : ndarray, shape of ``y``
        Output: the derivative.
    diag : ndarray, shape (N_DIAG,)
        Output: diagnostic quantities.

    Returns
    -------
    int
        ``layout.OK``, or a termination code (angle of attack outside the
        model, vanished spin, non-finite state).
    """
    if y.shape[0] == lay.N_STATE_RIGID:
        return rigid_rhs(y, p, kernel, dydt, diag)
    # the ground velocity moves the body; the air velocity (ground velocity minus the wind at the
    # centre of mass, core.wind) makes the aerodynamic forces, torques and the spin decay (in
    # still air the same numbers: v - 0 = v)
    gx = y[lay.VX]
    gy = y[lay.VY]
    gz = y[lay.VZ]
    extras = p[lay.EXTRAS] != 0.0  # a wind, the missing terms or a disc (layout.EXTRAS)
    vx, vy, vz = _air_velocity(y[lay.X], y[lay.Y], y[lay.Z], gx, gy, gz, p, extras)
    lx = y[lay.LX]
    ly = y[lay.LY]
    lz = y[lay.LZ]
    lmag = math.sqrt(lx * lx + ly * ly + lz * lz)
    speed = math.sqrt(vx * vx + vy * vy + vz * vz)  # the airspeed
    if not (math.isfinite(lmag) and math.isfinite(speed) and math.isfinite(y[lay.Z])):
        return lay.NON_FINITE
    if lmag <= 1e-300:
        return lay.SPIN_STOPPED
    sign = p[lay.SPIN_SIGN]
    axx = sign * lx / lmag
    axy = sign * ly / lmag
    axz = sign * lz / lmag
    omega = lmag / p[lay.SPIN_INERTIA]
    tip = tip_height(y, p)
    return _loads(
        gx, gy, gz, vx, vy, vz, speed, lx, ly, lz, lmag, axx, axy, axz, omega, tip, extras, True,
        p, kernel, dydt, diag,
    )  # fmt: skip


@njit(cache=True, inline="always")
def _air_velocity(x, y, z, gx, gy, gz, p, extras):
    """The air's velocity against the body: the ground velocity less the wind at the COM."""
    if extras:
        wx, wy, wz = wind_velocity(x, y, z, p)
    else:
        wx = 0.0
        wy = 0.0
        wz = 0.0
    return gx - wx, gy - wy, gz - wz


@njit(cache=True)
def rigid_rhs(y, p, kernel, dydt, diag):
    """:func:`rhs` of the full rigid body, state ``(P_COM, v, L, q)``.

    Euler's equations in the ground's frame: ``dL/dt = M`` (the same torques as the gyroscopic
    model's, :func:`_loads`), the angular velocity ``omega = I^-1 L`` of the axisymmetric inertia
    tensor ``diag(I_t, I_t, I)`` (:func:`ringwing.core.rigid.angular_velocity`), and the
    orientation ``dq/dt = (0, omega) q / 2`` (:func:`ringwing.core.rigid.quaternion_rate`).  The
    aerodynamics see the body's symmetry axis ``n = R(q) e_z`` and its spin ``omega_3 = <L, n> / I``
    about it; a disc's damping acts on the axis' true roll and pitch rates (the components of
    ``omega`` normal to ``n``), where the gyroscopic model solves for them from the torque.
    """
    gx = y[lay.VX]
    gy = y[lay.VY]
    gz = y[lay.VZ]
    extras = p[lay.EXTRAS] != 0.0
    vx, vy, vz = _air_velocity(y[lay.X], y[lay.Y], y[lay.Z], gx, gy, gz, p, extras)
    speed = math.sqrt(vx * vx + vy * vy + vz * vz)
    axx, axy, axz = rigid.symmetry_axis(y)
    lx = y[lay.LX]
    ly = y[lay.LY]
    lz = y[lay.LZ]
    finite = math.isfinite(speed) and math.isfinite(axx + axy + axz + lx + ly + lz)
    if not (finite and math.isfinite(y[lay.Z])):
        return lay.NON_FINITE
    wx, wy, wz, spin = rigid.angular_velocity(lx, ly, lz, axx, axy, axz, p)
    # the spin's part of L, I omega_3 n: what the gyroscopic model's L is (its Magnus force and
    # spin decay act on it); a body without spin has no spin direction, and no spin decay
    axial = spin * p[lay.SPIN_INERTIA]
    spin_mag = abs(axial)
    tip = rigid.tip_height(y[lay.Z], axz, p)
    direction_scale = spin_mag if spin_mag > 0.0 else 1.0
    status = _loads(
        gx, gy, gz, vx, vy, vz, speed, axial * axx, axial * axy, axial * axz, direction_scale,
        axx, axy, axz, spin_mag / p[lay.SPIN_INERTIA], tip, extras, False, p, kernel, dydt, diag,
    )  # fmt: skip
    if status != lay.OK:
        return status
    damped = extras and (p[lay.ROLL_DAMPING] != 0.0 or p[lay.PITCH_DAMPING] != 0.0 or p[lay.SPIN_ROLL] != 0.0)
    if damped and p[lay.AERO_ON] != 0.0 and speed > 0.0:  # (the parabola, and no air: no torque)
        mx, my, mz = _rigid_disc_damping(axx, axy, axz, vx, vy, vz, speed, wx, wy, wz, spin, p, kernel)
        dydt[lay.LX] += mx
        dydt[lay.LY] += my
        dydt[lay.LZ] += mz
        diag[lay.D_TORQUE_X] += mx
        diag[lay.D_TORQUE_Y] += my
        diag[lay.D_TORQUE_Z] += mz
        tx, ty, tz = diag[lay.D_TORQUE_X], diag[lay.D_TORQUE_Y], diag[lay.D_TORQUE_Z]
        diag[lay.D_TORQUE] = math.sqrt(tx * tx + ty * ty + tz * tz)
    rigid.quaternion_rate(y, wx, wy, wz, dydt)
    return lay.OK


@njit(cache=True, inline="always")
def _loads(
    gx, gy, gz, vx, vy, vz, speed, lx, ly, lz, lmag, axx, axy, axz, omega, tip, extras, gyroscopic,
    p, kernel, dydt, diag,
):  # fmt: skip
    """Forces, torques and diagnostics of a body with axis ``ax`` and spin ``omega`` (rad/s).

    ``g`` is the ground velocity, ``v`` the airspeed (``speed`` its size), ``l`` the spin's
    angular momentum (``lmag`` its size; the Magnus force and the spin decay act on it) and
    ``tip`` the height of the point that touches down first.  Fills ``dydt[:9]`` (``dL/dt`` is
    the torque) and ``diag``.  ``gyroscopic`` takes a disc's rate damping in the gyroscopic
    model's closed form (:func:`_disc_damping`); the rigid body takes it from its own rates.
    """
    breaks = kernel.breaks
    cl_coef = kernel.cl_coef
    cd_coef = kernel.cd_coef
    cop_coef = kernel.cop_coef
    spin_poly = kernel.spin_poly
    scalars = kernel.scalars
    cm_coef = kernel.cm_coef
    ground_speed = math.sqrt(gx * gx + gy * gy + gz * gz)
    mass = p[lay.MASS]
    gravity = p[lay.GRAVITY]

    dydt[lay.X] = gx
    dydt[lay.Y] = gy
    dydt[lay.Z] = gz

    diag[lay.D_OMEGA] = omega
    diag[lay.D_SPEED] = ground_speed
    diag[lay.D_AXIS_X] = axx
    diag[lay.D_AXIS_Y] = axy
    diag[lay.D_AXIS_Z] = axz
    diag[lay.D_TIP_Z] = tip

    # eq:angleOfAttack, alpha = arccos(<R_axis, v> / |v|), evaluated as
    # atan2(|R_axis - v <R_axis, v>/|v|^2|, <R_axis, v>/|v|): the same angle,
    # but without arccos's loss of precision near 0 (arccos(1 - eps) ~ sqrt(2 eps)).
    # The first argument is the Gram-Schmidt vector of eq:liftDirection.
    cos_aoa = (axx * vx + axy * vy + axz * vz) / speed if speed > 0.0 else 1.0
    ex = axx - vx * cos_aoa / speed if speed > 0.0 else 0.0
    ey = axy - vy * cos_aoa / speed if speed > 0.0 else 0.0
    ez = axz - vz * cos_aoa / speed if speed > 0.0 else 0.0
    enorm = math.sqrt(ex * ex + ey * ey + ez * ez)
    aoa = math.atan2(enorm, cos_aoa)
    # a disc's own angle of attack is between its plane and the air: theta - 90 deg (its models
    # are looked up at theta, aero.disc); a ring's is theta itself
    diag[lay.D_AOA] = aoa - 0.5 * math.pi if extras and p[lay.RIM_RADIUS] > 0.0 else aoa

    if p[lay.AERO_ON] == 0.0 or speed == 0.0:
        # the reference parabola: gravity only, no torque, no spin decay
        for i in range(lay.D_CL, lay.D_SPIN_TORQUE + 1):
            diag[i] = 0.0
        diag[lay.D_COP] = p[lay.X_COM]
        dydt[lay.VX] = 0.0
        dydt[lay.VY] = 0.0
        dydt[lay.VZ] = -gravity
        dydt[lay.LX] = 0.0
        dydt[lay.LY] = 0.0
        dydt[lay.LZ] = 0.0
        diag[lay.D_AX] = 0.0
        diag[lay.D_AY] = 0.0
        diag[lay.D_AZ] = -gravity
        return lay.OK
    if aoa > scalars[ak.AOA_MAX]:
        return lay.AOA_OUT_OF_MODEL

    rho = p[lay.RHO]
    nu = p[lay.NU]
    qs = 0.5 * rho * speed * speed * scalars[ak.REFERENCE_AREA]
    spin = min(omega, scalars[ak.SPIN_MAX])  # the corrections are not extrapolated
    piece = piece_index(breaks, aoa)  # CL, CD and COP share their breakpoints
    dx = aoa - breaks[piece]
    cl = piece_value(cl_coef, piece, dx) * spin_factor(spin_poly, ak.SPIN_CL, spin) * p[lay.CL_SCALE]
    cd = (
        (piece_value(cd_coef, piece, dx) + scalars[ak.CD_VISCOUS] * math.sqrt(nu / speed))
        * spin_factor(spin_poly, ak.SPIN_CD, spin)
        * p[lay.CD_SCALE]
    )
    cop = piece_value(cop_coef, piece, dx) * spin_factor(spin_poly, ak.SPIN_COP, spin) * p[lay.COP_SCALE]
    lift = qs * cl
    drag = qs * cd

    # eq:liftDirection: lift along the Gram-Schmidt vector e (above)
    if enorm > 1e-14:
        fx = lift * ex / enorm
        fy = lift * ey / enorm
        fz = lift * ez / enorm
    else:
        # zero angle of attack: no lift direction, and no lift (CL(0) = 0)
        fx = 0.0
        fy = 0.0
        fz = 0.0
    # eq:dragDirection
    fx -= drag * vx / speed
    fy -= drag * vy / speed
    fz -= drag * vz / speed
    # eq:TotalAcc, with the Magnus force of the missing terms (zero unless the body has one)
    if extras:
        area = scalars[ak.REFERENCE_AREA]
        magnus_x, magnus_y, magnus_z = _magnus_force(p, rho, area, lx, ly, lz, vx, vy, vz)
        ax = (fx + magnus_x) / mass
        ay = (fy + magnus_y) / mass
        az = (fz + magnus_z) / mass - gravity
    else:
        ax = fx / mass
        ay = fy / mass
        az = fz / mass - gravity
    dydt[lay.VX] = ax
    dydt[lay.VY] = ay
    dydt[lay.VZ] = az

    # eq:TorqueChange with the lever arm from the COM to the COP:
    # P(s) = P_tip - s * axis, so P_COP - P_COM = -(cop - x_com) * axis
    arm = cop - p[lay.X_COM]
    mx = -arm * (axy * fz - axz * fy)
    my = -arm * (axz * fx - axx * fz)
    mz = -arm * (axx * fy - axy * fx)
    if extras:  # a COP off the axis adds r_off x F (the missing terms)
        mx, my, mz = _offset_torque(p, mx, my, mz, fx, fy, fz, axx, axy, axz, ex, ey, ez, enorm)
    # a pitching moment of the body's own (core.aerokernel, cm_coef: CM times the reference length):
    # q S cm about v_hat x e_hat, nose up; a ring's kernel has none and skips this
    if cm_coef.shape[1] == breaks.shape[0] - 1 and enorm > 1e-14:
        moment = qs * piece_value(cm_coef, piece, dx)
        scale = moment / (speed * enorm)
        mx += scale * (vy * ez - vz * ey)
        my += scale * (vz * ex - vx * ez)
        mz += scale * (vx * ey - vy * ex)

    # a disc's damping of its axis' rotation and roll from its spin (zero for a ring)
    damped = gyroscopic and extras and (
        p[lay.ROLL_DAMPING] != 0.0 or p[lay.PITCH_DAMPING] != 0.0 or p[lay.SPIN_ROLL] != 0.0
    )
    if damped and enorm > 1e-14:
        mx, my, mz = _disc_damping(
            mx, my, mz, axx, axy, axz, vx, vy, vz, speed, cos_aoa, enorm, qs, omega, lmag, p
        )

    # eq:RotDecreaseEquation as a torque along -L
    r_a = p[lay.SPIN_RADIUS]
    rim_speed = omega * r_a
    surface_speed = math.sqrt(rim_speed * rim_speed + speed * speed)
    tau_w = scalars[ak.SHEAR] * rho * math.sqrt(nu * surface_speed) * surface_speed * p[lay.SHEAR_SCALE]
    spin_torque = tau_w * p[lay.WETTED_AREA] * r_a * rim_speed / surface_speed
    if extras and p[lay.SPIN_DAMPING] != 0.0:  # a disc's spin damping (Hummel's C_Nr)
        spin_torque += qs * p[lay.SPIN_DAMPING] * omega
    dydt[lay.LX] = mx - spin_torque * lx / lmag
    dydt[lay.LY] = my - spin_torque * ly / lmag
    dydt[lay.LZ] = mz - spin_torque * lz / lmag

    diag[lay.D_CL] = cl
    diag[lay.D_CD] = cd
    diag[lay.D_COP] = cop
    diag[lay.D_ARM] = arm
    diag[lay.D_LIFT] = lift
    diag[lay.D_DRAG] = drag
    diag[lay.D_TORQUE] = math.sqrt(mx * mx + my * my + mz * mz)
    diag[lay.D_TORQUE_X] = mx
    diag[lay.D_TORQUE_Y] = my
    diag[lay.D_TORQUE_Z] = mz
    diag[lay.D_SPIN_TORQUE] = spin_torque
    diag[lay.D_AX] = ax
    diag[lay.D_AY] = ay
    diag[lay.D_AZ] = az
    return lay.OK
