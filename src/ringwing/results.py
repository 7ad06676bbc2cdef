"""Tables and summaries of a flight: the quantities of fig:allResultPlots.

Functions here take the arrays of a finished flight; they never integrate.
The DataFrame columns carry their unit in their name (``_m``, ``_s``,
``_deg``, ``_hz``...) and :data:`COLUMNS` describes each one, so that a
plot or the explorer can label any variable against any other.
"""

from __future__ import annotations

import math

import numpy as np

from .core import layout as lay

#: Flight-table columns: name -> (description, unit).
COLUMNS = {
    "t_s": ("time since release", "s"),
    "x_m": ("COM position downrange", "m"),
    "y_m": ("COM position to the left (drift)", "m"),
    "z_m": ("COM height", "m"),
    "vx_m_s": ("velocity, x", "m/s"),
    "vy_m_s": ("velocity, y", "m/s"),
    "vz_m_s": ("velocity, z", "m/s"),
    "speed_m_s": ("speed |v|", "m/s"),
    "velocity_angle_deg": ("velocity angle arctan(vz/vx) (fig:allResultPlots j)", "deg"),
    "ax_m_s2": ("acceleration, x", "m/s^2"),
    "ay_m_s2": ("acceleration, y", "m/s^2"),
    "az_m_s2": ("acceleration, z", "m/s^2"),
    "acceleration_m_s2": ("acceleration magnitude (fig:allResultPlots n)", "m/s^2"),
    "spin_hz": ("spin rate omega/2pi (fig:allResultPlots m)", "Hz"),
    "aoa_deg": ("angle of attack (eq:angleOfAttack, fig:allResultPlots o)", "deg"),
    "cl": ("lift coefficient", "-"),
    "cd": ("drag coefficient", "-"),
    "cop_m": ("centre of pressure behind the leading edge", "m"),
    "arm_m": ("COP minus COM along the axis (> 0: COP behind COM)", "m"),
    "lift_n": ("lift force", "N"),
    "drag_n": ("drag force", "N"),
    "torque_n_m": ("aerodynamic torque about the COM (eq:TorqueChange)", "N m"),
    "torque_x_n_m": ("aerodynamic torque, x", "N m"),
    "torque_y_n_m": ("aerodynamic torque, y", "N m"),
    "torque_z_n_m": ("aerodynamic torque, z", "N m"),
    "spin_torque_n_m": ("wall-shear torque of the spin decay (eq:RotDecreaseEquation)", "N m"),
    "axis_x": ("ring axis, x component", "-"),
    "axis_y": ("ring axis, y component", "-"),
    "axis_z": ("ring axis, z component", "-"),
    "tip_z_m": ("height of the tip", "m"),
}

KINEMATIC_COLUMNS = (
    "t_s",
    "x_m",
    "y_m",
    "z_m",
    "vx_m_s",
    "vy_m_s",
    "vz_m_s",
    "speed_m_s",
    "velocity_angle_deg",
)

#: Flight phases (section 'First Drop and Equilibrium Phase', fig:allResultPlots
#: e, h, o).  The vertical load factor ``n = (a_z + g) / g`` is the share of
#: the weight that the aerodynamic force carries.  The first phase (a drop
#: after the launcher's 0 deg AoA, a rise after a launch with a large AoA)
#: ends when ``n`` settles: ``|dn/dt|`` first falls to ``PHASE_SETTLE_RATE``.
#: The equilibrium lasts until ``n`` has fallen ``PHASE_DROP_LOAD`` below the
#: largest value it reached since: the start of the second drop.
PHASE_SETTLE_RATE = 0.5  # 1/s
PHASE_DROP_LOAD = 0.1
#: Time step (s) on which the phase rule is evaluated (Hermite-resampled).
PHASE_GRID_STEP = 0.005


def kinematics_table(t, states):
    """Positions, velocities, speed and velocity angle as a DataFrame."""
    import pandas as pd

    v = states[:, lay.VX : lay.VZ + 1]
    return pd.DataFrame(
        {
            "t_s": t,
            "x_m": states[:, lay.X],
            "y_m": states[:, lay.Y],
            "z_m": states[:, lay.Z],
            "vx_m_s": v[:, 0],
            "vy_m_s": v[:, 1],
            "vz_m_s": v[:, 2],
            "speed_m_s": np.linalg.norm(v, axis=1),
            "velocity_angle_deg": np.degrees(np.arctan2(v[:, 2], v[:, 0])),
        }
    )


