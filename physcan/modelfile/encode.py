"""BehaviorModel → glTF JSON + binary blobs (the layout of docs/format.md).

The glTF scene is ordinary — one node, one mesh with the finest level's triangles,
POSITION/NORMAL (and COLOR_0, TEXCOORD_0 with an embedded PNG), a PBR material — so
any viewer shows the object. The behavior sits in the root extension
``PHYSCAN_behavior``, whose arrays are accessors in the same BIN chunk. Every array
reference is ``{"accessor": i, "shape": [...]}``; an empty array has no accessor
(glTF accessors need count ≥ 1) and is ``{"shape": [..., 0, ...]}``.
"""
from __future__ import annotations

import numpy as np

from .fields import ARRAY_FIELDS, COMPONENT_TYPE, EXTENSION, RESIDUAL_VERSION, SCALAR_FIELDS, TYPE_OF_WIDTH, VERSION
from .glb import align4
from .greens import NEAR_RADIUS_EDGES, encode_greens_U
from .metadata import to_json

ARRAY_BUFFER, ELEMENT_ARRAY_BUFFER = 34962, 34963
LINEAR, CLAMP_TO_EDGE = 9729, 33071
#: Node rotation (x, y, z, w): −90° about x, so physcan's z-up frame shows upright in
#: glTF's y-up world; the mesh and every extension array stay in the z-up frame.
Z_UP_TO_Y_UP = [-(0.5**0.5), 0.0, 0.0, 0.5**0.5]


