"""Range-data filtering before reconstruction (paper §4, "Reconstruction").

Per scan (image neighbourhoods, ``normals.estimate_normals``), a sample is dropped when
- it has too few valid neighbours (isolated outliers, stray speckles and small blobs);
- its plane fit is poor (residual above ``max_residual_sigmas`` · σ(Z): edges, clutter);
- it lies off its neighbours' plane by more than ``max_offset_sigmas`` · σ(Z);
- it is seen at a grazing angle (cos(view, normal) below ``min_cos``);
- it belongs to the support: the height of its neighbours' centroid is below
  ``support_tol_m`` or 4 of its σ (the support plane z = 0 is known from the frame), or
  below twice that with a normal within 26° of vertical.
Each kept sample is moved onto its neighbourhood's fitted plane (``project``). Across
scans, points with too few neighbours in 3-D are dropped as stray.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.spatial import cKDTree

from physcan.geometry.normals import estimate_normals


@dataclass(frozen=True, eq=False)
class FilteredPoints:
    """Oriented points in the world frame: points (M, 3) m, normals (M, 3) unit (outward,
    towards the sensor that saw them), confidence (M,), view (M,) int index of the scan."""

    points: np.ndarray
    normals: np.ndarray
    confidence: np.ndarray
    view: np.ndarray


def filter_scan(
    scan,
    *,
    view: int = 0,
    min_neighbors: int = 12,
    max_residual_sigmas: float = 2.0,
    max_offset_sigmas: float = 3.0,
    min_cos: float = 0.2,
    support_tol_m: float = 0.003,
    keep_support: bool = False,
    fit=None,
    project: bool = True,
) -> FilteredPoints:
    """Filter one range scan and move it to the world frame.

    Parameters
    ----------
    scan : RangeScan
    view : int, stored in the result's ``view``
    min_neighbors : int, out of the 25 pixels of the 5×5 window (sample included)
    max_residual_sigmas, max_offset_sigmas : float, in units of the scanner's σ(Z)
    min_cos : float, smallest cosine between the view ray and the fitted normal
    support_tol_m : float, m; neighbourhood-centroid heights below it are the support
    keep_support : bool, keep the support samples (for inspection)
    fit : ScanNormals, optional, ``estimate_normals(scan)`` if already computed
    project : bool, move each sample onto its neighbourhood's fitted plane (the plane's
        position averages ~20 samples: on a block the median distance to the true surface
        halved; the pot's 5.5 mm wall, seen with 2.5 mm noise, separates into its two
        sheets only then)

    Returns
    -------
    FilteredPoints
    """
    fit = estimate_normals(scan) if fit is None else fit
    p = np.asarray(scan.points, dtype=np.float64)
    ray = p / np.linalg.norm(p, axis=1, keepdims=True)
    keep = quality_mask(fit, p, min_neighbors=min_neighbors, max_residual_sigmas=max_residual_sigmas,
                        max_offset_sigmas=max_offset_sigmas, min_cos=min_cos)
    R, t = np.asarray(scan.pose)[:3, :3], np.asarray(scan.pose)[:3, 3]
    if project:
        p = p - fit.offset_m[:, None] * fit.normals
    pw = p @ R.T + t
    nw = fit.normals @ R.T
    # height of the neighbours' centroid: its noise is σ(Z)·|ray z|/√n along the ray
    z_mean = (fit.mean @ R.T + t)[:, 2]
    ray_w = ray @ R.T
    sigma_z = fit.sigma_m * np.abs(ray_w[:, 2]) / ray[:, 2] / np.sqrt(np.maximum(fit.neighbors, 1))
    tol = np.maximum(support_tol_m, 4.0 * sigma_z)
    if not keep_support:
        # flat samples just above the tolerance are the support's noisy tail too
        flat_low = (z_mean < 2.0 * tol) & (nw[:, 2] > 0.9)
        keep &= (z_mean >= tol) & ~flat_low
    return FilteredPoints(pw[keep], nw[keep], np.asarray(scan.confidence)[keep],
                          np.full(int(keep.sum()), view, dtype=np.int64))


def quality_mask(fit, points: np.ndarray, *, min_neighbors: int = 12, max_residual_sigmas: float = 2.0,
                 max_offset_sigmas: float = 3.0, min_cos: float = 0.2) -> np.ndarray:
    """(N,) bool: the samples of one scan that pass the neighbour, plane-fit and grazing-angle
    tests (support samples included). ``fit`` is ``estimate_normals(scan)``, ``points`` (N, 3)
    m the scan's points in the sensor frame; the thresholds are those of ``filter_scan``."""
    ray = points / np.linalg.norm(points, axis=1, keepdims=True)
    cos = -np.einsum("ij,ij->i", ray, fit.normals)
    return (
        (fit.neighbors >= min_neighbors)
        & (fit.residual_m <= max_residual_sigmas * fit.sigma_m)
        & (np.abs(fit.offset_m) <= max_offset_sigmas * fit.sigma_m)
        & (cos >= min_cos)
    )


def merge_filtered(parts: list, *, stray_radius_m: float = 0.006, stray_min: int = 10) -> FilteredPoints:
    """Concatenate filtered scans and drop stray points: those with fewer than ``stray_min``
    other points within ``stray_radius_m`` m (all scans together)."""
    pts = np.concatenate([q.points for q in parts])
    if len(pts) == 0:
        raise ValueError("no range samples survived filtering; check the scans' noise_m and poses")
    counts = cKDTree(pts).query_ball_point(pts, stray_radius_m, return_length=True)
    keep = counts > stray_min
    cat = lambda name: np.concatenate([getattr(q, name) for q in parts])[keep]  # noqa: E731
    return FilteredPoints(pts[keep], cat("normals"), cat("confidence"), cat("view"))
