"""The geometric model from a scan bundle's stored mesh levels (paper §4).

A bundle carries the multiresolution levels its rig (or the virtual facility) built:
one vertex array for the finest level and the faces of every level. ``fit_geometry``
checks that they nest with subdivision connectivity — level l uses exactly the first
V_l vertices, V_{l+1} = V_l + E_l (one new vertex per edge of level l) and
F_{l+1} = 4 F_l, no edge joining two old vertices — and returns the ``MultiresMesh`` in its stored dtypes.
"""
from __future__ import annotations

import numpy as np

from physcan.bundle.records import GeometryRecords
from physcan.geometry.model import MultiresMesh
from physcan.geometry.multires import SOURCES
from physcan.geometry.subdivide import unique_edges


def fit_geometry(records: GeometryRecords) -> MultiresMesh:
    """Build the ``MultiresMesh`` stored in a bundle's geometry records.

    Parameters
    ----------
    records : GeometryRecords
        ``level_vertices`` (V_L, 3) m, ``level_faces`` tuple of (F_l, 3) int (coarsest
        first), ``source``, optional ``vertex_colors`` (V_L, 3) in [0, 1].

    Returns
    -------
    MultiresMesh
        Vertices float32, faces uint32, colours float32 (clipped to [0, 1]).

    Raises
    ------
    ValueError
        Naming the level and the count that breaks nesting: faces indexing vertices at or
        past V_l, unused vertices below V_l, V_{l+1} ≠ V_l + E_l, F_{l+1} ≠ 4 F_l, a finest
        level that does not use every vertex; or bad shapes, values or ``source``.
    """
    v = np.asarray(records.level_vertices)
    if v.ndim != 2 or v.shape[1] != 3 or len(v) == 0:
        raise ValueError(f"geometry level_vertices must have shape (V, 3) with V > 0; got {v.shape}")
    if not np.all(np.isfinite(v)):
        raise ValueError("geometry level_vertices must be finite (m); found NaN or inf")
    if records.source not in SOURCES:
        raise ValueError(f"geometry source must be one of {SOURCES}; got {records.source!r}")
    levels = tuple(records.level_faces)
    if len(levels) == 0:
        raise ValueError("geometry level_faces is empty; at least the base level is needed")
    faces = [_check_faces(f, l) for l, f in enumerate(levels)]
    counts = []
    for l, f in enumerate(faces):
        used = np.unique(f)
        n_l = int(used[-1]) + 1
        if len(used) != n_l:
            raise ValueError(
                f"geometry level {l}: faces use {len(used)} distinct vertices but index up to "
                f"{n_l - 1}; level {l} must use exactly vertices 0…V_{l}−1 (subdivision nesting)"
            )
        counts.append(n_l)
    for l in range(len(faces) - 1):
        edges, _ = unique_edges(faces[l])
        want_v, want_f = counts[l] + len(edges), 4 * len(faces[l])
        if counts[l + 1] != want_v:
            raise ValueError(
                f"geometry level {l + 1}: {counts[l + 1]} vertices; subdivision of level {l} "
                f"({counts[l]} vertices, {len(edges)} edges) gives V_{l + 1} = V_{l} + E_{l} = {want_v}"
            )
        if len(faces[l + 1]) != want_f:
            raise ValueError(
                f"geometry level {l + 1}: {len(faces[l + 1])} faces; subdivision of level {l} "
                f"({len(faces[l])} faces) gives F_{l + 1} = 4 F_{l} = {want_f}"
            )
        fine_edges, _ = unique_edges(faces[l + 1])
        if np.any(fine_edges[:, 1] < counts[l]):
            raise ValueError(
                f"geometry level {l + 1}: an edge joins two level-{l} vertices; after 1:4 "
                f"subdivision every edge has at least one new vertex (index ≥ {counts[l]})"
            )
    if counts[-1] != len(v):
        raise ValueError(
            f"geometry level {len(faces) - 1} (finest) uses {counts[-1]} vertices but "
            f"level_vertices has {len(v)}; they must be equal"
        )
    colors = records.vertex_colors
    if colors is not None:
        colors = np.asarray(colors, dtype=np.float64)
        if colors.shape != v.shape or not np.all(np.isfinite(colors)):
            raise ValueError(f"geometry vertex_colors must be finite with shape {v.shape}; got {colors.shape}")
        colors = np.clip(colors, 0.0, 1.0).astype(np.float32)
    return MultiresMesh(
        vertices=v.astype(np.float32),
        level_faces=tuple(f.astype(np.uint32) for f in faces),
        source=records.source,
        vertex_colors=colors,
    )


def _check_faces(f, l: int) -> np.ndarray:
    f = np.asarray(f)
    if f.ndim != 2 or f.shape[1] != 3 or len(f) == 0:
        raise ValueError(f"geometry level {l}: faces must have shape (F, 3) with F > 0; got {f.shape}")
    if not np.issubdtype(f.dtype, np.integer):
        raise ValueError(f"geometry level {l}: faces must be integers; got dtype {f.dtype}")
    if f.min() < 0:
        raise ValueError(f"geometry level {l}: face index {int(f.min())} is negative; allowed: ≥ 0")
    return f.astype(np.int64)
