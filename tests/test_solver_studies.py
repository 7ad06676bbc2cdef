"""Studies flown with solver tables (issue 11, part B, items 2 and 3): records that rerun, geometry sweeps."""

import json

import numpy as np
import pytest

import ringwing as rw
from ringwing.aero import geometry_family as gf
from ringwing.aero import solve_ring
from ringwing.analysis import simulate_many, sweep
from ringwing.analysis.io import flown_aero, load_table, save_table
from ringwing.cli import main

L1 = rw.Launch(speed=15.94, angle_deg=11.77, spin_hz=18.5, height=1.4)
XZYLO = {"te_waves": 5, "te_amplitude": 0.013}


def test_a_sweep_flown_with_a_solver_table_records_its_digest_and_inputs(tmp_path):
    table = solve_ring(0.097, 0.0545, camber=0.02, **XZYLO).table()  # the ring's d*l: flown unscaled
    result = sweep("xzylo-painted", L1, table, param="angle", values=[8.0, 12.0], band="none")
    source = result.batch.study["aero_source"]
    assert source["digest"] == table.data_digest()
    assert source["inputs"]["camber"] == 0.02 and source["inputs"]["te_waves"] == 5
    path = save_table(result.table, tmp_path / "s.csv", result.batch.study)
    _, study = load_table(path)
    assert study["aero_source"]["digest"] == table.data_digest()
    assert study["aero_source"]["inputs"]["diameter"] == 0.097
    again = flown_aero(study)
    assert again.data_digest() == table.data_digest()
    flown = simulate_many("xzylo-painted", L1, again, values={"angle": [8.0, 12.0]})
    np.testing.assert_array_equal(flown.column("distance_m"), result.table["distance_m"])
    # a record whose numbers the solver no longer gives is refused, not silently replaced
    bad = {**study["aero_source"], "digest": "0" * 64}
    with pytest.raises(ValueError, match="differs"):
        gf.regenerate_table(bad)


def test_the_study_file_of_a_table_file_from_aero_solve_regenerates_it(tmp_path, capsys):
    out = tmp_path / "t.csv"
    solve = ["aero", "solve", "--diameter", "0.097", "--chord", "0.0545", "--camber", "-0.02"]
    assert main([*solve, "--out", str(out)]) == 0
    save = tmp_path / "study.csv"
    args = ["sweep", "--param", "angle", "--from", "10", "--to", "12", "--step", "2", "--band", "none"]
    assert main([*args, "--aero-table", str(out), "--save", str(save)]) == 0
    capsys.readouterr()
    _, study = load_table(save)
    written = rw.aero.AeroTable.load(out)
    assert study["aero_source"]["digest"] == written.data_digest()
    assert study["aero_source"]["inputs"]["camber"] == -0.02
    out.unlink()  # the table file is gone: the study file alone rebuilds it
    assert flown_aero(study).data_digest() == written.data_digest()


def test_solver_family_members_are_the_solved_tables_of_each_geometry():
    model = rw.aero.get_model("solver", rw.Ring.preset("xzylo-painted"))
    assert model.reference_area == pytest.approx(0.097 * 0.0545)
    stacked = model.family.stacked_kernels({"chord": np.array([0.04, 0.07])})
    for k, chord in enumerate((0.04, 0.07)):
        own = solve_ring(0.097, chord, **XZYLO).table().kernel()
        member = stacked.member(k)
        np.testing.assert_array_equal(member.cl_coef, own.cl_coef)
        assert member.scalars[0] == pytest.approx(0.097 * chord)  # its own reference area d*l
    with pytest.raises(ValueError, match=r"chord: 0\.001"):
        simulate_many("xzylo-painted", L1, "solver", values={"chord": [0.001]})


def test_geometry_sweep_on_the_command_line_reports_distance_and_time_per_geometry(tmp_path, capsys):
    save = tmp_path / "chord.csv"
    args = [
        "sweep",
        "--param",
        "chord",
        "--from",
        "0.03",
        "--to",
        "0.09",
        "--step",
        "0.005",
        "--aero",
        "solver",
    ]
    assert main([*args, "--band", "none", "--json", "--save", str(save)]) == 0
    payload = json.loads(capsys.readouterr().out)
    points = payload["points"]
    assert [round(p["value"], 3) for p in points] == [round(0.03 + 0.005 * i, 3) for i in range(13)]
    assert all(p["distance_m"] > 20 and p["time_aloft_s"] > 2 for p in points)
    assert len({round(p["distance_m"], 3) for p in points}) == 13  # each geometry flies its own table
    assert any("body follows the geometry" in note for note in payload["notes"])  # --body scaled
    # the solver model's nominal member is the ring's own geometry solved
    nominal = simulate_many("xzylo-painted", L1, solve_ring(0.097, 0.0545, **XZYLO).table())
    member = simulate_many("xzylo-painted", L1, "solver", values={"chord": [0.0545, 0.06]})
    assert member.column("distance_m")[0] == pytest.approx(float(nominal.column("distance_m")[0]), rel=1e-9)
    table, study = load_table(save)
    assert study["aero"] == "solver" and study["aero_source"]["family_base"]["diameter"] == 0.097
    assert list(table["chord"].round(3)) == [round(p["value"], 3) for p in points]
    assert main(["sweep", "--param", "diameter", "--from", "0.08", "--to", "0.12", "--step", "0.02",
                 "--aero", "solver", "--band", "none", "--body", "fixed"]) == 0  # fmt: skip
    text = capsys.readouterr().out
    assert "sweep of diameter" in text and "note: body does NOT follow" in text
