"""The whole geometry stage of a virtual scan (paper §4): scan → reconstruct → multires → texture.

It lives in the facility because it drives the virtual instruments; the estimators it
calls (``physcan.geometry``) see only their records.

The only use of the truth is the facility's: the instruments measure it. The operator's
knowledge of the object's rough size and centre (to aim and zoom the sensor) comes from
its bounding box; everything after the acquisition uses the scans and images alone.
"""
from __future__ import annotations

import time

import numpy as np

from physcan.facility.instruments.camera import capture_images
from physcan.facility.instruments.range_scanner import acquire_range_scans
from physcan.geometry.multires import build_multires
from physcan.geometry.reconstruct import reconstruct_surface
from physcan.geometry.texture_map import texture_map
from physcan.plan.range_scans import cameras_from_plan, plan_range_scans

#: Sensor elevations (degrees), 8 turntable stops each: the 5° ring sees under a body
#: between its legs (the tiger's belly), the 55–85° rings look into an opening from
#: several slants (a pot's inner belly under its neck is seen only from 55–70°, its floor
#: from above). With (20, 45, 75) the tiger's belly and the pot's inner belly were unseen
#: (benchmarks/geometry).
DEFAULT_ELEVATIONS_DEG = (5.0, 20.0, 40.0, 55.0, 65.0, 75.0, 85.0)


def acquire_and_reconstruct(obj, *, seed: int, levels: int = 2, base_vertices: int = 150,
                            noise_m: float = 0.0025, elevations_deg: tuple = DEFAULT_ELEVATIONS_DEG,
                            texture: bool = True, progress=None, timings: dict | None = None):
    """Range-scan and photograph ``obj`` on the virtual facility and rebuild its model.

    Parameters
    ----------
    obj : VirtualObject
    seed : int, seeds the plan jitter, the range noise and the images
    levels, base_vertices : see ``build_multires``
    noise_m : range noise σ at 0.8 m, m
    elevations_deg : sensor elevations, degrees (see ``DEFAULT_ELEVATIONS_DEG``)
    texture : attach vertex colours sampled from the texture (the atlas itself is returned)
    progress : callable(fraction, message), optional
    timings : dict, optional, filled with seconds per stage

    Returns
    -------
    mesh : MultiresMesh, ``source="reconstructed"``
    scans : list of RangeScan
    images : (list of ColorImage, list of Camera, corner_uv (F_L, 3, 2) or None, texture PNG bytes or None)
    raw_mesh : (vertices (V, 3), faces (F, 3)), the Poisson mesh
    """
    report = progress or (lambda f, msg="": None)
    tm = timings if timings is not None else {}
    v = np.asarray(obj.surface_vertices)
    centre = 0.5 * (v.min(0) + v.max(0))
    radius = 0.5 * float(np.linalg.norm(v.max(0) - v.min(0)))
    t0 = time.perf_counter()
    plan = plan_range_scans(seed=seed, noise_m=noise_m, target_m=tuple(centre), fit_radius_m=radius,
                            elevations_deg=elevations_deg)
    scans, _ = acquire_range_scans(obj, plan, seed=seed)
    cameras = cameras_from_plan(plan)
    images = capture_images(obj, cameras, seed=seed + 1, support_radius_m=plan["support_radius_m"])
    t1 = time.perf_counter()
    report(0.2, "range scans and images acquired")
    raw_v, raw_f = reconstruct_surface(scans, timings=tm)
    t2 = time.perf_counter()
    report(0.6, "raw mesh reconstructed")
    mesh = build_multires(raw_v, raw_f, base_vertices=base_vertices, levels=levels, source="reconstructed")
    t3 = time.perf_counter()
    report(0.8, "multiresolution levels built")
    corner_uv = png = None
    if texture:
        corner_uv, png = texture_map(mesh, images, cameras)
    t4 = time.perf_counter()
    tm.update(acquire=t1 - t0, reconstruct=t2 - t1, multires=t3 - t2, texture=t4 - t3)
    report(1.0, "geometry done")
    return mesh, scans, (images, cameras, corner_uv, png), (raw_v, raw_f)



