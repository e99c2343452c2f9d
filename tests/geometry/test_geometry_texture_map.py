"""Texture map: a known two-colour albedo lands on the right triangles; bad calibration is rejected."""
import dataclasses
import io

import numpy as np
import pytest
from PIL import Image

from physcan.bundle.scan_records import ColorImage, from_srgb8
from physcan.facility.instruments.camera import capture_images
from physcan.plan.range_scans import cameras_from_plan, plan_range_scans
from physcan.facility.objects.block import make_block
from physcan.geometry.multires import build_multires
from physcan.geometry.texture_map import split_corners, texture_map

RED, BLUE = np.array([0.7, 0.1, 0.1]), np.array([0.1, 0.1, 0.7])


@pytest.fixture(scope="module")
def textured():
    obj = make_block(size=(0.08, 0.06, 0.05), divisions=(2, 2, 2))
    albedo = lambda p: np.where((p[:, 0] > 0)[:, None], RED, BLUE)  # noqa: E731
    obj = dataclasses.replace(obj, maps=dataclasses.replace(obj.maps, albedo=albedo))
    plan = plan_range_scans(n_turntable=6, elevations_deg=(30.0, 70.0), fit_radius_m=0.06, target_m=(0, 0, 0.025))
    cams = cameras_from_plan(plan, 160, 120)
    images = capture_images(obj, cams, seed=1, noise=0.0)
    mesh = build_multires(obj.surface_vertices, obj.surface_faces, base_vertices=40, levels=1)
    uv, png = texture_map(mesh, images, cams)
    return mesh, uv, png, images, cams


def test_known_colour_lands_on_its_triangles(textured):
    mesh, uv, png, _, _ = textured
    tex = from_srgb8(np.asarray(Image.open(io.BytesIO(png)).convert("RGB")))
    v, f = mesh.level(-1)
    cen = v[f].mean(axis=1)
    px = (uv.mean(axis=1) * tex.shape[1]).astype(int)
    col = tex[px[:, 1], px[:, 0]]
    away = (np.abs(cen[:, 0]) > 0.01) & (cen[:, 2] > 1e-4)  # off the boundary x = 0 and the unseen bottom
    hue_red = col[:, 0] > col[:, 2]
    assert np.mean(hue_red[away] == (cen[away, 0] > 0)) > 0.97
    assert uv.shape == (len(f), 3, 2) and uv.min() >= 0 and uv.max() <= 1


def test_split_corners_keeps_positions(textured):
    mesh, uv, _, _, _ = textured
    v, f = mesh.level(-1)
    sv, sf, suv, src = split_corners(v, f, uv)
    assert np.allclose(sv[sf], v[f]) and np.allclose(suv[sf], uv)


def test_image_size_must_match_calibration(textured):
    mesh, _, _, images, cams = textured
    small = ColorImage(images[0].camera, images[0].rgb[:60, :80])
    with pytest.raises(ValueError, match="does not match"):
        texture_map(mesh, [small], cams)
