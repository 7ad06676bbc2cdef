"""Theory against experiment: one simulated flight beside one observed flight.

Section 'Comparison between Theory and Experiment' of the paper lays observed quantities over the
predicted ones with both error margins (fig:allResultPlots, fig:AoAComparison_xz) and marks where
the torque flips (fig:AoAComparison_xy, fig:ComparisonColorDrift).  Here the same comparison is a
set of numbers.

The observed flight is a table (a pandas DataFrame, or any object with one as ``.data``, such as
:class:`ringwing.plotting.Observed`) with ``t_s`` (time since launch) and launch-frame columns
named as the flight table names them (``x_m``, ``z_m``, ``vx_m_s``, ``speed_m_s``...), each with
its one-sigma uncertainty ``sigma_<column>`` where known.  The simulated flight is sampled at the
observed times (:meth:`ringwing.flight.Flight.at`): the same time base, no interpolation of the
observation.

Per quantity (:func:`metrics`), over the observed samples that lie inside the simulated flight
(release to touchdown; the others are counted as ``n_outside_flight``; an observation with no
sample inside is refused):

* without uncertainties: ``rmse`` and ``max_deviation`` (simulated minus observed, the largest in
  magnitude, with its time);
* with them (finite and >= 0 on every compared sample, else an error; a sigma of 0 leaves these
  two None): ``chi2_per_point`` (mean squared deviation in units of the observation's sigma),
  ``fraction_within_sigma`` (|deviation| <= sigma), and with a corridor
  (:func:`ringwing.analysis.corridor`) ``fraction_in_corridor`` (lower <= observed <= upper) and
  ``fraction_in_joint_margin``: |observed - nominal| <= sqrt(h^2 + sigma^2), h the corridor's
  half-width on the observation's side (upper - nominal above the nominal, nominal - lower below),
  both margins being independent one-sigma widths added in quadrature.

:func:`landing_error` gives the time-aloft and landing-point errors, :func:`observed_torque_flips`
the sign changes of the smoothed lateral acceleration with an uncertainty interval
(:mod:`.flips`), and :func:`compare` all of it at once.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ..errors import InputError
from .flips import lateral_acceleration_flips, observed_torque_flips
from .observed import observed_table

SIGMA_PREFIX = "sigma_"
#: What :func:`quantity_metrics` gives per quantity (None where it has no data).
METRICS = (
    "quantity",
    "n",
    "n_outside_flight",
    "rmse",
    "max_deviation",
    "t_max_deviation_s",
    "chi2_per_point",
    "fraction_within_sigma",
    "fraction_in_corridor",
    "fraction_in_joint_margin",
)
#: Keys of a measured touchdown (:func:`landing_error`).
LANDING_KEYS = ("time_aloft_s", "landing_x_m", "landing_y_m")


def quantities_of(observed, flight_columns) -> list[str]:
    """The observed columns that the flight table also has (``t_s`` and ``sigma_*`` excluded)."""
    table = observed_table(observed)
    return [c for c in table.columns if c != "t_s" and not c.startswith(SIGMA_PREFIX) and c in flight_columns]


def overlay(flight, observed, quantity: str):
    """One simulated quantity beside the observed one at the observed times.

    Parameters
    ----------
    flight : ringwing.flight.Flight
    observed : DataFrame or object with ``.data``
        See the module docstring.
    quantity : str
        A column of both (``"z_m"``, ``"vx_m_s"``, ...).

    Returns
    -------
    pandas.DataFrame
        ``t_s``, ``observed``, ``sigma`` (NaN where not given), ``simulated``, ``deviation``
        (simulated minus observed) and ``aloft`` (the time lies inside the simulated flight; outside
        it the simulated value is the release or touchdown value).
    """
    import pandas as pd

    from ..results import COLUMNS

    table = observed_table(observed)
    if quantity not in table.columns:
        observed_names = quantities_of(table, COLUMNS)
        raise ValueError(f"quantity: {quantity!r} is not observed; observed are {observed_names}")
    if quantity not in COLUMNS or quantity == "t_s":
        allowed = ", ".join(c for c in COLUMNS if c != "t_s")
        raise ValueError(f"quantity: {quantity!r} is not a flight-table column; allowed: {allowed}")
    t = table["t_s"].to_numpy(dtype=float)
    values = table[quantity].to_numpy(dtype=float)
    sigma_name = SIGMA_PREFIX + quantity
    sigma = np.full(t.shape, np.nan)
    if sigma_name in table.columns:
        sigma = table[sigma_name].to_numpy(dtype=float)
    simulated = flight.at(t, outside="freeze")[quantity].to_numpy()
    aloft = (t >= flight.t[0]) & (t <= flight.t[-1])
    return pd.DataFrame(
        {
            "t_s": t,
            "observed": values,
            "sigma": sigma,
            "simulated": simulated,
            "deviation": simulated - values,
            "aloft": aloft,
        }
    )


def _corridor_at(corridor, quantity: str, t):
    """Nominal, lower and upper of a corridor at times ``t`` (NaN outside its grid)."""
    grid = corridor.nominal["t_s"].to_numpy()
    out = []
    for table in (corridor.nominal, corridor.lower, corridor.upper):
        out.append(np.interp(t, grid, table[quantity].to_numpy(), left=np.nan, right=np.nan))
    return out


def _rms(values: np.ndarray) -> float:
    """Root mean square, scaled by the largest magnitude so that squares of 1e200 do not overflow."""
    largest = float(np.max(np.abs(values)))
    if largest == 0 or not math.isfinite(largest):
        return largest
    return largest * float(np.sqrt(np.mean((values / largest) ** 2)))


def _check_sigma(sigma: np.ndarray, t: np.ndarray, quantity: str) -> None:
    """Every sigma of a compared sample is a finite number >= 0 (NaN or negative is refused)."""
    bad = ~(np.isfinite(sigma) & (sigma >= 0))
    if bad.any():
        i = int(np.argmax(bad))
        raise InputError(
            SIGMA_PREFIX + quantity,
            f"{float(sigma[i])!r} at t = {float(t[i]):g} s is not allowed; a one-sigma uncertainty is a "
            "finite number >= 0 on every observed sample (leave the column out where it is not known)",
            value=float(sigma[i]),
            allowed="a finite number >= 0",
        )


def _float(value):
    return None if value is None or not math.isfinite(value) else float(value)


def quantity_metrics(flight, observed, quantity: str, corridor=None) -> dict:
    """The metrics of one quantity (module docstring); None where a metric has no data."""
    o = overlay(flight, observed, quantity)
    used = o[o["aloft"] & np.isfinite(o["observed"])]
    dev = used["deviation"].to_numpy()
    out = dict.fromkeys(METRICS)
    out.update(quantity=quantity, n=int(dev.size), n_outside_flight=int((~o["aloft"]).sum()))
    if dev.size == 0:
        return out
    worst = int(np.argmax(np.abs(dev)))
    out.update(
        rmse=_rms(dev),
        max_deviation=float(dev[worst]),
        t_max_deviation_s=float(used["t_s"].iloc[worst]),
    )
    sigma = used["sigma"].to_numpy()
    if SIGMA_PREFIX + quantity in observed_table(observed).columns:
        _check_sigma(sigma, used["t_s"].to_numpy(), quantity)
        if np.all(sigma > 0):  # a sigma of 0 (an exact observation) has no chi2: None, not a partial one
            with np.errstate(over="ignore"):  # deviations of 1e308 over a sigma of 1e-300: an infinite chi2
                ratio = np.abs(dev) / sigma
                out["chi2_per_point"] = float(np.mean(ratio**2))
            out["fraction_within_sigma"] = float(np.mean(np.abs(dev) <= sigma))
    if corridor is not None and quantity in corridor.nominal.columns:
        nominal, lower, upper = _corridor_at(corridor, quantity, used["t_s"].to_numpy())
        obs = used["observed"].to_numpy()
        inside_grid = np.isfinite(nominal)
        if inside_grid.any():
            n, lo, hi, ob = nominal[inside_grid], lower[inside_grid], upper[inside_grid], obs[inside_grid]
            out["fraction_in_corridor"] = float(np.mean((ob >= lo) & (ob <= hi)))
            half = np.where(ob >= n, hi - n, n - lo)
            s = np.where(np.isfinite(sigma[inside_grid]), sigma[inside_grid], 0.0)
            out["fraction_in_joint_margin"] = float(np.mean(np.abs(ob - n) <= np.sqrt(half**2 + s**2)))
    return out


def metrics(flight, observed, quantities=None, corridor=None) -> dict:
    """:func:`quantity_metrics` of every quantity (default: every observed flight-table column)."""
    from ..results import COLUMNS

    names = quantities_of(observed, COLUMNS) if quantities is None else list(quantities)
    if not names:
        raise ValueError(
            f"observed: none of its columns {list(observed_table(observed).columns)} is a flight-table column"
        )
    if corridor is not None and not all(hasattr(corridor, k) for k in ("nominal", "lower", "upper")):
        raise InputError(
            "corridor",
            f"{corridor!r} is not a corridor; give the result of ringwing.analysis.corridor() or None",
            value=corridor,
            allowed="a CorridorResult or None",
        )
    t = observed_table(observed)["t_s"].to_numpy(dtype=float)
    if not np.any((t >= flight.t[0]) & (t <= flight.t[-1])):
        raise InputError(
            "observed",
            f"no observed sample lies inside the simulated flight ({flight.t[0]:g} to {flight.t[-1]:g} s): "
            f"the observed times run from {t[0]:g} to {t[-1]:g} s; is t_s counted from the launch?",
            allowed="observed times that overlap the simulated flight",
        )
    return {name: quantity_metrics(flight, observed, name, corridor) for name in names}


def landing_error(flight, observed=None, landing: dict | None = None) -> dict:
    """Time-aloft and landing-point errors, simulated minus observed.

    Parameters
    ----------
    flight : ringwing.flight.Flight
        Landed.
    observed : DataFrame, optional
        Without ``landing``, the observed touchdown is its last sample (time, and ``x_m``/``y_m``
        where observed): footage that ends where the ring lands, to within a frame.
    landing : dict, optional
        ``time_aloft_s``, ``landing_x_m``, ``landing_y_m`` (any of them) as measured, e.g. the
        paper's distances (``landing_x_m`` = the launch distance) and times aloft.

    Returns
    -------
    dict
        ``observed`` (what was taken as the touchdown), ``time_aloft_error_s``,
        ``landing_x_error_m``, ``landing_y_error_m`` and ``landing_error_m`` (the distance between
        the landing points over the coordinates known); None where not known.
    """
    summary = flight.summary()
    if summary["termination"] != "landed":
        raise ValueError(f"flight: it did not land ({summary['termination']}); no landing to compare")
    if landing is None:
        if observed is None:
            raise ValueError("landing: give the observed landing or an observed table")
        table = observed_table(observed)
        last = table.iloc[-1]
        landing = {"time_aloft_s": float(last["t_s"])}
        for axis in ("x", "y"):
            if f"{axis}_m" in table.columns and math.isfinite(float(last[f"{axis}_m"])):
                landing[f"landing_{axis}_m"] = float(last[f"{axis}_m"])
    unknown = set(landing) - set(LANDING_KEYS)
    if unknown:
        raise ValueError(f"landing: unknown key(s) {sorted(unknown)}; allowed: {', '.join(LANDING_KEYS)}")
    out = {
        "observed": dict(landing),
        "time_aloft_error_s": None,
        "landing_x_error_m": None,
        "landing_y_error_m": None,
        "landing_error_m": None,
    }
    if "time_aloft_s" in landing:
        out["time_aloft_error_s"] = summary["time_aloft_s"] - float(landing["time_aloft_s"])
    squares = []
    for axis in ("x", "y"):
        key = f"landing_{axis}_m"
        if key in landing:
            out[f"landing_{axis}_error_m"] = summary[key] - float(landing[key])
            squares.append(out[f"landing_{axis}_error_m"])
    if squares:
        out["landing_error_m"] = math.hypot(*squares)  # no square overflows, for errors up to 1e308 m
    return out


def simulated_flips(flight) -> dict:
    """The simulated torque flips (COP passes COM) and sign changes of the lateral acceleration.

    The observation shows only the second.  For launch 1 it follows the first by 0.8 ms: the
    velocity follows the ring axis closely (section 'Late Flight and Second Drop'), so the sideways
    lift goes with the axis's rate of turn, which the torque sets.
    """
    table = flight.data
    flips = [{"t_s": f["t_s"], "x_m": f["x_m"], "y_m": f["y_m"]} for f in flight.summary()["torque_flips"]]
    return {
        "torque_flips": flips,
        "lateral_acceleration_flips": lateral_acceleration_flips(
            table["t_s"].to_numpy(), table["ay_m_s2"].to_numpy(), table["x_m"].to_numpy()
        ),
    }


@dataclass
class Comparison:
    """A simulated flight against an observed one (:func:`compare`).

    Attributes
    ----------
    metrics : dict
        Quantity -> :func:`quantity_metrics`.
    landing : dict
        :func:`landing_error`.
    observed_flips : list of dict
        :func:`observed_torque_flips` (empty without an observed ``y_m``).
    simulated_flips : dict
        :func:`simulated_flips`.
    corridor : bool
        Whether the corridor fractions were computed.
    label : str
    """

    metrics: dict
    landing: dict
    observed_flips: list
    simulated_flips: dict
    corridor: bool = False
    label: str = "observed"
    notes: list = field(default_factory=list)

    def to_dict(self) -> dict:
        """JSON-ready numbers (None for what is not known)."""

        def clean(value):
            if isinstance(value, dict):
                return {k: clean(v) for k, v in value.items()}
            if isinstance(value, list | tuple):
                return [clean(v) for v in value]
            if isinstance(value, float | np.floating):
                return _float(float(value))
            if isinstance(value, np.integer | np.bool_):
                return value.item()
            return value

        return clean(
            {
                "label": self.label,
                "metrics": self.metrics,
                "landing": self.landing,
                "observed_torque_flips": self.observed_flips,
                "simulated": self.simulated_flips,
                "corridor": self.corridor,
                "notes": self.notes,
            }
        )


def compare(flight, observed, *, quantities=None, corridor=None, landing=None, label=None) -> Comparison:
    """Everything of the module docstring for one flight and one observation.

    Parameters
    ----------
    flight : ringwing.flight.Flight
    observed : DataFrame or object with ``.data`` (and ``.label``)
    quantities : list of str, optional
        Default: every observed flight-table column.
    corridor : ringwing.analysis.uncertainty.CorridorResult, optional
        The prediction's corridor, for the fractions inside it and inside the joint margin.
    landing : dict, optional
        The measured touchdown (:func:`landing_error`); default the last observed sample.
    label : str, optional
    """
    table = observed_table(observed)
    notes = []
    flips = []
    if "y_m" in table.columns:
        try:
            flips = observed_torque_flips(table)
        except ValueError as exc:  # too few or unevenly spaced samples: said, not hidden
            notes.append(f"observed torque flips: {exc}")
    landed = flight.landed
    if not landed:
        notes.append(f"the simulated flight did not land ({flight.termination}): no landing error")
    return Comparison(
        metrics=metrics(flight, table, quantities, corridor),
        landing=landing_error(flight, table, landing) if landed else {},
        observed_flips=flips,
        simulated_flips=simulated_flips(flight),
        corridor=corridor is not None,
        label=label or str(getattr(observed, "label", "observed")),
        notes=notes,
    )
