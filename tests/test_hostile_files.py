"""Issue 17, item 1: hostile files are safe.

Entity expansion and external entities are refused (defusedxml), zip members are capped in
inflated size and ratio before they are read, a damaged zip is a ``ValueError`` naming the file,
and every reader refuses a file above its size limit (docs/validity.md) with the limit in the
message.  The fuzzing of every reader is tests/test_reader_fuzz.py; the timing (linear in the
input) is benchmarks/readers.py, not a test.
"""

import time
import zipfile
from pathlib import Path

import numpy as np
import pytest

from ringwing import _io
from ringwing.aero import AeroTable
from ringwing.aero import table as aero_table
from ringwing.experiment import (
    CoordSystem,
    _ospxml,
    launches,
    load_launches,
    read_csv_track,
    read_tracker_table,
    read_tracks,
    read_trk,
    read_trz,
    tables,
    tracker,
    write_trk,
)

DATA = Path(__file__).parent / "data"
HANDMADE = DATA / "experiment_handmade.trk"

BILLION_LAUGHS = b"""<?xml version="1.0"?>
<!DOCTYPE lolz [
 <!ENTITY lol "lol">
 <!ENTITY lol2 "&lol;&lol;&lol;&lol;&lol;&lol;&lol;&lol;&lol;&lol;">
 <!ENTITY lol3 "&lol2;&lol2;&lol2;&lol2;&lol2;&lol2;&lol2;&lol2;&lol2;&lol2;">
 <!ENTITY lol4 "&lol3;&lol3;&lol3;&lol3;&lol3;&lol3;&lol3;&lol3;&lol3;&lol3;">
 <!ENTITY lol5 "&lol4;&lol4;&lol4;&lol4;&lol4;&lol4;&lol4;&lol4;&lol4;&lol4;">
 <!ENTITY lol6 "&lol5;&lol5;&lol5;&lol5;&lol5;&lol5;&lol5;&lol5;&lol5;&lol5;">
 <!ENTITY lol7 "&lol6;&lol6;&lol6;&lol6;&lol6;&lol6;&lol6;&lol6;&lol6;&lol6;">
 <!ENTITY lol8 "&lol7;&lol7;&lol7;&lol7;&lol7;&lol7;&lol7;&lol7;&lol7;&lol7;">
 <!ENTITY lol9 "&lol8;&lol8;&lol8;&lol8;&lol8;&lol8;&lol8;&lol8;&lol8;&lol8;">
]>
<object class="org.opensourcephysics.cabrillo.tracker.TrackerPanel">
    <property name="description" type="string">&lol9;</property>
</object>
"""


def _calibrated(tmp_path, name="p.trk"):
    coords = CoordSystem.fixed((100.0, 500.0), 0.0, 200.0)
    frames = np.arange(5)
    return write_trk(
        tmp_path / name,
        {"ring": (frames, 100.0 + 40 * frames, 500.0 - 10 * frames)},
        coords=coords,
        delta_t_ms=1000 / 60,
        stepcount=5,
    )


def test_billion_laughs_is_refused_at_once(tmp_path):
    """The nested entities (10**9 'lol's, 3 GB) are never expanded: refused in well under a second."""
    path = tmp_path / "laughs.trk"
    path.write_bytes(BILLION_LAUGHS)
    start = time.perf_counter()
    with pytest.raises(ValueError, match=r"laughs.trk: line \d+: the document declares the entity 'lol'"):
        read_trk(path)
    assert time.perf_counter() - start < 5.0  # a generous bound for a loaded machine; it takes ~1 ms


def test_external_entity_is_not_read(tmp_path):
    secret = tmp_path / "secret.txt"
    secret.write_text("TOP-SECRET-CONTENT")
    path = tmp_path / "xxe.trk"
    path.write_bytes(
        b'<?xml version="1.0"?>\n<!DOCTYPE r [<!ENTITY x SYSTEM "' + secret.as_uri().encode() + b'">]>\n'
        b'<object class="org.opensourcephysics.cabrillo.tracker.TrackerPanel">\n'
        b'<property name="description" type="string">&x;</property>\n</object>\n'
    )
    with pytest.raises(ValueError, match=r"xxe.trk: line 2: the document declares the entity 'x'") as error:
        read_trk(path)
    assert "TOP-SECRET" not in str(error.value)


def test_external_dtd_is_not_fetched(tmp_path):
    path = tmp_path / "dtd.trk"
    path.write_bytes(
        b'<?xml version="1.0"?>\n<!DOCTYPE r SYSTEM "http://example.invalid/evil.dtd">\n'
        b'<object class="org.opensourcephysics.cabrillo.tracker.TrackerPanel">\n</object>\n'
    )
    with pytest.raises(
        ValueError,
        match=r"dtd.trk: line 2: the document refers to an external file or URL "
        r"\('http://example.invalid/evil.dtd'\)",
    ):
        read_trk(path)


