"""A user mesh's look, read with trimesh and kept on the display surface (issue 17, item 5).

What is kept: a base-colour texture with its uv (OBJ + MTL + image, glTF/GLB
``baseColorTexture``), per-vertex colours (PLY, OFF, glTF ``COLOR_0``), or a material's
uniform base colour. Where the input has more than ``display.MAX_TRIANGLES`` triangles it
is decimated (quadric edge collapse, fast-simplification) and its look baked per vertex:
each kept vertex takes the colour of its closest point on the input (the texture sampled
there, or the corner colours interpolated). Colours are stored linear (glTF ``COLOR_0``);
the texture stays sRGB (glTF ``baseColorTexture``).
"""
from __future__ import annotations

import io
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .display import MAX_TRIANGLES, DisplaySurface, bind_display_surface, closest_points_on_surface


@dataclass(frozen=True, eq=False)
class Appearance:
    """A mesh as read, with its look (file units; trimesh's uv convention, v up).

    vertices (V, 3) float64; faces (F, 3) int64; colors (V, 3) float64 linear RGB or None;
    uv (V, 2) float64 or None with image (H, W, 3) uint8 sRGB or None.
    """

    vertices: np.ndarray
    faces: np.ndarray
    colors: np.ndarray | None = None
    uv: np.ndarray | None = None
    image: np.ndarray | None = None


def srgb_to_linear(c: np.ndarray) -> np.ndarray:
    """sRGB in [0, 1] → linear RGB (IEC 61966-2-1), as glTF's COLOR_0 wants."""
    c = np.asarray(c, dtype=np.float64)
    return np.where(c <= 0.04045, c / 12.92, ((c + 0.055) / 1.055) ** 2.4)


def _geometries(loaded):
    import trimesh
    if isinstance(loaded, trimesh.Scene):
        return [g for g in loaded.dump() if isinstance(g, trimesh.Trimesh) and len(g.faces)]
    return [loaded] if isinstance(loaded, trimesh.Trimesh) and len(loaded.faces) else []


def _texture_image(material) -> np.ndarray | None:
    image = getattr(material, "baseColorTexture", None) or getattr(material, "image", None)
    if image is None:
        return None
    return np.asarray(image.convert("RGB"), dtype=np.uint8)


def _uniform_color(material) -> np.ndarray | None:
    c = getattr(material, "baseColorFactor", None)
    if c is None:
        c = getattr(material, "main_color", None)
    if c is None:
        return None
    c = np.asarray(c, dtype=np.float64)[:3]
    return srgb_to_linear(c / 255.0 if c.max() > 1.0 else c)


def read_appearance(path) -> Appearance:
    """The mesh at ``path`` with its look, unprocessed (vertices split at uv seams as stored).

    A scene is flattened with its transforms; its look is kept where it has one geometry
    (several textured parts are baked to vertex colours through trimesh's ``to_color``).

    Raises
    ------
    ValueError
        If the file cannot be read or holds no triangles.
    """
    import trimesh

    p = Path(path)
    try:
        loaded = trimesh.load(p, process=False)
    except Exception as err:       # trimesh raises many types for broken files
        raise ValueError(f"{p}: cannot be read as a mesh ({type(err).__name__}: {err})") from None
    geoms = _geometries(loaded)
    if not geoms:
        raise ValueError(f"{p}: no triangles to display")
    if len(geoms) > 1:
        for g in geoms:
            if g.visual.kind == "texture":
                g.visual = g.visual.to_color()
        geoms = [trimesh.util.concatenate(geoms)]
    m = geoms[0]
    v, f = np.asarray(m.vertices, np.float64), np.asarray(m.faces, np.int64)
    visual = m.visual
    if visual.kind == "texture" and getattr(visual, "uv", None) is not None and len(visual.uv) == len(v):
        image = _texture_image(visual.material)
        if image is not None:
            return Appearance(v, f, uv=np.asarray(visual.uv, np.float64)[:, :2], image=image)
        c = _uniform_color(visual.material)
        return Appearance(v, f, colors=None if c is None else np.tile(c, (len(v), 1)))
    if visual.kind in ("vertex", "face"):
        rgb = np.asarray(visual.vertex_colors, np.float64)[:, :3] / 255.0
        return Appearance(v, f, colors=srgb_to_linear(rgb))
    if visual.kind == "texture":
        c = _uniform_color(visual.material)
        return Appearance(v, f, colors=None if c is None else np.tile(c, (len(v), 1)))
    return Appearance(v, f)


def sample_texture(image: np.ndarray, uv: np.ndarray) -> np.ndarray:
    """Linear RGB (P, 3) of an sRGB image (H, W, 3) uint8 at uv (P, 2) (v up, wrapped), bilinear."""
    h, w = image.shape[:2]
    x = (np.mod(uv[:, 0], 1.0)) * (w - 1)
    y = (1.0 - np.mod(uv[:, 1], 1.0)) * (h - 1)
    x0, y0 = np.floor(x).astype(int), np.floor(y).astype(int)
    x1, y1 = np.minimum(x0 + 1, w - 1), np.minimum(y0 + 1, h - 1)
    fx, fy = (x - x0)[:, None], (y - y0)[:, None]
    img = image.astype(np.float64) / 255.0
    c = (img[y0, x0] * (1 - fx) * (1 - fy) + img[y0, x1] * fx * (1 - fy)
         + img[y1, x0] * (1 - fx) * fy + img[y1, x1] * fx * fy)
    return srgb_to_linear(c)


