"""The body follows the geometry of a solver study (issue 11, 'Geometry studies'; docs/solver.md).

A study that varies the ring's geometry with ``aero="solver"`` flies each geometry with its own
solved table *and* its own body: with ``body="scaled"`` (the default) the same material and wall,
so the mass goes with the shell volume ``pi t (d - t) l`` at the ring's wall thickness ``t``, the
centre of mass stays at the same fraction of the mean chord, and the spin inertia
``m (r_i^2 + r_a^2) / 2`` and wetted area ``2 pi (r_a + r_i) l`` (section 'Basic Mechanics' of the
paper) are the new ring's.  ``body="fixed"`` keeps the ``--ring``'s body.
"""

import json
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import ringwing as rw
from ringwing.aero import solve_ring
from ringwing.analysis import simulate_many
from ringwing.analysis.optimum import optimize, optimize_many
from ringwing.analysis.parameters import BODY_COLUMNS, batch_inputs
from ringwing.cli import main
from ringwing.core import layout as lay
from ringwing.launch import Environment

L1 = rw.Launch(speed=15.94, angle_deg=11.77, spin_hz=18.5, height=1.4)
PAINTED = rw.Ring.preset("xzylo-painted")
ENV = Environment()
#: 1 microgram, 1 micrometre: the body columns are closed forms, equal to rounding
KG, M = 1e-9, 1e-6


def _scaled_ring(diameter=PAINTED.outer_diameter, chord=PAINTED.chord_mean) -> rw.Ring:
    """The painted X-Zylo made at another size from the same material and wall (the scaled rule)."""
    wall = PAINTED.thickness
    ratio = (diameter - wall) * chord / ((PAINTED.outer_diameter - wall) * PAINTED.chord_mean)
    half = PAINTED.trailing_edge_amplitude
    return PAINTED.with_changes(
        outer_diameter=diameter, chord_mean=chord, chord_min=chord - half, chord_max=chord + half,
        mass=PAINTED.mass * ratio,
        com_from_leading_edge=PAINTED.com_from_leading_edge * chord / PAINTED.chord_mean,
    )  # fmt: skip


def test_the_nominal_geometry_flies_the_ring_s_own_body_with_either_rule():
    plain = batch_inputs(PAINTED, L1, ENV, {})
    for rule in ("scaled", "fixed"):
        geometry = {"outer_diameter": np.array([0.097]), "chord_mean": np.array([0.0545])}
        flown = batch_inputs(PAINTED, L1, ENV, {}, geometry=geometry, body=rule)
        np.testing.assert_allclose(flown[1], plain[1], rtol=1e-15, atol=0)
        np.testing.assert_allclose(flown[0], plain[0], rtol=1e-15, atol=0)
        assert flown[3]["length"][0] == pytest.approx(PAINTED.chord_max, abs=1e-15)


def test_scaled_body_columns_are_the_closed_forms_of_the_new_ring():
    chords = np.array([0.03, 0.0545, 0.109])
    diameters = np.array([0.05, 0.097, 0.2])
    _, params, _, flown = batch_inputs(
        PAINTED, L1, ENV, {}, n=3, geometry={"outer_diameter": diameters, "chord_mean": chords}
    )
    for k in range(3):
        ring = _scaled_ring(diameters[k], chords[k])
        body = ring.body()
        assert params[k, lay.MASS] == pytest.approx(body.mass, abs=KG)
        assert params[k, lay.X_COM] == pytest.approx(body.com_from_nose, abs=M)
        assert params[k, lay.SPIN_INERTIA] == pytest.approx(body.spin_inertia, rel=1e-12)
        assert params[k, lay.WETTED_AREA] == pytest.approx(body.wetted_area, rel=1e-12)
        assert params[k, lay.SPIN_RADIUS] == pytest.approx(diameters[k] / 2, abs=M)
        assert flown["length"][k] == pytest.approx(body.length, abs=M)
    # twice the chord at the same diameter: twice the plastic, the centre of mass twice as far back
    assert params[2, lay.MASS] / params[0, lay.MASS] == pytest.approx(
        (0.2 - PAINTED.thickness) * 0.109 / ((0.05 - PAINTED.thickness) * 0.03), rel=1e-12
    )


