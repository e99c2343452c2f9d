"""The paper's Fig. 7 (measured vs simulated μ_e along a rough path) and Fig. 8 (friction map).

Fig. 7: the rub with the largest μ̃ variance in the bundle, its measured μ_e(x) over the
path, next to μ_e rendered by ``render`` from the model at that vertex over the same
distance. Fig. 8: the finest mesh level, faces shaded by μ (white = ``MU_WHITE``).
"""
from __future__ import annotations

import os
import tempfile
from pathlib import Path

import numpy as np

from physcan.contact_texture.fit import analyze_rub
from physcan.contact_texture.render import init_texture, render_texture_path

MU_WHITE = 0.5


def _fig7_measured(bundle, step):
    best = None
    for r in bundle.contact_texture.rubs:
        try:
            e = analyze_rub(r, bundle.manifest, step)
        except ValueError:
            continue
        v = float(np.var(e.mu_e))
        if best is None or v > best[0]:
            best = (v, e)
    return None if best is None else best[1]


def figure_contact_texture(model, bundle, path) -> Path:
    """Write the Fig. 7 + Fig. 8 panels of ``model.contact_texture`` to the PNG ``path``."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection

    ct = model.contact_texture
    if ct is None:
        raise ValueError("model has no contact_texture to draw")
    path = Path(path)
    meas = _fig7_measured(bundle, ct.step) if bundle is not None and bundle.contact_texture else None
    fig = plt.figure(figsize=(13, 4.2))
    ax1, ax2 = fig.add_subplot(1, 3, 1), fig.add_subplot(1, 3, 2)
    if meas is not None:
        x = (meas.s - meas.s[0]) * 1e3
        ax1.plot(x, meas.mu_e, lw=1)
        ax1.set_title(f"measured μ_e, rub {meas.rub_id} (vertex {meas.vertex})")
        vid, length = meas.vertex, meas.s[-1] - meas.s[0]
    else:
        ax1.set_title("measured μ_e (no bundle)")
        vid, length = int(ct.vertex_ids[int(np.argmax(ct.sigma))]), 0.01
    st = init_texture(ct, seed=0)
    n = 1000
    ds = np.full(n, length / n)
    sim = render_texture_path(st, np.full((n, 3), vid), np.tile([1.0, 0, 0], (n, 1)), ds)
    ax2.plot(np.arange(1, n + 1) * length / n * 1e3, sim, lw=1, color="C1")
    row = int(np.flatnonzero(ct.vertex_ids == vid)[0])
    ax2.set_title(f"simulated: μ={ct.mu[row]:.3f}, AR({int(ct.order[row])}), σ={ct.sigma[row]:.4f}")
    for ax in (ax1, ax2):
        ax.set_xlabel("displacement (mm)")
        ax.set_ylabel("μ_e")
    if meas is not None:
        lo, hi = min(meas.mu_e.min(), sim.min()), max(meas.mu_e.max(), sim.max())
        ax1.set_ylim(lo, hi)
        ax2.set_ylim(lo, hi)
    ax3 = fig.add_subplot(1, 3, 3, projection="3d")
    v, f = model.mesh.level(-1)
    v = np.asarray(v, float)
    f = np.asarray(f, np.int64)
    mu_v = np.zeros(len(v))
    ids = np.asarray(ct.vertex_ids, np.int64)
    ok = ids < len(v)
    mu_v[ids[ok]] = np.asarray(ct.mu, float)[ok]
    g = np.clip(mu_v[f].mean(axis=1) / MU_WHITE, 0, 1)
    fn = np.cross(v[f[:, 1]] - v[f[:, 0]], v[f[:, 2]] - v[f[:, 0]])
    fn /= np.maximum(np.linalg.norm(fn, axis=1, keepdims=True), 1e-30)
    shade = 0.55 + 0.45 * np.clip(fn @ np.array([0.3, -0.5, 0.8]) / np.linalg.norm([0.3, -0.5, 0.8]), 0, 1)
    col = np.clip(g * shade, 0, 1)[:, None] * np.ones(3)
    ax3.add_collection3d(Poly3DCollection(v[f], facecolors=np.column_stack([col, np.ones(len(f))]),
                                          edgecolors="none"))
    c, r = v.mean(axis=0), (v.max(axis=0) - v.min(axis=0)).max() / 2
    ax3.set_xlim(c[0] - r, c[0] + r)
    ax3.set_ylim(c[1] - r, c[1] + r)
    ax3.set_zlim(c[2] - r, c[2] + r)
    ax3.set_axis_off()
    ax3.set_title(f"friction map (white = μ {MU_WHITE})")
    fig.tight_layout()
    fd, tmp = tempfile.mkstemp(suffix=".png", dir=path.parent if str(path.parent) else ".")
    os.close(fd)
    try:
        fig.savefig(tmp, dpi=110)
        os.replace(tmp, path)
    finally:
        plt.close(fig)
        if os.path.exists(tmp):
            os.remove(tmp)
    return path
