"""Aerodynamic models resolved once per geometry, and uploaded tables.

``simulate`` and every batch of a corridor resolve the model they are given.
Given a name, a ring that is not the table's own size makes a new copy of the
table (``AeroModel.for_geometry``), with an empty kernel cache, every time:
each flight and each of the corridor's two batches would rebuild the kernel.
So the explorer resolves a model once for a geometry and passes the resolved
model on; its kernel is built once and stays with it.  A model depends on the
ring only through its outer diameter and mean chord (the analytic theories'
inputs and the reference area ``d l`` and length ``l``), which is the key.
"""

from __future__ import annotations

import collections
import hashlib
import threading
import warnings
from pathlib import Path

from ..errors import InputError, spell
from .fields import FieldError
from .uploads import as_file, in_upload_words

#: The page's check box that extends a table to 0-90 deg.
CLAMP_LABEL = "extend a table that does not cover 0-90 deg (clamp)"
#: Resolved models kept (a geometry and a model each).
CACHE_SIZE = 32
_cache: collections.OrderedDict = collections.OrderedDict()
_lock = threading.Lock()


def table_key(aero: dict) -> tuple:
    """What identifies the model of an aero spec (a name, or the uploaded table's digest)."""
    if "table" in aero:
        return ("table", hashlib.sha256(aero["table"].encode()).hexdigest(), bool(aero.get("clamp")))
    return ("name", aero["name"])


def read_table(text: str, filename: str, clamp: bool = False):
    """An uploaded aero table (CSV text, the format of docs/aero.md) as a model that can fly.

    Raises
    ------
    FieldError
        On the ``aero`` field, for a malformed table, one that does not cover
        the flight's angles of attack (0 to 90 deg, unless ``clamp``), or any
        other refusal of :class:`~ringwing.aero.AeroTable`, naming the upload.
    """
    from ..aero import AeroTable

    name = Path(filename).name
    with as_file(filename, text.encode("utf-8")) as path:
        try:
            table = AeroTable.load(path, extrapolate="clamp" if clamp else "error")
            table.kernel()  # a table that does not cover 0-90 deg is refused here, not at the first flight
        except (ValueError, KeyError, IndexError) as exc:
            # the library's advice in the page's words (the error's structure, not its text)
            page_words = {"clamp": f"tick '{CLAMP_LABEL}'"}
            text = exc.words(remedies=page_words) if isinstance(exc, InputError) else str(exc)
            message = in_upload_words(text or type(exc).__name__, path, filename)
            raise FieldError("aero", message if name in message else f"{name}: {message}") from None
    # named by the upload, so that the summary and the legend say which table flew
    table.name = f"{name} ({table.name})"
    return table


#: The library's remedies for a disc file, in the page's words.
DISC_REMEDIES = {"extrapolate": "fly it from Python with DiscAero.from_samples(..., extrapolate='clamp')"}


def disc_of(disc: dict):
    """The :class:`~ringwing.Disc` of a spec's ``disc`` entry (``ultrastar``, or an uploaded file).

    Raises
    ------
    InputError
        For a file :meth:`ringwing.Disc.from_shotshaper` refuses (not YAML, a key missing, angles
        unsorted or short of +-90 deg) or a mass the Disc refuses (``field`` ``"mass"``),
        in words that name the upload, not the temporary file.
    """
    from ..disc import Disc

    if disc["name"] == "ultrastar":
        return Disc.ultrastar()
    filename = disc["filename"]
    with as_file(filename, disc["text"].encode("utf-8")) as path:
        try:
            return Disc.from_shotshaper(path, mass=disc["mass"])
        except InputError as exc:
            # the page cannot extend a file's table: the remedy is the library's, from Python
            detail = spell(in_upload_words(exc.detail, path, filename), DISC_REMEDIES)
            name = Path(filename).name
            raise InputError(exc.field, detail if name in detail else f"{name}: {detail}") from None
        except (ValueError, KeyError, TypeError, IndexError) as exc:  # values no reader could use
            message = in_upload_words(str(exc) or type(exc).__name__, path, filename)
            raise InputError("path", f"{Path(filename).name}: {message}") from None


