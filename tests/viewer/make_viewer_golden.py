"""Write the viewer's golden files (tests/golden/viewer_*.npz) from the Python renderers.

Run: .venv/bin/python tests/viewer/make_viewer_golden.py. The browser tests compare the
TypeScript viewer against these files, and test_viewer_golden_is_current checks that the
Python renderers still reproduce them (so a change on either side is caught).
"""
from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).parent))
import viewer_models  # noqa: E402

from physcan.contact_texture.render import init_texture, render_texture_path
from physcan.deformation.contact import init_contact, step_contact
from physcan.sound.synth import render_impact

GOLDEN = Path(__file__).parents[1] / "golden"
TAP = dict(face=(300, 301, 302), bary=(0.2, 0.3, 0.5), impulse_n_s=0.015, contact_time_s=5e-4,
           duration_s=0.25, fs=44100.0)
RUB_SEED = 7
POKE_VERTEX = 20       # free-vertex index the probe descends on
POKE_STEPS = 12


def tap_face(model):
    """A real finest-level face of the test model near the top (ids of TAP's face)."""
    f = model.mesh.level_faces[-1]
    return tuple(int(i) for i in f[300])


def tap_golden(model) -> dict:
    face = tap_face(model)
    y = render_impact(model.sound, (np.array(face), np.array(TAP["bary"])), impulse_n_s=TAP["impulse_n_s"],
                      duration_s=TAP["duration_s"], fs=TAP["fs"], contact_time_s=TAP["contact_time_s"],
                      backend="numpy")
    return {"face": np.array(face), "bary": np.array(TAP["bary"]), "y": y}


def poke_path(model, st) -> np.ndarray:
    """Probe centres: descend along the vertex normal, then slide sideways (S grows and shrinks)."""
    j = POKE_VERTEX
    x, n = st.X[j], st.N[j]
    t = np.cross(n, [0.0, 0.0, 1.0])
    t /= np.linalg.norm(t)
    out = []
    for k in range(POKE_STEPS):
        depth = min(k, 6) * 0.002
        slide = max(k - 6, 0) * 0.01
        out.append(x + (st.radius - depth) * n + slide * t)
    return np.array(out)


def poke_golden(model) -> dict:
    st = init_contact(model.deformation, model.mesh)
    path = poke_path(model, st)
    forces, us, active = [], [], []
    for p in path:
        forces.append(step_contact(st, p).copy())
        us.append(st.u.copy())
        active.append(st.s)
    return {"centres": path, "force": np.array(forces), "u": np.array(us), "active": np.array(active),
            "radius": st.radius}


def rub_path(model) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """A stroke over 40 finest faces crossing glazed → unglazed, uneven distances (m)."""
    f = model.mesh.level_faces[-1]
    v = model.mesh.vertices
    c = v[f].mean(axis=1)
    order = np.argsort(-c[:, 2])[:: max(len(f) // 40, 1)][:40]
    rng = np.random.default_rng(11)
    bary = rng.dirichlet([2.0, 2.0, 2.0], size=len(order))
    dist = rng.uniform(0.0, 0.004, size=len(order))
    return f[order].astype(np.int64), bary, dist


def rub_golden(model) -> dict:
    faces, bary, dist = rub_path(model)
    st = init_texture(model.contact_texture, RUB_SEED)
    mu_e = render_texture_path(st, faces, bary, dist)
    return {"faces": faces, "bary": bary, "distances": dist, "mu_e": mu_e, "seed": RUB_SEED}


def all_golden(model) -> dict[str, dict]:
    return {"viewer_tap": tap_golden(model), "viewer_poke": poke_golden(model), "viewer_rub": rub_golden(model)}


if __name__ == "__main__":
    GOLDEN.mkdir(exist_ok=True)
    for name, data in all_golden(viewer_models.make_model()).items():
        np.savez_compressed(GOLDEN / f"{name}.npz", **data)
        print("wrote", GOLDEN / f"{name}.npz")
