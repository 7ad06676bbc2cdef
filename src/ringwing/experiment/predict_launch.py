"""``predict``: the predictive distribution of one launch, fitted on the other measured launches.

A measured launch (by name) is predicted as a held-out launch: the calibration is fitted on every
other row of the launches file (launch 5 = L3 is one row), so that its own measurement enters
nothing but the comparison, and the interval is the one for its *measurement* (the measurement
sigma included).  A launch given by its values (:class:`ringwing.Launch`) is predicted from a
calibration on all measured launches, without a measurement term.  :mod:`.predictive` says what
the distribution carries.
"""

from __future__ import annotations

import math

from . import predictive as pv

#: The launch values a prediction varies: name -> (Launch field, MeasuredLaunch value, its sigma).
SIGMA_FIELDS = {
    "speed": ("speed", "speed_m_s", "speed_sigma_m_s"),
    "angle": ("angle_deg", "angle_deg", "angle_sigma_deg"),
    "spin": ("spin_hz", "spin_hz", "spin_sigma_hz"),
    "height": ("height", "height_m", "height_sigma_m"),
}
#: Units of the sigmas, as the messages name them.
SIGMA_UNITS = {"speed": "m/s", "angle": "deg", "spin": "Hz", "height": "m"}
#: Launch fields the prediction's flights keep at the launcher's values (the calibration's flights).
FIXED_FIELDS = {"aoa_deg": 0.0, "roll_deg": 0.0}


def default_sigmas() -> dict[str, float]:
    """The paper's uncertainties of launch 1's values (parameters.PAPER_UNCERTAINTY), by sigma name."""
    from ..parameters import PAPER_UNCERTAINTY

    return {name: float(PAPER_UNCERTAINTY[name]) for name in SIGMA_FIELDS}


def check_sigmas(sigmas: dict | None) -> dict[str, float]:
    """``sigmas`` completed with :func:`default_sigmas`; a ValueError naming a bad name or value."""
    out = default_sigmas()
    if sigmas is None:
        return out
    if not isinstance(sigmas, dict):
        raise ValueError(f"sigmas: {sigmas!r} is not allowed; a dict of {', '.join(SIGMA_FIELDS)} -> sigma")
    for name, value in sigmas.items():
        if name not in SIGMA_FIELDS:
            raise ValueError(f"sigmas: {name!r} is not allowed; one of {', '.join(SIGMA_FIELDS)}")
        ok = (
            isinstance(value, int | float)
            and not isinstance(value, bool)
            and math.isfinite(value)
            and value >= 0
        )
        if not ok:
            raise ValueError(
                f"sigmas[{name!r}]: {value!r} is not allowed; a finite number >= 0 {SIGMA_UNITS[name]}"
            )
        out[name] = float(value)
    return out


def as_measured(launch, sigmas: dict, ring: str):
    """``launch`` (a :class:`ringwing.Launch`) with ``sigmas`` as a MeasuredLaunch without outcomes."""
    from .launches import MeasuredLaunch

    for name, allowed in FIXED_FIELDS.items():
        if getattr(launch, name) != allowed:
            raise ValueError(
                f"launch.{name}: {getattr(launch, name):g} is not allowed; the calibration's launches left "
                f"the launcher with {name} = {allowed:g}, and a prediction flies them so"
            )
    values = {}
    for name, (field, value, sigma) in SIGMA_FIELDS.items():
        values[value], values[sigma] = float(getattr(launch, field)), sigmas[name]
    nan = math.nan
    return MeasuredLaunch(
        id="launch values", aliases=(), ring=ring, distance_m=nan, distance_sigma_m=0.0, time_aloft_s=nan,
        time_aloft_sigma_s=0.0, source="given", **values,
    )  # fmt: skip


def predict(
    launch,
    *,
    sigmas: dict | None = None,
    train=None,
    launches_path=None,
    base_model: str = pv.BASE_MODEL,
    candidates=pv.CANDIDATES,
) -> pv.Prediction:
    """The predictive distribution of a launch's distance and time aloft.

    Parameters
    ----------
    launch : str, MeasuredLaunch or ringwing.Launch
        A measured launch (its id or alias, e.g. ``"launch2"`` or ``"L3"``), predicted as held out;
        or launch values (speed, angle, spin, height; initial AoA and roll 0, as the launcher's).
    sigmas : dict, optional
        For launch values only: one-sigma uncertainties of ``speed`` (m/s), ``angle`` (deg),
        ``spin`` (Hz), ``height`` (m); missing ones are :func:`default_sigmas` (the paper's for
        launch 1).  A measured launch carries its own.
    train : list of str, optional
        The training launches' names; default every row of the launches file but the predicted
        one.  A measured launch may not be in its own training set.
    launches_path : path, optional
        A launches file in the shipped format (default the paper's).
    base_model : str
        The table whose scales are fitted (default :data:`~ringwing.experiment.predictive.BASE_MODEL`).
    candidates : sequence of tuple of str
        The scale sets chosen from by AICc (default :data:`~ringwing.experiment.predictive.CANDIDATES`).

    Returns
    -------
    Prediction
        ``mean``, ``sigma``, ``variances`` per term, ``interval('68')`` and ``interval('95')``.

    Examples
    --------
    >>> from ringwing import experiment as ex
    >>> p = ex.predict("launch2")                       # doctest: +SKIP
    >>> p.interval("95")[:, 0]                          # doctest: +SKIP
    """
    from ..launch import Launch
    from .launches import MeasuredLaunch, load_launches

    rows = load_launches(launches_path)
    by_name = {name: m for m in rows for name in m.names}
    measured = not isinstance(launch, Launch)
    if isinstance(launch, str):
        if launch not in by_name:
            raise ValueError(f"launch: {launch!r} is not a measured launch; known: {', '.join(by_name)}")
        target = by_name[launch]
    elif isinstance(launch, MeasuredLaunch):
        target = launch
    elif isinstance(launch, Launch):
        ring = rows[0].ring if rows else "xzylo-painted"
        target = as_measured(launch, check_sigmas(sigmas), ring)
    else:
        raise ValueError(
            f"launch: {type(launch).__name__} is not allowed; a measured launch's name, a MeasuredLaunch or "
            "a ringwing.Launch"
        )
    if measured and sigmas is not None:
        raise ValueError(
            "sigmas: a measured launch carries its own uncertainties; sigmas are for launch values"
        )
    if train is None:
        training = [m for m in rows if m.id != target.id]
    else:
        unknown = [name for name in train if name not in by_name]
        if unknown:
            raise ValueError(
                f"train: {', '.join(map(repr, unknown))} not measured launches; known: {', '.join(by_name)}"
            )
        training = list({by_name[name].id: by_name[name] for name in train}.values())
        if measured and target.id in {m.id for m in training}:
            raise ValueError(
                f"train: {target.id!r} is the launch predicted; a held-out launch may not train its own "
                "prediction"
            )
    from ..flight import simulate

    simulate(target.ring, target.launch(), aero=base_model)  # its own validity warnings, once, unhidden
    model = pv.fit(training, base_model, candidates)
    return pv.predict_launches(model, [target], measured=measured)[0]
