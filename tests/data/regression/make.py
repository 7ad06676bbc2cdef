"""Fingerprints of flights and studies, to check that a refactoring changes no number.

Run with the ringwing to be recorded importable (for the record of a past commit, a worktree of
it first on the path):

    PYTHONPATH=/path/to/worktree/src python tests/data/regression/make.py OUT.json

Each case is flown and its result reduced to a SHA-256 of the raw bytes of every stored array
(times, states, derivatives; a study's result columns) and the landing as exact hex floats.
tests/test_regression.py flies the same cases with the checked-out code and compares bit for bit.
"""

from __future__ import annotations

import hashlib
import json
import subprocess
import sys
import warnings
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[3]))  # the repository, for tests.*
from tests.data.regression.cases import FLIGHTS, STUDIES, fly, study


def digest(*arrays) -> str:
    h = hashlib.sha256()
    for a in arrays:
        h.update(np.ascontiguousarray(a, dtype=np.float64).tobytes())
    return h.hexdigest()


def fingerprint_flight(flight) -> dict:
    return {
        "steps": len(flight.t),
        "termination": flight.termination,
        "landing": [float(v).hex() for v in (flight.t[-1], *flight.states[-1, :3])],
        "sha256": digest(flight.t, flight.states, flight.derivatives),
    }


def fingerprint_study(columns: dict) -> dict:
    return {"sha256": digest(*(columns[k] for k in sorted(columns))), "columns": sorted(columns)}


def main() -> None:
    import ringwing

    out = {"flights": {}, "studies": {}}
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        for name in FLIGHTS:
            out["flights"][name] = fingerprint_flight(fly(name))
        for name in STUDIES:
            out["studies"][name] = fingerprint_study(study(name))
    commit = subprocess.run(
        ["git", "-C", str(Path(ringwing.__file__).parent), "rev-parse", "HEAD"],
        capture_output=True, text=True, check=False,
    ).stdout.strip()  # fmt: skip
    out["recorded_with"] = {"ringwing": ringwing.__version__, "commit": commit, "numpy": np.__version__}
    Path(sys.argv[1]).write_text(json.dumps(out, indent=1, sort_keys=True) + "\n")


if __name__ == "__main__":
    main()
