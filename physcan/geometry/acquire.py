"""The whole geometry stage of a virtual scan (paper §4): scan → reconstruct → multires → texture.

The only use of the truth is the facility's: the instruments measure it. The operator's
knowledge of the object's rough size and centre (to aim and zoom the sensor) comes from
its bounding box; everything after the acquisition uses the scans and images alone.
"""
from __future__ import annotations

import time

import numpy as np

from physcan.facility.instruments.camera import cameras_from_plan, capture_images
from physcan.facility.instruments.range_scanner import acquire_range_scans, plan_range_scans
from physcan.geometry.multires import build_multires
from physcan.geometry.reconstruct import reconstruct_surface
from physcan.geometry.texture_map import texture_map


def acquire_and_reconstruct(obj, *, seed: int, levels: int = 2, base_vertices: int = 150,
                            noise_m: float = 0.0025, elevations_deg: tuple = (20.0, 45.0, 75.0),
                            texture: bool = True, progress=None, timings: dict | None = None):
    """Range-scan and photograph ``obj`` on the virtual facility and rebuild its model.

    Parameters
    ----------
    obj : VirtualObject
    seed : int, seeds the plan jitter, the range noise and the images
    levels, base_vertices : see ``build_multires``
    noise_m : range noise σ at 0.8 m, m
    elevations_deg : sensor elevations; the top view (75°) sees into open cavities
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

