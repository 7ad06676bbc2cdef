"""Tracker's own files (.trk, .trz) as Tracker shows them (issue 8, 'Reading observations').

Expected numbers are worked out by hand from the Tracker/OSP sources (docs/experiment.md):
ImageCoordSystem.updateTransforms (image = origin + R(angle) scale, image y down, angle stored in
degrees), VideoClip.includesFrame and StepperClipControl/VideoPlayer.getStepTime
(t = (step*delta_t*stepsize + starttime)/1000 s).
"""

import math
import zipfile
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from ringwing.experiment import _ospxml
from ringwing.experiment.tracker import CoordSystem, read_trk, read_trz, write_trk

DATA = Path(__file__).parent / "data"
HANDMADE = DATA / "experiment_handmade.trk"


def test_handmade_project_world_coordinates_and_times_as_tracker_shows_them():
    project = read_trk(HANDMADE)
    assert project.length_unit == "cm"
    assert [t.name for t in project.tracks] == ["ring", "stick end"]
    assert project.other_tracks == (("axes", "org.opensourcephysics.cabrillo.tracker.CoordAxes"),)
    ring = project.track("ring").data
    # steps of the clip: startframe 2, stepsize 2, stepcount 4 -> frames 2, 4, 6, 8; frames 1 and 9
    # are marked but not steps, so Tracker does not show them
    assert ring["frame"].tolist() == [2, 4, 6, 8]
    assert project.track("ring").provenance["frames_outside_clip"] == [1, 9]
    # starttime 1000 ms, delta_t 10 ms, stepsize 2: t = 1.00, 1.02, 1.04, 1.06 s
    np.testing.assert_allclose(ring["t_s"], [1.00, 1.02, 1.04, 1.06], rtol=0, atol=1e-15)
    # frames 2, 4: key frame 0 (origin 640,360 px, angle 0, 100 px/cm); frames 6, 8: key frame 6
    # (origin 600,380 px, angle 90 deg: the world x axis points up the image, 200 px/cm).
    # (740,260) px -> (1, 1) cm; (640,560) -> (0, -2) cm; (800,180) -> (1, -1) cm; (600,380) -> (0, 0)
    np.testing.assert_allclose(ring["x_m"], [0.01, 0.0, 0.01, 0.0], rtol=0, atol=1e-15)
    np.testing.assert_allclose(ring["y_m"], [0.01, -0.02, -0.01, 0.0], rtol=0, atol=1e-15)
    stick = project.track("stick end").data
    assert stick["frame"].tolist() == [4]
    np.testing.assert_allclose([stick["x_m"][0], stick["y_m"][0]], [0.005, 0.0], atol=1e-15)
    assert project.clip.frame_rate_hz == pytest.approx(100.0)
    assert "trailing null" in project.description  # CDATA text read back


def test_angle_is_stored_in_degrees():
    """ImageCoordSystem.FrameData saves getAngle(n)*180/Math.PI; the loader multiplies by PI/180."""
    coords = read_trk(HANDMADE).coords
    c, s = coords.angle_keys[1][1:]
    assert math.degrees(math.atan2(s, c)) == pytest.approx(90.0)


def test_to_image_inverts_to_world_and_matches_the_java_matrix():
    coords = CoordSystem.fixed((615.9331476323121, 538.2729805013928), 1.273030020056704, 5763.384311147731)
    x, y = coords.to_image([0], [0.01], [0.02])
    a = math.radians(1.273030020056704)
    sx = 5763.384311147731
    # updateTransforms: (sx cos, -sy sin, -sx sin, -sy cos, tx, ty) as (m00, m10, m01, m11, m02, m12)
    assert x[0] == pytest.approx(sx * math.cos(a) * 0.01 - sx * math.sin(a) * 0.02 + 615.9331476323121)
    assert y[0] == pytest.approx(-sx * math.sin(a) * 0.01 - sx * math.cos(a) * 0.02 + 538.2729805013928)
    wx, wy = coords.to_world([0], x, y)
    assert (wx[0], wy[0]) == pytest.approx((0.01, 0.02), abs=1e-15)


