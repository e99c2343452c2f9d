"""Readers of a bundle's raw geometry measurements: range scans (PLY) and colour images (PNG).

Both take the open :class:`~physcan.bundle.source.BundleSource` (or anything with
``read(name, referenced_by) -> bytes``) and the checked manifest, and return plain
arrays, validated once here with clear :class:`~physcan.errors.BundleError` s:

- a range scan is a point-cloud PLY (``x y z`` in the scanner frame, m; ``row col``, the
  range-image pixel; optional ``confidence``) with at least one finite point; its
  ``pose`` (scanner → world) must be a rigid 4×4 transform; the image size, pinhole
  intrinsics and noise come from ``instruments.range_scanner`` (``width``, ``height``,
  ``intrinsics``, optional ``noise_m`` and ``reference_distance_m``);
- an image is a PNG whose camera id is in ``instruments.cameras`` and whose size equals
  that camera's ``width`` × ``height``; the camera's extrinsics must be rigid and its
  principal point inside the image.
"""
from __future__ import annotations

import io

import numpy as np

from physcan.bundle import layout
from physcan.bundle.ply import decode_scan_ply
from physcan.bundle.compact import decode_compact_scan
from physcan.errors import BundleError

#: |RᵀR − I| allowed in a pose or extrinsics (float text round-off of a rotation).
RIGID_TOL = 1e-5
#: Default range noise σ at the reference distance when the scanner does not say (m).
DEFAULT_NOISE_M, DEFAULT_REFERENCE_M = 0.0025, 0.8


def check_rigid(T, file: str, field: str) -> np.ndarray:
    """A finite 4×4 rigid transform (orthonormal rotation, det +1, last row 0 0 0 1) or BundleError."""
    T = np.asarray(T, dtype=np.float64)
    if T.shape != (4, 4) or not np.all(np.isfinite(T)):
        raise BundleError(file, field, f"shape {T.shape}", "a finite 4×4 matrix")
    R = T[:3, :3]
    err = float(np.abs(R.T @ R - np.eye(3)).max())
    if not np.allclose(T[3], [0, 0, 0, 1], atol=1e-9) or err > RIGID_TOL or np.linalg.det(R) < 0:
        raise BundleError(file, field, T.tolist(),
                          f"a rigid transform: rotation with |RᵀR − I| ≤ {RIGID_TOL} and det +1, "
                          "translation in m, last row [0, 0, 0, 1]",
                          f"|RᵀR − I| = {err:.2g}, det R = {np.linalg.det(R):.3g}")
    return T


def _check_pinhole(K, width, height, file, field) -> np.ndarray:
    K = np.asarray(K, dtype=np.float64)
    if K.shape != (3, 3) or not np.all(np.isfinite(K)) or not (K[0, 0] > 0 and K[1, 1] > 0) \
            or not np.allclose(K[2], [0, 0, 1]) or K[1, 0] != 0:
        raise BundleError(file, field, np.asarray(K).tolist(),
                          "[[fx, s, cx], [0, fy, cy], [0, 0, 1]] with fx, fy > 0 (pixels)")
    if not (0 <= K[0, 2] <= width - 1 and 0 <= K[1, 2] <= height - 1):
        raise BundleError(file, field, [K[0, 2], K[1, 2]],
                          f"a principal point inside the {width}×{height} image",
                          "the calibration does not match the image size")
    return K


def scanner_calibration(manifest: dict) -> dict:
    """``instruments.range_scanner`` checked: width, height (px), intrinsics K (3, 3),
    noise_m and reference_distance_m (m, > 0)."""
    where = "$.instruments.range_scanner"
    rs = manifest["instruments"].get("range_scanner")
    if not isinstance(rs, dict):
        raise BundleError(layout.MANIFEST, where, rs,
                          "an object with width, height, intrinsics (needed by geometry.range_scans)")
    out = {}
    for key in ("width", "height"):
        v = rs.get(key)
        if not isinstance(v, int) or isinstance(v, bool) or v < 1:
            raise BundleError(layout.MANIFEST, f"{where}.{key}", v, "an integer ≥ 1 (pixels)")
        out[key] = v
    out["intrinsics"] = _check_pinhole(rs.get("intrinsics", []), out["width"], out["height"],
                                       layout.MANIFEST, f"{where}.intrinsics")
    for key, default in (("noise_m", DEFAULT_NOISE_M), ("reference_distance_m", DEFAULT_REFERENCE_M)):
        v = rs.get(key, default)
        if not isinstance(v, (int, float)) or isinstance(v, bool) or not np.isfinite(v) or v <= 0:
            raise BundleError(layout.MANIFEST, f"{where}.{key}", v, "a finite number > 0 (m)")
        out[key] = float(v)
    return out


