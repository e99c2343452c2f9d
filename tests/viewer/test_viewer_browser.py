"""The web viewer in a real browser (headless Debian Chromium, Playwright).

Checks: the page loads each test model with no console error and shows its mode and
figures; a model lacking behaviors says which; a tap rendered by the AudioWorklet through an
OfflineAudioContext equals physcan.sound.synth.render_impact; a scripted poke equals
physcan.deformation.contact.step_contact; a scripted rub gives physcan.contact_texture.render's
μ_e sequence for the same seed; screenshots of each mode and overlay go to artifacts/.
"""
from __future__ import annotations

import base64
import os
import shutil
import sys
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).parent))
import make_viewer_golden as mg  # noqa: E402
import viewer_models  # noqa: E402
from viewer_pages import OpenViewer  # noqa: E402

#: Tolerances, in one place. The worklet runs the complex one-pole per sample in float64 and
#: outputs float32; Python's block form keeps the state in complex64: differences ~1e-7 of peak.
TAP_REL_TOL = 1e-4       # max |y_ts − y_py| / max |y_py|
POKE_REL_TOL = 1e-5      # the bound, relative to the largest force / displacement
RUB_ABS_TOL = 1e-12      # μ_e: the same float64 arithmetic in the same order
DOCS_IMG = Path(__file__).parents[2] / "docs" / "img"


def _drag_across_view(page, steps: int) -> None:
    """Press near the view's centre and drag diagonally (mouse left down), as a person rubs."""
    box = page.locator("#view").bounding_box()
    cx, cy = box["x"] + box["width"] * 0.5, box["y"] + box["height"] * 0.45
    page.mouse.move(cx, cy)
    page.mouse.down()
    for k in range(steps):
        page.mouse.move(cx + 6 * k, cy + 3 * k)
        page.wait_for_timeout(20)
    page.wait_for_timeout(150)


def f64(b64: str) -> np.ndarray:
    return np.frombuffer(base64.b64decode(b64), dtype=np.float64)


def test_viewer_golden_is_current():
    """The Python renderers still produce the stored golden files."""
    model = viewer_models.make_model()
    for name, data in mg.all_golden(model).items():
        stored = np.load(mg.GOLDEN / f"{name}.npz")
        assert set(stored.files) == set(data), name
        for k, v in data.items():
            # relative to the array's largest entry: the synth's C and numpy paths differ at float32 rounding
            atol = 1e-6 * float(np.abs(stored[k]).max(initial=0.0)) + 1e-12
            np.testing.assert_allclose(stored[k], v, rtol=1e-6, atol=atol, err_msg=f"{name}.{k}")


def test_page_loads_model_with_mode_and_figures(full_viewer, artifacts):
    page = full_viewer.page
    assert page.evaluate("document.body.dataset.state") == "ready"
    assert full_viewer.errors == []
    assert page.inner_text("#mode") == "tap"
    figures = page.inner_text("#figures")
    assert "642 vertices" in figures and "8 modes" in figures and "35 free" in figures
    assert page.inner_text("#missing").strip() == ""
    page.screenshot(path=str(artifacts / "tap.png"))


def test_software_gl_draws_cheap_by_default(full_viewer, open_viewer, models):
    """On SwiftShader the viewer defaults to no MSAA, one pixel per CSS pixel and per-vertex
    Lambert (RenderOptions); the page's query overrides them (the fps benchmark's configurations)."""
    info = full_viewer.page.evaluate("physcan.renderInfo()")
    assert "SwiftShader" in info["gl"]
    assert info["antialias"] is False and info["pixelRatio"] == 1 and info["material"] == "vertexlit"
    assert info["width"] == 1100 - 300 and info["height"] == 700
    assert full_viewer.page.evaluate("physcan.viewer.mesh.material.type") == "ShaderMaterial"
    v = open_viewer(models["full"], query="material=standard&aa=1&dpr=2")
    info = v.page.evaluate("physcan.renderInfo()")
    assert info["antialias"] is True and info["material"] == "standard"
    assert v.page.evaluate("physcan.viewer.mesh.material.type") == "MeshStandardMaterial"
    assert v.errors == []