@settings(max_examples=60, deadline=None)
@given(
    ox=st.floats(-2000, 2000), oy=st.floats(-2000, 2000), angle=st.floats(-180, 180),
    scale=st.floats(0.5, 5000), wx=st.floats(-50, 50), wy=st.floats(-50, 50),
)
def test_image_world_round_trip(ox, oy, angle, scale, wx, wy):
    coords = CoordSystem.fixed((ox, oy), angle, scale)
    px, py = coords.to_image([3], [wx], [wy])
    bx, by = coords.to_world([3], px, py)
    assert bx[0] == pytest.approx(wx, abs=1e-9 * (1 + abs(ox) + abs(oy)))
    assert by[0] == pytest.approx(wy, abs=1e-9 * (1 + abs(ox) + abs(oy)))


def test_writer_round_trip_and_layout(tmp_path):
    coords = CoordSystem.fixed((100.5, 900.25), 12.5, 87.5)
    frames = np.array([3, 4, 7])
    x, y = coords.to_image(frames, [0.1, 0.2, 0.3], [1.0, 1.1, 1.2])
    path = write_trk(tmp_path / "w.trk", {"A & B": (frames, x, y)}, coords=coords, delta_t_ms=1000 / 60,
                     stepcount=10, starttime_ms=250.0, length_unit="mm")
    text = path.read_text()
    # Tracker's line layout: a nested object on the line after its property, same indentation
    layout = '    <property name="coords" type="object">\n    <object class="org.opensourcephysics.media.'
    assert layout + 'core.ImageCoordSystem">' in text
    assert '<property name="angle" type="double">12.5</property>' in text  # degrees, as FrameData
    assert "<![CDATA[A & B]]>" in text
    project = read_trk(path)
    data = project.track("A & B").data
    np.testing.assert_allclose(data["x_m"], [1e-4, 2e-4, 3e-4], rtol=1e-12)  # mm -> m
    np.testing.assert_allclose(data["y_m"], [1e-3, 1.1e-3, 1.2e-3], rtol=1e-12)
    np.testing.assert_allclose(data["t_s"], 0.25 + frames / 60, rtol=1e-14)


@pytest.mark.parametrize(
    ("value", "java"),
    [(0.0, "0.0"), (1.0, "1.0"), (-0.5, "-0.5"), (1e-4, "1.0E-4"), (0.001, "0.001"), (1234567.0, "1234567.0"),
     (1e7, "1.0E7"), (12345678.9, "1.23456789E7"), (16.666666666666668, "16.666666666666668"),
     (5763.384311147731, "5763.384311147731"), (2.5e-12, "2.5E-12"), (100.0, "100.0")],
)
def test_doubles_are_written_as_java_writes_them(value, java):
    assert _ospxml.java_double(value) == java
    assert float(java) == value


def _edit(tmp_path, old, new, name="edited.trk"):
    text = HANDMADE.read_text()
    assert old in text
    path = tmp_path / name
    path.write_text(text.replace(old, new, 1))
    return path


def test_malformed_xml_names_file_and_line(tmp_path):
    path = _edit(tmp_path, "</object>\n    </property>\n    <property name=\"clipcontrol\"", "<broken")
    with pytest.raises(ValueError, match=r"edited\.trk: malformed XML at line \d+"):
        read_trk(path)


def test_a_bad_number_names_the_element_and_line(tmp_path):
    path = _edit(tmp_path, '<property name="x" type="double">740.0</property>',
                 '<property name="x" type="double">7a0</property>')
    message = r"tracks/item\[1\]/framedata/\[2\]/x \(line 94\): '7a0' is not a valid double"
    with pytest.raises(ValueError, match=message):
        read_trk(path)


def test_a_mark_without_y_is_an_error_or_dropped_and_counted(tmp_path):
    path = _edit(tmp_path, '<property name="y" type="double">560.0</property>', "")
    message = r"tracks/item\[1\]/framedata/\[4\] \(line \d+\): column 'y_m': image y None"
    with pytest.raises(ValueError, match=message):
        read_trk(path)
    ring = read_trk(path, drop_invalid=True).track("ring")
    assert ring.dropped_rows == 1 and ring.data["frame"].tolist() == [2, 6, 8]
    assert ring.provenance["dropped_reasons"] == {"missing or non-numeric": 1}