class BinaryChunk:
    """Collects bufferViews, accessors and the blobs that back them (4-byte aligned)."""

    def __init__(self):
        self.views, self.accessors, self.blobs, self.length = [], [], [], 0

    def add_view(self, data, target: int | None = None) -> int:
        nbytes = data.nbytes if isinstance(data, np.ndarray) else len(data)
        view = {"buffer": 0, "byteOffset": self.length, "byteLength": nbytes}
        if target is not None:
            view["target"] = target
        self.blobs.append((self.length, data))
        self.views.append(view)
        self.length = align4(self.length + nbytes)
        return len(self.views) - 1

    def add_accessor(self, a: np.ndarray, target: int | None = None, flat: bool = False,
                     minmax: bool = False, normalized: bool = False) -> int:
        """Add ``a`` (non-empty) as one accessor; ``flat`` forces SCALAR (indices);
        ``normalized`` marks integers read as q / max (``greens.py``'s int8 U)."""
        a = np.ascontiguousarray(a)
        width = a.shape[1] if (a.ndim == 2 and a.shape[1] in TYPE_OF_WIDTH and not flat) else 1
        acc = {"bufferView": self.add_view(a, target), "componentType": COMPONENT_TYPE[a.dtype],
               "count": a.size // width, "type": TYPE_OF_WIDTH[width]}
        if normalized:
            acc["normalized"] = True
        if minmax:
            flat2 = a.reshape(-1, width)
            acc["min"] = [float(x) for x in flat2.min(axis=0)]
            acc["max"] = [float(x) for x in flat2.max(axis=0)]
        self.accessors.append(acc)
        return len(self.accessors) - 1

    def ref(self, a: np.ndarray, **kw) -> dict:
        """The extension's reference to array ``a``: accessor index and shape."""
        out = {"shape": [int(s) for s in a.shape]}
        if a.size:
            out["accessor"] = self.add_accessor(a, **kw)
        return out


def _unit_normals(mesh) -> np.ndarray:
    """float32 unit normals of the finest level (+z where a vertex has no triangle)."""
    n = np.zeros((len(mesh.vertices), 3))
    vn = mesh.vertex_normals(-1)
    n[: len(vn)] = vn
    bad = np.linalg.norm(n, axis=1) < 0.5
    n[bad] = (0.0, 0.0, 1.0)
    return n.astype(np.float32)


def _scene(model, chunk: BinaryChunk) -> tuple[dict, dict]:
    """Build the visible glTF scene; return (glTF fields, the extension's ``mesh`` object).

    With ``corner_uv`` the render primitive has split vertices (one per distinct vertex and
    corner uv, mesh vertex i first at render index i, seam copies after) carrying
    TEXCOORD_0; the extension keeps the nested levels on the unsplit vertices and the map
    ``render.to_mesh_vertex``.
    """
    mesh = model.mesh
    if mesh.corner_uv is not None:
        return _split_scene(model, chunk)
    attrs = {"POSITION": chunk.add_accessor(mesh.vertices, ARRAY_BUFFER, minmax=True),
             "NORMAL": chunk.add_accessor(_unit_normals(mesh), ARRAY_BUFFER)}
    ext = {"source": mesh.source, "vertices": {"shape": list(mesh.vertices.shape), "accessor": attrs["POSITION"]}}
    if mesh.vertex_colors is not None:
        attrs["COLOR_0"] = chunk.add_accessor(mesh.vertex_colors, ARRAY_BUFFER)
        ext["vertex_colors"] = {"shape": list(mesh.vertex_colors.shape), "accessor": attrs["COLOR_0"]}
    textured = mesh.uv is not None and mesh.texture_png is not None
    if mesh.uv is not None:
        ext["uv"] = chunk.ref(mesh.uv, target=ARRAY_BUFFER if textured else None)
        if textured:
            attrs["TEXCOORD_0"] = ext["uv"]["accessor"]
    finest = mesh.level_faces[-1]
    indices = chunk.add_accessor(finest, ELEMENT_ARRAY_BUFFER, flat=True)
    levels = []
    for l, faces in enumerate(mesh.level_faces):
        ref = ({"shape": list(faces.shape), "accessor": indices} if l == mesh.levels - 1
               else chunk.ref(faces, flat=True))
        levels.append({"faces": ref, "vertex_count": int(mesh.level_vertex_counts[l])})
    ext["levels"] = levels
    return _material_and_mesh(model, chunk, attrs, indices, ext, textured), ext


def _split_scene(model, chunk: BinaryChunk) -> tuple[dict, dict]:
    from ..geometry.texture_map import split_corners_nested

    mesh = model.mesh
    rv, rf, ruv, src = split_corners_nested(mesh.vertices, mesh.level_faces[-1], mesh.corner_uv)
    attrs = {"POSITION": chunk.add_accessor(rv.astype(np.float32), ARRAY_BUFFER, minmax=True),
             "NORMAL": chunk.add_accessor(_unit_normals(mesh)[src], ARRAY_BUFFER)}
    ext = {"source": mesh.source, "vertices": chunk.ref(mesh.vertices)}
    textured = mesh.texture_png is not None
    if mesh.vertex_colors is not None:
        if not textured:  # glTF multiplies COLOR_0 into the base colour texture
            attrs["COLOR_0"] = chunk.add_accessor(mesh.vertex_colors[src], ARRAY_BUFFER)
        ext["vertex_colors"] = chunk.ref(mesh.vertex_colors)
    if mesh.uv is not None:
        ext["uv"] = chunk.ref(mesh.uv)
    attrs["TEXCOORD_0"] = chunk.add_accessor(ruv, ARRAY_BUFFER)
    indices = chunk.add_accessor(rf.astype(np.uint32), ELEMENT_ARRAY_BUFFER, flat=True)
    ext["levels"] = [{"faces": chunk.ref(f, flat=True), "vertex_count": int(mesh.level_vertex_counts[l])}
                     for l, f in enumerate(mesh.level_faces)]
    ext["render"] = {"faces": {"shape": [len(rf), 3], "accessor": indices},
                     "uv": {"shape": [len(ruv), 2], "accessor": attrs["TEXCOORD_0"]},
                     "to_mesh_vertex": chunk.ref(src.astype(np.uint32))}
    return _material_and_mesh(model, chunk, attrs, indices, ext, textured), ext


def _material_and_mesh(model, chunk, attrs, indices, ext, textured) -> dict:
    mesh = model.mesh
    pbr = {"baseColorFactor": [1.0, 1.0, 1.0, 1.0], "metallicFactor": 0.0, "roughnessFactor": 0.8}
    out = {}
    if mesh.texture_png is not None:
        out["images"] = [{"bufferView": chunk.add_view(mesh.texture_png), "mimeType": "image/png"}]
        ext["texture_png"] = {"image": 0}
    if textured:
        out["samplers"] = [{"magFilter": LINEAR, "minFilter": LINEAR, "wrapS": CLAMP_TO_EDGE, "wrapT": CLAMP_TO_EDGE}]
        out["textures"] = [{"sampler": 0, "source": 0}]
        pbr["baseColorTexture"] = {"index": 0, "texCoord": 0}
    out["materials"] = [{"name": f"{model.name}-material", "pbrMetallicRoughness": pbr}]
    out["meshes"] = [{"name": model.name, "primitives": [
        {"attributes": attrs, "indices": indices, "material": 0, "mode": 4}]}]
    return out


def _near_geometry(model) -> tuple[np.ndarray, float]:
    """(free-vertex positions (n, 3) m, near radius m) of the deformation's level, for the
    int8-near-refined U (``greens.NEAR_RADIUS_EDGES`` mean edges)."""
    g, mesh = model.deformation, model.mesh
    v, f = mesh.level(g.level)
    v = np.asarray(v, dtype=np.float64)
    edge = float(np.linalg.norm(v[f[:, 0]] - v[f[:, 1]], axis=1).mean()) if len(f) else 0.0
    return v[np.asarray(g.free_ids, dtype=np.int64)], NEAR_RADIUS_EDGES * edge


def _behavior(obj, behavior: str, chunk: BinaryChunk, file: str, u_encoding: str = "float32",
              near=None) -> dict:
    out = {}
    for name, kind in SCALAR_FIELDS[behavior]:
        out[name] = kind(getattr(obj, name))
    for name, _, _ in ARRAY_FIELDS[behavior]:
        if behavior == "deformation" and name == "U":   # compact: no zero columns (greens.py)
            out[name] = encode_greens_U(obj.U, chunk, u_encoding, near)
        elif getattr(obj, name) is not None:         # an optional array left out (fields.OPTIONAL_ARRAYS)
            out[name] = chunk.ref(getattr(obj, name))
    out["diagnostics"] = to_json(obj.diagnostics, file, f"{behavior}.diagnostics")
    return out


def encode_model(model, file: str, generator: str, u_encoding: str = "float32") -> tuple[dict, list, int]:
    """Lay out a checked BehaviorModel (``u_encoding``: how U is stored, ``greens.ENCODINGS``).

    Returns
    -------
    gltf : dict, the glTF JSON
    blobs : list of (offset, bytes | ndarray) for the BIN chunk
    bin_length : int, the BIN chunk length (multiple of 4)
    """
    chunk = BinaryChunk()
    scene, mesh_ext = _scene(model, chunk)
    ext = {"version": VERSION, "name": model.name, "mesh": mesh_ext}
    for behavior in ARRAY_FIELDS:
        part = getattr(model, behavior)
        if part is not None:
            near = _near_geometry(model) if behavior == "deformation" and u_encoding == "int8-near-refined" else None
            ext[behavior] = _behavior(part, behavior, chunk, file, u_encoding, near)
    if getattr(model, "display", None) is not None:   # 1.4: the display mesh is the drawn primitive
        from .display import DISPLAY_EXTENSION_VERSION, encode_display
        scene, ext["display"] = encode_display(model, chunk, scene)
        ext["version"] = DISPLAY_EXTENSION_VERSION
    if getattr(model.sound, "residual_envelopes", None) is not None:   # 1.5: the sound residual
        ext["version"] = RESIDUAL_VERSION
    ext["provenance"] = to_json(model.provenance, file, "provenance")
    gltf = {
        "asset": {"version": "2.0", "generator": generator},
        "extensionsUsed": [EXTENSION],
        "scene": 0,
        "scenes": [{"name": model.name, "nodes": [0]}],
        "nodes": [{"name": model.name, "mesh": 0, "rotation": Z_UP_TO_Y_UP}],
        **scene,
        "buffers": [{"byteLength": chunk.length}],
        "bufferViews": chunk.views,
        "accessors": chunk.accessors,
        "extensions": {EXTENSION: ext},
    }
    return gltf, chunk.blobs, chunk.length
