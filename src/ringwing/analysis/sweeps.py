"""Parameter studies: one parameter over a range, or two on a grid, with a band at every point.

The band is the paper's corridor (nominal plus +-delta for every uncertain
parameter, root-sum-square of same-signed deviations) or a Monte Carlo
interval (16-84 %, one sigma; the same draws at every point, so the curves
are smooth).  Everything is one batch of flights.

Reference studies of the paper: :func:`launch_angle_study`
(fig:LaunchAngle_ParameterAnalysis) and :func:`initial_aoa_study`
(fig:HumanInducedLaunch).
"""

from __future__ import annotations

import dataclasses

import numpy as np

from ..bodies import Ring
from ..errors import InputError
from ..launch import Launch
from ..scenario import study_arguments
from .batch import MAX_FLIGHTS, BatchResult, part_of, simulate_many
from .parameters import PARAMETERS, paper_uncertainties, parameter
from .uncertainty import (
    NORMAL_SIGMAS,
    check_uncertainties,
    draw,
    draws_for_percentile,
    perturbed_values,
    rss_bounds,
    study_inputs,
)

#: Percentiles (%) of the Monte Carlo band at each point: one sigma of a normal either side.
MONTE_CARLO_BAND = (15.87, 84.13)
#: Outputs of a sweep table (each with ``_lo`` and ``_hi`` when banded).
SWEEP_OUTPUTS = ("distance_m", "time_aloft_s", "drift_m", "max_height_m")
#: Further nominal columns of a sweep table.
SWEEP_EXTRA = (
    "first_drop_end_s",
    "second_drop_start_s",
    "equilibrium_aoa_deg",
    "first_flip_x_m",
    "torque_flips",
)
BANDS = ("corridor", "montecarlo", "none")


@dataclasses.dataclass
class SweepResult:
    """A parameter study.

    Attributes
    ----------
    table : pandas.DataFrame
        One row per point: the swept value(s) (column names of
        :data:`~ringwing.analysis.parameters.PARAMETERS`), each output of
        :data:`SWEEP_OUTPUTS` with ``_lo``/``_hi`` bounds, and
        :data:`SWEEP_EXTRA` of the nominal flight at that point.
    band : str
    batch : BatchResult
        All flights.
    """

    table: object
    band: str
    params: tuple
    batch: BatchResult
    #: the swept parameters of the model's family (a ``--aero solver`` geometry sweep), name -> Parameter
    family: dict = dataclasses.field(default_factory=dict)

    def points(self) -> list[dict]:
        """JSON-ready rows with ``value`` (and ``value2``), ``distance_m``, ``distance_lo_m``..."""
        rows = []
        known = {**PARAMETERS, **self.family}
        columns = [known[p].column for p in self.params]
        for record in self.table.to_dict(orient="records"):
            row = {"value": record[columns[0]]}
            if len(columns) > 1:
                row["value2"] = record[columns[1]]
            for key, value in record.items():
                if key not in columns:
                    row[key] = None if isinstance(value, float) and np.isnan(value) else value
            rows.append(row)
        return rows


def _grid(param, values, param2, values2, known=PARAMETERS):
    """The sweep's points; ``known`` adds the parameters of the model's family to :data:`PARAMETERS`."""
    for name in (param, param2):
        if name is not None and name not in known:
            parameter(name)  # names the flight parameters
    values = np.atleast_1d(np.asarray(values, dtype=float))
    if values.ndim != 1 or values.size == 0:
        raise ValueError(f"values: need a non-empty list of {param} values")
    known[param].check(values)
    if param2 is None:
        return {param: values}
    if param2 == param:
        raise ValueError(f"param2: {param2!r} is the same as param")
    values2 = np.atleast_1d(np.asarray(values2, dtype=float))
    known[param2].check(values2)
    a, b = np.meshgrid(values, values2, indexing="ij")
    return {param: a.ravel(), param2: b.ravel()}