def test_length_unit_must_be_known_and_consistent(tmp_path):
    path = _edit(tmp_path, '<property name="length_unit" type="string">cm</property>', "")
    with pytest.raises(ValueError, match="length unit is not in the file; pass length_unit="):
        read_trk(path)
    assert read_trk(path, length_unit="mm").track("ring").data["x_m"][0] == pytest.approx(0.001)
    refused = "length_unit: the file says its lengths are in 'cm', not 'm'; leave the unit out or give "
    refused += "length_unit='cm'"
    with pytest.raises(ValueError, match=refused):
        read_trk(HANDMADE, length_unit="m")
    furlong = _edit(tmp_path, '<property name="length_unit" type="string">cm</property>',
                    '<property name="length_unit" type="string">in</property>', "in.trk")
    with pytest.raises(ValueError, match="'in' is not a known length unit; allowed: m, cm, mm"):
        read_trk(furlong)


def test_unsupported_features_are_refused(tmp_path):
    shifted = _edit(tmp_path, '<property name="frameshift" type="int">0</property>',
                    '<property name="frameshift" type="int">3</property>')
    with pytest.raises(ValueError, match="frameshift 3 is not supported"):
        read_trk(shifted)
    other = tmp_path / "frame.trk"
    other.write_text('<?xml version="1.0" encoding="UTF-8"?>\n<object class="org.opensourcephysics.cabrillo.'
                     'tracker.TFrame">\n</object>\n')
    with pytest.raises(ValueError, match=r"the root object is '[\w.]+\.TFrame'"):
        read_trk(other)
    control_dt = '<property name="delta_t" type="double">10.0</property>\n        <property name="frame"'
    no_dt = _edit(tmp_path, control_dt, '<property name="frame"', "nodt.trk")
    project = read_trk(no_dt)  # falls back to the image video's delta_t
    assert project.clip.delta_t_ms == 10.0


def test_trz_reads_the_trk_inside(tmp_path):
    trz = tmp_path / "flight.trz"
    with zipfile.ZipFile(trz, "w") as archive:
        archive.write(HANDMADE, "flight.trk")
        archive.writestr("flight.mp4", b"\x00\x00\x00\x18ftypmp42")
        archive.writestr("flight_thumbnail.png", b"\x89PNG")
    project = read_trz(trz)
    assert project.source.endswith("flight.trz!/flight.trk")
    assert project.track("ring").data["frame"].tolist() == [2, 4, 6, 8]


def test_trz_without_trk_or_not_a_zip_or_ambiguous(tmp_path):
    empty = tmp_path / "video.trz"
    with zipfile.ZipFile(empty, "w") as archive:
        archive.writestr("video.mp4", b"\x00")
    message = r"video\.trz: the zip holds no \.trk project \(it holds video\.mp4\)"
    with pytest.raises(ValueError, match=message):
        read_trz(empty)
    fake = tmp_path / "fake.trz"
    fake.write_text("not a zip")
    with pytest.raises(ValueError, match="not a zip file"):
        read_trz(fake)
    two = tmp_path / "two.trz"
    with zipfile.ZipFile(two, "w") as archive:
        archive.write(HANDMADE, "a.trk")
        archive.write(HANDMADE, "b.trk")
    with pytest.raises(ValueError, match=r"several projects \['a.trk', 'b.trk'\]; choose one with trk="):
        read_trz(two)
    assert read_trz(two, trk="b.trk").source.endswith("two.trz!/b.trk")


def test_track_lookup_errors_name_the_tracks():
    project = read_trk(HANDMADE)
    with pytest.raises(ValueError, match=r"no point-mass track 'ball'; it has \['ring', 'stick end'\]"):
        project.track("ball")
    with pytest.raises(ValueError, match="it has 2 point-mass tracks"):
        project.track()
    assert project.track("ring").to_dict()["frame"] == [2, 4, 6, 8]
