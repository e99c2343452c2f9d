"""Write the viewer's golden files (tests/golden/viewer_*.npz) from the Python renderers.

Run: .venv/bin/python tests/viewer/make_viewer_golden.py. The browser tests compare the
TypeScript viewer against these files, and test_viewer_golden_is_current checks that the
Python renderers still reproduce them (so a change on either side is caught).
"""
from __future__ import annotations

import dataclasses
import sys
import warnings
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).parent))
import viewer_models  # noqa: E402

from physcan.contact_texture.render import init_texture, texture_block, texture_rows
from physcan.deformation.contact import init_contact, step_contact
from physcan.sound.render import BLOCK as SCRAPE_BLOCK
from physcan.sound.render import locate_contacts, read_contact_path, render_scrape_wav
from physcan.sound.synth import render_impact

GOLDEN = Path(__file__).parents[1] / "golden"
TAP = dict(face=(300, 301, 302), bary=(0.2, 0.3, 0.5), impulse_n_s=0.015, contact_time_s=5e-4,
           duration_s=0.25, fs=44100.0)
RUB_SEED = 7
SCRAPE = dict(seed=5, normal_force=2.0, fs=44100.0, tail_s=0.1, duration_s=0.3, points=31)
POKE_VERTEX = 20       # free-vertex index the probe descends on
POKE_STEPS = 12
FINE_POKE = dict(radius=0.1, depth=0.015, slide_rad=0.08)   # m, m, rad per step


def tap_face(model):
    """A real finest-level face of the test model near the top (ids of TAP's face)."""
    f = model.mesh.level_faces[-1]
    return tuple(int(i) for i in f[300])


def tap_golden(model) -> dict:
    """The tap with the model's complex gains (``y``) and with its real gains (``y_real``, the
    paper's Eq. 3: phases dropped), so a test can tell that the viewer plays the phases."""
    face = tap_face(model)
    at = (np.array(face), np.array(TAP["bary"]))

    def tap(sound):
        return render_impact(sound, at, impulse_n_s=TAP["impulse_n_s"], duration_s=TAP["duration_s"], fs=TAP["fs"],
                             contact_time_s=TAP["contact_time_s"], backend="numpy")
    return {"face": np.array(face), "bary": np.array(TAP["bary"]), "y": tap(model.sound),
            "y_real": tap(dataclasses.replace(model.sound, phases=None))}


def poke_path(model, st) -> np.ndarray:
    """Probe centres: descend along the vertex normal, then slide sideways (S grows and shrinks)."""
    j = POKE_VERTEX
    x, n = st.model.positions[j], st.model.normals[j]
    t = np.cross(n, [0.0, 0.0, 1.0])
    t /= np.linalg.norm(t)
    out = []
    for k in range(POKE_STEPS):
        depth = min(k, 6) * 0.002
        slide = max(k - 6, 0) * 0.01
        out.append(x + (st.model.radius - depth) * n + slide * t)
    return np.array(out)


def poke_golden(model) -> dict:
    st = init_contact(model.deformation, model.mesh)
    path = poke_path(model, st)
    forces, us, active = [], [], []
    for p in path:
        forces.append(step_contact(st, p).copy())
        us.append(st.live.displacement.copy())
        active.append(st.live.n_active)
    return {"centres": path, "force": np.array(forces), "u": np.array(us), "active": np.array(active),
            "radius": st.model.radius}


def fine_model():
    """The release-path poke's model: the Green's function on level 2 (143 free vertices), a
    local kernel (0.15 R) and reciprocal, non-symmetric U (as a fitted model's)."""
    return viewer_models.make_model("fineball", deformation_level=2, reciprocal=True, width=0.15 * viewer_models.RADIUS,
                                    texture=False, sound=False)


