"""Calibration of the default tables against the paper's launch tables, with an honest split.

Fitted on the launch-angle series only (tab:AoAComparisonStats: L1, L2, L3, L4; L3 is launch 5 of
tab:LaunchComparisonStats), validated on launches 1-4 of the reproducibility series
(tab:LaunchComparisonStats).  Launch 5 is L3 and stays out of the validation set, and nothing of
the validation set enters the fit: :data:`TRAIN` and :data:`VALIDATION` are disjoint, and the
residuals are those of :data:`TRAIN` alone (tests/test_calibrate.py checks both).

What is fitted: the lift and drag scale factors ``cl`` and ``cd`` of ``k-omega-sst@2``
(:data:`FITTED`).  The data are 8 numbers, each launch's distance and time aloft; the model
overshoots the distance by about 5 % with the time aloft about right (``ringwing launches``), which
more drag (shorter and briefer) with more lift (longer aloft) can correct.  The drag exponent or
the separation onset of the table family, and the COP or wall-shear scale, with either scale
fitted less well on the training set (a grid over each pair, docs/experiment.md).

Weights: each measured value's sigma from the tables, with the uncertainty of that launch's
measured launch values (speed, angle, spin, height) propagated to the prediction at first order
and added in quadrature (effective variance), sigma_eff^2 = sigma^2 + sum_k (d pred / d v_k)^2
sigma_k^2: a launch whose speed is known to 0.3 m/s predicts its distance only to about 1.5 m.
The derivatives are taken at the current model, once before the fit and once more at its result
(:data:`SIGMA_PASSES`).  The model does not reproduce the training launches to within these
uncertainties (chi^2/dof above 1), so the fitted scales' uncertainties are widened by the Birge
ratio sqrt(chi^2/dof) (the rule of :mod:`.combine`, when it exceeds 1).

``python -m ringwing.experiment.calibration [OUT_DIR]`` writes the calibrated model's data file
:data:`DATA_FILE` (the fit and its provenance; no validation result, so that a validation
launch's numbers cannot change it: tests/test_no_hidden_choice.py); ``ringwing calibrate`` prints
the same calibration with its validation; the registry flies it as ``k-omega-sst@2-calibrated``
(:mod:`ringwing.aero.registry`).
"""

from __future__ import annotations

import datetime
import hashlib
import json
import sys
from importlib import resources
from pathlib import Path

import numpy as np

from .fit import FitParameter, solve

#: The training launches: the launch-angle series of tab:AoAComparisonStats (L3 is launch 5).
TRAIN = ("L1", "L2", "L3", "L4")
#: The validation launches: tab:LaunchComparisonStats without launch 5 (= L3, in the training set).
VALIDATION = ("launch1", "launch2", "launch3", "launch4")
#: The table calibrated, named with its version so that a later default does not change the fit.
BASE_MODEL = "k-omega-sst@2"
#: The calibrated model's registry name and data file (in ``ringwing/data``).
CALIBRATED_NAME = f"{BASE_MODEL}-calibrated"
DATA_FILE = "calibrated_k_omega_sst_v2.json"
#: The fitted parameters and their start values (the table as is).
FITTED = {"cl": 1.0, "cd": 1.0}
#: The measured launch values flown (their uncertainty propagated into the weights): parameter ->
#: the MeasuredLaunch attributes of value and sigma.
LAUNCH_TERMS = {
    "speed": ("speed_m_s", "speed_sigma_m_s"),
    "angle": ("angle_deg", "angle_sigma_deg"),
    "spin": ("spin_hz", "spin_sigma_hz"),
    "height": ("height_m", "height_sigma_m"),
}
#: Relative step of the propagation's finite differences (times the sigma of each launch value).
PROPAGATION_STEP = 0.1
#: How often the effective sigmas are made: at the table as is, then at the fit's result.
SIGMA_PASSES = 2
#: The predictions compared: summary column -> the MeasuredLaunch attributes of value and sigma.
QUANTITIES = {
    "distance_m": ("distance_m", "distance_sigma_m"),
    "time_aloft_s": ("time_aloft_s", "time_aloft_sigma_s"),
}


def launches_by_name(names, path=None) -> list:
    """The measured launches called ``names`` (an id or an alias), in that order."""
    from .launches import load_launches

    known = {name: m for m in load_launches(path) for name in m.names}
    missing = [n for n in names if n not in known]
    if missing:
        raise ValueError(
            f"launches: {', '.join(missing)} not in the launches file; known: {', '.join(known)}"
        )
    return [known[n] for n in names]


