"""Batch engine, uncertainty corridor, Monte Carlo, Sobol, sweeps and optimum search.

References: the paper's appendix 'Error Approximation for the Simulation'
(corridor), sections 'Influence of the Launch Angle' (fig:LaunchAngle_ParameterAnalysis:
optimum 6.5 +- 0.2 deg, operating interval about [3, 15] deg) and 'Human Induced
Launch' (fig:HumanInducedLaunch); closed forms for the parabola and for normal
statistics.
"""

import json
import math

import numpy as np
import pytest

import ringwing as rw
from ringwing.analysis import batch as batch_module
from ringwing.analysis.batch import simulate_many
from ringwing.analysis.io import load_table, save_table
from ringwing.analysis.optimum import optimize
from ringwing.analysis.sensitivity import sobol_indices
from ringwing.analysis.sweeps import initial_aoa_study, launch_angle_study, sweep
from ringwing.analysis.uncertainty import (
    compare,
    corridor,
    draw,
    landing_ellipse,
    monte_carlo,
    rss_bounds,
    statistics,
)
from ringwing.cli import main

from .conftest import LAUNCH1

L1 = rw.Launch(**LAUNCH1)


def test_batch_reproduces_single_flights():
    """simulate_many runs the same compiled integrator and summary: equal to 1e-9 m / 1e-9 s."""
    values = {
        "angle": [8.0, 11.77, 14.0],
        "mass": [0.0235, 0.02397, 0.0245],
        "com": [0.0125, 0.013, 0.0135],
        "cl": [0.99, 1.0, 1.02],
        "spin": [18.5, 40.0, 60.0],
    }
    result = simulate_many("xzylo-painted", L1, values=values)
    ring = rw.Ring.preset("xzylo-painted")
    for i in range(3):
        launch = L1.with_changes(angle_deg=values["angle"][i], spin_hz=values["spin"][i])
        body = ring.with_changes(mass=values["mass"][i], com_from_leading_edge=values["com"][i])
        single = rw.simulate(body, launch, scales={"cl": values["cl"][i]}).summary()
        drifts = ("max_drift_left_m", "max_drift_right_m", "max_abs_drift_m")
        for key in ("distance_m", "time_aloft_s", "drift_m", "max_height_m", *drifts):
            assert result.column(key)[i] == pytest.approx(single[key], abs=1e-9), key
        assert result.column("torque_flips")[i] == len(single["torque_flips"])
        assert result.column("first_drop_end_s")[i] == pytest.approx(single["phases"]["first_drop_end_s"])
    table = result.table()
    assert list(table["angle_deg"]) == values["angle"] and set(table["termination"]) == {"landed"}


def test_batch_trajectories_are_the_flight_resampled():
    grid = np.linspace(0.0, 3.0, 31)
    result = simulate_many("xzylo-painted", L1, values={"angle": [11.77]}, trajectories=True, t_grid=grid)
    flight = rw.simulate("xzylo-painted", L1)
    expected = flight.resample(0.1)
    got = result.flight_tables()[0]
    for column in ("x_m", "y_m", "z_m", "aoa_deg", "spin_hz"):
        np.testing.assert_allclose(
            got[column].to_numpy(), expected[column].to_numpy()[:31], rtol=1e-12, atol=1e-12
        )
    long = result.trajectories(["x_m"])
    assert list(long.columns) == ["flight", "aloft", "t_s", "x_m"] and long["aloft"].all()


def test_batch_validates_before_flying():
    with pytest.raises(ValueError, match=r"angle: 95.0 deg is outside"):
        simulate_many("xzylo-painted", L1, values={"angle": [10.0, 95.0]})
    with pytest.raises(ValueError, match="parameter: 'angel' is not known"):
        simulate_many("xzylo-painted", L1, values={"angel": [10.0]})
    with pytest.raises(ValueError, match=r"com: 0\.07"):
        simulate_many("xzylo-painted", L1, values={"com": [0.07]})
    with pytest.raises(ValueError, match="2 values given"):
        simulate_many("xzylo-painted", L1, values={"angle": [1.0, 2.0, 3.0], "spin": [10.0, 20.0]})