def test_fixed_keeps_the_body_of_the_ring_whatever_the_geometry():
    plain = batch_inputs(PAINTED, L1, ENV, {}, n=2)
    geometry = {"chord_mean": np.array([0.03, 0.09]), "trailing_edge_amplitude": np.array([0.0, 0.01])}
    fixed = batch_inputs(PAINTED, L1, ENV, {}, n=2, geometry=geometry, body="fixed")
    np.testing.assert_array_equal(fixed[1], plain[1])
    np.testing.assert_array_equal(fixed[3]["length"], [PAINTED.chord_max] * 2)


def test_a_varied_mass_is_the_ring_s_at_its_own_geometry_and_is_scaled_too():
    """A corridor's mass +- 0.16 g keeps its relative size on a ring twice as long."""
    mass = np.array([PAINTED.mass - 0.16e-3, PAINTED.mass + 0.16e-3])
    _, params, _, _ = batch_inputs(
        PAINTED, L1, ENV, {"mass": mass}, geometry={"chord_mean": np.array([0.109, 0.109])}
    )
    ratio = (0.109 / PAINTED.chord_mean)
    np.testing.assert_allclose(params[:, lay.MASS], mass * ratio, rtol=1e-14)


def test_a_geometry_sweep_flies_each_geometry_as_its_own_scaled_ring():
    """Each member of a chord sweep lands where the scaled ring, flown alone with its solved table, lands."""
    chords = [0.035, 0.07]
    batch = simulate_many(PAINTED, L1, "solver", values={"chord": chords})
    table = batch.table()
    assert list(BODY_COLUMNS) == [c for c in table.columns if c.startswith("body_")]
    for k, chord in enumerate(chords):
        ring = _scaled_ring(chord=chord)
        solved = solve_ring(0.097, chord, te_waves=5, te_amplitude=0.013).table()
        alone = rw.simulate(ring, L1, solved).summary()
        assert table["body_mass_kg"][k] == pytest.approx(ring.mass, abs=KG)
        assert table["distance_m"][k] == pytest.approx(alone["distance_m"], abs=1e-6)  # 1 micrometre
        assert table["time_aloft_s"][k] == pytest.approx(alone["time_aloft_s"], abs=1e-9)
    assert batch.study["body"] == "scaled"
    fixed = simulate_many(PAINTED, L1, "solver", values={"chord": chords}, body="fixed")
    assert fixed.study["body"] == "fixed"
    np.testing.assert_array_equal(fixed.table()["body_mass_kg"], [PAINTED.mass] * 2)
    # a lighter shorter ring and a heavier longer one: the body changes the flight, by metres
    assert np.all(np.abs(fixed.column("distance_m") - batch.column("distance_m")) > 0.5)


def test_refused_flights_keep_their_row_with_a_missing_body():
    batch = simulate_many(PAINTED, L1, "solver", values={"chord": [0.05, 0.001]}, invalid="nan")
    table = batch.table()
    assert 1 in batch.refused and "chord: 0.001" in batch.refused[1]
    assert math.isnan(table["body_mass_kg"][1]) and table["body_mass_kg"][0] > 0