def fine_poke_path(st) -> np.ndarray:
    """Probe centres for a wide probe (FINE_POKE["radius"]): press on the top vertex, slide along a great
    circle at constant depth (vertices ahead enter S while those behind leave), then lift off."""
    R, depth, dth = FINE_POKE["radius"], FINE_POKE["depth"], FINE_POKE["slide_rad"]
    j = int(np.argmax(st.model.positions[:, 2]))
    c = np.array([0.0, 0.0, viewer_models.RADIUS])
    u0 = (st.model.positions[j] - c) / np.linalg.norm(st.model.positions[j] - c)
    t = np.cross(st.model.normals[j], [1.0, 0.0, 0.0])
    t /= np.linalg.norm(t)

    def at(th, dep):
        return c + (viewer_models.RADIUS + R - dep) * (np.cos(th) * u0 + np.sin(th) * t)
    path = [at(0.0, depth * k / 6) for k in range(7)]
    path += [at(dth * k, depth) for k in range(1, 13)]
    path += [at(dth * 12, depth * (6 - k) / 6) for k in range(1, 8)]
    return np.array(path)


def fine_poke_golden(model) -> dict:
    st = init_contact(model.deformation, model.mesh, radius=FINE_POKE["radius"])
    path = fine_poke_path(st)
    forces, us, active, sets = [], [], [], []
    for p in path:
        forces.append(step_contact(st, p).copy())
        us.append(st.live.displacement.copy())
        active.append(st.live.n_active)
        S = np.full(st.model.max_contacts, -1, np.int64)
        S[:st.live.n_active] = np.sort(st.live.active[:st.live.n_active])
        sets.append(S)
    return {"centres": path, "force": np.array(forces), "u": np.array(us), "active": np.array(active),
            "sets": np.array(sets), "radius": st.model.radius}