def test_rss_bounds_by_hand():
    """Appendix rule: per parameter the larger same-signed deviation; root-sum-square.

    a: +1, -2 -> above 1, below 2; b: +3, +1 (both above: 3 counts once) -> above 3, below 0.
    upper = sqrt(1 + 9) = 3.1623, lower = sqrt(4) = 2."""
    up, down = rss_bounds(np.array([[1.0], [3.0]]), np.array([[-2.0], [1.0]]))
    assert up[0] == pytest.approx(math.sqrt(10.0)) and down[0] == pytest.approx(2.0)


def test_corridor_without_uncertainty_is_the_nominal_flight():
    result = corridor("xzylo-painted", L1, uncertainties={})
    nominal = rw.simulate("xzylo-painted", L1).summary()
    value, lo, hi = result.summary["distance_m"]
    assert value == pytest.approx(nominal["distance_m"], abs=1e-9) and lo == value == hi
    assert np.array_equal(result.upper["x_m"].to_numpy(), result.nominal["x_m"].to_numpy())


def test_corridor_of_one_parameter_is_its_two_flights():
    result = corridor("xzylo-painted", L1, uncertainties={"speed": 0.21})
    fast = rw.simulate("xzylo-painted", L1.with_changes(speed=15.94 + 0.21)).summary()["distance_m"]
    slow = rw.simulate("xzylo-painted", L1.with_changes(speed=15.94 - 0.21)).summary()["distance_m"]
    _, lo, hi = result.summary["distance_m"]
    assert hi == pytest.approx(max(fast, slow), abs=1e-9) and lo == pytest.approx(min(fast, slow), abs=1e-9)
    assert np.all(result.upper["x_m"] >= result.nominal["x_m"]) and np.all(
        result.lower["x_m"] <= result.nominal["x_m"]
    )
    out = result.to_dict()
    assert {
        "distance_m",
        "distance_lo_m",
        "distance_hi_m",
        "time_aloft_s",
        "time_aloft_lo_s",
        "time_aloft_hi_s",
    } <= set(out)


def test_paper_corridor_and_impossible_uncertainties():
    result = corridor("xzylo-painted", L1)  # the paper's uncertainties of launch 1
    assert set(result.uncertainties) >= {
        "speed",
        "angle",
        "spin",
        "mass",
        "com",
        "height",
        "gravity",
        "cop",
        "shear",
    }
    value, lo, hi = result.summary["distance_m"]
    assert lo < value < hi
    # the COP margin (+-5 %) dominates the drift corridor, as the paper notes for fig:allResultPlots b
    contributions = result.contributions.set_index("parameter")
    spread = contributions["drift_m_plus"].abs()
    assert spread.idxmax() == "cop"
    with pytest.raises(ValueError, match="uncertainty of mass"):
        corridor("xzylo-painted", L1, uncertainties={"mass": 0.03})
    with pytest.raises(ValueError, match="uncertainty of speed: -1"):
        corridor("xzylo-painted", L1, uncertainties={"speed": -1.0})


def test_draws_are_seeded_distributed_and_correlated():
    nominal = {"speed": 16.0, "angle": 10.0}
    a = draw(nominal, {"speed": 0.3, "angle": 0.4}, 20000, 7)
    b = draw(nominal, {"speed": 0.3, "angle": 0.4}, 20000, 7)
    assert np.array_equal(a["speed"], b["speed"])
    assert np.std(a["speed"]) == pytest.approx(0.3, rel=0.03)  # 3 % at n = 20000 is > 4 standard errors
    c = draw(nominal, {"speed": 0.3, "angle": 0.4}, 20000, 7, correlation={("speed", "angle"): 0.6})
    assert np.corrcoef(c["speed"], c["angle"])[0, 1] == pytest.approx(0.6, abs=0.02)
    u = draw(nominal, {"speed": 0.3}, 20000, 1, distribution="uniform")
    assert u["speed"].min() >= 15.7 and u["speed"].max() <= 16.3
    assert np.std(u["speed"]) == pytest.approx(0.3 / math.sqrt(3), rel=0.03)  # uniform half-width 0.3
    three = {**nominal, "spin": 50.0}
    # valid entries, not positive definite
    bad = np.array([[1.0, 0.9, -0.9], [0.9, 1.0, 0.9], [-0.9, 0.9, 1.0]])
    with pytest.raises(ValueError, match="positive definite"):
        draw(three, {"speed": 0.3, "angle": 0.4, "spin": 3.0}, 10, 1, correlation=bad)
    with pytest.raises(ValueError, match="symmetric"):
        draw(nominal, {"speed": 0.3, "angle": 0.4}, 10, 1, correlation=np.array([[1.0, 2.0], [2.0, 1.0]]))


