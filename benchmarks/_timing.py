"""Timing of one resolved flight, shared by the benchmarks beside this file (not a ringwing module)."""

from __future__ import annotations

import statistics
import time


def flight_samples(scenario, repeats: int = 15, inner: int = 40) -> list[float]:
    """``repeats`` mean times of ``inner`` flights of ``scenario`` with their summary, s.

    The first flight, which compiles or loads the cached machine code, is not timed.
    """
    import ringwing as rw

    rw.simulate(scenario).summary()
    samples = []
    for _ in range(repeats):
        start = time.perf_counter()
        for _ in range(inner):
            rw.simulate(scenario).summary()
        samples.append((time.perf_counter() - start) / inner)
    return samples


def per_flight(scenario, repeats: int = 15, inner: int = 40) -> float:
    """Median of :func:`flight_samples`, s."""
    return statistics.median(flight_samples(scenario, repeats, inner))
