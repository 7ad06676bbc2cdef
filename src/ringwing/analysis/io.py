"""Study results on disk: Parquet or CSV, with the full study definition beside the table.

The definition (what was flown: ring, launch, air, model, method, varied
parameters, uncertainties, seeds, ringwing and numpy versions, and the
command line when there was one) is stored

* in Parquet, in the schema metadata under ``ringwing_study`` (JSON);
* beside a CSV, in the sidecar file ``<name>.csv.ringwing.json`` (the same
  JSON object), so that the CSV itself is a plain table that
  ``pandas.read_csv(path)`` reads as it is;

so that :func:`load_table` returns it beside the table and a study can be
run again from its output (:func:`rerun_command`).  CSV files of ringwing
0.1.0 and 0.2.0 carried the definition in a first comment line
``# ringwing_study: {json}``; :func:`load_table` still reads them.

Every file is written through a temporary file in the same folder that is
renamed over the target when complete (:func:`ringwing._io.atomic_path`): a crash or an
interrupt leaves the previous file, never half a new one.
"""

from __future__ import annotations

import dataclasses
import json
import platform
from pathlib import Path

import numpy as np

from .._io import atomic_path, atomic_paths
from .._version import __version__
from ..errors import MissingExtra

METADATA_KEY = "ringwing_study"
FORMATS = (".parquet", ".csv")
#: Appended to a CSV study file's name for the file that holds its definition.
SIDECAR_SUFFIX = ".ringwing.json"
#: First-line prefix of the CSV study files of ringwing 0.1.0 and 0.2.0.
_OLD_CSV_PREFIX = f"# {METADATA_KEY}: "


def sidecar_path(path) -> Path:
    """The file holding the study definition of the CSV study file ``path``."""
    path = Path(path)
    return path.with_name(path.name + SIDECAR_SUFFIX)