def test_landing_ellipse_of_a_known_normal():
    """Bivariate normal, sd 2 along 30 deg and 0.5 across: 95 % semi-axes sqrt(5.991) * (2, 0.5)."""
    rng = np.random.default_rng(3)
    angle = math.radians(30.0)
    u = rng.normal(0, 2.0, 50000)
    v = rng.normal(0, 0.5, 50000)
    x = 40 + u * math.cos(angle) - v * math.sin(angle)
    y = 1 + u * math.sin(angle) + v * math.cos(angle)
    e = landing_ellipse(x, y, 0.95)
    assert e["semi_major_m"] == pytest.approx(2.0 * math.sqrt(5.991), rel=0.02)
    assert e["semi_minor_m"] == pytest.approx(0.5 * math.sqrt(5.991), rel=0.02)
    assert e["angle_deg"] == pytest.approx(30.0, abs=1.0)


def test_statistics_confidence_intervals():
    values = np.random.default_rng(0).normal(10.0, 2.0, 400)
    s = statistics(values)
    assert s["mean_ci"][0] < 10.0 < s["mean_ci"][1] and s["std_ci"][0] < 2.0 < s["std_ci"][1]
    half = s["mean_ci"][1] - s["mean"]
    assert half == pytest.approx(1.966 * np.std(values, ddof=1) / 20.0, rel=1e-3)  # t(0.975, 399) = 1.966


def test_monte_carlo_is_reproducible_and_matches_the_linear_corridor():
    """With a single small uncertainty the model is linear: the corridor half-width equals the
    Monte Carlo standard deviation (within 5 % at n = 2000)."""
    one = monte_carlo("xzylo-painted", L1, n=2000, seed=11, uncertainties={"speed": 0.05})
    two = monte_carlo("xzylo-painted", L1, n=2000, seed=11, uncertainties={"speed": 0.05})
    assert one.to_dict() == two.to_dict()
    other = monte_carlo("xzylo-painted", L1, n=2000, seed=12, uncertainties={"speed": 0.05})
    assert other.stats["distance_m"]["mean"] != one.stats["distance_m"]["mean"]
    band = corridor("xzylo-painted", L1, uncertainties={"speed": 0.05})
    _, lo, hi = band.summary["distance_m"]
    assert (hi - lo) / 2 == pytest.approx(one.stats["distance_m"]["std"], rel=0.05)
    table = compare(band, one)
    assert table.set_index("output").loc["distance_m", "width_ratio"] == pytest.approx(1.0, abs=0.1)
    out = one.to_dict()
    assert {"n", "seed", "distance_mean_m", "distance_std_m", "landing_ellipse"} <= set(out)


def test_monte_carlo_bands():
    result = monte_carlo("xzylo-painted", L1, n=64, seed=1, uncertainties={"speed": 0.21}, bands=True)
    bands = result.bands
    assert np.all(bands["x_m_p05"] <= bands["x_m_p50"]) and np.all(bands["x_m_p50"] <= bands["x_m_p95"])
    assert bands["x_m_p95"].iloc[-1] > bands["x_m_p05"].iloc[-1]


def test_sobol_indices_find_the_dominant_parameter():
    """speed +-0.21 m/s against a 0.01 mm wall thickness: speed carries the distance variance."""
    result = sobol_indices("xzylo-painted", L1, uncertainties={"speed": 0.21, "thickness": 1e-5}, n_base=64)
    rows = result.indices.set_index(["output", "parameter"])
    assert rows.loc[("distance_m", "speed"), "ST"] > 0.9
    assert rows.loc[("distance_m", "thickness"), "ST"] < 0.05
    assert result.most_sensitive("distance_m") == "speed"
    assert result.n_flights == 64 * 4
    with pytest.raises(ValueError, match="power of two"):
        sobol_indices("xzylo-painted", L1, n_base=100)


