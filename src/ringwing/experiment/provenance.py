"""What each data-dependent choice of the shipped tables and calibration saw of the measured launches.

The record behind the provenance table of docs/aero.md ('What saw which measurement'; issue 19):
every choice that a measured number of tab:LaunchComparisonStats or tab:AoAComparisonStats
could have moved, with the numbers it saw.  ``outcomes`` are the measured distances and times
aloft (and their sigmas); ``launch_values`` the measured speed, angle, spin and height.  Launch 5
and L3 are one flight (one row of the launches file, id ``launch5``).

tests/test_no_hidden_choice.py regenerates the shipped tables and the calibration with the
numbers of :func:`unseen` changed and requires every file to stay bit for bit the same; it also
checks that docs/aero.md has a row for every choice here.
"""

from __future__ import annotations

from dataclasses import dataclass

#: Every flight of the launches file (launch 5 = L3 is ``launch5``).
FLIGHTS = ("launch1", "launch2", "launch3", "launch4", "launch5", "L1", "L2", "L4")


@dataclass(frozen=True)
class Choice:
    """One data-dependent choice.

    Attributes
    ----------
    what : str
        The choice, as its row of docs/aero.md names it.
    where : str
        The module constant, test or script that holds it.
    outcomes : tuple of str
        Flights whose measured distance or time aloft it saw.
    launch_values : dict
        Flight -> the launch values it saw (``"all"`` or a field name such as ``"spin"``).
    made_by : str
        ``"hand"`` (a person chose a constant looking at the numbers) or ``"script"`` (regenerated
        from the launches file by a script, so a test can show what moves it).
    """

    what: str
    where: str
    outcomes: tuple = ()
    launch_values: dict | None = None
    made_by: str = "hand"


CHOICES = (
    Choice(
        "separation width 6 deg",
        "aero/reconstruction.py SHAPE_PARAMETERS['sep_width_deg']",
        launch_values={"launch1": "all"},
    ),
    Choice(
        "spin corrections held above 63 Hz",
        "aero/reconstruction.py SPIN_CORRECTION_MAX_HZ",
        launch_values={"launch4": "spin"},
    ),
    Choice(
        "launch 1 flies longer than 4.33 s (test)",
        "tests/test_paper_checks.py test_launch_1_lands_later_than_observed",
        outcomes=("launch1",),
        launch_values={"launch1": "all"},
    ),
    Choice(
        "L1-L4 fly farther, L2 within -0.6 m (test)",
        "tests/test_paper_checks.py test_angle_series_flies_farther_than_observed",
        outcomes=("L1", "L2", "launch5", "L4"),
        launch_values={"L1": "all", "L2": "all", "launch5": "all", "L4": "all"},
    ),
    Choice(
        "fitted pair cl, cd",
        "experiment/calibration.py FITTED",
        outcomes=FLIGHTS,
        launch_values={name: "all" for name in FLIGHTS},
    ),
    Choice(
        "training launches L1-L4",
        "experiment/calibration.py TRAIN",
        launch_values={"L1": "all", "L2": "all", "launch5": "all", "L4": "all"},
    ),
    Choice(
        "fitted cl and cd, effective sigmas, Birge widening",
        "python -m ringwing.experiment.calibration",
        outcomes=("L1", "L2", "launch5", "L4"),
        launch_values={"L1": "all", "L2": "all", "launch5": "all", "L4": "all"},
        made_by="script",
    ),
)
#: The hand choice that saw every flight's errors in aggregate: the pattern of ``ringwing launches``
#: (distance about 5 % long, time aloft about right) suggested the pair before any fit.  No script
#: reads it, so it cannot move a shipped file; the cross-validation's AICc choice replaces it.
AGGREGATE = "fitted pair cl, cd"


def unseen() -> dict[str, tuple[str, ...]]:
    """The flights whose outcomes no choice but the aggregate one (:data:`AGGREGATE`) saw.

    Returns
    -------
    dict
        Flight -> the launch values some choice did see (``("spin",)`` for launch 4), which stay
        as measured when the test changes every other number of that flight.
    """
    out = {}
    for flight in FLIGHTS:
        seen_outcome = any(flight in c.outcomes for c in CHOICES if c.what != AGGREGATE)
        values = {(c.launch_values or {}).get(flight) for c in CHOICES if c.what != AGGREGATE} - {None}
        if seen_outcome or "all" in values:
            continue
        out[flight] = tuple(sorted(values))  # launch values that were seen, one by one
    return out