def flight_table(t, states, diag):
    """The full flight table (:data:`COLUMNS`) from states and diagnostics."""
    table = kinematics_table(t, states)
    acc = diag[:, lay.D_AX : lay.D_AZ + 1]
    extra = {
        "ax_m_s2": acc[:, 0],
        "ay_m_s2": acc[:, 1],
        "az_m_s2": acc[:, 2],
        "acceleration_m_s2": np.linalg.norm(acc, axis=1),
        "spin_hz": diag[:, lay.D_OMEGA] / (2 * math.pi),
        "aoa_deg": np.degrees(diag[:, lay.D_AOA]),
        "cl": diag[:, lay.D_CL],
        "cd": diag[:, lay.D_CD],
        "cop_m": diag[:, lay.D_COP],
        "arm_m": diag[:, lay.D_ARM],
        "lift_n": diag[:, lay.D_LIFT],
        "drag_n": diag[:, lay.D_DRAG],
        "torque_n_m": diag[:, lay.D_TORQUE],
        "torque_x_n_m": diag[:, lay.D_TORQUE_X],
        "torque_y_n_m": diag[:, lay.D_TORQUE_Y],
        "torque_z_n_m": diag[:, lay.D_TORQUE_Z],
        "spin_torque_n_m": diag[:, lay.D_SPIN_TORQUE],
        "axis_x": diag[:, lay.D_AXIS_X],
        "axis_y": diag[:, lay.D_AXIS_Y],
        "axis_z": diag[:, lay.D_AXIS_Z],
        "tip_z_m": diag[:, lay.D_TIP_Z],
    }
    for name, values in extra.items():
        table[name] = values
    return table[list(COLUMNS)]


def _crossings(values):
    """Indices ``i`` where ``values`` changes sign between ``i`` and ``i + 1``."""
    s = np.sign(values)
    return np.flatnonzero((s[:-1] * s[1:] < 0) | ((s[:-1] != 0) & (s[1:] == 0)))


def _refine(flight, i, kind, g0, g1):
    """Time and state where a quantity crosses zero inside step ``i``."""
    from .core.interpolation import hermite, locate_root

    h = flight.t[i + 1] - flight.t[i]
    y0, f0 = flight.states[i], flight.derivatives[i]
    y1, f1 = flight.states[i + 1], flight.derivatives[i + 1]
    theta = locate_root(kind, y0, f0, y1, f1, h, flight.params, flight.kernel, g0, g1)
    state = np.empty(lay.N_STATE)
    hermite(y0, f0, y1, f1, h, theta, state)
    return flight.t[i] + theta * h, state


def torque_flips(flight) -> list[dict]:
    """Every time the COP passes the COM (the "torque flip", discussion of fig:allResultPlots b).

    Located on the Hermite interpolant of the step in which the arm
    ``COP - COM`` changes sign.
    """
    from .core.interpolation import diagnostics

    arm = flight.diagnostics[:, lay.D_ARM]
    flips = []
    for i in _crossings(arm):
        t, state = _refine(flight, i, lay.D_ARM, arm[i], arm[i + 1])
        diag = diagnostics(state[None, :], flight.params, flight.kernel)[0]
        flips.append(
            {
                "t_s": float(t),
                "x_m": float(state[lay.X]),
                "y_m": float(state[lay.Y]),
                "z_m": float(state[lay.Z]),
                "aoa_deg": float(math.degrees(diag[lay.D_AOA])),
                "cop_behind_com_after": bool(arm[i + 1] > arm[i]),
            }
        )
    return flips


def _extremum(flight, position, velocity):
    """The position of largest magnitude over the flight (signed), refined where the velocity vanishes."""
    from .core.interpolation import root_of_state

    values = flight.states[:, position]
    best_index = int(np.argmax(np.abs(values)))
    best = float(values[best_index])
    vel = flight.states[:, velocity]
    for i in _crossings(vel):
        _, state = _refine(flight, i, root_of_state(velocity), vel[i], vel[i + 1])
        if abs(state[position]) > abs(best):
            best = float(state[position])
    return best


