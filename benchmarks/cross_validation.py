"""Run time of the predictive calibration and its leave-one-launch-out cross-validation (issue 19).

Prints, on this machine:

* one fold's fit (4 candidate scale sets on 7 launches), median of three, s and flights;
* one prediction from a fitted model, median of twenty, ms;
* ``ringwing calibrate --cross-validate --json`` in a fresh process (8 folds), median of three, s.

The first fit, which compiles or loads the cached machine code, is not timed.  No target is set by
the issue; docs/experiment.md reports the figures ('Run time').
"""

from __future__ import annotations

import statistics
import subprocess
import sys
import time


def main() -> int:
    from ringwing.experiment import predictive as pv
    from ringwing.experiment.launches import load_launches

    rows = load_launches()
    train, held = rows[1:], rows[:1]
    pv.fit(train)  # compile or load the core
    fits = []
    for _ in range(3):
        start = time.perf_counter()
        model = pv.fit(train)
        fits.append(time.perf_counter() - start)
    flights = sum(c.n_flights for c in model.candidates)
    print(f"one fold's fit (4 candidates, 7 launches): {statistics.median(fits):.2f} s, {flights} flights")
    predictions = []
    for _ in range(20):
        start = time.perf_counter()
        pv.predict_launches(model, held)
        predictions.append(time.perf_counter() - start)
    print(f"one prediction: {1e3 * statistics.median(predictions):.1f} ms")
    runs = []
    for _ in range(3):
        start = time.perf_counter()
        subprocess.run(
            [sys.executable, "-m", "ringwing", "calibrate", "--cross-validate", "--json"],
            check=True,
            capture_output=True,
        )
        runs.append(time.perf_counter() - start)
    median = statistics.median(runs)
    print(f"ringwing calibrate --cross-validate, fresh process: {median:.1f} s (median of 3)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
