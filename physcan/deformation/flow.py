"""Range-flow vectors → vertex displacements (paper §5, "Measurement").

"The flow vectors associated with triangular patches joined at a vertex are median
filtered. This is followed by a weighted average based on distance from the vertex."
Each start point is located on a triangle of the model level; the vectors on the
triangles around vertex i are median filtered (vectors far from the one-ring's median,
beyond a robust radius, are dropped) and averaged with the hat weight φ_i of their start
point (1 at the vertex, falling linearly to 0 at the one-ring's rim) as the distance weight.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import trimesh


@dataclass(frozen=True, eq=False)
class FlowMap:
    """Gather indices ``idx`` (V, K) int64 into the start points (−1 pads) and hat weights
    ``w`` (V, K) for a fixed set of start points on the level mesh."""

    idx: np.ndarray
    w: np.ndarray


def build_flow_map(vertices: np.ndarray, faces: np.ndarray, starts: np.ndarray,
                   max_distance: float | None = None) -> FlowMap:
    """Locate ``starts`` (P, 3) m on the triangles (F, 3) of ``vertices`` (V, 3) m.

    Points farther than ``max_distance`` (default: the mean edge length) from the mesh are
    ignored (they belong to no patch).
    """
    v = np.asarray(vertices, dtype=np.float64)
    f = np.asarray(faces, dtype=np.int64)
    tm = trimesh.Trimesh(v, f, process=False)
    if max_distance is None:
        max_distance = float(tm.edges_unique_length.mean())
    pts = np.asarray(starts, dtype=np.float64).reshape(-1, 3)
    closest, dist, tri = trimesh.proximity.closest_point(tm, pts)
    bary = np.clip(trimesh.triangles.points_to_barycentric(tm.triangles[tri], closest), 0, None)
    bary /= bary.sum(1, keepdims=True)
    ok = dist <= max_distance
    vid = f[tri[ok]].ravel()
    pid = np.repeat(np.flatnonzero(ok), 3)
    wt = bary[ok].ravel()
    keep = wt > 1e-6
    vid, pid, wt = vid[keep], pid[keep], wt[keep]
    order = np.argsort(vid, kind="stable")
    vid, pid, wt = vid[order], pid[order], wt[order]
    counts = np.bincount(vid, minlength=len(v))
    K = max(int(counts.max()) if len(counts) else 1, 1)
    slot = np.arange(len(vid)) - np.repeat(np.cumsum(counts) - counts, counts)
    idx = np.full((len(v), K), -1, dtype=np.int64)
    w = np.zeros((len(v), K))
    idx[vid, slot] = pid
    w[vid, slot] = wt
    return FlowMap(idx, w)


def flow_to_vertices(fmap: FlowMap, displacement: np.ndarray, *, min_vectors: int = 3,
                     min_weight: float = 0.5, reject: float = 3.0, floor: float = 0.0):
    """Vertex displacements (V, 3) m from flow displacements (P, 3) m; NaN where unobserved.

    Parameters
    ----------
    min_vectors : fewest surviving vectors for a vertex to count as observed
    min_weight : fewest summed hat weight (≈ vectors at the vertex) to count as observed
    reject : vectors farther than ``reject`` × 1.4826 × MAD (or ``floor`` m) from the
        one-ring's median are dropped
    """
    D = np.asarray(displacement, dtype=np.float64)
    pad = fmap.idx < 0
    G = D[np.where(pad, 0, fmap.idx)]                         # (V, K, 3)
    G[pad] = np.nan
    S = np.sort(G, axis=1)                                    # NaNs sort last
    n = (~pad).sum(1)
    mid = np.maximum((n - 1) // 2, 0)
    med = np.take_along_axis(S, mid[:, None, None].repeat(3, 2), axis=1)[:, 0]   # lower median
    r = np.linalg.norm(G - med[:, None], axis=2)
    rs = np.sort(np.where(pad, np.inf, r), axis=1)
    mad = np.take_along_axis(rs, mid[:, None], axis=1)[:, 0]
    good = ~pad & (r <= np.maximum(reject * 1.4826 * mad, floor)[:, None])
    w = np.where(good, fmap.w, 0.0)
    ws = w.sum(1)
    out = np.einsum("vk,vkd->vd", w, np.where(good[..., None], G, 0.0)) / np.maximum(ws, 1e-300)[:, None]
    out[(good.sum(1) < min_vectors) | (ws < min_weight)] = np.nan
    return out
