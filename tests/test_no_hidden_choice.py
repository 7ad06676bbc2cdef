"""No hidden choice (issue 19, 'Targets'): the shipped files do not move with an unseen launch.

For the flights that the provenance record (ringwing.experiment.provenance, the table of
docs/aero.md) says no choice saw, every measured number is changed -- distance, time aloft, their
sigmas and the launch values no choice saw -- and the shipped tables and the calibration are
regenerated: each file must be the same bit for bit.  The same change to a training launch (L1)
moves the calibration file, so the comparison can fail.
"""

from __future__ import annotations

import dataclasses
from pathlib import Path

import pytest

from ringwing.aero import reconstruction, reconstruction_v1
from ringwing.experiment import calibration as cal
from ringwing.experiment import launches as launches_module
from ringwing.experiment import provenance
from ringwing.experiment.launches import load_launches
from tests._launch_files import write_launches

WHEN = "2000-01-01"
#: The modules that rebuild the shipped tables (each has write_tables(directory) and DATA_DIR).
TABLE_BUILDERS = (reconstruction, reconstruction_v1)
#: Every number of a flight this test changes, and by how much (factor).
CHANGES = {
    "distance_m": 1.15,
    "distance_sigma_m": 3.0,
    "time_aloft_s": 0.85,
    "time_aloft_sigma_s": 3.0,
    "speed_m_s": 1.05,
    "speed_sigma_m_s": 2.0,
    "angle_deg": 1.2,
    "angle_sigma_deg": 2.0,
    "spin_hz": 1.3,
    "spin_sigma_hz": 2.0,
    "height_m": 1.1,
    "height_sigma_m": 2.0,
}
#: provenance's launch-value names -> the launches file's fields.
VALUE_FIELDS = {"spin": ("spin_hz", "spin_sigma_hz"), "speed": ("speed_m_s", "speed_sigma_m_s")}


def _changed(tmp_path, flights: dict) -> Path:
    """The shipped launches with every number of ``flights`` changed, but the launch values named."""
    rows = []
    for m in load_launches():
        if m.id in flights:
            keep = {f for name in flights[m.id] for f in VALUE_FIELDS[name]}
            m = dataclasses.replace(m, **{f: getattr(m, f) * k for f, k in CHANGES.items() if f not in keep})
        rows.append(m)
    return write_launches(tmp_path / "changed.csv", rows)


def _files(directory: Path) -> dict[str, bytes]:
    return {
        str(p.relative_to(directory)): p.read_bytes() for p in sorted(directory.rglob("*")) if p.is_file()
    }


def test_the_unseen_flights_are_launches_2_to_4():
    # the provenance table (docs/aero.md): launch 1 (its values chose the separation width, its time
    # is a test threshold), L1-L4 (test thresholds, the calibration's training set) were seen
    assert provenance.unseen() == {"launch2": (), "launch3": (), "launch4": ("spin",)}


def test_docs_have_a_row_for_every_choice():
    text = (Path(__file__).parents[1] / "docs" / "aero.md").read_text(encoding="utf-8")
    table = text[text.index("### What saw which measurement") :]
    for choice in provenance.CHOICES:
        assert f"| {choice.what} |" in table, choice.what


def test_no_shipped_file_changes_with_an_unseen_flights_numbers(tmp_path, monkeypatch):
    changed = _changed(tmp_path, provenance.unseen())
    rows = {m.id: m for m in load_launches(changed)}
    assert rows["launch2"].distance_m == pytest.approx(39.7 * 1.15) and rows["launch3"].speed_m_s != 15.8
    assert rows["launch4"].spin_hz == 63.0 and rows["launch4"].time_aloft_s == pytest.approx(4.43 * 0.85)
    shipped = cal.write(tmp_path / "shipped", when=WHEN)
    moved = cal.write(tmp_path / "moved", when=WHEN, launches_path=changed)
    assert moved.read_bytes() == shipped.read_bytes()
    # the tables, regenerated while every reader of the launches file gets the changed one
    original = launches_module.load_launches
    monkeypatch.setattr(launches_module, "load_launches", lambda path=None: original(path or changed))
    assert load_launches is not launches_module.load_launches
    assert launches_module.load_launches()[1].distance_m == pytest.approx(39.7 * 1.15)
    for builder in TABLE_BUILDERS:
        builder.write_tables(tmp_path / "tables" / builder.__name__)
    cal.write(tmp_path / "moved_default", when=WHEN)
    monkeypatch.undo()
    for builder in TABLE_BUILDERS:
        regenerated = _files(tmp_path / "tables" / builder.__name__)
        assert regenerated, builder.__name__
        assert regenerated == {name: (builder.DATA_DIR / name).read_bytes() for name in regenerated}
    assert (tmp_path / "moved_default" / cal.DATA_FILE).read_bytes() == shipped.read_bytes()


def test_a_seen_flights_numbers_do_change_the_calibration(tmp_path):
    shipped = cal.write(tmp_path / "shipped", when=WHEN)
    moved = cal.write(tmp_path / "moved", when=WHEN, launches_path=_changed(tmp_path, {"L1": ()}))
    assert moved.read_bytes() != shipped.read_bytes()
