"""Edge flips that make a triangle surface (nearly) Delaunay, so that a 3-D Delaunay
tetrahedralization of its vertices recovers its faces (see physcan/facility/truth/tetmesh.py).

An interior edge is flipped when the two angles opposite it sum to more than π and the two
triangles are nearly coplanar (so the surface's shape barely changes); the classic
Lawson flip algorithm restricted to near-flat pairs.
"""
from __future__ import annotations

import numpy as np


def flip_to_delaunay(v: np.ndarray, f: np.ndarray, min_cos: float = 0.97, passes: int = 6) -> np.ndarray:
    """Faces (F, 3) int64 after Lawson flips of near-flat non-Delaunay edges of the closed
    manifold surface (v (V, 3) m, f (F, 3)); the orientation is kept."""
    f = np.array(f, dtype=np.int64)
    for _ in range(passes):
        edge_faces: dict = {}
        for fi, tri in enumerate(f):
            for k in range(3):
                a, b = tri[k], tri[(k + 1) % 3]
                edge_faces.setdefault((min(a, b), max(a, b)), []).append(fi)
        edges = set(edge_faces)
        touched = np.zeros(len(f), dtype=bool)
        n_flip = 0
        for (a, b), fs in edge_faces.items():
            if len(fs) != 2 or touched[fs[0]] or touched[fs[1]]:
                continue
            f0, f1 = fs
            c = next(x for x in f[f0] if x != a and x != b)
            d = next(x for x in f[f1] if x != a and x != b)
            if (min(c, d), max(c, d)) in edges or c == d:
                continue
            if _angle(v, c, a, b) + _angle(v, d, a, b) <= np.pi + 1e-9:
                continue
            n0 = np.cross(v[f[f0][1]] - v[f[f0][0]], v[f[f0][2]] - v[f[f0][0]])
            n1 = np.cross(v[f[f1][1]] - v[f[f1][0]], v[f[f1][2]] - v[f[f1][0]])
            if n0 @ n1 < min_cos * np.linalg.norm(n0) * np.linalg.norm(n1):
                continue
            # keep orientation: f0 contains a→b (or b→a) in its winding
            t0 = list(f[f0])
            i = t0.index(a)
            if t0[(i + 1) % 3] != b:
                a, b = b, a
            f[f0] = (a, d, c)
            f[f1] = (d, b, c)
            touched[f0] = touched[f1] = True
            edges.add((min(c, d), max(c, d)))
            n_flip += 1
        if n_flip == 0:
            break
    return f


def _angle(v, apex, a, b) -> float:
    p, q = v[a] - v[apex], v[b] - v[apex]
    return float(np.arccos(np.clip(p @ q / (np.linalg.norm(p) * np.linalg.norm(q) + 1e-300), -1, 1)))
