"""The flights of a spec: the nominal flight with its corridor, a second model, the launch-angle study.

Everything here calls the library (:func:`ringwing.simulate`,
:func:`ringwing.analysis.corridor`, :func:`~ringwing.analysis.sweep`,
:func:`~ringwing.analysis.optimize`); the explorer adds no physics.  Every flight (the
nominal one, the corridor's, the second model's, the study's and its parabolas) flies in the
spec's :func:`environment`, the wind of the form, with the spec's body: a ring, or a disc
(:class:`ringwing.Disc`) flying its own model, as ``simulate(disc, launch)`` flies it.  Results
are memoized by the spec: redrawing with other axes, downloading or exporting the figure flies nothing again.

The library's refusals (a ring or launch it cannot fly, a step beyond its
method's stability bound) come back as :class:`~.fields.FieldError` on the
field they are about; its warnings (a flight outside the model's data) are
collected as notices.  A corridor whose perturbed flights do not all land is
left out with a notice, and the nominal flight is still shown.
"""

from __future__ import annotations

import contextlib
import dataclasses
import functools
import json
import threading
import warnings

import numpy as np

from .fields import FieldError
from .inputs import ADAPTIVE, GYROSCOPIC, field_of, wind_of
from .models import DISC_COMPARISONS, DISC_FILE_MODEL, disc_comparison, model_for

#: Step of the corridor's common time grid, s (the paper's plots: 0.01 s).
OUTPUT_DT = 0.01
#: Launch angles of the study tab, deg.
STUDY_ANGLES = np.arange(0.0, 45.0 + 0.5, 1.0)
STUDY_BOUNDS = (0.0, 45.0)
#: Explorations and studies kept.
MEMO_SIZE = 16
# One computation at a time: the compiled batches use every core already, and
# warnings.catch_warnings (the notices) is not thread-safe.
_lock = threading.RLock()


@dataclasses.dataclass(frozen=True)
class Exploration:
    """The flights of one spec.

    Attributes
    ----------
    flight : Flight
        The nominal flight.
    summary : dict
        ``flight.summary()``.
    corridor : CorridorResult or None
        Its corridor (None without uncertainties, or when a perturbed flight did not land).
    notices : tuple of str
        Warnings of the model and the flights, and why a corridor is missing.
    """

    flight: object
    summary: dict
    corridor: object
    notices: tuple


@dataclasses.dataclass(frozen=True)
class Study:
    """The launch-angle study of one spec.

    Attributes
    ----------
    table : pandas.DataFrame
        ``angle_deg``, ``distance_m`` with ``distance_lo_m``/``distance_hi_m``
        (the corridor at each angle) and ``parabola_distance_m``.
    optimum : OptimumResult or None
        The best angle with its uncertainty and operating interval (None if its flights did not land).
    notices : tuple of str
    """

    table: object
    optimum: object
    notices: tuple


#: Keys of a stored spec that hold page state, not inputs of the flight (the texts as flown).
PAGE_STATE = ("form",)


def canonical(spec: dict) -> str:
    """The spec as the memo's key (JSON with sorted keys; the page's own state left out)."""
    return json.dumps({k: v for k, v in spec.items() if k not in PAGE_STATE}, sort_keys=True)


def objects(spec: dict):
    """The body (a :class:`~ringwing.Ring` or :class:`~ringwing.Disc`) and the Launch of a spec."""
    from ..bodies import Ring
    from ..launch import Launch
    from .models import disc_of

    ring = spec["ring"]
    if spec.get("disc"):
        body = disc_of(spec["disc"])
    elif ring["name"] != "custom":
        body = Ring.preset(ring["name"])
    else:
        body = Ring(**{k: v for k, v in ring.items() if k != "name"}, name="custom")
    return body, Launch(**spec["launch"])


def environment(spec: dict):
    """The :class:`~ringwing.Environment` of a spec: the paper's air with the spec's wind.

    Still air (a spec's ``wind`` None, or a spec stored before the wind) is ``Environment()``,
    the environment ``simulate`` flies without one: the same flight, to the last bit.
    """
    from ..launch import Environment

    return Environment(wind=wind_of(spec.get("wind")))


def dynamics(spec: dict) -> str:
    """The flight model of a spec (``"gyroscopic"`` for a spec stored before the choice)."""
    return spec.get("dynamics") or GYROSCOPIC


def settings(spec: dict) -> dict:
    """The keywords of ``simulate`` (and the batches): ``method``, ``dt`` or ``rtol``, and ``dynamics``."""
    step = {"rtol": spec["rtol"]} if spec["method"] == ADAPTIVE else {"dt": spec["dt"]}
    return {"method": spec["method"], **step, "dynamics": dynamics(spec)}


