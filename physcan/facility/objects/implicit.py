"""Implicit-surface building blocks: signed distances, smooth union, marching-cubes meshing.

Distances are in m, negative inside. The ellipsoid distance is the usual first-order
approximation (exact on the surface, good near it), enough for a smooth union.
Smooth minimum: the polynomial smin of Quilez (iquilezles.org, "smooth minimum").
"""
from __future__ import annotations

import fast_simplification
import numpy as np
from skimage.measure import marching_cubes


def ellipsoid_sdf(p: np.ndarray, center, radii) -> np.ndarray:
    """Approximate signed distance (...,) m of points p (..., 3) to an axis-aligned ellipsoid."""
    q = (p - np.asarray(center)) / np.asarray(radii)
    k = np.linalg.norm(q, axis=-1)
    return (k - 1.0) * np.min(radii)


def capsule_sdf(p: np.ndarray, a, b, radius: float) -> np.ndarray:
    """Signed distance (...,) m to the capsule around segment a–b (m) of ``radius`` m."""
    a, b = np.asarray(a, dtype=np.float64), np.asarray(b, dtype=np.float64)
    ab = b - a
    t = np.clip(((p - a) @ ab) / (ab @ ab), 0.0, 1.0)
    return np.linalg.norm(p - a - t[..., None] * ab, axis=-1) - radius


def smooth_union(d1: np.ndarray, d2: np.ndarray, k: float) -> np.ndarray:
    """Polynomial smooth minimum of two distances, blending over a width ``k`` m."""
    h = np.clip(0.5 + 0.5 * (d2 - d1) / k, 0.0, 1.0)
    return d2 * (1 - h) + d1 * h - k * h * (1 - h)


def mesh_sdf(sdf, lo, hi, voxel: float, target_vertices: int):
    """Marching cubes of the zero level of ``sdf`` over the box lo..hi (m), then quadric
    decimation (fast-simplification) to about ``target_vertices`` vertices.

    Returns vertices (V, 3) float64 m and outward faces (F, 3) int64.
    """
    lo, hi = np.asarray(lo, dtype=np.float64), np.asarray(hi, dtype=np.float64)
    axes = [np.arange(lo[i], hi[i] + voxel, voxel) for i in range(3)]
    grid = np.stack(np.meshgrid(*axes, indexing="ij"), -1)
    vol = sdf(grid)
    v, f, _, _ = marching_cubes(vol, 0.0, spacing=(voxel,) * 3)
    v = v + lo
    if len(v) > target_vertices:
        v, f = fast_simplification.simplify(v, f, target_reduction=1.0 - target_vertices / len(v))
    return np.asarray(v, dtype=np.float64), np.asarray(f, dtype=np.int64)
