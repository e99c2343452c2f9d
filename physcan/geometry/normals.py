"""Normals of a range image by plane fitting in image neighbourhoods (paper §4, "Reconstruction").

For every sample, the samples of the (2r+1)² pixel window around it that lie within a
3-D gate of it are taken as its neighbours (the gate cuts across depth discontinuities
and isolates outliers); a least-squares plane through them (principal component analysis
of their covariance) gives the normal, the RMS residual of the fit, and the distance of
the sample itself from the plane.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True, eq=False)
class ScanNormals:
    """Per-sample plane fits of one range scan, all in the sensor frame.

    normals (N, 3) unit, facing the sensor; residual_m (N,) RMS distance of the neighbours
    from their plane, m; offset_m (N,) signed distance of the sample from the plane, m;
    neighbors (N,) int, gated neighbours including the sample itself; sigma_m (N,) the
    scanner's depth σ at the sample's depth, m; mean (N, 3) m, the neighbours' centroid.
    """

    normals: np.ndarray
    residual_m: np.ndarray
    offset_m: np.ndarray
    neighbors: np.ndarray
    sigma_m: np.ndarray
    mean: np.ndarray


def estimate_normals(scan, radius_px: int = 2, gate_sigmas: float = 4.0) -> ScanNormals:
    """Fit a plane to each sample's gated image neighbourhood.

    Parameters
    ----------
    scan : RangeScan
        Points in the sensor frame, with their pixels and the scanner's noise.
    radius_px : int ≥ 1
        Window half-size: (2 r + 1)² pixels.
    gate_sigmas : float
        A neighbour counts when it lies within ``gate_sigmas`` · σ(Z) plus 2.5 window
        footprints (the lateral extent at a 68° slant) of the sample.

    Returns
    -------
    ScanNormals
    """
    if int(radius_px) < 1:
        raise ValueError(f"radius_px must be an int ≥ 1; got {radius_px!r}")
    r = int(radius_px)
    p = np.asarray(scan.points, dtype=np.float64)
    h, w = scan.image_shape
    n = len(p)
    grid = np.full((h + 2 * r, w + 2 * r), -1, dtype=np.int64)
    rows, cols = scan.pixels[:, 0] + r, scan.pixels[:, 1] + r
    grid[rows, cols] = np.arange(n)
    offs = [(dr, dc) for dr in range(-r, r + 1) for dc in range(-r, r + 1)]
    nb = np.stack([grid[rows + dr, cols + dc] for dr, dc in offs], axis=1)  # (N, W)
    z = p[:, 2]
    sigma = scan.noise_m * (z / scan.reference_distance_m) ** 2
    footprint = r * z / float(scan.intrinsics[1][1])
    gate = gate_sigmas * sigma + 2.5 * footprint
    q = np.where((nb >= 0)[..., None], p[np.maximum(nb, 0)], np.nan)
    d = np.linalg.norm(q - p[:, None, :], axis=2)
    ok = (nb >= 0) & (d <= gate[:, None])
    cnt = ok.sum(axis=1)
    qz = np.where(ok[..., None], q, 0.0)
    mean = qz.sum(axis=1) / cnt[:, None]
    c = np.where(ok[..., None], q - mean[:, None, :], 0.0)
    cov = np.einsum("nki,nkj->nij", c, c) / cnt[:, None, None]
    evals, evecs = np.linalg.eigh(cov)
    normal = evecs[:, :, 0]
    normal *= np.where(np.einsum("ij,ij->i", normal, p) > 0, -1.0, 1.0)[:, None]
    # with fewer than 3 neighbours there is no plane: mark the fit as useless
    bad = cnt < 3
    normal[bad] = -p[bad] / np.linalg.norm(p[bad], axis=1, keepdims=True)
    resid = np.sqrt(np.maximum(evals[:, 0], 0.0) * cnt / np.maximum(cnt - 3, 1))
    resid[bad] = np.inf
    offset = np.einsum("ij,ij->i", p - mean, normal)
    return ScanNormals(normal, resid, offset, cnt, sigma, mean)