def sweep(
    ring="xzylo-painted",
    launch=None,
    aero="k-omega-sst",
    env=None,
    method: str = "rk45",
    *,
    param: str,
    values,
    param2: str | None = None,
    values2=None,
    band: str = "corridor",
    uncertainties: dict | None = None,
    n: int = 200,
    seed: int = 0,
    **batch_kwargs,
) -> SweepResult:
    """Sweep ``param`` over ``values`` (and ``param2`` over ``values2`` on a grid).

    Parameters
    ----------
    param, values
        A parameter of :data:`~ringwing.analysis.parameters.PARAMETERS` and
        its values (its units: degrees for angles, Hz for spin...), or a
        parameter of the aerodynamic model's family
        (:func:`~ringwing.analysis.parameters.aero_parameters`): with
        ``aero="solver"`` the geometry ``chord``, ``diameter``,
        ``te_amplitude``, ``camber`` (one solved table per point,
        :mod:`ringwing.aero.geometry_family`).
    band : {"corridor", "montecarlo", "none"}
        The uncertainty at each point.
    uncertainties : dict, optional
        Default the paper's for ``aero``.
    n, seed
        Monte Carlo draws per point and their seed; the 16-84 % band needs at least
        :func:`~ringwing.analysis.uncertainty.draws_for_percentile` of 16 % (18) draws.

    Examples
    --------
    >>> import ringwing as rw
    >>> from ringwing import analysis
    >>> launch = rw.Launch(speed=15.94, angle_deg=11.77, spin_hz=18.5, height=1.4)
    >>> study = analysis.sweep("xzylo-painted", launch, param="angle", values=[6.0, 12.0], band="none")
    >>> study.table[["angle_deg", "distance_m"]].round(1).values.tolist()  # deg, m
    [[6.0, 47.0], [12.0, 40.7]]
    """
    # a Scenario in place of ring, launch, aero, env, method and the integration settings
    ring, launch, aero, env, method, batch_kwargs = study_arguments(
        ring, launch, aero, env, method, batch_kwargs
    )
    import pandas as pd

    if band not in BANDS:
        raise ValueError(f"band: {band!r} is not allowed; choose one of {', '.join(BANDS)}")
    nominal, uncertainties, known = study_inputs(ring, launch, aero, env, uncertainties)
    base = _grid(param, values, param2, values2, known)
    points = next(iter(base.values())).size
    if band == "none":
        uncertainties = {}
    # every point +- delta must be valid: check before any work (an uncertainty of a parameter the
    # sweep does not vary has the same centre at every point: checked once, not once a point)
    sigmas = NORMAL_SIGMAS if band == "montecarlo" else 1.0
    fixed = {k: d for k, d in uncertainties.items() if k not in base}
    varied = {k: d for k, d in uncertainties.items() if k in base}
    check_uncertainties(nominal, fixed, sigmas=sigmas, known=known)
    for j in range(points if varied else 0):
        local = {**nominal, **{k: float(v[j]) for k, v in base.items()}}
        check_uncertainties(local, varied, sigmas=sigmas, known=known)
    if band == "montecarlo":
        # the band is the 16-84 % percentiles of the draws: fewer than Wilks' count make it the
        # sample's extremes, not an estimate (draws_for_percentile)
        fewest = draws_for_percentile(MONTE_CARLO_BAND[0] / 100)
        if isinstance(n, bool) or not isinstance(n, int) or n < fewest or (n + 1) * points > MAX_FLIGHTS:
            raise InputError(
                "n",
                f"{n!r} is not allowed; need a whole number >= {fewest} draws per point (the 16-84 % "
                f"band's percentiles, Wilks 1941) and at most {MAX_FLIGHTS} flights in all "
                f"({points} points)",
                value=n,
                allowed=f"a whole number from {fewest} to {MAX_FLIGHTS // points - 1}",
            )
        offsets = (
            draw(dict.fromkeys(uncertainties, 0.0), uncertainties, n, seed, check=False, known=known)
            if uncertainties
            else {}
        )
        runs = 1 + (n if uncertainties else 0)
        values_all = {}
        for name in set(base) | set(offsets):
            centre = base.get(name, np.full(points, nominal[name]))
            column = np.repeat(centre[None, :], runs, axis=0)
            if name in offsets:
                column[1:] += offsets[name][:, None]
            values_all[name] = column.ravel()
    else:
        values_all, _, runs = perturbed_values(nominal, uncertainties, base=base, points=points)
    batch = simulate_many(ring, launch, aero, env, method, values=values_all, **batch_kwargs)
    table = pd.DataFrame({known[k].column: v for k, v in base.items()})
    # the body each point flew, when it follows the swept geometry (BatchResult.body)
    for column, flown in batch.body.items():
        table[column] = np.asarray(flown).reshape(runs, points)[0]
    for output in SWEEP_OUTPUTS:
        column = batch.column(output).reshape(runs, points)
        table[output] = column[0]
        stem, unit = output.rsplit("_", 1)
        if band == "corridor" and runs > 1:
            dev = column[1:] - column[0]
            hi, lo = rss_bounds(dev[0::2], dev[1::2])
            table[f"{stem}_lo_{unit}"] = column[0] - lo
            table[f"{stem}_hi_{unit}"] = column[0] + hi
        elif band == "montecarlo" and runs > 1:
            table[f"{stem}_lo_{unit}"] = np.nanpercentile(column[1:], MONTE_CARLO_BAND[0], axis=0)
            table[f"{stem}_hi_{unit}"] = np.nanpercentile(column[1:], MONTE_CARLO_BAND[1], axis=0)
        else:
            table[f"{stem}_lo_{unit}"] = column[0]
            table[f"{stem}_hi_{unit}"] = column[0]
    for extra in SWEEP_EXTRA:
        table[extra] = batch.column(extra).reshape(runs, points)[0]
    landed = batch.landed.reshape(runs, points)
    table["landed_share"] = landed.mean(axis=0)
    params = (param,) if param2 is None else (param, param2)
    family = {name: known[name] for name in params if name not in PARAMETERS}
    return SweepResult(table, band, params, batch, family)


