"""Index layout of the state vector, the per-flight parameter vector and the
diagnostic vector used by the compiled core.

The state of a flying axisymmetric spinning body (section 'Basic Mechanics'
of the paper) is the centre-of-mass position, its velocity and the angular
momentum vector.  The model assumes, as the paper does, that the angular
momentum is parallel to the symmetry axis (no nutation), so the axis is
``spin_sign * L / |L|`` and the spin rate is ``|L| / I``.

The full rigid body (``dynamics="rigid"``, :mod:`ringwing.core.rigid`) drops that assumption:
its state carries the orientation as a unit quaternion after ``(P_COM, v, L)``, and the axis
turns with the angular velocity ``I^-1 L`` of Euler's equations.

All values are SI: m, m/s, kg m^2/s, kg, kg m^2, N, N m, rad.
"""

# --- state vector -----------------------------------------------------------
X, Y, Z = 0, 1, 2  #: centre-of-mass position (m); x downrange, y to the left, z up
VX, VY, VZ = 3, 4, 5  #: centre-of-mass velocity (m/s)
LX, LY, LZ = 6, 7, 8  #: angular momentum (kg m^2/s)
N_STATE = 9
#: The rigid body's orientation, a unit quaternion ``(w, x, y, z)`` that turns the body's axes
#: into the ground's (Hamilton's convention); the body's third axis is the symmetry axis
#: (towards a ring's tip, along a disc's normal)
QW, QX, QY, QZ = 9, 10, 11, 12
N_STATE_RIGID = 13

# --- per-flight parameters ----------------------------------------------------
MASS = 0  #: kg
SPIN_INERTIA = 1  #: moment of inertia about the symmetry axis, kg m^2
X_COM = 2  #: centre of mass behind the leading edge (tip), m
SPIN_RADIUS = 3  #: radius at which wall shear acts (outer radius r_a), m
WETTED_AREA = 4  #: surface on which the wall shear acts (A_ring), m^2
RHO = 5  #: air density, kg/m^3
NU = 6  #: kinematic viscosity, m^2/s
GRAVITY = 7  #: m/s^2
SPIN_SIGN = 8  #: +1 when L points along the axis (right-handed spin about the flight direction), -1 opposite
CL_SCALE = 9  #: multiplies the lift coefficient (uncertainty studies)
CD_SCALE = 10  #: multiplies the drag coefficient
COP_SCALE = 11  #: multiplies the centre-of-pressure distance from the leading edge
SHEAR_SCALE = 12  #: multiplies the wall shear stress
AERO_ON = 13  #: 1.0 with aerodynamics, 0.0 for the reference parabola (gravity only)
#: Velocity of the air relative to the ground, m/s (x downrange, y to the left, z up): the
#: aerodynamics see ``v - wind`` (:func:`ringwing.core.dynamics.rhs`); zero for every shipped
#: study so far (still air, as in the paper's gym)
WIND_X, WIND_Y, WIND_Z = 14, 15, 16
#: How the horizontal wind varies with height (:mod:`ringwing.core.wind`): ``WIND_UNIFORM`` (the
#: same everywhere), ``WIND_LOG`` (a logarithmic boundary layer) or ``WIND_POWER`` (a power law);
#: ``WIND_X`` and ``WIND_Y`` are then the wind at ``WIND_REF_HEIGHT``
WIND_PROFILE = 17
WIND_REF_HEIGHT = 18  #: height at which the profile's wind is given, m
WIND_ROUGHNESS = 19  #: roughness length of the logarithmic profile, m
WIND_EXPONENT = 20  #: exponent of the power-law profile
#: The ring's missing terms (sec:OpenIssues, item v), zero for every shipped body
#: (:mod:`ringwing.core.dynamics`): the coefficient of a Magnus side force from the spin and the
#: crossflow, and the offset of the centre of pressure from the axis along the lift direction and
#: normal to the plane of axis and airspeed, m
MAGNUS_COEF = 21
COP_OFFSET = 22
COP_OFFSET_SIDE = 23
#: A flying disc (:class:`ringwing.Disc`): the radius of its rim, m, where it touches down (0 for a
#: ring, which touches down at its tip), and its spin damping: the torque ``q S k omega`` against
#: the spin, ``k`` in m s (Hummel's ``C_Nr`` times the diameter; 0 for a ring, whose spin decays
#: by the wall shear alone)
RIM_RADIUS = 24
SPIN_DAMPING = 25
#: A disc's damping of its axis' rotation and its roll torque from the spin, m s (Hummel's
#: ``C_Rp``, ``C_Mq`` and ``C_Rr`` times the diameter; FrisPy's ``PTxwx``, ``PTywy``, ``PTxwz``):
#: torques ``q S k w`` about the disc's roll axis (the airspeed's direction in its plane) and
#: pitch axis, with ``w`` the axis' roll and pitch rates and the spin (:mod:`ringwing.core.dynamics`)
ROLL_DAMPING = 26
PITCH_DAMPING = 27
SPIN_ROLL = 28
#: 1.0 when any entry from WIND_X on is not zero, or the row has gusts (the Python side sets it,
#: :func:`ringwing._inputs.parameter_vectors`), 0.0 for a ring in still air: the core then runs
#: the paper's flight alone, without looking at the wind, the missing terms or a disc's
EXTRAS = 29
#: The entries EXTRAS sums up.
EXTRA_SLOTS = tuple(range(14, 29))
#: Moment of inertia about a diameter through the COM, kg m^2: the transverse axes of the
#: axisymmetric inertia tensor ``diag(I_t, I_t, I)``, read by the rigid body alone (the gyroscopic
#: model keeps L on the axis, where it never enters)
TRANSVERSE_INERTIA = 30
#: Where the release point (a ring's tip, a disc's centre) stands on the ground, m: the summary's
#: distance and drift are measured from it (0, 0 unless a Launch says otherwise)
RELEASE_X, RELEASE_Y = 31, 32
N_PARAMS = 33
WIND_UNIFORM, WIND_LOG, WIND_POWER = 0, 1, 2
WIND_PROFILES = {"uniform": WIND_UNIFORM, "log": WIND_LOG, "power": WIND_POWER}
#: Gusts (:func:`ringwing.core.wind.gust_modes`) follow the N_PARAMS entries of a row: each
#: random Fourier mode is its wave vector (3, rad/m) and, per velocity component, the amplitudes
#: of its cosine and sine (6, m/s).  A row of N_PARAMS entries has no gusts.
GUST_MODE_SIZE = 9

