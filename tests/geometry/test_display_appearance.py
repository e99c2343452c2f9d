"""A user mesh's look survives into the display surface (issue 17, item 5): files written by
trimesh (PLY with vertex colours, OBJ + MTL + PNG, GLB with a base-colour texture) carrying
a known colour field c(x, y); the display surface read back gives c at its vertices — kept as
a texture when no decimation is needed, baked per vertex when it is."""
from __future__ import annotations

import io

import numpy as np
import pytest
import trimesh
from PIL import Image

from physcan.geometry.appearance import display_surface_from_file, sample_texture, srgb_to_linear
from physcan.geometry.display import MAX_TRIANGLES, bind_display_surface
from physcan.geometry.model import MultiresMesh

R = 0.1
#: one 8-bit step of sRGB, in linear light at most ~0.013 (at 1.0); bilinear sampling of a
#: 256-pixel image adds at most a few steps over a smooth field
TEXTURE_TOL = 0.02
BAKE_TOL = 0.05          # a decimated vertex takes the colour of its closest input point


def truth_srgb(p: np.ndarray) -> np.ndarray:
    """The colour field (sRGB in [0, 1]) painted on the test sphere: a function of x, y."""
    return np.stack([0.5 + 0.45 * p[:, 0] / R, 0.5 + 0.45 * p[:, 1] / R, np.full(len(p), 0.3)], axis=1)


def planar_uv(p: np.ndarray) -> np.ndarray:
    """Top-down projection onto the image (trimesh's convention: v up)."""
    return np.stack([0.5 + p[:, 0] / (2.2 * R), 0.5 + p[:, 1] / (2.2 * R)], axis=1)


def texture_image(size: int = 256) -> Image.Image:
    u, v = np.meshgrid((np.arange(size) + 0.5) / size, 1.0 - (np.arange(size) + 0.5) / size)
    xy = np.stack([(u - 0.5) * 2.2 * R, (v - 0.5) * 2.2 * R, np.zeros_like(u)], axis=-1).reshape(-1, 3)
    return Image.fromarray(np.round(255 * truth_srgb(xy)).astype(np.uint8).reshape(size, size, 3))


@pytest.fixture(scope="module")
def sphere():
    s = trimesh.creation.icosphere(subdivisions=3, radius=R)
    return np.asarray(s.vertices), np.asarray(s.faces)


@pytest.fixture(scope="module")
def level_mesh():
    s = trimesh.creation.icosphere(subdivisions=2, radius=R)
    return MultiresMesh(vertices=np.asarray(s.vertices, np.float32), level_faces=(np.asarray(s.faces, np.uint32),),
                        source="user-mesh")


def write_input(kind: str, sphere, folder):
    v, f = sphere
    if kind == "ply":
        colors = np.round(255 * truth_srgb(v)).astype(np.uint8)
        m = trimesh.Trimesh(v, f, vertex_colors=np.c_[colors, np.full(len(v), 255, np.uint8)], process=False)
        path = folder / "s.ply"
    else:
        visual = trimesh.visual.TextureVisuals(uv=planar_uv(v), image=texture_image())
        m = trimesh.Trimesh(v, f, visual=visual, process=False)
        path = folder / ("s.obj" if kind == "obj" else "s.glb")
    m.export(path)
    return path


def display_colors(d) -> np.ndarray:
    """Linear RGB at each display vertex: its colour, or its texture sampled at its uv."""
    if d.texture_png is None:
        return d.vertex_colors.astype(np.float64)
    image = np.asarray(Image.open(io.BytesIO(d.texture_png)).convert("RGB"))
    uv = d.uv.astype(np.float64)
    return sample_texture(image, np.stack([uv[:, 0], 1.0 - uv[:, 1]], axis=1))   # stored glTF v down