#: The second-model choice of the uploaded disc file's model.
DISC_FILE_MODEL = "disc:file"
#: The second models a disc offers (the choice's value -> what it is): Hummel's linear model for
#: the disc's diameter, the same with its rate terms, and the model of the uploaded disc file.
DISC_COMPARISONS = {
    "disc:hummel": "hummel-2003 (Hummel's linear model)",
    "disc:hummel-rate-terms": "hummel-2003 with its rate terms",
    DISC_FILE_MODEL: "the uploaded disc file's model",
}
#: The summary's and the legend's name of Hummel's model with its rate terms (the library names
#: both ``hummel-2003``).
RATE_TERMS_NAME = "hummel-2003 (rate terms)"


def disc_comparison(name: str, disc, disc_file: dict | None):
    """The :class:`~ringwing.aero.disc.DiscAero` of a disc's second-model choice ``name``.

    ``DiscAero.hummel(disc.diameter)``, with ``rate_terms=True`` for the rate terms, or
    ``DiscAero.from_shotshaper`` of the uploaded file ``disc_file`` (``text``, ``filename``).

    Raises
    ------
    FieldError
        On ``compare``: the file's model with no file uploaded, or a file the reader refuses
        (in the reader's words, naming the upload).
    """
    from ..aero.disc import DiscAero

    if name == "disc:hummel":
        return DiscAero.hummel(disc.diameter)
    if name == "disc:hummel-rate-terms":
        model = DiscAero.hummel(disc.diameter, rate_terms=True)
        model.name = RATE_TERMS_NAME  # a name of its own in the summary; the numbers are the library's
        return model
    if not disc_file:
        raise FieldError("compare", "upload a shotshaper disc file first (under Body)")
    filename = disc_file["filename"]
    with as_file(filename, disc_file["text"].encode("utf-8")) as path:
        try:
            return DiscAero.from_shotshaper(path)
        except (InputError, ValueError, KeyError, TypeError, IndexError) as exc:
            words = exc.words("", DISC_REMEDIES) if isinstance(exc, InputError) else str(exc)
            message = in_upload_words(words or type(exc).__name__, path, filename)
            name = Path(filename).name
            raise FieldError("compare", message if name in message else f"{name}: {message}") from None


def _resolve(aero: dict, ring):
    from ..aero import get_model
    from ..flight import fit_to_ring

    if "table" in aero:
        model = read_table(aero["table"], aero.get("filename", "table.csv"), aero.get("clamp", False))
    else:
        model = get_model(aero["name"], ring=ring)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        fitted = fit_to_ring(model, ring)
    return fitted, tuple(str(w.message) for w in caught)


def model_for(aero: dict, ring) -> tuple[object, tuple[str, ...]]:
    """The model of an aero spec fitted to ``ring``, resolved once per geometry.

    Returns
    -------
    model : AeroModel
        Fitted to the ring's reference area and chord: ``simulate`` and the
        batches take it as it is and keep its kernel.
    notices : tuple of str
        Warnings of the fit (a table flown on a ring of another aspect ratio).
    """
    # the whole geometry: the solver's table depends on the trailing edge's waves too
    key = (
        table_key(aero), ring.outer_diameter, ring.chord_mean, ring.trailing_edge_waves,
        ring.trailing_edge_amplitude,
    )  # fmt: skip
    with _lock:
        if key in _cache:
            _cache.move_to_end(key)
            return _cache[key]
    resolved = _resolve(aero, ring)
    with _lock:
        _cache[key] = resolved
        while len(_cache) > CACHE_SIZE:
            _cache.popitem(last=False)
    return resolved


__all__ = [
    "CACHE_SIZE",
    "DISC_COMPARISONS",
    "DISC_FILE_MODEL",
    "RATE_TERMS_NAME",
    "disc_comparison",
    "disc_of",
    "model_for",
    "read_table",
    "table_key",
]
