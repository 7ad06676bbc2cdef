"""``simulate()`` and its result, :class:`Flight`.

This layer turns domain objects (a ring, a launch, an aerodynamic model,
the air) into the arrays the compiled core integrates, and the arrays it
returns into a table of every quantity of fig:allResultPlots a-o and a
summary.  It neither plots nor writes files except on request.
"""

from __future__ import annotations

import json
import math
from functools import cached_property
from pathlib import Path

import numpy as np

from . import _validation as check
from ._inputs import (
    DEFAULT_DT,
    DEFAULT_MAX_STEP,
    DEFAULT_MAX_STEPS,
    DEFAULT_RTOL,
    DEFAULT_T_MAX,
    SCALE_NAMES,
)
from ._validation import show
from .core import layout as lay
from .core import parabola as closed_form
from .core.aerokernel import AOA_MAX, AeroKernel
from .errors import InputError
from .launch import Environment, Launch

# The resolvers live with the Scenario that uses them, the integration defaults and SCALE_NAMES
# in _inputs (shared with the batch engine); all stay importable from here, where they were.
from .scenario import (
    GeometryWarning,
    KernelModel,
    Scenario,
    fit_to_ring,
    flight_parameters,
    resolve_aero,
    resolve_ring,
)
from .validity import check_along_flight

__all__ = [
    "DEFAULT_DT",
    "DEFAULT_MAX_STEP",
    "DEFAULT_MAX_STEPS",
    "DEFAULT_RTOL",
    "DEFAULT_T_MAX",
    "SCALE_NAMES",
    "Flight",
    "GeometryWarning",
    "KernelModel",
    "Scenario",
    "fit_to_ring",
    "flight_parameters",
    "resolve_aero",
    "resolve_ring",
    "simulate",
]


