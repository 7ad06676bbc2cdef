"""Uncertainty of a prediction: the paper's corridor and Monte Carlo.

The corridor is the method of the paper's appendix 'Error Approximation for
the Simulation': the nominal flight plus one flight at ``+delta`` and one at
``-delta`` for every uncertain parameter, compared at equal times; per output
quantity and time, the deviations above the nominal are added in quadrature
into the upper bound and those below into the lower bound ("it is checked
that all differences contributing to the errors are of the same sign"), and
the bounds are the corners of the bounding box.  For each parameter the
larger of its two same-signed deviations counts once.  It is a
linearisation: see :func:`compare` and docs/studies.md ('Corridor against
Monte Carlo') for where it under- and over-states the spread that Monte
Carlo finds.

Both compare flights at equal times on a common grid (the paper's fixed time
step); after its touchdown a flight keeps its touchdown values.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from ..core import summary as cs
from ..errors import InputError
from ..launch import Environment
from ..parameters import default_uncertainties
from ..scenario import study_arguments
from .batch import MAX_FLIGHTS, MAX_GRID_POINTS, BatchResult, part_of, simulate_many
from .outcome import FlightsDidNotLand
from .parameters import PARAMETERS, SCALE_PARAMETERS, aero_parameters, nominal_values

#: Uncertainty name that stands for every shape parameter of the aerodynamic
#: model's family of tables (:class:`ringwing.aero.family.TableFamily`): its
#: value is the fraction of each parameter's half range (1 = the whole
#: admissible range, from ``low`` to ``high``).  In a corridor the family's
#: extreme members enter as one +-delta pair per shape parameter; Monte Carlo
#: and Sobol draw members uniformly over the range (every member is an
#: equally admissible reconstruction), whatever the other parameters' distribution.
TABLE_TERM = "table"
#: Uncertainty name for the family's dimensions of the paper's open issue i (sec:OpenIssues): the
#: Reynolds-number dependence and the spin corrections' AoA dependence (the family's
#: ``open_issue_parameters``, :data:`ringwing.aero.reconstruction.KERNEL_PARAMETERS`), with the
#: same meaning as :data:`TABLE_TERM`.  They are apart so that a ``table`` study stays the study
#: it was (tests/test_regression.py): ``{"table": 1, "open_issues": 1}`` takes the whole family.
OPEN_ISSUES_TERM = "open_issues"

#: Summary quantities that get a corridor / statistics.
OUTPUTS = (
    "distance_m",
    "time_aloft_s",
    "drift_m",
    "max_drift_left_m",
    "max_drift_right_m",
    "max_height_m",
    "landing_x_m",
    "landing_y_m",
)
#: Lower ends of the quantities that cannot be negative (distances, durations, magnitudes: results.py
#: documents them as ">= 0").  The corridor's bound is nominal minus the root-sum-square of the
#: deviations below it; each flight's deviation is at least -nominal, but the RSS of several can
#: exceed the nominal (launch L1: max_drift_left_m 0.453 m nominal, 0.472 m of RSS below it: a
#: bound of -0.019 m), so the
#: linearised bound is cut at the quantity's floor: no flight can go below it.
FLOORS = {
    "distance_m": 0.0,
    "time_aloft_s": 0.0,
    "max_drift_left_m": 0.0,
    "max_drift_right_m": 0.0,
    "speed_m_s": 0.0,
    "acceleration_m_s2": 0.0,
    "cd": 0.0,
    "drag_n": 0.0,
}
#: Normal draws are accepted when nominal +- this many sigma stays in the parameter's domain.
NORMAL_SIGMAS = 6.0


def study_inputs(ring, launch, aero, env, uncertainties):
    """Nominal parameter values, the uncertainties and the known parameters of a study.

    ``uncertainties=None`` means the paper's for ``aero``
    (:func:`~ringwing.analysis.parameters.paper_uncertainties`); a body
    without a wall (a generic :class:`~ringwing.Body`) drops ``thickness``.
    A :data:`TABLE_TERM` entry expands into one uncertainty per shape
    parameter of the model's family of tables (half range times its value),
    an :data:`OPEN_ISSUES_TERM` entry likewise into the family's open-issue
    dimensions (Reynolds number, spin corrections), which ``table`` leaves out;
    a shape parameter named on its own keeps its own delta.

    Returns
    -------
    nominal : dict
        Every parameter's nominal value, the family's shape parameters included.
    uncertainties : dict
        Name -> delta.
    known : dict
        Name -> :class:`~ringwing.analysis.parameters.Parameter` of every
        parameter the study may vary (flight parameters and the family's).
    """
    from ..flight import resolve_aero, resolve_ring

    if launch is None:
        raise ValueError("launch: a Launch is required")
    ring_obj, body = resolve_ring(ring)
    nominal = nominal_values(ring_obj or body, launch, env or Environment())
    resolved = resolve_aero(aero, ring_obj)
    family = aero_parameters(resolved)
    nominal.update({name: p.nominal for name, p in family.items()})
    if uncertainties is not None and not isinstance(uncertainties, dict):
        raise ValueError(
            f"uncertainties: {uncertainties!r} is not allowed; a dict of parameter name -> delta is "
            "required, e.g. {'speed': 0.21}"
        )
    # the paper's, without the X-Zylo's own terms for a disc
    uncertainties = default_uncertainties(body, aero) if uncertainties is None else dict(uncertainties)
    if "thickness" in uncertainties and "thickness" not in nominal:
        uncertainties.pop("thickness")
    open_names = tuple(getattr(getattr(resolved, "family", None), "open_issue_parameters", ()))
    for term in (TABLE_TERM, OPEN_ISSUES_TERM):
        if term not in uncertainties:
            continue
        fraction = uncertainties.pop(term)
        if isinstance(fraction, bool) or not isinstance(fraction, int | float) or not 0 <= fraction <= 1:
            raise ValueError(
                f"uncertainty of {term}: {fraction!r} is not allowed; it is the fraction of each shape "
                "parameter's half range, a number from 0 to 1"
            )
        names = [n for n in family if (n in open_names) == (term == OPEN_ISSUES_TERM)]
        if not names:
            name = aero if isinstance(aero, str) else getattr(aero, "name", aero)
            what = "no family of tables" if not family else "no open-issue dimensions in its family"
            raise ValueError(
                f"uncertainty of {term}: the aero model {name!r} has {what}; "
                "the shipped tables (k-omega-sst, transition-sst, versions 2 and 3) have them"
            )
        for name in names:
            p = family[name]
            uncertainties.setdefault(name, float(fraction) * 0.5 * (p.high - p.low))
    return nominal, uncertainties, {**PARAMETERS, **family}


def _check_output_dt(output_dt) -> None:
    if isinstance(output_dt, bool) or not isinstance(output_dt, int | float) or not math.isfinite(output_dt):
        raise ValueError(f"output_dt: {output_dt!r} must be a finite number > 0 s")
    if output_dt <= 0:
        raise ValueError(f"output_dt: {output_dt!r} must be > 0 s")


def check_uncertainties(nominal: dict, uncertainties: dict, *, sigmas: float = 1.0, known=None) -> dict:
    """Validate ``name -> delta`` before any work: known names, ``delta >= 0``, and
    ``nominal +- sigmas * delta`` inside the parameter's domain (e.g. a mass that
    could go below zero is refused).  Scale parameters take relative deltas.
    ``known`` (from :func:`study_inputs`) adds the family's shape parameters;
    they are always drawn uniformly, so they are checked at one half range."""
    known = PARAMETERS if known is None else known
    checked = {}
    for name, delta in uncertainties.items():
        if name not in known:
            raise ValueError(f"uncertainty of {name}: not a known parameter; allowed: {', '.join(known)}")
        p = known[name]
        reach = 1.0 if p.kind == "aero" else sigmas
        if (
            isinstance(delta, bool)
            or not isinstance(delta, int | float)
            or not math.isfinite(delta)
            or delta < 0
        ):
            raise ValueError(
                f"uncertainty of {name}: {delta!r} is not allowed; it must be a finite number >= 0"
            )
        if name not in nominal:
            raise ValueError(f"uncertainty of {name}: this body has no {name}")
        centre = nominal[name]
        for value in (centre - reach * delta, centre + reach * delta):
            try:
                p.check(np.array([value]))
            except ValueError:
                raise ValueError(
                    f"uncertainty of {name}: {centre:g} +- {reach:g} x {delta:g} {p.unit} leaves the "
                    f"allowed range of {name} ({p.low:g}, {p.high:g}) {p.unit}"
                ) from None
        checked[name] = float(delta)
    return checked


def rss_bounds(deviations_plus: np.ndarray, deviations_minus: np.ndarray):
    """Upper and lower half-widths from the +delta and -delta deviations (axis 0: parameters).

    For each parameter the largest deviation above the nominal (of its two
    runs) enters the upper sum and the largest below enters the lower sum;
    both sums are root-sum-squares (appendix 'Error Approximation for the
    Simulation').
    """
    plus = np.asarray(deviations_plus, dtype=float)
    minus = np.asarray(deviations_minus, dtype=float)
    above = np.maximum(0.0, np.maximum(plus, minus))
    below = np.maximum(0.0, np.maximum(-plus, -minus))
    return np.sqrt(np.sum(above**2, axis=0)), np.sqrt(np.sum(below**2, axis=0))


@dataclasses.dataclass
class CorridorResult:
    """The paper's uncertainty corridor around one prediction.

    Attributes
    ----------
    nominal, upper, lower : pandas.DataFrame
        Every column of the flight table (:data:`ringwing.results.COLUMNS`)
        on the common time grid up to the nominal touchdown: the nominal
        flight and the corners of the bounding box.
    summary : dict
        ``{output: (nominal, lower, upper)}`` for :data:`OUTPUTS`.
    contributions : pandas.DataFrame
        Per uncertain parameter, the deviation of every output at ``+delta``
        and ``-delta``.
    uncertainties : dict
        The deltas used.
    batch : BatchResult
        The flights (nominal first, then +delta, -delta per parameter).
    """

    nominal: object
    upper: object
    lower: object
    summary: dict
    contributions: object
    uncertainties: dict
    batch: BatchResult

    def to_dict(self) -> dict:
        """Flat JSON-ready numbers: ``distance_m``, ``distance_lo_m``, ``distance_hi_m``, ..."""
        out = {}
        for name, (value, lo, hi) in self.summary.items():
            stem, unit = name.rsplit("_", 1)
            out[name] = value
            out[f"{stem}_lo_{unit}"] = lo
            out[f"{stem}_hi_{unit}"] = hi
        out["uncertainties"] = dict(self.uncertainties)
        return out


def perturbed_values(nominal: dict, uncertainties: dict, base: dict | None = None, points: int = 1):
    """Values for the nominal and the +-delta flights (per point when ``base`` varies)."""
    base = {k: np.broadcast_to(np.asarray(v, float), (points,)) for k, v in (base or {}).items()}
    names = list(uncertainties)
    runs = 1 + 2 * len(names)
    values = {}
    for name in set(names) | set(base):
        centre = base.get(name, np.full(points, nominal[name]))
        column = np.repeat(centre[None, :], runs, axis=0)
        if name in uncertainties:
            i = names.index(name)
            column[1 + 2 * i] += uncertainties[name]
            column[2 + 2 * i] -= uncertainties[name]
        values[name] = column.ravel()  # run-major: run r, point j at r * points + j
    return values, names, runs


def _stacked_tables(batch: BatchResult):
    """Every flight-table column of every flight of ``batch`` as one array, without a table per flight.

    The columns of :func:`ringwing.results.flight_table` are functions of each row's state and
    diagnostics alone, so the table of all flights' rows at once holds, row for row, the same
    numbers as the flights' own tables: one table instead of one per flight (building 25 tables
    and converting them back cost a corridor about 75 ms of its 122 ms).

    Returns
    -------
    columns : list of str
        The flight-table columns other than ``t_s``, in the table's order.
    stacked : ndarray, shape (runs, time, column)
    """
    from ..core import layout as lay
    from ..results import flight_table

    if not np.array_equal(batch.grid_codes, np.arange(lay.N_STATE + lay.N_DIAG)):
        raise ValueError("corridor: needs every quantity sampled (trajectories=True)")
    runs, m, k = batch.grid.shape
    rows = batch.grid.reshape(runs * m, k)
    table = flight_table(np.tile(batch.t_grid, runs), rows[:, : lay.N_STATE], rows[:, lay.N_STATE :])
    columns = [c for c in table.columns if c != "t_s"]
    return columns, table[columns].to_numpy().reshape(runs, m, len(columns))


def corridor(
    ring="xzylo-painted",
    launch=None,
    aero="k-omega-sst",
    env=None,
    method: str = "rk45",
    *,
    uncertainties: dict | None = None,
    output_dt: float = 0.01,
    **batch_kwargs,
) -> CorridorResult:
    """The paper's corridor (appendix 'Error Approximation for the Simulation').

    Parameters
    ----------
    ring, launch, aero, env, method
        The nominal flight, as for :func:`ringwing.simulate`.
    uncertainties : dict, optional
        Parameter name -> delta (units of
        :data:`~ringwing.analysis.parameters.PARAMETERS`; relative for
        ``cl``, ``cd``, ``cop``, ``shear``); default the paper's values for
        launch 1 and the CFD margins of ``aero``
        (:func:`~ringwing.analysis.parameters.paper_uncertainties`).
    output_dt : float
        Time step of the common grid, s.
    **batch_kwargs
        Passed to :func:`~ringwing.analysis.batch.simulate_many`.

    Returns
    -------
    CorridorResult

    Examples
    --------
    >>> import ringwing as rw
    >>> from ringwing import analysis
    >>> launch = rw.Launch(speed=15.94, angle_deg=11.77, spin_hz=18.5, height=1.4)
    >>> band = analysis.corridor("xzylo-painted", launch)
    >>> [round(value, 1) for value in band.summary["distance_m"]]  # nominal, lower, upper (m)
    [41.0, 39.8, 42.2]
    """
    # a Scenario in place of ring, launch, aero, env, method and the integration settings
    ring, launch, aero, env, method, batch_kwargs = study_arguments(
        ring, launch, aero, env, method, batch_kwargs
    )
    import pandas as pd

    nominal, uncertainties, known = study_inputs(ring, launch, aero, env, uncertainties)
    uncertainties = check_uncertainties(nominal, uncertainties, known=known)
    _check_output_dt(output_dt)
    values, names, _ = perturbed_values(nominal, uncertainties)
    first = simulate_many(ring, launch, aero, env, method, values=values, **part_of(batch_kwargs, "landings"))
    if not first.landed.all():
        run = int(np.argmin(first.landed))
        label = (
            "the nominal flight" if run == 0 else f"{names[(run - 1) // 2]} {'+' if run % 2 else '-'}delta"
        )
        raise FlightsDidNotLand(
            f"uncertainties: the flight with {label} did not land; the corridor compares landings", first
        )
    t_end = float(first.summaries[0, cs.S_END_T])
    if t_end / output_dt > MAX_GRID_POINTS:
        raise ValueError(f"output_dt: {output_dt!r} s makes more than {MAX_GRID_POINTS} samples")
    t_grid = np.append(np.arange(0.0, t_end, output_dt), t_end)
    batch = simulate_many(
        ring, launch, aero, env, method, values=values, trajectories=True, t_grid=t_grid,
        **part_of(batch_kwargs, "trajectories"),
    )  # fmt: skip
    columns, stacked = _stacked_tables(batch)
    dev = stacked[1:] - stacked[0]
    up, down = rss_bounds(dev[0::2], dev[1::2])
    nominal_table = pd.DataFrame(
        {"t_s": batch.t_grid, **{c: stacked[0, :, j] for j, c in enumerate(columns)}}
    )
    upper = nominal_table.copy()
    lower = nominal_table.copy()
    upper[columns] = stacked[0] + up
    lower[columns] = stacked[0] - down
    for column in set(columns) & set(FLOORS):
        lower[column] = np.maximum(lower[column], FLOORS[column])

    summary = {}
    rows = []
    for output in OUTPUTS:
        col = batch.column(output)
        d = col[1:] - col[0]
        hi, lo = rss_bounds(d[0::2, None], d[1::2, None])
        bottom = max(float(col[0] - lo[0]), FLOORS.get(output, -math.inf))
        summary[output] = (float(col[0]), bottom, float(col[0] + hi[0]))
    for i, name in enumerate(names):
        row = {"parameter": name, "delta": uncertainties[name], "unit": known[name].unit}
        for output in OUTPUTS:
            col = batch.column(output)
            row[f"{output}_plus"] = float(col[1 + 2 * i] - col[0])
            row[f"{output}_minus"] = float(col[2 + 2 * i] - col[0])
        rows.append(row)
    return CorridorResult(nominal_table, upper, lower, summary, pd.DataFrame(rows), uncertainties, batch)


# --- Monte Carlo ---------------------------------------------------------------------


def draw(
    nominal: dict,
    uncertainties: dict,
    n: int,
    seed: int,
    distribution="normal",
    correlation=None,
    check=True,
    known=None,
):
    """Seeded draws of the uncertain parameters.

    Parameters
    ----------
    nominal, uncertainties : dict
        Nominal values and one-sigma (normal) or half-width (uniform) deltas.
    n, seed : int
        Number of draws and the seed of :func:`numpy.random.default_rng`.
    distribution : str or dict
        ``"normal"`` or ``"uniform"``, for all or per parameter.
    correlation : dict or ndarray, optional
        ``{("speed", "angle"): 0.3, ...}`` or a full matrix in the order of
        ``uncertainties``: the draws share a Gaussian copula (a uniform
        parameter is the normal CDF of its correlated normal, scaled).

    check : bool
        Check every draw against the parameter's domain (off for offsets).
    known : dict, optional
        The study's parameters (:func:`study_inputs`); shape parameters of
        a family of tables (``kind="aero"``) are drawn uniformly whatever
        ``distribution`` says.

    Returns
    -------
    dict
        Name -> array of ``n`` values.
    """
    from scipy.special import ndtr

    names = list(uncertainties)
    k = len(names)
    known = PARAMETERS if known is None else known
    dists = {name: distribution for name in names} if isinstance(distribution, str) else dict(distribution)
    for name in names:
        if name in known and known[name].kind == "aero":
            dists[name] = "uniform"
        if dists.get(name, "normal") not in ("normal", "uniform"):
            raise ValueError(f"distribution of {name}: {dists[name]!r}; allowed: 'normal', 'uniform'")
    matrix = np.eye(k)
    if correlation is not None:
        if isinstance(correlation, dict):
            for (a, b), rho in correlation.items():
                if a not in names or b not in names:
                    raise ValueError(f"correlation: {a!r} and {b!r} must both be uncertain parameters")
                matrix[names.index(a), names.index(b)] = matrix[names.index(b), names.index(a)] = rho
        else:
            matrix = np.asarray(correlation, dtype=float)
            if matrix.shape != (k, k):
                raise ValueError(f"correlation: shape {matrix.shape} does not match {k} uncertain parameters")
        if not np.allclose(matrix, matrix.T) or np.any(np.abs(matrix) > 1) or np.any(np.diag(matrix) != 1):
            raise ValueError(
                "correlation: must be symmetric with ones on the diagonal and entries in [-1, 1]"
            )
        try:
            chol = np.linalg.cholesky(matrix)
        except np.linalg.LinAlgError:
            raise ValueError("correlation: the matrix is not positive definite") from None
    else:
        chol = matrix
    rng = np.random.default_rng(seed)
    z = rng.standard_normal((n, k)) @ chol.T
    out = {}
    for i, name in enumerate(names):
        delta = uncertainties[name]
        if dists.get(name, "normal") == "normal":
            out[name] = nominal[name] + delta * z[:, i]
        else:
            out[name] = nominal[name] + delta * (2.0 * ndtr(z[:, i]) - 1.0)
        if check:
            if name not in known:
                raise ValueError(f"uncertainty of {name}: not a known parameter; allowed: {', '.join(known)}")
            known[name].check(out[name])
    return out


#: Confidence that a percentile's estimate is bracketed by the draws (see :func:`draws_for_percentile`).
PERCENTILE_CONFIDENCE = 0.95


def draws_for_percentile(fraction: float, confidence: float = PERCENTILE_CONFIDENCE) -> int:
    """The fewest draws for which the ``fraction`` percentile lies inside the sample with ``confidence``.

    The chance that ``n`` independent draws all fall on one side of the true ``p`` quantile is
    ``(1 - p)^n`` (p the smaller tail, ``min(fraction, 1 - fraction)``); it is below
    ``1 - confidence`` from ``n = log(1 - confidence) / log(1 - p)`` on (Wilks, *Determination of
    sample sizes for setting tolerance limits*, Ann. Math. Stat. 12, 1941: the "59 runs" for a 95 %
    bound on the 5 % tail).  With fewer draws the percentile is the sample's extreme, not an
    estimate: 59 draws for p05/p95, 18 for p16/p84, 5 for the median.
    """
    tail = min(fraction, 1.0 - fraction)
    return math.ceil(math.log(1.0 - confidence) / math.log(1.0 - tail) - 1e-9)


def landing_ellipse(x: np.ndarray, y: np.ndarray, confidence: float = 0.95) -> dict:
    """The dispersion ellipse of landing points: centre, semi-axes at ``confidence``, orientation.

    For a bivariate normal the ellipse ``d^T C^-1 d = chi2_2(confidence)``
    holds that share of the points; semi-axes ``sqrt(chi2 * eigenvalues of C)``.  A region
    holding ``confidence`` of the flights needs as many draws as its tail's percentile
    (:func:`draws_for_percentile` of ``1 - confidence``: 59 for 95 %); with fewer the semi-axes
    and the angle are None and ``draws_needed`` says how many.
    """
    from scipy.stats import chi2

    needed = draws_for_percentile(1.0 - confidence)
    if np.size(x) < needed:
        return {
            "center_x_m": float(np.mean(x)),
            "center_y_m": float(np.mean(y)),
            "semi_major_m": None,
            "semi_minor_m": None,
            "angle_deg": None,
            "confidence": confidence,
            "draws_needed": needed,
        }
    cov = np.cov(np.vstack([x, y]))
    values, vectors = np.linalg.eigh(cov)
    scale = chi2.ppf(confidence, 2)
    major = vectors[:, 1]
    return {
        "center_x_m": float(np.mean(x)),
        "center_y_m": float(np.mean(y)),
        "semi_major_m": float(math.sqrt(max(values[1], 0.0) * scale)),
        "semi_minor_m": float(math.sqrt(max(values[0], 0.0) * scale)),
        "angle_deg": float(math.degrees(math.atan2(major[1], major[0])) % 180.0),
        "confidence": confidence,
        "draws_needed": needed,
    }


def statistics(values: np.ndarray, confidence: float = 0.95) -> dict:
    """Mean and standard deviation with confidence intervals, and percentiles.

    Mean: Student's t interval; standard deviation: chi-square interval
    (normal theory); percentiles 5, 16, 50, 84, 95, each None below the draws it needs
    (:func:`draws_for_percentile`: 59, 18, 5; ``n`` is the number of draws).
    """
    from scipy.stats import chi2, t

    values = np.asarray(values, dtype=float)
    n = values.size
    mean = float(np.mean(values))
    std = float(np.std(values, ddof=1)) if n > 1 else 0.0
    alpha = 1.0 - confidence
    half = float(t.ppf(1 - alpha / 2, n - 1) * std / math.sqrt(n)) if n > 1 else math.inf
    if n > 1:
        std_lo = math.sqrt((n - 1) * std**2 / chi2.ppf(1 - alpha / 2, n - 1))
        std_hi = math.sqrt((n - 1) * std**2 / chi2.ppf(alpha / 2, n - 1))
    else:
        std_lo = std_hi = math.inf
    fractions = (0.05, 0.1587, 0.5, 0.8413, 0.95)
    pct = np.percentile(values, [100 * f for f in fractions])
    shown = [float(v) if n >= draws_for_percentile(f) else None for v, f in zip(pct, fractions, strict=True)]
    return {
        "n": n,
        "mean": mean,
        "mean_ci": (mean - half, mean + half),
        "std": std,
        "std_ci": (std_lo, std_hi),
        "p05": shown[0],
        "p16": shown[1],
        "median": shown[2],
        "p84": shown[3],
        "p95": shown[4],
    }


@dataclasses.dataclass
class MonteCarloResult:
    """Monte Carlo flights of one launch.

    Attributes
    ----------
    samples : pandas.DataFrame
        One row per flight: the drawn parameters and the summary.
    stats : dict
        Output -> :func:`statistics`.
    ellipse : dict
        :func:`landing_ellipse` of the landing points.
    bands : pandas.DataFrame or None
        Percentiles over time of the sampled quantities (columns
        ``<quantity>_p05``, ``_p50``, ``_p95``), when trajectories were asked for.
    n, seed : int
    uncertainties : dict
    batch : BatchResult
    """

    samples: object
    stats: dict
    ellipse: dict
    bands: object
    n: int
    seed: int
    uncertainties: dict
    batch: BatchResult

    def to_dict(self) -> dict:
        """JSON-ready: ``n``, ``seed``, ``distance_mean_m``, ``distance_std_m``, ``landing_ellipse``, ..."""
        out = {"n": self.n, "seed": self.seed}
        for output, s in self.stats.items():
            stem, unit = output.rsplit("_", 1)
            out[f"{stem}_mean_{unit}"] = s["mean"]
            out[f"{stem}_std_{unit}"] = s["std"]
            out[f"{stem}_mean_ci_{unit}"] = list(s["mean_ci"])
            out[f"{stem}_p05_{unit}"] = s["p05"]
            out[f"{stem}_p95_{unit}"] = s["p95"]
        out["landing_ellipse"] = self.ellipse
        out["landed"] = int(self.batch.landed.sum())
        out["uncertainties"] = dict(self.uncertainties)
        return out


#: Quantities whose percentile bands Monte Carlo gives over time.
BAND_COLUMNS = ("x_m", "y_m", "z_m", "speed_m_s", "aoa_deg", "spin_hz")


def monte_carlo(
    ring="xzylo-painted",
    launch=None,
    aero="k-omega-sst",
    env=None,
    method: str = "rk45",
    *,
    n: int = 1000,
    seed: int = 0,
    uncertainties: dict | None = None,
    distribution="normal",
    correlation=None,
    bands: bool = False,
    output_dt: float = 0.02,
    confidence: float = 0.95,
    **batch_kwargs,
) -> MonteCarloResult:
    """Monte Carlo around one launch: seeded, reproducible, on any scheduler.

    Parameters
    ----------
    n, seed : int
        Number of flights and the seed; the same seed gives the same numbers
        locally and on a cluster (the draws are made here, before chunking).
    uncertainties, distribution, correlation
        See :func:`draw`; default the paper's uncertainties.
    bands : bool
        Percentile bands over time (5, 50, 95 %) of :data:`BAND_COLUMNS`; they need
        :func:`draws_for_percentile` of 5 % (59) draws, and fewer are refused.
    confidence : float
        Of the confidence intervals and the landing ellipse.
    **batch_kwargs
        Passed to :func:`~ringwing.analysis.batch.simulate_many` (``client``,
        ``scheduler``, ``checkpoint``, ``progress``, ``chunk_size``...).

    Examples
    --------
    >>> import ringwing as rw
    >>> from ringwing import analysis
    >>> launch = rw.Launch(speed=15.94, angle_deg=11.77, spin_hz=18.5, height=1.4)
    >>> mc = analysis.monte_carlo("xzylo-painted", launch, n=200, seed=1)
    >>> len(mc.samples), round(mc.stats["distance_m"]["mean"], 1)  # flights, mean distance (m)
    (200, 41.1)
    """
    # a Scenario in place of ring, launch, aero, env, method and the integration settings
    ring, launch, aero, env, method, batch_kwargs = study_arguments(
        ring, launch, aero, env, method, batch_kwargs
    )
    import pandas as pd

    if isinstance(n, bool) or not isinstance(n, int) or not 2 <= n <= MAX_FLIGHTS:
        raise InputError(
            "n", f"{n!r} is not allowed; Monte Carlo needs a whole number from 2 to {MAX_FLIGHTS}"
        )
    _check_output_dt(output_dt)
    if isinstance(seed, bool) or not isinstance(seed, int) or seed < 0:
        raise InputError("seed", f"{seed!r} is not allowed; it must be a whole number >= 0")
    if isinstance(confidence, bool) or not isinstance(confidence, int | float) or not 0 < confidence < 1:
        raise ValueError(
            f"confidence: {confidence!r} is not allowed; it must be a number in (0, 1), e.g. 0.95"
        )
    if bands and n < draws_for_percentile(0.05):
        raise InputError(
            "n",
            f"{n} draws are too few for bands: the 5 % and 95 % percentiles over time need at least "
            f"{draws_for_percentile(0.05)} (with fewer they are the sample's extremes, Wilks 1941); "
            "draw more, or leave the bands out",
            value=n,
            allowed=f"a whole number >= {draws_for_percentile(0.05)} with bands",
        )
    nominal, uncertainties, known = study_inputs(ring, launch, aero, env, uncertainties)
    dists = {k: distribution for k in uncertainties} if isinstance(distribution, str) else dict(distribution)
    for name, delta in list(uncertainties.items()):
        sigmas = NORMAL_SIGMAS if dists.get(name, "normal") == "normal" else 1.0
        check_uncertainties(nominal, {name: delta}, sigmas=sigmas, known=known)
    values = draw(nominal, uncertainties, n, seed, distribution, correlation, known=known)
    gusts = None if env is None else env.wind.gusts
    if gusts is not None and "gust_seed" not in values:
        # each flight meets gusts of its own: the field's seed, then the next ones (docs/studies.md)
        values["gust_seed"] = gusts.seed + np.arange(n, dtype=float)
    if bands:
        probe = simulate_many(
            ring,
            launch,
            aero,
            env,
            method,
            values={},
            **{**part_of(batch_kwargs, "probe"), "progress": False},
        )
        t_end = 1.5 * float(probe.summaries[0, cs.S_END_T])
        t_grid = np.append(np.arange(0.0, t_end, output_dt), t_end)
        batch = simulate_many(
            ring,
            launch,
            aero,
            env,
            method,
            values=values,
            trajectories=list(BAND_COLUMNS),
            t_grid=t_grid,
            **part_of(batch_kwargs, "flights"),
        )
    else:
        batch = simulate_many(ring, launch, aero, env, method, values=values, **batch_kwargs)
    landed = batch.landed
    if landed.sum() < 2:
        raise FlightsDidNotLand(
            f"n: only {int(landed.sum())} of {n} flights landed; statistics need at least 2", batch
        )
    stats = {output: statistics(batch.column(output)[landed], confidence) for output in OUTPUTS}
    for output in set(OUTPUTS) & set(FLOORS):  # the mean of a quantity >= 0 is >= 0: so is its interval
        low, high = stats[output]["mean_ci"]
        stats[output]["mean_ci"] = (max(low, FLOORS[output]), high)
    ellipse = landing_ellipse(
        batch.column("landing_x_m")[landed], batch.column("landing_y_m")[landed], confidence
    )
    band_table = None
    if bands:
        band_table = pd.DataFrame({"t_s": batch.t_grid})
        for column in BAND_COLUMNS:
            stacked = batch.sampled(column)
            for pct in (5, 50, 95):
                band_table[f"{column}_p{pct:02d}"] = np.percentile(stacked, pct, axis=0)
    return MonteCarloResult(batch.table(), stats, ellipse, band_table, n, seed, uncertainties, batch)


def compare(corridor_result: CorridorResult, mc: MonteCarloResult):
    """The corridor (a linearisation) beside Monte Carlo's one-sigma interval (16-84 %).

    Returns
    -------
    pandas.DataFrame
        Per output: nominal, corridor lower/upper, Monte Carlo p16/median/p84
        and the ratio of the corridor's width to Monte Carlo's.
    """
    import pandas as pd

    rows = []
    for output in OUTPUTS:
        value, lo, hi = corridor_result.summary[output]
        s = mc.stats[output]
        width = s["p84"] - s["p16"] if s["p16"] is not None else math.nan  # too few draws: no width
        rows.append(
            {
                "output": output,
                "nominal": value,
                "corridor_lo": lo,
                "corridor_hi": hi,
                "mc_p16": s["p16"],
                "mc_median": s["median"],
                "mc_p84": s["p84"],
                "width_ratio": (hi - lo) / width
                if width > 0
                else (math.nan if math.isnan(width) else math.inf),
            }
        )
    return pd.DataFrame(rows)


__all__ = [
    "OPEN_ISSUES_TERM",
    "SCALE_PARAMETERS",
    "TABLE_TERM",
    "CorridorResult",
    "MonteCarloResult",
    "check_uncertainties",
    "compare",
    "corridor",
    "draw",
    "landing_ellipse",
    "monte_carlo",
    "rss_bounds",
    "statistics",
]