def test_deep_nesting_is_refused(tmp_path):
    depth = 10_000
    path = tmp_path / "deep.trk"
    path.write_bytes(b"<a>" * depth + b"</a>" * depth)
    with pytest.raises(
        ValueError, match=rf"deep.trk: line 1: elements nested more than {_ospxml.MAX_DEPTH} deep"
    ):
        read_trk(path)


def test_blank_lines_are_read_in_one_pass(tmp_path):
    """A megabyte of blank lines inside the root (47 s on main: the text was grown by +=) is one join."""
    text = HANDMADE.read_text()
    head, tail = text.split("\n", 2)[:2], text.split("\n", 2)[2]
    path = tmp_path / "blank.trk"
    path.write_text("\n".join(head) + "\n" + "\n" * 1_000_000 + tail)
    start = time.perf_counter()
    project = read_trk(path)
    assert time.perf_counter() - start < 20.0  # correctness bound only; benchmarks/readers.py times it
    assert [t.name for t in project.tracks] == [t.name for t in read_trk(HANDMADE).tracks]


def test_a_repeated_array_element_is_an_error(tmp_path):
    """Issue 17: a frame marked twice was silently overwritten by the second mark."""
    path = _calibrated(tmp_path)
    text = path.read_text()
    start = text.index('<property name="[2]" type="object">')
    end = text.index("</property>", text.index("</object>", start)) + len("</property>")
    path.write_text(text[:end] + "\n" + text[start:end] + text[end:])
    with pytest.raises(
        ValueError,
        match=r"p.trk: element .*framedata/\[2\] \(line \d+\): array element \[2\] "
        "is given twice",
    ):
        read_trk(path)


def test_a_huge_array_index_is_refused(tmp_path):
    path = _calibrated(tmp_path)
    path.write_text(path.read_text().replace('name="[4]"', 'name="[99999999999]"'))
    with pytest.raises(ValueError, match="may hold up to 10,000,000"):
        read_trk(path)


def test_an_uncalibrated_project_is_pixels(tmp_path):
    """Issue 17: a .trk without a coordinate system printed pixels as metres."""
    text = HANDMADE.read_text()
    start = text.index('<property name="coords" type="object">')
    end = text.index('<property name="', text.index("</object>\n    </property>", start) + 5)
    path = tmp_path / "nocoords.trk"
    path.write_text(text[:start] + text[end:])
    with pytest.raises(
        ValueError, match=r"nocoords.trk: .*no calibration .*positions are pixels, not lengths"
    ):
        read_trk(path)
    with pytest.raises(ValueError, match="no calibration"):
        read_tracks(path)
    project = read_trk(path, uncalibrated="pixels")
    assert project.coords.scale_keys == ((0, 1.0, 1.0),)
    with pytest.raises(ValueError, match="uncalibrated: 'metres' is not allowed"):
        read_trk(path, uncalibrated="metres")


def _zip(path, members, compression=zipfile.ZIP_DEFLATED):
    with zipfile.ZipFile(path, "w", compression) as archive:
        for name, data in members.items():
            archive.writestr(name, data)
    return path


def test_a_zip_bomb_is_refused_before_inflating(tmp_path):
    """A member that inflates to 60 MB of zeros (ratio ~1000) is refused from the zip's directory."""
    path = _zip(tmp_path / "bomb.trz", {"p.trk": b"\0" * 60_000_000})
    with pytest.raises(
        ValueError,
        match=r"bomb.trz!/p.trk: inflates to 60,000,000 bytes, more than the "
        r"50,000,000 bytes",
    ):
        read_trz(path)


def test_a_compression_ratio_beyond_xml_is_refused(tmp_path):
    path = _zip(tmp_path / "ratio.trz", {"p.trk": b" " * 5_000_000})
    with pytest.raises(ValueError, match=r"ratio.trz!/p.trk: inflates \d+ times, more than the 200 times"):
        read_trz(path)


def test_a_member_larger_than_its_directory_says_is_damaged(tmp_path):
    """A directory that claims 10 bytes for a larger member: read as 10 bytes, and the CRC refuses them."""
    good = _calibrated(tmp_path)
    path = _zip(tmp_path / "lies.trz", {"p.trk": good.read_bytes()})
    raw = bytearray(path.read_bytes())
    local, central = raw.index(b"PK\x03\x04"), raw.index(b"PK\x01\x02")
    raw[local + 22 : local + 26] = (10).to_bytes(4, "little")  # uncompressed size, local header
    raw[central + 24 : central + 28] = (10).to_bytes(4, "little")  # and in the central directory
    path.write_bytes(bytes(raw))
    with pytest.raises(ValueError, match=r"lies.trz!/p.trk: the zip member is damaged"):
        read_trz(path)


