"""What the paper says its CFD-based simulation did, measured on our flights with a given table.

The paper describes its own simulated trajectories in words (section
'Detailed Results for a single Launch', fig:allResultPlots e and o; section
'Influence of the Launch Angle').  These statements check a reconstructed
table at the level of whole flights, *not* against the measured flights:

* launch 1's first drop is absorbed "after about 0.3 s" (fig:allResultPlots e);
* its second drop starts "from about 2.8 s onward" (fig:allResultPlots e);
* the AoA run-away "sets in after an AoA of approximately 10 deg is
  exceeded" (fig:allResultPlots o);
* the torque flips when the COP passes the COM "at an AoA of approximately
  6.5 deg" (fig:allResultPlots b);
* "the duration of the different phases could also be predicted well";
* L1-L4: "the predicted trajectory shows a farther flight distance than
  observed in all cases".

:func:`trajectory_checks` returns these quantities for one aerodynamic model;
``python docs/paper_checks.py`` prints the table of docs/aero.md.
"""

from __future__ import annotations

import numpy as np

#: The paper's launch 1 (section 'Detailed Results for a single Launch').
LAUNCH_1 = {"speed": 15.94, "angle_deg": 11.77, "spin_hz": 18.5, "height": 1.4}
#: The launch-angle series of tab:AoAComparisonStats (L3 is launch 5).
ANGLE_SERIES = ("L1", "L2", "L3", "L4")
#: The run-away onset: the AoA where dAoA/dt first exceeds this multiple of
#: its smallest value during the equilibrium phase.
RUNAWAY_RATE_FACTOR = 3.0
#: Output step of the resampled launch-1 flight, s.
STEP = 0.005


def runaway_onset(t, aoa_deg, equilibrium_start_s):
    """AoA (deg) and time (s) where the AoA growth rate first exceeds :data:`RUNAWAY_RATE_FACTOR` times its
    smallest value after ``equilibrium_start_s``; NaN if it never does."""
    rate = np.gradient(aoa_deg, t)
    after = t >= equilibrium_start_s
    if not np.any(after):
        return float("nan"), float("nan")
    index = np.flatnonzero(after)
    slowest = int(index[np.argmin(rate[index])])
    fast = np.flatnonzero((rate > RUNAWAY_RATE_FACTOR * max(rate[slowest], 1e-9)) & (t > t[slowest]))
    if fast.size == 0:
        return float("nan"), float("nan")
    return float(aoa_deg[fast[0]]), float(t[fast[0]])


def trajectory_checks(aero) -> dict:
    """The quantities of the paper's statements about its simulation, flown with ``aero``.

    Parameters
    ----------
    aero : str or AeroModel
        Anything :func:`ringwing.simulate` accepts.

    Returns
    -------
    dict
        ``first_drop_end_s``, ``second_drop_start_s``, ``runaway_aoa_deg``,
        ``runaway_t_s``, ``flip_aoa_deg``, ``flip_t_s``,
        ``equilibrium_s`` (duration), ``second_drop_s`` (duration to the
        landing), ``time_aloft_s``, ``distance_m`` of launch 1, and
        ``farther_m``: simulated minus measured distance of L1-L4.
    """
    from ..experiment.launches import load_launches
    from ..flight import simulate
    from ..launch import Launch

    flight = simulate("xzylo-painted", Launch(**LAUNCH_1), aero=aero)
    summary = flight.summary()
    phases = summary["phases"]
    table = flight.resample(STEP)
    aoa_onset, t_onset = runaway_onset(
        table["t_s"].to_numpy(), table["aoa_deg"].to_numpy(), phases["equilibrium_start_s"]
    )
    flips = summary["torque_flips"]
    second = phases.get("second_drop_start_s")
    result = {
        "first_drop_end_s": phases["first_drop_end_s"],
        "second_drop_start_s": second,
        "runaway_aoa_deg": aoa_onset,
        "runaway_t_s": t_onset,
        "flip_aoa_deg": flips[0]["aoa_deg"] if flips else float("nan"),
        "flip_t_s": flips[0]["t_s"] if flips else float("nan"),
        "equilibrium_s": phases["equilibrium_end_s"] - phases["equilibrium_start_s"],
        "second_drop_s": summary["time_aloft_s"] - second if second is not None else float("nan"),
        "time_aloft_s": summary["time_aloft_s"],
        "distance_m": summary["distance_m"],
        "farther_m": {},
    }
    measured = {m.id: m for m in load_launches()}
    by_alias = {alias: m for m in measured.values() for alias in m.names}
    for name in ANGLE_SERIES:
        m = by_alias[name]
        launch = Launch(speed=m.speed_m_s, angle_deg=m.angle_deg, spin_hz=m.spin_hz, height=m.height_m)
        flown = simulate("xzylo-painted", launch, aero=aero).summary()
        result["farther_m"][name] = flown["distance_m"] - m.distance_m
    return result
