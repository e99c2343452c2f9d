"""The stuffed toy tiger: soft, fixtured on its feet, with a strong non-local response (paper §5).

Shape: a smooth union (polynomial smooth-min) of ellipsoids (body, head, muzzle, ears) and
capsules (four thick legs, tail), cut flat at z = 0 where the feet stand, meshed by marching
cubes (scikit-image) and decimated (fast-simplification), cleaned as the repair path's
first step (``geometry.repair``), then Lawson-flipped towards a
Delaunay surface so the tetrahedralizer recovers its faces. About 21 cm long.
Material: "soft-toy", with the head 3× stiffer and the belly 0.5× (per tet).
Surface: orange fur with black stripes and a white belly; fabric μ ≈ 0.55–0.6.
"""
from __future__ import annotations

import dataclasses
from functools import lru_cache

import numpy as np

from physcan.facility.objects.assemble import assemble_object
from physcan.facility.objects.delaunay_flip import flip_to_delaunay
from physcan.facility.objects.implicit import capsule_sdf, ellipsoid_sdf, mesh_sdf, smooth_union
from physcan.facility.objects.materials import get_material
from physcan.facility.objects.virtual_object import SurfaceMaps, VirtualObject
from physcan.geometry.repair import drop_unused_vertices, drop_degenerate_faces, merge_vertices

HEAD_CENTER = np.array([0.068, 0.0, 0.108])
BODY_CENTER, BODY_RADII = np.array([0.0, 0.0, 0.072]), np.array([0.062, 0.036, 0.034])
REGION_NAMES = ("fur", "stripe", "belly")


def tiger_sdf(p: np.ndarray) -> np.ndarray:
    """Signed distance (...,) m (approximate away from the surface) of points p (..., 3) m."""
    d = ellipsoid_sdf(p, BODY_CENTER, BODY_RADII)
    d = smooth_union(d, ellipsoid_sdf(p, HEAD_CENTER, (0.034, 0.032, 0.031)), 0.012)
    d = smooth_union(d, ellipsoid_sdf(p, (0.094, 0, 0.098), (0.016, 0.02, 0.015)), 0.008)
    for s in (1, -1):
        d = smooth_union(d, ellipsoid_sdf(p, (0.062, 0.022 * s, 0.137), (0.009, 0.008, 0.011)), 0.006)
        for x in (0.038, -0.036):
            d = smooth_union(d, capsule_sdf(p, (x, 0.02 * s, 0.065), (x + 0.003, 0.022 * s, -0.01),
                                            0.016), 0.01)
    d = smooth_union(d, capsule_sdf(p, (-0.055, 0, 0.08), (-0.088, 0, 0.108), 0.009), 0.008)
    return np.maximum(d, -p[..., 2])


def _is_head(c):
    return np.linalg.norm((c - HEAD_CENTER) / (0.045, 0.045, 0.045), axis=-1) < 1.0


def _is_belly(c):
    q = (c - BODY_CENTER) / BODY_RADII
    return (np.abs(q[..., 0]) < 0.7) & (q[..., 2] < -0.3) & (np.linalg.norm(q, axis=-1) < 1.3) & (c[..., 2] > 0.03)


def stiffness_scale(centroids: np.ndarray) -> np.ndarray:
    """(Nt,) factor on E: 3 in the head, 0.5 in the belly, 1 elsewhere."""
    return np.where(_is_head(centroids), 3.0, np.where(_is_belly(centroids), 0.5, 1.0))


def tiger_region(points: np.ndarray) -> np.ndarray:
    """(P,) int: 0 fur, 1 stripe, 2 belly (white underside of body, head and legs' inner faces)."""
    p = np.asarray(points, dtype=np.float64).reshape(-1, 3)
    q = (p - BODY_CENTER) / BODY_RADII
    belly = (q[:, 2] < -0.2) & (np.abs(q[:, 0]) < 0.8) & (p[:, 2] > 0.035) | \
            (np.linalg.norm((p - (0.094, 0, 0.098)) / (0.02, 0.024, 0.02), axis=1) < 1.1) & (p[:, 2] < 0.097)
    phase = p[:, 0] / 0.018 + 0.25 * np.sin(p[:, 2] / 0.01) + 0.15 * np.abs(p[:, 1]) / 0.01
    stripe = (np.sin(2 * np.pi * phase) > 0.55) & (p[:, 2] > 0.02)
    return np.where(belly, 2, np.where(stripe, 1, 0)).astype(np.int64)


_MU = np.array([0.55, 0.55, 0.6])
_ROUGH = np.array([[0.6, 0.1, 0.02, 0.0], [0.6, 0.1, 0.02, 0.0], [0.5, 0.1, 0.015, 0.0]])
_ALBEDO = np.array([[0.85, 0.40, 0.06], [0.03, 0.03, 0.03], [0.92, 0.90, 0.85]])

TIGER_MAPS = SurfaceMaps.by_region(tiger_region, REGION_NAMES, _MU, _ROUGH, _ALBEDO, roughness_step=1e-4)


#: What a scan of the tiger measures by default (paper §5–6; ``--only`` overrides): the soft toy
#: deforms but sounds dull (its modes sit at 20–100 Hz with Q ≈ 2, under the room noise). Its
#: geometry is reconstructed from range scans and colour images (§4; at 2.5 mm range noise,
#: level 3: RMS 0.56 mm, Hausdorff 4.5 mm, benchmarks/geometry).
SCAN_DEFAULTS = {"scan_modalities": ("deformation", "contact_texture"), "scan_geometry": "reconstructed"}


def make_tiger(resolution: int = 3000) -> VirtualObject:
    """The toy tiger with about ``resolution`` surface vertices (500–20000).

    Fixed nodes: the soles, z ≤ 1 mm. Built in a few seconds and cached per resolution.

    Raises
    ------
    ValueError
        If ``resolution`` is outside 500–20000.
    """
    if not 500 <= int(resolution) <= 20000:
        raise ValueError(f"resolution={resolution!r} surface vertices; allowed: 500–20000")
    return build_tiger(int(resolution))[0]


@lru_cache(maxsize=4)
def build_tiger(resolution: int):
    """(VirtualObject, TetQuality) of the tiger; cached."""
    voxel = 0.002 if resolution <= 8000 else 0.0012
    v, f = mesh_sdf(tiger_sdf, (-0.11, -0.06, -0.004), (0.12, 0.06, 0.16), voxel, resolution)
    # the repair path's first step: merged vertices, faces dropped by topology only (the
    # 568 that repeat a vertex), never by area, which would open a closed surface
    v, f = merge_vertices(v, f)
    f, _, _ = drop_degenerate_faces(f)
    v, f = drop_unused_vertices(v, f)
    v[:, 2] = np.maximum(v[:, 2], 0.0)
    f = flip_to_delaunay(v, f)
    obj, quality = assemble_object("tiger", v, f, get_material("soft-toy"), TIGER_MAPS, stiffness_scale)
    return dataclasses.replace(obj, **SCAN_DEFAULTS), quality
