"""The paper's Fig. 7 (measured vs simulated μ_e along a rough path) and Fig. 8 (friction map).

Fig. 7: the roughest homogeneous rub in the bundle (largest μ̃ variance, no crease or step), its measured μ_e(x) over the
path, next to μ_e rendered by ``render`` from the model at that vertex over the same
distance. Fig. 8: the finest mesh level, faces flat-shaded by μ (``draw_friction_map``).
"""
from __future__ import annotations

from pathlib import Path

import numpy as np

from physcan.atomic import atomic_path
from physcan.contact_texture.fit import analyze_rub
from physcan.contact_texture.render import init_texture, texture_block

VIEW_ELEV_DEG = 15.0     # the paper's Fig. 8: the pot from the side, a little above
VIEW_AZIM_DEG = -60.0


def _fig7_measured(bundle, step):
    """The roughest homogeneous rub (no crease or μ step, ≥ 80 % of its bins kept)."""
    best, fallback = None, None
    for r in bundle.contact_texture.rubs:
        try:
            e = analyze_rub(r, bundle.manifest, step)
        except ValueError:
            continue
        v = float(np.var(e.mu_e))
        if fallback is None or v > fallback[0]:
            fallback = (v, e)
        if not e.changes and len(e.mu_e) >= 0.8 * e.n_bins and (best is None or v > best[0]):
            best = (v, e)
    best = best or fallback
    return None if best is None else best[1]


def draw_friction_map(fig, ax, mesh, ct, *, elev: float = VIEW_ELEV_DEG, azim: float = VIEW_AZIM_DEG):
    """Fig. 8 on the 3-D axes ``ax``: the finest level, each face flat-shaded by its mean vertex
    μ (grey scale, black = the model's lowest μ, white = its highest; no lighting, so the
    brightness is μ alone), seen from the side and a little above like the paper's figure,
    with a colour bar in μ."""
    from matplotlib import cm, colors
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection

    v, f = mesh.level(-1)
    v = np.asarray(v, float)
    f = np.asarray(f, np.int64)
    mu_v = np.full(len(v), np.nan)
    ids = np.asarray(ct.vertex_ids, np.int64)
    ok = ids < len(v)
    mu_v[ids[ok]] = np.asarray(ct.mu, float)[ok]
    mu_f = np.nanmean(mu_v[f], axis=1)
    lo, hi = float(np.nanmin(mu_f)), float(np.nanmax(mu_f))
    if hi - lo < 1e-6:
        lo, hi = lo - 0.05, hi + 0.05
    norm = colors.Normalize(vmin=lo, vmax=hi)
    cmap = matplotlib_gray()
    # matplotlib sorts faces, it has no depth buffer: cull faces turned away from the camera,
    # else the (glazed, dark) inside wall shows through the outside
    e, a = np.radians(elev), np.radians(azim)
    eye = np.array([np.cos(e) * np.cos(a), np.cos(e) * np.sin(a), np.sin(e)])
    front = np.cross(v[f[:, 1]] - v[f[:, 0]], v[f[:, 2]] - v[f[:, 0]]) @ eye > 0
    f, mu_f = f[front], mu_f[front]
    ax.add_collection3d(Poly3DCollection(v[f], facecolors=cmap(norm(np.nan_to_num(mu_f, nan=lo))),
                                         edgecolors="none", shade=False))
    c, r = 0.5 * (v.max(axis=0) + v.min(axis=0)), (v.max(axis=0) - v.min(axis=0)).max() / 2
    ax.set_xlim(c[0] - r, c[0] + r)
    ax.set_ylim(c[1] - r, c[1] + r)
    ax.set_zlim(c[2] - r, c[2] + r)
    ax.set_box_aspect((1, 1, 1), zoom=1.35)
    ax.view_init(elev=elev, azim=azim)
    ax.set_axis_off()
    ax.set_title("friction map μ (Fig. 8)")
    sm = cm.ScalarMappable(norm=norm, cmap=cmap)
    sm.set_array([])
    fig.colorbar(sm, ax=ax, shrink=0.7, pad=0.02, label="μ")


def matplotlib_gray():
    """Grey map from near-black (not pure black: the silhouette stays visible) to white."""
    from matplotlib.colors import LinearSegmentedColormap
    return LinearSegmentedColormap.from_list("mu_gray", [(0.08, 0.08, 0.08), (1.0, 1.0, 1.0)])


def figure_contact_texture(model, bundle, path) -> Path:
    """Write the Fig. 7 + Fig. 8 panels of ``model.contact_texture`` to the PNG ``path``."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    ct = model.contact_texture
    if ct is None:
        raise ValueError("model has no contact_texture to draw")
    path = Path(path)
    meas = _fig7_measured(bundle, ct.step) if bundle is not None and bundle.contact_texture else None
    fig = plt.figure(figsize=(15, 5.2))
    grid = fig.add_gridspec(1, 3, width_ratios=[1, 1, 1.5])
    ax1, ax2 = fig.add_subplot(grid[0]), fig.add_subplot(grid[1])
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
    sim = texture_block(st, np.full((n, 3), vid), np.tile([1.0, 0, 0], (n, 1)), ds, np.zeros(n))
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
    ax3 = fig.add_subplot(grid[2], projection="3d")
    draw_friction_map(fig, ax3, model.mesh, ct)
    fig.tight_layout()
    try:
        with atomic_path(path) as tmp:
            fig.savefig(tmp, dpi=110, format="png")
    finally:
        plt.close(fig)
    return path
