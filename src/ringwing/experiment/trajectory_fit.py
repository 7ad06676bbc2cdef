"""Fit launch values and aerodynamic parameters to observed throws (maximum likelihood).

The sections 'Human Induced Launch' and 'Open Issues' of the paper propose "a maximum likelihood
analysis to determine the most suitable initial parameters" where they cannot be measured.
:func:`fit_throws` does it: the weighted residuals of every observed value of every
:class:`~ringwing.experiment.throws.Throw` (a camera's values against the model projected through
that camera, or corrected values against the model), minimised by :func:`.fit.solve`.

Each throw is one flight of each batch, sampled at its own observation times (its ``t0``
shifts them: a release-time offset), so several throws fit jointly in one batch: shared parameters
(``"cd"``) and each throw's own (``"L1.speed"``).  A sample after the model's touchdown compares
with where the model ring lies (the batch keeps the touchdown position), which keeps the residuals
continuous in the parameters; :attr:`TrajectoryFit.overlay` marks such samples.
"""

from __future__ import annotations

import numpy as np

# LAUNCH_FIELDS: launch parameters a throw carries in its Launch (name -> Launch attribute)
from ..parameters import LAUNCH_FIELDS, SCALE_NAMES
from .fit import TIME_OFFSET, FitResult, parameter_specs, solve
from .throws import Throw, project


class TrajectoryProblem:
    """Throws and parameters as the residuals of :func:`.fit.solve` (see its evaluator).

    Parameters
    ----------
    throws : list of Throw
    specs : list of FitParameter
    model : object
        The resolved aerodynamic model (for its family's parameters).
    """

    def __init__(self, throws, specs, model):
        from ..analysis.parameters import PARAMETERS, aero_parameters

        self.throws = list(throws)
        names = [t.name for t in self.throws]
        if len(set(names)) != len(names):
            raise ValueError(f"throws: the names {names} must differ (they qualify a throw's parameters)")
        directions = {t.launch.spin_direction for t in self.throws}
        if len(directions) > 1:
            raise ValueError(
                "throws: all throws of one fit must spin the same way (one batch, one spin sign)"
            )
        self.specs = specs
        self.known = {**PARAMETERS, **aero_parameters(model)}
        for spec in specs:
            qualifier, _, base = spec.name.rpartition(".")
            if qualifier and qualifier not in names:
                raise ValueError(
                    f"{spec.name}: no throw is called {qualifier!r} (throws: {', '.join(names)})"
                )
            if base != TIME_OFFSET and base not in self.known:
                raise ValueError(
                    f"{spec.name}: {base!r} is not a parameter of this fit; allowed: "
                    f"{', '.join([*self.known, TIME_OFFSET])}"
                )
        shared = {s.base for s in specs if "." not in s.name}
        own = {s.base for s in specs if "." in s.name}
        if shared & own:
            raise ValueError(f"parameters: {', '.join(sorted(shared & own))} given shared and per throw")
        self.free = [s for s in specs if not s.fixed]
        self.times = [t.times for t in self.throws]
        m = max(t.size for t in self.times)
        # each throw's times padded with its last time to one row length (the padding is not compared)
        self.rows = np.array([np.pad(t, (0, m - t.size), mode="edge") for t in self.times])
        self.index = [
            [np.searchsorted(times, c.t_s) for c in throw.channels]
            for throw, times in zip(self.throws, self.times, strict=True)
        ]
        self.sigma = np.concatenate([c.sigma_m for throw in self.throws for c in throw.channels])
        self.observed = np.concatenate([c.value_m for throw in self.throws for c in throw.channels])
        self.last_refusal = None

    def parameter_values(self, x) -> list[dict]:
        """Per throw, every parameter's value at the free values ``x`` (and the fixed ones)."""
        free = dict(zip((s.name for s in self.free), x, strict=True))
        out = []
        for throw in self.throws:
            values = {name: getattr(throw.launch, field) for name, field in LAUNCH_FIELDS.items()}
            values[TIME_OFFSET] = 0.0
            for spec in self.specs:
                qualifier, _, base = spec.name.rpartition(".")
                if qualifier in ("", throw.name):
                    values[base] = free.get(spec.name, spec.value)
            out.append(values)
        return out

    def batch(self, points: np.ndarray) -> dict:
        """simulate_many arguments: flight ``k = point * n_throws + throw``."""
        per_point = [self.parameter_values(x) for x in points]
        names = sorted({k for values in per_point for v in values for k in v} - {TIME_OFFSET})
        values = {name: np.array([v[name] for pv in per_point for v in pv]) for name in names}
        offsets = np.array([v[TIME_OFFSET] for pv in per_point for v in pv])
        return {
            "values": values,
            "trajectories": ["x_m", "y_m", "z_m"],
            "t_grid": np.tile(self.rows, (len(points), 1)),
            "time_offset": offsets,
        }

    def predictions(self, batch, n_points: int) -> np.ndarray:
        """The model's value of every observed value, shape (n_points, n_data)."""
        x, y, z = (batch.sampled(c) for c in ("x_m", "y_m", "z_m"))
        n = len(self.throws)
        out = np.empty((n_points, self.observed.size))
        for p in range(n_points):
            parts = []
            for i, throw in enumerate(self.throws):
                k = p * n + i
                for channel, index in zip(throw.channels, self.index[i], strict=True):
                    parts.append(project(channel, x[k, index], y[k, index], z[k, index]))
            out[p] = np.concatenate(parts)
        if batch.refused:
            self.last_refusal = next(iter(batch.refused.values()))
        return out

    def residuals(self, batch, n_points: int) -> np.ndarray:
        """Weighted residuals (model - observed) / sigma; NaN for a refused flight."""
        return (self.predictions(batch, n_points) - self.observed) / self.sigma


