"""Data on disk (issue 17, item 7): a table and its definition as a pair, a full disk named with the
file, a study's results kept elsewhere when the disk refuses them.

The full disk is a 200 kB tmpfs mounted for the test (as root, as CI runs); where mounting is not
allowed the test is skipped and says why.
"""

from __future__ import annotations

import contextlib
import os
import subprocess
from pathlib import Path

import pandas as pd
import pytest

from ringwing.analysis.io import load_table, save_table, sidecar_path
from ringwing.cli import main


@contextlib.contextmanager
def tiny_disk(folder: Path, size: str = "200k"):
    folder.mkdir()
    done = subprocess.run(
        ["mount", "-t", "tmpfs", "-o", f"size={size}", "tmpfs", str(folder)], capture_output=True
    )
    if done.returncode != 0:
        pytest.skip(f"cannot mount a small tmpfs here: {done.stderr.decode().strip() or done.returncode}")
    try:
        yield folder
    finally:
        subprocess.run(["umount", str(folder)], check=False)


def test_a_table_and_its_definition_are_written_as_a_pair(tmp_path, monkeypatch):
    path = save_table(pd.DataFrame({"distance_m": [37.9, 38.1]}), tmp_path / "s.csv", {"kind": "a", "n": 2})
    old_table, old_definition = path.read_bytes(), sidecar_path(path).read_bytes()

    def dies(self, target, **kw):
        Path(target).write_text("t_s,x_m\n0.0,")
        raise RuntimeError("the writer died midway")

    monkeypatch.setattr(pd.DataFrame, "to_csv", dies)
    with pytest.raises(RuntimeError, match="midway"):
        save_table(pd.DataFrame({"distance_m": [1.0, 2.0, 3.0]}), path, {"kind": "b", "n": 3})
    # neither half of the new pair: the old table with its old definition
    assert path.read_bytes() == old_table and sidecar_path(path).read_bytes() == old_definition
    assert sorted(p.name for p in tmp_path.iterdir()) == ["s.csv", "s.csv.ringwing.json"]


def test_a_full_disk_names_the_file_and_leaves_no_half_pair(tmp_path):
    with tiny_disk(tmp_path / "disk") as disk:
        big = pd.DataFrame({"distance_m": [37.912345678901] * 40_000})
        with pytest.raises(OSError) as caught:
            save_table(big, disk / "study.csv", {"kind": "montecarlo", "n": 40_000})
        assert caught.value.filename == str(disk / "study.csv")  # not the temporary file
        assert list(disk.iterdir()) == []  # no definition left alone, no temporary file


def test_a_study_on_a_full_disk_keeps_its_table_elsewhere_and_says_where(tmp_path, capsys):
    with tiny_disk(tmp_path / "disk") as disk:
        target = disk / "mc.csv"
        code = main(["montecarlo", "-n", "3000", "--seed", "1", "--save", str(target), "--no-progress"])
        err = capsys.readouterr().err.strip().splitlines()
        assert code == 2 and len(err) == 1, err
        assert err[0].startswith(f"ringwing: error: {target}: No space left on device")
        assert "is kept in " in err[0]
        kept = Path(err[0].split("is kept in ")[1].split(" (move it")[0])
        table, study = load_table(kept)
        assert len(table) == 3000 and study["kind"] == "montecarlo"
        assert list(disk.iterdir()) == []
        for leftover in (kept, sidecar_path(kept)):
            os.remove(leftover)
        os.rmdir(kept.parent)
