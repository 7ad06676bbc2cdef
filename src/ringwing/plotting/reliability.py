"""The reliability figure of the cross-validated predictive intervals (issue 19). Nothing here simulates.

It takes the result of :func:`ringwing.experiment.cross_validate` (a dict) and draws, left, the
observed against the nominal coverage of the central intervals with each fraction's exact 95 %
binomial interval and, right, every held-out launch's standardised residual
``(measured - predicted) / sigma`` with the 68 % and 95 % bounds.
"""

from __future__ import annotations

import numpy as np

#: Series drawn: key of the result ('' is the top level) -> label, marker.
SERIES = (("", "calibrated in each fold", "o"), ("uncalibrated", "table as is", "s"))


def plot_reliability(result: dict, title: str | None = None):
    """The reliability figure of a cross-validation result.

    Parameters
    ----------
    result : dict
        :func:`ringwing.experiment.cross_validate`'s result (its ``reliability`` and ``details``,
        and the same of ``uncalibrated``).
    title : str, optional
        Figure title (default names the base model and the number of folds).

    Returns
    -------
    matplotlib.figure.Figure
    """
    import matplotlib.pyplot as plt

    fig, (left, right) = plt.subplots(1, 2, figsize=(11, 4.6), layout="constrained")
    left.plot([0, 1], [0, 1], color="0.6", lw=1, label="nominal")
    for offset, (key, label, marker) in zip((-0.006, 0.006), SERIES, strict=True):
        part = result[key] if key else result
        rows = part["reliability"]
        nominal = np.array([r["nominal"] for r in rows])
        observed = np.array([r["fraction"] for r in rows])
        ci = np.array([r["ci95"] for r in rows])
        left.errorbar(
            nominal + offset, observed, yerr=[observed - ci[:, 0], ci[:, 1] - observed], fmt=marker,
            ms=5, capsize=2, label=f"{label} ({rows[0]['of']} held-out quantities)",
        )  # fmt: skip
        z = [(d["held_out"], d["z"]["distance"], d["z"]["time_aloft"]) for d in part["details"]]
        y = np.arange(len(z)) + offset * 25
        right.plot([v[1] for v in z], y, marker, mfc="none", label=f"distance, {label}")
        right.plot([v[2] for v in z], y, marker, label=f"time aloft, {label}")
    left.set(
        xlabel="nominal coverage of the central interval", ylabel="observed fraction inside", xlim=(0, 1)
    )
    left.set_ylim(0, 1.02)
    left.legend(loc="upper left", fontsize=8)
    left.set_title("coverage (bars: exact 95 % binomial interval)", fontsize=10)
    names = [d["held_out"] for d in result["details"]]
    for bound, style in ((1.0, ":"), (1.959964, "--")):
        for sign in (-1, 1):
            right.axvline(sign * bound, color="0.5", ls=style, lw=1)
    right.set_yticks(np.arange(len(names)), names)
    right.invert_yaxis()
    right.set(xlabel="(measured - predicted) / predictive sigma")
    right.set_title("held-out launches (dotted 68 %, dashed 95 %)", fontsize=10)
    right.legend(loc="upper center", bbox_to_anchor=(0.5, -0.16), ncol=2, fontsize=7)
    fig.suptitle(
        title or f"leave-one-launch-out predictive intervals, {result['base_model']}, {len(names)} flights",
        fontsize=11,
    )
    return fig
