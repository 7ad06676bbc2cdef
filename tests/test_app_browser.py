"""The explorer end to end in Debian's Chromium, headless, with Playwright's plain API (issue 9).

One test per user story: choose the plot's variables, change a launch value (and mistype
one), upload a tracked flight (and a broken one), download the trajectory.  Every test fails
if the page asks for anything outside the explorer's own 127.0.0.1 address, if the browser
reports an error, or if the server logs one.

Without Chromium (``apt-get update && apt-get install -y chromium``) or playwright these tests
skip, saying how to install them; under ``CI=true`` that is a failure instead.  The upload
test writes the README's screenshot to docs/explorer.png when ``RINGWING_SCREENSHOT=1``
(docs/app.md), else to a temporary folder.
"""

import logging
import os
from pathlib import Path

import pytest

import ringwing as rw
from ringwing.app import browser
from ringwing.app.fields import RING_FIELDS
from ringwing.app.inputs import DISC_FILE
from ringwing.app.layout import DISC_LABELS
from ringwing.app.views import label

ROOT = Path(__file__).resolve().parents[1]
TRK = Path(rw.__file__).with_name("data") / "launch1_synthetic_gopro8.trk"
SCREENSHOT = ROOT / "docs" / "explorer.png"
VIEWPORT = {"width": 1400, "height": 940}
#: The nominal curve of the main plot, in the page.
NOMINAL = """() => { const d = document.querySelector('#main-graph .js-plotly-plot').data;
  const t = d.find(t => t.name.endsWith('(nominal)')); return [t.x, t.y]; }"""
TRACES = "() => document.querySelector('#main-graph .js-plotly-plot').data.map(t => t.name)"


def _unavailable() -> str | None:
    try:
        import ringwing.app._dash  # noqa: F401  (dash, keeping Python's Ctrl-C handler)
    except ImportError:
        return 'dash is not installed; pip install ".[app,test]"'
    return browser.missing()


@pytest.fixture(scope="module")
def chromium():
    reason = _unavailable()
    if reason:
        if os.environ.get("CI") == "true":
            pytest.fail(f"CI=true and the browser tests cannot run: {reason}")
        pytest.skip(reason)
    from playwright.sync_api import sync_playwright

    with sync_playwright() as playwright:
        launched = browser.launch(playwright)
        yield launched
        launched.close()


@pytest.fixture(scope="module")
def explorer(chromium):
    with browser.serving() as url:
        yield url


class _Errors(logging.Handler):
    def __init__(self):
        super().__init__(level=logging.ERROR)
        self.records = []

    def emit(self, record):
        self.records.append(self.format(record))


@pytest.fixture
def page(chromium, explorer):
    errors = _Errors()
    logging.getLogger().addHandler(errors)
    context = chromium.new_context(viewport=VIEWPORT, accept_downloads=True)
    offsite = browser.guard(context, explorer)
    console = []
    opened = context.new_page()
    opened.on("console", lambda m: console.append(m.text) if m.type == "error" else None)
    opened.set_default_timeout(20_000)
    opened.goto(explorer)
    opened.wait_for_selector("#summary td")
    opened.wait_for_function(browser.DRAWN)
    yield opened
    context.close()
    logging.getLogger().removeHandler(errors)
    assert offsite == [], f"the page asked for resources outside {explorer}: {offsite}"
    assert console == [], f"the browser reported errors: {console}"
    assert errors.records == [], f"the server logged errors: {errors.records}"


def _title(page, axis: str) -> str:
    return page.locator(f"#main-graph .g-{axis}title").text_content()


def _choose(page, dropdown: str, option: str) -> None:
    page.click(f"#{dropdown}")
    page.get_by_role("option", name=option, exact=True).click()


def _distance(page) -> str:
    return page.locator("#summary tbody tr").first.locator("td").nth(1).text_content()


def test_drop_downs_choose_the_variables_of_the_main_plot(page):
    assert _title(page, "x") == "COM position downrange [m]" and _title(page, "y") == "COM height [m]"
    x0, z0 = page.evaluate(NOMINAL)
    _choose(page, "y-axis", label("spin_hz"))
    page.wait_for_function(
        "document.querySelector('#main-graph .g-ytitle').textContent.startsWith('spin rate')"
    )
    x1, spin = page.evaluate(NOMINAL)
    assert x1 == x0 and spin != z0 and spin[0] == pytest.approx(18.5) and spin[-1] < spin[0]
    _choose(page, "x-axis", label("t_s"))
    page.wait_for_function("document.querySelector('#main-graph .g-xtitle').textContent.startsWith('time')")
    t, _ = page.evaluate(NOMINAL)
    assert t[0] == 0.0 and t[-1] == pytest.approx(4.34, abs=0.01)  # launch 1's time aloft
    assert page.evaluate(TRACES)[0] == "corridor"  # over time the corridor is a band


