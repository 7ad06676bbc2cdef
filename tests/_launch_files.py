"""A launches file in the shipped format, written from MeasuredLaunch rows (for the tests of issue 19)."""

from __future__ import annotations


def write_launches(path, rows):
    """Write measured launches in the shipped format (its header; floats as repr)."""
    from ringwing.experiment.launches import FIELDS

    lines = ["# test copy of ringwing/data/launches.csv", ",".join(FIELDS)]
    for m in rows:
        cells = [
            ";".join(v) if isinstance(v, tuple) else (repr(v) if isinstance(v, float) else str(v))
            for v in (getattr(m, f) for f in FIELDS)
        ]
        lines.append(",".join(cells))
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")
    return path
