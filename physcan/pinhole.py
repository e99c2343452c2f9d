"""Sensor poses and pinhole geometry: the frames a bundle's range scans and images are recorded in.

Shared by the instruments that record (the virtual facility's range scanner and camera,
or a real rig's) and the estimators that read their records (``physcan.bundle.scan_records``,
``physcan.geometry``).

Frames: the world frame is the object's (turntable) frame, z up, support plane z = 0.
A sensor frame is OpenCV's: x right, y down, z forward along the optical axis. A pose
is the 4×4 rigid transform world ← sensor; a pixel (col u, row v) sees the direction
``K⁻¹ (u, v, 1)`` in the sensor frame.
"""
from __future__ import annotations

import numpy as np


def look_at_pose(position: np.ndarray, target: np.ndarray) -> np.ndarray:
    """World ← sensor pose (4, 4) of a sensor at ``position`` (3,) m looking at ``target`` (3,) m,
    image rows pointing down (towards −z)."""
    p = np.asarray(position, dtype=np.float64)
    f = np.asarray(target, dtype=np.float64) - p
    f /= np.linalg.norm(f)
    r = np.cross(f, [0.0, 0.0, 1.0])
    if np.linalg.norm(r) < 1e-9:  # looking straight down or up
        r = np.array([1.0, 0.0, 0.0])
    r /= np.linalg.norm(r)
    d = np.cross(f, r)
    pose = np.eye(4)
    pose[:3, 0], pose[:3, 1], pose[:3, 2], pose[:3, 3] = r, d, f, p
    return pose


def intrinsics_for(width: int, height: int, fov_deg: float) -> np.ndarray:
    """Pinhole matrix K (3, 3) with square pixels, principal point at the image centre and
    vertical field of view ``fov_deg``."""
    fy = 0.5 * height / np.tan(np.radians(fov_deg) / 2.0)
    return np.array([[fy, 0.0, (width - 1) / 2.0], [0.0, fy, (height - 1) / 2.0], [0.0, 0.0, 1.0]])


def pixel_rays(K: np.ndarray, width: int, height: int) -> tuple[np.ndarray, np.ndarray]:
    """Unit ray directions (H·W, 3) in the sensor frame, row-major, and the pixels (H·W, 2)
    int32 as (row, col)."""
    rows, cols = np.meshgrid(np.arange(height), np.arange(width), indexing="ij")
    pix = np.stack([rows.ravel(), cols.ravel()], axis=1).astype(np.int32)
    uv1 = np.stack([cols.ravel(), rows.ravel(), np.ones(rows.size)], axis=1).astype(np.float64)
    d = uv1 @ np.linalg.inv(K).T
    return d / np.linalg.norm(d, axis=1, keepdims=True), pix


def check_pose(pose, name: str = "pose") -> np.ndarray:
    """Validate a 4×4 rigid transform (orthonormal, det +1, last row 0 0 0 1); return it as float64.

    Raises
    ------
    ValueError
        Naming ``name`` and what is wrong.
    """
    T = np.asarray(pose, dtype=np.float64)
    if T.shape != (4, 4) or not np.all(np.isfinite(T)):
        raise ValueError(f"{name} must be a finite 4×4 matrix; got shape {T.shape}")
    if not np.allclose(T[3], [0, 0, 0, 1], atol=1e-9):
        raise ValueError(f"{name} last row must be [0, 0, 0, 1]; got {T[3].tolist()}")
    R = T[:3, :3]
    err = float(np.abs(R.T @ R - np.eye(3)).max())
    if err > 1e-5 or np.linalg.det(R) < 0:
        raise ValueError(
            f"{name} is not a rigid transform (|RᵀR − I| = {err:.2g}, det R = {np.linalg.det(R):.3g}); "
            "allowed: a rotation (orthonormal, det +1) and a translation in m"
        )
    return T


def check_intrinsics(K, width: int, height: int, name: str = "intrinsics") -> np.ndarray:
    """Validate a pinhole matrix against its image size: focal lengths > 0, principal point
    inside the image (a K calibrated for another resolution fails here)."""
    K = np.asarray(K, dtype=np.float64)
    if K.shape != (3, 3) or not np.all(np.isfinite(K)):
        raise ValueError(f"{name} must be a finite 3×3 matrix; got shape {K.shape}")
    if not (K[0, 0] > 0 and K[1, 1] > 0 and np.allclose(K[2], [0, 0, 1]) and K[1, 0] == 0):
        raise ValueError(f"{name} must be [[fx, s, cx], [0, fy, cy], [0, 0, 1]] with fx, fy > 0; got {K.tolist()}")
    cx, cy = K[0, 2], K[1, 2]
    if not (0 <= cx <= width - 1 and 0 <= cy <= height - 1):
        raise ValueError(
            f"{name} principal point ({cx:g}, {cy:g}) px lies outside the {width}×{height} image; "
            "the calibration does not match the image size"
        )
    return K