def flight_phases(flight) -> dict:
    """First phase, equilibrium and second drop by the rule of :data:`PHASE_SETTLE_RATE`.

    Returns
    -------
    dict
        ``first_phase`` (``"drop"`` or ``"rise"``), ``first_drop_end_s``
        (the end of the first phase, drop or rise), ``equilibrium_start_s``,
        ``equilibrium_end_s``, ``equilibrium_aoa_deg`` (median angle of
        attack over the equilibrium), ``equilibrium_load`` (``n`` at its
        start) and ``second_drop_start_s``; ``None`` where the flight has no
        such phase (no aerodynamics, or a flight too short).
    """
    from .core.interpolation import diagnostics, resample

    result = dict.fromkeys(
        (
            "first_drop_end_s",
            "equilibrium_start_s",
            "equilibrium_end_s",
            "equilibrium_aoa_deg",
            "equilibrium_load",
            "second_drop_start_s",
        )
    )
    result["first_phase"] = None
    if flight.aero is None or flight.t[-1] < 4 * PHASE_GRID_STEP:
        return result
    t = np.append(np.arange(0.0, flight.t[-1], PHASE_GRID_STEP), flight.t[-1])
    diag = diagnostics(resample(flight.t, flight.states, flight.derivatives, t), flight.params, flight.kernel)
    gravity = flight.env.gravity
    load = (diag[:, lay.D_AZ] + gravity) / gravity
    rate = np.gradient(load, t)
    settled = np.flatnonzero(np.abs(rate[1:]) <= PHASE_SETTLE_RATE) + 1
    if settled.size == 0:
        return result
    start = int(settled[0])
    result["first_phase"] = "rise" if load[start] < load[0] else "drop"
    running_max = np.maximum.accumulate(load[start:])
    dropped = np.flatnonzero(load[start:] < running_max - PHASE_DROP_LOAD)
    stop = start + int(dropped[0]) if dropped.size else len(t) - 1
    result.update(
        first_drop_end_s=float(t[start]),
        equilibrium_start_s=float(t[start]),
        equilibrium_end_s=float(t[stop]),
        equilibrium_aoa_deg=float(np.degrees(np.median(diag[start : stop + 1, lay.D_AOA]))),
        equilibrium_load=float(load[start]),
        second_drop_start_s=float(t[stop]) if dropped.size else None,
    )
    return result


def lateral_offset(flight, x, y):
    """Signed distance to the left of the launch line (the heading through the origin), m."""
    heading = flight.launch.heading
    return -np.asarray(x) * math.sin(heading) + np.asarray(y) * math.cos(heading)


#: Grid step (s) on which the largest drift is sought between stored steps.
DRIFT_GRID_STEP = 0.001


def _largest_drift(flight) -> float:
    """Signed lateral offset of largest magnitude, on a fine Hermite-interpolated grid."""
    from .core.interpolation import resample

    t = np.append(np.arange(0.0, flight.t[-1], DRIFT_GRID_STEP), flight.t[-1])
    states = resample(flight.t, flight.states, flight.derivatives, t)
    lateral = lateral_offset(flight, states[:, lay.X], states[:, lay.Y])
    return float(lateral[int(np.argmax(np.abs(lateral)))])


def summarize(flight) -> dict:
    """The summary of a flight (the keys of ``ringwing simulate --json``).

    Definitions
    -----------
    distance_m
        Horizontal distance from the launch point (the tip at release, the
        origin) to the COM at touchdown.
    time_aloft_s
        Release to touchdown (the tip reaching the ground), s.
    max_height_m
        Highest COM position.
    drift_m, max_drift_m
        Lateral COM offset from the launch line (the heading through the
        launch point) at touchdown, and the signed offset of largest
        magnitude during the flight; negative is to the thrower's right.
    landing_x_m, landing_y_m
        The COM at touchdown.
    torque_flips
        See :func:`torque_flips`.
    phases
        See :func:`flight_phases`.

    A flight that did not land (``termination`` other than ``"landed"``) has
    ``None`` for every touchdown quantity; ``end_t_s``, ``end_x_m``,
    ``end_y_m``, ``end_z_m`` say where it stopped.
    """
    last = flight.states[-1]
    diag_last = flight.diagnostics[-1]
    landed = flight.landed
    touchdown = {
        "distance_m": float(math.hypot(last[lay.X], last[lay.Y])),
        "time_aloft_s": float(flight.t[-1]),
        "drift_m": float(lateral_offset(flight, last[lay.X], last[lay.Y])),
        "landing_x_m": float(last[lay.X]),
        "landing_y_m": float(last[lay.Y]),
        "landing_speed_m_s": float(np.linalg.norm(last[lay.VX : lay.VZ + 1])),
        "landing_spin_hz": float(diag_last[lay.D_OMEGA] / (2 * math.pi)),
        "landing_aoa_deg": float(math.degrees(diag_last[lay.D_AOA])),
    }
    if not landed:
        touchdown = dict.fromkeys(touchdown)
    summary = {
        "termination": flight.termination,
        "aero": flight.aero_name,
        "method": flight.settings["method"],
        **touchdown,
        "max_height_m": _extremum(flight, lay.Z, lay.VZ),
        "max_drift_m": _largest_drift(flight),
        "torque_flips": torque_flips(flight) if flight.aero is not None else [],
        "phases": flight_phases(flight),
        "steps": len(flight.t) - 1,
        "end_t_s": float(flight.t[-1]),
        "end_x_m": float(last[lay.X]),
        "end_y_m": float(last[lay.Y]),
        "end_z_m": float(last[lay.Z]),
    }
    return summary