def test_vertex_lit_looks_like_per_pixel_lambert(open_viewer, models, artifacts):
    """The cheap default shading is three's Lambert evaluated per vertex: on the same view the
    picture differs from per-pixel MeshLambertMaterial by about one level (sRGB 0–255) on
    average; the largest differences (measured 13 levels at the 99th percentile on this
    642-vertex sphere) sit inside triangles that span a colour step of the overlay, where
    colour is interpolated after the sRGB transfer instead of before."""
    import io

    from PIL import Image

    shots = {}
    for m in ("vertexlit", "lambert"):
        v = open_viewer(models["full"], query=f"material={m}")
        v.page.evaluate("physcan.setOverlay('friction')")
        v.page.wait_for_timeout(200)
        png = v.page.locator("#view").screenshot()
        (artifacts / f"shading-{m}.png").write_bytes(png)
        shots[m] = np.asarray(Image.open(io.BytesIO(png)).convert("RGB"), dtype=np.float64)
        assert v.errors == []
    d = np.abs(shots["vertexlit"] - shots["lambert"])
    lit = shots["lambert"].sum(-1) > 3 * 0x30          # pixels on the model (background is #20242a)
    assert lit.mean() > 0.2
    assert d[lit].mean() < 2.0 and np.percentile(d[lit], 99) < 20.0, (d[lit].mean(), np.percentile(d[lit], 99))


def test_model_is_shown_in_the_scan_frame_z_up(full_viewer):
    """Regression: the file's y-up node rotation must not be applied on top of the z-up camera."""
    page = full_viewer.page
    m = page.evaluate("Array.from(physcan.viewer.mesh.matrixWorld.elements)")
    assert np.allclose(m, np.eye(4).ravel()), m
    assert page.evaluate("physcan.viewer.camera.up.toArray()") == [0, 0, 1]


def test_missing_behaviors_are_named_not_fatal(open_viewer, models, artifacts):
    v = open_viewer(models["nosound"])
    assert v.page.evaluate("document.body.dataset.state") == "ready"
    assert v.errors == []
    assert v.page.inner_text("#missing").strip() == "no sound in this model (tap and rub are silent)"
    bare = open_viewer(models["geometry"])
    lacks = bare.page.inner_text("#missing")
    assert "no deformation in this model" in lacks and "no contact texture" in lacks and "no sound" in lacks
    bare.page.click("button[data-mode=poke]")
    assert bare.page.inner_text("#mode") == "poke"
    assert bare.page.inner_text("#readout") == "no deformation in this model"
    assert bare.errors == []
    bare.page.screenshot(path=str(artifacts / "missing-behaviors.png"))


def test_modes_switch_and_stay_visible(full_viewer):
    page = full_viewer.page
    for m in ("poke", "rub", "tap"):
        page.click(f"button[data-mode={m}]")
        assert page.inner_text("#mode") == m
        assert page.get_attribute(f"button[data-mode={m}]", "class") == "active"


def test_tap_offline_matches_python_renderer(full_viewer):
    g = np.load(mg.GOLDEN / "viewer_tap.npz")
    y = full_viewer.tap_offline(g, mg.TAP)
    ref = g["y"].astype(np.float64)
    assert y.shape == ref.shape
    peak = np.abs(ref).max()
    assert peak > 0
    err = np.abs(y - ref).max() / peak
    assert err <= TAP_REL_TOL, f"tap differs by {err:.2e} of peak (allowed {TAP_REL_TOL})"


def test_poke_matches_python_contact_solver(full_viewer):
    g = np.load(mg.GOLDEN / "viewer_poke.npz")
    out = full_viewer.page.evaluate("([c, r]) => physcan.poke(c, r, 64)", [g["centres"].ravel().tolist(), float(g["radius"])])
    force = np.array(out["force"]).reshape(-1, 3)
    u = f64(out["u"]).reshape(len(force), -1)
    np.testing.assert_array_equal(out["active"], g["active"])
    assert np.abs(g["force"]).max() > 0 and np.abs(g["u"]).max() > 0
    assert np.abs(force - g["force"]).max() <= POKE_REL_TOL * np.abs(g["force"]).max()
    assert np.abs(u - g["u"]).max() <= POKE_REL_TOL * np.abs(g["u"]).max()


