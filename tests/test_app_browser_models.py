"""A disc's second model and the rigid body with a wobble, end to end in Debian's Chromium (issue 18).

The fixtures are tests/test_app_browser.py's: every test fails on a request outside 127.0.0.1,
a browser error or an error the server logs, and skips without Chromium or playwright (a
failure under ``CI=true``).
"""

import ringwing as rw
from ringwing.aero.disc import DiscAero
from ringwing.app.layout import DISC_LABELS, DYNAMICS_OPTIONS
from ringwing.app.models import DISC_COMPARISONS, RATE_TERMS_NAME
from tests import test_app_browser as browser_tests
from tests.test_app_browser import _choose, _distance, _summary_changes

# the browser, the served explorer and a page checked for offsite requests and errors
chromium, explorer, page = browser_tests.chromium, browser_tests.explorer, browser_tests.page

LAUNCH1 = rw.Launch(speed=15.94, angle_deg=11.77, spin_hz=18.5, height=1.4)
#: The options of the open drop-down, as its list shows them (the check boxes have options too).
OPTIONS = (
    "() => Array.from(document.querySelectorAll('.dash-dropdown-options [role=option]'))"
    ".map(o => o.textContent)"
)
HEADER = "() => Array.from(document.querySelectorAll('#summary thead th')).map(h => h.textContent)"


def _options_of(page, dropdown: str) -> list[str]:
    page.click(f"#{dropdown}")
    page.wait_for_selector(".dash-dropdown-options [role=option]")
    shown = page.evaluate(OPTIONS)
    page.keyboard.press("Escape")
    return shown


def _second_distance(page) -> str:
    return page.locator("#summary tbody tr").first.locator("td").nth(3).text_content()


def test_a_disc_offers_its_own_second_models_and_flies_them(page):
    """The Ultrastar with Hummel's rate terms as its second model: the summary's last column is
    that flight's, as ``simulate(disc.with_changes(aero=model), launch)`` flies it; back to the
    ring, the drop-down offers the ring's models again and the disc's choice is gone."""
    assert "weissinger" in _options_of(page, "compare")
    ring = _distance(page)
    _choose(page, "preset", DISC_LABELS["ultrastar"])
    _summary_changes(page, ring)
    offered = _options_of(page, "compare")
    assert offered == ["no second model", *DISC_COMPARISONS.values()]
    _choose(page, "compare", DISC_COMPARISONS["disc:hummel-rate-terms"])
    page.wait_for_function(f"({HEADER})().length === 4")
    assert page.evaluate(HEADER) == ["quantity", "hummel-2003", "corridor", RATE_TERMS_NAME]
    disc = rw.Disc.ultrastar()
    model = DiscAero.hummel(disc.diameter, rate_terms=True)
    alone = rw.simulate(disc.with_changes(aero=model), LAUNCH1)
    assert _second_distance(page) == f"{alone.summary()['distance_m']:.2f}"  # 9.81 m against 23.39 m
    traces = page.evaluate(
        "() => document.querySelector('#main-graph .js-plotly-plot').data.map(t => t.name)"
    )
    assert RATE_TERMS_NAME in traces
    _choose(page, "preset", "xzylo-painted")
    page.wait_for_function(f"({HEADER})().length === 3")
    page.wait_for_function(
        f"document.querySelector('#summary tbody tr td:nth-child(2)').textContent === {ring!r}"
    )
    assert "weissinger" in _options_of(page, "compare")


def test_the_rigid_body_with_a_wobble_changes_the_summary(page):
    """The wobble is greyed out with the paper's model; with the rigid body a 200 deg/s wobble
    flies as ``simulate(..., dynamics="rigid")``; back to the gyroscopic model, the library's
    refusal stands beside the wobble, and 0 flies the paper's flight again."""
    gyroscopic = _distance(page)
    assert page.is_disabled("#aoa_rate")
    rigid_label, gyroscopic_label = DYNAMICS_OPTIONS[1]["label"], DYNAMICS_OPTIONS[0]["label"]
    _choose(page, "dynamics", rigid_label)
    page.wait_for_function("!document.getElementById('aoa_rate').disabled")
    # the rigid flight without a wobble (41.00 m, as the gyroscopic one to the centimetre)
    steady = f"{rw.simulate('xzylo-painted', LAUNCH1, dynamics='rigid').summary()['distance_m']:.2f}"
    page.wait_for_function(
        f"document.querySelector('#summary tbody tr td:nth-child(2)').textContent === {steady!r}"
    )
    page.fill("#aoa_rate", "200")
    page.press("#aoa_rate", "Enter")
    _summary_changes(page, steady)
    alone = rw.simulate("xzylo-painted", LAUNCH1.with_changes(aoa_rate_deg_s=200.0), dynamics="rigid")
    assert _distance(page) == f"{alone.summary()['distance_m']:.2f}"  # 40.68 m
    wobbling = _distance(page)
    _choose(page, "dynamics", gyroscopic_label)
    page.wait_for_function("document.getElementById('aoa_rate-msg').textContent.includes('needs dynamics')")
    assert page.is_enabled("#aoa_rate") and _distance(page) == wobbling  # the last good flight stays
    page.fill("#aoa_rate", "0")
    page.press("#aoa_rate", "Enter")
    page.wait_for_function("document.getElementById('aoa_rate-msg').textContent === ''")
    page.wait_for_function("document.getElementById('aoa_rate').disabled")
    page.wait_for_function(
        f"document.querySelector('#summary tbody tr td:nth-child(2)').textContent === {gyroscopic!r}"
    )
