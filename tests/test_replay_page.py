"""The committed 3D replay page (figures/replay.html) in a real browser: Debian's Chromium,
headless, with every network request refused.  No Chromium is a failure, not a skip: make setup
installs it."""

import io

import numpy as np
import pytest
from PIL import Image

from kinocatch.params import REPO_ROOT
from kinocatch.report.browser import open_page

PAGE = REPO_ROOT / "figures" / "replay.html"


def _pixels(page) -> np.ndarray:
    return np.asarray(Image.open(io.BytesIO(page.locator("#view").screenshot())).convert("RGB"))


@pytest.fixture(scope="module")
def page():
    with open_page(PAGE) as (pg, messages):
        remote = []

        def refuse(route):
            remote.append(route.request.url)
            route.abort()

        pg.route("http*://**", refuse)
        pg.reload()
        pg.wait_for_function("window.replay && window.replay.ready", timeout=20000)
        yield pg, messages, remote


def test_it_loads_offline_without_console_errors(page):
    pg, messages, remote = page
    assert not remote, remote
    assert not [m for m in messages if m[0] in ("error", "pageerror")], messages
    st = pg.evaluate("window.replay.state()")
    assert st["throws"] >= 2 and st["t1"] > st["t0"]


def test_the_canvas_draws_the_scene(page):
    img = _pixels(page[0])
    assert img.shape[0] > 100 and img.shape[1] > 100
    assert img.std() > 10  # not one flat colour
    assert len(np.unique(img.reshape(-1, 3), axis=0)) > 100


def test_the_slider_moves_the_frame_and_the_force_cursor(page):
    pg = page[0]
    pg.locator("#time").fill("0")
    before, st0 = _pixels(pg), pg.evaluate("window.replay.state()")
    pg.locator("#time").fill("600")
    after, st1 = _pixels(pg), pg.evaluate("window.replay.state()")
    assert st1["t"] > st0["t"]
    assert st1["cursorX"] > st0["cursorX"]
    assert np.abs(after.astype(int) - before.astype(int)).sum() > 0  # the arm and object moved
    assert pg.locator("#clock").inner_text() != ""


def test_the_throw_picker_switches_throws(page):
    pg = page[0]
    pg.locator("#time").fill("500")
    first = _pixels(pg)
    pg.select_option("#throw", "1")
    st = pg.evaluate("window.replay.state()")
    seeds = pg.evaluate("window.replay.data.throws.map((t) => t.seed)")
    assert st["throwIndex"] == 1
    assert pg.locator("#throw").input_value() == "1"
    assert str(seeds[1]) in pg.locator("#throw option:checked").inner_text()
    assert not np.array_equal(first, _pixels(pg))


def test_play_advances_time(page):
    pg = page[0]
    pg.select_option("#speed", pg.evaluate("String(window.replay.data.speeds.at(-1))"))
    pg.locator("#time").fill("0")
    t0 = pg.evaluate("window.replay.state().t")
    pg.locator("#play").click()
    pg.wait_for_timeout(600)
    pg.locator("#play").click()
    st = pg.evaluate("window.replay.state()")
    assert not st["playing"] and st["t"] > t0 and st["frames"] > 1
