"""Records of a bundle's geometry measurements: range scans, cameras and colour images.

These are what a range scanner and a calibrated colour camera deliver (paper §4) — the
virtual facility's instruments or a real rig's — and what ``physcan.bundle`` reads from
a bundle's PLY and PNG files; the geometry estimators take them and nothing of the
instrument that made them. Frames as in :mod:`physcan.pinhole` (world z up; sensor frame
x right, y down, z forward).
"""
from __future__ import annotations

import io
from dataclasses import dataclass

import numpy as np
from PIL import Image

from physcan.pinhole import check_intrinsics, check_pose


@dataclass(frozen=True, eq=False)
class RangeScan:
    """One range image as a point list.

    Attributes
    ----------
    points : (N, 3) float64, m, in the sensor frame (x right, y down, z forward)
    confidence : (N,) float64 in [0, 1], the scanner's match score
    pose : (4, 4) float64, world ← sensor rigid transform
    intrinsics : (3, 3) float64, pinhole K of the range image
    image_shape : (height, width) px
    pixels : (N, 2) int32, (row, col) of each point in the range image
    noise_m : float, m, the scanner's stated depth σ at ``reference_distance_m``
    reference_distance_m : float, m
    """

    points: np.ndarray
    confidence: np.ndarray
    pose: np.ndarray
    intrinsics: np.ndarray
    image_shape: tuple
    pixels: np.ndarray
    noise_m: float = 0.0025
    reference_distance_m: float = 0.8

    def world_points(self) -> np.ndarray:
        """Points (N, 3) float64 m in the world frame."""
        return self.points @ self.pose[:3, :3].T + self.pose[:3, 3]

    def validate(self, name: str = "scan") -> None:
        """Raise ValueError naming ``name`` on an empty scan, a non-rigid pose, bad shapes,
        or pixels outside the image."""
        p = np.asarray(self.points)
        if p.ndim != 2 or p.shape[1] != 3:
            raise ValueError(f"{name}.points must have shape (N, 3); got {p.shape}")
        if len(p) == 0:
            raise ValueError(f"{name} has no points; a range scan needs at least one sample")
        if not np.all(np.isfinite(p)):
            raise ValueError(f"{name}.points has non-finite values")
        check_pose(self.pose, f"{name}.pose")
        h, w = (int(s) for s in self.image_shape)
        check_intrinsics(self.intrinsics, w, h, f"{name}.intrinsics")
        for field, shape in (("confidence", (len(p),)), ("pixels", (len(p), 2))):
            if np.shape(getattr(self, field)) != shape:
                raise ValueError(f"{name}.{field} must have shape {shape}; got {np.shape(getattr(self, field))}")
        px = np.asarray(self.pixels)
        if px.min() < 0 or px[:, 0].max() >= h or px[:, 1].max() >= w:
            raise ValueError(f"{name}.pixels must lie in the {h}×{w} image (row, col)")
        if not self.noise_m > 0 or not self.reference_distance_m > 0:
            raise ValueError(f"{name}.noise_m and reference_distance_m must be > 0 m")


@dataclass(frozen=True, eq=False)
class Camera:
    """id int; intrinsics (3, 3) K; extrinsics (4, 4) camera ← world (OpenCV frame: x right,
    y down, z forward); width, height px. Matches the bundle's ``instruments.cameras`` entries."""

    id: int
    intrinsics: np.ndarray
    extrinsics: np.ndarray
    width: int
    height: int

    def project(self, points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """World points (P, 3) m → pixel coordinates (P, 2) (col, row) and depth (P,) m."""
        E = np.asarray(self.extrinsics, dtype=np.float64)
        pc = np.asarray(points, dtype=np.float64) @ E[:3, :3].T + E[:3, 3]
        uvw = pc @ np.asarray(self.intrinsics, dtype=np.float64).T
        with np.errstate(divide="ignore", invalid="ignore"):
            return uvw[:, :2] / uvw[:, 2:3], pc[:, 2]

    def center(self) -> np.ndarray:
        """Optical centre (3,) in the world frame, m."""
        E = np.asarray(self.extrinsics, dtype=np.float64)
        return -E[:3, :3].T @ E[:3, 3]

    def validate(self, name: str = "camera") -> None:
        check_pose(self.extrinsics, f"{name}.extrinsics")
        check_intrinsics(self.intrinsics, int(self.width), int(self.height), f"{name}.intrinsics")


@dataclass(frozen=True, eq=False)
class ColorImage:
    """camera int (a Camera id); rgb (H, W, 3) uint8 sRGB."""

    camera: int
    rgb: np.ndarray

    def encode_png(self) -> bytes:
        buf = io.BytesIO()
        Image.fromarray(np.asarray(self.rgb, dtype=np.uint8)).save(buf, format="PNG")
        return buf.getvalue()


def to_srgb8(linear: np.ndarray) -> np.ndarray:
    """Linear RGB in [0, 1] → 8-bit sRGB."""
    c = np.clip(linear, 0.0, 1.0)
    s = np.where(c <= 0.0031308, 12.92 * c, 1.055 * c ** (1 / 2.4) - 0.055)
    return np.round(255.0 * s).astype(np.uint8)


def from_srgb8(srgb: np.ndarray) -> np.ndarray:
    """8-bit sRGB → linear RGB float64 in [0, 1]."""
    s = np.asarray(srgb, dtype=np.float64) / 255.0
    return np.where(s <= 0.04045, s / 12.92, ((s + 0.055) / 1.055) ** 2.4)