def test_sweep_point_equals_the_corridor_there():
    result = sweep(
        "xzylo-painted", L1, param="angle", values=[10.0, 11.77], uncertainties={"speed": 0.21, "cop": 0.05}
    )
    band = corridor("xzylo-painted", L1, uncertainties={"speed": 0.21, "cop": 0.05})
    row = result.table.iloc[1]
    value, lo, hi = band.summary["distance_m"]
    assert row["distance_m"] == pytest.approx(value, abs=1e-9)
    assert row["distance_lo_m"] == pytest.approx(lo, abs=1e-9) and row["distance_hi_m"] == pytest.approx(
        hi, abs=1e-9
    )
    grid = sweep(
        "xzylo-painted", L1, param="angle", values=[8, 12], param2="spin", values2=[20, 40, 60], band="none"
    )
    assert len(grid.table) == 6 and grid.points()[0]["value2"] == 20
    mc = sweep(
        "xzylo-painted",
        L1,
        param="com",
        values=[0.012, 0.013],
        band="montecarlo",
        n=50,
        uncertainties={"cop": 0.05},
    )
    assert np.all(mc.table["drift_lo_m"] < mc.table["drift_hi_m"])


def test_launch_angle_study_reproduces_the_papers_shape():
    """fig:LaunchAngle_ParameterAnalysis: distance peaks at a small launch angle (paper 6.5 +- 0.2 deg)
    and the aerodynamics-free parabola is the closed form (landing of the tip at h + vz t - g t^2/2 = 0)."""
    result = launch_angle_study(angles=np.arange(0.0, 40.0, 1.0))
    table = result.table
    best = table.loc[table["distance_m"].idxmax(), "angle_deg"]
    assert 2.0 <= best <= 10.0
    ring = rw.Ring.preset("xzylo-painted")
    for angle in (0.0, 20.0, 39.0):
        a = math.radians(angle)
        vz = 16.0 * math.sin(a)
        t = (vz + math.sqrt(vz * vz + 2 * 9.81 * 1.4)) / 9.81
        x = 16.0 * math.cos(a) * t - ring.com_from_leading_edge * math.cos(a)
        got = table.loc[table["angle_deg"] == angle, "parabola_distance_m"].iloc[0]
        assert got == pytest.approx(x, rel=1e-9)


def test_initial_aoa_study_first_phase():
    """fig:HumanInducedLaunch: a large initial AoA makes the first phase a rise; it lasts about 0.25 s."""
    table = initial_aoa_study().table()
    assert set(table.loc[table["aoa_deg"] >= 6.0, "first_phase"]) == {"rise"}
    assert set(table.loc[table["aoa_deg"] <= 0.0, "first_phase"]) == {"drop"}
    assert np.all(table["first_drop_end_s"].between(0.1, 0.5))


def test_optimum_launch_angle_and_its_uncertainty():
    launch = rw.Launch(speed=16.0, angle_deg=10.0, spin_hz=50.0, height=1.4)
    exact = optimize("xzylo-painted", launch, uncertainties={})
    assert exact.best_lo == exact.best == exact.best_hi
    dense = simulate_many("xzylo-painted", launch, values={"angle": np.arange(4.0, 8.0, 0.01)})
    grid_best = 4.0 + 0.01 * int(np.argmax(dense.column("distance_m")))
    assert exact.best == pytest.approx(grid_best, abs=0.02)  # deg: golden section vs a 0.01 deg grid
    lo, hi = exact.interval
    assert lo < exact.best < hi
    banded = optimize("xzylo-painted", launch, uncertainties={"speed": 0.3, "cl": 0.01})
    assert banded.best_lo < banded.best < banded.best_hi
    with pytest.raises(ValueError, match="bounds"):
        optimize("xzylo-painted", launch, bounds=(20.0, 10.0))


@pytest.mark.parametrize("suffix", [".parquet", ".csv"])
def test_save_and_load_keep_the_study(tmp_path, suffix):
    result = monte_carlo("xzylo-painted", L1, n=16, seed=2, uncertainties={"speed": 0.2})
    study = {"kind": "montecarlo", "seed": 2, "n": 16, "uncertainties": {"speed": 0.2}}
    path = save_table(result.samples, tmp_path / f"mc{suffix}", study)
    table, loaded = load_table(path)
    assert loaded == study
    np.testing.assert_allclose(table["distance_m"], result.samples["distance_m"], rtol=1e-11)