def test_poke_default_radius_matches_python(full_viewer):
    """The viewer's own probe (default radius) is the Python default: 1.5 × mean edge."""
    g = np.load(mg.GOLDEN / "viewer_poke.npz")
    r = full_viewer.page.evaluate("physcan.viewer.solver.radius")
    assert abs(r - float(g["radius"])) <= 1e-12 * float(g["radius"])


def test_rub_gives_python_mu_sequence_for_same_seed(full_viewer):
    g = np.load(mg.GOLDEN / "viewer_rub.npz")
    # both sides draw from PortableRng(seed): nothing is handed over but the seed
    mu = full_viewer.page.evaluate(
        "([s, f, b, d]) => physcan.rub(s, f, b, d)",
        [int(g["seed"]), g["faces"].tolist(), g["bary"].tolist(), g["distances"].tolist()])
    assert np.abs(np.array(mu) - g["mu_e"]).max() <= RUB_ABS_TOL
    # and the sequence really varies (glazed top to unglazed side)
    assert np.ptp(g["mu_e"]) > 0.05


@pytest.mark.parametrize("overlay", ["friction", "stiffness", "timbre", "measured"])
def test_overlay_screenshots(full_viewer, artifacts, overlay):
    page = full_viewer.page
    page.evaluate(f"physcan.setOverlay('{overlay}')")
    assert page.evaluate("physcan.state().overlay") == overlay
    page.wait_for_timeout(150)
    page.screenshot(path=str(artifacts / f"overlay-{overlay}.png"))
    assert full_viewer.errors == []


def test_poke_and_rub_screens(full_viewer, artifacts):
    page = full_viewer.page
    page.evaluate("physcan.setOverlay('stiffness')")
    page.evaluate("physcan.showPoke(20, 0.01)")
    page.wait_for_function("document.querySelector('#readout').textContent.includes('force')", timeout=10_000)
    text = page.inner_text("#readout")
    assert "N" in text and "mm" in text
    page.screenshot(path=str(artifacts / "poke.png"))
    page.click("button[data-mode=rub]")
    page.evaluate("physcan.setOverlay('friction')")
    _drag_across_view(page, steps=12)
    text = page.inner_text("#readout")
    page.screenshot(path=str(artifacts / "rub.png"))
    page.mouse.up()
    assert "μ_e" in text and "friction" in text
    assert full_viewer.errors == []
    # refreshing the README's pictures is opt-in, so `make test` leaves the tree clean
    if os.environ.get("PHYSCAN_UPDATE_DOCS_IMG") == "1":
        DOCS_IMG.mkdir(parents=True, exist_ok=True)
        for name in ("poke.png", "overlay-friction.png"):
            if (artifacts / name).exists():
                shutil.copyfile(artifacts / name, DOCS_IMG / f"viewer-{name}")


def test_portable_rng_is_identical_in_browser_and_python(full_viewer):
    """The proposed shared generator: integers bit-identical, normals to the libm ulp."""
    from physcan.portable_rng import PortableRng

    got = full_viewer.page.evaluate("physcan.rngSample(12345, 64)")
    r = PortableRng(12345)
    ints = [r.next_uint32() for _ in range(64)]
    normals = [r.normal() for _ in range(64)]
    assert got["ints"] == ints
    assert np.abs(np.array(got["normals"]) - normals).max() <= 1e-14


def test_gain_columns_match_the_viewer_for_unpinged_vertices(open_viewer, models):
    """Python's gain_columns follows the viewer's GainField rule vertex for vertex."""
    from physcan.modelfile import read_model
    from physcan.sound.synth import gain_columns
    path = models["sparse_sound"]
    model = read_model(path)
    v = open_viewer(path)
    ts = v.page.evaluate("Array.from(physcan.viewer.gainField.column)")
    py = gain_columns(model.sound, model.mesh)
    assert len(ts) == model.mesh.level_vertex_counts[-1]
    assert ts == [py.get(i, -1) for i in range(len(ts))]
    assert len(set(ts)) == len(model.sound.vertex_ids) < len(ts)   # really extended


