"""A viewer page under test (imported by name, not from conftest, so no other folder's
conftest can shadow it): one model served by serve_viewer in a fresh browser context."""
from __future__ import annotations

from pathlib import Path


class OpenViewer:
    """One page showing one model through serve_viewer; collects console errors.

    ``query`` is appended to the page URL (e.g. ``"material=standard"``); ``viewport`` is the
    page size in CSS pixels (the canvas is the page less the 300 px panel)."""

    def __init__(self, browser, model_path: Path, *, query: str = "", viewport=(1100, 700)):
        from physcan.viewer import serve_viewer

        self.url, self.server = serve_viewer(model_path, open_browser=False, quiet=True)
        self.context = browser.new_context(viewport={"width": viewport[0], "height": viewport[1]})
        self.page = self.context.new_page()
        self.errors: list[str] = []
        self.page.on("console", lambda m: self.errors.append(m.text) if m.type == "error" else None)
        self.page.on("pageerror", lambda e: self.errors.append(str(e)))
        self.page.goto(self.url + (f"?{query}" if query else ""))
        self.page.wait_for_function("document.body.dataset.state !== 'loading'", timeout=30_000)

    def close(self):
        self.context.close()
        self.server.shutdown()
        self.server.server_close()
