"""Browser fixtures for the viewer tests: Debian's Chromium driven by Playwright (PyPI),
launched by physcan.viewer.browser (shared with benchmarks/viewer_fps). The tests are
skipped, saying why, when Chromium or Playwright is missing — and fail instead under
``make test`` (PHYSCAN_REQUIRE_BROWSER=1), which installs both."""
from __future__ import annotations

import os
import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).parent))
import viewer_models  # noqa: E402
from viewer_pages import OpenViewer  # noqa: E402

from physcan.viewer.browser import browser_unavailable, launched_chromium  # noqa: E402

ARTIFACTS = Path(__file__).parent / "artifacts"


@pytest.fixture(scope="session")
def browser():
    why = browser_unavailable()
    if why and os.environ.get("PHYSCAN_REQUIRE_BROWSER") == "1":   # `make test` sets it
        pytest.fail(why)
    if why:
        pytest.skip(why)
    with launched_chromium() as b:
        yield b


@pytest.fixture(scope="session")
def models(tmp_path_factory):
    return viewer_models.write_test_models(tmp_path_factory.mktemp("viewer-models"))


@pytest.fixture(scope="session")
def artifacts():
    ARTIFACTS.mkdir(exist_ok=True)
    return ARTIFACTS


@pytest.fixture
def open_viewer(browser):
    opened = []

    def _open(model_path, **kw):
        v = OpenViewer(browser, model_path, **kw)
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
