"""Range scans (point-cloud PLY) and colour images (PNG) in a bundle: decoding and every bad input."""
import copy
from dataclasses import replace

import numpy as np
import pytest
from bundle_scan_fixtures import png_bytes, small_scan_ply

from physcan.bundle.encode import encode_bundle
from physcan.bundle.ply import decode_scan_ply, encode_scan_ply
from physcan.bundle.read import decode_bundle
from physcan.bundle.source import BundleSource
from physcan.errors import BundleError


def _read(bundle, manifest=None, **extra):
    b = replace(bundle, manifest=manifest or bundle.manifest, extra={**bundle.extra, **extra})
    return decode_bundle(BundleSource("mem", files=encode_bundle(b)))


def _manifest(bundle, edit):
    m = copy.deepcopy(bundle.manifest)
    edit(m)
    return m


def test_scan_ply_round_trips_bit_exactly():
    rng = np.random.default_rng(3)
    pts, conf = rng.normal(size=(50, 3)), rng.random(50)
    pix = rng.integers(0, 100, (50, 2))
    out = decode_scan_ply(encode_scan_ply(pts, conf, pix), "s.ply")
    assert np.array_equal(out["points"], pts) and np.array_equal(out["confidence"], conf)
    assert np.array_equal(out["pixels"], pix) and out["pixels"].dtype == np.int32


def test_ascii_scan_without_confidence_is_read():
    text = b"ply\nformat ascii 1.0\ncomment rig\nelement vertex 2\nproperty float x\nproperty float y\n" \
           b"property float z\nproperty int row\nproperty int col\nend_header\n0 0 0.5 1 2\n0.1 0 0.5 1 3\n"
    out = decode_scan_ply(text, "s.ply")
    assert out["points"].shape == (2, 3) and np.all(out["confidence"] == 1.0)
    assert out["pixels"].tolist() == [[1, 2], [1, 3]]


def test_bundle_with_scan_and_image_reads_and_keeps_them(bundle):
    b = _read(bundle)
    assert set(b.extra) == {"geometry/scan_0.ply", "geometry/image_0.png"}


def test_scan_with_no_points_is_rejected(bundle):
    empty = encode_scan_ply(np.zeros((0, 3)), np.zeros(0), np.zeros((0, 2)))
    with pytest.raises(BundleError, match="scan_0.ply.*at least one point"):
        _read(bundle, **{"geometry/scan_0.ply": empty})


def test_scan_with_non_finite_point_is_rejected(bundle):
    pts = np.array([[0.0, 0.0, 0.5], [np.nan, 0.0, 0.5]])
    with pytest.raises(BundleError, match="vertex 1, x, y, z.*finite"):
        _read(bundle, **{"geometry/scan_0.ply": encode_scan_ply(pts, np.ones(2), [[0, 0], [0, 1]])})


def test_scan_without_pixels_is_rejected(bundle):
    ply = b"ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty float z\n" \
          b"end_header\n0 0 1\n"
    with pytest.raises(BundleError, match="row, col"):
        _read(bundle, **{"geometry/scan_0.ply": ply})


def test_truncated_scan_is_rejected(bundle):
    with pytest.raises(BundleError, match="truncated"):
        _read(bundle, **{"geometry/scan_0.ply": small_scan_ply()[:-7]})


def test_scan_pixel_outside_the_range_image_is_rejected(bundle):
    ply = encode_scan_ply([[0.0, 0.0, 0.5]], [1.0], [[12, 0]])  # the image is 12 rows high
    with pytest.raises(BundleError, match="pixel of the 12×16 range image"):
        _read(bundle, **{"geometry/scan_0.ply": ply})


@pytest.mark.parametrize("pose, why", [
    ([[2.0, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]], "scaled"),
    ([[-1.0, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]], "reflection"),
    ([[1.0, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 1, 1]], "projective last row"),
])
def test_scan_pose_that_is_not_rigid_is_rejected(bundle, pose, why):
    m = _manifest(bundle, lambda m: m["geometry"]["range_scans"][0].update(pose=pose))
    with pytest.raises(BundleError, match=r"range_scans\[0\]\.pose.*rigid transform"):
        _read(bundle, m)


def test_scans_need_the_range_scanner_calibration(bundle):
    m = _manifest(bundle, lambda m: m["instruments"].pop("range_scanner"))
    with pytest.raises(BundleError, match="instruments.range_scanner"):
        _read(bundle, m)


def test_image_naming_an_unknown_camera_is_rejected(bundle):
    m = _manifest(bundle, lambda m: m["geometry"]["images"][0].update(camera=3))
    with pytest.raises(BundleError, match=r"images\[0\]\.camera.*\[0\]"):
        _read(bundle, m)


def test_image_whose_size_does_not_match_its_camera_is_rejected(bundle):
    with pytest.raises(BundleError, match="320×240 px.*640×480 px.*calibration does not match"):
        _read(bundle, **{"geometry/image_0.png": png_bytes(320, 240)})


def test_camera_principal_point_outside_its_image_is_rejected(bundle):
    m = _manifest(bundle, lambda m: m["instruments"]["cameras"][0].update(width=300))
    with pytest.raises(BundleError, match="principal point inside the 300×480 image"):
        _read(bundle, m)


def test_camera_extrinsics_that_are_not_rigid_are_rejected(bundle):
    m = _manifest(bundle, lambda m: m["instruments"]["cameras"][0]["extrinsics"][0].__setitem__(0, 1.5))
    with pytest.raises(BundleError, match=r"cameras\[0\]\.extrinsics.*rigid"):
        _read(bundle, m)


def test_image_that_is_not_a_png_is_rejected(bundle):
    with pytest.raises(BundleError, match="image_0.png.*a PNG image"):
        _read(bundle, **{"geometry/image_0.png": b"\x89PNG\r\n\x1a\nbroken"})