# --- diagnostics, filled by the right-hand side ---------------------------------
D_AOA = 0  #: angle of attack, rad (eq:angleOfAttack)
D_CL = 1
D_CD = 2
D_COP = 3  #: centre of pressure behind the leading edge, m
D_ARM = 4  #: COP minus COM along the axis, m (> 0: COP behind the COM)
D_LIFT = 5  #: lift magnitude, N
D_DRAG = 6  #: drag magnitude, N
D_TORQUE = 7  #: magnitude of the aerodynamic torque about the COM, N m
D_TORQUE_X, D_TORQUE_Y, D_TORQUE_Z = 8, 9, 10
D_SPIN_TORQUE = 11  #: wall-shear torque reducing |L|, N m
D_OMEGA = 12  #: spin rate, rad/s
D_SPEED = 13  #: m/s
D_AXIS_X, D_AXIS_Y, D_AXIS_Z = 14, 15, 16
D_TIP_Z = 17  #: height of the tip (leading-edge point on the axis), m
D_AX, D_AY, D_AZ = 18, 19, 20  #: acceleration, m/s^2
N_DIAG = 21

# --- integration methods ----------------------------------------------------------
EULER, AB2, AB3, RK4, RK45 = 0, 1, 2, 3, 4
METHODS = {"euler": EULER, "ab2": AB2, "ab3": AB3, "rk4": RK4, "rk45": RK45}
FIXED_STEP_METHODS = ("euler", "ab2", "ab3", "rk4")

# --- why a flight ended -------------------------------------------------------------
OK = 0
LANDED = 0  #: the tip reached the ground (the normal end)
MAX_TIME = 1  #: still airborne at t_max
AOA_OUT_OF_MODEL = 2  #: angle of attack above the aerodynamic model's range
SPIN_STOPPED = 3  #: angular momentum vanished, the axis is undefined
STEP_TOO_SMALL = 4  #: the adaptive step fell below its floor
NON_FINITE = 5  #: a non-finite value appeared in the state
MAX_STEPS = 6  #: the step budget ran out (a very small dt, or a very slow spin)
#: A step broke a conservation law of the model: the mechanical energy rose above its launch
#: value, or |L| above its launch value, by more than the tolerances of
#: :mod:`ringwing.core.integrators` (no force of the model adds energy, no torque adds spin), so
#: the numbers after it mean nothing (a step far too long for the dynamics)
UNPHYSICAL = 7
#: A disc (``RIM_RADIUS > 0``) touched down with its top facing down (its upper normal pointing
#: below the horizon): a flight that ended, but not as a throw lands
LANDED_INVERTED = 8
#: A disc's axis turned faster than :data:`GYROSCOPIC_LIMIT` of its spin: the gyroscopic model
#: (the angular momentum kept on the axis, a fast top; 'Basic Mechanics') no longer holds, as for a
#: disc thrown without enough spin; the flight ends at the last state where it held
NOT_GYROSCOPIC = 9
#: Largest precession rate of a disc, as a fraction of its spin rate (validity.GYROSCOPIC_RATIO's
#: value, the launch check's limit for every body)
GYROSCOPIC_LIMIT = 0.1
TERMINATION = {
    LANDED: "landed",
    MAX_TIME: "max_time",
    AOA_OUT_OF_MODEL: "aoa_out_of_model",
    SPIN_STOPPED: "spin_stopped",
    STEP_TOO_SMALL: "step_too_small",
    NON_FINITE: "non_finite",
    MAX_STEPS: "max_steps",
    UNPHYSICAL: "unphysical",
    LANDED_INVERTED: "landed_upside_down",
    NOT_GYROSCOPIC: "not_gyroscopic",
}