# -- a textured model: the render primitive splits vertices at texture seams (mesh.render) --

@pytest.fixture(scope="module")
def textured_viewer(browser, models):
    v = OpenViewer(browser, models["textured"])
    yield v
    v.close()


def _arr(page, expr: str) -> np.ndarray:
    return np.array(page.evaluate(f"Array.from({expr})"))


def test_textured_model_loads_split_and_shows_its_texture(textured_viewer, full_viewer, artifacts):
    page = textured_viewer.page
    assert page.evaluate("document.body.dataset.state") == "ready"
    assert textured_viewer.errors == []
    assert "642 vertices" in page.inner_text("#figures")
    to_model = _arr(page, "physcan.viewer.toModel")
    V = page.evaluate("physcan.viewer.modelCount")
    assert V == 642 and len(to_model) == 3 * 1280 > V        # every triangle its own atlas cell
    assert (to_model[:V] == np.arange(V)).all() and to_model[V:].max() < V
    # the surface overlay is the file's textured material; the others colour per model vertex
    assert page.evaluate("!!physcan.viewer.mesh.material.map")
    page.screenshot(path=str(artifacts / "textured-surface.png"))
    for overlay in ("friction", "stiffness", "timbre", "measured"):
        page.evaluate(f"physcan.setOverlay('{overlay}')")
        assert page.evaluate("!physcan.viewer.mesh.material.map")
        c = _arr(page, "physcan.viewer.geometry.getAttribute('color').array").reshape(-1, 3)
        full_viewer.page.evaluate(f"physcan.setOverlay('{overlay}')")
        ref = _arr(full_viewer.page, "physcan.viewer.geometry.getAttribute('color').array").reshape(-1, 3)
        np.testing.assert_array_equal(c, ref[to_model], err_msg=overlay)
    page.screenshot(path=str(artifacts / "textured-measured.png"))
    page.evaluate("physcan.setOverlay('surface')")
    full_viewer.page.evaluate("physcan.setOverlay('surface')")
    assert page.evaluate("!!physcan.viewer.mesh.material.map")
    np.testing.assert_array_equal(_arr(page, "physcan.viewer.gainField.column"),
                                  _arr(full_viewer.page, "physcan.viewer.gainField.column"))
    assert textured_viewer.errors == []


def _poke_state(v, j: int, depth: float):
    page = v.page
    page.evaluate("physcan.viewer.handlers.poke.release()")
    page.evaluate("document.querySelector('#readout').textContent = ''")
    page.evaluate(f"physcan.showPoke({j}, {depth})")
    page.wait_for_function("document.querySelector('#readout').textContent.includes('force')", timeout=10_000)
    state = {k: _arr(page, f"physcan.viewer.{k}") for k in
             ("positions", "geometry.getAttribute('normal').array", "solver.u", "solver.force")}
    page.evaluate("physcan.viewer.handlers.poke.release()")
    state["rest"] = _arr(page, "physcan.viewer.positions")
    return state


def test_textured_poke_moves_every_copy_as_the_untextured_model(textured_viewer, full_viewer, artifacts):
    to_model = _arr(textured_viewer.page, "physcan.viewer.toModel")
    tex = _poke_state(textured_viewer, 20, 0.01)
    ref = _poke_state(full_viewer, 20, 0.01)
    assert np.abs(ref["solver.force"]).max() > 0 and np.abs(ref["solver.u"]).max() > 0
    assert np.abs(tex["solver.force"] - ref["solver.force"]).max() <= POKE_REL_TOL * np.abs(ref["solver.force"]).max()
    assert np.abs(tex["solver.u"] - ref["solver.u"]).max() <= POKE_REL_TOL * np.abs(ref["solver.u"]).max()
    p, p_ref = tex["positions"].reshape(-1, 3), ref["positions"].reshape(-1, 3)
    moved = np.abs(p_ref - ref["rest"].reshape(-1, 3)).max()
    assert moved > 1e-4                                      # the display really deformed
    np.testing.assert_allclose(p, p_ref[to_model], rtol=0, atol=POKE_REL_TOL * moved)
    n = tex["geometry.getAttribute('normal').array"].reshape(-1, 3)
    n_ref = ref["geometry.getAttribute('normal').array"].reshape(-1, 3)
    np.testing.assert_allclose(n, n_ref[to_model], rtol=0, atol=1e-6)   # seam copies share one normal
    # released: back at rest, copies included
    np.testing.assert_array_equal(tex["rest"].reshape(-1, 3), ref["rest"].reshape(-1, 3)[to_model])
    assert textured_viewer.errors == []


