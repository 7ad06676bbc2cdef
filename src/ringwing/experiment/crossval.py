"""Leave-one-launch-out cross-validation of the predictive calibration (:mod:`.predictive`).

Every row of the launches file is held out once; the other rows are the training set of that fold,
and every data-dependent choice is made again on them alone: the effective variances, the
discrepancy sigmas, which scales are fitted (AICc over
:data:`~ringwing.experiment.predictive.CANDIDATES`) and their values and covariance.  The held-out
launch's measured distance and time aloft enter nothing but the comparison.

Launch 5 of tab:LaunchComparisonStats and L3 of tab:AoAComparisonStats are one flight (identical
values in both tables): the shipped launches file holds it once (id ``launch5``, alias ``L3``), so
holding it out removes it from the training set under both names; the 8 rows are the 8 distinct
flights (launches 1-4 and L1-L4).  A launches file in which two rows share a name is refused.

Coverage is counted over the 16 held-out quantities (8 distances, 8 times aloft), with the exact
(Clopper-Pearson) 95 % interval of the binomial fraction.  A launch's distance and time aloft are
not independent (both grow with a longer flight), so the effective number of trials lies between
8 and 16 and the interval is, if anything, too narrow.
"""

from __future__ import annotations

import time

import numpy as np

from . import predictive as pv

#: The nominal coverages of the reliability figure (central intervals).
RELIABILITY_LEVELS = (0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.682689492137086, 0.8, 0.9, 0.95, 0.99)
QUANTITY_KEYS = ("distance", "time_aloft")


def _fold_row(p: pv.Prediction) -> dict:
    err = 100.0 * (p.mean - p.measured) / p.measured
    row = {"held_out": p.launch}
    row["distance_err_pct"], row["time_aloft_err_pct"] = float(err[0]), float(err[1])
    for level in pv.LEVELS:
        low, high = p.interval(level)
        inside = (low <= p.measured) & (p.measured <= high)
        row[f"distance_in_{level}"], row[f"time_aloft_in_{level}"] = bool(inside[0]), bool(inside[1])
    return row


def _detail(p: pv.Prediction, model: pv.PredictiveModel, names) -> dict:
    fit = model.chosen if names is None else model.candidate(names)
    return {
        "held_out": p.launch,
        "train": list(model.train),
        "fitted": list(fit.names),
        "scales": dict(fit.scales),
        "tau_pct": {k: 100.0 * float(t) for k, t in zip(QUANTITY_KEYS, fit.tau, strict=True)},
        "aicc": {"+".join(c.names) or "none": float(c.aicc) for c in model.candidates},
        "converged": {"+".join(c.names) or "none": bool(c.converged) for c in model.candidates},
        "measured": dict(zip(QUANTITY_KEYS, map(float, p.measured), strict=True)),
        "mean": dict(zip(QUANTITY_KEYS, map(float, p.mean), strict=True)),
        "sigma": dict(zip(QUANTITY_KEYS, map(float, p.sigma), strict=True)),
        "sigma_terms": {
            term: dict(zip(QUANTITY_KEYS, map(float, np.sqrt(v)), strict=True))
            for term, v in p.variances.items()
        },
        "z": dict(zip(QUANTITY_KEYS, map(float, p.z()), strict=True)),
    }


def coverage(inside, level: float) -> dict:
    """``inside`` (booleans) as a count, a fraction and its exact 95 % binomial interval.

    ``consistent`` says whether the nominal ``level`` lies inside that interval.
    """
    from scipy.stats import binomtest

    inside = np.asarray(inside, dtype=bool)
    k, n = int(inside.sum()), int(inside.size)
    ci = binomtest(k, n, level).proportion_ci(0.95, method="exact")
    low, high = float(ci.low), float(ci.high)
    return {
        "inside": k,
        "of": n,
        "fraction": k / n,
        "nominal": level,
        "ci95": [low, high],
        "consistent": low <= level <= high,
    }


def reliability(z, levels=RELIABILITY_LEVELS) -> list[dict]:
    """Observed against nominal coverage of central Gaussian intervals, from standardised residuals ``z``."""
    from scipy.stats import norm

    z = np.abs(np.asarray(z, dtype=float).ravel())
    return [coverage(z <= norm.ppf(0.5 + level / 2.0), level) for level in levels]


