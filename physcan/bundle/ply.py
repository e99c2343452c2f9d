"""Level meshes as PLY files.

Written as binary little-endian PLY with ``double`` x, y, z (so float64 positions round
trip bit-exactly), optional ``uchar`` red, green, blue on the finest level, and faces as
``list uchar int vertex_indices``; the header holds no comment or timestamp. Read with
trimesh, which also accepts ASCII or big-endian PLY and ``float`` coordinates.
"""
from __future__ import annotations

import io

import numpy as np

from physcan.errors import BundleError


def encode_ply(vertices: np.ndarray, faces: np.ndarray, colors: np.ndarray | None = None) -> bytes:
    """vertices (V, 3) float64 m, faces (F, 3) int, colors (V, 3) float in [0, 1] or None
    (quantized to uchar as round(255·c)) → PLY bytes."""
    v = np.ascontiguousarray(vertices, dtype="<f8")
    f = np.asarray(faces, dtype=np.int64)
    header = ["ply", "format binary_little_endian 1.0", f"element vertex {len(v)}",
              "property double x", "property double y", "property double z"]
    fields = [("xyz", "<f8", (3,))]
    if colors is not None:
        header += ["property uchar red", "property uchar green", "property uchar blue"]
        fields.append(("rgb", "u1", (3,)))
    header += [f"element face {len(f)}", "property list uchar int vertex_indices", "end_header"]
    vert = np.empty(len(v), dtype=fields)
    vert["xyz"] = v
    if colors is not None:
        vert["rgb"] = np.clip(np.round(np.asarray(colors, dtype=np.float64) * 255.0), 0, 255)
    face = np.empty(len(f), dtype=[("n", "u1"), ("idx", "<i4", (3,))])
    face["n"] = 3
    face["idx"] = f
    return ("\n".join(header) + "\n").encode("ascii") + vert.tobytes() + face.tobytes()


def decode_ply(data: bytes, name: str) -> tuple[np.ndarray, np.ndarray, np.ndarray | None]:
    """PLY bytes → vertices (V, 3) float64, faces (F, 3) int64, colors (V, 3) float64
    in [0, 1] (uchar / 255) or None. Raises BundleError naming ``name``."""
    import trimesh  # imported here: trimesh is slow to import and only PLY needs it

    try:
        mesh = trimesh.load(io.BytesIO(data), file_type="ply", process=False,
                            maintain_order=True)
    except Exception as exc:  # trimesh raises many types on a broken file
        raise BundleError(name, "(file)", f"{type(exc).__name__}: {exc}",
                          "a PLY triangle mesh") from None
    if not isinstance(mesh, trimesh.Trimesh):
        raise BundleError(name, "element face", type(mesh).__name__, "a PLY triangle mesh",
                          "a level file must have faces; point clouds go in range_scans")
    vertices = np.asarray(mesh.vertices, dtype=np.float64)
    faces = np.asarray(mesh.faces, dtype=np.int64).reshape(-1, 3)
    colors = None
    if getattr(mesh.visual, "kind", None) == "vertex":
        rgba = np.asarray(mesh.visual.vertex_colors)
        colors = rgba[:, :3].astype(np.float64) / 255.0
    return vertices, faces, colors
