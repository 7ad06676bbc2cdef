"""The flight explorer: a local web app (Dash and plotly) over the library, ``ringwing app``.

The paper's author probed the ring's flight in an interactive MATLAB GUI: any
pair of computed variables against each other, beside the initial values with
their uncertainties and the calculation settings (caption of fig:TrajGUI).
This package is that tool for a browser, served on this machine only.

Modules, from the inputs to the page:

* :mod:`.fields` the input fields (label, unit, default, domain) and
  :mod:`.inputs` reading the form into a plain flight spec, with a message per field;
* :mod:`.uploads` decoding uploaded files, :mod:`.models` the aerodynamic
  models resolved once per geometry, :mod:`.observations` tracked flights;
* :mod:`.compute` the flights, corridor and study of a spec (memoized),
  :mod:`.views` what a plot shows as plain series, :mod:`.figures` plotly
  figures and :mod:`.png` the same view as a matplotlib PNG;
* :mod:`.callbacks` each callback as a small function of plain values,
  :mod:`.layout` the page, :mod:`.wiring` the callbacks wired to it,
  :mod:`.server` the server.

Only :mod:`.layout`, :mod:`.wiring` and :mod:`.server` import dash, through
:mod:`._dash` (which keeps the process's Ctrl-C handler); nothing here is
imported by ``import ringwing``.  Install with
``pip install "ringwing[app]"``; see docs/app.md.
"""

from importlib import import_module
from typing import TYPE_CHECKING

if TYPE_CHECKING:  # the names as static tools (type checkers, the API reference) see them; never run
    from .server import create_app as create_app
    from .server import serve as serve

_EXPORTS = {"create_app": ".server", "serve": ".server"}

__all__ = sorted(_EXPORTS)


def __getattr__(name):
    # lazily, so that the plain modules (inputs, compute, views) load without dash
    if name in _EXPORTS:
        return getattr(import_module(_EXPORTS[name], __name__), name)
    raise AttributeError(f"module 'ringwing.app' has no attribute {name!r}")