def simulate(
    ring: Scenario | object = "xzylo-painted",
    launch: Launch | None = None,
    aero="k-omega-sst",
    env: Environment | None = None,
    method: str = "rk45",
    *,
    dt: float | None = None,
    rtol: float | None = None,
    max_step: float | None = None,
    t_max: float = DEFAULT_T_MAX,
    max_steps: int = DEFAULT_MAX_STEPS,
    scales: dict | None = None,
    dynamics: str = "gyroscopic",
) -> Flight:
    """Fly one launch until the tip touches the ground.

    Parameters
    ----------
    ring : Scenario, Ring, Body or str
        A :class:`~ringwing.scenario.Scenario` (everything resolved; then no other argument is
        given), or the body, or a preset name (``"xzylo"``, ``"xzylo-painted"``).
    launch : Launch
        Launch conditions.
    aero : str, AeroModel, path or None
        ``"k-omega-sst"`` (default), ``"transition-sst"``, an analytic model
        name (``"ribner-pivko"``, ``"weissinger"``, ``"tarr"``), a CSV table
        path, an :class:`ringwing.aero.AeroModel`, or ``"none"`` for the
        reference parabola.
    env : Environment, optional
        The air; default the paper's 20 C values.
    method : str
        ``"rk45"`` (adaptive, default), ``"euler"`` (the paper's), ``"ab2"``,
        ``"ab3"``, ``"rk4"``.
    dt : float, optional
        Time step of the fixed-step methods, s (default 1e-3); an error with
        ``rk45``, and beyond the method's stability bound for the launch
        (:func:`ringwing.validity.fixed_step_limits`).
    rtol : float, optional
        Relative tolerance of ``rk45`` (default 1e-6); an error with a
        fixed-step method.
    max_step : float, optional
        Largest ``rk45`` step, s (default 0.05); an error with a fixed-step
        method.
    t_max : float
        Give up after this time aloft, s.
    max_steps : int
        Give up after this many steps (``termination = "max_steps"``).
    scales : dict, optional
        Multipliers of ``"cl"``, ``"cd"``, ``"cop"`` and ``"shear"`` (the
        wall shear stress), for uncertainty studies.
    dynamics : str
        ``"gyroscopic"`` (default): the paper's model, the angular momentum kept on the axis
        ('Basic Mechanics').  ``"rigid"``: the full rigid body, its orientation a quaternion and
        Euler's equations with the axisymmetric inertia tensor (:mod:`ringwing.core.rigid`); it
        nutates, flies a launch's wobble (:attr:`ringwing.Launch.aoa_rate_deg_s`) and holds at
        low spin.  Its states have 13 entries, the quaternion last.

    Returns
    -------
    Flight
        ``termination`` says how it ended: ``"landed"``, or why it stopped
        early (docs/validity.md), e.g. ``"unphysical"`` when a step gained
        energy or spin that no force or torque of the model supplies.

    Raises
    ------
    ValueError
        For a bad input, naming the field, its value and what is allowed;
        also for a flight outside the model's validity where the result
        could not mean anything (Mach above 0.3, a scale factor outside
        [0.1, 10], a fixed ``dt`` beyond its method's stability bound;
        :mod:`ringwing.validity`).

    Warns
    -----
    ringwing.validity.ValidityWarning
        For a flight outside the range of the model's data or theory that
        still says something (:mod:`ringwing.validity`).
    """
    from .core.integrators import integrate_diagnosed

    if isinstance(ring, Scenario):
        scenario = ring
        given = {
            "launch": launch is not None, "aero": aero != "k-omega-sst", "env": env is not None,
            "method": method != "rk45", "dt": dt is not None, "rtol": rtol is not None,
            "max_step": max_step is not None, "t_max": t_max != DEFAULT_T_MAX,
            "max_steps": max_steps != DEFAULT_MAX_STEPS, "scales": scales is not None,
            "dynamics": dynamics != "gyroscopic",
        }  # fmt: skip
        extra = [name for name, is_given in given.items() if is_given]
        if extra:
            raise ValueError(
                f"{extra[0]}: a Scenario carries its own {', '.join(extra)}; give them to "
                "Scenario.resolve, or fly scenario.with_launch(...) for another launch"
            )
    else:
        scenario = Scenario.resolve(
            ring, launch, aero, env, method, dt=dt, rtol=rtol, max_step=max_step, t_max=t_max,
            max_steps=max_steps, scales=scales, dynamics=dynamics,
        )  # fmt: skip
    # refusals and ValidityWarnings before any work: docs/validity.md
    scenario.check(stacklevel=2)
    settings, kernel, params, y0 = scenario.settings, scenario.kernel, scenario.params, scenario.y0
    # the diagnostics its derivatives were computed with come along: the summary and the table
    # need them, and they are the ones Flight.diagnostics would compute again (bit for bit)
    t, states, derivatives, diagnostics, status = integrate_diagnosed(
        lay.METHODS[settings["method"]],
        y0,
        params,
        kernel,
        settings["dt"],
        settings["rtol"],
        settings["max_step"],
        settings["t_max"],
        settings["max_steps"],
    )
    if len(t) == 1 and status not in (lay.LANDED, lay.UNPHYSICAL, lay.NOT_GYROSCOPIC):
        _raise_for_initial_state(status, scenario.launch, kernel)
    # where the flight left the model's data after its launch: ValidityWarnings (docs/validity.md)
    left_data = check_along_flight(
        t, diagnostics, params, kernel, scenario.aero, landed=status == lay.LANDED, stacklevel=2,
        gyroscopic=scenario.dynamics == "gyroscopic",
    )  # fmt: skip
    return Flight(
        t,
        states,
        derivatives,
        int(status),
        body=scenario.body,
        ring=scenario.ring,
        launch=scenario.launch,
        env=scenario.env,
        aero=scenario.aero,
        params=params,
        kernel=kernel,
        settings=settings,
        diagnostics=diagnostics,
        dynamics=scenario.dynamics,
        left_data=left_data,
    )


def _raise_for_initial_state(status: int, launch: Launch, kernel: AeroKernel) -> None:
    """Explain why a flight could not take its first step."""
    if status == lay.AOA_OUT_OF_MODEL:
        limit = math.degrees(kernel.scalars[AOA_MAX])
        raise InputError(
            "aoa_deg",
            f"the launch's angle of attack {show(abs(launch.aoa_deg))} deg is outside the "
            f"aerodynamic model, which covers 0 to {limit:g} deg",
        )
    if status == lay.NON_FINITE:
        raise ValueError(f"launch: {launch!r} gives non-finite forces at release (speed or spin too large)")
    raise ValueError(f"launch: the flight could not start ({lay.TERMINATION[status]})")


