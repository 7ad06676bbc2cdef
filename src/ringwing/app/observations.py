"""Uploaded observations: a Tracker ``.trk``/``.trz`` or a CSV track in the launch frame, with error bars.

Reading is :func:`ringwing.experiment.read_tracks`; placing is an
:class:`~ringwing.experiment.Observation` of the chosen camera (its plane: xz
for the side cameras, yz for the S7 that films the drift) with the launch's
time on the track's clock.  Error bars are eq:ErrorPosition
(:func:`~ringwing.experiment.position_uncertainty`) with the camera's
tab:ErrorRatesR rates: the 1 cm tracking term and the scale term for every
point; the distortion term needs the camera's position along the axis, which
the paper does not give, so it is left out unless the preset has one, and the
depth terms need a correction the explorer does not make.
"""

from __future__ import annotations

from pathlib import Path

from ..errors import InputError, alternatives
from .fields import FieldError
from .uploads import as_file, decode, in_upload_words

SUFFIXES = (".trk", ".trz", ".zip", ".csv", ".txt", ".tsv")
#: Camera presets the explorer offers, the first the default.
CAMERAS = ("GoPro8", "GoPro4", "S7", "S9", "S10")
#: Length units a file that does not name its own may be read in (Tracker's exported tables);
#: ``FROM_FILE`` reads the unit from the file, as the readers do.
FROM_FILE = "from the file"
LENGTH_UNITS = (FROM_FILE, "m", "cm", "mm")


#: How the explorer words a reader's remedy (:mod:`ringwing.errors`), a setting where the message
#: says "pass ..." or "with ...": the length unit is a control beside the upload; the other
#: choices have none here, so the remedy is the flag of the command that converts the file into
#: a CSV track in metres and seconds, which the explorer reads (``ringwing tracks``).
_CONVERT = "{flag} of ringwing tracks {file} --csv TRACK.csv (then upload TRACK.csv)"
_EXPLORER_CHOICES = {
    "time_unit": ("--time-unit", "s|ms|frames"),
    "frame_rate_hz": ("--frame-rate", "HZ"),
    "trk": ("--trk-name", "NAME"),
    "track": ("--track", "NAME"),
    "delimiter": ("--delimiter", "CHAR"),
    "extra_columns": ("--extra-columns", "ignore"),
}


def _explorer_remedies(filename: str) -> dict:
    def convert(flag, meta):
        return lambda values: _CONVERT.format(
            file=filename, flag=f"{flag} {'|'.join(values) if values else meta}"
        )

    remedies = {name: convert(flag, meta) for name, (flag, meta) in _EXPLORER_CHOICES.items()}
    remedies["length_unit"] = lambda values: (
        "length unit " + (alternatives(values) if values else "m, cm or mm") + " (beside the upload)"
    )
    return remedies


def reader_words(exc: Exception, filename: str) -> str:
    """A reader's error on the upload ``filename`` in the explorer's words: its controls, or the
    command that converts the file, never the API's keywords."""
    if not isinstance(exc, InputError):
        return str(exc) or type(exc).__name__
    fields = {"length_unit": "length unit"}
    return exc.words(fields.get(exc.field), _explorer_remedies(Path(filename).name))


def _sigma(values, camera, axis):
    from ..experiment import ErrorRates, position_uncertainty

    rates = camera.rates.get(axis, ErrorRates(0.0, 0.0, 0.0))
    foot = camera.position_m[{"x": 0, "y": 1, "z": 2}[axis]] if camera.position_m is not None else values
    return position_uncertainty(values, foot, rates)["total"]


def read_observations(
    filename: str, contents: str, camera: str, offset_s: float, length_unit: str = FROM_FILE
) -> dict:
    """The tracks of an upload in the launch frame, as plain lists.

    Parameters
    ----------
    filename, contents : str
        As ``dcc.Upload`` gives them.
    camera : str
        A preset of :data:`CAMERAS`: its plane places the track, its rates give the error bars.
    offset_s : float
        The launch's time on the track's clock, s.
    length_unit : str
        One of :data:`LENGTH_UNITS`: the unit of a file that does not name
        its own (a given unit that contradicts the file is an error).

    Returns
    -------
    dict
        ``source`` (the file name), ``plane`` and ``tracks``: a list of
        ``{"name", "t_s", "<h>_m", "z_m", "sigma_<h>_m", "sigma_z_m"}`` with
        ``<h>`` the plane's horizontal axis (x or y).

    Raises
    ------
    FieldError
        On the ``observations`` field, for an unreadable file (the reader's
        message, naming the upload) or one without any tracked point.
    """
    from ..experiment import Camera, Observation, read_tracks

    data = decode("observations", filename, contents, SUFFIXES)
    if camera not in CAMERAS:
        raise FieldError("camera", f"{camera!r} is not a camera; choose one of {', '.join(CAMERAS)}")
    if length_unit not in LENGTH_UNITS:
        raise FieldError(
            "length_unit", f"{length_unit!r} is not a unit; choose one of {', '.join(LENGTH_UNITS)}"
        )
    preset = Camera.preset(camera)
    options = {} if length_unit == FROM_FILE else {"length_unit": length_unit}
    with as_file(filename, data) as path:
        try:
            tracks = read_tracks(path, **options)
        except UnicodeDecodeError:
            raise FieldError(
                "observations", f"{filename}: not a text file (UTF-8), nor a .trk or .trz"
            ) from None
        except (ValueError, KeyError, IndexError, EOFError) as exc:
            message = in_upload_words(reader_words(exc, filename), path, filename)
            raise FieldError("observations", message) from None
    tracks = [t for t in tracks if len(t.data)]
    if not tracks:
        raise FieldError("observations", f"{filename}: no tracked points in the file")
    horizontal, vertical = preset.axes
    out = []
    for track in tracks:
        plane = Observation(track, preset, time_offset_s=float(offset_s)).plane_data()
        entry = {"name": track.name, "t_s": plane["t_s"].tolist()}
        for axis in (horizontal, vertical):
            values = plane[f"{axis}_m"].to_numpy()
            entry[f"{axis}_m"] = values.tolist()
            entry[f"sigma_{axis}_m"] = _sigma(values, preset, axis).tolist()
        out.append(entry)
    return {"source": filename, "camera": camera, "plane": preset.plane, "tracks": out}


__all__ = ["CAMERAS", "FROM_FILE", "LENGTH_UNITS", "SUFFIXES", "read_observations"]
