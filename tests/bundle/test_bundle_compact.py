"""Format 1.1: range-flow and range scans as compact arrays, within the stated precision,
deterministic, refused in a 1.0 bundle; 1.0 bundles still read (the other bundle tests)."""
import copy
from dataclasses import replace

import numpy as np
import pytest

from physcan.bundle import bundle_hash, read_bundle, write_bundle
from physcan.bundle.compact import (FLOW_STEP_M, FORCE_STEP, RUB_FORCE_STEP, RUB_TORQUE_STEP, SCAN_STEP_M, CONFIDENCE_STEP,
                                    TIME_STEP_S, TORQUE_STEP, decode_compact, encode_compact)
from physcan.bundle.ply import decode_scan_ply
from physcan.errors import BundleError


def as_v11(bundle):
    m = copy.deepcopy(bundle.manifest)
    m["schema_version"] = "1.1"
    return replace(bundle, manifest=m)


@pytest.fixture
def v11_dir(bundle, tmp_path):
    return write_bundle(as_v11(bundle), tmp_path / "octa11.bundle")


def test_flows_read_back_within_half_a_step(bundle, v11_dir):
    assert sorted(p.name for p in (v11_dir / "deformation").glob("*flow*")) == [
        "probe_0000_flow_view0.pcz", "probe_0000_flow_view1.pcz", "probe_0001_flow_view1.pcz"]
    back = read_bundle(v11_dir)
    for p, q in zip(bundle.deformation.probes, back.deformation.probes):
        for f, g in zip(p.flows, q.flows):
            assert np.abs(g.start - f.start).max() <= FLOW_STEP_M / 2 * (1 + 1e-6)
            assert np.abs(g.displacement - f.displacement).max() <= FLOW_STEP_M / 2 * (1 + 1e-6)
        assert np.abs(q.force_raw[:, :3] - p.force_raw[:, :3]).max() <= FORCE_STEP / 2 * (1 + 1e-6)
        assert np.abs(q.force_raw[:, 3:] - p.force_raw[:, 3:]).max() <= TORQUE_STEP / 2 * (1 + 1e-6)
        assert np.abs(q.force_t - p.force_t).max() <= TIME_STEP_S / 2
        np.testing.assert_array_equal(q.position, p.position)   # small logs stay exact NPY
    for r, s in zip(bundle.contact_texture.rubs, back.contact_texture.rubs):
        np.testing.assert_array_equal(s.stroke, r.stroke)
        assert np.abs(s.force_raw[:, :3] - r.force_raw[:, :3]).max() <= RUB_FORCE_STEP / 2 * (1 + 1e-6)
        assert np.abs(s.force_raw[:, 3:] - r.force_raw[:, 3:]).max() <= RUB_TORQUE_STEP / 2 * (1 + 1e-6)


def test_range_scans_read_back_within_half_a_step(bundle, v11_dir):
    import json
    m = json.loads((v11_dir / "bundle.json").read_text())
    assert m["geometry"]["range_scans"][0]["file"] == "geometry/scan_0.pcz"
    from physcan.bundle.read_scans import read_range_scans
    from physcan.bundle.source import BundleSource
    with BundleSource(v11_dir) as src:
        scan = read_range_scans(src, m)[0]
    ply = decode_scan_ply(bundle.extra["geometry/scan_0.ply"], "scan")
    assert np.abs(scan["points"] - ply["points"]).max() <= SCAN_STEP_M / 2 * (1 + 1e-6)
    assert np.abs(scan["confidence"] - ply["confidence"]).max() <= CONFIDENCE_STEP / 2 * (1 + 1e-6)
    np.testing.assert_array_equal(scan["pixels"], ply["pixels"])


def test_compact_bundles_are_deterministic(bundle, tmp_path):
    a = write_bundle(as_v11(bundle), tmp_path / "a")
    b = write_bundle(as_v11(bundle), tmp_path / "b")
    assert bundle_hash(a) == bundle_hash(b)


def test_a_compact_file_in_a_1_0_bundle_is_refused(bundle_dir, v11_dir):
    src = v11_dir / "deformation" / "probe_0001_flow_view1.pcz"
    (bundle_dir / "deformation" / "probe_0001_flow_view1.npy").unlink()
    (bundle_dir / "deformation" / "probe_0001_flow_view1.pcz").write_bytes(src.read_bytes())
    csv = bundle_dir / "deformation" / "probes.csv"
    csv.write_text(csv.read_text().replace("probe_0001_flow_view1.npy", "probe_0001_flow_view1.pcz"))
    with pytest.raises(BundleError, match="1.1"):
        read_bundle(bundle_dir)


