"""Write docs/reliability.png and print the cross-validation numbers of docs/experiment.md.

Run ``python docs/reliability.py [OUT.png]`` (about 20 s for the cross-validation, 10 s for the
Monte Carlo check, on two quiet cores).  The figure is drawn by
:func:`ringwing.plotting.reliability.plot_reliability` from the result alone.

The Monte Carlo check draws the same five terms as the first-order predictive distribution of
launch 2 held out (launch values and the scales normal, every shape parameter of the table family
uniform over its range, the discrepancy and the measurement normal) and flies them, to show how
far the linearisation is from the distribution it stands for.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

from ringwing.experiment import crossval
from ringwing.experiment import predictive as pv
from ringwing.experiment.launches import load_launches
from ringwing.plotting.reliability import plot_reliability

DRAWS = 2000
SEED = 1


def cross_validation(out: Path) -> dict:
    result = crossval.cross_validate()
    for title, part in (("calibrated in each fold", result), ("table as is", result["uncalibrated"])):
        print(
            f"\n{title}: MAPE distance {part['mape_distance_pct']:.2f} %, "
            f"time {part['mape_time_aloft_pct']:.2f} %"
        )
        for level in pv.LEVELS:
            c = part[f"coverage_{level}_binomial"]
            print(
                f"  {level} %: {c['inside']}/{c['of']} = {c['fraction']:.2f} (95 % interval "
                f"{c['ci95'][0]:.2f}-{c['ci95'][1]:.2f}; consistent with {c['nominal']:.2f}: "
                f"{c['consistent']})"
            )
        for fold, d in zip(part["folds"], part["details"], strict=True):
            print(
                f"  {fold['held_out']:8s} fitted {'+'.join(d['fitted']) or 'none':6s} "
                f"tau {d['tau_pct']['distance']:.1f} % / {d['tau_pct']['time_aloft']:.1f} %  "
                f"err {fold['distance_err_pct']:+.1f} % / {fold['time_aloft_err_pct']:+.1f} %  "
                f"z {d['z']['distance']:+.2f} / {d['z']['time_aloft']:+.2f}  "
                f"sigma {d['sigma']['distance']:.2f} m / {d['sigma']['time_aloft']:.3f} s"
            )
    print(f"\n{result['seconds']:.1f} s")
    fig = plot_reliability(result)
    fig.savefig(out, dpi=110)
    print(f"wrote {out}")
    return result


def monte_carlo_check(name: str = "launch2") -> None:
    rows = load_launches()
    held = next(m for m in rows if name in m.names)
    model = pv.fit([m for m in rows if m.id != held.id])
    linear = pv.predict_launches(model, [held])[0]
    fit, setup = model.chosen, pv._setup(model.base_model, held.ring)
    rng = np.random.default_rng(SEED)
    values = {
        param: rng.normal(getattr(held, value), getattr(held, sigma), DRAWS)
        for param, (value, sigma) in pv.LAUNCH_TERMS.items()
    }
    values.update({p: rng.uniform(spec.low, spec.high, DRAWS) for p, spec in setup.family.items()})
    if fit.names:
        draws = rng.multivariate_normal([fit.scales[n] for n in fit.names], fit.covariance, DRAWS)
        values.update({n: draws[:, i] for i, n in enumerate(fit.names)})
    batch = setup.simulate(values=values)
    flown = np.stack([batch.column(q) for q in pv.QUANTITIES], axis=1)
    noise = np.sqrt(linear.variances["discrepancy"] + linear.variances["measurement"])
    sample = flown + rng.normal(0.0, 1.0, flown.shape) * noise
    print(f"\nMonte Carlo check of {held.id} held out ({DRAWS} draws, seed {SEED}):")
    for i, (q, unit) in enumerate((("distance", "m"), ("time aloft", "s"))):
        lo68, hi68 = linear.interval("68")[:, i]
        lo95, hi95 = linear.interval("95")[:, i]
        p = np.percentile(sample[:, i], [2.5, 15.87, 50, 84.13, 97.5])
        print(
            f"  {q}: linear {linear.mean[i]:.3f} +- {linear.sigma[i]:.3f} {unit}, "
            f"68 % {lo68:.3f}-{hi68:.3f}, "
            f"95 % {lo95:.3f}-{hi95:.3f}; Monte Carlo median {p[2]:.3f}, sd {sample[:, i].std():.3f}, "
            f"68 % {p[1]:.3f}-{p[3]:.3f}, 95 % {p[0]:.3f}-{p[4]:.3f}"
        )


def main(argv=None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    out = Path(argv[0]) if argv else Path(__file__).with_name("reliability.png")
    cross_validation(out)
    monte_carlo_check()
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
