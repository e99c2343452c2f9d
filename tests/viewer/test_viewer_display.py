"""The display surface in the viewer (format 1.4, issue 17): the golden the TypeScript
DisplayMap is checked against (viewer/test/display.test.ts) is what Python gives today, and
the page draws the display mesh, picks on it, deforms it and colours it through its binding."""
from __future__ import annotations

import json
import sys
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).parent))
import make_display_golden as mdg  # noqa: E402
from viewer_pages import OpenViewer  # noqa: E402

from physcan.modelfile import write_model


def test_display_golden_is_current():
    want = json.loads(mdg.GOLDEN.read_text())
    got = json.loads(json.dumps(mdg.golden(mdg.display_model())))
    assert got.keys() == want.keys()
    for key in ("display", "uFree", "expected"):
        for name, a in (got[key].items() if isinstance(got[key], dict) else [(key, got[key])]):
            b = want[key][name] if isinstance(want[key], dict) else want[key]
            np.testing.assert_allclose(a, b, rtol=1e-6, atol=1e-12, err_msg=f"{key}.{name}")


@pytest.fixture(scope="module")
def display_viewer(browser, tmp_path_factory):
    model = mdg.display_model(subdivisions=4)
    path = write_model(model, tmp_path_factory.mktemp("display") / "displayball.glb")
    v = OpenViewer(browser, path)
    yield v, model
    v.close()


def _arr(page, expr: str) -> np.ndarray:
    return np.array(page.evaluate(f"Array.from({expr})"))


def test_display_is_drawn_deformed_and_coloured_through_its_binding(display_viewer, artifacts):
    v, model = display_viewer
    page, d = v.page, model.display
    assert page.evaluate("document.body.dataset.state") == "ready" and v.errors == []
    D = len(d.vertices)
    assert page.evaluate("physcan.viewer.display.map.count") == D == 2562
    assert page.evaluate("physcan.viewer.scene.children.includes(physcan.viewer.display.mesh)")
    assert not page.evaluate("physcan.viewer.scene.children.includes(physcan.viewer.mesh)")
    np.testing.assert_array_equal(_arr(page, "physcan.viewer.display.rest").reshape(-1, 3), d.vertices)
    # surface: the file's own colours; an overlay: the model's colours carried by the weights
    np.testing.assert_allclose(_arr(page, "physcan.viewer.display.geometry.getAttribute('color').array").reshape(-1, 3),
                               d.vertex_colors, rtol=0, atol=1e-7)
    page.evaluate("physcan.setOverlay('friction')")
    model_c = _arr(page, "physcan.viewer.overlays.colors.get('friction')").reshape(-1, 3)
    shown = _arr(page, "physcan.viewer.display.geometry.getAttribute('color').array").reshape(-1, 3)
    np.testing.assert_allclose(shown, d.interpolate(model.mesh, model_c), rtol=0, atol=1e-6)
    page.screenshot(path=str(artifacts / "display-friction.png"))
    page.evaluate("physcan.setOverlay('surface')")
    # a poke: the display moves by the model vertices' displacement, interpolated
    page.evaluate("physcan.showPoke(20, 0.01)")
    page.wait_for_function("document.querySelector('#readout').textContent.includes('force')", timeout=10_000)
    u_model = (_arr(page, "physcan.viewer.positions") - _arr(page, "physcan.viewer.rest")).reshape(-1, 3)
    u_display = (_arr(page, "physcan.viewer.display.positions")
                 - _arr(page, "physcan.viewer.display.rest")).reshape(-1, 3)
    assert np.abs(u_display).max() > 1e-4
    np.testing.assert_allclose(u_display, d.interpolate(model.mesh, u_model), rtol=0, atol=2e-8)
    page.screenshot(path=str(artifacts / "display-poke.png"))
    page.evaluate("physcan.viewer.handlers.poke.release()")
    np.testing.assert_array_equal(_arr(page, "physcan.viewer.display.positions"), _arr(page, "physcan.viewer.display.rest"))
    # a pick at the canvas centre lands on the display and names its corner's binding
    hit = page.evaluate("""() => { const v = physcan.viewer, r = v.canvas.getBoundingClientRect();
      const h = {x: 0, y: 0, z: 0, i0: 0, i1: 0, i2: 0, b0: 0, b1: 0, b2: 0};
      return v.pick(r.left + r.width / 2, r.top + r.height / 2, h) ? h : null; }""")
    assert hit is not None
    ids, w = d.corner_ids(model.mesh), d.bary
    k = np.flatnonzero((ids == [hit["i0"], hit["i1"], hit["i2"]]).all(axis=1)
                       & np.isclose(w[:, 0], hit["b0"], atol=1e-7))
    assert len(k) >= 1
    assert np.linalg.norm(d.vertices[k[0]] - [hit["x"], hit["y"], hit["z"]]) < 0.02   # a corner of the hit triangle
    assert v.errors == []
