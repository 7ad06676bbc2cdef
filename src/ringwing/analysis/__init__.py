"""Studies: many flights at once, uncertainty, sensitivity, sweeps and optimum search.

Everything here stands on :func:`simulate_many`, the batch engine.  The
heavy parts (SALib, dask, pyarrow) are imported only by the functions that
need them.
"""

from importlib import import_module
from typing import TYPE_CHECKING

if TYPE_CHECKING:  # the names as static tools (type checkers, the API reference) see them; never run
    from .batch import BatchResult as BatchResult
    from .batch import simulate_many as simulate_many
    from .execution import run_tasks as run_tasks
    from .io import load_table as load_table
    from .io import save_table as save_table
    from .optimum import optimize as optimize
    from .parameters import PARAMETERS as PARAMETERS
    from .parameters import paper_uncertainties as paper_uncertainties
    from .sensitivity import sobol_indices as sobol_indices
    from .sweeps import initial_aoa_study as initial_aoa_study
    from .sweeps import launch_angle_study as launch_angle_study
    from .sweeps import sweep as sweep
    from .uncertainty import corridor as corridor
    from .uncertainty import monte_carlo as monte_carlo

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