class Flight:
    """The result of :func:`simulate`.

    Attributes
    ----------
    t : ndarray, shape (n,)
        Stored times, s (the integrator's steps; the last is the touchdown).
    states, derivatives : ndarray, shape (n, 9) or (n, 13)
        ``(P_COM, v, L)`` (m, m/s, kg m^2/s) and its time derivative at ``t``; the full rigid
        body's have its orientation quaternion ``(w, x, y, z)`` after them.
    dynamics : str
        ``"gyroscopic"`` or ``"rigid"`` (:func:`simulate`).
    termination : str
        ``"landed"`` or why the flight stopped early.
    left_data : list of dict
        Where the flight left the model's data after its launch (Reynolds number, spin, angle of
        attack; :func:`ringwing.validity.check_along_flight`, which also warns): each with
        ``field``, ``quantity``, ``spans`` (``(start_s, end_s)`` pairs) and ``extreme``.
    """

    def __init__(
        self,
        t,
        states,
        derivatives,
        status,
        *,
        body,
        ring,
        launch,
        env,
        aero,
        params,
        kernel,
        settings,
        diagnostics=None,
        dynamics="gyroscopic",
        left_data=(),
    ):
        if diagnostics is not None:  # the integrator's own (see the property)
            self.__dict__["diagnostics"] = diagnostics
        self.t = t
        self.states = states
        self.derivatives = derivatives
        self.status = status
        self.termination = lay.TERMINATION[status]
        self.body = body
        self.ring = ring
        self.launch = launch
        self.env = env
        self.aero = aero
        self.params = params
        self.kernel = kernel
        self.settings = settings
        self.dynamics = dynamics
        self.left_data = list(left_data)

    def __repr__(self) -> str:
        return (
            f"<Flight {self.aero_name} {self.settings['method']}: {self.termination} after "
            f"{self.t[-1]:.3f} s, {len(self.t)} steps>"
        )

    @property
    def aero_name(self) -> str:
        """Name of the aerodynamic model (``"none"`` for the parabola)."""
        return "none" if self.aero is None else self.aero.name

    @property
    def nutation_deg(self) -> np.ndarray:
        """Angle between the angular momentum and the axis at ``t``, degrees (0 for the gyroscopic model)."""
        if self.dynamics == "gyroscopic":
            return np.zeros(len(self.t))
        momentum = self.states[:, lay.LX : lay.LZ + 1]
        axis = self.diagnostics[:, lay.D_AXIS_X : lay.D_AXIS_Z + 1]
        along = np.abs(np.einsum("ij,ij->i", momentum, axis))
        across = np.linalg.norm(np.cross(momentum, axis), axis=1)
        return np.degrees(np.arctan2(across, along))

    @property
    def landed(self) -> bool:
        """True when the flight ended on the ground."""
        return self.status == lay.LANDED

    @cached_property
    def diagnostics(self) -> np.ndarray:
        """The diagnostic vector (:mod:`ringwing.core.layout`) at every stored time.

        :func:`simulate` gives the flight the diagnostics its integrator kept
        (:func:`ringwing.core.integrators.integrate_diagnosed`); without them they are computed
        from the states, to the same numbers.
        """
        from .core.interpolation import diagnostics

        return diagnostics(self.states, self.params, self.kernel)

    @cached_property
    def data(self):
        """Every quantity of fig:allResultPlots a-o and more, as a pandas DataFrame.

        Columns carry their unit in the name; :data:`ringwing.results.COLUMNS`
        describes each.
        """
        from .results import flight_table

        return flight_table(self.t, self.states, self.diagnostics)

    def resample(self, dt: float):
        """The flight table on a uniform time grid of step ``dt`` (s), Hermite-interpolated."""
        dt = check.positive("dt", dt, " s")
        return self._table_at(np.append(np.arange(0.0, self.t[-1], dt), self.t[-1]))

    def _table_at(self, t_new: np.ndarray):
        """The flight table at non-decreasing times inside the flight (the batch sampler's functions)."""
        from .core.interpolation import diagnostics, resample
        from .results import flight_table

        states = resample(self.t, self.states, self.derivatives, t_new)
        return flight_table(t_new, states, diagnostics(states, self.params, self.kernel))

    #: What :meth:`at` does with a time outside the flight.
    OUTSIDE = ("error", "nan", "freeze")

    def at(self, times, *, outside: str = "error"):
        """The flight table at arbitrary times (s since release), Hermite-interpolated.

        The same interpolant and diagnostics as :meth:`resample` and the batch
        engine's sampling (:func:`ringwing.analysis.simulate_many` with
        ``t_grid``), so an observation's frame times can be compared with the
        model directly.

        Parameters
        ----------
        times : float or array_like
            Times since release, s, in any order (a row per time, in the order given).
        outside : {"error", "nan", "freeze"}
            A time before the release or after the flight's end (its
            touchdown): a ValueError naming it (default); a row of NaN (``t_s``
            kept); or the release or end values, as the batch engine keeps them
            (the ring lies where it landed).

        Returns
        -------
        pandas.DataFrame
            The columns of :data:`ringwing.results.COLUMNS`, one row per time.
        """
        if outside not in self.OUTSIDE:
            raise ValueError(f"outside: {outside!r} is not allowed; choose one of {', '.join(self.OUTSIDE)}")
        try:
            t = np.atleast_1d(np.array(times, dtype=float))
        except (TypeError, ValueError):
            raise ValueError(
                f"times: {show(times)} is not allowed; numbers (s since release) are required"
            ) from None
        if t.ndim != 1 or not np.all(np.isfinite(t)):
            raise ValueError(f"times: {show(times)} is not allowed; a list of finite times (s) is required")
        out_of_flight = (t < self.t[0]) | (t > self.t[-1])
        if outside == "error" and out_of_flight.any():
            bad = float(t[np.argmax(out_of_flight)])
            raise ValueError(
                f"times: {show(bad)} s is outside the flight, which lasts from {show(self.t[0])} to "
                f"{show(self.t[-1])} s; pass outside='nan' or outside='freeze' to allow it"
            )
        order = np.argsort(t, kind="stable")
        table = self._table_at(np.clip(t[order], self.t[0], self.t[-1]))
        table.index = order
        table = table.sort_index()
        table["t_s"] = t
        if outside == "nan" and out_of_flight.any():
            table.loc[out_of_flight, table.columns != "t_s"] = np.nan
        return table.reset_index(drop=True)

    def summary(self) -> dict:
        """Distance, time aloft, heights, drift, torque flips and flight phases.

        See :func:`ringwing.results.summarize` for the definitions.
        """
        from .results import summarize

        return summarize(self)

    def parabola(self, n: int = 200):
        """The reference parabola (no aerodynamic forces) of the same launch, in closed form.

        Parameters
        ----------
        n : int
            Number of equally spaced times from release to its touchdown.

        Returns
        -------
        pandas.DataFrame
            Columns ``t_s, x_m, y_m, z_m, vx_m_s, vy_m_s, vz_m_s, speed_m_s,
            velocity_angle_deg``.
        """
        from .results import kinematics_table

        y0 = self.states[0]
        t_land = closed_form.landing_time(self.launch.height, y0[lay.VZ], self.env.gravity)
        t = np.linspace(0.0, t_land, int(n))
        return kinematics_table(t, closed_form.states(y0, self.env.gravity, t))

    def to_csv(self, path, dt: float | None = None) -> Path:
        """Write the flight table (resampled to ``dt`` when given) as CSV."""
        path = Path(path)
        table = self.data if dt is None else self.resample(dt)
        table.to_csv(path, index=False, float_format="%.9g")
        return path

    def to_json(self, path=None, include_data: bool = False) -> str:
        """The summary (and optionally the flight table) as JSON; written to ``path`` if given."""
        payload = self.summary()
        if include_data:
            payload["data"] = {k: v.tolist() for k, v in self.data.items()}
        text = json.dumps(payload, indent=2, allow_nan=False)
        if path is not None:
            Path(path).write_text(text + "\n")
        return text
