"""Sampled distances between two surfaces, for tests and benchmarks.

Points are sampled uniformly by area on each surface (trimesh, seeded) and their exact
closest points found on the other (libigl's AABB tree through ``gpytoolbox.squared_distance``,
much faster than trimesh's on large meshes); the statistics
are taken over both directions together, so the measure is symmetric.
"""
from __future__ import annotations

import numpy as np
import trimesh


def surface_distance(
    v: np.ndarray,
    f: np.ndarray,
    ref_v: np.ndarray,
    ref_f: np.ndarray,
    samples: int = 20000,
    seed: int = 0,
    per_point: bool = False,
) -> dict:
    """Symmetric sampled distance between surface (v, f) and a reference (ref_v, ref_f).

    Parameters
    ----------
    v, ref_v : (V, 3) float, m
        Vertices of the two surfaces.
    f, ref_f : (F, 3) int
        Their triangles.
    samples : int
        Points sampled on each surface (≥ 1).
    seed : int
        Seed of the sampling; the same seed gives the same numbers.
    per_point : bool
        Also return the samples and their distances (for grading parts of the surface).

    Returns
    -------
    dict
        ``rms_m``, ``mean_m``: root-mean-square and mean of the 2 × ``samples`` point
        distances, m; ``hausdorff_m``: their maximum (a sampled, one-sided-per-point
        estimate of the Hausdorff distance, a lower bound of the true one), m. With
        ``per_point``: ``points`` ((S, 3) samples on (v, f), (S, 3) on the reference),
        ``reference_faces`` (S,) the reference triangle of each of its samples and
        ``distances`` ((S,), (S,)) m to the other surface.

    Raises
    ------
    ValueError
        On empty meshes or ``samples`` < 1.
    """
    if int(samples) < 1:
        raise ValueError(f"samples must be ≥ 1; got {samples!r}")
    a = _mesh(v, f, "v, f")
    b = _mesh(ref_v, ref_f, "ref_v, ref_f")
    rng = np.random.default_rng(seed)
    seeds = rng.integers(0, 2**31 - 1, size=2)
    pa, _ = trimesh.sample.sample_surface(a, int(samples), seed=int(seeds[0]))
    pb, fb = trimesh.sample.sample_surface(b, int(samples), seed=int(seeds[1]))
    da = _distance_to(pa, b)
    db = _distance_to(pb, a)
    d = np.concatenate([da, db])
    out = {
        "rms_m": float(np.sqrt(np.mean(d**2))),
        "hausdorff_m": float(d.max()),
        "mean_m": float(d.mean()),
    }
    if per_point:
        out.update(points=(pa, pb), reference_faces=fb, distances=(da, db))
    return out


def _distance_to(points: np.ndarray, mesh: trimesh.Trimesh) -> np.ndarray:
    """(P,) exact distance, m, from each point (P, 3) to the nearest point of ``mesh``."""
    import gpytoolbox
    d2, _, _ = gpytoolbox.squared_distance(np.asarray(points, dtype=np.float64),
                                           np.asarray(mesh.vertices, dtype=np.float64),
                                           np.asarray(mesh.faces, dtype=np.int32), use_cpp=True)
    return np.sqrt(np.maximum(d2, 0.0))


def _mesh(v, f, name) -> trimesh.Trimesh:
    v = np.asarray(v, dtype=np.float64)
    f = np.asarray(f, dtype=np.int64)
    if v.ndim != 2 or v.shape[1] != 3 or f.ndim != 2 or f.shape[1] != 3 or len(f) == 0:
        raise ValueError(f"{name} must be (V, 3) vertices and non-empty (F, 3) faces; got {v.shape}, {f.shape}")
    return trimesh.Trimesh(v, f, process=False, validate=False)


def enclosed_volume(vertices: np.ndarray, faces: np.ndarray) -> float:
    """Signed volume (m³) enclosed by a closed triangle mesh: vertices (V, 3) m, faces (F, 3);
    positive for outward-facing triangles (divergence theorem, a sum of signed tetrahedra
    from the origin)."""
    a, b, c = vertices[faces[:, 0]], vertices[faces[:, 1]], vertices[faces[:, 2]]
    return float(np.einsum("ij,ij->i", a, np.cross(b, c)).sum() / 6.0)
