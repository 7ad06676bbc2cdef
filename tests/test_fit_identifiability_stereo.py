"""Identifiability with two cameras (issue 15, item 5): the study of test_fit_identifiability rerun in 3-D.

The paper's launch 1 simulated and filmed by a synthetic stereo pair beside the launch plane
(ringwing.experiment.camera.synthetic: two 4K cameras 22 m from the plane, as the synthetic GoPro8,
8 m apart, 60 fps, lens distortion, 1 px tracking noise), triangulated with a covariance per point
and fitted with the full covariances (PointChannel); the same six parameters and start as the
one-camera study.

Measured (5 seeds): every fit converges; the truth lies within 3 sigma; the launch angle and the
initial AoA are each determined to 0.08 deg (one camera: 0.55 and 0.57 deg) but their correlation
stays at -0.9988 to -0.9989: the issue's target |rho| < 0.9 is NOT met.  Adding the paper's S9
close-up (960 fps, 3.3 m, the first 0.25 s, 3 mm per coordinate) gives 0.023 deg and -0.997; the
pair at 240 fps and 0.3 px still -0.9988.  At the paper's positions, the S9 and the GoPro8
triangulated while both see the ring (0.2 s) with the GoPro8's plane after: -0.9992.  The
trajectory depends on the two through nearly one combination in the model (their sum, the axis
elevation at release), whatever the cameras; the tests record the correlation rather than
requiring the target.
"""

from __future__ import annotations

import numpy as np
import pytest

pytest.importorskip("cv2")

import ringwing as rw
from ringwing.experiment import synthetic
from ringwing.experiment.camera.synthetic import synthetic_stereo_throw
from ringwing.experiment.trajectory_fit import fit_throws

TRIALS = 3
TRUE = {"speed": 15.94, "angle": 11.77, "spin": 18.5, "aoa": 0.0, "height": 1.4, "cd": 1.0}
START = {"speed": 15.2, "angle": 10.3, "spin": 23.0, "aoa": 2.0, "height": 1.32, "cd": 1.08}


@pytest.fixture(scope="module")
def trials():
    launch = rw.Launch(**synthetic.LAUNCH1)
    return [fit_throws(synthetic_stereo_throw(launch, seed=seed)[0], dict(START)) for seed in range(TRIALS)]


def test_a_stereo_pair_determines_every_parameter(trials):
    for r in trials:
        assert r.converged
        for name, true in TRUE.items():
            assert abs(r.values[name] - true) <= 3 * r.errors[name], (name, r.values[name], r.errors[name])
        # the triangulation's covariances describe its errors: measured chi2/dof 0.99-1.02 (783 values)
        assert 0.8 < r.reduced_chi2 < 1.2
        # one camera (test_fit_identifiability, seed 0): 0.55 deg and 0.57 deg
        assert r.errors["angle"] < 0.15 and r.errors["aoa"] < 0.15  # deg


def test_the_launch_angle_and_aoa_correlation_measured(trials):
    names = trials[0].names
    rho = np.mean([r.correlation[names.index("angle"), names.index("aoa")] for r in trials])
    # the target is |rho| < 0.9; measured -0.9988 (module docstring): recorded, not met
    assert -0.9995 < rho < -0.99
    # the pairs one camera could not tell apart besides (angle/height -0.92, AoA/height +0.91) are
    # separated: measured -0.73 and +0.70
    mean = np.mean([r.correlation for r in trials], axis=0)
    pairs = {(names[i], names[j]) for i in range(6) for j in range(i + 1, 6) if abs(mean[i, j]) > 0.9}
    assert pairs == {("angle", "aoa")}


def test_3d_observations_go_into_compare():
    from ringwing.experiment.compare import compare

    launch = rw.Launch(**synthetic.LAUNCH1)
    throw, flight = synthetic_stereo_throw(launch, seed=7)
    (channel,) = throw.channels
    result = compare(flight, channel.table(), quantities=["x_m", "y_m", "z_m"])
    for name in ("x_m", "y_m", "z_m"):
        metric = result.metrics[name]
        assert metric["n"] > 200
        # the noise is the triangulation's own: chi^2 per point near 1 with the marginal sigmas
        assert 0.7 < metric["chi2_per_point"] < 1.3, (name, metric["chi2_per_point"])


def test_the_papers_positions_s9_and_gopro8_triangulated():
    """The S9 close-up (1280x720, 4 m of the plane across from 3.3 m) and the GoPro8 (4K, 45 m across
    from 22 m) at the synthetic cameras' positions, triangulated where both see the ring (the first
    0.2 s, 240 fps, 1 px), with the GoPro8's plane for the rest of the flight (1 px = 1.2 cm).
    Measured: -0.9992 with 0.072 deg on the angle; the GoPro8's plane alone -0.9993, 0.11 deg."""
    from ringwing.experiment.camera import CameraModel
    from ringwing.experiment.camera.synthetic import film_pair
    from ringwing.experiment.throws import PointChannel, Throw, synthetic_throw

    launch = rw.Launch(**synthetic.LAUNCH1)
    table = rw.simulate("xzylo-painted", launch).resample(0.001)
    lens = np.array([-0.05, 0.01, 0, 0, 0])
    s9 = CameraModel([[1056.0, 0, 640], [0, 1056, 360], [0, 0, 1]], lens, (1280, 720))
    gopro8 = CameraModel([[1877.0, 0, 1920], [0, 1877, 1080], [0, 0, 1]], lens, (3840, 2160))
    positions = (synthetic.SETUP["s9"]["position_m"], synthetic.SETUP["gopro8"]["position_m"])
    t, points, covariance, _ = film_pair(
        table, s9, gopro8, *positions, frame_rate_hz=240, sigma_px=1.0, seed=0
    )
    assert 40 < t.size < 60 and t[-1] < 0.25  # only while the ring is in the S9's view
    plane_camera = (*synthetic.cameras()["gopro8"], synthetic.SETUP["gopro8"]["time_offset_s"])
    plane, _ = synthetic_throw(launch, [plane_camera], seed=50, sigma=0.012)
    throw = Throw((PointChannel(t, points, covariance, "S9+GoPro8"), *plane.channels), launch)
    fit = fit_throws(throw, dict(START))
    names = fit.names
    assert fit.converged
    rho = fit.correlation[names.index("angle"), names.index("aoa")]
    assert -0.9999 < rho < -0.99  # measured -0.9992: the target |rho| < 0.9 is not met
    assert fit.errors["angle"] < 0.1  # deg
