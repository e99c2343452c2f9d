"""Range scanner: configured noise, support in view, bad poses rejected."""
import numpy as np
import pytest

from physcan.bundle.scan_records import RangeScan
from physcan.facility.instruments.range_scanner import acquire_range_scans
from physcan.plan.range_scans import plan_range_scans
from physcan.facility.objects.block import make_block

SIGMA_REL_TOL = 0.1  # measured σ within 10 % of the configured one


def _flat_scan(noise):
    plan = plan_range_scans(n_turntable=1, elevations_deg=(60.0,), noise_m=noise, fit_radius_m=0.1,
                            target_m=(0, 0, 0), outlier_fraction=0.0, stray_fraction=0.0, stray_patches=0,
                            width=80, height=60)
    obj = make_block(size=(0.02, 0.02, 0.01), divisions=(1, 1, 1))
    scans, inst = acquire_range_scans(obj, plan, seed=3)
    return scans[0], inst


@pytest.mark.parametrize("noise", [0.001, 0.0025, 0.004])
def test_depth_noise_matches_configured_sigma(noise):
    s, inst = _flat_scan(noise)
    assert inst["range_scanner"]["noise_m"] == noise
    w = s.world_points()
    far = np.linalg.norm(w[:, :2], axis=1) > 0.03  # the support plane, away from the block
    # true depth along the ray to z = 0; residual in the optical-axis depth
    d = s.points[far] / np.linalg.norm(s.points[far], axis=1, keepdims=True)
    R, o = s.pose[:3, :3], s.pose[:3, 3]
    t_true = -o[2] / (d @ R.T)[:, 2]
    z_true = t_true * d[:, 2]
    err = s.points[far, 2] - z_true
    sigma = noise * (z_true / s.reference_distance_m) ** 2
    assert abs(np.std(err / sigma) - 1.0) < SIGMA_REL_TOL


def test_same_seed_same_scan():
    a, _ = _flat_scan(0.0025)
    b, _ = _flat_scan(0.0025)
    assert np.array_equal(a.points, b.points)


def test_non_rigid_pose_is_rejected():
    s, _ = _flat_scan(0.0025)
    bad = RangeScan(s.points, s.confidence, np.diag([2.0, 1, 1, 1]), s.intrinsics, s.image_shape, s.pixels)
    with pytest.raises(ValueError, match="not a rigid transform"):
        bad.validate()


def test_empty_scan_is_rejected():
    s, _ = _flat_scan(0.0025)
    empty = RangeScan(np.zeros((0, 3)), np.zeros(0), s.pose, s.intrinsics, s.image_shape, np.zeros((0, 2), int))
    with pytest.raises(ValueError, match="no points"):
        empty.validate()