def launch_values(launches, points: int) -> dict:
    """simulate_many values of the launches, repeated for ``points`` parameter points (point-major)."""
    return {
        name: np.tile([getattr(m, value) for m in launches], points)
        for name, (value, _) in LAUNCH_TERMS.items()
    }


def _predict(simulate, launches, scales: dict) -> np.ndarray:
    """Distance and time aloft of each launch, shape (len(launches), 2)."""
    values = launch_values(launches, 1)
    values.update({k: np.full(len(launches), v) for k, v in scales.items()})
    batch = simulate(values=values)
    return np.stack([batch.column(q) for q in QUANTITIES], axis=1)


def effective_sigmas(simulate, launches, scales: dict) -> np.ndarray:
    """sigma_eff of each launch's distance and time aloft (module docstring), shape (n, 2)."""
    n = len(launches)
    measured = np.array([[getattr(m, QUANTITIES[q][1]) for q in QUANTITIES] for m in launches])
    points = 1 + len(LAUNCH_TERMS)
    values = launch_values(launches, points)
    for j, (name, (_, sigma)) in enumerate(LAUNCH_TERMS.items(), start=1):  # point j moves value j
        values[name][j * n : (j + 1) * n] += PROPAGATION_STEP * np.array(
            [getattr(m, sigma) for m in launches]
        )
    values.update({k: np.full(n * points, v) for k, v in scales.items()})
    batch = simulate(values=values)
    pred = np.stack([batch.column(q) for q in QUANTITIES], axis=1).reshape(points, n, 2)
    propagated = ((pred[1:] - pred[0]) / PROPAGATION_STEP) ** 2  # (d pred / d v) sigma, squared
    return np.sqrt(measured**2 + propagated.sum(axis=0))


class LaunchTableProblem:
    """The training launches' distance and time aloft as the residuals of :func:`.fit.solve`."""

    def __init__(self, launches, sigma_eff: np.ndarray, specs, model=None):
        from ..analysis.parameters import PARAMETERS, aero_parameters

        self.launches = list(launches)
        self.specs = specs
        self.known = {**PARAMETERS, **aero_parameters(model)}  # a family parameter's bounds too
        self.measured = np.array([[getattr(m, QUANTITIES[q][0]) for q in QUANTITIES] for m in self.launches])
        self.sigma = np.asarray(sigma_eff, dtype=float)
        self.last_refusal = None

    def batch(self, points: np.ndarray) -> dict:
        values = launch_values(self.launches, len(points))
        for j, spec in enumerate(s for s in self.specs if not s.fixed):
            values[spec.name] = np.repeat(points[:, j], len(self.launches))
        return {"values": values}

    def residuals(self, batch, n_points: int) -> np.ndarray:
        pred = np.stack([batch.column(q) for q in QUANTITIES], axis=1).reshape(
            n_points, len(self.launches), 2
        )
        if batch.refused:
            self.last_refusal = next(iter(batch.refused.values()))
        return ((pred - self.measured) / self.sigma).reshape(n_points, -1)


def _errors_pct(launches, predicted: np.ndarray) -> np.ndarray:
    measured = np.array([[getattr(m, QUANTITIES[q][0]) for q in QUANTITIES] for m in launches])
    return 100.0 * (predicted - measured) / measured


