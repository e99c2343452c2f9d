"""A viewer page under test (imported by name, not from conftest, so no other folder's
conftest can shadow it): one model served by serve_viewer in a fresh browser context."""
from __future__ import annotations

import time
from pathlib import Path


class OpenViewer:
    """One page showing one model through serve_viewer; collects console errors.

    ``query`` is appended to the page URL after ``test=1`` (e.g. ``"material=standard"``); ``viewport`` is the
    page size in CSS pixels (the canvas is the page less the 300 px panel)."""

    def __init__(self, browser, model_path: Path, *, query: str = "", viewport=(1100, 700),
                 bypass_csp: bool = True):
        from physcan.viewer import serve_viewer

        self.url, self.server = serve_viewer(model_path, open_browser=False, quiet=True)
        # Playwright's polling wait_for_function evaluates its predicate with eval(), which the
        # server's CSP forbids; the CSP itself is checked without the bypass in
        # test_viewer_server.py::test_the_viewer_runs_under_its_csp.
        self.context = browser.new_context(viewport={"width": viewport[0], "height": viewport[1]},
                                           bypass_csp=bypass_csp)
        self.csp_violations: list[str] = []
        self.page = self.context.new_page()
        self.page.expose_function("__physcanCsp", self.csp_violations.append)
        self.page.add_init_script("document.addEventListener('securitypolicyviolation', "
                                  "e => window.__physcanCsp(e.violatedDirective + ' ' + e.blockedURI))")
        self.errors: list[str] = []
        self.page.on("console", lambda m: self.errors.append(m.text) if m.type == "error" else None)
        self.page.on("pageerror", lambda e: self.errors.append(str(e)))
        # test=1 loads the scripted test API (window.physcan, test-api.js), which a user's page lacks
        self.page.goto(self.url + "?test=1" + (f"&{query}" if query else ""))
        self.wait_for("document.body.dataset.state !== 'loading'", timeout_s=30.0)

    def wait_for(self, expression: str, timeout_s: float = 10.0, interval_s: float = 0.01):
        """Poll ``expression`` until it is truthy, through page.evaluate (which, unlike a polling
        wait_for_function, works under the server's CSP)."""
        deadline = time.monotonic() + timeout_s
        while not self.page.evaluate(expression):
            if time.monotonic() > deadline:
                raise TimeoutError(f"{expression!r} still false after {timeout_s} s")
            time.sleep(interval_s)

    def tap_offline(self, golden, tap: dict):
        """The worklet's strike at ``golden["face"]``, ``golden["bary"]`` with the settings of
        ``tap`` (``impulse_n_s``, ``contact_time_s``, ``duration_s``, ``fs``; make_viewer_golden.TAP)
        rendered offline (``physcan.tapOffline``): (T,) float64 Pa."""
        import base64

        import numpy as np
        b64 = self.page.evaluate("([f, b, J, w, T, fs]) => physcan.tapOffline(f, b, J, w, T, fs)",
                                 [golden["face"].tolist(), golden["bary"].tolist(), tap["impulse_n_s"],
                                  tap["contact_time_s"], tap["duration_s"], tap["fs"]])
        return np.frombuffer(base64.b64decode(b64), dtype=np.float32).astype(np.float64)

    def close(self):
        self.context.close()
        self.server.shutdown()
        self.server.server_close()