def _png(image: np.ndarray) -> bytes:
    from PIL import Image
    buf = io.BytesIO()
    Image.fromarray(image).save(buf, format="PNG", optimize=False)
    return buf.getvalue()


def _decimated_and_baked(a: Appearance, max_triangles: int) -> tuple[np.ndarray, np.ndarray, np.ndarray | None]:
    """Positions welded and decimated to ``max_triangles``; colours from the closest input point."""
    import fast_simplification
    import trimesh

    welded = trimesh.Trimesh(a.vertices, a.faces, process=True, validate=False)   # merge uv-seam copies
    v, f = np.asarray(welded.vertices), np.asarray(welded.faces)
    if len(f) > max_triangles:
        v, f = fast_simplification.simplify(v.astype(np.float64), f.astype(np.int64),
                                            target_reduction=1.0 - max_triangles / len(f))
        v, f = np.asarray(v, np.float64), np.asarray(f, np.int64)
    if a.colors is None and a.image is None:
        return v, f, None
    face, bary, _ = closest_points_on_surface(v, a.vertices, a.faces)
    corners = a.faces[face]
    if a.image is not None:
        uv = np.einsum("pk,pkc->pc", bary, a.uv[corners])
        return v, f, sample_texture(a.image, uv)
    return v, f, np.einsum("pk,pkc->pc", bary, a.colors[corners])


def display_surface_from_file(path, mesh, *, metres_per_unit: float = 1.0, offset_m=(0.0, 0.0, 0.0),
                              max_triangles: int = MAX_TRIANGLES) -> DisplaySurface:
    """The display surface of a user's mesh file, in the model's frame, bound to ``mesh``.

    Parameters
    ----------
    path : a mesh file trimesh reads (PLY, OBJ + MTL + image, STL, OFF, glTF/GLB)
    mesh : MultiresMesh, the model's geometry (its finest level receives the binding)
    metres_per_unit : float, the file's scale (``preparation["metres_per_unit"]``)
    offset_m : (3,) m added after scaling (``preparation["offset_m"]``: the truth's shift onto
        the support)
    max_triangles : int, the input is decimated above this (its look baked per vertex)

    A texture is kept as it is (uv and a PNG of the image) when no decimation is needed.
    """
    a = read_appearance(path)
    if a.colors is None and a.uv is None:      # no look to keep: weld (an STL stores 3 vertices per triangle)
        import trimesh
        welded = trimesh.Trimesh(a.vertices, a.faces, process=True, validate=False)
        a = Appearance(np.asarray(welded.vertices, np.float64), np.asarray(welded.faces, np.int64))
    if len(a.faces) <= max_triangles:
        v, f = a.vertices, a.faces
        colors = a.colors
        uv = None if a.uv is None else np.stack([a.uv[:, 0], 1.0 - a.uv[:, 1]], axis=1)   # glTF: v down
        png = None if a.image is None else _png(a.image)
    else:
        v, f, colors = _decimated_and_baked(a, max_triangles)
        uv = png = None
    v = v * float(metres_per_unit) + np.asarray(offset_m, dtype=np.float64)
    return bind_display_surface(v, f, mesh, vertex_colors=colors, uv=uv, texture_png=png)


def attach_display(model, path, preparation: dict, *, stage=None):
    """``model`` with the display surface of the mesh file it was scanned from, and what was
    done recorded as ``provenance["display"]`` (triangles, appearance, decimation, the largest
    distance from a display vertex to the finest level, m).

    ``preparation``: the user object's record (``metres_per_unit``, ``offset_m``).
    """
    import dataclasses

    report = stage("display: input detail + appearance") if stage is not None else (lambda *a: None)
    d = display_surface_from_file(path, model.mesh, metres_per_unit=preparation.get("metres_per_unit", 1.0),
                                  offset_m=preparation.get("offset_m", (0.0, 0.0, 0.0)))
    ids = d.corner_ids(model.mesh)
    lv = model.mesh.vertices.astype(np.float64)
    gap = np.linalg.norm(np.einsum("dk,dkc->dc", d.bary.astype(np.float64), lv[ids]) - d.vertices, axis=1)
    look = "texture" if d.texture_png is not None else "vertex colours" if d.vertex_colors is not None else "none"
    record = {"triangles": int(len(d.faces)), "vertices": int(len(d.vertices)), "appearance": look,
              "max_distance_to_level_m": float(gap.max()), "median_distance_to_level_m": float(np.median(gap))}
    report(1.0, f"{len(d.faces):,} triangles, appearance: {look}, ≤ {gap.max() * 1e3:.3g} mm from the finest level")
    return dataclasses.replace(model, display=d, provenance={**model.provenance, "display": record})
