"""Predictive distributions of a launch's distance and time aloft, fitted on measured launches.

A prediction of launch *i* is Gaussian, centred on the model flown with the calibrated scales at
the measured launch values, with the variance of five independent terms (first-order propagation,
each term's derivatives taken by finite differences in one batch of flights):

* ``measurement``: the measured value's own sigma (tab:LaunchComparisonStats,
  tab:AoAComparisonStats); zero for a launch given by its values, whose flight is predicted, not a
  measurement of it;
* ``launch``: the launch values' uncertainties (speed, angle, spin, height), as in
  :func:`.calibration.effective_sigmas`;
* ``table``: the family of tables (:class:`ringwing.aero.family.TableFamily`): every shape
  parameter of the study term ``table`` uniform over its admissible range, as Monte Carlo draws
  members (:data:`ringwing.analysis.uncertainty.TABLE_TERM`), variance ``(f(high) - f(low))^2 /
  12`` each.  The family's open-issue dimensions (``reynolds_share``, ``spin_scale``,
  :data:`ringwing.analysis.uncertainty.OPEN_ISSUES_TERM`) are not carried: their effect is
  one-sided (both ends of ``reynolds_share`` are one member), which a first-order Gaussian cannot
  hold (issue 19 leaves this open);
* ``calibration``: the fitted scales' full covariance, ``J C J^T``;
* ``discrepancy``: what the training residuals show beyond the terms above, a relative sigma
  ``tau`` per quantity (distance, time aloft) from the Paule-Mandel moment equation
  ``sum_j r_j^2 / (v_j + tau^2 f_j^2) = n - p/2`` (Paule and Mandel, J. Res. NBS 87 (1982) 377;
  the random-effects estimator of interlaboratory consensus values), ``tau = 0`` when the residuals
  need none.  The ``p`` fitted scales are shared by the two quantities, so each quantity's degrees
  of freedom are ``n - p/2``.

The first-order Gaussian matches 2000 Monte Carlo draws of the same terms to 0.2 m and 10 ms in
its 68 % and 95 % bounds (launch 2 held out; ``docs/reliability.py``).

The fit (:func:`fit`) is weighted least squares with these variances (the discrepancy included;
the calibration term is the fit's own result, not a weight), so its covariance needs no Birge
widening: ``tau`` is re-estimated at each pass
(:data:`FIT_PASSES`) and once more at the result.  Which scales are fitted is chosen from
:data:`CANDIDATES` by AICc (Hurvich and Tsai, Biometrika 76 (1989) 297) of the Gaussian likelihood
of the training data, every candidate with its own ``tau``: the training launches alone decide.
:func:`cross_validate` (:mod:`.crossval`) repeats all of it with each launch held out.
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass, field
from functools import partial

import numpy as np

from ..validity import ValidityWarning
from .calibration import LAUNCH_TERMS, PROPAGATION_STEP, QUANTITIES, LaunchTableProblem, launch_values
from .fit import FitParameter, solve

#: The table whose scales are fitted (the lead may switch the default; every function takes it).
BASE_MODEL = "k-omega-sst@2"
#: The candidate sets of fitted scale factors; AICc on the training launches picks one.
CANDIDATES = ((), ("cd",), ("cl",), ("cl", "cd"))
#: The scales a candidate may fit (the lift and drag of the table, as the calibration does).
SCALES = ("cl", "cd")
#: Fewest training launches: AICc needs n - k - 1 > 0 with 2 data per launch and k = 2 + 2.
MIN_TRAIN = 3
#: Least-squares passes, each with the variances (and tau) at the previous pass's result.
FIT_PASSES = 2
#: Relative step of the scales' finite differences (the calibration term's Jacobian).
SCALE_STEP = 1e-4
#: The central intervals reported: name -> probability content.
LEVELS = {"68": 0.682689492137086, "95": 0.95}
#: The variance terms of a prediction, in the order they are reported.
TERMS = ("measurement", "launch", "table", "calibration", "discrepancy")


@dataclass(frozen=True)
class _Setup:
    """The resolved model and the flight function every evaluation uses."""

    base_model: str
    ring: str
    simulate: object
    family: dict  # shape parameter name -> Parameter (low, high, nominal)


def _setup(base_model: str, ring: str) -> _Setup:
    from ..analysis.batch import simulate_many
    from ..analysis.parameters import aero_parameters
    from ..flight import resolve_aero, resolve_ring
    from ..launch import Launch

    model = resolve_aero(base_model, resolve_ring(ring)[0])
    nominal = Launch(speed=15.0, angle_deg=10.0, spin_hz=20.0, height=1.4)  # every value is given per flight
    flights = partial(simulate_many, ring, nominal, model, invalid="nan")

    def simulate(**kwargs):
        # the propagation's steps of 0.1 sigma pass the table's spin limit (63 Hz) for launch 4 at
        # 63 Hz; the predicted launch's own validity is warned of by predict_launch.predict
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", ValidityWarning)
            return flights(**kwargs)

    # the shape parameters of the study term `table`; not the family's open-issue dimensions (the
    # Reynolds number and the spin corrections' scale): their two ends are one member, whose
    # effect is one-sided, so the first-order variance (f(high) - f(low))^2 / 12 would be 0 while
    # a Monte Carlo of the same terms shifts the prediction by about 0.8 m (launch 2, 2000 draws)
    open_issues = set(getattr(getattr(model, "family", None), "open_issue_parameters", ()))
    family = {name: p for name, p in aero_parameters(model).items() if name not in open_issues}
    return _Setup(base_model, ring, simulate, family)


def _one_ring(launches) -> str:
    rings = {m.ring for m in launches}
    if len(rings) != 1:
        raise ValueError(f"launches: one ring for all launches is required, found {sorted(rings)}")
    return rings.pop()


@dataclass(frozen=True)
class Terms:
    """Prediction and variance terms of launches at given scales (arrays of shape (n, 2))."""

    prediction: np.ndarray
    measurement: np.ndarray
    launch: np.ndarray
    table: np.ndarray
    jacobian: np.ndarray  # (n, 2, p): d prediction / d scale
    n_flights: int

    def known(self, covariance=None) -> np.ndarray:
        """The variance of every term but the discrepancy (the calibration's with ``covariance``)."""
        out = self.measurement + self.launch + self.table
        if covariance is not None and self.jacobian.shape[2]:
            out = out + np.einsum("nqi,ij,nqj->nq", self.jacobian, covariance, self.jacobian)
        return out


def variance_terms(setup: _Setup, launches, scales: dict) -> Terms:
    """Fly the launches at ``scales`` with every step the variance terms need, in one batch."""
    n, names = len(launches), list(scales)
    blocks = [("nominal", None, None)]
    blocks += [("launch", name, None) for name in LAUNCH_TERMS]
    blocks += [("table", name, end) for name in setup.family for end in ("low", "high")]
    blocks += [("scale", name, None) for name in names]
    values = launch_values(launches, len(blocks))
    values.update({k: np.full(n * len(blocks), float(v)) for k, v in scales.items()})
    for name, p in setup.family.items():
        values[name] = np.full(n * len(blocks), float(p.nominal))
    for b, (kind, name, end) in enumerate(blocks):
        part = slice(b * n, (b + 1) * n)
        if kind == "launch":
            sigma = LAUNCH_TERMS[name][1]
            values[name][part] += PROPAGATION_STEP * np.array([getattr(m, sigma) for m in launches])
        elif kind == "table":
            values[name][part] = getattr(setup.family[name], end)
        elif kind == "scale":
            values[name][part] *= 1.0 + SCALE_STEP
    batch = setup.simulate(values=values)
    pred = np.stack([batch.column(q) for q in QUANTITIES], axis=1).reshape(len(blocks), n, 2)
    if not np.all(np.isfinite(pred)):
        bad = int(np.argwhere(~np.isfinite(pred))[0][1])
        reason = next(iter(batch.refused.values()), "it did not land")
        raise ValueError(
            f"launch {launches[bad].id}: the model refused a flight of its prediction ({reason})"
        )
    kinds = np.array([kind for kind, _, _ in blocks])
    launch_var = (((pred[kinds == "launch"] - pred[0]) / PROPAGATION_STEP) ** 2).sum(axis=0)
    ends = pred[kinds == "table"].reshape(len(setup.family), 2, n, 2)
    table_var = ((ends[:, 1] - ends[:, 0]) ** 2 / 12.0).sum(axis=0)
    steps = np.array([scales[name] * SCALE_STEP for name in names]).reshape(-1, 1, 1)
    jac = np.moveaxis((pred[kinds == "scale"] - pred[0]) / steps, 0, -1) if names else np.zeros((n, 2, 0))
    measured = np.array([[getattr(m, QUANTITIES[q][1]) for q in QUANTITIES] for m in launches])
    return Terms(pred[0], measured**2, launch_var, table_var, jac, n * len(blocks))


def discrepancy(residuals: np.ndarray, variance: np.ndarray, prediction: np.ndarray, dof: float) -> float:
    """The relative discrepancy sigma ``tau`` of one quantity (Paule-Mandel, module docstring).

    ``residuals``, ``variance`` (the known terms) and ``prediction`` are 1-D over the launches.
    """
    from scipy.optimize import brentq

    if dof <= 0:
        raise ValueError(
            f"dof: {dof:g} degrees of freedom; more training launches than half the scales needed"
        )

    def excess(tau):
        return float(np.sum(residuals**2 / (variance + (tau * prediction) ** 2))) - dof

    if excess(0.0) <= 0.0:
        return 0.0
    upper = math.sqrt(float(np.sum((residuals / prediction) ** 2)) / dof)  # excess(upper) <= 0
    return float(brentq(excess, 0.0, upper, xtol=1e-12))


@dataclass(frozen=True)
class CandidateFit:
    """One candidate set of fitted scales on the training launches.

    Attributes
    ----------
    names : tuple of str
        The fitted scales (empty: the table as is).
    scales : dict
        Their values at the fit.
    covariance : ndarray, shape (p, p)
        Their covariance (the fit's weights include the discrepancy; no Birge widening).
    tau : ndarray, shape (2,)
        Relative discrepancy sigma of distance and time aloft.
    chi2, aicc : float
        Weighted residual sum and AICc of the training data (variances with tau).
    n_data : int
    converged : bool
    n_flights : int
    """

    names: tuple
    scales: dict
    covariance: np.ndarray
    tau: np.ndarray
    chi2: float
    aicc: float
    n_data: int
    converged: bool
    n_flights: int


def _taus(terms: Terms, measured: np.ndarray, p: int) -> np.ndarray:
    dof = measured.shape[0] - p / 2.0
    known = terms.known()
    return np.array(
        [
            discrepancy(measured[:, q] - terms.prediction[:, q], known[:, q], terms.prediction[:, q], dof)
            for q in range(2)
        ]
    )


def fit_candidate(setup: _Setup, train, names=()) -> CandidateFit:
    """Fit the scales ``names`` on ``train`` with the predictive weights (module docstring)."""
    names = tuple(names)
    measured = np.array([[getattr(m, QUANTITIES[q][0]) for q in QUANTITIES] for m in train])
    scales = {name: 1.0 for name in names}
    covariance, converged, flights = np.zeros((0, 0)), True, 0
    for _ in range(FIT_PASSES if names else 0):
        terms = variance_terms(setup, train, scales)
        tau = _taus(terms, measured, len(names))
        sigma = np.sqrt(terms.known() + (tau * terms.prediction) ** 2)
        specs = [FitParameter(name, scales[name]) for name in names]  # from the previous pass
        result = solve(LaunchTableProblem(train, sigma, specs), setup.simulate)
        scales = {name: float(result.values[name]) for name in names}
        covariance = np.asarray(result.covariance, dtype=float)
        converged = converged and result.converged
        flights += terms.n_flights + result.n_flights
    terms = variance_terms(setup, train, scales)
    tau = _taus(terms, measured, len(names))
    variance = terms.known() + (tau * terms.prediction) ** 2
    r2 = (measured - terms.prediction) ** 2 / variance
    n, k = measured.size, len(names) + 2  # the scales and the two taus
    nll2 = float(np.sum(r2 + np.log(2.0 * math.pi * variance)))
    aicc = nll2 + 2 * k + 2 * k * (k + 1) / (n - k - 1)
    return CandidateFit(
        names, scales, covariance, tau, float(r2.sum()), aicc, n, converged, flights + terms.n_flights
    )


@dataclass(frozen=True)
class PredictiveModel:
    """The chosen calibration of a set of training launches, and every candidate it was chosen from.

    Attributes
    ----------
    base_model : str
    train : tuple of str
        Ids of the training launches.
    chosen : CandidateFit
        The candidate with the smallest AICc.
    candidates : list of CandidateFit
        Every candidate, in the order of :data:`CANDIDATES`.
    """

    base_model: str
    train: tuple
    chosen: CandidateFit
    candidates: list = field(default_factory=list)

    def candidate(self, names=()) -> CandidateFit:
        """The candidate that fitted ``names`` (``()``: the uncalibrated table)."""
        for c in self.candidates:
            if c.names == tuple(names):
                return c
        raise ValueError(
            f"names: {tuple(names)!r} was not a candidate; candidates: {[c.names for c in self.candidates]}"
        )


def fit(train, base_model: str = BASE_MODEL, candidates=CANDIDATES) -> PredictiveModel:
    """Fit every candidate on the measured launches ``train`` and choose one by AICc.

    Parameters
    ----------
    train : list of MeasuredLaunch
        The training launches (one ring).
    base_model : str
        The table whose lift and drag scales are fitted (default :data:`BASE_MODEL`).
    candidates : sequence of tuple of str
        The sets of scales to choose from (default :data:`CANDIDATES`).

    Returns
    -------
    PredictiveModel
    """
    train = list(train)
    candidates = [tuple(c) for c in candidates]
    if len(train) < MIN_TRAIN:
        raise ValueError(
            f"train: {len(train)} launches given; at least {MIN_TRAIN} are needed (two scales and the two "
            "discrepancy sigmas from the distances and times of the training launches)"
        )
    if not candidates:
        raise ValueError("candidates: none given; at least one set of scales (() for the table as is)")
    unknown = sorted({name for c in candidates for name in c} - set(SCALES))
    if unknown:
        raise ValueError(f"candidates: {', '.join(unknown)} not allowed; the scales are {', '.join(SCALES)}")
    setup = _setup(base_model, _one_ring(train))
    fits = [fit_candidate(setup, train, names) for names in candidates]
    converged = [c for c in fits if c.converged]  # a fit that did not converge is never chosen
    if not converged:
        raise ValueError(f"train: no candidate fit converged on {', '.join(m.id for m in train)}")
    chosen = min(converged, key=lambda c: c.aicc)
    return PredictiveModel(base_model, tuple(m.id for m in train), chosen, fits)


@dataclass(frozen=True)
class Prediction:
    """The predictive distribution of one launch's distance (m) and time aloft (s).

    Attributes
    ----------
    launch : str
        Its id (or ``"launch values"``).
    mean : ndarray, shape (2,)
        Distance (m) and time aloft (s) of the model at the launch values.
    variances : dict
        Term (:data:`TERMS`) -> ndarray (2,), m^2 and s^2.
    measured : ndarray or None
        The measured distance (m) and time aloft (s), if it is a measured launch.
    scales : dict
        The scales flown; ``train`` the training launches' ids.
    """

    launch: str
    mean: np.ndarray
    variances: dict
    measured: np.ndarray | None
    scales: dict
    train: tuple

    @property
    def sigma(self) -> np.ndarray:
        """Total predictive sigma of distance (m) and time aloft (s)."""
        return np.sqrt(sum(self.variances.values()))

    def interval(self, level: str) -> np.ndarray:
        """The central interval of :data:`LEVELS` ``level`` ('68', '95'): shape (2, 2), rows low, high."""
        from scipy.stats import norm

        if level not in LEVELS:
            raise ValueError(f"level: {level!r} is not allowed; one of {', '.join(LEVELS)}")
        half = norm.ppf(0.5 + LEVELS[level] / 2.0) * self.sigma
        return np.stack([self.mean - half, self.mean + half])

    def z(self) -> np.ndarray:
        """(measured - mean) / sigma per quantity (NaN without a measurement)."""
        if self.measured is None:
            return np.full(2, np.nan)
        return (self.measured - self.mean) / self.sigma


def predict_launches(model: PredictiveModel, launches, names=None, measured: bool = True) -> list[Prediction]:
    """The :class:`Prediction` of each of ``launches`` with ``model``'s chosen (or ``names``) scales.

    ``measured=False`` leaves out the measurement term (a flight predicted from its launch values).
    """
    candidate = model.chosen if names is None else model.candidate(names)
    setup = _setup(model.base_model, _one_ring(launches))
    terms = variance_terms(setup, list(launches), candidate.scales)
    cov = candidate.covariance if candidate.names else None
    calib = terms.known(cov) - terms.known()
    out = []
    for i, m in enumerate(launches):
        variances = {
            "measurement": terms.measurement[i] if measured else np.zeros(2),
            "launch": terms.launch[i],
            "table": terms.table[i],
            "calibration": calib[i],
            "discrepancy": (candidate.tau * terms.prediction[i]) ** 2,
        }
        value = np.array([getattr(m, QUANTITIES[q][0]) for q in QUANTITIES]) if measured else None
        out.append(
            Prediction(m.id, terms.prediction[i], variances, value, dict(candidate.scales), model.train)
        )
    return out
