"""write_bundle → read_bundle returns every array bit-exactly, for directories and zips,
and writing is deterministic."""
from __future__ import annotations

import zipfile
from pathlib import Path

import numpy as np

from physcan.bundle import bundle_hash, read_bundle, write_bundle
from physcan.bundle.encode import build_manifest


def same(a, b):
    a, b = np.asarray(a), np.asarray(b)
    assert a.shape == b.shape and np.array_equal(a, b), (a, b)


def assert_same_records(got, want):
    g, w = got.geometry, want.geometry
    same(g.level_vertices, w.level_vertices)
    assert g.level_vertices.dtype == np.float64
    assert len(g.level_faces) == len(w.level_faces)
    for fg, fw in zip(g.level_faces, w.level_faces):
        same(fg, fw)
        assert fg.dtype == np.int64
    same(g.vertex_colors, w.vertex_colors)
    assert g.source == w.source
    d, dw = got.deformation, want.deformation
    assert (d.level, d.probe_level) == (dw.level, dw.probe_level)
    same(d.fixed_vertices, dw.fixed_vertices)
    assert len(d.probes) == len(dw.probes)
    for p, pw in zip(d.probes, dw.probes):
        assert (p.probe_id, p.vertex) == (pw.probe_id, pw.vertex)
        for name in ("direction", "force_t", "force_raw", "position_t", "position"):
            same(getattr(p, name), getattr(pw, name))
        assert [f.view for f in p.flows] == [f.view for f in pw.flows]
        for f, fw in zip(p.flows, pw.flows):
            same(f.start, fw.start)
            same(f.displacement, fw.displacement)
    for r, rw in zip(got.contact_texture.rubs, want.contact_texture.rubs, strict=True):
        assert (r.rub_id, r.vertex, r.speed, r.normal_force) == (rw.rub_id, rw.vertex, rw.speed, rw.normal_force)
        for name in ("path", "t", "position", "force_raw", "stroke"):
            same(getattr(r, name), getattr(rw, name))
        assert r.stroke.dtype == np.int8
    s, sw = got.sound, want.sound
    assert s.sample_rate == sw.sample_rate
    same(s.background, sw.background)
    for p, pw in zip(s.pings, sw.pings, strict=True):
        assert (p.ping_id, p.vertex, p.repeat, p.impulse) == (pw.ping_id, pw.vertex, pw.repeat, pw.impulse)
        same(p.audio, pw.audio)
        assert p.audio.dtype == np.float64
    assert got.extra == want.extra


def tree(root: Path) -> dict:
    return {p.relative_to(root).as_posix(): p.read_bytes() for p in sorted(root.rglob("*")) if p.is_file()}


def test_directory_round_trip_is_bit_exact(bundle, tmp_path):
    back = read_bundle(write_bundle(bundle, tmp_path / "b"))
    assert_same_records(back, bundle)
    assert back.manifest == build_manifest(bundle)
    assert back.name == "octa"


def test_zip_round_trip_is_bit_exact_and_hashes_like_the_directory(bundle, tmp_path):
    z = write_bundle(bundle, tmp_path / "b.zip")
    assert zipfile.is_zipfile(z)
    assert_same_records(read_bundle(z), bundle)
    assert bundle_hash(z) == bundle_hash(write_bundle(bundle, tmp_path / "d"))


def test_zip_with_one_top_folder_reads(bundle_dir, bundle, tmp_path):
    z = tmp_path / "nested.zip"
    with zipfile.ZipFile(z, "w") as zf:
        for name, data in tree(bundle_dir).items():
            zf.writestr(f"octa/{name}", data)
    assert_same_records(read_bundle(z), bundle)


def test_writing_twice_gives_identical_bytes(bundle, tmp_path):
    a, b = write_bundle(bundle, tmp_path / "a"), write_bundle(bundle, tmp_path / "b")
    assert tree(a) == tree(b)
    za, zb = write_bundle(bundle, tmp_path / "a.zip"), write_bundle(bundle, tmp_path / "b.zip")
    assert za.read_bytes() == zb.read_bytes()


def test_rewriting_a_read_bundle_is_idempotent(bundle_dir, tmp_path):
    again = write_bundle(read_bundle(bundle_dir), tmp_path / "again")
    assert tree(again) == tree(bundle_dir)


def test_modalities_are_optional(bundle, tmp_path):
    from dataclasses import replace
    geometry_only = replace(bundle, deformation=None, contact_texture=None, sound=None)
    back = read_bundle(write_bundle(geometry_only, tmp_path / "g"))
    assert back.deformation is None and back.contact_texture is None and back.sound is None
    assert "sound" not in back.manifest and "deformation" not in back.manifest
    same(back.geometry.level_vertices, bundle.geometry.level_vertices)


def test_reads_ascii_float32_ply_written_by_another_tool(bundle_dir, bundle):
    import trimesh
    for l, faces in enumerate(bundle.geometry.level_faces):
        n = int(faces.max()) + 1
        mesh = trimesh.Trimesh(bundle.geometry.level_vertices[:n], faces, process=False)
        (bundle_dir / f"geometry/level_{l}.ply").write_bytes(mesh.export(file_type="ply", encoding="ascii"))
    g = read_bundle(bundle_dir).geometry
    assert g.vertex_colors is None
    np.testing.assert_allclose(g.level_vertices, bundle.geometry.level_vertices, atol=1e-8)
    same(g.level_faces[1], bundle.geometry.level_faces[1])


def test_unreferenced_vertices_are_kept(tmp_path):
    from physcan.bundle.ply import decode_ply, encode_ply
    v = np.arange(15, dtype=np.float64).reshape(5, 3)
    got, faces, _ = decode_ply(encode_ply(v, np.array([[0, 1, 2]])), "x.ply")
    same(got, v)
