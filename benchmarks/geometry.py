"""Benchmark of a geometry study flown with ``aero="solver"`` (issue "ring-aero solver", 'Geometry studies').

Run:  python benchmarks/geometry.py

A chord sweep of the painted X-Zylo (launch 1), 0.03 to 0.09 m in 13 points (then in 61), each
point with the paper's corridor (25 flights: nominal and +-delta of its 12 uncertainties), 325
(1,525) flights, the body following the geometry (``body="scaled"``).  Measured in this process:

* the reference: one ``simulate_many`` per geometry, with that geometry's solved table and its
  scaled ring (what a user had to do before the family: 13 calls);
* one ``simulate_many`` over the solver family (one member kernel per geometry, the body columns
  per flight), with the solved tables cached as the reference's are (the ratio), and with the
  cache cleared (one solve per geometry included: what a first sweep costs);
* the largest difference between the two ways' distances (they fly the same flights).

Prints flights per second and the ratios; then, for chord sweeps of 13, 61 and 301 geometries, the
solving a study estimates before it starts (``SolverFamily.work``, the cap and the notice of
``simulate_many``) beside the measured solving with both caches cleared.  The solver's costs were
measured with one BLAS thread (``OPENBLAS_NUM_THREADS=1 python benchmarks/geometry.py``); with
numpy's default threads on a busy machine the small solves can be several times slower.  Numba
compilation is excluded (a warm-up runs first).
"""

from __future__ import annotations

import os
import statistics
import time

import numpy as np

#: the sweep of README and docs/solver.md (step 5 mm) and a finer one (step 1 mm)
SWEEPS = (np.linspace(0.03, 0.09, 13), np.linspace(0.03, 0.09, 61))
REPEATS = 3


def median_time(function, repeats: int = REPEATS) -> tuple[float, object]:
    times, result = [], None
    for _ in range(repeats):
        start = time.perf_counter()
        result = function()
        times.append(time.perf_counter() - start)
    return statistics.median(times), result


def main() -> None:
    for chords in SWEEPS:
        measure(chords)
    for count in ESTIMATE_SWEEPS:
        estimate_against_solving(count)


#: Geometries of the chord sweeps whose solving is estimated and measured (estimate_against_solving).
ESTIMATE_SWEEPS = (13, 61, 301)


def estimate_against_solving(count: int) -> None:
    """The solving a study announces or refuses (``SolverFamily.work``) beside the measured solving.

    Both caches cleared (the family's tables and solve_ring's lattices), the members of a chord
    sweep of ``count`` geometries from 0.03 to 0.09 m are built as a study builds them
    (``stacked_kernels``: one solve, table and kernel each).
    """
    import ringwing as rw
    from ringwing.aero import geometry_family as gf
    from ringwing.aero.solver import clear_cache

    family = gf.solver_model(rw.Ring.preset("xzylo-painted")).family
    values = {"chord": np.linspace(0.03, 0.09, count)}
    need = family.work(values)

    def solve_all():
        gf.clear_cache()
        clear_cache()
        family.stacked_kernels(values)

    measured, _ = median_time(solve_all)
    threads = os.environ.get("OPENBLAS_NUM_THREADS", "numpy's default")
    print(
        f"solving {count} geometries (BLAS threads: {threads}): estimated {need['seconds']:.2f} s, "
        f"measured {measured:.2f} s "
        f"(estimate / measured {need['seconds'] / measured:.2f}; {measured / count * 1e3:.1f} ms each)"
    )


def measure(chords: np.ndarray) -> None:
    import ringwing as rw
    from ringwing.aero import geometry_family as gf
    from ringwing.analysis import simulate_many
    from ringwing.analysis.parameters import paper_uncertainties
    from ringwing.analysis.uncertainty import _perturbed_values, study_inputs

    ring = rw.Ring.preset("xzylo-painted")
    launch = rw.Launch(speed=15.94, angle_deg=11.77, spin_hz=18.5, height=1.4)
    uncertainties = paper_uncertainties("k-omega-sst")
    nominal, uncertainties, _ = study_inputs(ring, launch, "solver", None, uncertainties)
    values, _, runs = _perturbed_values(
        nominal, uncertainties, base={"chord": chords}, points=chords.size
    )
    n = values["chord"].size
    per_point = n // chords.size

    def scaled_ring(chord: float):
        ratio = chord / ring.chord_mean  # same diameter: the shell volume goes with the chord
        half = ring.trailing_edge_amplitude
        return ring.with_changes(
            chord_mean=chord, chord_min=chord - half, chord_max=chord + half, mass=ring.mass * ratio,
            com_from_leading_edge=ring.com_from_leading_edge * ratio,
        )  # fmt: skip

    def one_call_per_geometry() -> np.ndarray:
        distances = np.empty(n)
        flight_values = {k: v for k, v in values.items() if k != "chord"}
        for chord in chords:
            rows = np.flatnonzero(values["chord"] == chord)
            table = gf.solved_table(diameter=0.097, chord=float(chord), te_waves=5, te_amplitude=0.013)
            # mass and com of the corridor are the ring's at its own geometry: scale them as the family does
            local = {k: np.asarray(v)[rows] if np.size(v) == n else v for k, v in flight_values.items()}
            ratio = chord / ring.chord_mean
            for name in ("mass", "com"):
                if name in local:
                    local[name] = np.asarray(local[name]) * ratio
            flown = simulate_many(scaled_ring(float(chord)), launch, table, values=local, body=None)
            distances[rows] = flown.column("distance_m")
        return distances

    def family_call() -> np.ndarray:
        return simulate_many(ring, launch, "solver", values=values).column("distance_m")

    def family_call_cold() -> np.ndarray:
        gf.clear_cache()
        return family_call()

    family_call()  # compile and fill the cache
    one_call_per_geometry()
    reference, by_geometry = median_time(one_call_per_geometry)
    warm, by_family = median_time(family_call)
    cold, _ = median_time(family_call_cold)
    difference = float(np.max(np.abs(by_family - by_geometry)))
    print(f"chord sweep: {chords.size} geometries x {per_point} corridor flights = {n} flights ({runs} runs)")
    print(f"one simulate_many per geometry (reference): {reference:.3f} s, {n / reference:,.0f} flights/s")
    print(
        f"one simulate_many over the family, tables cached: {warm:.3f} s, {n / warm:,.0f} flights/s, "
        f"ratio {reference / warm:.2f}"
    )
    print(
        f"the same with the cache cleared ({chords.size} solves): {cold:.3f} s, "
        f"{(cold - warm) / chords.size * 1e3:.1f} ms per solve and table"
    )
    print(f"largest difference of the distances, family vs per geometry: {difference:.2e} m")


if __name__ == "__main__":
    main()
