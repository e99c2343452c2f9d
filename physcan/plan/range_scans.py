"""Range-scan plans (paper §4 "Measurement"): where the range sensor and the colour camera
mounted with it stand while the test station turns the object.

A plan is JSON-serialisable data: what a range scanner executes (``physcan.rig.RangeScanner``;
the virtual facility's ``VirtualRangeScanner`` or a real rig) and what the bundle's manifest
records under ``plan.geometry``. It needs no mesh: only the object's rough size and centre,
which an operator aims the sensor with. Poses are world ← sensor in the object (turntable)
frame, see :mod:`physcan.pinhole`.
"""
from __future__ import annotations

import numpy as np

from physcan.bundle.scan_records import Camera
from physcan.pinhole import intrinsics_for, look_at_pose


def plan_range_scans(
    *,
    seed: int = 0,
    n_turntable: int = 8,
    elevations_deg: tuple = (20.0, 45.0),
    distance_m: float = 0.8,
    target_m: tuple = (0.0, 0.0, 0.05),
    fit_radius_m: float = 0.15,
    width: int = 240,
    height: int = 180,
    noise_m: float = 0.0025,
    support_radius_m: float | None = None,
    outlier_fraction: float = 0.005,
    stray_fraction: float = 0.002,
    stray_patches: int = 2,
) -> dict:
    """Scan plan: the station turns the object ``n_turntable`` times per sensor elevation.

    Parameters
    ----------
    seed : int, jitters the turntable angles (±2°; the poses stay known exactly)
    n_turntable : int ≥ 1; elevations_deg : sensor elevations above the support, degrees
    distance_m : sensor distance from ``target_m`` (3,) m, the point it looks at
    fit_radius_m : m, the field of view is chosen so a sphere of this radius fills the image
    width, height : range image size, px
    noise_m : depth σ at ``distance_m``, m (the paper's Triclops: 2–3 mm at about 0.8 m)
    support_radius_m : radius of the visible support disc (default 2 · fit_radius_m)
    outlier_fraction, stray_fraction : fractions of object / background pixels
    stray_patches : 3×3 stray blobs per scan

    Returns
    -------
    dict (JSON-ready): ``views`` [{"turntable_deg", "elevation_deg", "pose" 4×4}], ``intrinsics``,
    ``width``, ``height``, ``noise_m``, ``reference_distance_m`` and the other settings.
    """
    if not (isinstance(n_turntable, (int, np.integer)) and n_turntable >= 1):
        raise ValueError(f"n_turntable={n_turntable!r}; allowed: an int ≥ 1")
    if not (noise_m > 0 and distance_m > 0 and fit_radius_m > 0):
        raise ValueError(f"noise_m, distance_m, fit_radius_m must be > 0; got {noise_m}, {distance_m}, {fit_radius_m}")
    if not (16 <= width <= 2048 and 16 <= height <= 2048):
        raise ValueError(f"width, height = {width}, {height} px; allowed: 16…2048")
    rng = np.random.default_rng(seed)
    fov = float(np.degrees(2.0 * np.arctan(1.1 * fit_radius_m / distance_m)))
    K = intrinsics_for(width, height, fov)
    target = np.asarray(target_m, dtype=np.float64)
    views = []
    for el in elevations_deg:
        for k in range(n_turntable):
            theta = 360.0 * k / n_turntable + float(rng.uniform(-2.0, 2.0)) + 22.5 * (el != elevations_deg[0])
            # the sensor stands at azimuth −90° (in front); turning the object by θ is the
            # sensor moving by −θ in the object frame
            az = np.radians(-90.0 - theta)
            e = np.radians(el)
            pos = target + distance_m * np.array([np.cos(e) * np.cos(az), np.cos(e) * np.sin(az), np.sin(e)])
            views.append({"turntable_deg": theta, "elevation_deg": float(el),
                          "pose": look_at_pose(pos, target).tolist()})
    return {
        "views": views, "intrinsics": K.tolist(), "width": int(width), "height": int(height),
        "noise_m": float(noise_m), "reference_distance_m": float(distance_m),
        "support_radius_m": float(support_radius_m or 2.0 * fit_radius_m),
        "outlier_fraction": float(outlier_fraction), "stray_fraction": float(stray_fraction),
        "stray_patches": int(stray_patches),
    }


def cameras_from_plan(plan: dict, width: int = 320, height: int = 240) -> list:
    """One camera per range-scan view, mounted with the range sensor (same pose), ``width``×``height`` px."""
    K = np.asarray(plan["intrinsics"], dtype=np.float64).copy()
    sx, sy = width / plan["width"], height / plan["height"]
    K[0] *= sx
    K[1] *= sy
    K[0, 2], K[1, 2] = (width - 1) / 2.0, (height - 1) / 2.0
    return [Camera(i, K, np.linalg.inv(np.asarray(v["pose"], dtype=np.float64)), int(width), int(height))
            for i, v in enumerate(plan["views"])]