def test_a_broken_compact_file_names_the_file(v11_dir):
    name = "deformation/probe_0000_flow_view0.pcz"
    (v11_dir / name).write_bytes(b"PHYSCAN\x01\x05\x00\x00\x00{bad}")
    with pytest.raises(BundleError) as info:
        read_bundle(v11_dir)
    assert info.value.file == name and info.value.field == "(format)"


def test_exact_columns_and_deltas_round_trip():
    rng = np.random.default_rng(1)
    a = np.column_stack([np.cumsum(rng.uniform(0, 1e-3, 500)), rng.standard_normal(500), np.arange(500.0)])
    back = decode_compact(encode_compact(a, [1e-6, 0.0, 1.0], [True, False, True]), "x", 3)
    assert np.abs(back[:, 0] - a[:, 0]).max() <= 5e-7 * (1 + 1e-6)
    np.testing.assert_array_equal(back[:, 1:], a[:, 1:])


def test_flow_like_data_shrinks_at_least_3_5_fold():
    """Worst case: starts uniform at random (a real range image is spatially ordered)."""
    rng = np.random.default_rng(2)
    flow = np.column_stack([rng.uniform(-0.1, 0.1, (20000, 3)), 2e-4 * rng.standard_normal((20000, 3))])
    assert len(encode_compact(flow, FLOW_STEP_M, False)) * 3.5 <= flow.nbytes   # 3.6× measured


def test_starts_repeated_across_probes_are_stored_once(bundle, tmp_path):
    """Probe 1's view-1 starts equal probe 0's (as on physcan's rig): its file refers to
    probe 0's for them, decodes to the same values, and is smaller."""
    p0, p1 = bundle.deformation.probes
    f1 = replace(p1.flows[0], start=p0.flows[1].start.copy())
    d = replace(bundle.deformation, probes=(p0, replace(p1, flows=(f1,))))
    path = write_bundle(as_v11(replace(bundle, deformation=d)), tmp_path / "shared")
    name = path / "deformation" / "probe_0001_flow_view1.pcz"
    from physcan.bundle.compact import _ints
    head = _ints(name.read_bytes(), "x", 6)
    assert head["base"] == "deformation/probe_0000_flow_view1.pcz" and head["based"] == [0, 1, 2]
    back = read_bundle(path).deformation.probes[1].flows[0]
    assert np.abs(back.start - f1.start).max() <= FLOW_STEP_M / 2 * (1 + 1e-6)
    assert np.abs(back.displacement - f1.displacement).max() <= FLOW_STEP_M / 2 * (1 + 1e-6)
    rng = np.random.default_rng(3)
    starts = rng.uniform(-0.1, 0.1, (2000, 3))
    own = np.column_stack([starts, 2e-4 * rng.standard_normal((2000, 3))])
    other = np.column_stack([starts, 2e-4 * rng.standard_normal((2000, 3))])
    assert len(encode_compact(own, FLOW_STEP_M, False, other, "b.pcz")) * 2 < len(encode_compact(own, FLOW_STEP_M, False))
    (path / "deformation" / "probe_0000_flow_view1.pcz").unlink()
    with pytest.raises(BundleError) as info:
        read_bundle(path)
    assert info.value.file == "deformation/probe_0000_flow_view1.pcz"


def test_a_1_1_bundle_rewritten_as_1_0_gets_its_ply_scans_back(v11_dir, tmp_path):
    back = read_bundle(v11_dir)
    m = copy.deepcopy(back.manifest)
    m["schema_version"] = "1.0"
    old = write_bundle(replace(back, manifest=m), tmp_path / "as10")
    assert (old / "geometry" / "scan_0.ply").exists() and not list(old.rglob("*.pcz"))
    assert read_bundle(old).manifest["geometry"]["range_scans"][0]["file"] == "geometry/scan_0.ply"