def test_a_launch_value_changes_the_summary_and_bad_input_keeps_the_last_plot(page):
    before = _distance(page)
    landing_x = page.evaluate(NOMINAL)[0][-1]
    page.fill("#speed", "17")
    page.press("#speed", "Enter")
    page.wait_for_function(
        f"document.querySelector('#summary tbody tr td:nth-child(2)').textContent !== {before!r}"
    )
    # the summary's text can be in the page before Plotly has redrawn the figure: wait for both
    page.wait_for_function(f"({NOMINAL})()[0].slice(-1)[0] !== {landing_x!r}")
    faster = _distance(page)
    assert float(faster) > float(before)
    curve = page.evaluate(NOMINAL)
    for field, text, words in [
        ("mass", "-5", "-5 g is not allowed"),
        ("angle", "steep", "'steep' is not a number"),
        ("spin", "", "enter a number"),
    ]:
        page.fill(f"#{field}", text)
        page.press(f"#{field}", "Enter")
        page.wait_for_function(f"document.getElementById('{field}-msg').textContent.includes({words!r})")
    assert _distance(page) == faster and page.evaluate(NOMINAL) == curve  # the last good flight stays
    page.fill("#mass", "23.97")
    page.press("#mass", "Enter")
    page.wait_for_function("document.getElementById('mass-msg').textContent === ''")
    assert page.locator("#angle-msg").text_content() == "'steep' is not a number"


def test_a_bad_value_blocks_only_its_own_field(page):
    """Issue 17, 'The explorer': after a bad angle, a new speed is still flown (the summary changes)."""
    before = _distance(page)
    page.fill("#angle", "steep")
    page.press("#angle", "Enter")
    page.wait_for_function("document.getElementById('angle-msg').textContent.includes('not a number')")
    assert _distance(page) == before
    page.fill("#speed", "17")
    page.press("#speed", "Enter")
    page.wait_for_function(
        f"document.querySelector('#summary tbody tr td:nth-child(2)').textContent !== {before!r}"
    )
    assert float(_distance(page)) > float(before)  # flown at 17 m/s with the last good angle
    assert page.locator("#angle-msg").text_content() == "'steep' is not a number"


def test_uploading_a_tracked_flight_shows_it_with_error_bars(page, tmp_path):
    page.fill("#obs_offset", "0.5")  # the launch, 0.5 s into the synthetic GoPro8 clip
    page.press("#obs_offset", "Enter")
    page.set_input_files("#obs-upload input[type=file]", str(TRK))
    page.wait_for_function("document.getElementById('observations-msg').textContent.includes('261 points')")
    page.wait_for_function(f"({TRACES})().includes('observed: GoPro8 ring')")
    errors = page.evaluate(
        "() => document.querySelector('#main-graph .js-plotly-plot').data"
        ".find(t => t.name.startsWith('observed')).error_y.array.length"
    )
    assert errors == 261
    shot = SCREENSHOT if os.environ.get("RINGWING_SCREENSHOT") == "1" else tmp_path / "explorer.png"
    page.evaluate("() => { document.activeElement.blur(); window.scrollTo(0, 0); }")
    page.screenshot(path=str(shot))
    assert shot.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    broken = tmp_path / "broken.trk"
    broken.write_text("<object class=")
    page.set_input_files("#obs-upload input[type=file]", str(broken))
    page.wait_for_function("document.getElementById('observations-msg').textContent.includes('broken.trk')")
    assert "malformed XML" in page.locator("#observations-msg").text_content()
    assert "observed: GoPro8 ring" in page.evaluate(TRACES)  # the last good observations stay


def test_downloads_of_the_trajectory_and_the_figure(page):
    import pandas as pd

    with page.expect_download() as download:
        page.click("#download-csv")
    assert download.value.suggested_filename == "ringwing-flight.csv"
    table = pd.read_csv(download.value.path())
    assert {"t_s", "x_m", "x_m_lo", "x_m_hi", "aoa_deg", "torque_n_m"} <= set(table.columns)
    assert table["x_m"].iloc[-1] == pytest.approx(41.0, abs=0.1)  # launch 1 lands at 41.0 m
    with page.expect_download() as download:
        page.click("#download-png")
    assert Path(download.value.path()).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def _summary_changes(page, before: str) -> None:
    page.wait_for_function(
        f"document.querySelector('#summary tbody tr td:nth-child(2)').textContent !== {before!r}"
    )


