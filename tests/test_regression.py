"""Bit for bit: flights and studies as the commit before the restructuring of issue 16 flew them.

tests/data/regression/e7f837d.json holds fingerprints (SHA-256 of every stored array, the
landing as hex floats) recorded by tests/data/regression/make.py from commit e7f837d, the last
commit before the parameter registry, the Scenario and the compiled validity pre-check.  The
same cases flown now must give the same bytes: tolerance zero.
"""

from __future__ import annotations

import json
import warnings
from pathlib import Path

import pytest

from tests.data.regression.cases import FLIGHTS, STUDIES, fly, study
from tests.data.regression.make import fingerprint_flight, fingerprint_study

RECORD = json.loads((Path(__file__).parent / "data" / "regression" / "e7f837d.json").read_text())


def test_record_is_from_the_commit_before_the_restructuring():
    assert RECORD["recorded_with"]["commit"].startswith("e7f837d")
    assert set(RECORD["flights"]) == set(FLIGHTS) and set(RECORD["studies"]) == set(STUDIES)


@pytest.mark.parametrize("name", sorted(FLIGHTS))
def test_flight_is_bit_identical(name):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        assert fingerprint_flight(fly(name)) == RECORD["flights"][name]


@pytest.mark.parametrize("name", sorted(STUDIES))
def test_study_is_bit_identical(name):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        assert fingerprint_study(study(name)) == RECORD["studies"][name]