def test_body_rules_are_checked():
    with pytest.raises(ValueError, match="body: 'heavy' is not allowed; choose one of 'scaled', 'fixed'"):
        simulate_many(PAINTED, L1, "solver", values={"chord": [0.05]}, body="heavy")
    with pytest.raises(ValueError, match="body: 'fixed' applies only to an aero model whose family varies"):
        simulate_many(PAINTED, L1, "k-omega-sst", values={"angle": [5.0]}, body="fixed")
    with pytest.raises(ValueError, match=r"thickness: .* is not below the outer radius"):
        batch_inputs(PAINTED, L1, ENV, {"thickness": [0.02]}, geometry={"outer_diameter": np.array([0.03])})
    with pytest.raises(ValueError, match="geometry: unknown chord"):
        batch_inputs(PAINTED, L1, ENV, {}, geometry={"chord": np.array([0.03])})
    # 60 mm behind the leading edge of the 61 mm long ring: 220 mm on a ring of 200 mm mean chord,
    # behind its trailing edge (206.5 mm)
    with pytest.raises(ValueError, match=r"com: 0\.22.* m is outside the body; it must lie in \(0, 0\.206"):
        batch_inputs(PAINTED, L1, ENV, {"com": [0.06]}, geometry={"chord_mean": np.array([0.2])})


@settings(max_examples=60, deadline=None)
@given(
    diameter=st.floats(0.02, 0.5),
    chord=st.floats(0.01, 0.3),
    amplitude=st.floats(0.0, 0.005),
)
def test_scaled_bodies_are_physical_for_any_geometry_of_the_family(diameter, chord, amplitude):
    fields = {"outer_diameter": diameter, "chord_mean": chord, "trailing_edge_amplitude": amplitude}
    geometry = {k: np.array([v]) for k, v in fields.items()}
    _, params, _, flown = batch_inputs(PAINTED, L1, ENV, {}, geometry=geometry)
    mass, inertia = params[0, lay.MASS], params[0, lay.SPIN_INERTIA]
    outer, inner = diameter / 2, diameter / 2 - PAINTED.thickness
    assert mass > 0 and 0 < params[0, lay.X_COM] < flown["length"][0]
    assert mass * inner**2 <= inertia * (1 + 1e-12) and inertia <= mass * outer**2 * (1 + 1e-12)
    assert params[0, lay.X_COM] / chord == pytest.approx(PAINTED.com_from_leading_edge / PAINTED.chord_mean)


def test_optimize_finds_the_best_chord_of_the_solver_family():
    result = optimize(PAINTED, L1, "solver", param="chord", bounds=(0.03, 0.09), uncertainties={},
                      grid_points=13)  # fmt: skip
    assert result.unit == "m" and result.to_dict()["unit"] == "m"
    assert 0.03 <= result.best <= 0.09
    # the refined maximum is at least the best grid point (golden section inside its neighbours)
    assert result.value >= result.curve["distance_m"].max() - 1e-9
    assert list(result.curve.columns) == ["chord", "distance_m"]
    many = optimize_many(PAINTED, L1, "solver", bounds={"chord": (0.03, 0.09)}, maxiter=3, popsize=4)
    assert 0.03 <= many["best"]["chord"] <= 0.09 and many["distance_m"] > 0
    with pytest.raises(ValueError, match=r"param: 'width' is not known; .* parameters diameter, chord"):
        optimize(PAINTED, L1, "solver", param="width")
    with pytest.raises(ValueError, match=r"chord: 0\.4 m is outside"):
        optimize(PAINTED, L1, "solver", param="chord", bounds=(0.03, 0.4))


def test_the_command_line_names_the_solver_and_its_body_rule(capsys):
    assert main(["models"]) == 0
    assert "solver" in capsys.readouterr().out
    assert main(["corridor", "--body", "fixed"]) == 2
    assert "--body: fixed applies only with --aero solver" in capsys.readouterr().err
    args = ["optimize", "--aero", "solver", "--param", "chord", "--from", "0.04", "--to", "0.07"]
    args += ["--only", "speed"]
    assert main([*args, "--json"]) == 0
    payload = json.loads(capsys.readouterr().out)
    assert payload["unit"] == "m" and 0.04 <= payload["best"] <= 0.07
    assert any("body follows the geometry" in note for note in payload["notes"])
    corridor = ["corridor", "--aero", "solver", "--only", "chord", "--uncertainty", "chord=0.001"]
    assert main([*corridor, "--body", "fixed", "--json"]) == 0
    payload = json.loads(capsys.readouterr().out)
    assert any("body does NOT follow" in note for note in payload["notes"])
