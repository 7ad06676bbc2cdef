"""``ringwing aero solve`` (issue 11, part B): figures, the table it writes, and flying that table."""

import json

import pytest

from ringwing.aero import AeroTable, load_table, solve_ring
from ringwing.cli import main

XZYLO = [
    "aero",
    "solve",
    "--diameter",
    "0.097",
    "--chord",
    "0.0545",
    "--te-waves",
    "5",
    "--te-amplitude",
    "0.013",
]


def test_solve_prints_the_figures_and_writes_a_table_that_simulate_flies(tmp_path, capsys):
    out = tmp_path / "xzylo.csv"
    assert main([*XZYLO, "--out", str(out)]) == 0
    text = capsys.readouterr().out
    for name in ("cl_alpha_per_rad", "cdi_over_cl2", "cop_over_chord", "panels", "seconds", "note:"):
        assert name in text
    assert "4.4489" in text and "80 x 8" in text
    table = load_table(out)
    solution = solve_ring(0.097, 0.0545, te_waves=5, te_amplitude=0.013)
    assert table.aoa_deg[0] == 0 and table.aoa_deg[-1] == 90
    assert table.reference_area == pytest.approx(0.097 * 0.0545)
    assert table.cl(0.1) == pytest.approx(solution.table().cl(0.1), rel=1e-8)
    assert main(["simulate", "--aero-table", str(out), "--json"]) == 0
    flight = json.loads(capsys.readouterr().out)
    # the solver's X-Zylo table flies launch 1 farther than the CFD tables (docs/solver.md: 67.4 m)
    assert 60 < flight["distance_m"] < 75


def test_solve_json_and_replacing_the_table(tmp_path, capsys):
    out = tmp_path / "t.csv"
    out.write_text("old")
    assert main(["aero", "solve", "--diameter", "0.1", "--chord", "0.03", "--speed", "10", "--json",
                 "--out", str(out)]) == 0  # fmt: skip
    captured = capsys.readouterr()
    payload = json.loads(captured.out)
    for key in (
        "cl_alpha_per_rad",
        "cdi_over_cl2",
        "cop_over_chord",
        "panels",
        "seconds",
        "notes",
        "table_digest",
    ):
        assert key in payload
    assert payload["panels"] == [80, 8] and payload["table"] == str(out)
    assert f"replaced {out}" in captured.err
    assert AeroTable.load(out).data_digest() == payload["table_digest"]


def test_panels_flag(capsys):
    assert (
        main(["aero", "solve", "--diameter", "0.097", "--chord", "0.0545", "--panels", "40,4", "--json"]) == 0
    )
    assert json.loads(capsys.readouterr().out)["panels"] == [40, 4]


# --- issue 17, item 4: what the solver takes, refused in one line before any work ---------------


@pytest.mark.parametrize(
    ("extra", "words"),
    [
        (["--panels", "10000,10000"], "--panels: 10000x10000 panels need about"),
        (["--panels", "10000,8"], "give fewer panels"),
        (["--te-waves", "1000", "--te-amplitude", "0.01"], "--te-waves: 1000 is outside [0, 64]"),
        (
            ["--te-waves", "30", "--te-amplitude", "0.01", "--panels", "80,8"],
            "cannot resolve 30 trailing-edge waves; give at least 120",
        ),
        (["--speed", "1000"], "--speed: 1000.0 m/s is outside (0, 102.97] m/s, below Mach 0.3"),
        (["--camber-position", "0.3"], "--camber-position: applies only with --camber"),
    ],
)
def test_aero_solve_refuses_work_it_cannot_do_before_solving(extra, words, capsys):
    import time

    start = time.monotonic()
    assert main(["aero", "solve", "--diameter", "0.097", "--chord", "0.0545", *extra]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and words in err[0], err
    assert time.monotonic() - start < 5  # refused before allocating or solving


def test_aero_solve_refuses_a_ring_outside_its_range(capsys):
    assert main(["aero", "solve", "--diameter", "1e6", "--chord", "0.05"]) == 2
    assert "--diameter: 1000000.0 m is outside [0.02, 1] m" in capsys.readouterr().err


def test_the_solve_estimate_is_an_upper_bound_of_a_measured_solve():
    """The estimate (used to refuse a mesh) is not below what a solve takes (its tracemalloc peak, bytes)."""
    import tracemalloc

    from ringwing.aero.solver.geometry import RingGeometry
    from ringwing.aero.solver.solve import estimate_solve, solve_potential

    geometry = RingGeometry(0.097, 0.0545, 5, 0.013)
    tracemalloc.start()
    solve_potential(geometry, (160, 8))
    peak = tracemalloc.get_traced_memory()[1]
    tracemalloc.stop()
    assert peak <= estimate_solve((160, 8), 5)["bytes"]
