"""Optimum launch: the parameter value that maximises distance or time aloft, with its uncertainty.

One parameter: a grid over the bounds in one batch, for the nominal model
and for every +-delta variant of the uncertain parameters, then a
golden-section refinement of each variant's maximum (all variants advance
together, one batch per iteration).  The uncertainty of the optimum is the
paper's corridor rule applied to the optimum's shifts: root-sum-square of the
same-signed shifts.  The operating interval is where the nominal objective
stays within a fraction of its maximum (the paper: "about [3, 15] deg").

Several parameters: :func:`scipy.optimize.differential_evolution` with
vectorised (batched) evaluations, for the nominal model.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from ..errors import InputError
from ..scenario import study_arguments
from .batch import part_of, simulate_many
from .parameters import PARAMETERS, parameter
from .uncertainty import check_uncertainties, perturbed_values, rss_bounds, study_inputs

OBJECTIVES = ("distance_m", "time_aloft_s")
#: Golden-section iterations: the bracket shrinks by 0.618 each (40: by 4e-9).
GOLDEN_ITERATIONS = 40
_INVPHI = (math.sqrt(5.0) - 1.0) / 2.0
#: Default search intervals (in each parameter's unit): the registry's ``search``
#: (:mod:`ringwing.parameters`).
DEFAULT_BOUNDS = {name: p.search for name, p in PARAMETERS.items() if p.search is not None}


@dataclasses.dataclass
class OptimumResult:
    """The optimum of one parameter.

    Attributes
    ----------
    param, objective : str
    best, best_lo, best_hi : float
        The optimum (parameter units) and its lower and upper bounds.
    value : float
        The objective at the optimum (m or s).
    interval : tuple
        ``(low, high)`` where the nominal objective is at least
        ``fraction`` of its maximum.
    at_bound : bool
        True when the nominal maximum lies in the first or last grid cell:
        the optimum may lie outside the bounds.
    curve : pandas.DataFrame
        The nominal objective over the grid.
    shifts : pandas.DataFrame
        The optimum of every +-delta variant.
    """

    param: str
    objective: str
    best: float
    best_lo: float
    best_hi: float
    value: float
    interval: tuple
    fraction: float
    curve: object
    shifts: object
    at_bound: bool = False
    #: unit of ``param`` (a family parameter's, e.g. the solver geometry's "m", comes from its family)
    unit: str = ""

    def to_dict(self) -> dict:
        """JSON-ready: ``best``, ``best_lo``, ``best_hi``, ``distance_m`` (the objective), ``interval``..."""
        return {
            "param": self.param,
            "unit": self.unit or PARAMETERS[self.param].unit,
            "objective": self.objective,
            "best": self.best,
            "best_lo": self.best_lo,
            "best_hi": self.best_hi,
            self.objective: self.value,
            "interval": list(self.interval),
            "fraction": self.fraction,
            "at_bound": self.at_bound,
        }


def _crossing(x, y, level, start, step):
    """Where ``y`` falls below ``level`` walking from index ``start`` by ``step`` (linear)."""
    i = start
    while 0 <= i + step < len(x) and y[i + step] >= level:
        i += step
    j = i + step
    if not 0 <= j < len(x):
        return float(x[i])
    return float(x[i] + (level - y[i]) * (x[j] - x[i]) / (y[j] - y[i]))


def optimize(
    ring="xzylo-painted",
    launch=None,
    aero="k-omega-sst",
    env=None,
    method: str = "rk45",
    *,
    param: str = "angle",
    bounds: tuple | None = None,
    objective: str = "distance_m",
    uncertainties: dict | None = None,
    fraction: float = 0.9,
    grid_points: int = 91,
    **batch_kwargs,
) -> OptimumResult:
    """The value of ``param`` that maximises ``objective``, with its uncertainty.

    Parameters
    ----------
    param : str
        Parameter to optimise (default the launch angle, in degrees): a
        flight parameter or a parameter of the aerodynamic model's family
        (with ``aero="solver"`` the ring geometry, ``"chord"``, ``"diameter"``...).
    bounds : (float, float), optional
        Search interval; default :data:`DEFAULT_BOUNDS` or nominal +- 50 %
        (for a family parameter within its range, all of it when its nominal
        value is 0).
    objective : {"distance_m", "time_aloft_s"}
    uncertainties : dict, optional
        Default the paper's; ``{}`` for no uncertainty.
    fraction : float
        Of the maximum, for the operating interval (dimensionless, e.g. 0.9).
    grid_points : int
        Points of the first, coarse search.

    Examples
    --------
    >>> import ringwing as rw
    >>> from ringwing import analysis
    >>> launch = rw.Launch(speed=15.94, angle_deg=11.77, spin_hz=18.5, height=1.4)
    >>> best = analysis.optimize("xzylo-painted", launch, param="angle", bounds=(0.0, 30.0)).to_dict()
    >>> round(best["best"], 1), [round(edge, 1) for edge in best["interval"]]  # deg
    (6.3, [4.2, 10.7])
    """
    # a Scenario in place of ring, launch, aero, env, method and the integration settings
    ring, launch, aero, env, method, batch_kwargs = study_arguments(
        ring, launch, aero, env, method, batch_kwargs
    )
    import pandas as pd

    if objective not in OBJECTIVES:
        raise ValueError(f"objective: {objective!r} is not allowed; choose one of {', '.join(OBJECTIVES)}")
    if not 0.0 < fraction < 1.0:
        raise InputError("fraction", f"{fraction!r} must lie in (0, 1)")
    if isinstance(grid_points, bool) or not isinstance(grid_points, int) or grid_points < 5:
        raise ValueError(f"grid_points: {grid_points!r} must be a whole number >= 5")
    nominal, uncertainties, known = study_inputs(ring, launch, aero, env, uncertainties)
    chosen = _known_parameter(param, known)
    if bounds is None:
        bounds = _default_bounds(chosen, nominal[param])
    low, high = (float(b) for b in bounds)
    if not low < high:
        raise InputError("bounds", f"{bounds!r} must be (low, high) with low < high")
    chosen.check(np.array([low, high]))
    uncertainties.pop(param, None)  # the optimised parameter is chosen, not uncertain
    for edge in (low, high):
        check_uncertainties({**nominal, param: edge}, uncertainties, known=known)

    calls: list[int] = []

    def evaluate(points: np.ndarray) -> np.ndarray:
        """Objective for ``points`` of shape (variants, m): variant v uses the v-th +-delta run."""
        m = points.shape[1]
        values, _, runs = perturbed_values(nominal, uncertainties, base={param: np.zeros(m)}, points=m)
        values[param] = points.ravel()  # run-major, as perturbed_values lays out
        calls.append(m)  # one checkpoint sub-folder per evaluation, in the order they happen
        part = part_of(batch_kwargs, f"evaluation-{len(calls):03d}")
        batch = simulate_many(ring, launch, aero, env, method, values=values, **part)
        result = batch.column(objective).reshape(runs, m)
        return np.where(np.isnan(result), -np.inf, result)

    variants = 1 + 2 * len(uncertainties)
    grid = np.linspace(low, high, grid_points)
    coarse = evaluate(np.repeat(grid[None, :], variants, axis=0))
    best_index = np.argmax(coarse, axis=1)
    # golden section inside the neighbouring grid cells, all variants at once
    a = grid[np.maximum(best_index - 1, 0)]
    b = grid[np.minimum(best_index + 1, grid_points - 1)]
    c = b - _INVPHI * (b - a)
    d = a + _INVPHI * (b - a)
    both = evaluate(np.stack([c, d], axis=1))
    fc, fd = both[:, 0], both[:, 1]
    for _ in range(GOLDEN_ITERATIONS):
        left = fc > fd  # the maximum lies in [a, d]
        b = np.where(left, d, b)
        a = np.where(left, a, c)
        d_new = np.where(left, c, a + _INVPHI * (b - a))
        c_new = np.where(left, b - _INVPHI * (b - a), d)
        fresh = evaluate(np.stack([np.where(left, c_new, d_new)], axis=1))[:, 0]
        fc_new = np.where(left, fresh, fd)
        fd_new = np.where(left, fc, fresh)
        c, d, fc, fd = c_new, d_new, fc_new, fd_new
    optimum = 0.5 * (a + b)
    values_at = evaluate(optimum[:, None])[:, 0]
    shift = optimum[1:] - optimum[0]
    above, below = rss_bounds(shift[0::2, None], shift[1::2, None])
    curve = pd.DataFrame({chosen.column: grid, objective: coarse[0]})
    level = fraction * values_at[0]
    peak = int(best_index[0])
    interval = (_crossing(grid, coarse[0], level, peak, -1), _crossing(grid, coarse[0], level, peak, +1))
    names = list(uncertainties)
    shifts = pd.DataFrame(
        {
            "variant": ["nominal"] + [f"{n}{s}" for n in names for s in ("+", "-")],
            "best": optimum,
            objective: values_at,
        }
    )
    return OptimumResult(
        param=param,
        objective=objective,
        best=float(optimum[0]),
        best_lo=float(optimum[0] - below[0]),
        best_hi=float(optimum[0] + above[0]),
        value=float(values_at[0]),
        interval=interval,
        fraction=fraction,
        curve=curve,
        shifts=shifts,
        at_bound=peak in (0, grid_points - 1),
        unit=chosen.unit,
    )


def _known_parameter(name: str, known: dict):
    """The :class:`~.parameters.Parameter` ``name`` among ``known`` (flight and family), or a ValueError."""
    if name in known:
        return known[name]
    family = [k for k in known if k not in PARAMETERS]
    if not family:
        parameter(name)  # raises, with the flight parameters' own message
    raise ValueError(
        f"param: {name!r} is not known; allowed: {', '.join(PARAMETERS)}, and the aero model's family "
        f"parameters {', '.join(family)}"
    )


def _default_bounds(chosen, centre: float) -> tuple:
    """:data:`DEFAULT_BOUNDS`, else nominal +- 50 % (a family parameter's: inside its range)."""
    if chosen.name in DEFAULT_BOUNDS:
        return DEFAULT_BOUNDS[chosen.name]
    if chosen.kind == "aero":
        if centre == 0.0:
            return (chosen.low, chosen.high)
        return (max(chosen.low, 0.5 * centre), min(chosen.high, 1.5 * centre))
    return (0.5 * centre, 1.5 * centre) if centre else (-1.0, 1.0)


def optimize_many(
    ring="xzylo-painted",
    launch=None,
    aero="k-omega-sst",
    env=None,
    method: str = "rk45",
    *,
    bounds: dict,
    objective: str = "distance_m",
    seed: int = 0,
    maxiter: int = 60,
    popsize: int = 12,
    **batch_kwargs,
) -> dict:
    """Maximise ``objective`` over several parameters (differential evolution, batched).

    Parameters
    ----------
    bounds : dict
        Parameter -> (low, high): flight parameters or parameters of the
        aerodynamic model's family (the solver's ring geometry).

    Returns
    -------
    dict
        ``best`` (parameter -> value), the objective value, evaluations.
    """
    # a Scenario in place of ring, launch, aero, env, method and the integration settings
    ring, launch, aero, env, method, batch_kwargs = study_arguments(
        ring, launch, aero, env, method, batch_kwargs
    )
    from scipy.optimize import differential_evolution

    if objective not in OBJECTIVES:
        raise ValueError(f"objective: {objective!r} is not allowed; choose one of {', '.join(OBJECTIVES)}")
    if not bounds:
        raise InputError("bounds", "name at least one parameter")
    names = list(bounds)
    _, _, known = study_inputs(ring, launch, aero, env, {})
    for name in names:
        _known_parameter(name, known).check(np.asarray(bounds[name], dtype=float))

    generations: list[int] = []

    def negative(x: np.ndarray) -> np.ndarray:
        x = np.atleast_2d(x.T).T if x.ndim == 1 else x  # (parameters, population)
        generations.append(x.shape[1])
        part = part_of(batch_kwargs, f"generation-{len(generations):03d}")
        batch = simulate_many(
            ring, launch, aero, env, method, values=dict(zip(names, x, strict=True)), **part
        )
        result = batch.column(objective)
        return -np.where(np.isnan(result), -np.inf, result)

    found = differential_evolution(
        negative, [tuple(bounds[n]) for n in names], seed=seed, maxiter=maxiter, popsize=popsize,
        vectorized=True, updating="deferred", polish=False, tol=1e-8,
    )  # fmt: skip
    return {
        "best": dict(zip(names, map(float, found.x), strict=True)),
        objective: float(-found.fun),
        "evaluations": int(found.nfev),
    }


__all__ = ["OptimumResult", "optimize", "optimize_many"]