class TrajectoryFit(FitResult):
    """A :class:`~ringwing.experiment.fit.FitResult` of throws, with the fitted flights and the overlay.

    ``model`` holds what the throws were fitted with (``ring``, ``aero``, ``env``, ``method`` and
    the integration settings).
    """

    model: dict

    def launches(self) -> list:
        """Each throw's launch at the estimates (the fitted launch values, the others as observed)."""
        values = self.problem.parameter_values([self.values[n] for n in self.names])
        return [
            throw.launch.with_changes(**{LAUNCH_FIELDS[k]: v[k] for k in LAUNCH_FIELDS})
            for throw, v in zip(self.problem.throws, values, strict=True)
        ]

    def flights(self) -> list:
        """Each throw flown at the estimates (:func:`ringwing.simulate`, scale factors applied).

        A fitted parameter other than the launch values and scale factors (a family parameter,
        ``com``...) is not a :func:`ringwing.simulate` argument: fly those with
        :func:`ringwing.analysis.simulate_many` and :meth:`parameter_values`.
        """
        from ..flight import simulate

        values = self.problem.parameter_values([self.values[n] for n in self.names])
        other = sorted(
            {n for v in values for n in v} - {*LAUNCH_FIELDS, *SCALE_NAMES, TIME_OFFSET}
        )
        if other:
            raise ValueError(
                f"flights: {', '.join(other)} cannot be flown by ringwing.simulate; use simulate_many"
            )
        m = self.model
        out = []
        for launch, v in zip(self.launches(), values, strict=True):
            scales = {k: v[k] for k in ("cl", "cd", "cop", "shear") if k in v}
            out.append(
                simulate(
                    m["ring"],
                    launch,
                    aero=m["aero"],
                    env=m["env"],
                    method=m["method"],
                    scales=scales,
                    **m["settings"],
                )
            )
        return out

    def parameter_values(self) -> list[dict]:
        """Per throw, every parameter's value at the estimate."""
        return self.problem.parameter_values([self.values[n] for n in self.names])

    @property
    def overlay(self):
        """Every observed value beside the fitted model's (the data of a figure of the fit).

        Returns
        -------
        pandas.DataFrame
            ``throw``, ``channel``, ``axis``, ``camera`` (None for launch-frame values), ``t_s``
            (the observation's), ``observed``, ``sigma``, ``fitted`` (the model as the channel sees
            it), ``residual`` ((fitted - observed) / sigma) and ``aloft`` (the time, less the
            throw's ``t0``, lies inside the fitted flight; otherwise the model ring lies where it
            landed).
        """
        import pandas as pd

        problem = self.problem
        x = np.array([[self.values[n] for n in self.names]])
        kwargs = problem.batch(x)
        kwargs["trajectories"] = [*kwargs["trajectories"], "aloft"]
        batch = self.model["simulate"](**kwargs)
        fitted = problem.predictions(batch, 1)[0]
        aloft = batch.aloft
        columns = {k: [] for k in ("throw", "channel", "axis", "camera", "t_s", "aloft")}
        for i, throw in enumerate(problem.throws):
            for channel, index in zip(throw.channels, problem.index[i], strict=True):
                n = channel.t_s.size
                columns["throw"] += [throw.name] * n
                columns["channel"] += [channel.label] * n
                columns["axis"] += [channel.axis] * n
                columns["camera"] += [None if channel.camera is None else channel.camera.name] * n
                columns["t_s"] += list(channel.t_s)
                columns["aloft"] += list(aloft[i, index])
        table = pd.DataFrame(columns)
        table.insert(5, "observed", problem.observed)
        table.insert(6, "sigma", problem.sigma)
        table.insert(7, "fitted", fitted)
        table.insert(8, "residual", (fitted - problem.observed) / problem.sigma)
        return table


