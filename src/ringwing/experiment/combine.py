"""Combining one launch value measured by several cameras (section 'Detailed Results for a single Launch').

Each camera gives ``value +- stat +- sys``.  The rule that reproduces both of the paper's
combinations to the printed digits:

* each camera's total uncertainty is ``sigma_i = stat_i + sys_i`` (added linearly; "no difference
  between systematic and statistical error is made after applying the weighted mean");
* the value is the inverse-variance weighted mean, weights ``w_i = 1 / sigma_i^2``;
* its uncertainty is ``1 / sqrt(sum w_i)``.

Speed (S9 16.15 +- 0.03 +- 0.30, S10 15.84 +- 0.15 +- 0.15, GoPro8 15.5 +- 0.2 +- 0.5) gives
15.936 +- 0.212, printed 15.94 +- 0.21 m/s; the launch angle (11.86 +- 0.29 +- 0.20,
11.74 +- 0.43 +- 0.15, 11.6 +- 0.3 +- 0.5) gives 11.772 +- 0.339, printed 11.77 +- 0.34 deg.  Adding
stat and sys in quadrature gives 15.90 +- 0.17 and 11.78 +- 0.25 instead; a weighted standard
deviation 0.20 and 0.10; the Birge-ratio scaled uncertainty is the same as the rule above here
because the scatter is smaller than the uncertainties (chi^2/dof 0.46 and 0.04).
"""

from __future__ import annotations

import math
from typing import NamedTuple


class Combined(NamedTuple):
    """The combined value, its uncertainty, and each input's normalised weight (summing to 1)."""

    value: float
    uncertainty: float
    weights: tuple


def combine(values, *, sys_combination: str = "linear") -> Combined:
    """Inverse-variance weighted mean of ``(value, stat, sys)`` measurements.

    Parameters
    ----------
    values : iterable
        ``(value, stat, sys)`` triples, or objects with ``value``, ``stat`` and ``sys`` attributes
        (:class:`~ringwing.experiment.launch_values.LaunchValue`).
    sys_combination : {"linear", "quadrature"}
        How each input's stat and sys make its sigma: ``stat + sys`` (the paper's, reproducing both
        of its numbers) or ``sqrt(stat^2 + sys^2)``.

    Returns
    -------
    Combined
        ``(value, uncertainty, weights)``.

    Raises
    ------
    ValueError
        For no inputs, a non-finite number, a negative uncertainty, a zero total uncertainty or one
        that overflows (stat + sys above the largest float).

    Examples
    --------
    >>> from ringwing import experiment as ex
    >>> speed = ex.combine([(16.15, 0.03, 0.30), (15.84, 0.15, 0.15), (15.5, 0.2, 0.5)])  # m/s
    >>> round(speed.value, 2), round(speed.uncertainty, 2)
    (15.94, 0.21)
    """
    if sys_combination not in ("linear", "quadrature"):
        raise ValueError(
            f"sys_combination: {sys_combination!r} is not allowed; choose 'linear' or 'quadrature'"
        )
    triples = []
    for i, item in enumerate(values):
        triple = (item.value, item.stat, item.sys) if hasattr(item, "value") else tuple(item)
        if len(triple) != 3:
            raise ValueError(f"combine: input {i} is {item!r}; expected (value, stat, sys)")
        for name, number in zip(("value", "stat", "sys"), triple, strict=True):
            if isinstance(number, bool) or not isinstance(number, (int, float)) or not math.isfinite(number):
                raise ValueError(f"combine: input {i}: {name} {number!r} is not a finite number")
        if triple[1] < 0 or triple[2] < 0:
            raise ValueError(f"combine: input {i}: uncertainties {triple[1]!r}, {triple[2]!r} must be >= 0")
        triples.append(tuple(float(v) for v in triple))
    if not triples:
        raise ValueError("combine: no values given")
    sigmas = [s + y if sys_combination == "linear" else math.hypot(s, y) for _, s, y in triples]
    if any(s == 0 for s in sigmas):
        zero = sigmas.index(0)
        raise ValueError(
            f"combine: input {zero} has zero uncertainty; an inverse-variance weight needs sigma > 0"
        )
    if not all(math.isfinite(s) for s in sigmas):
        huge = next(i for i, s in enumerate(sigmas) if not math.isfinite(s))
        raise ValueError(
            f"combine: input {huge}: stat + sys overflows a float; give uncertainties below 1e308"
        )
    # weights relative to the smallest sigma: 1/sigma^2 itself underflows to 0 below sigma ~ 1e-154
    # (a ZeroDivisionError for sigma 1e-200) and overflows above 1e154; the ratios lie in (0, 1]
    smallest = min(sigmas)
    relative = [(smallest / s) ** 2 for s in sigmas]
    total = math.fsum(relative)
    weights = tuple(w / total for w in relative)
    # a convex combination: every partial sum is bounded by the largest |value| (no overflow at 1e308)
    value = sum(w * v for w, (v, _, _) in zip(weights, triples, strict=True))
    return Combined(value, smallest / math.sqrt(total), weights)