def test_a_wind_changes_the_summary_and_its_fields_apply_with_their_profile(page):
    """Issue 18, item 1: a 3 m/s headwind (the default direction, 180 deg) shortens launch 1; the
    roughness length applies to the log profile only, and a bad one gets its message."""
    still = _distance(page)
    assert page.is_disabled("#wind_direction") and page.is_disabled("#roughness")  # still air
    page.fill("#wind_speed", "3")
    page.press("#wind_speed", "Enter")
    _summary_changes(page, still)
    headwind = _distance(page)
    assert float(headwind) < float(still) - 1.0  # 39.55 m against 41.00 m
    assert page.is_enabled("#wind_direction") and page.is_disabled("#roughness")
    _choose(page, "wind_profile", "log (boundary layer)")
    page.wait_for_function("!document.getElementById('roughness').disabled")
    _summary_changes(page, headwind)  # weaker near the ground: 40.31 m
    assert float(headwind) < float(_distance(page)) < float(still)
    assert page.is_disabled("#wind_exponent")
    shown = _distance(page)
    page.fill("#roughness", "0")
    page.press("#roughness", "Enter")
    page.wait_for_function("document.getElementById('roughness-msg').textContent.includes('not allowed')")
    assert "> 0 m" in page.locator("#roughness-msg").text_content() and _distance(page) == shown


def test_choosing_the_disc_flies_it_and_greys_the_ring_out(page):
    """Issue 18, item 2: the Ultrastar in the body choice; the summary shows its flight and its
    own model (Hummel's), the ring's controls are greyed out, and the ring flies again after."""
    ring = _distance(page)
    assert page.is_enabled("#thickness") and page.is_enabled("#paper_terms input")
    _choose(page, "preset", DISC_LABELS["ultrastar"])
    _summary_changes(page, ring)
    disc = rw.Disc.ultrastar()
    alone = rw.simulate(disc, rw.Launch(speed=15.94, angle_deg=11.77, spin_hz=18.5, height=1.4))
    assert _distance(page) == f"{alone.summary()['distance_m']:.2f}"  # 23.39 m against 41.00 m
    assert page.locator("#summary thead th").nth(1).text_content() == disc.aero.name
    assert all(page.is_disabled(f"#{f.name}") for f in RING_FIELDS)
    assert page.is_disabled("#paper_terms input")
    _choose(page, "preset", "xzylo-painted")
    page.wait_for_function("!document.getElementById('thickness').disabled")
    page.wait_for_function(
        f"document.querySelector('#summary tbody tr td:nth-child(2)').textContent === {ring!r}"
    )


def test_an_uploaded_disc_file_flies_with_its_mass(page):
    """A shotshaper disc file: asked for when chosen, flown once uploaded, its mass field applies."""
    plate = ROOT / "tests" / "data" / "discs" / "shotshaper_format.yaml"
    assert page.is_disabled("#disc_mass")  # a ring: the disc file's mass changes nothing
    _choose(page, "preset", DISC_LABELS[DISC_FILE])
    page.wait_for_function(
        "document.getElementById('preset-msg').textContent.includes('upload a shotshaper')"
    )
    assert page.is_enabled("#disc_mass") and page.is_disabled("#thickness")
    ring = _distance(page)  # the last good flight stays until there is a disc to fly
    page.set_input_files("#disc-upload input[type=file]", str(plate))
    page.wait_for_function(
        "document.getElementById('disc-upload-msg').textContent.includes('shotshaper:shotshaper_format')"
    )
    _summary_changes(page, ring)
    assert page.locator("#summary thead th").nth(1).text_content() == "shotshaper:shotshaper_format"
    light = _distance(page)
    page.fill("#disc_mass", "0.2")
    page.press("#disc_mass", "Enter")
    _summary_changes(page, light)
    alone = rw.simulate(
        rw.Disc.from_shotshaper(plate, mass=0.2),
        rw.Launch(speed=15.94, angle_deg=11.77, spin_hz=18.5, height=1.4),
    )
    assert _distance(page) == f"{alone.summary()['distance_m']:.2f}"