@contextlib.contextmanager
def _library_calls(notices: list):
    """Collect the library's warnings as notices and turn its refusals into field errors.

    A study refused for its landings stays a ``FlightsDidNotLand``: the caller decides what remains.
    """
    from ..analysis.outcome import FlightsDidNotLand

    with _lock, warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        try:
            yield
        except (FieldError, FlightsDidNotLand):
            raise
        except (ValueError, MemoryError) as exc:
            message = str(exc) if str(exc) else type(exc).__name__
            raise FieldError(field_of(message), message) from None
        finally:
            notices.extend(dict.fromkeys(str(w.message) for w in caught))


def _model(aero: dict | None, body, notices: list):
    """The model a body flies: a disc its own, a ring the spec's ``aero`` fitted to it."""
    from ..disc import Disc

    if isinstance(body, Disc):
        return body.aero
    model, fit_notices = model_for(aero, body)
    notices.extend(fit_notices)
    return model


def _fly(spec: dict, aero: dict | None, notices: list, disc_file: dict | None = None):
    """The flight of ``spec`` with the model of ``aero``; for a disc with ``aero`` one of
    :data:`~.models.DISC_COMPARISONS`, the disc with that model, ``disc.with_changes(aero=...)``
    (a disc's model carries its damping terms into the body)."""
    from ..flight import simulate

    ring, launch = objects(spec)
    with _library_calls(notices):
        if spec.get("disc") and aero is not None:
            ring = ring.with_changes(aero=disc_comparison(aero["name"], ring, disc_file))
        model = _model(aero, ring, notices)
        flight = simulate(ring, launch, aero=model, env=environment(spec), **settings(spec))
        return flight, flight.summary(), model


@functools.lru_cache(maxsize=MEMO_SIZE)
def _explore(key: str) -> Exploration:
    from ..analysis import corridor
    from ..analysis.outcome import FlightsDidNotLand

    spec = json.loads(key)
    notices: list[str] = []
    flight, summary, model = _fly(spec, spec["aero"], notices)
    band = None
    if not flight.landed:
        notices.append(f"the flight did not land ({flight.termination}): no corridor")
    elif spec["uncertainties"]:
        ring, launch = objects(spec)
        try:
            with _library_calls(notices):
                band = corridor(
                    ring,
                    launch,
                    model,
                    environment(spec),
                    uncertainties=spec["uncertainties"],
                    output_dt=OUTPUT_DT,
                    progress=False,
                    **settings(spec),
                )
        except FlightsDidNotLand as exc:  # the nominal flight still stands
            notices.append(f"no corridor: {exc}")
    return Exploration(flight, summary, band, tuple(dict.fromkeys(notices)))


def explore(spec: dict) -> Exploration:
    """The nominal flight of ``spec`` with its corridor (memoized).

    Raises
    ------
    FieldError
        For a flight the library refuses, on the field it is about (or ``None``).
    """
    return _explore(canonical(spec))


@functools.lru_cache(maxsize=MEMO_SIZE)
def _compare(key: str, name: str, disc_file_key: str | None):
    spec = json.loads(key)
    notices: list[str] = []
    disc_file = None if disc_file_key is None else json.loads(disc_file_key)
    flight, summary, _ = _fly(spec, {"name": name}, notices, disc_file)
    return flight, summary, tuple(dict.fromkeys(notices))


def compare(spec: dict, name: str, disc_file: dict | None = None):
    """The nominal flight of ``spec`` with another model ``name``: ``(flight, summary, notices)``.

    For a ring, one of the ring's models (:func:`~.inputs.model_names`); for a disc, one of
    :data:`~.models.DISC_COMPARISONS` (Hummel's, Hummel's with its rate terms, or the model of
    the uploaded disc file ``disc_file``), flown as ``simulate(disc.with_changes(aero=model), ...)``.

    Raises
    ------
    FieldError
        On the ``compare`` field for a ring's model with a disc, or a disc's with a ring; for the
        uploaded file's model with no file, or a file the reader refuses.
    """
    if spec.get("disc") and name not in DISC_COMPARISONS:
        raise FieldError(
            "compare",
            f"{name} is a ring's model; the disc flies its own, choose no second model or one of "
            f"the disc's: {', '.join(DISC_COMPARISONS.values())}",
        )
    if not spec.get("disc") and name in DISC_COMPARISONS:
        raise FieldError(
            "compare", f"{DISC_COMPARISONS[name]} is a disc's model; choose no second model or a ring's"
        )
    flying = {k: v for k, v in spec.items() if k not in ("aero", "uncertainties")}
    uses_file = spec.get("disc") and name == DISC_FILE_MODEL
    file_key = json.dumps(disc_file, sort_keys=True) if uses_file and disc_file else None
    return _compare(canonical(flying), name, file_key)


