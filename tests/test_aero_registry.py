"""Registry: model names, CSV paths, instances, caching, lazy scipy import."""

import subprocess
import sys

import pytest

from ringwing.aero import AeroModel, AeroTable, Tarr, Weissinger, available_models, get_model
from ringwing.aero.registry import DATA_DIR, TABLES


class Ring:
    outer_diameter = 0.097
    chord_mean = 0.0545


def test_names_and_default():
    assert available_models() == (
        "k-omega-sst",
        "transition-sst",
        "k-omega-sst@2",
        "transition-sst@2",
        "k-omega-sst@3",  # issue 19: v2 smooth at 90 deg, not the default until the lead decides
        "transition-sst@3",
        "k-omega-sst@1",
        "transition-sst@1",
        "k-omega-sst@2-calibrated",  # k-omega-sst@2 with the scales of ringwing.experiment.calibration
        "ribner-pivko",
        "weissinger",
        "tarr",
    )
    assert get_model().name == "k-omega-sst@2"  # the unversioned name is the current version
    assert get_model("K-Omega-SST@1").name == "k-omega-sst@1"
    assert get_model("transition-sst").turbulence_model == "Transition SST"
    assert get_model() is get_model("k-omega-sst")  # cached


def test_theories_need_a_ring():
    assert isinstance(get_model("weissinger", ring=Ring()), Weissinger)
    assert isinstance(get_model("tarr", ring=Ring()), Tarr)
    assert get_model("ribner-pivko", ring=Ring()).reference_area == pytest.approx(0.097 * 0.0545)
    with pytest.raises(ValueError, match="needs ring"):
        get_model("weissinger")


def test_unknown_name_lists_allowed():
    with pytest.raises(
        ValueError,
        match=r"allowed: k-omega-sst, transition-sst, k-omega-sst@2, .*, ribner-pivko, weissinger, tarr",
    ):
        get_model("sa")


def test_instance_and_path(tmp_path):
    model = Weissinger(0.1, 0.05)
    assert get_model(model) is model
    table = get_model(DATA_DIR / TABLES["transition-sst@2"])
    assert isinstance(table, AeroTable) and isinstance(table, AeroModel)
    copy = get_model("k-omega-sst").save(tmp_path / "copy.csv")
    assert get_model(str(copy)).name == "k-omega-sst@2"
    assert get_model(str(copy)).family is None  # a file is only its data; the family comes with the name


def test_import_does_not_import_scipy():
    code = "import sys, ringwing.aero; print('scipy' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "False"
