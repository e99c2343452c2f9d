"""Which part of the true surface the range scanner observed, and the distances split by it
(benchmark-only: reads the truth).

A point of the true surface counts as observed by a scan when it projects inside the range
image, the first hit of the sensor's ray towards it is the point itself (nothing of the
object in front), and the ray meets the surface at a cosine of at least ``min_cos`` (below
about 0.1 the virtual scanner returns no match, see range_scanner).
"""
from __future__ import annotations

import numpy as np
import trimesh
from scipy.spatial import cKDTree

from physcan.geometry.measure import surface_distance


def observed_mask(points: np.ndarray, normals: np.ndarray, true_v: np.ndarray, true_f: np.ndarray,
                  scans: list, *, min_cos: float = 0.1, tol_m: float = 5e-4) -> np.ndarray:
    """(P,) bool: points (P, 3) m on the true surface, outward normals (P, 3), seen by at
    least one of ``scans`` (their poses, intrinsics and image sizes)."""
    mesh = trimesh.Trimesh(true_v, true_f, process=False)
    p = np.asarray(points, dtype=np.float64)
    seen = np.zeros(len(p), dtype=bool)
    for s in scans:
        pose, K = np.asarray(s.pose, dtype=np.float64), np.asarray(s.intrinsics, dtype=np.float64)
        h, w = s.image_shape
        R, o = pose[:3, :3], pose[:3, 3]
        q = (p - o) @ R  # sensor frame
        zs = np.where(q[:, 2] > 1e-9, q[:, 2], 1.0)
        u = (K[0, 0] * q[:, 0] + K[0, 1] * q[:, 1]) / zs + K[0, 2]
        v = K[1, 1] * q[:, 1] / zs + K[1, 2]
        dist = np.linalg.norm(p - o, axis=1)
        d = (p - o) / dist[:, None]
        cand = (q[:, 2] > 0) & (u >= -0.5) & (u <= w - 0.5) & (v >= -0.5) & (v <= h - 0.5)
        cand &= -np.einsum("ij,ij->i", d, normals) >= min_cos
        idx = np.nonzero(cand & ~seen)[0]
        if len(idx) == 0:
            continue
        loc, ray, _ = mesh.ray.intersects_location(np.repeat(o[None], len(idx), 0), d[idx], multiple_hits=False)
        first = np.full(len(idx), np.inf)
        first[ray] = np.einsum("ij,ij->i", loc - o, d[idx][ray])
        seen[idx[first >= dist[idx] - tol_m]] = True
    return seen


def split_distance(v, f, true_v, true_f, scans, samples: int = 20000, seed: int = 0) -> dict:
    """Symmetric sampled distance (``physcan.geometry.measure.surface_distance``) over the
    whole surface and over its observed part, with where the maximum is.

    The observed part: the true-surface samples seen by a scan, and the reconstruction's
    samples whose nearest true-surface sample was seen.

    Returns
    -------
    dict: ``rms_m``, ``hausdorff_m`` (whole), ``observed_rms_m``, ``observed_hausdorff_m``,
    ``observed_fraction`` (of the true area), ``max_at`` (3,) m and ``max_observed`` bool.
    """
    r = surface_distance(v, f, true_v, true_f, samples=samples, seed=seed, per_point=True)
    (pa, pb), fb, (da, db) = r["points"], r["reference_faces"], r["distances"]
    b = trimesh.Trimesh(np.asarray(true_v, dtype=np.float64), np.asarray(true_f, dtype=np.int64), process=False)
    seen_b = observed_mask(pb, b.face_normals[fb], true_v, true_f, scans)
    seen_a = seen_b[cKDTree(pb).query(pa)[1]]
    d = np.concatenate([da, db])
    seen = np.concatenate([seen_a, seen_b])
    where = np.concatenate([pa, pb])
    k = int(np.argmax(d))
    return {
        "rms_m": r["rms_m"], "hausdorff_m": r["hausdorff_m"],
        "observed_rms_m": float(np.sqrt(np.mean(d[seen] ** 2))), "observed_hausdorff_m": float(d[seen].max()),
        "observed_fraction": float(seen_b.mean()), "max_at": where[k].tolist(), "max_observed": bool(seen[k]),
        "_truth_samples": pb, "_truth_normals": b.face_normals[fb], "_truth_error": db, "_truth_seen": seen_b,
    }
