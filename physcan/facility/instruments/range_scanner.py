"""Trinocular-stereo-like range scanner of the virtual facility (paper §4, "Measurement").

The paper scans with a Triclops trinocular stereo head on the field measurement system
while the test station turns the object. Here each pixel's ray is cast (Embree, via
trimesh) against the true surface and the support plane z = 0 (a disc, the turntable);
the nearest hit becomes a range sample with

- depth noise along the optical axis, σ(Z) = ``noise_m`` · (Z / ``reference_distance_m``)²
  (stereo depth error grows with the square of the depth);
- dropouts, more likely at grazing view angles (no stereo match there), and holes where
  the surface is not seen (the underside, self-occlusion);
- outliers: a fraction of samples moved 2–10 cm along their ray;
- stray points: isolated returns in background pixels and small 3×3 patches of
  consistent wrong depth floating in front of the object.

Poses are world ← sensor in the object (turntable) frame, see :mod:`physcan.pinhole`.
"""
from __future__ import annotations

import numpy as np
import trimesh

from physcan.bundle.scan_records import RangeScan
from physcan.pinhole import check_intrinsics, check_pose, pixel_rays

from ..objects.virtual_object import VirtualObject


def acquire_range_scans(obj: VirtualObject, plan: dict, *, seed: int, progress=None) -> tuple[list, dict]:
    """Execute a plan (``physcan.plan.range_scans.plan_range_scans``) against the true surface.

    Returns
    -------
    scans : list of RangeScan, one per view
    instruments : dict, ``{"range_scanner": {...calibration and noise settings}}``
    """
    report = progress or (lambda f, msg="": None)
    mesh = trimesh.Trimesh(obj.surface_vertices, obj.surface_faces, process=False)
    w, h = plan["width"], plan["height"]
    K = check_intrinsics(plan["intrinsics"], w, h, "plan.intrinsics")
    dirs_s, pix = pixel_rays(K, w, h)
    scans = []
    for i, view in enumerate(plan["views"]):
        rng = np.random.default_rng([int(seed), i])
        pose = check_pose(view["pose"], f"plan.views[{i}].pose")
        scans.append(_scan_view(mesh, pose, K, (h, w), dirs_s, pix, plan, rng))
        report((i + 1) / len(plan["views"]), f"range scan {i + 1}/{len(plan['views'])}")
    inst = {"range_scanner": {
        "kind": "virtual trinocular stereo", "width": w, "height": h, "intrinsics": K.tolist(),
        **{k: plan[k] for k in ("noise_m", "reference_distance_m", "outlier_fraction", "stray_fraction")},
    }}
    return scans, inst


def _scan_view(mesh, pose, K, shape, dirs_s, pix, plan, rng) -> RangeScan:
    R, o = pose[:3, :3], pose[:3, 3]
    dirs = dirs_s @ R.T
    n = len(dirs)
    t = np.full(n, np.inf)
    normal = np.zeros((n, 3))
    loc, ray, tri = mesh.ray.intersects_location(np.repeat(o[None], n, 0), dirs, multiple_hits=False)
    if len(ray):
        t[ray] = np.einsum("ij,ij->i", loc - o, dirs[ray])
        normal[ray] = mesh.face_normals[tri]
    # the support disc z = 0 (only where it is nearer than the object)
    with np.errstate(divide="ignore", invalid="ignore"):
        tp = -o[2] / dirs[:, 2]
    on_disc = (dirs[:, 2] < 0) & (np.linalg.norm((o + tp[:, None] * dirs)[:, :2], axis=1) <= plan["support_radius_m"])
    use_plane = on_disc & (tp < t)
    t[use_plane] = tp[use_plane]
    normal[use_plane] = [0.0, 0.0, 1.0]
    seen = np.isfinite(t)
    cos = np.clip(-np.einsum("ij,ij->i", normal, dirs), 0.0, 1.0)
    # stereo finds no match at grazing angles; a few dropouts everywhere
    p_drop = 0.02 + np.clip((0.3 - cos) / 0.2, 0.0, 1.0)
    keep = seen & (rng.random(n) >= p_drop)
    z = np.where(seen, t * dirs_s[:, 2], 0.0)  # depth along the optical axis
    sigma = plan["noise_m"] * (z / plan["reference_distance_m"]) ** 2
    z_meas = z + sigma * rng.standard_normal(n)
    conf = np.clip(cos * (0.8 + 0.2 * rng.random(n)), 0.0, 1.0)
    out = keep & (rng.random(n) < plan["outlier_fraction"])
    z_meas[out] += rng.choice([-1.0, 1.0], out.sum()) * rng.uniform(0.02, 0.10, out.sum())
    d_ref = plan["reference_distance_m"]
    stray = ~seen & (rng.random(n) < plan["stray_fraction"])
    z_meas[stray] = rng.uniform(0.4 * d_ref, 1.3 * d_ref, stray.sum())
    conf[stray] = rng.uniform(0.1, 0.9, stray.sum())
    h, w = shape
    img_id = np.full((h, w), -1, dtype=np.int64)
    img_id.ravel()[:] = np.arange(n)
    for _ in range(int(plan["stray_patches"])):
        r0, c0 = rng.integers(1, h - 2), rng.integers(1, w - 2)
        ids = img_id[r0 - 1:r0 + 2, c0 - 1:c0 + 2].ravel()
        z_meas[ids] = rng.uniform(0.5, 0.85) * d_ref + 1e-3 * rng.standard_normal(len(ids))
        conf[ids] = rng.uniform(0.3, 0.9)
        stray[ids] = True
        keep[ids] = False
    valid = keep | stray
    pts = dirs_s[valid] * (z_meas[valid] / dirs_s[valid, 2])[:, None]
    return RangeScan(points=pts, confidence=conf[valid], pose=pose, intrinsics=K, image_shape=(h, w),
                     pixels=pix[valid], noise_m=float(plan["noise_m"]), reference_distance_m=float(d_ref))


class VirtualRangeScanner:
    """The facility's range scanner on ``obj`` as a :class:`physcan.rig.RangeScanner`:
    ``acquire(plan)`` runs :func:`acquire_range_scans` with this scanner's ``seed``."""

    def __init__(self, obj: VirtualObject, *, seed: int, progress=None):
        self.obj, self.seed, self.progress = obj, int(seed), progress

    def acquire(self, plan: dict) -> tuple[list, dict]:
        return acquire_range_scans(self.obj, plan, seed=self.seed, progress=self.progress)
