"""Studies: many flights at once, uncertainty, sensitivity, sweeps and optimum search.

Everything here stands on :func:`simulate_many`, the batch engine.  The
heavy parts (SALib, dask, pyarrow) are imported only by the functions that
need them.
"""

from importlib import import_module

_EXPORTS = {
    "simulate_many": ".batch",
    "BatchResult": ".batch",
    "PARAMETERS": ".parameters",
    "paper_uncertainties": ".parameters",
    "corridor": ".uncertainty",
    "monte_carlo": ".uncertainty",
    "sobol_indices": ".sensitivity",
    "sweep": ".sweeps",
    "launch_angle_study": ".sweeps",
    "initial_aoa_study": ".sweeps",
    "optimize": ".optimum",
    "save_table": ".io",
    "load_table": ".io",
    "run_tasks": ".execution",
}

__all__ = sorted(_EXPORTS)


def __getattr__(name):
    if name in _EXPORTS:
        value = getattr(import_module(_EXPORTS[name], __name__), name)
        globals()[name] = value
        return value
    raise AttributeError(f"module 'ringwing.analysis' has no attribute {name!r}")
