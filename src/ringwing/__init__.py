"""ringwing: the flight of spinning ring wings (the X-Zylo and its relatives).

Quick use::

    import ringwing as rw
    flight = rw.simulate(rw.Ring.preset("xzylo-painted"),
                         rw.Launch(speed=15.94, angle_deg=11.77, spin_hz=18.5, height=1.4),
                         aero="k-omega-sst")
    flight.summary()["distance_m"], flight.data

Heavy parts (the compiled core, scipy, pandas, matplotlib) load on first use,
so ``import ringwing`` stays fast.

Examples
--------
>>> import ringwing as rw
>>> launch = rw.Launch(speed=15.94, angle_deg=11.77, spin_hz=18.5, height=1.4)
>>> flight = rw.simulate("xzylo-painted", launch, aero="k-omega-sst")
>>> summary = flight.summary()
>>> round(summary["distance_m"], 1), round(summary["time_aloft_s"], 2)  # m, s; measured 38.9 m, 4.33 s
(41.0, 4.34)
>>> round(summary["torque_flips"][0]["aoa_deg"], 1)  # the COP passes the COM at this AoA, deg
6.5
"""

from importlib import import_module

from ._version import __version__
from .bodies import Body, Ring
from .disc import Disc
from .flight import Flight, simulate
from .launch import Environment, Launch
from .scenario import Scenario
from .wind import Gusts, Wind

_LAZY_MODULES = ("aero", "analysis", "experiment", "plotting", "results", "core")

__all__ = [
    "Body",
    "Disc",
    "Environment",
    "Flight",
    "Gusts",
    "Launch",
    "Ring",
    "Scenario",
    "__version__",
    "Wind",
    "simulate",
    *_LAZY_MODULES,
]


def __getattr__(name):
    if name in _LAZY_MODULES:
        module = import_module(f".{name}", __name__)
        globals()[name] = module
        return module
    raise AttributeError(f"module 'ringwing' has no attribute {name!r}")
