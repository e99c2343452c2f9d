"""Calibrated color camera of the virtual facility (paper §4, texture).

A pinhole camera (intrinsics K, extrinsics camera ← world) renders the object's albedo
under the facility's lights by ray casting the true surface (Embree via trimesh):
radiance = albedo · (ambient + headlight · cos(view, normal)), times a per-image exposure
gain (auto exposure: the images differ in global brightness), plus pixel noise; stored
as 8-bit sRGB. The support shows as a grey disc.
"""
from __future__ import annotations

import numpy as np
import trimesh

from physcan.bundle.scan_records import ColorImage, to_srgb8
from physcan.pinhole import pixel_rays

from ..objects.virtual_object import VirtualObject


def capture_images(obj: VirtualObject, cameras: list, *, seed: int, ambient: float = 0.35,
                   headlight: float = 0.65, exposure_spread: float = 0.1, noise: float = 0.01,
                   support_radius_m: float = 0.3) -> list:
    """Render one ColorImage per camera (linear radiance → sRGB uint8)."""
    mesh = trimesh.Trimesh(obj.surface_vertices, obj.surface_faces, process=False)
    out = []
    for cam in cameras:
        cam.validate(f"camera {cam.id}")
        rng = np.random.default_rng([int(seed), int(cam.id)])
        pose = np.linalg.inv(np.asarray(cam.extrinsics, dtype=np.float64))
        d_s, _ = pixel_rays(np.asarray(cam.intrinsics), cam.width, cam.height)
        d = d_s @ pose[:3, :3].T
        o = pose[:3, 3]
        n = len(d)
        rgb = np.zeros((n, 3))
        with np.errstate(divide="ignore", invalid="ignore"):
            tp = -o[2] / d[:, 2]
        disc = (d[:, 2] < 0) & (np.linalg.norm((o + tp[:, None] * d)[:, :2], axis=1) <= support_radius_m)
        rgb[disc] = 0.4 * (ambient + headlight * -d[disc, 2:3])
        loc, ray, tri = mesh.ray.intersects_location(np.repeat(o[None], n, 0), d, multiple_hits=False)
        if len(ray):
            cos = np.clip(-np.einsum("ij,ij->i", mesh.face_normals[tri], d[ray]), 0.0, 1.0)
            alb = np.clip(np.asarray(obj.maps.albedo(loc), dtype=np.float64), 0.0, 1.0)
            rgb[ray] = alb * (ambient + headlight * cos)[:, None]
        rgb *= 1.0 + exposure_spread * rng.uniform(-1.0, 1.0)
        rgb += noise * rng.standard_normal(rgb.shape)
        out.append(ColorImage(int(cam.id), to_srgb8(rgb).reshape(cam.height, cam.width, 3)))
    return out


class VirtualColorCamera:
    """The facility's colour camera on ``obj`` as a :class:`physcan.rig.ColorCamera`:
    ``acquire(cameras)`` runs :func:`capture_images` with this camera's ``seed`` and lighting
    keywords (``support_radius_m``, ``ambient``, …)."""

    def __init__(self, obj: VirtualObject, *, seed: int, **options):
        self.obj, self.seed, self.options = obj, int(seed), options

    def acquire(self, cameras: list) -> list:
        return capture_images(self.obj, cameras, seed=self.seed, **self.options)
