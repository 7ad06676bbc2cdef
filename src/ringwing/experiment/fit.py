"""Maximum-likelihood fits of the model to measurements: weighted least squares on the batch engine.

With Gaussian measurement errors of known one-sigma widths, the likelihood is largest where
chi^2 = sum_i ((model_i - measured_i) / sigma_i)^2 is smallest (plus, for a parameter with a
Gaussian prior of width s around c, the term ((p - c) / s)^2).  :func:`solve` minimises it with
``scipy.optimize.least_squares`` (trust-region reflective, bounded; lmfit and iminuit would do as
well but are not dependencies of ringwing).  A *problem* says which flights a set of parameter
values needs and how their results become weighted residuals: :mod:`.trajectory_fit` (observed
throws, the error model of eq:ErrorPosition) and :mod:`.calibration` (the paper's launch tables).

Every evaluation is one batch of :func:`ringwing.analysis.simulate_many` (``invalid="nan"``: a
trial point outside the domain gives NaN residuals and the optimizer shrinks its step instead of
the fit ending).  The Jacobian is a forward difference, all its columns flown in one batch with
the point itself (the issue measured the columns smooth to about 1e-6 for relative steps from
1e-9 to 1e-5; :data:`DIFF_STEP` is in the middle).

The result (:class:`FitResult`, after lmfit and iminuit) holds the estimates, the covariance
(J^T J)^-1 of the weighted residuals at the optimum, the correlations, chi^2, the number of
model evaluations, and a printable report; it is ``converged`` only when the optimizer met its
tolerance and the covariance exists (a singular J^T J: the data do not determine every
parameter).  A parameter at its bound is named; its uncertainty there is not a Gaussian one.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ..errors import NotConverged
from ..parameters import PARAMETERS

#: Relative forward-difference step of the Jacobian (times max(|value|, typical scale)).
DIFF_STEP = 1e-6
#: Most residual evaluations the optimizer may make (a 6-parameter fit needs 10-30).
MAX_NFEV = 200
#: Tolerances of ``least_squares`` on the relative change of chi^2 and of the parameters, and on
#: the gradient.  The flights are integrated to rtol 1e-6, so tighter ones chase round-off.
FTOL = XTOL = GTOL = 1e-8
#: Smallest singular value of the weighted Jacobian, relative to the largest, for a covariance.
RANK_RTOL = 1e-10
#: |correlation| above which two parameters are reported as hard to tell apart.
CORRELATION_WARN = 0.9

#: Typical scales of the parameters (finite-difference steps) and default bounds of a fit, by
#: name: the registry's ``fit_step`` and ``fit_bounds`` (:mod:`ringwing.parameters`); other
#: parameters take their domain.  The scale factors stop where :mod:`ringwing.validity` refuses
#: them; ``t0`` is a release-time offset of a throw (s), the launch on the observation's clock.
TYPICAL = {
    **{name: p.fit_step for name, p in PARAMETERS.items() if p.fit_step is not None},
    "t0": 0.01,
}
DEFAULT_BOUNDS = {
    **{name: p.fit_bounds for name, p in PARAMETERS.items() if p.fit_bounds is not None},
    "t0": (-0.5, 0.5),
}
#: The release-time offset: not a flight parameter, it shifts a throw's sampling times.
TIME_OFFSET = "t0"


@dataclass
class FitParameter:
    """One parameter of a fit: start value, bounds, fixed or free, and an optional Gaussian prior.

    Attributes
    ----------
    name : str
        A parameter of :data:`ringwing.analysis.parameters.PARAMETERS` (``"speed"``, ``"angle"``,
        ``"cd"``...), a family parameter of the aerodynamic model (``"drag_exponent"``), or
        ``"t0"``; in a fit of several throws, ``"<throw>.<name>"`` is that throw's own parameter and
        a bare name is shared by all.
    value : float
        Start value (the fixed value when ``fixed``), in the parameter's unit.
    low, high : float, optional
        Bounds, in the parameter's unit (default :data:`DEFAULT_BOUNDS`, else its domain).
    fixed : bool
        Held at ``value``.
    prior : float, optional
        Centre of a Gaussian prior, in the parameter's unit (default ``value``) when ``prior_sigma`` is given.
    prior_sigma : float, optional
        Width of the prior, in the parameter's unit (a measured launch value and its
        uncertainty, for instance).
    """

    name: str
    value: float
    low: float | None = None
    high: float | None = None
    fixed: bool = False
    prior: float | None = None
    prior_sigma: float | None = None

    def __post_init__(self):
        if not isinstance(self.name, str) or not self.name:
            raise ValueError(f"FitParameter.name: {self.name!r} is not allowed; a parameter name is required")
        for attribute in ("value", "low", "high", "prior", "prior_sigma"):
            number = getattr(self, attribute)
            if number is None and attribute != "value":
                continue
            if isinstance(number, bool) or not isinstance(number, int | float | np.floating | np.integer):
                raise ValueError(f"{self.name}: {attribute} {number!r} is not a number")
            if not math.isfinite(number):
                raise ValueError(f"{self.name}: {attribute} {number!r} is not finite")
            setattr(self, attribute, float(number))
        if self.prior_sigma is not None and self.prior_sigma <= 0:
            raise ValueError(f"{self.name}: prior_sigma {self.prior_sigma!r} must be > 0")

    @property
    def base(self) -> str:
        """The name without a throw qualifier (``"L1.speed"`` -> ``"speed"``)."""
        return self.name.rsplit(".", 1)[-1]

    def bounds(self, known: dict) -> tuple[float, float]:
        """``(low, high)``: given, else :data:`DEFAULT_BOUNDS`, else the domain of ``known[base]``."""
        low, high = DEFAULT_BOUNDS.get(self.base, (-math.inf, math.inf))
        if self.base not in DEFAULT_BOUNDS and self.base in known:
            low, high = known[self.base].low, known[self.base].high
        low = low if self.low is None else self.low
        high = high if self.high is None else self.high
        if not low < high:
            raise ValueError(f"{self.name}: the bounds [{low!r}, {high!r}] are empty")
        if not (self.fixed or low <= self.value <= high):
            raise ValueError(
                f"{self.name}: start value {self.value!r} is outside the bounds [{low!r}, {high!r}]"
            )
        return low, high


def parameter_specs(parameters) -> list[FitParameter]:
    """Parameters as :class:`FitParameter`: from a list of them, or a dict ``name -> spec``.

    A dict's spec is a :class:`FitParameter`, a start value, ``(value, low, high)``, or a dict of
    :class:`FitParameter`'s fields.
    """
    if isinstance(parameters, dict):
        out = []
        for name, spec in parameters.items():
            if isinstance(spec, FitParameter):
                out.append(spec if spec.name == name else FitParameter(**{**spec.__dict__, "name": name}))
            elif isinstance(spec, dict):
                out.append(FitParameter(name=name, **spec))
            elif isinstance(spec, tuple | list):
                if len(spec) != 3:
                    raise ValueError(f"{name}: {spec!r} is not (value, low, high)")
                out.append(FitParameter(name, spec[0], spec[1], spec[2]))
            else:
                out.append(FitParameter(name, spec))
        specs = out
    else:
        specs = list(parameters)
        for spec in specs:
            if not isinstance(spec, FitParameter):
                raise ValueError(f"parameters: {spec!r} is not a FitParameter")
    names = [s.name for s in specs]
    doubled = sorted({n for n in names if names.count(n) > 1})
    if doubled:
        raise ValueError(f"parameters: {', '.join(doubled)} given more than once")
    if not any(not s.fixed for s in specs):
        raise ValueError("parameters: every parameter is fixed; nothing to fit")
    return specs


@dataclass
class FitResult:
    """The outcome of :func:`solve`.

    Attributes
    ----------
    names : list of str
        The free parameters, in the order of the matrices.
    values : dict
        Every parameter (free and fixed) at the estimate.
    errors : dict
        One-sigma uncertainty of each free parameter (sqrt of the covariance's diagonal; NaN
        without a covariance).
    covariance, correlation : ndarray, shape (p, p)
        Of the free parameters (NaN when J^T J is singular).
    chi2 : float
        Sum of squared weighted residuals (priors included; dimensionless).
    n_data : int
        Residuals (measurements and priors); ``dof = n_data - p``.
    nfev, njev : int
        Residual and Jacobian evaluations of the optimizer.
    n_flights : int
        Flights flown (model evaluations), over ``n_batches`` batches.
    converged : bool
        The optimizer met a tolerance and the covariance exists.
    message : str
        Why it stopped (and what is wrong when not converged).
    at_bounds : list of str
        Free parameters at a bound.
    residuals : ndarray
        Weighted residuals at the estimate (each over its sigma: dimensionless).
    start : dict
        The start values of the free parameters.
    seconds : float
        Wall time of the fit.
    """

    names: list
    values: dict
    errors: dict
    covariance: np.ndarray
    correlation: np.ndarray
    chi2: float
    n_data: int
    nfev: int
    njev: int
    n_flights: int
    n_batches: int
    converged: bool
    message: str
    at_bounds: list
    residuals: np.ndarray
    start: dict
    seconds: float
    problem: object = field(default=None, repr=False)

    @property
    def dof(self) -> int:
        """Degrees of freedom: residuals minus free parameters."""
        return self.n_data - len(self.names)

    @property
    def reduced_chi2(self) -> float:
        """chi^2 per degree of freedom (NaN without one)."""
        return self.chi2 / self.dof if self.dof > 0 else math.nan

    @property
    def birge_ratio(self) -> float:
        """max(1, sqrt(chi^2 / dof)): the factor by which a poor fit's uncertainties are widened."""
        return max(1.0, math.sqrt(self.reduced_chi2)) if self.dof > 0 else math.nan

    def scaled_errors(self) -> dict:
        """The errors times :attr:`birge_ratio` (for a model that does not describe the data to within
        their uncertainties, as in the calibration on the paper's launch tables)."""
        return {name: value * self.birge_ratio for name, value in self.errors.items()}

    def correlated_pairs(self, threshold: float = CORRELATION_WARN) -> list[tuple[str, str, float]]:
        """Pairs of free parameters with |correlation| > ``threshold``, strongest first."""
        pairs = []
        for i, a in enumerate(self.names):
            for j in range(i + 1, len(self.names)):
                rho = float(self.correlation[i, j])
                if math.isfinite(rho) and abs(rho) > threshold:
                    pairs.append((a, self.names[j], rho))
        return sorted(pairs, key=lambda p: -abs(p[2]))

    def require_converged(self) -> FitResult:
        """This result, or a :class:`~ringwing.errors.NotConverged` (a RuntimeError) saying why not."""
        if not self.converged:
            raise NotConverged(f"fit: not converged: {self.message}")
        return self

    def report(self) -> str:
        """A printable report: status, estimates with uncertainties, correlations, chi^2, cost."""
        state = "converged" if self.converged else "NOT CONVERGED"
        lines = [f"fit {state}: {self.message}"]
        lines.append(
            f"chi2 = {self.chi2:.4g} for {self.n_data} residuals and {len(self.names)} free parameters "
            f"(chi2/dof = {self.reduced_chi2:.3g}); {self.nfev} evaluations, {self.njev} Jacobians, "
            f"{self.n_flights} flights in {self.n_batches} batches, {self.seconds:.2f} s"
        )
        width = max(len(n) for n in self.values)
        lines.append(f"{'parameter':{width}s}  {'estimate':>12s}  {'sigma':>10s}  {'start':>10s}")
        for name, value in self.values.items():
            if name in self.errors:
                flag = "  at bound" if name in self.at_bounds else ""
                lines.append(
                    f"{name:{width}s}  {value:12.6g}  {self.errors[name]:10.3g}  "
                    f"{self.start[name]:10.4g}{flag}"
                )
            else:
                lines.append(f"{name:{width}s}  {value:12.6g}  {'fixed':>10s}")
        pairs = self.correlated_pairs()
        if pairs:
            lines.append(
                "strongly correlated (hard to tell apart from these data): "
                + ", ".join(f"{a}/{b} {rho:+.3f}" for a, b, rho in pairs)
            )
        return "\n".join(lines)

    def to_dict(self) -> dict:
        """JSON-ready estimates, errors, correlation and counts."""

        def number(v):
            return float(v) if math.isfinite(v) else None

        return {
            "converged": self.converged,
            "message": self.message,
            "values": {k: number(v) for k, v in self.values.items()},
            "errors": {k: number(v) for k, v in self.errors.items()},
            "correlation": [[number(v) for v in row] for row in self.correlation],
            "names": list(self.names),
            "chi2": number(self.chi2),
            "dof": self.dof,
            "nfev": self.nfev,
            "njev": self.njev,
            "n_flights": self.n_flights,
            "at_bounds": list(self.at_bounds),
            "seconds": self.seconds,
        }


