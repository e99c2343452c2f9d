"""The optional display surface in the .glb (extension 1.4, ``PHYSCAN_behavior.display``).

With a display surface the glTF scene's primitive is the display mesh (so any glTF viewer
shows the input's detail and look), and the multiresolution levels stay extension
accessors; without one, the file is exactly the 1.3 layout (docs/format.md).
"""
from __future__ import annotations

import numpy as np

from ..errors import ModelFileError
from ..geometry.display import DISPLAY_VERSION, DisplaySurface
from .fields import F32, PNG_SIGNATURE, U32

#: Extension version a file with a display surface is written as (older files keep theirs).
DISPLAY_EXTENSION_VERSION = "1.4"

ARRAY_BUFFER, ELEMENT_ARRAY_BUFFER = 34962, 34963
LINEAR, CLAMP_TO_EDGE = 9729, 33071

#: (attribute, dtype, width or None, glTF attribute) of the display arrays
_ARRAYS = [("vertices", F32, 3, "POSITION"), ("normals", F32, 3, "NORMAL"), ("face", U32, None, None),
           ("bary", F32, 3, None), ("vertex_colors", F32, 3, "COLOR_0"), ("uv", F32, 2, "TEXCOORD_0")]


def encode_display(model, chunk, scene: dict) -> tuple[dict, dict]:
    """Replace ``scene``'s drawn mesh by ``model.display``; return (scene, the ``display`` object).

    Images already in ``scene`` (the multiresolution atlas) keep their indices.
    """
    d = model.display
    attrs, ext = {}, {"version": DISPLAY_VERSION}
    for name, _, _, attribute in _ARRAYS:
        a = getattr(d, name)
        if a is None:
            continue
        if attribute is None:
            ext[name] = chunk.ref(a, flat=(name == "face"))
        else:
            attrs[attribute] = chunk.add_accessor(a, ARRAY_BUFFER, minmax=(attribute == "POSITION"))
            ext[name] = {"shape": list(a.shape), "accessor": attrs[attribute]}
    if d.uv is None or d.texture_png is None:
        attrs.pop("TEXCOORD_0", None)
    indices = chunk.add_accessor(d.faces, ELEMENT_ARRAY_BUFFER, flat=True)
    ext["faces"] = {"shape": list(d.faces.shape), "accessor": indices}
    out = {k: v for k, v in scene.items() if k in ("images",)}
    pbr = {"baseColorFactor": [1.0, 1.0, 1.0, 1.0], "metallicFactor": 0.0, "roughnessFactor": 0.8}
    if d.texture_png is not None:
        images = out.setdefault("images", [])
        images.append({"bufferView": chunk.add_view(d.texture_png), "mimeType": "image/png"})
        ext["texture_png"] = {"image": len(images) - 1}
        if "TEXCOORD_0" in attrs:
            out["samplers"] = [{"magFilter": LINEAR, "minFilter": LINEAR, "wrapS": CLAMP_TO_EDGE, "wrapT": CLAMP_TO_EDGE}]
            out["textures"] = [{"sampler": 0, "source": len(images) - 1}]
            pbr["baseColorTexture"] = {"index": 0, "texCoord": 0}
    out["materials"] = [{"name": f"{model.name}-material", "pbrMetallicRoughness": pbr}]
    out["meshes"] = [{"name": model.name, "primitives": [
        {"attributes": attrs, "indices": indices, "material": 0, "mode": 4}]}]
    return out, ext


def decode_display(ext: dict, rd) -> DisplaySurface:
    """The DisplaySurface of a schema-valid ``display`` object (``rd``: decode.BinReader)."""
    kw = {}
    for name, dtype, _, _ in _ARRAYS:
        if name in ext:
            kw[name] = rd.array(ext[name], f"display.{name}", dtype)
    kw["faces"] = rd.array(ext["faces"], "display.faces", U32)
    if "texture_png" in ext:
        i = ext["texture_png"]["image"]
        image = rd._item("images", i, "display.texture_png.image")
        if image.get("mimeType") != "image/png" or "bufferView" not in image:
            raise ModelFileError(rd.file, f"images[{i}]", image.get("mimeType"), "an embedded image/png in a bufferView")
        kw["texture_png"] = rd.view_bytes(image["bufferView"], f"images[{i}].bufferView")
    return DisplaySurface(**kw)


def check_display(file: str, d, mesh) -> None:
    """Check a DisplaySurface against the mesh: dtypes, shapes, ids, weights, appearance."""
    from .check import _finite, _ids, _range, _shape, check_array
    if not isinstance(d, DisplaySurface):
        raise ModelFileError(file, "display", type(d).__name__, "a physcan.geometry.display.DisplaySurface")
    v = check_array(file, "display.vertices", d.vertices, F32, 2)
    if v.shape[1] != 3 or len(v) < 3:
        raise ModelFileError(file, "display.vertices", f"shape {v.shape}", "(D, 3) with D ≥ 3")
    _finite(file, "display.vertices", v)
    f = check_array(file, "display.faces", d.faces, U32, 2)
    if f.shape[1] != 3 or len(f) == 0:
        raise ModelFileError(file, "display.faces", f"shape {f.shape}", "(T, 3) with T ≥ 1")
    _ids(file, "display.faces", f.ravel(), len(v), "display.vertices")
    n = check_array(file, "display.normals", d.normals, F32, 2)
    _shape(file, "display.normals", n, (len(v), 3), "one unit normal per display vertex")
    _finite(file, "display.normals", n)
    face = check_array(file, "display.face", d.face, U32, 1)
    _shape(file, "display.face", face, (len(v),), "one finest-level face per display vertex")
    F = len(mesh.level_faces[-1])
    if len(face) and int(face.max()) >= F:
        k = int(np.argmax(face >= F))
        raise ModelFileError(file, "display.face", f"face {int(face[k])} at index {k}",
                             f"ids < {F} (the finest level's face count)")
    b = check_array(file, "display.bary", d.bary, F32, 2)
    _shape(file, "display.bary", b, (len(v), 3), "three corner weights per display vertex")
    _range(file, "display.bary", b, 0.0, 1.0, hint="barycentric weights")
    off = np.abs(b.astype(np.float64).sum(axis=1) - 1.0)
    if len(off) and off.max() > 1e-5:
        k = int(np.argmax(off))
        raise ModelFileError(file, "display.bary", f"row {k} sums to {float(b[k].sum())!r}", "rows summing to 1 (±1e-5)")
    if d.vertex_colors is not None:
        c = check_array(file, "display.vertex_colors", d.vertex_colors, F32, 2)
        _shape(file, "display.vertex_colors", c, (len(v), 3), "one linear RGB per display vertex")
        _range(file, "display.vertex_colors", c, 0.0, 1.0)
    if d.uv is not None:
        uv = check_array(file, "display.uv", d.uv, F32, 2)
        _shape(file, "display.uv", uv, (len(v), 2), "one (u, v) per display vertex")
        _finite(file, "display.uv", uv)
    if d.texture_png is not None and (not isinstance(d.texture_png, bytes) or not d.texture_png.startswith(PNG_SIGNATURE)):
        raise ModelFileError(file, "display.texture_png", type(d.texture_png).__name__, "bytes of a PNG image")
