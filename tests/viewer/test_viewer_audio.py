"""The viewer's sound in a real browser: a scripted scrape through an OfflineAudioContext equals
physcan.sound.render.render_scrape_wav, and a live click in tap mode plays through a real
AudioContext (headless Chromium renders to a fake output; autoplay allowed by the launch flags)."""
from __future__ import annotations

import base64
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).parent))
import make_viewer_golden as mg  # noqa: E402
from test_viewer_browser import TAP_REL_TOL  # noqa: E402  (the offline tap's tolerance)

#: Scrape: the same excitation to float64 rounding (ScrapeExciter is a port of scrape_block);
#: Python casts it to float32 and synthesises in complex64 blocks, the worklet in float64 per sample.
SCRAPE_REL_TOL = 1e-5    # max |y_ts − y_py| / max |y_py|


def test_scrape_offline_matches_python_renderer(full_viewer):
    """A scripted scrape (render_scrape_wav's contact blocks and per-sample speeds) rendered by
    the worklet's ScrapeExciter and modal bank through an OfflineAudioContext equals Python's."""
    g = np.load(mg.GOLDEN / "viewer_scrape.npz")
    ref = g["y"].astype(np.float64)
    b64 = full_viewer.page.evaluate(
        "([s, f, tf, b, sp, F, seed, T, fs]) => physcan.scrapeOffline(s, f, tf, b, sp, F, seed, T, fs)",
        [g["starts"].tolist(), g["faces"].tolist(), g["tex_faces"].tolist(), g["bary"].tolist(), g["speeds"].tolist(),
         float(g["normal_force"]), int(g["seed"]), len(ref), float(g["fs"])])
    y = np.frombuffer(base64.b64decode(b64), dtype=np.float32).astype(np.float64)
    assert y.shape == ref.shape
    peak = np.abs(ref).max()
    assert peak > 0 and np.abs(ref[: len(g["speeds"])]).std() > 0.05 * peak     # really scraping
    err = np.abs(y - ref).max() / peak
    assert err <= SCRAPE_REL_TOL, f"scrape differs by {err:.2e} of peak (allowed {SCRAPE_REL_TOL})"
    # a different seed is a different roughness: the comparison can fail
    other = full_viewer.page.evaluate(
        "([s, f, tf, b, sp, F, seed, T, fs]) => physcan.scrapeOffline(s, f, tf, b, sp, F, seed, T, fs)",
        [g["starts"].tolist(), g["faces"].tolist(), g["tex_faces"].tolist(), g["bary"].tolist(), g["speeds"].tolist(),
         float(g["normal_force"]), int(g["seed"]) + 1, len(ref), float(g["fs"])])
    y2 = np.frombuffer(base64.b64decode(other), dtype=np.float32).astype(np.float64)
    assert np.abs(y2 - ref).max() / peak > 100 * SCRAPE_REL_TOL


def test_tap_golden_tells_the_phases_from_the_real_gains():
    """The test model stores complex gains (format 1.1). test_viewer_browser's offline tap must
    match the golden ``y`` to TAP_REL_TOL; the real-gain tap ``y_real`` (Eq. 3, phases dropped)
    is more than 100× that away, so a viewer that ignored the phases would fail it."""
    g = np.load(mg.GOLDEN / "viewer_tap.npz")
    y, real = g["y"].astype(np.float64), g["y_real"].astype(np.float64)
    assert np.abs(y - real).max() > 100 * TAP_REL_TOL * np.abs(y).max()


# -- live audio: a real AudioContext (autoplay allowed by the launch flags; headless renders to a fake sink) --

def test_live_tap_click_plays_sound(open_viewer, models):
    """A click on the model in tap mode starts the AudioContext and the worklet, sends one strike,
    and the AnalyserNode after the synth sees a non-silent signal that then decays."""
    v = open_viewer(models["full"])
    page = v.page
    assert page.inner_text("#mode") == "tap"
    assert page.evaluate("physcan.audioState()")["strikes"] == 0
    box = page.locator("#view").bounding_box()
    page.mouse.click(box["x"] + 0.5 * box["width"], box["y"] + 0.45 * box["height"])
    page.wait_for_function("(() => { const s = physcan.audioState(); return s.strikes === 1 && s.peak > 1e-3; })()",
                           timeout=10_000, polling=10)
    s = page.evaluate("physcan.audioState()")
    assert s["state"] == "running" and s["sampleRate"] > 0
    assert "tap at vertex" in page.inner_text("#readout")
    # the modes ring down (decay rates 8–40 1/s): a second later the output is far quieter
    page.wait_for_timeout(1500)
    assert page.evaluate("physcan.audioState()")["peak"] < 0.1 * s["peak"] + 1e-6
    assert v.errors == []