PICK_JS = """([fx, fy]) => {
  const r = physcan.viewer.canvas.getBoundingClientRect();
  const h = {x: 0, y: 0, z: 0, i0: 0, i1: 0, i2: 0, b0: 1, b1: 0, b2: 0};
  if (!physcan.viewer.pick(r.left + fx * r.width, r.top + fy * r.height, h)) return null;
  const g = physcan.viewer.gainField.at(h.i0, h.i1, h.i2, h.b0, h.b1, h.b2);
  return {face: [h.i0, h.i1, h.i2], bary: [h.b0, h.b1, h.b2], point: [h.x, h.y, h.z], gains: Array.from(g)};
}"""


def test_textured_tap_and_rub_pick_model_vertices(textured_viewer, full_viewer):
    """Picking on the split display mesh gives the untextured model's vertex ids, so the tap's
    gains (and the rub's texture lookup) are the same; the offline tap equals the golden one."""
    hits = 0
    for fx in np.linspace(0.3, 0.7, 5):
        for fy in np.linspace(0.3, 0.7, 5):
            a = textured_viewer.page.evaluate(PICK_JS, [float(fx), float(fy)])
            b = full_viewer.page.evaluate(PICK_JS, [float(fx), float(fy)])
            assert (a is None) == (b is None)
            if a is None:
                continue
            hits += 1
            assert a["face"] == b["face"]
            np.testing.assert_allclose(a["bary"], b["bary"], atol=1e-9)
            np.testing.assert_allclose(a["gains"], b["gains"], rtol=1e-6, atol=1e-9)
    assert hits >= 10
    g = np.load(mg.GOLDEN / "viewer_tap.npz")
    y = textured_viewer.tap_offline(g, mg.TAP)
    ref = g["y"].astype(np.float64)
    assert np.abs(y - ref).max() / np.abs(ref).max() <= TAP_REL_TOL
    # a live rub on the textured surface reads μ_e through the mapped ids
    page = textured_viewer.page
    page.click("button[data-mode=rub]")
    _drag_across_view(page, steps=8)
    text = page.inner_text("#readout")
    page.mouse.up()
    assert "μ_e" in text and "friction" in text
    assert textured_viewer.errors == []


# -- the contact solver's release path: vertices enter and leave S (a finer, non-symmetric model) --

def test_fine_poke_enters_and_releases_like_python(open_viewer, models):
    """Press, slide along a great circle and lift off a wide probe on the 143-free-vertex model
    with a non-symmetric U: every step's active set, force and u equal step_contact's."""
    g = np.load(mg.GOLDEN / "viewer_poke_fine.npz")
    sets = [set(r[r >= 0].tolist()) for r in g["sets"]]
    grew_and_shrank = sum(1 for a, b in zip(sets, sets[1:]) if (b - a) and (a - b) and b)
    assert g["active"].max() >= 5 and grew_and_shrank >= 2 and g["active"][-1] == 0   # the golden exercises it
    v = open_viewer(models["fine"])
    out = v.page.evaluate("([c, r]) => physcan.poke(c, r, 64)", [g["centres"].ravel().tolist(), float(g["radius"])])
    assert out["n"] == g["u"].shape[1] // 3 == 143
    np.testing.assert_array_equal(out["active"], g["active"])
    assert [set(s) for s in out["sets"]] == sets
    force = np.array(out["force"]).reshape(-1, 3)
    u = f64(out["u"]).reshape(len(force), -1)
    assert np.abs(force - g["force"]).max() <= POKE_REL_TOL * np.abs(g["force"]).max()
    assert np.abs(u - g["u"]).max() <= POKE_REL_TOL * np.abs(g["u"]).max()
    assert v.errors == []