def _summary(folds: list[dict], details: list[dict]) -> dict:
    out = {
        "folds": folds,
        "mape_distance_pct": float(np.mean([abs(f["distance_err_pct"]) for f in folds])),
        "mape_time_aloft_pct": float(np.mean([abs(f["time_aloft_err_pct"]) for f in folds])),
    }
    for level, nominal in pv.LEVELS.items():
        inside = [f[f"{q}_in_{level}"] for f in folds for q in QUANTITY_KEYS]
        out[f"coverage_{level}"] = float(np.mean(inside))
        out[f"coverage_{level}_binomial"] = coverage(inside, nominal)
    z = [d["z"][q] for d in details for q in QUANTITY_KEYS]
    out["reliability"] = reliability(z)
    out["unseen"] = _unseen(folds)
    out["details"] = details
    return out


def _unseen(folds: list[dict]) -> dict:
    """The figures over the folds whose launch no choice saw (:func:`.provenance.unseen`)."""
    from .provenance import unseen

    kept = [f for f in folds if f["held_out"] in unseen()]
    out = {"launches": [f["held_out"] for f in kept], "of": 2 * len(kept)}
    if not kept:
        return out
    out["mape_distance_pct"] = float(np.mean([abs(f["distance_err_pct"]) for f in kept]))
    out["mape_time_aloft_pct"] = float(np.mean([abs(f["time_aloft_err_pct"]) for f in kept]))
    for level in pv.LEVELS:
        out[f"inside_{level}"] = int(sum(f[f"{q}_in_{level}"] for f in kept for q in QUANTITY_KEYS))
    return out


def _check_names(launches) -> None:
    seen = {}
    for m in launches:
        for name in m.names:
            if name in seen:
                raise ValueError(
                    f"launches: the name {name!r} is given to rows {seen[name]!r} and {m.id!r}; one flight "
                    "is one row (launch 5 = L3 is one row with an alias), or it would train the fold that "
                    "holds it out"
                )
            seen[name] = m.id


def cross_validate(
    launches_path=None, base_model: str = pv.BASE_MODEL, candidates=pv.CANDIDATES, launches=None
) -> dict:
    """Leave-one-launch-out cross-validation over the measured launches (module docstring).

    Parameters
    ----------
    launches_path : path, optional
        A launches file in the shipped format (default the paper's 8 flights).
    base_model : str
        The table whose scales each fold fits (default :data:`~ringwing.experiment.predictive.BASE_MODEL`).
    candidates : sequence of tuple of str
        The scale sets each fold chooses from by AICc; ``()`` (the table as is) is always added,
        for the uncalibrated figures.
    launches : list of MeasuredLaunch, optional
        Instead of a file (tests use fewer launches).

    Returns
    -------
    dict
        ``folds`` (per held-out launch ``held_out``, ``distance_err_pct``, ``time_aloft_err_pct``,
        ``distance_in_68``, ``distance_in_95``, ``time_aloft_in_68``, ``time_aloft_in_95``),
        ``mape_distance_pct``, ``mape_time_aloft_pct``, ``coverage_68``, ``coverage_95`` (fractions
        over the held-out quantities), ``coverage_68_binomial``/``_95_binomial`` (counts and exact
        95 % intervals), ``reliability`` (observed against nominal coverage), ``unseen`` (the
        same figures over the folds whose launch no choice saw,
        :func:`~ringwing.experiment.provenance.unseen`), ``details`` (per fold
        the choices made and every variance term), ``uncalibrated`` (the same for the table as is,
        with its own discrepancy), ``base_model``, ``candidates``, ``table_family`` (the shape
        parameters of the table term; empty for a model without a family, whose table term is 0),
        ``n_flights``, ``seconds``.
    """
    from .launches import load_launches

    started = time.perf_counter()
    launches = list(load_launches(launches_path) if launches is None else launches)
    if len(launches) < 3:
        raise ValueError(f"launches: {len(launches)} given; cross-validation needs at least 3")
    _check_names(launches)
    candidates = [tuple(c) for c in candidates]
    if () not in candidates:
        candidates = [(), *candidates]
    rows = {"chosen": ([], []), "uncalibrated": ([], [])}
    flights = 0
    for held in launches:
        model = pv.fit([m for m in launches if m.id != held.id], base_model, candidates)
        flights += sum(c.n_flights for c in model.candidates)
        for key, names in (("chosen", None), ("uncalibrated", ())):
            p = pv.predict_launches(model, [held], names=names)[0]
            rows[key][0].append(_fold_row(p))
            rows[key][1].append(_detail(p, model, names))
    out = _summary(*rows["chosen"])
    out["uncalibrated"] = _summary(*rows["uncalibrated"])
    out.update(base_model=base_model, candidates=[list(c) for c in candidates])
    out["table_family"] = list(pv._setup(base_model, launches[0].ring).family)  # [] for a table without one
    out["n_flights"] = flights  # of the fits (the predictions add 2 x 17 per fold)
    out["seconds"] = time.perf_counter() - started
    return out