def test_checkpoint_resumes_without_flying_again(tmp_path, monkeypatch):
    values = {"angle": np.linspace(5.0, 15.0, 30)}
    first = simulate_many("xzylo-painted", L1, values=values, chunk_size=10, checkpoint=tmp_path / "ck")
    assert len(list((tmp_path / "ck").glob("task-*.npz"))) == 3

    def refuse(task):
        raise AssertionError("a finished chunk was flown again")

    monkeypatch.setattr(batch_module, "fly_task", refuse)
    again = simulate_many("xzylo-painted", L1, values=values, chunk_size=10, checkpoint=tmp_path / "ck")
    # equal_nan: events a flight does not have (a flip, a second drop) are NaN in both
    assert np.array_equal(first.summaries, again.summaries, equal_nan=True)
    with pytest.raises(ValueError, match="study"):
        simulate_many("xzylo-painted", L1, values={"angle": [1.0]}, checkpoint=tmp_path / "ck")


def test_monte_carlo_on_a_cluster_equals_the_local_run(cluster):
    """Same seed, same numbers: the draws are made before chunking, the integrator is deterministic."""
    import distributed

    local = monte_carlo(
        "xzylo-painted", L1, n=300, seed=5, uncertainties={"speed": 0.21, "cop": 0.05}, chunk_size=100
    )
    with distributed.Client(cluster, set_as_default=False) as client:
        remote = monte_carlo(
            "xzylo-painted", L1, n=300, seed=5, uncertainties={"speed": 0.21, "cop": 0.05}, chunk_size=100,
            client=client,
        )  # fmt: skip
    assert np.array_equal(local.batch.summaries, remote.batch.summaries, equal_nan=True)
    result = main(
        ["montecarlo", "-n", "50", "--only", "speed", "--json", "--scheduler", cluster.scheduler_address]
    )
    assert result == 0


@pytest.mark.parametrize(
    ("args", "keys"),
    [
        (
            ["corridor", "--only", "speed", "--only", "cop"],
            {"distance_m", "distance_lo_m", "time_aloft_hi_s"},
        ),
        (
            ["montecarlo", "-n", "40", "--seed", "3", "--only", "speed"],
            {"n", "seed", "distance_mean_m", "landing_ellipse"},
        ),
        (
            ["sweep", "--param", "angle", "--from", "5", "--to", "15", "--step", "5", "--only", "speed"],
            {"points"},
        ),
        (
            ["optimize", "--param", "angle", "--from", "2", "--to", "12", "--only", "speed"],
            {"best", "best_lo", "best_hi", "distance_m"},
        ),
        (
            ["sensitivity", "--n-base", "16", "--only", "speed", "--only", "cop"],
            {"indices", "most_sensitive"},
        ),
    ],
)
def test_study_commands_print_their_json(args, keys, capsys):
    assert main([*args, "--json"]) == 0
    payload = json.loads(capsys.readouterr().out)
    assert keys <= set(payload)
    if "points" in keys:
        assert {"value", "distance_m", "distance_lo_m", "distance_hi_m", "time_aloft_s"} <= set(
            payload["points"][0]
        )


def test_study_command_saves_and_same_seed_same_numbers(tmp_path, capsys):
    path = tmp_path / "mc.parquet"
    args = ["montecarlo", "-n", "40", "--seed", "9", "--only", "speed", "--json"]
    assert main([*args, "--save", str(path)]) == 0
    first = json.loads(capsys.readouterr().out)
    assert main(args) == 0
    assert json.loads(capsys.readouterr().out) == first
    table, study = load_table(path)
    assert len(table) == 40 and study["seed"] == 9 and study["argv"][:1] == ["montecarlo"]
    assert study["ring"]["outer_diameter"] == pytest.approx(0.097)  # the ring's dimensions, not a name
    from ringwing.analysis.io import rerun_command

    again = rerun_command(path)
    assert "--save" not in again
    assert main(again) == 0
    assert json.loads(capsys.readouterr().out) == first  # the rerun gives the same numbers


@pytest.mark.parametrize(
    ("args", "fragment"),
    [
        (["sweep", "--param", "angel", "--from", "0", "--to", "1", "--step", "1"], "angel"),
        (["sweep", "--param", "angle", "--from", "10", "--to", "0", "--step", "1"], "increasing"),
        (["sweep", "--param", "angle", "--from", "0", "--to", "90", "--step", "10"], "angle: 90"),
        (["montecarlo", "--uncertainty", "mass=0.01"], "uncertainty of mass"),
        (["corridor", "--uncertainty", "speed=-0.2"], "uncertainty of speed"),
        (["corridor", "--uncertainty", "speed"], "NAME=VALUE"),
        (["montecarlo", "-n", "1"], "n: 1"),
    ],
)
def test_study_commands_reject_bad_input(args, fragment, capsys):
    assert main(args) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and fragment in err[0]


