"""Time and memory of the solver and of the solver studies, estimated before solving (issue 17, item 4).

The estimate's accuracy is measured by benchmarks (``benchmarks/vlm.py --cost``,
``benchmarks/geometry.py``), never timed here: these tests check that the estimate is computed
from the panel counts and the distinct geometries, and that the cap and the notice act on it
(small caps and notice thresholds patched in).
"""

from __future__ import annotations

import tracemalloc
import warnings

import numpy as np
import pytest

import ringwing as rw
from ringwing.aero import geometry_family as gf
from ringwing.aero.solver import cost
from ringwing.aero.solver.geometry import RingGeometry
from ringwing.aero.solver.solve import solve_potential
from ringwing.analysis import simulate_many
from ringwing.analysis.budget import check_solving
from ringwing.cli import main

XZYLO = rw.Ring.preset("xzylo-painted")
L1 = rw.Launch(speed=15.94, angle_deg=11.77, spin_hz=18.5, height=1.4)


def test_the_work_follows_the_symmetry_of_the_mesh():
    straight, waves, mirror = (cost.solve_work((80, 8), k) for k in (0, 5, 3))
    assert (straight["sectors"], waves["sectors"], mirror["sectors"]) == (80, 5, 1)
    # 5 sectors of 16 columns: 8 columns of control points, 640 + 80... node points
    assert waves["pairs"] == 2 * (8 * 8) * 81 * 8
    assert waves["cubes"] == 5 * (16 * 8) ** 3 and mirror["cubes"] == 2 * (40 * 8) ** 3
    assert cost.estimate_solve((80, 8), 3)["seconds"] > cost.estimate_solve((80, 8), 5)["seconds"]
    assert cost.estimate_solve((160, 8), 5)["seconds"] > cost.estimate_solve((80, 8), 5)["seconds"]


@pytest.mark.parametrize(("panels", "waves"), [((80, 8), 3), ((120, 8), 5), ((160, 16), 0)])
def test_the_memory_estimate_is_not_below_the_measured_peak(panels, waves):
    geometry = RingGeometry(0.097, 0.0545, waves, 0.013 if waves else 0.0)
    tracemalloc.start()
    solve_potential(geometry, panels)
    peak = tracemalloc.get_traced_memory()[1]
    tracemalloc.stop()
    need = cost.estimate_solve(panels, waves)["bytes"]
    assert peak <= need <= 2 * peak + cost.WORK_BYTES  # an upper bound, not a wild one


def test_aero_solve_refuses_above_the_cap_in_one_line(monkeypatch, capsys):
    monkeypatch.setattr(cost, "MAX_SOLVE_SECONDS", 1e-6)
    assert main(["aero", "solve", "--diameter", "0.097", "--chord", "0.0545"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1, err
    assert err[0].startswith("ringwing: error: --panels: 80x8 panels need about ")
    assert "give fewer panels" in err[0]


def test_aero_solve_announces_a_long_solve_in_one_line(monkeypatch, capsys):
    monkeypatch.setattr(cost, "NOTICE_SECONDS", 0.0)
    with warnings.catch_warnings():
        warnings.simplefilter("always")  # as outside the test suite, which makes warnings errors
        assert main(["aero", "solve", "--diameter", "0.097", "--chord", "0.045", "--json"]) == 0
    err = capsys.readouterr().err.strip().splitlines()
    assert err == [err[0]] and err[0].startswith("ringwing: note: solving 80x8 panels takes about "), err


def test_the_family_counts_each_distinct_geometry_once(monkeypatch):
    family = gf.solver_model(XZYLO).family
    one = family.work({"chord": np.array([0.05])})
    # duplicates and values that round to the same cached geometry (0.1 micrometre) are one solve
    work = family.work({"chord": np.array([0.05, 0.05, 0.05 + 1e-12, 0.06])})
    assert work["solves"] == 2 and one["solves"] == 1
    assert work["mesh"] == (80, 8) and work["bytes"] == one["bytes"]
    single = cost.estimate_solve((80, 8), 5)["seconds"] + gf.TABLE_SECONDS
    assert one["seconds"] == pytest.approx(single)
    # a checkpointed study builds its members twice; beyond the cache they are solved twice
    monkeypatch.setattr(gf, "CACHE_SIZE", 1)
    assert family.work({"chord": np.array([0.05, 0.06])}, built_twice=True)["solves"] == 4
    assert family.work({"chord": np.array([0.05])}, built_twice=True)["solves"] == 1


def test_check_solving_refuses_announces_or_stays_quiet(monkeypatch):
    need = {"solves": 12231, "seconds": 160.0, "bytes": 5e6, "mesh": (80, 8)}
    with pytest.raises(ValueError, match=r"^values: solving 12231 geometries, .* about 3 min .* more than the"
                                         r" 60 s a study may solve for; vary fewer geometries"):  # fmt: skip
        check_solving(need, cap=60.0)
    with pytest.warns(cost.LongRunNotice, match=r"solving 12231 geometries, .* takes about 3 min"):
        check_solving(need, cap=600.0)
    with pytest.warns(cost.LongRunNotice):  # a cluster solves in its workers: announced, not capped
        check_solving(need, cap=60.0, local=False)
    check_solving({**need, "seconds": 5.0})  # below the notice: nothing


def test_a_study_is_refused_before_any_solve(monkeypatch):
    def no_solve(*args, **kwargs):
        raise AssertionError("solved before the refusal")

    monkeypatch.setattr(cost, "MAX_SOLVE_SECONDS", 0.01)
    monkeypatch.setattr("ringwing.aero.solver.solve_ring", no_solve)
    chords = np.linspace(0.031, 0.039, 9) + 1.234e-6  # not in any cache
    with pytest.raises(ValueError, match=r"values: solving 9 geometries"):
        simulate_many(XZYLO, L1, "solver", values={"chord": chords})


def test_a_sweep_is_refused_or_announced_in_one_line(monkeypatch, capsys):
    args = ["sweep", "--param", "chord", "--from", "0.05", "--to", "0.06", "--step", "0.005",
            "--aero", "solver", "--band", "none"]  # fmt: skip
    monkeypatch.setattr(cost, "MAX_SOLVE_SECONDS", 0.001)
    assert main(args) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("ringwing: error: values: solving 3 geometries"), err
    assert "vary fewer geometries" in err[0]
    monkeypatch.setattr(cost, "MAX_SOLVE_SECONDS", 300.0)
    monkeypatch.setattr(cost, "NOTICE_SECONDS", 0.0)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", rw.validity.ValidityWarning)
        warnings.simplefilter("always", cost.LongRunNotice)  # as outside the test suite
        assert main(args) == 0
    # (each solve announces itself too with the threshold at 0; the study's line comes first)
    notes = [line for line in capsys.readouterr().err.splitlines() if line.startswith("ringwing: note:")]
    assert "solving 3 geometries" in notes[0] and "before the flights" in notes[0], notes
    assert sum("geometries" in line for line in notes) == 1
