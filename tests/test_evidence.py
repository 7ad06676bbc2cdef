"""Issue 17, item 3: evidence before a number.

``spin-rate`` finds a spin only in a significant periodic signal (a false-alarm probability against
the noise floor, and a swing of at least one luma level); a launches file with a repeated id is an
error; a flag given twice with two values is an error; frames marked twice are errors.  (An
observation without overlap in time is tests/test_edge_numbers.py; an uncalibrated .trk
tests/test_hostile_files.py.)
"""

from __future__ import annotations

import numpy as np
import pytest

from ringwing.cli import main
from ringwing.experiment import load_launches, read_csv_track
from ringwing.experiment.video.spin import (
    MAX_FALSE_ALARM,
    NoSpinFound,
    false_alarm_probability,
    spin_from_signal,
)

FRAMES = np.arange(300)
MARKER = -8 * np.maximum(0, np.sin(2 * np.pi * 23.0 * FRAMES / 960 + 0.3))  # a dark line, half of each turn


def test_white_noise_has_its_false_alarm_probability():
    """The test's own calibration: on white noise the false alarms at 5 % happen about 5 % of the time."""
    rng = np.random.default_rng(2)
    chances = np.array([false_alarm_probability(rng.normal(size=256))[0] for _ in range(400)])
    assert 0.02 < np.mean(chances < 0.05) < 0.09  # binomial, 400 trials: 5 % +- 2.2 % (2 sigma)
    assert np.mean(chances < MAX_FALSE_ALARM) < 0.01


@pytest.mark.parametrize(
    ("signal", "why"),
    [
        (
            100 + np.random.default_rng(1).normal(0, 3, 300),
            "what noise makes with probability",
        ),  # 89 Hz before
        (np.full(300, 100.0), "swings by"),
        (100 + 0.3 * ((FRAMES % 12) / 12) + np.random.default_rng(1).normal(0, 0.02, 300), "swings by 0.3"),
    ],
    ids=["noise", "constant", "keyframe flicker"],
)
def test_no_spin_in_a_signal_without_one(signal, why):
    """Issue 17: random noise gave 89 Hz and a static clip's keyframe flicker 2.46 Hz."""
    with pytest.raises(NoSpinFound, match=f"^spin: no spin found in frames 0 to 299: .*{why}"):
        spin_from_signal(FRAMES, signal, 960.0)


@pytest.mark.parametrize("noise", [0.5, 2.0])
def test_a_marker_line_in_noise_is_found(noise):
    signal = 100 + MARKER + np.random.default_rng(3).normal(0, noise, FRAMES.size)
    assert spin_from_signal(FRAMES, signal, 960.0).spin_hz == pytest.approx(23.0, rel=5e-3)


@pytest.fixture(scope="module")
def static_clip(tmp_path_factory):
    """A clip of a still picture, H.264 with keyframes every 12 frames (the codec's flicker only)."""
    pytest.importorskip("av")
    from tests import _render as render

    picture = render.background_image(320, 240)
    path = tmp_path_factory.mktemp("static") / "static.mp4"
    return render.encode((picture for _ in range(120)), path, 30.0, 23)