class _Evaluator:
    """Weighted residuals of a problem at parameter points, each set of points one batch.

    A problem has ``specs`` (:class:`FitParameter`), ``known`` (name -> domain parameter, for the
    bounds), ``batch(points)`` (keyword arguments of :func:`~ringwing.analysis.simulate_many` for
    a (P, p) array of free-parameter points) and ``residuals(batch, P)`` (a (P, m) array, NaN for a
    refused flight).
    """

    def __init__(self, problem, simulate):
        self.problem = problem
        self.simulate = simulate
        self.free = [s for s in problem.specs if not s.fixed]
        self.bounds = np.array([s.bounds(problem.known) for s in self.free]).T
        self.typical = np.array([TYPICAL.get(s.base, 1.0) for s in self.free])
        priors = [(i, s) for i, s in enumerate(self.free) if s.prior_sigma is not None]
        self.prior_index = np.array([i for i, _ in priors], dtype=int)
        self.prior_centre = np.array([s.value if s.prior is None else s.prior for _, s in priors])
        self.prior_sigma = np.array([s.prior_sigma for _, s in priors])
        self.n_flights = 0
        self.n_batches = 0
        self.warned = []
        self._cache: dict[bytes, tuple] = {}

    def _fly(self, points: np.ndarray) -> np.ndarray:
        import warnings

        # a trial point's ValidityWarnings are kept, not shown: the estimate's are shown (solve)
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            batch = self.simulate(**self.problem.batch(points))
        self.warned = caught
        self.n_flights += batch.n
        self.n_batches += 1
        return self.problem.residuals(batch, points.shape[0])

    def _with_priors(self, x, residuals):
        if self.prior_index.size == 0:
            return residuals
        return np.concatenate([residuals, (x[self.prior_index] - self.prior_centre) / self.prior_sigma])

    def steps(self, x) -> np.ndarray:
        """Forward steps, turned backward where the forward point would pass the upper bound."""
        h = DIFF_STEP * np.maximum(np.abs(x), self.typical)
        return np.where(x + h > self.bounds[1], -h, h)

    def evaluate(self, x) -> tuple[np.ndarray, np.ndarray]:
        """Residuals and Jacobian at ``x`` from one batch (cached: least_squares asks for both)."""
        key = np.asarray(x, dtype=float).tobytes()
        if key not in self._cache:
            x = np.asarray(x, dtype=float)
            h = self.steps(x)
            points = np.vstack([x, x + np.diag(h)])
            r = self._fly(points)
            jac = (r[1:] - r[0]) / h[:, None]
            bad = ~np.all(np.isfinite(jac), axis=1) & np.all(np.isfinite(r[0]))
            if bad.any():  # a forward point refused: the backward one instead (rare, at a domain edge)
                back = np.vstack([x - np.diag(h)[bad]])
                jac[bad] = (r[0] - self._fly(back)) / h[bad, None]
            jac = jac.T
            if self.prior_index.size:
                rows = np.zeros((self.prior_index.size, x.size))
                rows[np.arange(self.prior_index.size), self.prior_index] = 1.0 / self.prior_sigma
                jac = np.vstack([jac, rows])
            # only the latest point is asked for again
            self._cache = {key: (self._with_priors(x, r[0]), jac, list(self.warned))}
        return self._cache[key][:2]

    def warnings_at(self, x) -> list:
        """The warnings the batch of ``x`` (cached) gave."""
        self.evaluate(x)
        return self._cache[np.asarray(x, dtype=float).tobytes()][2]