@functools.lru_cache(maxsize=MEMO_SIZE)
def _study(key: str) -> Study:
    import pandas as pd

    from ..analysis import optimize, simulate_many, sweep
    from ..analysis.outcome import FlightsDidNotLand

    spec = json.loads(key)
    ring, launch = objects(spec)
    env = environment(spec)
    notices: list[str] = []
    uncertainties = {k: v for k, v in spec["uncertainties"].items() if k != "angle"}
    with _library_calls(notices):
        model = _model(spec["aero"], ring, notices)
        swept = sweep(
            ring,
            launch,
            model,
            env,
            param="angle",
            values=STUDY_ANGLES,
            band="corridor",
            uncertainties=uncertainties,
            progress=False,
            **settings(spec),
        )
        # in the same air: a uniform wind moves no parabola (no aerodynamics), but nothing is left out
        # with the spec's dynamics: a launch with a wobble flies with the rigid body only
        parabola = simulate_many(
            ring, launch, "none", env, values={"angle": STUDY_ANGLES}, progress=False,
            dynamics=dynamics(spec),
        )  # fmt: skip
    table = pd.DataFrame(
        {
            "angle_deg": STUDY_ANGLES,
            **{c: swept.table[c].to_numpy() for c in ("distance_m", "distance_lo_m", "distance_hi_m")},
            "parabola_distance_m": parabola.column("distance_m"),
        }
    )
    best = None
    try:
        with _library_calls(notices):
            best = optimize(
                ring,
                launch,
                model,
                env,
                param="angle",
                bounds=STUDY_BOUNDS,
                uncertainties=uncertainties,
                progress=False,
                **settings(spec),
            )
    except FlightsDidNotLand as exc:
        notices.append(f"no optimum: {exc}")
    return Study(table, best, tuple(dict.fromkeys(notices)))


def study(spec: dict) -> Study:
    """The launch-angle sweep of ``spec`` (0 to 45 deg, with corridors) and the optimum angle (memoized)."""
    return _study(canonical(spec))


#: The ring, launch fields and air of the measured flights the predictive interval is fitted on.
PREDICTIVE_RING = "xzylo-painted"


@functools.lru_cache(maxsize=2)
def _predictive_model(base_model: str):
    from ..experiment import predictive as pv
    from ..experiment.launches import load_launches

    return pv.fit(load_launches(), base_model)


@functools.lru_cache(maxsize=MEMO_SIZE)
def _prediction(key: str):
    from ..experiment import predictive as pv
    from ..experiment.predict_launch import SIGMA_FIELDS, as_measured, check_sigmas

    spec = json.loads(key)
    if spec.get("disc") or (spec.get("ring") or {}).get("name") != PREDICTIVE_RING or spec.get("wind"):
        return None
    if dynamics(spec) != GYROSCOPIC:  # fitted with the paper's model, the one those flights flew
        return None
    _, launch = objects(spec)
    if launch.aoa_deg != 0.0 or launch.roll_deg != 0.0:
        return None
    given = spec.get("uncertainties") or {}
    sigmas = check_sigmas({name: float(given[name]) for name in SIGMA_FIELDS if name in given})
    with _lock, warnings.catch_warnings():
        warnings.simplefilter("ignore")  # the nominal flight's notices say what the model warns of
        model = _predictive_model(pv.BASE_MODEL)
        return pv.predict_launches(model, [as_measured(launch, sigmas, PREDICTIVE_RING)], measured=False)[0]


def prediction(spec: dict):
    """The predictive distribution of the spec's launch (:mod:`ringwing.experiment.predictive`), or None.

    Fitted on the 8 measured flights of the paper's tables (the painted X-Zylo leaving the launcher
    at AoA 0 in still air), with the spec's launch-value uncertainties (the paper's for launch 1
    where the form gives none); None for another body, a wind, an initial AoA or roll, or the
    rigid body (the fit flies the paper's gyroscopic model).
    """
    return _prediction(canonical({k: v for k, v in spec.items() if k not in ("aero", "compare")}))


def warm() -> None:
    """Fly the default inputs once: loads (or compiles) the flight core and the batch core, and
    fits the predictive intervals' model."""
    from .inputs import default_form, read_form

    spec, _ = read_form(default_form())
    explore(spec)
    prediction(spec)  # fits the predictive model on the measured flights once (about 2 s)


__all__ = [
    "OUTPUT_DT",
    "STUDY_ANGLES",
    "Exploration",
    "Study",
    "canonical",
    "compare",
    "dynamics",
    "environment",
    "explore",
    "objects",
    "prediction",
    "settings",
    "study",
    "warm",
]