def calibrate(launches_path=None, fitted: dict | None = None) -> dict:
    """Fit :data:`FITTED` on :data:`TRAIN`, validate on :data:`VALIDATION` (module docstring).

    Parameters
    ----------
    launches_path : path, optional
        A launches file in the shipped format (default the paper's).
    fitted : dict, optional
        Parameter name -> start value, to fit others than :data:`FITTED` (the comparison of
        parameter choices in docs/experiment.md); the values at 'before' are the start values.

    Returns
    -------
    dict
        ``train`` (launch names), ``validation`` (per launch ``launch``,
        ``distance_err_pct_before``/``_after``, ``time_err_pct_before``/``_after``), ``fitted``
        ({name: [value, sigma]}, sigma widened by the Birge ratio),
        ``validation_mape_distance_pct_before``/``_after``,
        ``validation_mape_time_pct_before``/``_after``, the same on the training set
        (``train_...``), and ``fit`` (chi^2, correlation, formal errors, evaluations, time).
    """
    from functools import partial

    from ..analysis.batch import simulate_many
    from ..flight import resolve_aero, resolve_ring
    from ..launch import Launch

    if set(TRAIN) & set(VALIDATION):  # the split is the calibration's premise: never fit on validation
        raise RuntimeError("calibration: TRAIN and VALIDATION overlap")
    train = launches_by_name(TRAIN, launches_path)
    validation = launches_by_name(VALIDATION, launches_path)
    if {m.id for m in train} & {m.id for m in validation}:
        raise RuntimeError("calibration: a validation launch is also a training launch")
    rings = {m.ring for m in train + validation}
    if len(rings) != 1:
        raise ValueError(f"launches: one ring for all launches is required, found {sorted(rings)}")
    nominal = Launch(speed=15.0, angle_deg=10.0, spin_hz=20.0, height=1.4)  # every value is given per flight
    ring = rings.pop()
    model = resolve_aero(BASE_MODEL, resolve_ring(ring)[0])
    simulate = partial(simulate_many, ring, nominal, model, invalid="nan")
    fitted = dict(FITTED if fitted is None else fitted)
    specs = [FitParameter(name, start) for name, start in fitted.items()]
    scales = dict(fitted)
    for _ in range(SIGMA_PASSES):
        sigma = effective_sigmas(simulate, train, scales)
        result = solve(LaunchTableProblem(train, sigma, specs, model), simulate)
        scales = {name: result.values[name] for name in fitted}
    widened = result.scaled_errors()
    before_v = _errors_pct(validation, _predict(simulate, validation, dict(fitted)))
    after_v = _errors_pct(validation, _predict(simulate, validation, scales))
    before_t = _errors_pct(train, _predict(simulate, train, dict(fitted)))
    after_t = _errors_pct(train, _predict(simulate, train, scales))
    out = {
        "train": list(TRAIN),
        "validation": _error_rows([m.id for m in validation], before_v, after_v),
        "fitted": {name: [float(result.values[name]), float(widened[name])] for name in fitted},
        "validation_mape_distance_pct_before": float(np.mean(np.abs(before_v[:, 0]))),
        "validation_mape_distance_pct_after": float(np.mean(np.abs(after_v[:, 0]))),
        "validation_mape_time_pct_before": float(np.mean(np.abs(before_v[:, 1]))),
        "validation_mape_time_pct_after": float(np.mean(np.abs(after_v[:, 1]))),
        "train_mape_distance_pct_before": float(np.mean(np.abs(before_t[:, 0]))),
        "train_mape_distance_pct_after": float(np.mean(np.abs(after_t[:, 0]))),
        "train_mape_time_pct_before": float(np.mean(np.abs(before_t[:, 1]))),
        "train_mape_time_pct_after": float(np.mean(np.abs(after_t[:, 1]))),
        "train_errors": _error_rows(list(TRAIN), before_t, after_t),
        **_unseen_mape(validation, before_v, after_v),
        "fit": {
            "base_model": BASE_MODEL,
            "converged": result.converged,
            "message": result.message,
            "chi2": result.chi2,
            "dof": result.dof,
            "birge_ratio": result.birge_ratio,
            "formal_sigma": {name: float(result.errors[name]) for name in fitted},
            "correlation": float(result.correlation[0, 1]) if len(fitted) > 1 else None,
            "at_bounds": list(result.at_bounds),
            "effective_sigma": {name: list(map(float, row)) for name, row in zip(TRAIN, sigma, strict=True)},
            "nfev": result.nfev,
            "n_flights": result.n_flights,
        },
    }
    return out


def _unseen_mape(validation, before: np.ndarray, after: np.ndarray) -> dict:
    """The validation MAPE over the launches whose outcomes no choice saw (:mod:`.provenance`)."""
    from .provenance import unseen

    keep = np.array([m.id in unseen() for m in validation])
    out = {"unseen_validation": [m.id for m, k in zip(validation, keep, strict=True) if k]}
    for q, column in (("distance", 0), ("time", 1)):
        for when, errors in (("before", before), ("after", after)):
            out[f"unseen_validation_mape_{q}_pct_{when}"] = float(np.mean(np.abs(errors[keep, column])))
    return out


