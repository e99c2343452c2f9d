"""The viewer's live behaviour in a real browser: a rub over a sparse contact texture looks up the
nearest textured vertex as Python does; the live rub's friction readout shows the μ_e that drives
the scraping sound (one roughness process, the worklet's); and the page renders on demand (an
idle viewer draws no frames, a change draws one)."""
from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).parent))
import make_viewer_golden as mg  # noqa: E402

RUB_ABS_TOL = 1e-12      # μ_e: the same float64 arithmetic in the same order (as test_viewer_browser)
IDLE_S = 0.8             # an idle page draws no frame in this long


def _rub_stroke(page, steps: int, dx: float = 6, dy: float = 3) -> None:
    box = page.locator("#view").bounding_box()
    cx, cy = box["x"] + box["width"] * 0.5, box["y"] + box["height"] * 0.45
    page.mouse.move(cx, cy)
    page.mouse.down()
    for k in range(steps):
        page.mouse.move(cx + dx * k, cy + dy * k)
        page.wait_for_timeout(25)


def test_sparse_texture_rub_uses_nearest_textured_vertex(open_viewer, models):
    """Texture on 42 of 642 vertices: the viewer's μ_e sequence equals Python's with each vertex
    mapped to its nearest textured vertex (physcan.sound.render's rule), not the row-0 fallback."""
    g = np.load(mg.GOLDEN / "viewer_rub_sparse.npz")
    assert np.abs(g["mu_e"] - g["mu_e_row0"]).max() > 0.05        # the two rules really differ here
    v = open_viewer(models["sparse_texture"])
    mu = v.page.evaluate("([s, f, b, d]) => physcan.rub(s, f, b, d)",
                         [int(g["seed"]), g["faces"].tolist(), g["bary"].tolist(), g["distances"].tolist()])
    assert np.abs(np.array(mu) - g["mu_e"]).max() <= RUB_ABS_TOL
    assert v.errors == []


def test_live_rub_readout_is_the_sounding_mu_e(open_viewer, models):
    """With sound playing, the readout's μ_e is the scrape exciter's (reported by the worklet) and
    the main thread runs no roughness process of its own; without sound the main thread's is used."""
    v = open_viewer(models["full"])
    page = v.page
    page.evaluate("physcan.viewer.audio.start()")
    page.wait_for_function("physcan.audioState().state === 'running'", timeout=10_000)
    page.click("button[data-mode=rub]")
    _rub_stroke(page, steps=12)
    # on a loaded machine moves may arrive > 120 ms apart and each restarts the scrape, whose
    # first report is skipped: the stroke goes on (same line, same pace) until 4 readouts showed
    box = page.locator("#view").bounding_box()
    cx, cy = box["x"] + box["width"] * 0.5, box["y"] + box["height"] * 0.45
    k = 12
    while page.evaluate("physcan.rubState().shown") <= 3 and k < 36:   # stays on the ball
        page.mouse.move(cx + 6 * k, cy + 3 * k)
        page.wait_for_timeout(25)
        k += 1
    page.wait_for_function("physcan.rubState().shown > 3", timeout=5_000)
    s = page.evaluate("physcan.rubState()")
    # a pause longer than RubMode's 120 ms stop (a slow hand, or moves arriving late on a loaded
    # machine) ends the scrape; the next move's report must not be the silent exciter's NaN
    page.wait_for_timeout(300)
    page.mouse.move(cx + 6 * k, cy + 3 * k)
    page.wait_for_timeout(150)
    after = page.evaluate("physcan.rubState()")
    page.mouse.up()
    for s in (s, after):
        assert s["source"] == "sound" and s["reports"] >= s["shown"] > 3
        assert s["muE"] == s["soundMuE"] and not s["textureStarted"]
        assert 0.1 < s["muE"] < 0.8                               # the glazed/unglazed range of the model
    assert "μ_e" in page.inner_text("#readout")
    assert page.evaluate("physcan.audioState()")["peak"] > 0       # and it was heard
    assert v.errors == []

    w = open_viewer(models["nosound"])                           # no sound: the texture renderer's process
    w.page.click("button[data-mode=rub]")
    _rub_stroke(w.page, steps=8)
    s = w.page.evaluate("physcan.rubState()")
    w.page.mouse.up()
    assert s["source"] == "texture" and s["textureStarted"] and s["reports"] == 0
    assert w.errors == []


def test_idle_viewer_draws_nothing_and_a_change_draws(full_viewer):
    """Render on demand: no frames while nothing changes; an overlay change draws (one call for
    the indexed model mesh, arrow and marker hidden), then the loop stops again."""
    page = full_viewer.page
    page.evaluate("physcan.setMode('tap'); physcan.setOverlay('surface')")
    page.wait_for_timeout(300)
    r0 = page.evaluate("physcan.renderInfo().renders")
    page.wait_for_timeout(IDLE_S * 1000)
    assert page.evaluate("physcan.renderInfo().renders") == r0
    page.evaluate("physcan.setOverlay('friction')")
    page.wait_for_function(f"physcan.renderInfo().renders > {r0}", timeout=5_000)
    info = page.evaluate("physcan.renderInfo()")
    assert info["calls"] == 1 and info["indexed"]
    assert info["triangles"] == 1280                               # the 642-vertex icosphere's faces
    page.wait_for_timeout(300)
    r1 = page.evaluate("physcan.renderInfo().renders")
    page.wait_for_timeout(IDLE_S * 1000)
    assert page.evaluate("physcan.renderInfo().renders") == r1
    assert "idle" in page.inner_text("#fps")
    page.evaluate("physcan.setOverlay('surface')")
    assert full_viewer.errors == []


def _arr(page, expr: str) -> np.ndarray:
    return np.array(page.evaluate(f"Array.from({expr})"))


def test_textured_model_draws_model_vertices_when_the_texture_is_hidden(open_viewer, models):
    """The atlas splits the tiger-like test model into 3 vertices per triangle; overlays (no
    texture) draw the indexed 642-vertex mesh instead, and a poke made meanwhile reaches every
    seam copy when the textured surface comes back."""
    v = open_viewer(models["textured"])
    page = v.page
    assert page.evaluate("physcan.renderInfo().drawnVertices") == 3 * 1280
    page.evaluate("physcan.setOverlay('friction')")
    assert page.evaluate("physcan.renderInfo().drawnVertices") == 642
    page.evaluate("physcan.showPoke(20, 0.01)")
    page.wait_for_function("document.querySelector('#readout').textContent.includes('force')", timeout=10_000)
    page.evaluate("physcan.setOverlay('surface')")
    assert page.evaluate("physcan.renderInfo().drawnVertices") == 3 * 1280
    to_model = _arr(page, "physcan.viewer.toModel")
    p = _arr(page, "physcan.viewer.positions").reshape(-1, 3)
    n = _arr(page, "physcan.viewer.geometry.getAttribute('normal').array").reshape(-1, 3)
    rest = _arr(page, "physcan.viewer.rest").reshape(-1, 3)
    assert np.abs(p - rest).max() > 1e-4                           # deformed
    np.testing.assert_array_equal(p, p[to_model])                   # every copy where its vertex is
    np.testing.assert_array_equal(n, n[to_model])
    page.evaluate("physcan.viewer.handlers.poke.release()")
    np.testing.assert_array_equal(_arr(page, "physcan.viewer.positions"), rest.ravel())
    assert v.errors == []