def read_range_scans(src, manifest: dict) -> list:
    """Decode and check every ``geometry.range_scans`` entry.

    Returns
    -------
    list of dict with ``file``, ``points`` (N, 3) float64 m (scanner frame), ``confidence``
    (N,), ``pixels`` (N, 2) int32 (row, col), ``pose`` (4, 4) scanner → world, and the
    scanner's ``intrinsics``, ``image_shape`` (height, width), ``noise_m``, ``reference_distance_m``.
    """
    entries = manifest["geometry"].get("range_scans", [])
    if not entries:
        return []
    cal = scanner_calibration(manifest)
    h, w = cal["height"], cal["width"]
    out = []
    for i, e in enumerate(entries):
        field = f"$.geometry.range_scans[{i}]"
        pose = check_rigid(e["pose"], layout.MANIFEST, f"{field}.pose")
        data = src.read(e["file"], f"bundle.json: {field}.file")
        scan = decode_compact_scan(data, e["file"]) if e["file"].endswith(".pcz") else decode_scan_ply(data, e["file"])
        px = scan["pixels"]
        bad = (px[:, 0] < 0) | (px[:, 0] >= h) | (px[:, 1] < 0) | (px[:, 1] >= w)
        if bad.any():
            k = int(np.flatnonzero(bad)[0])
            raise BundleError(e["file"], f"vertex {k}, row/col", px[k].tolist(),
                              f"a pixel of the {h}×{w} range image ($.instruments.range_scanner)")
        if np.any(np.unique(px[:, 0] * w + px[:, 1], return_counts=True)[1] > 1):
            raise BundleError(e["file"], "row/col", "a pixel used twice", "one point per range-image pixel")
        out.append({"file": e["file"], **scan, "pose": pose, "intrinsics": cal["intrinsics"],
                    "image_shape": (h, w), "noise_m": cal["noise_m"],
                    "reference_distance_m": cal["reference_distance_m"]})
    return out


def read_images(src, manifest: dict) -> list:
    """Decode and check every ``geometry.images`` entry.

    Returns
    -------
    list of dict with ``file``, ``camera`` (id), ``rgb`` (H, W, 3) uint8 sRGB and the
    camera's ``intrinsics`` (3, 3), ``extrinsics`` (4, 4) world → camera, ``width``, ``height``.
    """
    from PIL import Image  # only images need Pillow

    cameras = {}
    for k, c in enumerate(manifest["instruments"].get("cameras", [])):
        field = f"$.instruments.cameras[{k}]"
        check_rigid(c["extrinsics"], layout.MANIFEST, f"{field}.extrinsics")
        _check_pinhole(c["intrinsics"], c["width"], c["height"], layout.MANIFEST, f"{field}.intrinsics")
        cameras[c["id"]] = c
    out = []
    for i, e in enumerate(manifest["geometry"].get("images", [])):
        field = f"$.geometry.images[{i}]"
        data = src.read(e["file"], f"bundle.json: {field}.file")
        if e["camera"] not in cameras:
            raise BundleError(layout.MANIFEST, f"{field}.camera", e["camera"],
                              f"a camera id in $.instruments.cameras {sorted(cameras)}")
        c = cameras[e["camera"]]
        try:
            im = Image.open(io.BytesIO(data))
            if im.format != "PNG":
                raise ValueError(f"format {im.format}")
            rgb = np.asarray(im.convert("RGB"), dtype=np.uint8)
        except Exception as exc:  # Pillow raises many types on a broken file
            raise BundleError(e["file"], "(file)", f"{type(exc).__name__}: {exc}", "a PNG image") from None
        if rgb.shape[:2] != (c["height"], c["width"]):
            raise BundleError(e["file"], "(image size)", f"{rgb.shape[1]}×{rgb.shape[0]} px",
                              f"{c['width']}×{c['height']} px, the size camera {e['camera']} is calibrated for",
                              "the calibration does not match the image size")
        out.append({"file": e["file"], "camera": e["camera"], "rgb": rgb,
                    "intrinsics": np.asarray(c["intrinsics"], dtype=np.float64),
                    "extrinsics": np.asarray(c["extrinsics"], dtype=np.float64),
                    "width": c["width"], "height": c["height"]})
    return out