@pytest.mark.parametrize("kind", ["ply", "obj", "glb"])
def test_look_is_kept_on_the_display_surface(tmp_path, sphere, level_mesh, kind):
    path = write_input(kind, sphere, tmp_path)
    d = display_surface_from_file(path, level_mesh)
    assert len(d.faces) == len(sphere[1])
    assert (d.texture_png is not None) == (kind != "ply")      # a texture stays a texture
    want = srgb_to_linear(truth_srgb(d.vertices.astype(np.float64)))
    err = np.abs(display_colors(d) - want).max()
    assert err < (2.5 / 255 if kind == "ply" else TEXTURE_TOL), err


@pytest.mark.parametrize("kind", ["ply", "glb"])
def test_decimated_input_bakes_its_look_per_vertex(tmp_path, sphere, level_mesh, kind):
    d = display_surface_from_file(write_input(kind, sphere, tmp_path), level_mesh, max_triangles=400)
    assert len(d.faces) <= 400 and d.texture_png is None and d.vertex_colors is not None
    want = srgb_to_linear(truth_srgb(d.vertices.astype(np.float64)))
    err = np.abs(d.vertex_colors - want).max()
    assert err < BAKE_TOL, err


def test_scale_and_offset_bring_the_display_into_the_model_frame(tmp_path, sphere, level_mesh):
    v, f = sphere
    trimesh.Trimesh(v * 1000.0, f, process=False).export(tmp_path / "mm.stl")   # the file in mm
    d = display_surface_from_file(tmp_path / "mm.stl", level_mesh, metres_per_unit=1e-3, offset_m=(0, 0, 0.1))
    assert len(d.vertices) == len(v)                      # STL's three vertices per triangle welded
    assert np.abs(np.linalg.norm(d.vertices - [0, 0, 0.1], axis=1) - R).max() < 1e-6
    assert d.vertex_colors is None and d.texture_png is None


def test_too_many_triangles_are_refused(level_mesh):
    s = trimesh.creation.icosphere(subdivisions=1, radius=R)
    f = np.tile(np.asarray(s.faces), (MAX_TRIANGLES // len(s.faces) + 1, 1))
    with pytest.raises(ValueError, match="triangles; allowed"):
        bind_display_surface(np.asarray(s.vertices), f, level_mesh)


def test_inward_wound_triangles_are_turned_outward(tmp_path, sphere, level_mesh):
    """A file wound inside out (every second triangle, and all of them) displays outward."""
    v, f = sphere
    for flip in (slice(None, None, 2), slice(None)):
        g = f.copy()
        g[flip] = g[flip][:, ::-1]
        d = bind_display_surface(v, g, level_mesh)
        dv = d.vertices.astype(np.float64)
        n = np.cross(dv[d.faces[:, 1]] - dv[d.faces[:, 0]], dv[d.faces[:, 2]] - dv[d.faces[:, 0]])
        assert (np.einsum("tc,tc->t", n, dv[d.faces].mean(axis=1)) > 0).all()
        assert (np.einsum("dc,dc->d", d.normals, dv) > 0).all()


def test_attach_display_binds_the_scanned_file_and_records_it(tmp_path, sphere, level_mesh):
    """What ``physcan scan MESH`` does after the fit: the file in mm, brought into the model's
    frame by the preparation's scale and offset, bound, and recorded in the provenance."""
    from physcan.geometry.appearance import attach_display
    from physcan.modelfile import BehaviorModel
    v, f = sphere
    path = write_input("ply", (v * 1000.0 - [0, 0, 50.0], f), tmp_path)          # mm, 5 cm low
    model = BehaviorModel(name="s", mesh=level_mesh, provenance={"software": "test"})
    out = attach_display(model, path, {"metres_per_unit": 1e-3, "offset_m": [0.0, 0.0, 0.05]})
    rec = out.provenance["display"]
    assert out.provenance["software"] == "test" and rec["triangles"] == len(f) and rec["appearance"] == "vertex colours"
    np.testing.assert_allclose(out.display.vertices, v, atol=1e-6)
    # the icosphere(3) sits at most its chord sag away from the icosphere(2) level
    assert 0 < rec["median_distance_to_level_m"] <= rec["max_distance_to_level_m"] < 0.05 * R
