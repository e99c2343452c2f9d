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


#: Properties of a range-scan PLY: name → (PLY type written, numpy dtype read).
SCAN_PROPERTIES = (("x", "double"), ("y", "double"), ("z", "double"),
                   ("confidence", "double"), ("row", "int"), ("col", "int"))
_PLY_TYPES = {"char": "i1", "int8": "i1", "uchar": "u1", "uint8": "u1", "short": "i2", "int16": "i2",
              "ushort": "u2", "uint16": "u2", "int": "i4", "int32": "i4", "uint": "u4", "uint32": "u4",
              "float": "f4", "float32": "f4", "double": "f8", "float64": "f8"}


def encode_scan_ply(points: np.ndarray, confidence: np.ndarray, pixels: np.ndarray) -> bytes:
    """One range scan as a point-cloud PLY (no faces), binary little-endian.

    points (N, 3) float64 m in the sensor frame, confidence (N,) in [0, 1], pixels (N, 2)
    int (row, col) in the range image → bytes with ``double x y z confidence`` and
    ``int row col`` (positions and confidences round-trip bit-exactly).
    """
    p = np.asarray(points, dtype=np.float64)
    rec = np.empty(len(p), dtype=[("xyz", "<f8", (3,)), ("confidence", "<f8"), ("rc", "<i4", (2,))])
    rec["xyz"] = p
    rec["confidence"] = np.asarray(confidence, dtype=np.float64)
    rec["rc"] = np.asarray(pixels, dtype=np.int64)
    header = ["ply", "format binary_little_endian 1.0", f"element vertex {len(p)}"]
    header += [f"property {t} {n}" for n, t in SCAN_PROPERTIES] + ["end_header"]
    return ("\n".join(header) + "\n").encode("ascii") + rec.tobytes()


def decode_scan_ply(data: bytes, name: str) -> dict:
    """A range-scan PLY (a point cloud; faces, if any, are ignored) → ``points`` (N, 3)
    float64 m, ``confidence`` (N,) float64 (1 when absent), ``pixels`` (N, 2) int32 (row, col).

    Accepts ASCII, binary little- and big-endian, any numeric property types, extra
    properties. Raises BundleError naming ``name`` on a broken header, missing x/y/z/row/col,
    no points, truncated data, or non-finite values.
    """
    end = data.find(b"end_header")
    if not data.startswith(b"ply") or end < 0:
        raise BundleError(name, "(header)", data[:12], "a PLY file ('ply' … 'end_header')")
    nl = data.find(b"\n", end)
    body = data[nl + 1:] if nl >= 0 else b""
    lines = data[:end].decode("ascii", "replace").splitlines()
    fmt, elements, current = None, [], None
    for line in lines[1:]:
        w = line.split()
        if not w or w[0] in ("comment", "obj_info"):
            continue
        if w[0] == "format" and len(w) >= 2:
            fmt = w[1]
        elif w[0] == "element" and len(w) == 3 and w[2].isdigit():
            current = (w[1], int(w[2]), [])
            elements.append(current)
        elif w[0] == "property" and current is not None:
            if w[1] == "list":
                current[2].append((w[-1], None))
            elif len(w) == 3 and w[1] in _PLY_TYPES:
                current[2].append((w[2], _PLY_TYPES[w[1]]))
            else:
                raise BundleError(name, "(header)", line, "'property <numeric type> <name>'")
    if fmt not in ("ascii", "binary_little_endian", "binary_big_endian"):
        raise BundleError(name, "(header) format", fmt, "ascii | binary_little_endian | binary_big_endian")
    if not elements or elements[0][0] != "vertex":
        raise BundleError(name, "(header)", [e[0] for e in elements], "a first element 'vertex'")
    _, count, props = elements[0]
    names = [p[0] for p in props]
    missing = [k for k in ("x", "y", "z", "row", "col") if k not in names]
    if missing:
        raise BundleError(name, "element vertex", f"properties {names}",
                          "x, y, z (m, sensor frame), row, col (range image pixel), optional confidence")
    if any(t is None for _, t in props):
        raise BundleError(name, "element vertex", "a list property", "scalar properties only")
    if count == 0:
        raise BundleError(name, "element vertex", 0, "at least one point",
                          "a range scan with no points carries no measurement; leave it out")
    if fmt == "ascii":
        rows = body.decode("ascii", "replace").split("\n")[:count]
        try:
            table = np.array([[float(x) for x in r.split()[: len(props)]] for r in rows], dtype=np.float64)
        except ValueError as exc:
            raise BundleError(name, "element vertex", str(exc), "numbers") from None
        if table.shape != (count, len(props)):
            raise BundleError(name, "element vertex", f"{len(table)} complete rows", f"{count} rows")
        col = {n: table[:, k] for k, n in enumerate(names)}
    else:
        order = "<" if fmt == "binary_little_endian" else ">"
        dt = np.dtype([(n, order + t) for n, t in props])
        if len(body) < count * dt.itemsize:
            raise BundleError(name, "element vertex", f"{len(body)} bytes of data",
                              f"{count * dt.itemsize} bytes ({count} points × {dt.itemsize})", "the file is truncated")
        rec = np.frombuffer(body, dtype=dt, count=count)
        col = {n: rec[n] for n in names}
    points = np.stack([np.asarray(col[k], dtype=np.float64) for k in "xyz"], axis=1)
    conf = np.asarray(col["confidence"], dtype=np.float64) if "confidence" in col else np.ones(count)
    for field, a in (("x, y, z", points), ("confidence", conf)):
        bad = ~np.isfinite(a)
        if bad.any():
            row = int(np.flatnonzero(bad.reshape(count, -1).any(1))[0])
            raise BundleError(name, f"vertex {row}, {field}", a[row].tolist(), "finite numbers")
    pix = np.stack([np.asarray(col["row"]), np.asarray(col["col"])], axis=1)
    if not np.all(pix == np.round(pix)):
        raise BundleError(name, "element vertex, row/col", "non-integer pixels", "integer pixel indices")
    return {"points": points, "confidence": conf, "pixels": pix.astype(np.int32)}
