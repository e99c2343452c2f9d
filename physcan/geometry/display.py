"""The display surface: the input's own detail, with every behavior mapped onto it (issue 17).

The behaviors live on the multiresolution mesh (paper §4: a few thousand vertices at the
finest level L); a user's scan has far more detail. The display surface keeps that detail —
decimated to at most ``MAX_TRIANGLES`` (what a browser draws at 60 fps) — and binds each
display vertex to the closest point of the finest simulation level: one face of level L and
barycentric weights on its corners. Any per-vertex field f of level L (a displacement, μ,
modal gains) is then shown at display vertex d as

    f(d) = Σ_k w_dk · f(faces_L[face_d, k])

— the same barycentric interpolation the paper uses for a contact inside a triangle (§7),
so the Python functions of ``display_fields`` and the viewer give the same numbers.

Symbols: D display vertices, T display triangles, F_L finest-level faces.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.spatial import cKDTree

#: Most display triangles kept: a ~100k-triangle mesh is drawn at 60 fps by a browser on
#: an integrated GPU (benchmarks/viewer_fps measures it); a finer input is decimated.
MAX_TRIANGLES = 100_000

#: Finest-level vertices whose incident faces are tried for each display vertex's closest
#: point (the exact closest face is among them unless the surface folds within that reach).
CANDIDATE_VERTICES = 8

#: Version of the display part of the model file (docs/format.md, "display").
DISPLAY_VERSION = "1.0"


@dataclass(frozen=True, eq=False)
class DisplaySurface:
    """A triangle mesh drawn in place of the finest level, bound to it barycentrically.

    Attributes
    ----------
    vertices : (D, 3) float32, m — in the model's frame (z up, support at z = 0)
    faces : (T, 3) uint32, counter-clockwise seen from outside
    normals : (D, 3) float32, unit, area-weighted over the welded surface (smooth across uv seams)
    face : (D,) uint32, the finest-level face (index into ``mesh.level_faces[-1]``) nearest
        to each display vertex
    bary : (D, 3) float32, ≥ 0 and summing to 1: weights of that face's three corners at the
        closest point
    vertex_colors : (D, 3) float32 linear RGB in [0, 1], optional (a PLY's colours, or a
        texture baked per vertex where the input had to be decimated)
    uv : (D, 2) float32, optional, glTF convention (v down), with texture_png : bytes, optional
    """

    vertices: np.ndarray
    faces: np.ndarray
    normals: np.ndarray
    face: np.ndarray
    bary: np.ndarray
    vertex_colors: np.ndarray | None = None
    uv: np.ndarray | None = None
    texture_png: bytes | None = None

    def corner_ids(self, mesh) -> np.ndarray:
        """(D, 3) int64: the finest-level vertex ids the weights ``bary`` apply to."""
        return np.asarray(mesh.level_faces[-1], dtype=np.int64)[self.face.astype(np.int64)]

    def interpolate(self, mesh, values: np.ndarray) -> np.ndarray:
        """Per-vertex ``values`` (V_L, ...) of the finest level at every display vertex (D, ...)."""
        values = np.asarray(values)
        ids = self.corner_ids(mesh)
        w = self.bary.astype(np.float64).reshape(len(ids), 3, *([1] * (values.ndim - 1)))
        return (w * values[ids]).sum(axis=1)


def closest_points_on_surface(points: np.ndarray, vertices: np.ndarray, faces: np.ndarray,
                              candidates: int = CANDIDATE_VERTICES) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Closest point of a triangle mesh to each point, as (face, barycentric weights, distance).

    The faces tried for a point are those incident to its ``candidates`` nearest mesh
    vertices (a k-d tree); on each, the exact closest point (Ericson, *Real-Time Collision
    Detection* §5.1.5, as ``trimesh.triangles.closest_point``).

    Parameters
    ----------
    points : (P, 3) float, m; vertices : (V, 3) float, m; faces : (F, 3) int

    Returns
    -------
    face : (P,) int64; bary : (P, 3) float64, ≥ 0, rows summing to 1; distance : (P,) float64, m
    """
    import trimesh

    p = np.asarray(points, dtype=np.float64)
    v = np.asarray(vertices, dtype=np.float64)
    f = np.asarray(faces, dtype=np.int64)
    k = min(int(candidates), len(v))
    _, near = cKDTree(v).query(p, k=k)
    near = near.reshape(len(p), k)
    # vertex → incident faces (CSR), padded to the largest valence
    order = np.argsort(f.ravel(), kind="stable")
    counts = np.bincount(f.ravel(), minlength=len(v))
    offsets = np.concatenate([[0], np.cumsum(counts)])
    width = int(counts.max())
    inc = np.full((len(v), width), -1, dtype=np.int64)
    slot = np.arange(len(order)) - offsets[f.ravel()[order]]
    inc[f.ravel()[order], slot] = order // 3
    pairs = inc[near].reshape(len(p), -1)                 # (P, k · width) candidate faces
    pairs = np.sort(pairs, axis=1)
    keep = (pairs >= 0) & np.concatenate([np.ones((len(p), 1), bool), pairs[:, 1:] != pairs[:, :-1]], axis=1)
    pi, cand = np.nonzero(keep)[0], pairs[keep]           # each distinct (point, face) once
    x = trimesh.triangles.closest_point(v[f[cand]], p[pi])
    d = np.linalg.norm(x - p[pi], axis=1)
    order = np.lexsort((d, pi))                           # per point, nearest first
    first = order[np.concatenate([[True], pi[order][1:] != pi[order][:-1]])]
    best_face, best_d, best_x = np.empty(len(p), np.int64), np.empty(len(p)), np.empty((len(p), 3))
    best_face[pi[first]], best_d[pi[first]], best_x[pi[first]] = cand[first], d[first], x[first]
    bary = trimesh.triangles.points_to_barycentric(v[f[best_face]], best_x)
    bary = np.clip(bary, 0.0, None)
    bary /= np.maximum(bary.sum(axis=1, keepdims=True), 1e-300)
    return best_face, bary, best_d


