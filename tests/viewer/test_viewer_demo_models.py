"""The demo objects in a real browser: a tiger and a pot scanned on the virtual facility (small
plans and meshes, so the scans take seconds, with the demo's modalities per object) load with
no console error and show what they have and lack; poking the tiger's back moves its head as
the Python contact solver says; on the pot, a tap rings at a glazed and at an unglazed vertex,
and a rub reads a clearly lower μ_e on the glaze (issue 7, "Done when")."""
from __future__ import annotations

import base64
from pathlib import Path

import numpy as np
import pytest

from physcan.deformation.contact import init_contact, step_contact
from physcan.facility.objects.registry import get_object
from physcan.modelfile import read_model
from physcan.scan import scan_object

SMALL = {"deformation": {"repeats": 6}, "contact_texture": {"budget": 30}, "sound": {"repeats": 2}}
POKE_REL_TOL = 1e-5         # as test_viewer_browser: same float64 solver in both languages
PRESS_M = 0.01              # how far the probe sphere presses into the back
HEAD_SHARE = 0.15           # the head moves at least this fraction of the poked point's motion
GLAZE_GAP = 0.2             # μ_e on unglazed clay exceeds the glaze's by more than this


@pytest.fixture(scope="module")
def demo(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("demo")
    out = {}
    for name in ("tiger", "pot"):
        r = scan_object(get_object(name), tmp / name, seed=1, levels=1, base_vertices=60,
                        plan_options=SMALL, geometry="simplified-truth")
        out[name] = Path(r.model_path)
    return out


def _f64(b64: str) -> np.ndarray:
    return np.frombuffer(base64.b64decode(b64), dtype=np.float64)


def test_demo_models_load_and_name_what_they_lack(open_viewer, demo):
    for name, lacks in (("tiger", "sound"), ("pot", "deformation")):
        v = open_viewer(demo[name])
        assert v.page.evaluate("document.body.dataset.state") == "ready"
        st = v.page.evaluate("physcan.state()")
        assert st["name"] == name and st["mode"] == "tap"
        assert st["missing"] == [lacks]
        assert lacks in v.page.inner_text("#missing")
        assert v.page.evaluate("document.body.dataset.modelFindings") == "0", v.page.inner_text("#model-check")   # none in a real scan
        assert v.errors == []


def test_poking_the_tigers_back_moves_its_head(open_viewer, demo):
    model = read_model(demo["tiger"])
    st = init_contact(model.deformation, model.mesh)
    X, N = st.model.positions, st.model.normals
    lo, hi = X.min(0), X.max(0)
    s = (X[:, 0] - lo[0]) / (hi[0] - lo[0])                  # nose at +x, tail at −x
    back = np.nonzero((s > 0.3) & (s < 0.6) & (N[:, 2] > 0.9))[0]
    j = back[np.argmax(X[back, 2])]                          # the top of the back
    centres = np.array([X[j] + (st.model.radius - PRESS_M * k / 4) * N[j] for k in range(1, 5)])
    ref_f, ref_u = [], []
    for c in centres:
        ref_f.append(step_contact(st, c).copy())
        ref_u.append(st.live.displacement.copy())
    ref_f, ref_u = np.array(ref_f), np.array(ref_u)
    u = ref_u[-1].reshape(-1, 3)
    head = s > 0.85
    assert np.linalg.norm(u[head], axis=1).max() > HEAD_SHARE * np.linalg.norm(u[j])

    v = open_viewer(demo["tiger"])
    out = v.page.evaluate("([c, r]) => physcan.poke(c, r, 64)", [centres.ravel().tolist(), float(st.model.radius)])
    force = np.array(out["force"]).reshape(-1, 3)
    uv = _f64(out["u"]).reshape(len(force), -1)
    assert np.abs(force - ref_f).max() <= POKE_REL_TOL * np.abs(ref_f).max()
    assert np.abs(uv - ref_u).max() <= POKE_REL_TOL * np.abs(ref_u).max()
    assert v.errors == []


def test_pot_rings_where_glazed_and_unglazed_and_the_glaze_rubs_smoother(open_viewer, demo):
    model = read_model(demo["pot"])
    tex = model.contact_texture
    faces = model.mesh.level(-1)[1]
    ids = np.asarray(tex.vertex_ids)
    glazed, clay = int(ids[np.argmin(tex.mu)]), int(ids[np.argmax(tex.mu)])
    v = open_viewer(demo["pot"])
    mu_mean = {}
    for label, k in (("glazed", glazed), ("clay", clay)):
        face = [int(x) for x in faces[np.nonzero(np.any(faces == k, axis=1))[0][0]]]
        bary = [1.0 if x == k else 0.0 for x in face]
        y = np.frombuffer(base64.b64decode(v.page.evaluate(
            "([f, b]) => physcan.tapOffline(f, b, 0.015, 5e-4, 0.5, 44100)", [face, bary])), dtype=np.float32)
        e = y.astype(np.float64) ** 2
        q = len(e) // 4
        assert e.max() > 0 and e[-q:].sum() < 0.1 * e[:q].sum(), f"the {label} tap does not ring and decay"
        mu = v.page.evaluate("([s, f, b, d]) => physcan.rub(s, f, b, d)",
                             [3, [face] * 200, [bary] * 200, [1e-4] * 200])
        assert min(mu) >= 0.0
        mu_mean[label] = float(np.mean(mu))
    assert mu_mean["clay"] - mu_mean["glazed"] > GLAZE_GAP, mu_mean
    assert v.errors == []