def test_study_survives_a_killed_worker(cluster):
    """A worker SIGKILLed while the study runs: its chunks are flown again elsewhere and the table
    has every point exactly once, equal to the local run."""
    import os
    import signal
    import threading
    import time

    import distributed

    values = {"angle": np.linspace(5.0, 15.0, 12000)}
    local = simulate_many("xzylo-painted", L1, values=values, chunk_size=300)
    killed = []
    with distributed.Client(cluster, set_as_default=False) as client:
        client.wait_for_workers(2)
        pids = client.run(os.getpid)

        def kill_a_busy_worker():
            deadline = time.monotonic() + 30
            while not killed and time.monotonic() < deadline:
                busy = [w for w, tasks in client.processing().items() if tasks]
                if busy:
                    os.kill(pids[busy[0]], signal.SIGKILL)
                    killed.append(busy[0])
                time.sleep(0.005)

        killer = threading.Thread(target=kill_a_busy_worker, daemon=True)
        killer.start()
        remote = simulate_many("xzylo-painted", L1, values=values, chunk_size=300, client=client)
        killer.join()
    assert killed, "no worker was killed: the test did not exercise the failure"
    assert remote.n == local.n == 12000
    assert np.array_equal(remote.summaries, local.summaries, equal_nan=True)
    np.testing.assert_array_equal(remote.table()["angle_deg"], values["angle"])


def test_multi_batch_studies_checkpoint_and_resume(tmp_path, monkeypatch):
    """A study made of several batches (corridor: landings, then trajectories) keeps one checkpoint
    sub-folder per batch; a rerun loads every one of them."""
    first = corridor("xzylo-painted", L1, uncertainties={"speed": 0.21}, checkpoint=tmp_path / "ck")
    assert sorted(p.name for p in (tmp_path / "ck").iterdir()) == ["landings", "trajectories"]

    def refuse(task):
        raise AssertionError("a finished chunk was flown again")

    monkeypatch.setattr(batch_module, "fly_task", refuse)
    again = corridor("xzylo-painted", L1, uncertainties={"speed": 0.21}, checkpoint=tmp_path / "ck")
    assert again.summary == first.summary


def test_checkpoint_of_other_chunks_is_refused(tmp_path):
    values = {"angle": np.linspace(5.0, 15.0, 10)}
    simulate_many("xzylo-painted", L1, values=values, chunk_size=6, checkpoint=tmp_path / "ck")
    with pytest.raises(ValueError, match="study"):  # 2 tasks either way, but other chunks
        simulate_many("xzylo-painted", L1, values=values, chunk_size=9, checkpoint=tmp_path / "ck")


def test_flights_that_do_not_land_have_no_touchdown_in_a_batch():
    result = simulate_many("xzylo-painted", L1, values={"angle": [11.77]}, t_max=1.0)
    assert not result.landed[0]
    for column in ("time_aloft_s", "distance_m", "landing_x_m"):
        assert np.isnan(result.column(column)[0])
    with pytest.raises(ValueError, match="did not land"):
        corridor("xzylo-painted", L1, uncertainties={"speed": 0.2}, t_max=1.0)
    with pytest.raises(ValueError, match="only 0 of 4 flights landed"):
        monte_carlo("xzylo-painted", L1, n=4, uncertainties={"speed": 0.2}, t_max=1.0)


def test_bad_study_settings_are_refused_before_flying():
    with pytest.raises(ValueError, match="output_dt"):
        corridor("xzylo-painted", L1, uncertainties={"speed": 0.2}, output_dt=0.0)
    with pytest.raises(ValueError, match="output_dt"):
        monte_carlo("xzylo-painted", L1, n=4, uncertainties={"speed": 0.2}, bands=True, output_dt=-1.0)
    with pytest.raises(ValueError, match=r"n: 10000000000000"):
        monte_carlo("xzylo-painted", L1, n=10**13)
    with pytest.raises(ValueError, match=r"uncertainty of speed: -1"):
        sobol_indices("xzylo-painted", L1, uncertainties={"speed": -1.0, "angle": 0.3}, n_base=16)
    with pytest.raises(ValueError, match="power of two >= 16"):
        sobol_indices("xzylo-painted", L1, n_base=2)


