"""Browser fixtures for the viewer tests: Debian's Chromium driven by Playwright (PyPI).

No browser download: Chromium comes from `apt-get install chromium` (/usr/bin/chromium);
the tests are skipped, saying why, when it or Playwright is missing. Flags as FIELD-NOTES
says (root needs --no-sandbox; background networking off on this closed network).
"""
from __future__ import annotations

import os
import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).parent))
import viewer_models  # noqa: E402

CHROMIUM = os.environ.get("PHYSCAN_CHROMIUM", "/usr/bin/chromium")
ARGS = ["--no-sandbox", "--disable-gpu", "--disable-background-networking", "--disable-component-update",
        "--no-first-run", "--disable-sync", "--disable-quic", "--autoplay-policy=no-user-gesture-required"]
ARTIFACTS = Path(__file__).parent / "artifacts"
GOLDEN = Path(__file__).parents[1] / "golden"


@pytest.fixture(scope="session")
def browser():
    if not Path(CHROMIUM).exists():
        pytest.skip(f"no Chromium at {CHROMIUM} (apt-get install -y chromium)")
    try:
        from playwright.sync_api import sync_playwright
    except ImportError:
        pytest.skip("playwright is not installed (.venv/bin/pip install playwright)")
    with sync_playwright() as p:
        b = p.chromium.launch(executable_path=CHROMIUM, headless=True, args=ARGS)
        yield b
        b.close()


@pytest.fixture(scope="session")
def models(tmp_path_factory):
    return viewer_models.write_test_models(tmp_path_factory.mktemp("viewer-models"))


@pytest.fixture(scope="session")
def artifacts():
    ARTIFACTS.mkdir(exist_ok=True)
    return ARTIFACTS


class OpenViewer:
    """One page showing one model through serve_viewer; collects console errors."""

    def __init__(self, browser, model_path: Path):
        from physcan.viewer import serve_viewer

        self.url, self.server = serve_viewer(model_path, open_browser=False, quiet=True)
        self.context = browser.new_context(viewport={"width": 1100, "height": 700})
        self.page = self.context.new_page()
        self.errors: list[str] = []
        self.page.on("console", lambda m: self.errors.append(m.text) if m.type == "error" else None)
        self.page.on("pageerror", lambda e: self.errors.append(str(e)))
        self.page.goto(self.url)
        self.page.wait_for_function("document.body.dataset.state !== 'loading'", timeout=30_000)

    def close(self):
        self.context.close()
        self.server.shutdown()
        self.server.server_close()


@pytest.fixture
def open_viewer(browser):
    opened = []

    def _open(model_path):
        v = OpenViewer(browser, model_path)
        opened.append(v)
        return v

    yield _open
    for v in opened:
        v.close()


@pytest.fixture(scope="module")
def full_viewer(browser, models):
    v = OpenViewer(browser, models["full"])
    yield v
    v.close()
