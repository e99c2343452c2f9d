"""Multiresolution mesh construction (paper §4, Fig. 3).

Level 0 is a simplification of the reference surface (``simplify_surface``). Each finer
level splits every triangle 1:4 (``subdivide_midpoint``: the old vertices keep their ids
and positions) and moves each new edge vertex onto the reference surface along its
normal — the mean of the parent edge's two vertex normals — by ``pierce_surface``, as in
displaced subdivision surfaces (Lee et al. 2000) and normal meshes (Guskov et al. 2000).

A pierced vertex may fold a child triangle over (its normal turning more than 60° from
the flat midpoint subdivision's). The new vertices of such triangles fall back, in
rounds, to the closest point on the reference, then half-way from the edge midpoint to
the pierced point, then to the edge midpoint; since the flat midpoint subdivision has no
folds, this ends. The connectivity is that of the base mesh
subdivided, so every level is watertight and manifold when the base is.
"""
from __future__ import annotations

import numpy as np
import trimesh

from physcan.geometry.model import MultiresMesh
from physcan.geometry.pierce import pierce_surface
from physcan.geometry.simplify import simplify_surface
from physcan.geometry.subdivide import subdivide_midpoint, unique_edges

SOURCES = ("reconstructed", "simplified-truth", "user-mesh")
# A child triangle is folded when cos(angle to its flat parent's normal) is at most this
# (60°: with 90°, tilts compound over levels and level-2 faces turned against the surface).
_FOLD_COS = 0.5


def build_multires(
    ref_vertices: np.ndarray,
    ref_faces: np.ndarray,
    base_vertices: int = 150,
    levels: int = 2,
    source: str = "simplified-truth",
    vertex_color_fn=None,
    pierce_reach: float = 1.0,
    snap_base: bool = True,
    diagnostics: list | None = None,
) -> MultiresMesh:
    """Nested meshes with subdivision connectivity fitted to a reference surface.

    Parameters
    ----------
    ref_vertices : (V, 3) float, m
        Reference surface: the true surface, or a raw (possibly messy) scan mesh.
    ref_faces : (F, 3) int
        Its triangles, counter-clockwise seen from outside.
    base_vertices : int
        Vertex count wanted at level 0 (≥ 8).
    levels : int
        Subdivision rounds after the base (0…5): the result has ``levels + 1`` levels.
        For genus 0, V_{l+1} = 4 V_l − 6: 150 → 594 → 2,370 → 9,474.
    source : str
        One of ``"reconstructed"``, ``"simplified-truth"``, ``"user-mesh"``.
    vertex_color_fn : callable, optional
        ``points (P, 3) m → (P, 3)`` linear RGB in [0, 1] (clipped), evaluated at the
        finest vertices.
    pierce_reach : float
        Farthest a new vertex may move along its normal, in lengths of its parent edge;
        past it the vertex takes the closest point on the reference.
    snap_base : bool
        Move each base vertex to its closest point on the reference (quadric-optimal
        positions lie off the surface; snapped, every vertex of every level lies on it),
        except where that would fold a base triangle.
    diagnostics : list, optional
        If given, one dict per subdivision round is appended: ``level``, ``pierced``,
        ``closest``, ``half-way``, ``midpoint`` (vertex counts by how each new vertex was placed).

    Returns
    -------
    MultiresMesh
        ``vertices`` (V_L, 3) float32, ``level_faces`` (F_l, 3) uint32 with F_l = 4^l F_0.

    Raises
    ------
    ValueError
        On a bad ``levels``, ``source``, ``pierce_reach`` or colour function output, or
        when the reference cannot be simplified to a closed manifold (see ``simplify_surface``).
    """
    if not (isinstance(levels, (int, np.integer)) and 0 <= levels <= 5):
        raise ValueError(f"levels must be an integer in 0…5; got {levels!r}")
    if source not in SOURCES:
        raise ValueError(f"source must be one of {SOURCES}; got {source!r}")
    if not pierce_reach > 0:
        raise ValueError(f"pierce_reach must be > 0 (edge lengths); got {pierce_reach!r}")
    rv = np.asarray(ref_vertices, dtype=np.float64)
    rf = np.asarray(ref_faces, dtype=np.int64)
    v, f = simplify_surface(rv, rf, target_vertices=base_vertices)
    if snap_base:
        v = _snap_base(v, f, rv, rf)
    level_faces = [f]
    for level in range(1, levels + 1):
        v, f, stats = _refine(v, f, rv, rf, pierce_reach)
        level_faces.append(f)
        if diagnostics is not None:
            diagnostics.append({"level": level, **stats})
    colors = None
    if vertex_color_fn is not None:
        colors = np.asarray(vertex_color_fn(v.copy()), dtype=np.float64)
        if colors.shape != v.shape or not np.all(np.isfinite(colors)):
            raise ValueError(
                f"vertex_color_fn must return finite (P, 3) RGB for (P, 3) points; got shape {colors.shape}"
            )
        colors = np.clip(colors, 0.0, 1.0).astype(np.float32)
    return MultiresMesh(
        vertices=v.astype(np.float32),
        level_faces=tuple(lf.astype(np.uint32) for lf in level_faces),
        source=source,
        vertex_colors=colors,
    )