def test_pings_are_lossless_flac_in_1_1_and_read_back_sample_for_sample(bundle, v11_dir):
    """What the sound fit reads from a 1.1 bundle is the recording itself: FLAC is lossless."""
    import csv
    rows = list(csv.DictReader((v11_dir / "sound" / "pings.csv").open()))
    assert [r["file"] for r in rows] == [f"sound/ping_{i:04d}.flac" for i in range(3)]
    assert (v11_dir / rows[0]["file"]).read_bytes()[:4] == b"fLaC"
    assert (v11_dir / "sound" / "background.wav").read_bytes()[:4] == b"RIFF"     # the schema's name
    back = read_bundle(v11_dir)
    for p, q in zip(bundle.sound.pings, back.sound.pings):
        np.testing.assert_array_equal(q.audio, p.audio)
    np.testing.assert_array_equal(back.sound.background, bundle.sound.background)


def test_float_pings_stay_wav_in_1_1(bundle, tmp_path):
    pings = tuple(replace(p, audio=p.audio + 1e-7) for p in bundle.sound.pings)   # off the 16/24-bit grids
    d = write_bundle(as_v11(replace(bundle, sound=replace(bundle.sound, pings=pings))), tmp_path / "f.bundle")
    assert sorted(f.name for f in (d / "sound").glob("ping_*")) == [f"ping_{i:04d}.wav" for i in range(3)]
    np.testing.assert_array_equal(read_bundle(d).sound.pings[0].audio, pings[0].audio)


def test_scan_x_y_are_stored_as_residuals_from_the_pixel_ray():
    """Points on their pixel rays (a scanner's) cost almost nothing in x and y; points off
    them still read back within half a step, and a version-1 reader refuses the file."""
    from physcan.bundle.compact import MAGIC, decode_compact_scan, encode_compact_scan
    rng = np.random.default_rng(3)
    K = np.array([[540.0, 0.3, 119.5], [0.0, 538.0, 89.5], [0.0, 0.0, 1.0]])
    rows, cols = np.divmod(np.arange(180 * 240), 240)
    z = 0.6 + 0.05 * np.sin(cols / 17.0) + rng.normal(0, 0.0025, len(cols))
    y = (rows - K[1, 2]) / K[1, 1] * z
    x = (cols - K[0, 2] - K[0, 1] * (rows - K[1, 2]) / K[1, 1]) / K[0, 0] * z
    pts, conf, px = np.column_stack([x, y, z]), rng.uniform(0, 1, len(z)), np.column_stack([rows, cols])
    with_ray, without = encode_compact_scan(pts, conf, px, K), encode_compact_scan(pts, conf, px)
    assert with_ray[:8] != MAGIC and without[:8] == MAGIC
    assert len(with_ray) < 0.6 * len(without)
    back = decode_compact_scan(with_ray, "scan.pcz")
    assert np.abs(back["points"] - pts).max() <= SCAN_STEP_M / 2 * (1 + 1e-6)
    np.testing.assert_array_equal(back["pixels"], px)
    off = pts + rng.normal(0, 1e-3, pts.shape)
    back = decode_compact_scan(encode_compact_scan(off, conf, px, K), "scan.pcz")
    assert np.abs(back["points"] - off).max() <= SCAN_STEP_M / 2 * (1 + 1e-6)
    with pytest.raises(BundleError, match="ray"):
        decode_compact_scan(with_ray.replace(b'"fx":540.0', b'"fx":-1.0'), "scan.pcz")


def test_a_compact_file_cannot_inflate_past_its_rows():
    """A deflate bomb in a .pcz (or a header that lies about its rows) is refused without
    allocating what it claims."""
    import zlib
    from physcan.bundle.compact import MAGIC
    good = encode_compact(np.arange(10.0)[:, None], [1.0], [False])
    h = int.from_bytes(good[8:12], "little")
    header = good[12:12 + h]
    bomb = MAGIC + good[8:12] + header + zlib.compress(b"\0" * (64 << 20), 9)     # 64 MiB for 10 rows
    liar = MAGIC + (len(header.replace(b'"rows":10', b'"rows":9999999999')).to_bytes(4, "little")
                    + header.replace(b'"rows":10', b'"rows":9999999999') + good[12 + h:])
    for data, why in ((bomb, "more data than 10 rows"), (liar, "cannot come from")):
        with pytest.raises(BundleError, match=why):
            decode_compact(data, "x.pcz", 1)
    np.testing.assert_array_equal(decode_compact(good, "x.pcz", 1)[:, 0], np.arange(10.0))