def fit_throws(
    throws,
    parameters,
    *,
    ring="xzylo-painted",
    aero="k-omega-sst",
    env=None,
    method: str = "rk45",
    max_nfev: int | None = None,
    **settings,
) -> TrajectoryFit:
    """Maximum-likelihood estimates of ``parameters`` from observed throws.

    Parameters
    ----------
    throws : Throw or list of Throw
        The observations (:mod:`ringwing.experiment.throws`); each carries the launch the fit
        starts from, and holds the values of the launch parameters not fitted.
    parameters : dict or list
        Name -> start value, ``(value, low, high)`` or :class:`~ringwing.experiment.fit.FitParameter`
        (:func:`~ringwing.experiment.fit.parameter_specs`).  Names: ``speed``, ``angle``, ``spin``,
        ``height``, ``aoa``, ``heading``, the scale factors ``cl``, ``cd``, ``cop``, ``shear``, the
        model family's parameters (``drag_exponent``...), any other study parameter (``com``,
        ``mass``...), and ``t0`` (release-time offset, s); ``"<throw>.<name>"`` for one throw's own.
    ring, aero, env, method, settings
        The model, as for :func:`ringwing.analysis.simulate_many` (``rtol``, ``max_step``...).
    max_nfev : int, optional
        Most residual evaluations (default :data:`~ringwing.experiment.fit.MAX_NFEV`).

    Returns
    -------
    TrajectoryFit
        Estimates, covariance, correlations, report; ``flights()`` and ``overlay``.
    """
    from functools import partial

    from ..analysis.batch import simulate_many
    from ..flight import resolve_aero, resolve_ring
    from ..scenario import own_model
    from .fit import MAX_NFEV

    throws = [throws] if isinstance(throws, Throw) else list(throws)
    if not throws or not all(isinstance(t, Throw) for t in throws):
        raise ValueError("throws: one or more Throw are required (ringwing.experiment.throws)")
    aero = own_model(ring, aero)  # a disc flies its own model unless aero= says otherwise
    ring_obj, _ = resolve_ring(ring)
    model = resolve_aero(aero, ring_obj)
    problem = TrajectoryProblem(throws, parameter_specs(parameters), model)
    simulate = partial(
        simulate_many,
        ring,
        throws[0].launch,
        model if model is not None else "none",
        env,
        method,
        invalid="nan",
        **settings,
    )
    result = solve(problem, simulate, max_nfev=MAX_NFEV if max_nfev is None else max_nfev)
    fitted = TrajectoryFit(**result.__dict__)
    fitted.model = {
        "ring": ring,
        "aero": model if model is not None else "none",
        "env": env,
        "method": method,
        "settings": settings,
        "simulate": simulate,
    }
    return fitted