def _refine(v, f, rv, rf, reach_edges):
    """One round: subdivide (v, f), pierce the new vertices, undo folds."""
    n_old = len(v)
    edges, _ = unique_edges(f)
    normals = trimesh.Trimesh(v, f, process=False, validate=False).vertex_normals
    v_mid, f2 = subdivide_midpoint(v, f)
    mid = v_mid[n_old:]
    direction = normals[edges[:, 0]] + normals[edges[:, 1]]
    reach = reach_edges * np.linalg.norm(v[edges[:, 1]] - v[edges[:, 0]], axis=1)
    pierced, hit = pierce_surface(mid, direction, rv, rf, max_distance=reach)
    # stage 0: pierced (or closest, where the line missed), 1: closest point,
    # 2: half-way from the midpoint to the pierced point, 3: midpoint
    stage = np.where(hit, 0, 1)
    closest = np.where(hit[:, None], np.nan, pierced)
    ref_n = _face_normals(v_mid, f2)
    ref_ok = np.linalg.norm(ref_n, axis=1) > 0
    while True:
        cur = v_mid.copy()
        cur[n_old:] = np.select(
            [(stage == 0)[:, None], (stage == 1)[:, None], (stage == 2)[:, None]],
            [pierced, closest, 0.5 * (mid + pierced)],
            mid,
        )
        n = _face_normals(cur, f2)
        cos = np.einsum("ij,ij->i", n, ref_n)
        folded = ref_ok & ~(cos > _FOLD_COS * np.linalg.norm(n, axis=1) * np.linalg.norm(ref_n, axis=1))
        movable = np.unique(f2[folded])
        movable = movable[movable >= n_old] - n_old
        movable = movable[stage[movable] < 3]
        if len(movable) == 0:
            break
        stage[movable] += 1
        need = movable[(stage[movable] == 1) & np.isnan(closest[movable, 0])]
        if len(need):
            closest[need] = trimesh.proximity.closest_point(trimesh.Trimesh(rv, rf, process=False), mid[need])[0]
    stats = {
        "pierced": int(np.sum(stage == 0)),
        "closest": int(np.sum(stage == 1)),
        "half-way": int(np.sum(stage == 2)),
        "midpoint": int(np.sum(stage == 3)),
    }
    return cur, f2, stats


def _snap_base(v, f, rv, rf):
    """Closest points on the reference for the base vertices, keeping those that fold nothing."""
    snapped = trimesh.proximity.closest_point(trimesh.Trimesh(rv, rf, process=False), v)[0]
    ref_n = _face_normals(v, f)
    keep = np.ones(len(v), dtype=bool)
    while True:
        cur = np.where(keep[:, None], snapped, v)
        n = _face_normals(cur, f)
        cos = np.einsum("ij,ij->i", n, ref_n)
        folded = ~(cos > _FOLD_COS * np.linalg.norm(n, axis=1) * np.linalg.norm(ref_n, axis=1))
        back = np.unique(f[folded])
        back = back[keep[back]]
        if len(back) == 0:
            return cur
        keep[back] = False


def _face_normals(v, f):
    """Unnormalized face normals (F, 3): twice the area times the unit normal."""
    return np.cross(v[f[:, 1]] - v[f[:, 0]], v[f[:, 2]] - v[f[:, 0]])