def test_spin_rate_of_a_static_clip_says_no_spin_found(static_clip, capsys):
    assert main(["spin-rate", str(static_clip)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("ringwing: error: spin: no spin found"), err


def test_spin_rate_of_noise_says_no_spin_found(tmp_path, capsys):
    pytest.importorskip("av")
    from tests import _render as render

    rng = np.random.default_rng(4)
    frames = (rng.integers(0, 256, (240, 320, 3), dtype=np.uint8) for _ in range(90))
    path = render.encode(frames, tmp_path / "noise.mp4", 30.0, 23)
    assert main(["spin-rate", str(path)]) == 2  # 89 Hz on main: now no frequency, one line
    captured = capsys.readouterr()
    assert captured.out == "" and len(captured.err.strip().splitlines()) == 1
    assert "no spin found" in captured.err or "frames with a brightness" in captured.err


# -- launches files ---------------------------------------------------------------------------------

HEADER = (
    "id,aliases,ring,speed_m_s,speed_sigma_m_s,angle_deg,angle_sigma_deg,spin_hz,spin_sigma_hz,height_m,"
    "height_sigma_m,distance_m,distance_sigma_m,time_aloft_s,time_aloft_sigma_s,source"
)
ROW = "xzylo-painted,15.94,0.21,11.77,0.34,18.5,0.4,1.40,0.01,38.9,0.2,4.33,0.07,tab:LaunchComparisonStats"


@pytest.mark.parametrize(
    ("rows", "match"),
    [
        ([f"a,,{ROW}", f"a,,{ROW}"], "launches.csv:3: launch 'a' is already named on line 2"),
        ([f"a,b,{ROW}", f"c,b,{ROW}"], "launches.csv:3: launch 'b' is already named on line 2"),
        ([f"a,a,{ROW}"], "launches.csv:2: launch 'a' is already named on line 2"),
        ([], "launches.csv:1: the file has a header but no launch"),
        ([f"a,,{ROW}".replace(",0.21,", ",nan,")], "column 'speed_sigma_m_s': 'nan' is not allowed"),
        ([f"a,,{ROW}".replace(",0.21,", ",-0.21,")], "'-0.21' is not allowed; a finite number >= 0"),
        (
            [f"a,,{ROW}".replace(",15.94,", ",inf,")],
            "column 'speed_m_s': 'inf' is not allowed; a finite number",
        ),
        ([f",,{ROW}"], "launches.csv:2: column 'id' is empty"),
    ],
)
def test_a_launches_file_says_each_launch_once(tmp_path, rows, match):
    """Issue 17: duplicate ids flew a launch twice; a header alone printed an empty table."""
    path = tmp_path / "launches.csv"
    path.write_text("\n".join([HEADER, *rows]) + "\n")
    with pytest.raises(ValueError, match=match):
        load_launches(path)


def test_the_cli_refuses_a_launches_file_with_a_repeated_id(tmp_path, capsys):
    path = tmp_path / "launches.csv"
    path.write_text("\n".join([HEADER, f"a,,{ROW}", f"a,,{ROW}"]) + "\n")
    assert main(["launches", "--file", str(path)]) == 2
    assert "launch 'a' is already named on line 2" in capsys.readouterr().err


# -- repeated flags; repeated frames -----------------------------------------------------------------


@pytest.mark.parametrize(
    ("argv", "fragment"),
    [
        (
            ["corridor", "--uncertainty", "table=0.5", "--uncertainty", "table=1"],
            "--uncertainty: table is given twice, as table=0.5 and as table=1.0",
        ),
        (["simulate", "--speed", "10", "--speed", "12"], "--speed: given twice, as 10.0 and as 12.0"),
        (["simulate", "--method", "rk4", "--method", "euler"], "--method: given twice, as rk4 and as euler"),
        (["montecarlo", "-n", "5", "-n", "6"], "-n: given twice, as 5 and as 6"),
        (["tracks", "x.trk", "--length-unit", "m", "--length-unit", "cm"], "--length-unit: given twice"),
    ],
)
def test_a_flag_given_twice_with_two_values_is_an_error(argv, fragment, capsys):
    """Issue 17: '--uncertainty table=0.5 --uncertainty table=1': one value won silently."""
    assert main(argv) == 2
    assert fragment in capsys.readouterr().err


def test_a_flag_given_twice_with_one_value_is_not(capsys):
    assert main(["simulate", "--speed", "10", "--speed", "10.0", "--json"]) == 0
    capsys.readouterr()


def test_a_frame_given_twice_in_a_csv_track_is_an_error(tmp_path):
    path = tmp_path / "t.csv"
    path.write_text("frame,t_s,x_m,y_m\n0,0.0,0.1,1.4\n1,0.0167,0.35,1.45\n1,0.0333,0.6,1.49\n")
    with pytest.raises(
        ValueError, match=r"t.csv: line 4: column 'frame': frame 1 is given twice \(also at line 3\)"
    ):
        read_csv_track(path)
    track = read_csv_track(path, drop_invalid=True)
    assert track.dropped_rows == 1 and track.provenance["dropped_reasons"] == {"duplicated frame": 1}
