"""Global sensitivity: Sobol indices of distance, time aloft and drift (SALib).

Section 'Sideways Drift' of the paper claims that the COM position is the
most sensitive parameter for the drift; :func:`sobol_indices` measures it
over the uncertainty ranges of every parameter at once (variance-based,
Saltelli/Sobol sampling), where the corridor only looks at one at a time.
"""

from __future__ import annotations

import dataclasses

from ..errors import InputError, MissingExtra
from ..scenario import study_arguments
from .batch import MAX_FLIGHTS, simulate_many
from .outcome import FlightsDidNotLand
from .uncertainty import NORMAL_SIGMAS, check_uncertainties, study_inputs

DEFAULT_OUTPUTS = ("distance_m", "time_aloft_s", "drift_m")
#: Smallest base sample: below it the indices are noise (their confidence half-widths exceed 1).
MIN_N_BASE = 16

#: The bootstrap's seed for the study seed 0, which SALib would take for no seed at all.
BOOTSTRAP_SEED_FOR_0 = 2**32


@dataclasses.dataclass
class SensitivityResult:
    """Sobol indices.

    Attributes
    ----------
    indices : pandas.DataFrame
        One row per output and parameter: ``S1``, ``S1_conf``, ``ST``,
        ``ST_conf`` (confidence half-widths at 95 % from SALib's bootstrap).
    n_flights : int
    """

    indices: object
    n_flights: int
    seed: int

    def most_sensitive(self, output: str) -> str:
        """The parameter with the largest total index for ``output``."""
        rows = self.indices[self.indices["output"] == output]
        if rows.empty:
            raise ValueError(f"output: {output!r} was not analysed")
        return str(rows.loc[rows["ST"].idxmax(), "parameter"])

    def to_dict(self) -> dict:
        """JSON-ready: the indices and the most sensitive parameter per output."""
        outputs = list(dict.fromkeys(self.indices["output"]))
        return {
            "n_flights": self.n_flights,
            "seed": self.seed,
            "indices": self.indices.to_dict(orient="records"),
            "most_sensitive": {o: self.most_sensitive(o) for o in outputs},
        }


def sobol_indices(
    ring="xzylo-painted",
    launch=None,
    aero="k-omega-sst",
    env=None,
    method: str = "rk45",
    *,
    uncertainties: dict | None = None,
    n_base: int = 256,
    seed: int = 0,
    outputs=DEFAULT_OUTPUTS,
    distribution: str = "normal",
    **batch_kwargs,
) -> SensitivityResult:
    """First-order and total Sobol indices of the outputs to every uncertain parameter.

    Parameters
    ----------
    uncertainties : dict, optional
        Parameter -> one-sigma (normal) or half-width (uniform); default the
        paper's (:func:`~ringwing.analysis.parameters.paper_uncertainties`).
    n_base : int
        Base sample size, a power of two (Sobol sequence) >= 16; the study flies
        ``n_base * (k + 2)`` flights for ``k`` parameters, at most
        :data:`~ringwing.analysis.batch.MAX_FLIGHTS`.
    seed : int
        Scrambling seed of the Sobol sequence and of the bootstrap.
    outputs : sequence of str
        Summary columns (:meth:`~ringwing.analysis.batch.BatchResult.columns`).
    distribution : {"normal", "uniform"}
    """
    # a Scenario in place of ring, launch, aero, env, method and the integration settings
    ring, launch, aero, env, method, batch_kwargs = study_arguments(
        ring, launch, aero, env, method, batch_kwargs
    )
    import pandas as pd

    try:
        from SALib.analyze import sobol as sobol_analyze
        from SALib.sample import sobol as sobol_sample
    except ImportError:  # pragma: no cover - depends on the environment
        raise MissingExtra('Sobol indices need SALib: pip install "ringwing[sensitivity]"') from None
    if (
        isinstance(n_base, bool)
        or not isinstance(n_base, int)
        or n_base < MIN_N_BASE
        or n_base & (n_base - 1)
    ):
        raise InputError("n_base", f"{n_base!r} is not allowed; it must be a power of two >= {MIN_N_BASE}")
    if distribution not in ("normal", "uniform"):
        raise ValueError(f"distribution: {distribution!r}; allowed: 'normal', 'uniform'")
    nominal, uncertainties, known = study_inputs(ring, launch, aero, env, uncertainties)
    sigmas = NORMAL_SIGMAS if distribution == "normal" else 1.0
    uncertainties = check_uncertainties(nominal, uncertainties, sigmas=sigmas, known=known)
    uncertainties = {k: v for k, v in uncertainties.items() if v > 0}  # a zero delta has no variance
    if len(uncertainties) < 2:
        raise ValueError("uncertainties: Sobol indices need at least two uncertain parameters")
    names = list(uncertainties)
    # The cap of every study, checked before SALib samples anything: its sampler alone took
    # 192 GiB for n_base = 2**30, and n_base = 2**22 ran on for hours before the first flight.
    n_flights = n_base * (len(names) + 2)
    if n_flights > MAX_FLIGHTS:
        largest = 1 << ((MAX_FLIGHTS // (len(names) + 2)).bit_length() - 1)  # a power of two
        raise InputError(
            "n_base",
            f"{n_base} is not allowed; with {len(names)} uncertain parameters the study flies "
            f"n_base x {len(names) + 2} = {n_flights} flights, at most {MAX_FLIGHTS}: "
            f"n_base at most {largest}"
        )
    # shape parameters of a family of tables are uniform over their range (uncertainty.TABLE_TERM)
    uniform = [distribution == "uniform" or known[k].kind == "aero" for k in names]
    bounds = [
        ([nominal[k] - uncertainties[k], nominal[k] + uncertainties[k]] if u
         else [nominal[k], uncertainties[k]])
        for k, u in zip(names, uniform, strict=True)
    ]  # fmt: skip
    dists = ["unif" if u else "norm" for u in uniform]
    problem = {"num_vars": len(names), "names": names, "bounds": bounds, "dists": dists}
    samples = sobol_sample.sample(problem, n_base, calc_second_order=False, seed=seed)
    batch = simulate_many(
        ring,
        launch,
        aero,
        env,
        method,
        values={k: samples[:, i] for i, k in enumerate(names)},
        **batch_kwargs,
    )
    if not batch.landed.all():
        raise FlightsDidNotLand(
            f"uncertainties: {int((~batch.landed).sum())} of {batch.n} sampled flights did not land; "
            "narrow the ranges",
            batch,
        )
    rows = []
    # SALib's analyze takes a seed of 0 for no seed (``if seed:``) and bootstraps with numpy's global
    # generator, so the default seed's confidence intervals changed from run to run; 0 gets a
    # fixed seed of its own (other seeds bootstrap as before)
    bootstrap_seed = seed if seed else BOOTSTRAP_SEED_FOR_0
    for output in outputs:
        y = batch.column(output)
        si = sobol_analyze.analyze(
            problem, y, calc_second_order=False, seed=bootstrap_seed, print_to_console=False
        )
        for i, name in enumerate(names):
            rows.append(
                {
                    "output": output,
                    "parameter": name,
                    "S1": float(si["S1"][i]),
                    "S1_conf": float(si["S1_conf"][i]),
                    "ST": float(si["ST"][i]),
                    "ST_conf": float(si["ST_conf"][i]),
                }
            )
    return SensitivityResult(pd.DataFrame(rows), batch.n, seed)


__all__ = ["SensitivityResult", "sobol_indices"]