def rub_path(model) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """A stroke over 40 finest faces crossing glazed → unglazed, uneven distances (m)."""
    f = model.mesh.level_faces[-1]
    v = model.mesh.vertices
    c = v[f].mean(axis=1)
    # many faces of the icosphere share a height: only a stable sort orders the ties the same on
    # every CPU (numpy's default quicksort picks SIMD kernels per machine and orders ties differently)
    order = np.argsort(-c[:, 2], kind="stable")[:: max(len(f) // 40, 1)][:40]
    rng = np.random.default_rng(11)
    bary = rng.dirichlet([2.0, 2.0, 2.0], size=len(order))
    dist = rng.uniform(0.0, 0.004, size=len(order))
    return f[order].astype(np.int64), bary, dist


def render_texture_path(state, faces, bary, dist) -> np.ndarray:
    return texture_block(state, faces, bary, dist, np.zeros(len(dist)))


def rub_golden(model) -> dict:
    faces, bary, dist = rub_path(model)
    st = init_texture(model.contact_texture, RUB_SEED)
    mu_e = render_texture_path(st, faces, bary, dist)
    return {"faces": faces, "bary": bary, "distances": dist, "mu_e": mu_e, "seed": RUB_SEED}


def texture_vertex(model) -> np.ndarray:
    """(V_L,) texture vertex id each finest-level vertex uses: itself when textured, else the
    nearest textured vertex along mesh edges (physcan.sound.render.render_scrape_wav's rule)."""
    tex = model.contact_texture
    return np.asarray(tex.vertex_ids, np.int64)[texture_rows(tex, model.mesh)]


def sparse_rub_golden(model) -> dict:
    """A rub over a texture on 42 of 642 vertices: vertices without a model use the nearest
    textured one. ``mu_e_row0`` is the same rub with the other rule (unknown ids → texture
    row 0, step_texture's own fallback), kept to show the test tells the two apart."""
    faces, bary, dist = rub_path(model)
    mu_e = render_texture_path(init_texture(model.contact_texture, RUB_SEED), texture_vertex(model)[faces], bary, dist)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        row0 = render_texture_path(init_texture(model.contact_texture, RUB_SEED), faces, bary, dist)
    return {"faces": faces, "bary": bary, "distances": dist, "mu_e": mu_e, "mu_e_row0": row0, "seed": RUB_SEED}


def scrape_path(model) -> np.ndarray:
    """(T, 4) [t s, x y z m]: a stroke down a meridian from near the top (glazed) to below the
    equator (unglazed), 1 mm above the surface (render_scrape_wav snaps it), accelerating from
    rest so the scraping pitch rises (speed up to ~1 m/s)."""
    T = SCRAPE["points"]
    s = np.linspace(0.0, 1.0, T)
    t = SCRAPE["duration_s"] * np.sqrt(s)                 # arc length ∝ t²: constant acceleration
    polar = np.deg2rad(10 + 100 * s)
    az = np.deg2rad(30.0)
    r = viewer_models.RADIUS + 1e-3
    xyz = np.stack([r * np.sin(polar) * np.cos(az), r * np.sin(polar) * np.sin(az),
                    viewer_models.RADIUS + r * np.cos(polar)], axis=1)
    return np.column_stack([t, xyz])


def scrape_blocks(model, path) -> dict:
    """The contact blocks render_scrape_wav forms for ``path`` (its own steps, repeated so the
    viewer is handed the same inputs): block starts, mesh faces, texture faces, weights, speeds."""
    fs = SCRAPE["fs"]
    a = read_contact_path(path)
    n_contact = int(np.floor((a[-1, 0] - a[0, 0]) * fs)) + 1
    t = a[0, 0] + np.arange(n_contact) / fs
    pos = np.stack([np.interp(t, a[:, 0], a[:, k]) for k in (1, 2, 3)], axis=1)
    speed = np.linalg.norm(np.diff(pos, axis=0, prepend=pos[:1]), axis=1) * fs
    starts = np.arange(0, n_contact, SCRAPE_BLOCK)
    fv, bary, _ = locate_contacts(model.mesh, pos[np.minimum(starts + SCRAPE_BLOCK // 2, n_contact - 1)])
    tex_vid = texture_vertex(model)
    return {"starts": starts, "faces": np.asarray(fv, np.int64), "tex_faces": tex_vid[fv], "bary": bary, "speeds": speed}


def scrape_golden(model) -> dict:
    import tempfile
    from pathlib import Path as _P

    path = scrape_path(model)
    with tempfile.TemporaryDirectory() as tmp:
        y = render_scrape_wav(model, path, _P(tmp) / "scrape.wav", normal_force=SCRAPE["normal_force"], fs=SCRAPE["fs"],
                              tail_s=SCRAPE["tail_s"], seed=SCRAPE["seed"])
    return {"path": path, "y": y, **scrape_blocks(model, path), "seed": SCRAPE["seed"],
            "normal_force": SCRAPE["normal_force"], "fs": SCRAPE["fs"]}


def all_golden(model) -> dict[str, dict]:
    """Every golden file's arrays: ``model`` is the test model (make_model()); the release-path
    poke uses fine_model(), the sparse-texture rub viewer_models.sparse_texture_model()."""
    return {"viewer_tap": tap_golden(model), "viewer_poke": poke_golden(model), "viewer_rub": rub_golden(model),
            "viewer_poke_fine": fine_poke_golden(fine_model()), "viewer_scrape": scrape_golden(model),
            "viewer_rub_sparse": sparse_rub_golden(viewer_models.sparse_texture_model())}


if __name__ == "__main__":
    GOLDEN.mkdir(exist_ok=True)
    for name, data in all_golden(viewer_models.make_model()).items():
        out = GOLDEN / f"{name}.npz"
        if out.exists():   # unchanged up to BLAS rounding: keep the stored file (no churn)
            old = np.load(out)
            if set(old.files) == set(data) and all(old[k].shape == np.shape(v) and np.allclose(old[k], v, rtol=1e-12, atol=1e-15)
                                                    for k, v in data.items()):
                print("unchanged", out)
                continue
        np.savez_compressed(out, **data)
        print("wrote", out)
