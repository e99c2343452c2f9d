"""The web pages in Debian's Chromium (Playwright): sign in with a token, upload a bundle,
watch its job's live progress (server-sent events), open the model in the embedded viewer.
Skipped, saying why, without Chromium or Playwright — failed instead under ``make test``
(PHYSCAN_REQUIRE_BROWSER=1)."""
from __future__ import annotations

import os
import time

import pytest
from sqlalchemy import select

from foundry_helpers import add_user
from physcan.viewer.browser import browser_unavailable, launched_chromium

pytestmark = pytest.mark.parametrize("database_url", [None])


@pytest.fixture(scope="module")
def browser():
    why = browser_unavailable()
    if why and os.environ.get("PHYSCAN_REQUIRE_BROWSER") == "1":
        pytest.fail(why)
    if why:
        pytest.skip(why)
    with launched_chromium() as b:
        yield b


def _thumbnail(engine):
    from physcan.foundry.db import Model
    with engine.connect() as conn:
        return conn.execute(select(Model.thumbnail_sha256)).scalar()


@pytest.fixture
def worker_first(foundry, workers):
    workers.start(foundry[0], "w1")


def test_token_upload_progress_viewer(worker_first, live_server, foundry, bundles, browser):
    _, engine = foundry
    _, token = add_user(engine, "erin")
    page = browser.new_page()
    errors = []
    page.on("pageerror", lambda e: errors.append(str(e)))
    page.on("console", lambda m: errors.append(m.text) if m.type == "error" else None)
    try:
        page.goto(live_server + "/")
        page.fill("input[name=token]", "pcf_wrong")
        page.click("button:has-text('sign in')")
        page.wait_for_selector("text=That token is not valid")
        errors.clear()                        # the console's note of that 401 was meant
        page.fill("input[name=token]", token)
        page.click("button:has-text('sign in')")
        page.wait_for_selector("text=Your models")
        page.set_input_files("#upload input[type=file]", str(bundles["geometry"]))
        page.click("#upload button")
        page.wait_for_url("**/jobs/*")
        page.wait_for_selector("[data-state=succeeded]", timeout=60_000)     # pushed by SSE
        assert page.eval_on_selector("progress", "p => p.value") == 1
        page.click("text=open the model")
        page.wait_for_url("**/models/*")
        frame = page.frame_locator("iframe.viewer")
        frame.locator("body[data-state=ready]").wait_for(timeout=60_000)
        deadline = time.monotonic() + 60                                      # the worker draws its picture
        while _thumbnail(engine) is None and time.monotonic() < deadline:
            time.sleep(0.2)
        assert _thumbnail(engine) is not None
        page.goto(live_server + "/")
        assert page.locator(".card").count() == 1                             # the catalog lists it
        thumb = page.locator(".card .thumb img")                              # with its picture
        thumb.scroll_into_view_if_needed()
        page.wait_for_function("() => { const i = document.querySelector('.card .thumb img');"
                               " return i.complete && i.naturalWidth > 0; }", timeout=60_000)
        assert thumb.evaluate("i => [i.naturalWidth, i.naturalHeight]") == [256, 256]
        assert thumb.is_visible()
    finally:
        page.close()
    assert not errors, errors                 # no script error and no CSP violation