def _error_rows(names, before: np.ndarray, after: np.ndarray) -> list[dict]:
    """Per launch the distance and time-aloft errors (%) before and after the calibration."""
    return [
        {
            "launch": name,
            "distance_err_pct_before": float(b[0]),
            "distance_err_pct_after": float(a[0]),
            "time_err_pct_before": float(b[1]),
            "time_err_pct_after": float(a[1]),
        }
        for name, b, a in zip(names, before, after, strict=True)
    ]


def launches_digest(path=None) -> str:
    """SHA-256 of a whole launches file (the shipped one by default)."""
    data = (
        (resources.files("ringwing") / "data" / "launches.csv").read_bytes()
        if path is None
        else Path(path).read_bytes()
    )
    return hashlib.sha256(data).hexdigest()


def training_digest(path=None) -> str:
    """SHA-256 of the training launches' rows as read (:data:`TRAIN`; every field, in file order).

    The data file records this rather than the whole file's digest: a validation launch's numbers
    must not change the file (tests/test_no_hidden_choice.py).
    """
    import dataclasses

    rows = [dataclasses.asdict(m) for m in launches_by_name(TRAIN, path)]
    return hashlib.sha256(json.dumps(rows, sort_keys=True).encode("utf-8")).hexdigest()


#: Keys of :func:`calibrate`'s result that the validation launches decide: printed by
#: ``ringwing calibrate``, never written into the data file.
VALIDATION_KEYS = (
    "validation",
    "validation_mape_distance_pct_before",
    "validation_mape_distance_pct_after",
    "validation_mape_time_pct_before",
    "validation_mape_time_pct_after",
    "unseen_validation",
    "unseen_validation_mape_distance_pct_before",
    "unseen_validation_mape_distance_pct_after",
    "unseen_validation_mape_time_pct_before",
    "unseen_validation_mape_time_pct_after",
)


def data_record(calibration: dict, when: str | None = None, launches_path=None) -> dict:
    """The calibrated model's data file: the fit with its provenance (what, when, which tables).

    Nothing in it depends on a validation launch's measured numbers (:data:`VALIDATION_KEYS` are
    left out; ``ringwing calibrate`` computes them), so that the file is bit for bit the same
    whatever they are.
    """
    from .._version import __version__
    from ..aero.registry import get_model

    return {
        "format": "ringwing calibrated aero model, format 2",
        "name": CALIBRATED_NAME,
        "base_model": BASE_MODEL,
        "base_table_digest": get_model(BASE_MODEL).data_digest(),
        "scales": {name: value for name, (value, _) in calibration["fitted"].items()},
        "sigma": {name: sigma for name, (_, sigma) in calibration["fitted"].items()},
        "fitted_on": {
            "launches": list(TRAIN),
            "source": "tab:AoAComparisonStats (L3 is launch 5 of tab:LaunchComparisonStats)",
            "data": "distance and time aloft of each launch, weighted by the measured sigmas with the "
            "launch values' uncertainties propagated (effective variance)",
            "training_rows_sha256": training_digest(launches_path),
        },
        "validated_on": {
            "launches": list(VALIDATION),
            "source": "tab:LaunchComparisonStats (launch 5 = L3 left out)",
            "results": "not stored: ringwing calibrate computes them, so that no validation number is in "
            "this file",
        },
        "calibration": {k: v for k, v in calibration.items() if k not in VALIDATION_KEYS},
        "date": when or datetime.date.today().isoformat(),
        "ringwing_version": __version__,
        "command": "python -m ringwing.experiment.calibration",
        "note": "the lift and drag coefficients of k-omega-sst@2 multiplied by these scales; fitted on four "
        "launches of one ring in one gym, so a correction of this setup, not a new CFD result",
    }


def write(out_dir=None, when: str | None = None, launches_path=None) -> Path:
    """Run the calibration and write :data:`DATA_FILE` into ``out_dir`` (default: the package's data).

    ``launches_path`` is a launches file to calibrate on instead of the shipped one (the test that
    no validation number reaches the file).
    """
    out = Path(out_dir) if out_dir is not None else Path(str(resources.files("ringwing").joinpath("data")))
    out.mkdir(parents=True, exist_ok=True)
    path = out / DATA_FILE
    record = data_record(calibrate(launches_path), when, launches_path)
    path.write_text(json.dumps(record, indent=2) + "\n", encoding="utf-8")
    return path


def main(argv=None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    if len(argv) > 1 or (argv and argv[0].startswith("-")):
        print("usage: python -m ringwing.experiment.calibration [OUT_DIR]", file=sys.stderr)
        return 2
    print(write(argv[0] if argv else None))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