def test_optimum_at_a_bound_is_flagged():
    launch = rw.Launch(speed=16.0, angle_deg=10.0, spin_hz=50.0, height=1.4)
    edge = optimize("xzylo-painted", launch, bounds=(0.0, 1.0), uncertainties={}, grid_points=5)
    assert edge.at_bound and edge.to_dict()["at_bound"]
    inside = optimize("xzylo-painted", launch, bounds=(0.0, 20.0), uncertainties={})
    assert not inside.at_bound


@pytest.mark.parametrize(
    ("args", "fragment"),
    [
        (
            ["sweep", "--param", "angle", "--from", "5", "--to", "6", "--step", "1", "--param2", "spin"],
            "--from2",
        ),
        (
            ["sweep", "--param", "angle", "--from", "5", "--to", "6", "--step", "1", "--step2", "1"],
            "without --param2",
        ),
        (["sweep", "--param", "angle", "--from", "5", "--to", "6", "--step", "0"], "--step"),
        (["montecarlo", "-n", "40", "--save", "out.txt"], "--save"),
        (["montecarlo", "-n", "10000000000000"], "n: 10000000000000"),
        (["corridor", "--output-dt", "0"], "output_dt"),
    ],
)
def test_more_bad_study_input(args, fragment, capsys):
    assert main(args) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and fragment in err[0]


def test_old_study_file_reruns_with_the_table_version_it_was_flown_with(tmp_path, capsys):
    """A study saved before tables v2 (ringwing 0.1.0) names "k-omega-sst" without a version and was
    flown with version 1: its rerun pins --aero k-omega-sst@1 and gives the file's numbers again.
    The old file is made the way 0.1.0 wrote it: the same flights, its metadata without versions."""
    import pandas as pd

    from ringwing.analysis.io import flown_table, rerun_command, save_table

    path = tmp_path / "old.csv"
    argv = ["montecarlo", "-n", "30", "--seed", "4", "--aero", "k-omega-sst@1", "--json", "--save", str(path)]
    assert main(argv) == 0
    capsys.readouterr()
    table, study = load_table(path)
    assert study["aero"] == "k-omega-sst@1"  # new files name the version
    old = {**study, "aero": "k-omega-sst", "versions": {**study["versions"], "ringwing": "0.1.0"}}
    old["argv"] = [a for a in study["argv"] if a not in ("--aero", "k-omega-sst@1")]
    old_path = save_table(table, tmp_path / "written_by_0.1.0.csv", old)
    assert flown_table(old) == "k-omega-sst@1"
    again = rerun_command(old_path)
    assert again[-2:] == ["--aero", "k-omega-sst@1"]
    assert main([*again, "--save", str(tmp_path / "rerun.csv")]) == 0
    rerun, _ = load_table(tmp_path / "rerun.csv")
    pd.testing.assert_frame_equal(rerun, table)  # the same numbers
    unpinned = [a for a in again if a not in ("--aero", "k-omega-sst@1")]
    assert main([*unpinned, "--save", str(tmp_path / "v2.csv")]) == 0
    v2, _ = load_table(tmp_path / "v2.csv")
    # the pin matters: version 2 flies launch 1 about 3 m farther
    assert abs(v2["distance_m"].mean() - table["distance_m"].mean()) > 1.0
    # a file of this release names the current version
    assert flown_table({**study, "aero": "k-omega-sst", "versions": {"ringwing": "0.2.0"}}) == "k-omega-sst@2"


def test_the_sobol_bootstrap_is_reproducible_with_the_default_seed():
    """SALib takes seed 0 for no seed; the default study's confidence intervals must not change."""
    launch = rw.Launch(speed=15.94, angle_deg=11.77, spin_hz=18.5)
    terms = {"speed": 0.21, "angle": 0.34}
    runs = [sobol_indices("xzylo-painted", launch, uncertainties=terms, n_base=16) for _ in range(2)]
    first, second = (run.indices for run in runs)
    assert first[["S1_conf", "ST_conf"]].equals(second[["S1_conf", "ST_conf"]])