def welded_normals(vertices: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """(D, 3) float32 unit area-weighted normals, equal for vertices at the same position (uv
    seams of a textured input shade smoothly); +z where a vertex has no area."""
    from .model import summed_face_normals
    v = np.asarray(vertices, dtype=np.float64)
    _, weld = np.unique(np.round(v, 9), axis=0, return_inverse=True)
    weld = weld.ravel()
    n = summed_face_normals(v, faces, weld.max() + 1, index=weld)[weld]
    length = np.linalg.norm(n, axis=1, keepdims=True)
    n = np.where(length > 0, n / np.maximum(length, 1e-300), [0.0, 0.0, 1.0])
    return n.astype(np.float32)


def outward_faces(v: np.ndarray, f: np.ndarray, level_vertices, level_faces, face: np.ndarray) -> np.ndarray:
    """``f`` with every triangle turned to face the way the finest level does where its three
    corners are bound (a user's file may wind some or all triangles inward; the repaired
    simulation surface is oriented outward). A triangle is flipped only when its normal
    opposes the bound face's normal at all three corners."""
    lv = np.asarray(level_vertices, dtype=np.float64)
    lf = np.asarray(level_faces, dtype=np.int64)
    ln = np.cross(lv[lf[:, 1]] - lv[lf[:, 0]], lv[lf[:, 2]] - lv[lf[:, 0]])
    dn = np.cross(v[f[:, 1]] - v[f[:, 0]], v[f[:, 2]] - v[f[:, 0]])
    against = np.all(np.einsum("tc,tkc->tk", dn, ln[face[f]]) < 0, axis=1)
    out = f.copy()
    out[against] = f[against][:, ::-1]
    return out


def bind_display_surface(vertices: np.ndarray, faces: np.ndarray, mesh, *, vertex_colors=None,
                         uv=None, texture_png: bytes | None = None) -> DisplaySurface:
    """A DisplaySurface of the given triangles, bound to ``mesh``'s finest level.

    Parameters
    ----------
    vertices : (D, 3) float, m, in the model's frame; faces : (T, 3) int, T ≤ MAX_TRIANGLES
    mesh : MultiresMesh, the model's geometry
    vertex_colors : (D, 3) float linear RGB in [0, 1], optional; uv : (D, 2) float (glTF
        convention) with texture_png : PNG bytes, optional

    Raises
    ------
    ValueError
        If the arrays' shapes disagree or there are more than MAX_TRIANGLES triangles.
    """
    v = np.asarray(vertices, dtype=np.float64)
    f = np.asarray(faces, dtype=np.int64)
    if v.ndim != 2 or v.shape[1] != 3 or f.ndim != 2 or f.shape[1] != 3 or len(f) == 0:
        raise ValueError(f"display vertices {v.shape}, faces {f.shape}; allowed: (D, 3) and (T, 3), T ≥ 1")
    if len(f) > MAX_TRIANGLES:
        raise ValueError(f"display surface: {len(f):,} triangles; allowed: ≤ {MAX_TRIANGLES:,} "
                         "(decimate first: appearance.display_surface_from_file does)")
    lv, lf = mesh.level(-1)
    face, bary, _ = closest_points_on_surface(v, lv, lf)
    f = outward_faces(v, f, lv, lf, face)
    colors = None if vertex_colors is None else np.clip(np.asarray(vertex_colors, np.float32), 0, 1)
    return DisplaySurface(vertices=v.astype(np.float32), faces=f.astype(np.uint32),
                          normals=welded_normals(v, f), face=face.astype(np.uint32),
                          bary=bary.astype(np.float32), vertex_colors=colors,
                          uv=None if uv is None else np.asarray(uv, np.float32), texture_png=texture_png)
