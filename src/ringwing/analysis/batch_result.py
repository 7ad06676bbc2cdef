"""The result of :func:`ringwing.analysis.simulate_many`: :class:`BatchResult` and its columns.

The batch engine (:mod:`.batch`) flies; this module holds what it returns (the summaries,
the sampled trajectories, the status and the values of every flight) and the tables made of it.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from ..core import layout as lay
from ..core import summary as cs
from .parameters import PARAMETERS

#: Status of a flight that ``invalid="nan"`` refused (not flown): below every termination code
#: of :mod:`ringwing.core.layout`.
REFUSED = -1
#: Summary columns that describe the touchdown: missing (NaN) for a flight that did not land.
TOUCHDOWN_COLUMNS = (
    "time_aloft_s",
    "landing_x_m",
    "landing_y_m",
    "landing_speed_m_s",
    "landing_spin_hz",
    "landing_aoa_deg",
)


#: Summary columns of a batch table: name -> index in the compiled summary.
SUMMARY_COLUMNS = {
    "distance_m": cs.S_DISTANCE,
    "time_aloft_s": cs.S_END_T,
    "drift_m": cs.S_DRIFT,  # signed: positive to the left of the launch line
    "max_drift_left_m": cs.S_MAX_DRIFT_LEFT,
    "max_drift_right_m": cs.S_MAX_DRIFT_RIGHT,
    "max_abs_drift_m": cs.S_MAX_ABS_DRIFT,
    "max_height_m": cs.S_MAX_HEIGHT,
    "landing_x_m": cs.S_END_X,
    "landing_y_m": cs.S_END_Y,
    "end_z_m": cs.S_END_Z,
    "landing_speed_m_s": cs.S_END_SPEED,
    "torque_flips": cs.S_FLIPS,
    "first_flip_t_s": cs.S_FLIP_T,
    "first_flip_x_m": cs.S_FLIP_X,
    "first_drop_end_s": cs.S_FIRST_PHASE_END,
    "second_drop_start_s": cs.S_SECOND_DROP,
    "steps": cs.S_STEPS,
}
#: Summary columns converted at the edge (rad -> deg, rad/s -> Hz).
CONVERTED_COLUMNS = {
    "landing_spin_hz": (cs.S_END_SPIN, 1 / (2 * math.pi)),
    "landing_aoa_deg": (cs.S_END_AOA, 180 / math.pi),
    "first_flip_aoa_deg": (cs.S_FLIP_AOA, 180 / math.pi),
    "equilibrium_aoa_deg": (cs.S_EQUILIBRIUM_AOA, 180 / math.pi),
}

#: Codes of every state component and diagnostic, for full trajectories.
ALL_CODES = np.arange(lay.N_STATE + lay.N_DIAG, dtype=np.int64)
#: Flight-table columns that one sampled code gives directly: name -> (code, factor).
GRID_COLUMNS = {
    "x_m": (lay.X, 1.0),
    "y_m": (lay.Y, 1.0),
    "z_m": (lay.Z, 1.0),
    "vx_m_s": (lay.VX, 1.0),
    "vy_m_s": (lay.VY, 1.0),
    "vz_m_s": (lay.VZ, 1.0),
    "speed_m_s": (lay.N_STATE + lay.D_SPEED, 1.0),
    "aoa_deg": (lay.N_STATE + lay.D_AOA, 180 / math.pi),
    "spin_hz": (lay.N_STATE + lay.D_OMEGA, 1 / (2 * math.pi)),
    "cop_m": (lay.N_STATE + lay.D_COP, 1.0),
    "arm_m": (lay.N_STATE + lay.D_ARM, 1.0),
    "lift_n": (lay.N_STATE + lay.D_LIFT, 1.0),
    "drag_n": (lay.N_STATE + lay.D_DRAG, 1.0),
    "tip_z_m": (lay.N_STATE + lay.D_TIP_Z, 1.0),
    "axis_x": (lay.N_STATE + lay.D_AXIS_X, 1.0),
    "axis_y": (lay.N_STATE + lay.D_AXIS_Y, 1.0),
    "axis_z": (lay.N_STATE + lay.D_AXIS_Z, 1.0),
}
#: Name of the aloft mask among the ``trajectories`` of :func:`simulate_many` (code
#: :data:`ringwing.core.batch.GRID_ALOFT`): 1.0 inside the flight, 0.0 where a value is frozen.
ALOFT = "aloft"


@dataclasses.dataclass
class BatchResult:
    """Flights of :func:`simulate_many`.

    Attributes
    ----------
    values : dict
        The varied parameters (name -> array of length n, units of
        :data:`.parameters.PARAMETERS`).
    summaries : ndarray, shape (n, N_SUMMARY)
        The compiled summaries, SI (:mod:`ringwing.core.summary`).
    t_grid : ndarray, shape (m,) or (n, m)
        Sampling times as given (s): one grid common to all flights, or one
        row per flight; empty if no trajectories were asked for.  Flight
        ``i`` was sampled at ``t_grid - time_offset[i]`` s after its release
        (:attr:`times`).
    grid : ndarray, shape (n, m, k)
        Sampled quantities, SI: ``grid_codes`` (state components, then
        diagnostics); before its release a flight keeps its release values,
        after its end (touchdown) its last values (:attr:`aloft` tells them
        apart); NaN for a refused flight.
    study : dict
        The definition of the batch (for saving and re-running).
    time_offset : ndarray, shape (n,), optional
        Each flight's release time on the clock of ``t_grid`` (s); zeros by default.
    refused : dict
        Flight index -> why it was not flown (``invalid="nan"`` only): its
        summary and samples are NaN and its status :data:`REFUSED`.
    """

    values: dict
    summaries: np.ndarray
    t_grid: np.ndarray
    grid: np.ndarray
    grid_codes: np.ndarray
    study: dict
    #: the aero-family parameters among ``values`` (name -> Parameter), for their table columns
    aero_parameters: dict = dataclasses.field(default_factory=dict)
    time_offset: np.ndarray | None = None
    refused: dict = dataclasses.field(default_factory=dict)
    #: the body each flight flew when it follows a geometry the aerodynamic family varies
    #: (:data:`.parameters.BODY_COLUMNS` -> array of length n; NaN for a refused flight), else empty
    body: dict = dataclasses.field(default_factory=dict)
    #: where flights left the model's data after their launch, as :func:`ringwing.simulate`'s
    #: along-flight checks find it (docs/validity.md): quantity -> each flight's first time, s
    #: (NaN for a flight that stayed inside), for the quantities some flight left
    left_data: dict = dataclasses.field(default_factory=dict)

    @property
    def n(self) -> int:
        """Number of flights."""
        return self.summaries.shape[0]

    @property
    def landed(self) -> np.ndarray:
        """True where the flight ended on the ground."""
        return self.summaries[:, cs.S_STATUS] == lay.LANDED

    @property
    def flown(self) -> np.ndarray:
        """True where the flight was flown (False where ``invalid="nan"`` refused it)."""
        return self.summaries[:, cs.S_STATUS] != REFUSED

    @property
    def times(self) -> np.ndarray:
        """Sampling times of each flight since its release, s, shape ``(n, m)``."""
        offset = np.zeros(self.n) if self.time_offset is None else np.asarray(self.time_offset, float)
        grid = np.asarray(self.t_grid, float)
        return np.broadcast_to(grid, (self.n, grid.shape[-1])) - offset[:, None]

    @property
    def aloft(self) -> np.ndarray:
        """True where a sample lies inside its flight, shape ``(n, m)``.

        From the release to the flight's end (its touchdown, or where it
        stopped in the air); False before the release, after the end (where
        the grid holds frozen values) and for a refused flight.  The same
        mask the compiled sampler gives for the code
        :data:`ringwing.core.batch.GRID_ALOFT` (``trajectories=[..., "aloft"]``).
        """
        from ..core.batch import GRID_ALOFT

        where = np.flatnonzero(self.grid_codes == GRID_ALOFT)
        if where.size:
            return self.grid[:, :, where[0]] == 1.0
        times = self.times
        end = self.summaries[:, cs.S_END_T]
        with np.errstate(invalid="ignore"):  # NaN end of a refused flight: not aloft
            return (times >= 0.0) & (times <= end[:, None])

    def column(self, name: str) -> np.ndarray:
        """One summary column (see :data:`SUMMARY_COLUMNS`) as an array."""
        if name in SUMMARY_COLUMNS:
            values = self.summaries[:, SUMMARY_COLUMNS[name]].copy()
        elif name in CONVERTED_COLUMNS:
            index, factor = CONVERTED_COLUMNS[name]
            values = self.summaries[:, index] * factor
        else:
            values = None
        if values is not None:
            if name in TOUCHDOWN_COLUMNS:
                values[~self.landed] = np.nan  # a flight stopped in the air has no touchdown
            return values
        raise ValueError(f"column: {name!r} is not a summary column; allowed: {', '.join(self.columns())}")

    @staticmethod
    def columns() -> list[str]:
        """Names of the summary columns."""
        return [*SUMMARY_COLUMNS, *CONVERTED_COLUMNS]

    def table(self):
        """One row per flight: the varied parameters, the body flown, then the summary (pandas DataFrame).

        The body's columns (:data:`.parameters.BODY_COLUMNS`) are there when
        it follows a geometry the aerodynamic family varies (:attr:`body`).

        Touchdown quantities of a flight that did not land are NaN (missing),
        and ``termination`` says why; ``first_flip_*`` and the phase times
        are NaN where the flight has no such event.
        """
        import pandas as pd

        known = {**PARAMETERS, **self.aero_parameters}
        columns = {known[name].column: np.asarray(v) for name, v in self.values.items()}
        columns.update({name: np.asarray(v) for name, v in self.body.items()})
        for name in self.columns():
            columns[name] = self.column(name)
        status = self.summaries[:, cs.S_STATUS].astype(int)
        columns["termination"] = [lay.TERMINATION.get(s, "refused") for s in status]
        rise = self.summaries[:, cs.S_FIRST_PHASE_RISE]
        columns["first_phase"] = np.where(np.isnan(rise), None, np.where(rise > 0, "rise", "drop"))
        return pd.DataFrame(columns)

    def trajectories(self, columns=None):
        """Long table of the sampled trajectories: one row per flight and time.

        Parameters
        ----------
        columns : list of str, optional
            Columns of :data:`ringwing.results.COLUMNS` (default all that the
            sampled codes give).

        Returns
        -------
        pandas.DataFrame
            ``flight``, ``aloft`` (:attr:`aloft`: False before the release and
            once landed) and the columns; ``t_s`` is each flight's time since release.
        """
        import pandas as pd

        if self.grid.shape[1] == 0:
            raise ValueError("trajectories: none were sampled; pass trajectories=True to simulate_many")
        frames = []
        aloft = self.aloft
        for i, table in enumerate(self.flight_tables()):
            table.insert(0, "aloft", aloft[i])
            table.insert(0, "flight", i)
            frames.append(table if columns is None else table[["flight", "aloft", "t_s", *columns]])
        return pd.concat(frames, ignore_index=True)

    def sampled(self, column: str) -> np.ndarray:
        """One quantity of :data:`GRID_COLUMNS` on the grid, shape ``(n, m)``, in the column's unit."""
        if column not in GRID_COLUMNS:
            raise ValueError(f"column: {column!r} cannot be sampled; allowed: {', '.join(GRID_COLUMNS)}")
        code, factor = GRID_COLUMNS[column]
        where = np.flatnonzero(self.grid_codes == code)
        if where.size == 0:
            raise ValueError(f"column: {column!r} was not sampled in this batch")
        return self.grid[:, :, where[0]] * factor

    def flight_tables(self) -> list:
        """The flight table (:func:`ringwing.results.flight_table`) of every flight on the grid."""
        from ..results import flight_table

        if not np.array_equal(self.grid_codes, ALL_CODES):
            raise ValueError("flight_tables: needs every quantity sampled (trajectories=True)")
        states = self.grid[:, :, : lay.N_STATE]
        diag = self.grid[:, :, lay.N_STATE :]
        times = self.times
        return [flight_table(times[i], states[i], diag[i]) for i in range(self.n)]