#: fig:LaunchAngle_ParameterAnalysis: v = 16 +- 0.3 m/s, spin 50 +- 3 Hz (printed
#: "rad/s"; it is omega/2pi), h = 1.40 +- 0.01 m, launch angle +- 0.4 deg, painted
#: ring; "all other parameters ... as if the colored X-Zylo was used": the
#: ring, g and CFD uncertainties of launch 1.
LAUNCH_ANGLE_STUDY = {"speed": 16.0, "spin": 50.0, "height": 1.40}
LAUNCH_ANGLE_UNCERTAINTY = {"speed": 0.3, "spin": 3.0, "height": 0.01, "angle": 0.4}


def launch_angle_study(
    aero: str = "k-omega-sst", angles=None, *, band: str = "corridor", **batch_kwargs
) -> SweepResult:
    """Distance against launch angle with margins, beside the parabola (fig:LaunchAngle_ParameterAnalysis).

    Launch angles default to 0-89.5 deg in 0.5 deg steps (90 deg itself is
    outside the launch-angle domain (-90, 90), and 89.5 + 0.4 must stay in
    it).  The table gains ``parabola_distance_m``, the distance of the
    aerodynamics-free flight of the same launch.
    """
    angles = np.arange(0.0, 89.75, 0.5) if angles is None else np.asarray(angles, dtype=float)
    launch = Launch(speed=16.0, angle_deg=10.0, spin_hz=50.0, height=1.40)
    uncertainties = {**paper_uncertainties(aero), **LAUNCH_ANGLE_UNCERTAINTY}
    result = sweep(
        Ring.preset("xzylo-painted"), launch, aero, param="angle", values=angles, band=band,
        uncertainties=uncertainties, **part_of(batch_kwargs, "sweep"),
    )  # fmt: skip
    parabola = simulate_many(
        Ring.preset("xzylo-painted"),
        launch,
        "none",
        values={"angle": angles},
        **part_of(batch_kwargs, "parabola"),
    )
    result.table["parabola_distance_m"] = parabola.column("distance_m")
    return result


#: fig:HumanInducedLaunch: 5 deg launch angle, 16 m/s, initial AoA -6 to 15 deg.
#: The spin is not stated for this figure; 50 Hz as in the launch-angle study.
INITIAL_AOA_DEG = (-6.0, -3.0, 0.0, 3.0, 6.0, 9.0, 12.0, 15.0)


def initial_aoa_study(aero: str = "k-omega-sst", aoa_deg=INITIAL_AOA_DEG, **batch_kwargs) -> BatchResult:
    """Trajectories for initial angles of attack at 5 deg and 16 m/s (fig:HumanInducedLaunch).

    Returns the :class:`~ringwing.analysis.batch.BatchResult` with every
    quantity sampled every 5 ms (``batch.trajectories()``), so that the xz
    projections and the angle of attack over time can be drawn.
    """
    launch = Launch(speed=16.0, angle_deg=5.0, spin_hz=50.0, height=1.40)
    probe = simulate_many(
        Ring.preset("xzylo-painted"),
        launch,
        aero,
        values={"aoa": list(aoa_deg)},
        **part_of(batch_kwargs, "probe"),
    )
    t_end = float(np.max(probe.column("time_aloft_s")))
    t_grid = np.append(np.arange(0.0, t_end, 0.005), t_end)
    values = {"aoa": list(aoa_deg)}
    ring = Ring.preset("xzylo-painted")
    return simulate_many(
        ring,
        launch,
        aero,
        values=values,
        trajectories=True,
        t_grid=t_grid,
        **part_of(batch_kwargs, "trajectories"),
    )


__all__ = ["SweepResult", "initial_aoa_study", "launch_angle_study", "sweep"]
