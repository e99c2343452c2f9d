"""Per-point error picture of a reconstruction: the true surface coloured by its distance to
the reconstructed level, in three panels — a side view, a view from below and a vertical
slice through the middle (y ≈ 0, which shows a pot's cavity). Points no scan observed are
drawn with a black rim, so whether a large error lies in the seen or the unseen part shows.
The 3-D panels cull back faces but not occlusion: a pot's inner wall shows through its outer
wall. The error is one-sided (true surface → reconstruction); the benchmark's Hausdorff
column also counts the other direction."""
from __future__ import annotations

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

CLIP_MM = 5.0


def figure_error(title: str, points, normals, error_m, seen, path) -> None:
    p, n = np.asarray(points), np.asarray(normals)
    e = np.asarray(error_m) * 1e3
    seen = np.asarray(seen, dtype=bool)
    fig = Figure(figsize=(15, 5.2), dpi=90)
    FigureCanvasAgg(fig)
    views = (("side (elevation 20°)", 20.0, -60.0), ("from below (elevation −60°)", -60.0, -60.0))
    sc = None
    for k, (name, el, az) in enumerate(views):
        ax = fig.add_subplot(1, 3, k + 1, projection="3d")
        er, ar = np.radians(el), np.radians(az)
        eye = np.array([np.cos(er) * np.cos(ar), np.cos(er) * np.sin(ar), np.sin(er)])
        front = n @ eye > 0
        order = np.argsort((p[front] @ eye))  # far first, near last
        q, ee, ss = p[front][order], e[front][order], seen[front][order]
        sc = ax.scatter(q[:, 0], q[:, 1], q[:, 2], c=np.minimum(ee, CLIP_MM), cmap="magma_r", vmin=0, vmax=CLIP_MM,
                        s=4, edgecolors=np.where(ss[:, None], [[0, 0, 0, 0]], [[0, 0, 0, 1]]), linewidths=0.3,
                        depthshade=False)
        lo, hi = p.min(0), p.max(0)
        c, half = 0.5 * (lo + hi), 0.5 * float(np.max(hi - lo))
        ax.set_xlim(c[0] - half, c[0] + half); ax.set_ylim(c[1] - half, c[1] + half); ax.set_zlim(c[2] - half, c[2] + half)
        ax.set_box_aspect((1, 1, 1)); ax.view_init(elev=el, azim=az); ax.set_axis_off()
        ax.set_title(name, fontsize=10)
    ax = fig.add_subplot(1, 3, 3)
    band = np.abs(p[:, 1]) < 0.004
    ax.scatter(p[band, 0], p[band, 2], c=np.minimum(e[band], CLIP_MM), cmap="magma_r", vmin=0, vmax=CLIP_MM, s=6,
               edgecolors=np.where(seen[band][:, None], [[0, 0, 0, 0]], [[0, 0, 0, 1]]), linewidths=0.4)
    ax.set_aspect("equal"); ax.set_xlabel("x m"); ax.set_ylabel("z m"); ax.set_title("slice |y| < 4 mm", fontsize=10)
    fig.colorbar(sc, ax=fig.axes, shrink=0.7, label=f"distance to reconstruction, mm (clipped at {CLIP_MM:g})")
    fig.suptitle(f"{title} — black rim: not observed by any scan; max over true-surface points {e.max():.1f} mm "
                 f"({'observed' if seen[np.argmax(e)] else 'unobserved'} part)", fontsize=11)
    fig.savefig(path, format="png")
