"""The paper's Fig. 3: the raw scan mesh, base level, finest level and the textured model.

Off-screen matplotlib (Agg canvas, no pyplot state): each mesh is drawn as a
``Poly3DCollection`` of its front-facing triangles (back faces culled: the meshes are
closed), flat shaded by one directional light, with equal axis scales. Per-vertex colours,
when the model has them, are averaged per face and shaded the same way. A model with a
per-corner texture atlas (``corner_uv`` + ``texture_png``) gets a fourth panel: the finest
level coloured by the atlas texel under each triangle's centre. A raw scan mesh (screened
Poisson output, ~10⁵ triangles) is drawn after quadric decimation to ``max_reference_faces``
(fast-simplification) so the figure stays quick; its title gives the true counts.
"""
from __future__ import annotations

import os
from pathlib import Path

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from mpl_toolkits.mplot3d.art3d import Poly3DCollection

from physcan.atomic import atomic_path
from physcan.geometry.model import MultiresMesh

_ELEV, _AZIM = 20.0, -60.0
_AMBIENT = 0.3
_BASE_RGB = {"reference": (0.80, 0.62, 0.45), "model": (0.60, 0.70, 0.85)}


def figure_geometry(
    mesh: MultiresMesh,
    path: str | os.PathLike,
    reference: tuple[np.ndarray, np.ndarray] | None = None,
    dpi: int = 110,
    reference_label: str = "reference mesh",
    max_reference_faces: int = 40000,
) -> Path:
    """Write a PNG of the reference mesh (if given), level 0, the finest level and, if the
    model has a texture atlas, the textured model.

    Parameters
    ----------
    mesh : MultiresMesh
        The geometric model.
    path : str or PathLike
        Output PNG; written atomically (temporary file, then rename).
    reference : ((V, 3) float m, (F, 3) int), optional
        The reference or raw scan mesh, drawn first.
    dpi : int
        Resolution; each panel is 4 × 4 inches.
    reference_label : str
        Title of the reference panel, e.g. "raw scan mesh".
    max_reference_faces : int
        A larger reference is decimated to about this many triangles for drawing only.

    Returns
    -------
    Path
        The written file.

    Raises
    ------
    ValueError
        If ``reference`` is not a (vertices (V, 3), faces (F, 3)) pair.
    """
    panels = []
    if reference is not None:
        if len(reference) != 2:
            raise ValueError("reference must be a (vertices, faces) pair")
        rv, rf = np.asarray(reference[0], dtype=np.float64), np.asarray(reference[1], dtype=np.int64)
        if rv.ndim != 2 or rv.shape[1] != 3 or rf.ndim != 2 or rf.shape[1] != 3:
            raise ValueError(f"reference must be ((V, 3), (F, 3)); got {rv.shape}, {rf.shape}")
        title = f"{reference_label}\n{len(rv):,} vertices, {len(rf):,} faces"
        if len(rf) > max_reference_faces:
            import fast_simplification
            rv, rf = fast_simplification.simplify(rv.astype(np.float32), rf.astype(np.int32),
                                                  target_reduction=1.0 - max_reference_faces / len(rf))
            rv, rf = np.asarray(rv, dtype=np.float64), np.asarray(rf, dtype=np.int64)
        panels.append((title, rv, rf, None, _BASE_RGB["reference"]))
    levels = [0, mesh.levels - 1] if mesh.levels > 1 else [0]
    for l in levels:
        v, f = mesh.level(l)
        colors = None if mesh.vertex_colors is None else mesh.vertex_colors[: len(v)]
        name = f"level {l}" + (" (base mesh)" if l == 0 else "")
        panels.append((f"{name}\n{len(v):,} vertices, {len(f):,} faces", v.astype(np.float64), f.astype(np.int64),
                       colors, _BASE_RGB["model"]))
    if getattr(mesh, "corner_uv", None) is not None and mesh.texture_png is not None:
        v, f = mesh.level(-1)
        panels.append((f"textured model (level {mesh.levels - 1})\n{len(v):,} vertices, {len(f):,} faces",
                       v.astype(np.float64), f.astype(np.int64),
                       ("faces", _face_texels(mesh)), _BASE_RGB["model"]))

    fig = Figure(figsize=(4.0 * len(panels), 4.3), dpi=dpi)
    FigureCanvasAgg(fig)
    for k, (name, v, f, colors, rgb) in enumerate(panels):
        ax = fig.add_subplot(1, len(panels), k + 1, projection="3d")
        _draw(ax, v, f, colors, rgb)
        ax.set_title(name, fontsize=10)
    fig.subplots_adjust(left=0.0, right=1.0, bottom=0.0, top=0.9, wspace=0.0)
    out = Path(path)
    with atomic_path(out) as tmp:
        fig.savefig(tmp, format="png")
    return out


def _draw(ax, v, f, colors, rgb):
    """Front-facing, flat-shaded triangles of one mesh on a 3-D axis with equal scales."""
    e, a = np.radians(_ELEV), np.radians(_AZIM)
    eye = np.array([np.cos(e) * np.cos(a), np.cos(e) * np.sin(a), np.sin(e)])
    light = eye + np.array([0.0, 0.0, 0.8]) + 0.5 * np.cross([0.0, 0.0, 1.0], eye)
    light /= np.linalg.norm(light)
    tri = v[f]
    n = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    n /= np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-30)
    front = n @ eye > 0
    shade = _AMBIENT + (1 - _AMBIENT) * np.clip(n[front] @ light, 0.0, 1.0)
    base = np.broadcast_to(np.asarray(rgb, dtype=np.float64), (int(front.sum()), 3))
    if isinstance(colors, tuple):  # per-face colours
        base = colors[1][front]
    elif colors is not None:
        base = np.asarray(colors, dtype=np.float64)[f[front]].mean(axis=1)
    face_rgb = np.clip(base * shade[:, None], 0.0, 1.0)
    ax.add_collection3d(Poly3DCollection(tri[front], facecolors=face_rgb, edgecolors=face_rgb, linewidths=0.3))
    lo, hi = v.min(axis=0), v.max(axis=0)
    centre, half = 0.5 * (lo + hi), 0.5 * float(np.max(hi - lo))
    ax.set_xlim(centre[0] - half, centre[0] + half)
    ax.set_ylim(centre[1] - half, centre[1] + half)
    ax.set_zlim(centre[2] - half, centre[2] + half)
    ax.set_box_aspect((1, 1, 1))
    ax.view_init(elev=_ELEV, azim=_AZIM)
    ax.set_axis_off()


def _face_texels(mesh) -> np.ndarray:
    """Linear RGB (F_L, 3) of the atlas texel under each finest triangle's uv centroid."""
    import io

    from PIL import Image

    from physcan.bundle.scan_records import from_srgb8
    atlas = from_srgb8(np.asarray(Image.open(io.BytesIO(mesh.texture_png)).convert("RGB")))
    h, w = atlas.shape[:2]
    c = np.asarray(mesh.corner_uv, dtype=np.float64).mean(axis=1)
    x = np.clip((c[:, 0] * w).astype(np.int64), 0, w - 1)
    y = np.clip((c[:, 1] * h).astype(np.int64), 0, h - 1)
    return atlas[y, x]
