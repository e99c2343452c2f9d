"""The multiresolution geometric model every behavior is registered to (paper §4).

Subdivision connectivity: the vertices of level l are the first ``level_vertex_counts[l]``
vertices of level l+1, so one position array serves every level and a vertex id means
the same point at every level where it exists.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np


@dataclass(frozen=True, eq=False)
class MultiresMesh:
    """Nested triangle meshes at levels 0…L.

    Attributes
    ----------
    vertices : (V_L, 3) float32, m
        Positions of the finest level; level l uses rows ``[:level_vertex_counts[l]]``.
    level_faces : tuple of (F_l, 3) uint32
        Triangles of each level, coarsest first, counter-clockwise seen from outside.
    source : str
        How the geometry was obtained: ``"reconstructed"`` (range scans, §4),
        ``"simplified-truth"`` (a simplified copy of the virtual object's true surface),
        or ``"user-mesh"``.
    vertex_colors : (V_L, 3) float32 in [0, 1], optional
        Albedo per vertex (linear RGB), shown by any glTF viewer.
    uv : (V_L, 2) float32, optional, and texture_png : bytes, optional
        A texture atlas (PNG bytes) and its coordinates.
    corner_uv : (F_L, 3, 2) float32, optional
        Atlas coordinates per corner of the finest level's triangles (glTF convention: u
        right, v down, in [0, 1]); the atlas of ``texture_map`` gives every triangle its own
        cell, which per-vertex ``uv`` cannot hold. The .glb's render primitive splits
        vertices where their corners differ (docs/format.md).
    """

    vertices: np.ndarray
    level_faces: tuple
    source: str
    vertex_colors: np.ndarray | None = None
    uv: np.ndarray | None = None
    texture_png: bytes | None = None
    corner_uv: np.ndarray | None = None
    level_vertex_counts: tuple = field(init=False)

    def __post_init__(self):
        counts = tuple(int(f.max()) + 1 if len(f) else 0 for f in self.level_faces)
        object.__setattr__(self, "level_vertex_counts", counts)

    @property
    def levels(self) -> int:
        return len(self.level_faces)

    def level(self, l: int) -> tuple[np.ndarray, np.ndarray]:
        """Vertices (V_l, 3) and faces (F_l, 3) of level ``l`` (negative counts from the finest)."""
        faces = self.level_faces[l]
        return self.vertices[: self.level_vertex_counts[l]], faces

    def vertex_normals(self, l: int = -1) -> np.ndarray:
        """Area-weighted unit vertex normals (V_l, 3) of level ``l``."""
        v, f = self.level(l)
        n = summed_face_normals(v, f, len(v))
        n /= np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-30)
        return n

    def vertex_areas(self, l: int = -1) -> np.ndarray:
        """One third of the adjacent triangles' area per vertex (V_l,), m² (paper §5)."""
        v, f = self.level(l)
        v = v.astype(np.float64)
        a = 0.5 * np.linalg.norm(np.cross(v[f[:, 1]] - v[f[:, 0]], v[f[:, 2]] - v[f[:, 0]]), axis=1)
        out = np.zeros(len(v))
        for k in range(3):
            np.add.at(out, f[:, k], a / 3.0)
        return out


def summed_face_normals(vertices: np.ndarray, faces: np.ndarray, n: int, index: np.ndarray | None = None) -> np.ndarray:
    """(n, 3) float64 sums of the (area-weighted: twice the area) normals of the faces (F, 3)
    at each vertex, not normalised; ``index`` (V,) maps a vertex to its row (e.g. vertices
    welded by position), default itself."""
    v = np.asarray(vertices, dtype=np.float64)
    f = np.asarray(faces, dtype=np.int64)
    fn = np.cross(v[f[:, 1]] - v[f[:, 0]], v[f[:, 2]] - v[f[:, 0]])
    rows = f if index is None else np.asarray(index)[f]
    out = np.zeros((n, 3))
    for k in range(3):
        np.add.at(out, rows[:, k], fn)
    return out