def _plain(value):
    """JSON-friendly copy of dataclasses, numpy values and tuples."""
    if dataclasses.is_dataclass(value) and not isinstance(value, type):
        return _plain(dataclasses.asdict(value))
    if isinstance(value, dict):
        return {str(k): _plain(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [_plain(v) for v in value]
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, np.generic):
        return value.item()
    return value


def study_definition(kind: str, **fields) -> dict:
    """A study definition: ``kind``, the given fields, and the software versions."""
    import numba

    return {
        "kind": kind,
        **_plain(fields),
        "versions": {
            "ringwing": __version__,
            "numpy": np.__version__,
            "numba": numba.__version__,
            "python": platform.python_version(),
        },
    }


def save_table(table, path, study: dict) -> Path:
    """Write ``table`` (a DataFrame) with ``study`` to ``path`` (.parquet or .csv).

    A CSV gets its definition in :func:`sidecar_path` (``x.csv.ringwing.json``), written with
    the table as a pair: both or neither (:func:`ringwing._io.atomic_paths`); a Parquet file
    gets it in its schema metadata.  An existing file is replaced.

    Returns
    -------
    pathlib.Path
        ``path``.
    """
    path = Path(path)
    suffix = path.suffix.lower()
    if suffix not in FORMATS:
        raise ValueError(f"path: {str(path)!r} must end in .parquet or .csv")
    text = json.dumps(_plain(study), sort_keys=True, allow_nan=False)
    if suffix == ".parquet":
        try:
            import pyarrow as pa
            import pyarrow.parquet as pq
        except ImportError:  # pragma: no cover - depends on the environment
            raise MissingExtra('Parquet needs pyarrow: pip install "ringwing[parquet]"') from None
        arrow = pa.Table.from_pandas(table, preserve_index=False)
        metadata = dict(arrow.schema.metadata or {})
        metadata[METADATA_KEY.encode()] = text.encode()
        with atomic_path(path) as tmp:
            pq.write_table(arrow.replace_schema_metadata(metadata), tmp)
        return path
    # the table and its definition as a pair: both written, or neither (a full disk keeps the old pair)
    with atomic_paths(path, sidecar_path(path)) as (table_tmp, sidecar_tmp):
        sidecar_tmp.write_text(text + "\n", encoding="utf-8")
        table.to_csv(table_tmp, index=False, float_format="%.12g")
    return path


def load_table(path):
    """Read a study file written by :func:`save_table`; returns ``(DataFrame, study)``.

    Reads Parquet (the definition in the schema metadata), CSV with its
    sidecar definition (:func:`sidecar_path`), and the CSV files of ringwing
    0.1.0 and 0.2.0 (the definition in a first comment line).

    Raises
    ------
    ValueError
        The file is not a study file (no definition found, not UTF-8 text),
        naming the file.
    """
    import pandas as pd

    path = Path(path)
    suffix = path.suffix.lower()
    if suffix not in FORMATS:
        raise ValueError(f"path: {str(path)!r} must end in .parquet or .csv")
    if suffix == ".parquet":
        import pyarrow.parquet as pq

        arrow = pq.read_table(path)
        raw = (arrow.schema.metadata or {}).get(METADATA_KEY.encode())
        if raw is None:
            raise ValueError(f"{path}: no {METADATA_KEY} metadata; not a ringwing study file")
        return arrow.to_pandas(), json.loads(raw)
    try:
        with path.open(encoding="utf-8") as handle:
            first = handle.readline()
            if first.startswith(_OLD_CSV_PREFIX):  # ringwing 0.1.0 and 0.2.0
                return pd.read_csv(handle), json.loads(first[len(_OLD_CSV_PREFIX) :])
    except UnicodeDecodeError:
        raise ValueError(f"{path}: is not a UTF-8 text file; not a ringwing study file") from None
    sidecar = sidecar_path(path)
    try:
        study = json.loads(sidecar.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise ValueError(
            f"{path}: no study definition beside it ({sidecar.name} is missing); not a ringwing study file"
        ) from None
    except (UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise ValueError(f"{sidecar}: is not a ringwing study definition (JSON): {exc}") from None
    if not isinstance(study, dict):
        raise ValueError(f"{sidecar}: is not a ringwing study definition (a JSON object)")
    return pd.read_csv(path), study


#: The first release whose shipped tables are version 2; studies saved by
#: older releases name an unversioned table and were flown with version 1.
FIRST_RELEASE_WITH_TABLES_V2 = (0, 2, 0)


def _release(text: str) -> tuple[int, ...]:
    parts = []
    for part in str(text).split(".")[:3]:
        digits = "".join(c for c in part if c.isdigit())
        parts.append(int(digits) if digits else 0)
    return tuple(parts)


def flown_table(study: dict) -> str | None:
    """The versioned name of the shipped table a study was flown with (``"k-omega-sst@1"``).

    A study saved before tables v2 (ringwing < 0.2.0) names the table
    without a version; it was flown with version 1.  Returns None for a
    study flown with another model (an analytic theory, a CSV file).
    """
    from ..aero.registry import CURRENT, TABLES

    aero = study.get("aero")
    if not isinstance(aero, str):
        return None
    key = aero.strip().lower()
    if key in TABLES:
        return key
    if key in CURRENT:
        release = _release(study.get("versions", {}).get("ringwing", "0.1.0"))
        return f"{key}@1" if release < FIRST_RELEASE_WITH_TABLES_V2 else CURRENT[key]
    return None


def flown_aero(study: dict):
    """The aerodynamic model a study was flown with, rebuilt from its definition.

    A table the solver made (``study["aero_source"]`` with ``inputs``:
    ``ringwing aero solve``, ``--aero solver``, ``solve_ring(...).table()``)
    is solved again from its recorded inputs and checked against the recorded
    digest (:func:`ringwing.aero.geometry_family.regenerate_table`); a shipped
    table by its versioned name (:func:`flown_table`).  A study flown with a
    table file of other origin names only the file's digest: returns None.
    """
    from ..aero import get_model
    from ..aero.geometry_family import regenerate_table

    source = study.get("aero_source")
    if isinstance(source, dict) and source.get("generator") == "ringwing.aero.solve_ring":
        return regenerate_table(source)
    table = flown_table(study)
    return None if table is None else get_model(table)


def rerun_command(path) -> list[str]:
    """The ``ringwing`` arguments that produced a saved study (for ``ringwing.cli.main``).

    ``--save FILE`` (and ``--overwrite``) are left out, so that running them
    again does not overwrite the original file.  The table version the study was flown
    with is pinned (``--aero k-omega-sst@1``), so that a study saved before
    a new table version reruns to the same numbers.  A study flown with
    ``--aero-table FILE`` names FILE; if FILE is a solver table that is gone,
    :func:`flown_aero` rebuilds it from the recorded inputs (save it to FILE).
    """
    _, study = load_table(path)
    if "argv" not in study:
        raise ValueError(f"{path}: the study was not made on the command line; rerun it from study['kind']")
    argv, out = list(study["argv"]), []
    skip = False
    for arg in argv:
        if skip:
            skip = False
        elif arg == "--save":
            skip = True
        elif arg != "--overwrite" and not arg.startswith("--save="):
            out.append(arg)
    table = flown_table(study)
    if table is None or "--aero-table" in out or any(a.startswith("--aero-table=") for a in out):
        return out
    for i, arg in enumerate(out):
        if arg == "--aero" and i + 1 < len(out):
            out[i + 1] = table
            return out
        if arg.startswith("--aero="):
            out[i] = f"--aero={table}"
            return out
    return [*out, "--aero", table]


__all__ = [
    "flown_aero",
    "flown_table",
    "load_table",
    "rerun_command",
    "save_table",
    "sidecar_path",
    "study_definition",
]