def _covariance(jac: np.ndarray):
    """(J^T J)^-1 by singular values, or NaN and False when a direction is not determined."""
    _, s, vt = np.linalg.svd(jac, full_matrices=False)
    p = jac.shape[1]
    if s.size < p or not np.all(np.isfinite(s)) or s[-1] <= RANK_RTOL * s[0]:
        return np.full((p, p), np.nan), False
    cov = (vt.T / s**2) @ vt
    return cov, True


def solve(problem, simulate, *, max_nfev: int = MAX_NFEV) -> FitResult:
    """Minimise the problem's chi^2 (module docstring) from its start values.

    Parameters
    ----------
    problem : object
        See :class:`_Evaluator`.
    simulate : callable
        ``simulate(**kwargs) -> BatchResult``: :func:`~ringwing.analysis.simulate_many` with the
        ring, model, air and settings bound and ``invalid="nan"``.
    max_nfev : int
        Most residual evaluations.

    Returns
    -------
    FitResult
    """
    import time
    import warnings

    from scipy.optimize import least_squares

    if isinstance(max_nfev, bool) or not isinstance(max_nfev, int) or max_nfev < 1:
        raise ValueError(f"max_nfev: {max_nfev!r} is not allowed; a whole number >= 1 is required")
    started = time.perf_counter()
    ev = _Evaluator(problem, simulate)
    x0 = np.array([s.value for s in ev.free])
    r0, _ = ev.evaluate(x0)
    if not np.all(np.isfinite(r0)):
        why = getattr(problem, "last_refusal", None) or "non-finite residuals"
        raise ValueError(f"parameters: the start values give no flight to compare ({why})")
    result = least_squares(
        lambda x: ev.evaluate(x)[0],
        x0,
        jac=lambda x: ev.evaluate(x)[1],
        bounds=ev.bounds,
        method="trf",
        x_scale="jac",
        ftol=FTOL,
        xtol=XTOL,
        gtol=GTOL,
        max_nfev=max_nfev,
    )
    residuals, jac = ev.evaluate(result.x)
    for caught in ev.warnings_at(result.x):  # the estimate's own validity warnings, once
        warnings.warn_explicit(caught.message, caught.category, caught.filename, caught.lineno)
    cov, regular = _covariance(jac)
    sigma = np.sqrt(np.diag(cov))
    with np.errstate(invalid="ignore", divide="ignore"):
        correlation = cov / np.outer(sigma, sigma)
    span = ev.bounds[1] - ev.bounds[0]
    near = 1e-6 * np.where(np.isfinite(span), span, np.maximum(np.abs(result.x), 1.0))
    at_bounds = [
        s.name
        for s, x, lo, hi, tol in zip(ev.free, result.x, *ev.bounds, near, strict=True)
        if x - lo <= tol or hi - x <= tol
    ]
    converged = bool(result.status > 0 and regular and np.all(np.isfinite(residuals)))
    message = str(result.message)
    if result.status == 0:
        message = f"stopped after {result.nfev} evaluations (max_nfev) without meeting a tolerance"
    elif not regular:
        message += "; J^T J is singular: the data do not determine every parameter (no covariance)"
    values = {}
    free = iter(result.x)
    for spec in problem.specs:
        values[spec.name] = spec.value if spec.fixed else float(next(free))
    return FitResult(
        names=[s.name for s in ev.free],
        values=values,
        errors={s.name: float(e) for s, e in zip(ev.free, sigma, strict=True)},
        covariance=cov,
        correlation=correlation,
        chi2=float(residuals @ residuals),
        n_data=int(residuals.size),
        nfev=int(result.nfev),
        njev=int(result.njev or 0),
        n_flights=ev.n_flights,
        n_batches=ev.n_batches,
        converged=converged,
        message=message,
        at_bounds=at_bounds,
        residuals=residuals,
        start={s.name: s.value for s in ev.free},
        seconds=time.perf_counter() - started,
        problem=problem,
    )
