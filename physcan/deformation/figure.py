"""The paper's Fig. 5 and Fig. 6 for a fitted deformation model, plus a poke panel.

Fig. 5: one measured displacement response U_:j p before filling (unestimated vertices in
black) and after the Laplace fill, coloured by magnitude (red = largest, blue = least).
Fig. 6: vertices whose responses were measured (even) or inferred (odd) on the model level.
Poke: the finest surface deformed by a 1 N push on the back (``poke_vertex``; "poke the
back, the head moves"), coloured by displacement magnitude; given the ground truth of a
virtual scan, the FEM's answer to the same push beside it on the same colour scale.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np

from .render import displacement_at_level, point_force_load, render_deformation


def _surface(ax, v, f, values, cmap, vmin=None, vmax=None, black=None, azim=-60.0):
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection
    import matplotlib.pyplot as plt

    fv = np.nanmean(values[f], axis=1) if values is not None else np.zeros(len(f))
    norm = plt.Normalize(np.nanmin(fv) if vmin is None else vmin, np.nanmax(fv) if vmax is None else vmax)
    col = plt.get_cmap(cmap)(norm(np.nan_to_num(fv)))
    if black is not None:
        col[np.any(black[f], axis=1)] = (0.05, 0.05, 0.05, 1.0)
    if values is None:
        col[:] = (0.75, 0.75, 0.78, 1.0)
    ax.add_collection3d(Poly3DCollection(v[f], facecolors=col, edgecolor=(0, 0, 0, 0.08), linewidth=0.2))
    lo, hi = v.min(0), v.max(0)
    c, r = 0.5 * (lo + hi), 0.55 * float(np.max(hi - lo))
    ax.set_xlim(c[0] - r, c[0] + r), ax.set_ylim(c[1] - r, c[1] + r), ax.set_zlim(c[2] - r, c[2] + r)
    ax.set_axis_off()
    ax.view_init(elev=25, azim=azim)


def poke_vertex(v: np.ndarray, free: np.ndarray) -> int:
    """The "back": the highest free vertex within the middle third of the x extent."""
    x = v[free, 0]
    lo, hi = x.min(), x.max()
    mid = (x > lo + (hi - lo) / 3) & (x < hi - (hi - lo) / 3)
    cand = free[mid] if mid.any() else free
    return int(cand[np.argmax(v[cand, 2])])


def figure_deformation(model, bundle, path, *, true_poke=None) -> Path:
    """Write the PNG to ``path``; returns it. ``true_poke`` (optional, grading only) adds the
    ground truth of the poke panel: a callable ``(vertex, direction (3,)) → displacement
    (V_level, 3) m`` of the level's vertices under a 1 N point force (for a virtual scan,
    the facility's FEM; this module never reads a truth itself).

    Raises
    ------
    ValueError
        If ``model.deformation`` is None.
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    gf, mesh = model.deformation, model.mesh
    if gf is None:
        raise ValueError("figure_deformation needs model.deformation (None given)")
    path = Path(path)
    v, f = mesh.level(gf.level)
    v = v.astype(np.float64)
    free = np.asarray(gf.free_ids, dtype=np.int64)
    normals = mesh.vertex_normals(gf.level)
    ex = gf.diagnostics.get("fill_example") or {}
    measured_ids = free[gf.measured == 2]
    j = int(ex.get("vertex", measured_ids[0] if len(measured_ids) else free[0]))
    unobs = np.zeros(len(v), dtype=bool)
    unobs[np.asarray(ex.get("unobserved", []), dtype=np.int64)] = True
    u = render_deformation(gf, point_force_load(gf, j, -normals[j]))
    mag = np.zeros(len(v))
    mag[free] = np.linalg.norm(u, axis=1) * 1e3
    azim = -60.0
    if unobs.any():   # look at the unobserved side (seen by no camera)
        d = v[unobs].mean(0) - v.mean(0)
        azim = float(np.degrees(np.arctan2(d[1], d[0])))
    panels = 4 if true_poke is None else 5
    fig = plt.figure(figsize=(4 * panels, 4.8))
    ax = fig.add_subplot(1, panels, 1, projection="3d")
    _surface(ax, v, f, mag, "jet", 0, mag.max(), black=unobs, azim=azim)
    ax.set_title(f"Fig. 5 left: response to 1 N at v{j}\nunestimated in black")
    ax = fig.add_subplot(1, panels, 2, projection="3d")
    _surface(ax, v, f, mag, "jet", 0, mag.max(), azim=azim)
    ax.set_title("Fig. 5 right: after Laplace fill (mm)")
    ax = fig.add_subplot(1, panels, 3, projection="3d")
    _surface(ax, v, f, None, "gray")
    fixed = np.asarray(gf.fixed_ids, dtype=np.int64)
    for flag, colr, lab in ((2, "gold", "measured (even)"), (1, "darkorange", "inferred (odd)"),
                            (0, "purple", "no response")):
        ids = free[gf.measured == flag]
        if len(ids):
            ax.scatter(*v[ids].T, s=10, c=colr, label=lab, depthshade=False)
    ax.scatter(*v[fixed].T, s=4, c="gray", label="fixed")
    ax.legend(loc="lower left", fontsize=7)
    ax.set_title(f"Fig. 6: level {gf.level} sampling pattern")
    ax = fig.add_subplot(1, panels, 4, projection="3d")
    back = poke_vertex(v, free)
    ub = render_deformation(gf, point_force_load(gf, back, -normals[back]))
    ufine = displacement_at_level(gf, mesh, ub, -1)
    vf, ff = mesh.level(-1)
    vf = vf.astype(np.float64)
    mag_f = np.linalg.norm(ufine, axis=1) * 1e3
    top = mag_f.max()
    if true_poke is not None:
        ut = true_poke(back, -normals[back])
        utf = displacement_at_level(gf, mesh, ut, -1)
        mag_t = np.linalg.norm(utf, axis=1) * 1e3
        top = max(top, mag_t.max())
        err = np.linalg.norm(ufine - utf) / np.linalg.norm(utf)
    _surface(ax, vf + ufine, ff, mag_f, "viridis", 0, top)
    ax.scatter(*v[back], s=40, c="red")
    ax.set_title(f"model: poke the back, 1 N at v{back}\n|u| max {mag_f.max():.2f} mm")
    if true_poke is not None:
        ax = fig.add_subplot(1, panels, 5, projection="3d")
        _surface(ax, vf + utf, ff, mag_t, "viridis", 0, top)
        ax.scatter(*v[back], s=40, c="red")
        ax.set_title(f"truth, same push: |u| max {mag_t.max():.2f} mm\n"
                     f"model vs truth: {100 * err:.0f} % (relative L2)")
    fig.subplots_adjust(left=0.01, right=0.99, top=0.86, bottom=0.02, wspace=0.02)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(path.stem + ".tmp.png")
    fig.savefig(tmp, dpi=110)
    plt.close(fig)
    tmp.replace(path)
    return path
