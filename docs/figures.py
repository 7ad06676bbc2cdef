"""Regenerate the figures in docs/: ``python docs/figures.py`` (after installing ringwing)."""

from pathlib import Path

import ringwing as rw
from ringwing import analysis, plotting

HERE = Path(__file__).resolve().parent


def main() -> None:
    launch = rw.Launch(speed=15.94, angle_deg=11.77, spin_hz=18.5, height=1.40)
    flights = {
        model: rw.simulate("xzylo-painted", launch, aero=model) for model in ("k-omega-sst", "transition-sst")
    }
    plotting.plot_trajectories(
        flights, HERE / "launch1.png", measured={"distance_m": 38.9, "time_aloft_s": 4.33},
        title="Launch 1 (paper, fig:allResultPlots a, b, o)",
    )  # fmt: skip
    plotting.plot_corridor(analysis.corridor("xzylo-painted", launch), HERE / "corridor.png")
    study = analysis.launch_angle_study()
    best = analysis.optimize(
        "xzylo-painted", rw.Launch(speed=16.0, angle_deg=10.0, spin_hz=50.0, height=1.40),
        uncertainties={**analysis.paper_uncertainties("k-omega-sst"), "speed": 0.3, "spin": 3.0, "height": 0.01},
    )  # fmt: skip
    plotting.plot_launch_angle_study(study, HERE / "launch_angle_study.png", optimum=best)
    plotting.plot_initial_aoa_study(analysis.initial_aoa_study(), HERE / "initial_aoa_study.png")
    for name in ("launch1", "corridor", "launch_angle_study", "initial_aoa_study"):
        print(f"wrote {HERE / (name + '.png')}")


if __name__ == "__main__":
    main()
