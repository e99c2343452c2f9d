"""Triangulated surfaces of revolution about the z axis with near-equilateral triangles.

Each profile point becomes a ring of ``round(2πr / spacing)`` points, rotated by a
golden-ratio offset from its neighbours so rings never line up into cocircular quads
(which a 3-D Delaunay tetrahedralization could split along either diagonal); adjacent rings
with different counts are zipped together by angle. Profile end points on the axis (r = 0)
become poles.
"""
from __future__ import annotations

import numpy as np

_GOLDEN = 0.6180339887498949


def revolve_profile(r: np.ndarray, z: np.ndarray, spacing: float):
    """Closed surface from a profile (P,) r, z in m, starting and ending on the axis.

    Returns vertices (V, 3) float64 m and outward faces (F, 3) int64 for a profile that
    runs with the body on its left (e.g. bottom centre → outer wall → rim → inner wall → floor centre).
    """
    verts, rings = [], []
    for i, (ri, zi) in enumerate(zip(r, z)):
        if ri <= 1e-12:
            rings.append((sum(len(x) for x in verts), 1, 0.0))
            verts.append(np.array([[0.0, 0.0, zi]]))
            continue
        n = max(6, int(round(2 * np.pi * ri / spacing)))
        off = (i * _GOLDEN) % 1.0
        th = 2 * np.pi * (np.arange(n) + off) / n
        rings.append((sum(len(x) for x in verts), n, off))
        verts.append(np.column_stack([ri * np.cos(th), ri * np.sin(th), np.full(n, zi)]))
    faces = []
    for (s0, n0, o0), (s1, n1, o1) in zip(rings[:-1], rings[1:]):
        faces.extend(_zip_rings(s0, n0, o0, s1, n1, o1))
    v = np.vstack(verts)
    f = np.array(faces, dtype=np.int64)
    a, b, c = v[f[:, 0]], v[f[:, 1]], v[f[:, 2]]
    if np.einsum("ij,ij->i", a, np.cross(b, c)).sum() < 0:
        f = f[:, ::-1]
    return v, np.ascontiguousarray(f)


def _zip_rings(s0, n0, o0, s1, n1, o1):
    """Triangles between ring 0 (start s0, n0 points, offset o0) and ring 1, by angle."""
    if n0 == 1:
        return [(s0, s1 + (j + 1) % n1, s1 + j) for j in range(n1)]
    if n1 == 1:
        return [(s0 + j, s0 + (j + 1) % n0, s1) for j in range(n0)]
    j0 = int(round(o0 / n0 * n1 - o1)) % n1        # ring-1 point nearest ring-0 point 0
    A0 = (np.arange(n0 + 1) + o0) / n0              # unwrapped angles (turns)
    A1 = (np.arange(n1 + 1) + j0 + o1) / n1
    A1 -= np.round(A1[0] - A0[0])
    out, di, dj = [], 0, 0
    while di < n0 or dj < n1:
        if dj >= n1 or (di < n0 and A0[di + 1] <= A1[dj + 1]):
            out.append((s0 + di % n0, s0 + (di + 1) % n0, s1 + (j0 + dj) % n1))
            di += 1
        else:
            out.append((s0 + di % n0, s1 + (j0 + dj + 1) % n1, s1 + (j0 + dj) % n1))
            dj += 1
    return out
