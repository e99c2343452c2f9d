"""Geometry from a scan bundle's raw measurements (paper §4): the estimator's path for a real rig.

A bundle may carry the range scans (point-cloud PLYs with poses) and calibrated colour
images its geometry was built from (docs/bundle.md). ``reconstruct_from_bundle`` runs the
whole reconstruction on them — filter, screened Poisson, base mesh, subdivision with
piercing, texture atlas — ``raw_mesh_from_bundle`` only its raw mesh, and ``texture_from_bundle`` textures a given mesh (the stored
levels) from the images alone. Neither reads any truth.
"""
from __future__ import annotations

import io
from dataclasses import replace

import numpy as np
from PIL import Image

from physcan.bundle.keys import manifest_key
from physcan.bundle.read_scans import read_images, read_range_scans
from physcan.bundle.scan_records import Camera, ColorImage, RangeScan, from_srgb8
from physcan.geometry.model import MultiresMesh
from physcan.geometry.multires import build_multires
from physcan.geometry.reconstruct import reconstruct_surface
from physcan.geometry.texture_map import texture_map


class _ExtraSource:
    """``read(name, referenced_by)`` over ``ScanBundle.extra`` (where the reader keeps scans and images)."""

    def __init__(self, files: dict):
        self.files = files

    def read(self, name: str, referenced_by: str = "") -> bytes:
        from physcan.errors import BundleError
        if name not in self.files:
            raise BundleError(name, f"(file) referenced by {referenced_by or '?'}", name,
                              "a file present in the bundle (ScanBundle.extra)")
        return self.files[name]


def scans_from_bundle(bundle) -> list:
    """The bundle's range scans as ``RangeScan`` s (validated; empty list if it has none)."""
    return [RangeScan(points=s["points"], confidence=s["confidence"], pose=s["pose"],
                      intrinsics=s["intrinsics"], image_shape=s["image_shape"], pixels=s["pixels"],
                      noise_m=s["noise_m"], reference_distance_m=s["reference_distance_m"])
            for s in read_range_scans(_ExtraSource(bundle.extra), bundle.manifest)]


def images_from_bundle(bundle) -> tuple[list, list]:
    """The bundle's colour images and their cameras: (list of ColorImage, list of Camera)."""
    images, cameras = [], {}
    for im in read_images(_ExtraSource(bundle.extra), bundle.manifest):
        cameras[im["camera"]] = Camera(im["camera"], im["intrinsics"], im["extrinsics"], im["width"], im["height"])
        images.append(ColorImage(im["camera"], im["rgb"]))
    return images, list(cameras.values())


def reconstruct_from_bundle(bundle, *, levels: int | None = None, base_vertices: int | None = None,
                            texture: bool = True, progress=None) -> MultiresMesh:
    """Rebuild the multiresolution mesh from the range scans (and images) stored in ``bundle``.

    Parameters
    ----------
    bundle : ScanBundle
        With ``geometry.range_scans`` and ``instruments.range_scanner`` in its manifest and
        the scan files in ``extra`` (as ``read_bundle`` returns them).
    levels, base_vertices : int, optional
        Default: ``plan.geometry.levels`` / ``base_vertices`` if recorded, else the stored
        levels' count minus one and the stored base level's vertex count.
    texture : bool
        Attach ``corner_uv`` and the atlas from ``geometry.images`` (if any).
    progress : callable(fraction, message), optional

    Returns
    -------
    MultiresMesh, ``source="reconstructed"``; the same levels ``acquire_geometry_records``
    stored for a virtual scan (same code, same inputs).

    Raises
    ------
    BundleError
        A bundle without range scans, or a bad scan/image (see ``physcan.bundle.read_scans``).
    """
    from physcan.errors import BundleError
    report = progress or (lambda f, msg="": None)
    raw = raw_mesh_from_bundle(bundle)
    if raw is None:
        raise BundleError("bundle.json", "$.geometry.range_scans", [],
                          "at least one range scan (point-cloud PLY with its pose)",
                          "this bundle carries only its mesh levels: use fit_geometry")
    stored = bundle.geometry.level_faces
    if levels is None:
        levels = manifest_key(bundle.manifest, "plan.geometry.levels", len(stored) - 1)
    if base_vertices is None:
        base_vertices = manifest_key(bundle.manifest, "plan.geometry.base_vertices", int(np.max(stored[0])) + 1)
    levels, base_vertices = int(levels), int(base_vertices)
    report(0.6, "raw mesh reconstructed")
    mesh = build_multires(*raw, base_vertices=base_vertices, levels=levels, source="reconstructed")
    report(0.8, "multiresolution levels built")
    if texture:
        mesh = texture_from_bundle(bundle, mesh)
    report(1.0, "geometry reconstructed")
    return mesh


def raw_mesh_from_bundle(bundle) -> tuple[np.ndarray, np.ndarray] | None:
    """The raw scan mesh (screened Poisson, carved, closed on the support; before
    simplification) rebuilt from the bundle's range scans, or None if it has none.

    The raw mesh is not stored in a bundle or model; reconstruction is deterministic, so
    this gives the mesh the stored levels were built from (``reconstruct_from_bundle``
    builds them on it; the report's Fig. 3 shows it).
    """
    scans = scans_from_bundle(bundle)
    if not scans:
        return None
    return reconstruct_surface(scans)


def texture_from_bundle(bundle, mesh: MultiresMesh) -> MultiresMesh:
    """``mesh`` with ``corner_uv``, ``texture_png`` and ``vertex_colors`` from the bundle's
    images (unchanged if the bundle has none). Deterministic: same bundle, same bytes."""
    images, cameras = images_from_bundle(bundle)
    if not images:
        return mesh
    corner_uv, png = texture_map(mesh, images, cameras)
    colors = corner_colors_to_vertices(mesh, corner_uv, png).astype(np.float32)
    return replace(mesh, corner_uv=corner_uv, texture_png=png, vertex_colors=colors)


def corner_colors_to_vertices(mesh: MultiresMesh, corner_uv: np.ndarray, png: bytes) -> np.ndarray:
    """Per-vertex linear RGB (V_L, 3) float64 in [0, 1]: the atlas at every corner of the
    finest level (nearest texel), averaged over each vertex's corners."""
    atlas = from_srgb8(np.asarray(Image.open(io.BytesIO(png)).convert("RGB")))
    h, w = atlas.shape[:2]
    f = np.asarray(mesh.level_faces[-1], dtype=np.int64).ravel()
    uv = np.asarray(corner_uv, dtype=np.float64).reshape(-1, 2)
    x = np.clip(np.floor(uv[:, 0] * w), 0, w - 1).astype(np.int64)
    y = np.clip(np.floor(uv[:, 1] * h), 0, h - 1).astype(np.int64)
    out = np.zeros((len(mesh.vertices), 3))
    cnt = np.zeros(len(mesh.vertices))
    np.add.at(out, f, atlas[y, x])
    np.add.at(cnt, f, 1.0)
    return np.clip(out / np.maximum(cnt, 1.0)[:, None], 0.0, 1.0)
