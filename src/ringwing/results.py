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


def _none_if_nan(value):
    return None if math.isnan(value) else float(value)


def torque_flips(flight) -> list[dict]:
    """Every time the COP passes the COM (the "torque flip", discussion of fig:allResultPlots b).

    Located on the Hermite interpolant of the step in which the arm
    ``COP - COM`` changes sign (:func:`ringwing.core.summary.torque_flips`).
    """
    from .core.summary import torque_flips as locate

    if flight.aero is None:
        return []
    flight_arrays = (flight.t, flight.states, flight.derivatives, flight.params, flight.kernel)
    flips = locate(*flight_arrays, flight.diagnostics)
    return [
        {
            "t_s": float(row[0]),
            "x_m": float(row[1]),
            "y_m": float(row[2]),
            "z_m": float(row[3]),
            "aoa_deg": float(math.degrees(row[4])),
            "cop_behind_com_after": bool(row[5] > 0),
        }
        for row in flips
    ]


def summary_vector(flight) -> np.ndarray:
    """The compiled summary (:mod:`ringwing.core.summary`) of one flight."""
    from .core import summary as cs

    out = np.empty(cs.N_SUMMARY)
    cs.summarize(
        flight.t, flight.states, flight.derivatives, flight.diagnostics, flight.status, flight.params,
        flight.kernel, flight.launch.heading, out,
    )  # fmt: skip
    return out


def phases_from_vector(vector: np.ndarray) -> dict:
    """The ``phases`` entry of a summary from the compiled summary vector."""
    from .core import summary as cs

    rise = vector[cs.S_FIRST_PHASE_RISE]
    end = _none_if_nan(vector[cs.S_FIRST_PHASE_END])
    second = _none_if_nan(vector[cs.S_SECOND_DROP])
    aoa = vector[cs.S_EQUILIBRIUM_AOA]
    return {
        "first_phase": None if math.isnan(rise) else ("rise" if rise > 0 else "drop"),
        "first_drop_end_s": end,
        "equilibrium_start_s": end,
        "equilibrium_end_s": (second if second is not None else float(vector[cs.S_END_T])) if end else None,
        "equilibrium_aoa_deg": None if math.isnan(aoa) else float(math.degrees(aoa)),
        "equilibrium_load": _none_if_nan(vector[cs.S_EQUILIBRIUM_LOAD]),
        "second_drop_start_s": second,
    }


def flight_phases(flight) -> dict:
    """First phase (drop or rise), equilibrium and second drop.

    The rule (:data:`ringwing.core.summary.PHASE_SETTLE_RATE`): with the
    vertical load factor ``n = (a_z + g)/g``, the first phase ends at the
    first time ``|dn/dt|`` falls to 0.5 /s while ``n`` lies within 0.5 of 1
    and the angle of attack below 15 deg (the lift carries the weight, the
    flow is attached); the equilibrium lasts until ``n`` has fallen 0.1 below
    the largest value it reached since, which starts the second drop.  A
    flight in which the first phase never ends so (a steep launch that comes
    down tail first, a drop without speed) has no phases: every entry is
    ``None``; so are the times of a phase the flight does not have.
    """
    return phases_from_vector(summary_vector(flight))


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
    drift_m
        Signed lateral COM offset from the launch line (the heading through
        the launch point) at touchdown: positive to the thrower's left,
        negative to the right (``y`` points left, fig:coordinate-system).
    max_drift_left_m, max_drift_right_m
        The largest offset to the left and to the right during the flight,
        both as distances (>= 0, exact on the Hermite interpolant of the
        steps): launch 1 swerves right first, then left.
    max_abs_drift_m
        The largest distance from the launch line on either side (the larger
        of the two above).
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
    from .core import summary as cs

    v = summary_vector(flight)
    landed = flight.landed
    touchdown = {
        "distance_m": float(v[cs.S_DISTANCE]),
        "time_aloft_s": float(v[cs.S_END_T]),
        "drift_m": float(v[cs.S_DRIFT]),
        "landing_x_m": float(v[cs.S_END_X]),
        "landing_y_m": float(v[cs.S_END_Y]),
        "landing_speed_m_s": float(v[cs.S_END_SPEED]),
        "landing_spin_hz": float(v[cs.S_END_SPIN] / (2 * math.pi)),
        "landing_aoa_deg": float(math.degrees(v[cs.S_END_AOA])),
    }
    if not landed:
        touchdown = dict.fromkeys(touchdown)
    return {
        "termination": flight.termination,
        "aero": flight.aero_name,
        "method": flight.settings["method"],
        **touchdown,
        "max_height_m": float(v[cs.S_MAX_HEIGHT]),
        "max_drift_left_m": float(v[cs.S_MAX_DRIFT_LEFT]),
        "max_drift_right_m": float(v[cs.S_MAX_DRIFT_RIGHT]),
        "max_abs_drift_m": float(v[cs.S_MAX_ABS_DRIFT]),
        "torque_flips": torque_flips(flight),
        "phases": phases_from_vector(v),
        "steps": int(v[cs.S_STEPS]),
        "end_t_s": float(v[cs.S_END_T]),
        "end_x_m": float(v[cs.S_END_X]),
        "end_y_m": float(v[cs.S_END_Y]),
        "end_z_m": float(v[cs.S_END_Z]),
    }
