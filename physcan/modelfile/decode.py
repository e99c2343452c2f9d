"""glTF JSON + BIN chunk → BehaviorModel (the inverse of encode.py).

Every accessor is range-checked against its bufferView and the BIN chunk before it is
read, and its componentType and element count must agree with the field's dtype and
the shape recorded in the extension. Arrays are read by seeking in the open file, one
copy each.
"""
from __future__ import annotations

import math

import numpy as np

from ..contact_texture.model import ContactTexture
from ..deformation.model import GreensFunction
from ..errors import ModelFileError
from ..geometry.model import MultiresMesh
from ..sound.model import ModalModel
from .behavior import BehaviorModel
from .greens import decode_greens_U
from .fields import (ARRAY_FIELDS, COMPONENT_TYPE, DTYPE_OF_COMPONENT, F32, OPTIONAL_ARRAYS, SCALAR_FIELDS, U32,
                     WIDTH_OF_TYPE)

_CLASSES = {"deformation": GreensFunction, "contact_texture": ContactTexture, "sound": ModalModel}


class BinReader:
    """Reads accessors and bufferViews of one GLB open in binary file object ``f``."""

    def __init__(self, f, gltf: dict, bin_offset: int, bin_length: int, file: str):
        self.f, self.gltf, self.bin_offset, self.bin_length, self.file = f, gltf, bin_offset, bin_length, file

    def _item(self, kind: str, i, field: str) -> dict:
        items = self.gltf.get(kind, [])
        if not isinstance(i, int) or isinstance(i, bool) or not 0 <= i < len(items) or not isinstance(items[i], dict):
            raise ModelFileError(self.file, field, i, f"an index into {kind} (0 … {len(items) - 1})")
        return items[i]

    def view_bytes_range(self, v: int, field: str) -> tuple[int, int]:
        """(start within BIN, length) of bufferView ``v``, checked against the BIN chunk."""
        view = self._item("bufferViews", v, field)
        if view.get("buffer") != 0 or "uri" in self.gltf.get("buffers", [{}])[0]:
            raise ModelFileError(self.file, f"bufferViews[{v}].buffer", view.get("buffer"),
                                 "0, the GLB's embedded BIN chunk")
        start, length = view.get("byteOffset", 0), view.get("byteLength", -1)
        if not (isinstance(start, int) and isinstance(length, int)) or start < 0 or length < 0 \
                or start + length > self.bin_length:
            raise ModelFileError(self.file, f"bufferViews[{v}]", f"bytes {start} … {start + length}",
                                 f"within the BIN chunk's {self.bin_length} bytes (accessor out of range)")
        return start, length

    def view_bytes(self, v: int, field: str) -> bytes:
        start, length = self.view_bytes_range(v, field)
        self.f.seek(self.bin_offset + start)
        return self.f.read(length)

    def component_dtype(self, ref: dict):
        """The dtype of the accessor ``ref`` points to (None: no accessor or an unknown type)."""
        i = ref.get("accessor") if isinstance(ref, dict) else None
        items = self.gltf.get("accessors", [])
        if not isinstance(i, int) or isinstance(i, bool) or not 0 <= i < len(items) or not isinstance(items[i], dict):
            return None
        return DTYPE_OF_COMPONENT.get(items[i].get("componentType"))

    def array(self, ref: dict, field: str, dtype: np.dtype, normalized: bool = False) -> np.ndarray:
        """The array that extension reference ``ref`` (``{"accessor", "shape"}``) points to;
        ``normalized``: the accessor must be a normalized integer one (raw integers returned)."""
        shape = tuple(ref["shape"])
        size = math.prod(shape)
        if "accessor" not in ref:
            if size:
                raise ModelFileError(self.file, f"{field}.accessor", "missing", f"an accessor for shape {shape}")
            return np.zeros(shape, dtype)
        i = ref["accessor"]
        acc = self._item("accessors", i, f"{field}.accessor")
        where = f"accessors[{i}]"
        got = DTYPE_OF_COMPONENT.get(acc.get("componentType"))
        if got != dtype:
            raise ModelFileError(self.file, f"{where}.componentType", acc.get("componentType"),
                                 f"{COMPONENT_TYPE[dtype]} ({dtype}), the dtype of {field}")
        width, count = WIDTH_OF_TYPE.get(acc.get("type")), acc.get("count")
        if width is None or not isinstance(count, int) or count < 1:
            raise ModelFileError(self.file, where, f"type {acc.get('type')!r}, count {count!r}",
                                 "type SCALAR/VEC2/VEC3/VEC4 and count ≥ 1")
        if count * width != size or (width > 1 and (len(shape) != 2 or shape[1] != width)):
            raise ModelFileError(self.file, f"{field}.shape", list(shape),
                                 f"a shape matching accessor {i}: {count} × {acc.get('type')}")
        if acc.get("sparse") is not None or bool(acc.get("normalized")) != normalized:
            raise ModelFileError(self.file, where, "sparse or normalized" if not normalized else "not normalized",
                                 "a normalized dense accessor" if normalized else "a plain dense accessor")
        v = acc.get("bufferView")
        start, length = self.view_bytes_range(v, f"{where}.bufferView")
        stride = self._item("bufferViews", v, where).get("byteStride")
        if stride not in (None, width * dtype.itemsize):
            raise ModelFileError(self.file, f"bufferViews[{v}].byteStride", stride,
                                 f"absent or {width * dtype.itemsize} (tightly packed)")
        offset, nbytes = acc.get("byteOffset", 0), size * dtype.itemsize
        if not isinstance(offset, int) or offset < 0 or offset + nbytes > length:
            raise ModelFileError(self.file, f"{where}.byteOffset", offset,
                                 f"0 … {length - nbytes} so that {nbytes} bytes fit in bufferView {v} "
                                 "(accessor out of range)")
        out = np.empty(size, dtype.newbyteorder("<"))
        self.f.seek(self.bin_offset + start + offset)
        if self.f.readinto(memoryview(out).cast("B")) != nbytes:
            raise ModelFileError(self.file, where, "truncated data", f"{nbytes} bytes")
        return out.astype(dtype, copy=False).reshape(shape)


