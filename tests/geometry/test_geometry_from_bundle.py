"""Geometry rebuilt from the range scans and images stored in a bundle (the real-rig path)."""
from __future__ import annotations

import numpy as np
import pytest
import trimesh

from physcan.bundle import read_bundle, write_bundle
from physcan.bundle.ply import encode_scan_ply
from physcan.bundle.records import GeometryRecords, ScanBundle
from physcan.errors import BundleError
from physcan.facility.instruments.camera import capture_images
from physcan.facility.instruments.range_scanner import acquire_range_scans
from physcan.plan.range_scans import cameras_from_plan, plan_range_scans
from physcan.facility.objects.user_mesh import load_user_object
from physcan.geometry.from_bundle import raw_mesh_from_bundle, reconstruct_from_bundle, scans_from_bundle
from physcan.geometry.measure import surface_distance
from physcan.geometry.multires import build_multires
from physcan.geometry.reconstruct import reconstruct_surface
from physcan.geometry.simplify import is_closed_manifold

NOISE = 0.0025
RMS_TOL = 0.5 * NOISE
UNITS = {"length": "m", "force": "N", "torque": "N*m", "time": "s", "frequency": "Hz",
         "pressure": "Pa", "mass": "kg", "angle": "rad"}


@pytest.fixture(scope="module")
def dome(tmp_path_factory):
    """A squashed sphere cut flat at z = 0 (8 cm across)."""
    import manifold3d
    s = trimesh.creation.icosphere(3, radius=0.04)
    s.vertices[:, 2] = 0.8 * s.vertices[:, 2] + 0.012
    m = manifold3d.Manifold(manifold3d.Mesh(vert_properties=np.asarray(s.vertices, np.float32),
                                            tri_verts=np.asarray(s.faces, np.uint32))).trim_by_plane((0, 0, 1), 0.0)
    out = m.to_mesh()
    path = tmp_path_factory.mktemp("dome") / "dome.ply"
    trimesh.Trimesh(np.asarray(out.vert_properties)[:, :3], np.asarray(out.tri_verts)).export(path)
    return load_user_object(path)


@pytest.fixture(scope="module")
def dome_bundle(dome, tmp_path_factory):
    plan = plan_range_scans(seed=2, n_turntable=6, elevations_deg=(25.0, 60.0), fit_radius_m=0.05,
                            target_m=(0, 0, 0.02), noise_m=NOISE, width=160, height=120)
    scans, _ = acquire_range_scans(dome, plan, seed=2)
    cams = cameras_from_plan(plan, 160, 120)
    images = capture_images(dome, cams, seed=3)
    rv, rf = reconstruct_surface(scans)
    mesh = build_multires(rv, rf, base_vertices=40, levels=1, source="reconstructed")
    extra = {f"geometry/scan_{i:03d}.ply": encode_scan_ply(s.points, s.confidence, s.pixels)
             for i, s in enumerate(scans)}
    extra.update({f"geometry/image_{i:03d}.png": im.encode_png() for i, im in enumerate(images)})
    manifest = {
        "schema": "physcan-bundle", "schema_version": "1.0", "object": {"name": "dome"}, "units": UNITS,
        "frame": {"handedness": "right", "up": "+z", "support_plane_z": 0.0},
        "created_by": {"software": "test rig", "facility": "real", "seed": None},
        "instruments": {
            "range_scanner": {"width": 160, "height": 120, "intrinsics": plan["intrinsics"],
                              "noise_m": NOISE, "reference_distance_m": 0.8},
            "cameras": [{"id": c.id, "intrinsics": c.intrinsics.tolist(), "extrinsics": c.extrinsics.tolist(),
                         "width": c.width, "height": c.height} for c in cams]},
        "plan": {"geometry": {"levels": 1, "base_vertices": 40}},
        "geometry": {"source": "reconstructed",
                     "range_scans": [{"file": f"geometry/scan_{i:03d}.ply", "pose": s.pose.tolist()}
                                     for i, s in enumerate(scans)],
                     "images": [{"file": f"geometry/image_{i:03d}.png", "camera": im.camera}
                                for i, im in enumerate(images)]},
    }
    records = GeometryRecords(level_vertices=mesh.vertices.astype(np.float64),
                              level_faces=tuple(f.astype(np.int64) for f in mesh.level_faces), source="reconstructed")
    path = write_bundle(ScanBundle(manifest=manifest, geometry=records, extra=extra),
                        tmp_path_factory.mktemp("b") / "dome.bundle")
    return read_bundle(path), scans, mesh


def test_scans_read_back_bit_exactly(dome_bundle):
    b, scans, _ = dome_bundle
    back = scans_from_bundle(b)
    assert len(back) == len(scans)
    for s, t in zip(scans, back):
        assert np.array_equal(s.points, t.points) and np.array_equal(s.pose, t.pose)
        assert np.array_equal(s.pixels, t.pixels) and np.array_equal(s.confidence, t.confidence)


def test_reconstruction_from_bundle_equals_the_direct_pipeline_and_the_truth(dome, dome_bundle):
    b, _, direct = dome_bundle
    mesh = reconstruct_from_bundle(b)
    assert mesh.source == "reconstructed"
    assert np.array_equal(mesh.vertices, direct.vertices)
    assert all(np.array_equal(x, y) for x, y in zip(mesh.level_faces, direct.level_faces))
    for l in range(mesh.levels):
        v, f = mesh.level(l)
        assert is_closed_manifold(v.astype(np.float64), f.astype(np.int64)), l
    v, f = mesh.level(-1)
    d = surface_distance(v.astype(np.float64), f.astype(np.int64), dome.surface_vertices, dome.surface_faces,
                         samples=4000)
    assert d["rms_m"] < RMS_TOL
    assert mesh.corner_uv.shape == (len(f), 3, 2) and mesh.texture_png.startswith(b"\x89PNG")


def test_bundle_without_range_scans_cannot_be_reconstructed(dome_bundle):
    import copy
    from dataclasses import replace
    b, _, _ = dome_bundle
    m = copy.deepcopy(b.manifest)
    m["geometry"].pop("range_scans")
    with pytest.raises(BundleError, match="at least one range scan"):
        reconstruct_from_bundle(replace(b, manifest=m))


def test_raw_mesh_from_bundle_is_the_direct_raw_mesh(dome_bundle):
    import copy
    from dataclasses import replace
    b, scans, _ = dome_bundle
    rv, rf = raw_mesh_from_bundle(b)
    dv, df = reconstruct_surface(scans)
    assert np.array_equal(rv, dv) and np.array_equal(rf, df)
    m = copy.deepcopy(b.manifest)
    m["geometry"].pop("range_scans")
    assert raw_mesh_from_bundle(replace(b, manifest=m)) is None
