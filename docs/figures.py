"""Regenerate the figures in docs/: ``python docs/figures.py [OUT_DIR]`` (after installing ringwing).

``docs/figures/*.png`` are the paper's figure set as ``ringwing figures`` writes it (docs/figures.md),
here with the shipped synthetic observation of launch 1 (``ringwing/data/launch1_synthetic_*``:
the k-omega-SST flight filmed by synthetic cameras, not the paper's footage) placed and corrected
by :mod:`ringwing.experiment` as docs/experiment.md describes.  ``launch1.png`` (the README's, as
``ringwing demo`` draws it), ``corridor.png``, ``launch_angle_study.png`` and
``initial_aoa_study.png`` (docs/studies.md) are written beside them.
"""

import json
import sys
from importlib import resources
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np

import ringwing as rw
from ringwing import analysis, plotting
from ringwing import experiment as ex
from ringwing.cli.figures import figure_set

HERE = Path(__file__).resolve().parent
FIGURE_DIR = HERE / "figures"
DATA = resources.files("ringwing").joinpath("data")
#: The outer diameter of the ring the synthetic close-up camera tracks the foremost edge of, m.
RING_DIAMETER_M = 0.097
#: Figures of the set that docs/studies.md shows under their older names.
STUDY_NAMES = {"launch-angle": "launch_angle_study", "initial-aoa": "initial_aoa_study"}
#: Seed of numpy's global generator, for the Sobol figure's bootstrap intervals: ``ringwing figures``
#: asks for Sobol seed 0, which SALib 1.6's ``sobol.analyze`` takes for no seed (``if seed:``) and
#: bootstraps with ``np.random.randint``; seeded here, docs/check_figures.py can redraw the figure
#: exactly (the indices themselves are seeded either way).
BOOTSTRAP_SEED = 0


def _observation(setup: dict, key: str) -> ex.Observation:
    entry = setup["cameras"][key]
    camera = ex.Camera.preset(
        entry["preset"], position_m=tuple(entry["position_m"]), distance_m=entry["distance_m"],
        facing=entry["facing"],
    )  # fmt: skip
    track = ex.read_trk(DATA / f"launch1_synthetic_{key}.trk").track()
    calibration = ex.Calibration(horizontal_sign=entry["horizontal_sign"])
    return ex.Observation(track, camera, calibration, entry["time_offset_s"])


def synthetic_observed() -> list:
    """The synthetic observation of launch 1: GoPro8 and S7 corrected together, and the S9 close-up."""
    setup = json.loads(DATA.joinpath("launch1_synthetic.json").read_text(encoding="utf-8"))
    gopro, s7, s9 = (_observation(setup, key) for key in ("gopro8", "s7", "s9"))
    coupled = ex.coupled_correction(gopro, s7, passes=None)
    xz = plotting.Observed.from_plane(coupled.xz, gopro.camera)
    yz = plotting.Observed.from_plane(coupled.yz, s7.camera)
    wide = xz.merge(yz, label="synthetic observation (GoPro8 and S7)")
    # the close-up marks the ring's foremost edge, which changes side as the ring passes the camera
    plane = s9.plane_data()
    y = np.interp(plane["t_s"], coupled.yz["t_s"], coupled.yz["y_m"])
    depth = ex.close_up_depth_offset(
        plane["x_m"].to_numpy(), s9.camera, s9.camera.depth_offset_m(y), RING_DIAMETER_M
    )
    close = plotting.Observed.from_plane(
        ex.correct_observation(s9, depth), s9.camera, label="synthetic close-up (S9)"
    )
    return [wide, close]


def main(argv=None) -> int:
    """Write the figures into docs/, or into the folder given (docs/check_figures.py compares them)."""
    argv = sys.argv[1:] if argv is None else argv
    out = Path(argv[0]) if argv else HERE
    figure_dir = out / FIGURE_DIR.relative_to(HERE)
    figure_dir.mkdir(parents=True, exist_ok=True)
    written = []
    np.random.seed(BOOTSTRAP_SEED)  # noqa: NPY002 (the global generator is the one SALib draws from)
    for name, fig in figure_set(observed=synthetic_observed()):
        path = plotting.save_figure(fig, figure_dir / f"{name}.png")
        written.append(path)
        if name in STUDY_NAMES:
            written.append(plotting.save_figure(fig, out / f"{STUDY_NAMES[name]}.png"))
        plt.close(fig)
    launch = rw.Launch(speed=15.94, angle_deg=11.77, spin_hz=18.5, height=1.40)
    flights = {
        model: rw.simulate("xzylo-painted", launch, aero=model) for model in ("k-omega-sst", "transition-sst")
    }
    plotting.plot_trajectories(
        flights, out / "launch1.png", measured={"distance_m": 38.9, "time_aloft_s": 4.33},
        title="Launch 1 of the paper, both turbulence models",
    )  # fmt: skip
    plotting.plot_corridor(analysis.corridor("xzylo-painted", launch), out / "corridor.png")
    written += [out / "launch1.png", out / "corridor.png"]
    for path in written:
        print(f"wrote {path}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