def _mesh(ext: dict, rd: BinReader) -> MultiresMesh:
    m = ext["mesh"]
    vertices = rd.array(m["vertices"], "mesh.vertices", F32)
    faces = tuple(rd.array(lv["faces"], f"mesh.levels[{l}].faces", U32) for l, lv in enumerate(m["levels"]))
    colors = rd.array(m["vertex_colors"], "mesh.vertex_colors", F32) if "vertex_colors" in m else None
    uv = rd.array(m["uv"], "mesh.uv", F32) if "uv" in m else None
    png = None
    if "texture_png" in m:
        i = m["texture_png"]["image"]
        image = rd._item("images", i, "mesh.texture_png.image")
        if image.get("mimeType") != "image/png" or "bufferView" not in image:
            raise ModelFileError(rd.file, f"images[{i}]", image.get("mimeType"),
                                 "an embedded image/png in a bufferView")
        png = rd.view_bytes(image["bufferView"], f"images[{i}].bufferView")
    for l, f in enumerate(faces):
        if f.ndim != 2 or f.shape[1] != 3:
            raise ModelFileError(rd.file, f"mesh.levels[{l}].faces.shape", list(f.shape), "[F, 3]")
    corner_uv = _corner_uv(m["render"], vertices, faces[-1], rd) if "render" in m else None
    mesh = MultiresMesh(vertices, faces, m["source"], colors, uv, png, corner_uv=corner_uv)
    for l, lv in enumerate(m["levels"]):
        if lv["vertex_count"] != mesh.level_vertex_counts[l]:
            raise ModelFileError(rd.file, f"mesh.levels[{l}].vertex_count", lv["vertex_count"],
                                 f"{mesh.level_vertex_counts[l]}, 1 + the largest vertex id in the level's faces")
    return mesh


def _corner_uv(r: dict, vertices: np.ndarray, finest: np.ndarray, rd: BinReader) -> np.ndarray:
    """Per-corner uv (F_L, 3, 2) from the split render primitive, checked against the levels."""
    to_mesh = rd.array(r["to_mesh_vertex"], "mesh.render.to_mesh_vertex", U32)
    rfaces = rd.array(r["faces"], "mesh.render.faces", U32)
    ruv = rd.array(r["uv"], "mesh.render.uv", F32)
    n = len(vertices)
    if to_mesh.ndim != 1 or len(to_mesh) < n or not np.array_equal(to_mesh[:n], np.arange(n)) \
            or int(to_mesh.max()) >= n:
        raise ModelFileError(rd.file, "mesh.render.to_mesh_vertex", f"shape {to_mesh.shape}",
                             f"render vertex i = mesh vertex i for i < {n}, then ids < {n}")
    if rfaces.shape != finest.shape or ruv.shape != (len(to_mesh), 2) or int(rfaces.max()) >= len(to_mesh) \
            or not np.array_equal(to_mesh[rfaces], finest):
        raise ModelFileError(rd.file, "mesh.render.faces", f"shape {rfaces.shape}",
                             "the finest level's triangles on split vertices (to_mesh_vertex[faces] = level faces)")
    return ruv[rfaces]


def _part(behavior: str, obj: dict, rd: BinReader):
    kw = {name: kind(obj[name]) for name, kind in SCALAR_FIELDS[behavior]}
    for name, dtype, _ in ARRAY_FIELDS[behavior]:
        if behavior == "deformation" and name == "U":    # plain (1.0/1.1) or compact (1.2)
            kw[name] = decode_greens_U(obj[name], rd)
        elif name in obj or name not in OPTIONAL_ARRAYS.get(behavior, ()):
            kw[name] = rd.array(obj[name], f"{behavior}.{name}", dtype)
    return _CLASSES[behavior](diagnostics=obj["diagnostics"], **kw)


def decode_model(ext: dict, rd: BinReader) -> BehaviorModel:
    """Build the BehaviorModel from a schema-valid extension object."""
    parts = {b: _part(b, ext[b], rd) for b in ARRAY_FIELDS if b in ext}
    if "display" in ext:
        from .display import decode_display
        parts["display"] = decode_display(ext["display"], rd)
    return BehaviorModel(name=ext["name"], mesh=_mesh(ext, rd), provenance=ext["provenance"], **parts)
