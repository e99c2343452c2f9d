"""The support plane, measured from the range scans (paper §4: "the support surface in view").

The bundle's frame declares the support at z = 0 (DESIGN.md, Conventions), but the scanner
sees the support too, so its pose is measured rather than assumed: RANSAC (Fischler &
Bolles 1981) over the trusted samples of all scans, among planes within ``max_tilt_deg``
of horizontal and ``max_offset_m`` of the declared z = 0 (the declaration picks which plane
is the support; a tabletop object's own flat top is not), refined by least squares on the
inliers. The reconstruction then works in the *levelled* frame, where the measured plane is
z = 0, and maps its mesh back (``leveling_transform``).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class SupportPlane:
    """n · x = d in the bundle's world frame: ``normal`` (3,) unit, pointing up (towards
    the sensors); ``offset_m`` d, m; ``inliers`` samples within the RANSAC threshold;
    ``rms_m`` their RMS distance from the plane; ``measured`` False when no plane passed
    the checks and the declared z = 0 is used."""

    normal: tuple
    offset_m: float
    inliers: int
    rms_m: float
    measured: bool

    def tilt_deg(self) -> float:
        return float(np.degrees(np.arccos(np.clip(self.normal[2], -1.0, 1.0))))


DECLARED = SupportPlane((0.0, 0.0, 1.0), 0.0, 0, 0.0, False)


def estimate_support_plane(points: np.ndarray, *, threshold_m: float = 0.004, max_tilt_deg: float = 3.0,
                           max_offset_m: float = 0.02, min_inliers: int = 200, min_fraction: float = 0.1, iterations: int = 300,
                           sample: int = 40000, seed: int = 0) -> SupportPlane:
    """Fit the support plane to world-frame samples (support and object alike).

    Parameters
    ----------
    points : (P, 3) float, m, world frame (z up, declared support z = 0)
    threshold_m : float, m, inlier distance (about 1.5 σ of the range noise at 0.8 m)
    max_tilt_deg, max_offset_m : the plane must lie this close to the declared z = 0
    min_inliers, min_fraction : fewer inliers than this many, or than this fraction of all the
        samples, is no support (the support fills much of every view; an object's flat part does not)
    iterations, sample, seed : RANSAC trials, samples drawn for it, and its seed

    Returns
    -------
    SupportPlane; ``DECLARED`` (z = 0, ``measured=False``) when no plane passes.
    """
    p = np.asarray(points, dtype=np.float64).reshape(-1, 3)
    rng = np.random.default_rng(seed)
    # only samples near the declared plane can belong to an admissible plane
    near = p[np.abs(p[:, 2]) <= max_offset_m + threshold_m]
    if len(near) < max(3, min_inliers):
        return DECLARED
    q = near[rng.choice(len(near), min(sample, len(near)), replace=False)]
    cos_max = np.cos(np.radians(max_tilt_deg))
    best, best_n = None, 0
    for _ in range(int(iterations)):
        a, b, c = q[rng.choice(len(q), 3, replace=False)]
        n = np.cross(b - a, c - a)
        norm = np.linalg.norm(n)
        if norm < 1e-12:
            continue
        n = n / norm * np.sign(n[2] or 1.0)
        d = float(n @ a)
        if n[2] < cos_max or abs(d) > max_offset_m:
            continue
        count = int(np.sum(np.abs(q @ n - d) <= threshold_m))
        if count > best_n:
            best, best_n = (n, d), count
    if best is None or best_n < min_inliers or best_n / len(q) * len(near) < min_fraction * len(p):
        return DECLARED
    n, d = best
    for _ in range(3):  # least squares on the inliers of all near samples
        inl = near[np.abs(near @ n - d) <= threshold_m]
        c = inl.mean(axis=0)
        n = np.linalg.svd(inl - c, full_matrices=False)[2][-1]
        n = n * np.sign(n[2])
        d = float(n @ c)
    res = inl @ n - d
    return SupportPlane(tuple(float(x) for x in n), d, int(len(inl)), float(np.sqrt(np.mean(res ** 2))), True)


def leveling_transform(plane: SupportPlane) -> np.ndarray:
    """(4, 4) rigid transform T, levelled ← world, with T(plane) = {z = 0} and T(normal) = +z
    (the smallest rotation doing so)."""
    n = np.asarray(plane.normal, dtype=np.float64)
    z = np.array([0.0, 0.0, 1.0])
    v, c = np.cross(n, z), float(n @ z)
    vx = np.array([[0, -v[2], v[1]], [v[2], 0, -v[0]], [-v[1], v[0], 0]])
    R = np.eye(3) + vx + vx @ vx / (1.0 + c)  # Rodrigues, valid for tilts < 180°
    T = np.eye(4)
    T[:3, :3] = R
    T[2, 3] = -plane.offset_m
    return T