def scan_file(i: int) -> str:
    return f"geometry/scan_{i:03d}.ply"


def image_file(i: int) -> str:
    return f"geometry/image_{i:03d}.png"


def acquire_geometry_records(obj, *, seed: int, levels: int = 2, base_vertices: int = 150,
                             noise_m: float = 0.0025, progress=None):
    """The geometry part of a scan bundle from the virtual facility (paper §4).

    Runs ``acquire_and_reconstruct`` and lays its raw measurements out as bundle files:
    each range scan as a point-cloud PLY (``x y z`` scanner frame m, ``confidence``,
    ``row col``), each colour image as a PNG, with their poses and cameras in the manifest.
    ``physcan.geometry.from_bundle.reconstruct_from_bundle`` rebuilds the same levels from
    those files alone.

    Parameters
    ----------
    obj : VirtualObject
    seed : int
    levels, base_vertices : subdivision rounds after the base, and base vertex count
    noise_m : range noise σ at 0.8 m, m
    progress : callable(fraction, message), optional

    Returns
    -------
    records : GeometryRecords, ``source="reconstructed"``, vertex colours from the texture
    extra : dict {bundle-relative path: bytes}, the scan PLYs and image PNGs (``ScanBundle.extra``)
    manifest_geometry_fields : dict, ``{"range_scans": [{file, pose}], "images": [{file, camera}]}``
        to merge into ``manifest["geometry"]``
    instruments : dict, ``{"range_scanner": {...}, "cameras": [...]}`` to merge into ``manifest["instruments"]``
    plan : dict, ``manifest["plan"]["geometry"]``: levels, base_vertices, the scan views and settings
    """
    from physcan.bundle.ply import encode_scan_ply
    from physcan.bundle.records import GeometryRecords
    from physcan.geometry.from_bundle import corner_colors_to_vertices

    v0 = np.asarray(obj.surface_vertices)
    centre = 0.5 * (v0.min(0) + v0.max(0))
    radius = 0.5 * float(np.linalg.norm(v0.max(0) - v0.min(0)))
    plan = plan_range_scans(seed=seed, noise_m=noise_m, target_m=tuple(centre), fit_radius_m=radius,
                            elevations_deg=DEFAULT_ELEVATIONS_DEG)
    mesh, scans, (images, cameras, corner_uv, png), _ = acquire_and_reconstruct(
        obj, seed=seed, levels=levels, base_vertices=base_vertices, noise_m=noise_m, progress=progress)
    extra, range_scans, image_entries = {}, [], []
    for i, s in enumerate(scans):
        extra[scan_file(i)] = encode_scan_ply(s.points, s.confidence, s.pixels)
        range_scans.append({"file": scan_file(i), "pose": np.asarray(s.pose, dtype=np.float64).tolist()})
    for i, im in enumerate(images):
        extra[image_file(i)] = im.encode_png()
        image_entries.append({"file": image_file(i), "camera": int(im.camera)})
    s0 = scans[0]
    instruments = {
        "range_scanner": {"kind": "virtual trinocular stereo", "width": int(s0.image_shape[1]),
                          "height": int(s0.image_shape[0]), "intrinsics": np.asarray(s0.intrinsics).tolist(),
                          "noise_m": float(s0.noise_m), "reference_distance_m": float(s0.reference_distance_m),
                          "outlier_fraction": plan["outlier_fraction"], "stray_fraction": plan["stray_fraction"]},
        "cameras": [{"id": int(c.id), "intrinsics": np.asarray(c.intrinsics).tolist(),
                     "extrinsics": np.asarray(c.extrinsics).tolist(), "width": int(c.width),
                     "height": int(c.height)} for c in cameras],
    }
    colors = None if corner_uv is None else corner_colors_to_vertices(mesh, corner_uv, png)
    records = GeometryRecords(level_vertices=mesh.vertices.astype(np.float64),
                              level_faces=tuple(f.astype(np.int64) for f in mesh.level_faces),
                              source=mesh.source, vertex_colors=colors)
    plan_out = {"levels": int(levels), "base_vertices": int(base_vertices), **plan}
    return records, extra, {"range_scans": range_scans, "images": image_entries}, instruments, plan_out