def test_a_bad_crc_names_the_file(tmp_path):
    good = _calibrated(tmp_path)
    path = _zip(tmp_path / "crc.trz", {"p.trk": good.read_bytes()}, compression=zipfile.ZIP_STORED)
    raw = bytearray(path.read_bytes())
    at = raw.index(b"TrackerPanel")
    raw[at] ^= 0x20  # 'T' -> 't': the stored bytes no longer match the CRC
    path.write_bytes(bytes(raw))
    with pytest.raises(
        ValueError, match=r"^\S*crc.trz!/p.trk: the zip member is damaged \(Bad CRC-32"
    ) as error:
        read_trz(path)
    assert "\n" not in str(error.value)


def test_a_truncated_zip_names_the_file(tmp_path):
    good = _calibrated(tmp_path)
    path = _zip(tmp_path / "cut.trz", {"p.trk": good.read_bytes()})
    path.write_bytes(path.read_bytes()[:-30])
    with pytest.raises(ValueError, match=r"cut.trz: not a zip file"):
        read_trz(path)


@pytest.mark.parametrize(
    ("module", "name", "read", "suffix"),
    [
        (tracker, "MAX_TRK_BYTES", read_trk, ".trk"),
        (tables, "MAX_TABLE_BYTES", lambda p: read_csv_track(p, length_unit="m", time_unit="s"), ".csv"),
        (tables, "MAX_TABLE_BYTES", lambda p: read_tracker_table(p, length_unit="m"), ".txt"),
        (tables, "MAX_TABLE_BYTES", read_tracks, ".csv"),
        (launches, "MAX_LAUNCHES_BYTES", load_launches, ".csv"),
    ],
)
def test_every_reader_states_its_size_limit(tmp_path, monkeypatch, module, name, read, suffix):
    monkeypatch.setattr(module, name, 1000)
    path = tmp_path / f"big{suffix}"
    path.write_bytes(b"x" * 1001)
    with pytest.raises(
        ValueError, match=rf"big{suffix}: more than 1,000 bytes, the limit for .* \(docs/validity.md\)"
    ):
        read(path)
    path.write_bytes(b"x" * 1000)  # at the limit the file is read (and refused for what it holds)
    with pytest.raises(ValueError) as error:
        read(path)
    assert "the limit" not in str(error.value)


def test_the_aero_table_states_its_size_limit(tmp_path, monkeypatch):
    monkeypatch.setattr(aero_table, "MAX_FILE_BYTES", 1000)
    path = tmp_path / "big.csv"
    path.write_bytes(b"x" * 1001)
    with pytest.raises(
        ValueError, match=r"big.csv: 1001 bytes is more than the 1000 bytes an aero table may have"
    ):
        AeroTable.load(path)


def test_camera_files_state_their_size_limit(tmp_path, monkeypatch):
    pytest.importorskip("cv2")
    from ringwing.experiment.camera import storage
    from ringwing.experiment.camera.storage import read_camera
    from ringwing.experiment.camera.tracks import read_pixel_track

    monkeypatch.setattr(storage, "MAX_CAMERA_BYTES", 1000)
    path = tmp_path / "cam.yml"
    path.write_bytes(b"%YAML:1.0\n" + b"#" * 1000)
    with pytest.raises(
        ValueError, match=r"cam.yml: more than 1,000 bytes, the limit for a camera calibration file"
    ):
        read_camera(path)
    monkeypatch.setattr(tables, "MAX_TABLE_BYTES", 1000)
    track = tmp_path / "px.csv"
    track.write_bytes(b"t_s,x_px,y_px\n" + b"0,1,2\n" * 200)
    with pytest.raises(ValueError, match=r"px.csv: more than 1,000 bytes, the limit for a pixel track"):
        read_pixel_track(track)


def test_a_fifo_is_read_only_up_to_the_limit(tmp_path):
    """A device that never ends (here /dev/zero) is cut at the limit, not read to exhaustion."""
    zero = Path("/dev/zero")
    if not zero.exists():
        pytest.skip("no /dev/zero")
    with pytest.raises(_io.FileTooLarge, match="/dev/zero: more than 1,000,000 bytes"):
        _io.read_limited(zero, 1_000_000, "a test file")
